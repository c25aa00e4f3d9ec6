"""A whole-body script as NAOqi's documentation walks through it: the balancer on, the torso
lowered (NAOqi's Cartesian torso example), the left arm and the head under whole-body control
moved through targets, the CoM taken over each foot and back, then everything off and rest.

It runs unchanged on NAOqi but for the two marked lines (the import and the connect). Every
call prints what it returned; the script ends with the number of calls made.
Usage: python almotion_wholebody.py tcp/127.0.0.1:7447
"""
import sys
import time

from zenoqi import connect, motion  # NAOqi: import qi; import motion

calls = 0


def show(what, value=None):
    global calls
    calls += 1
    print(f"{what}: {value!r}"[:160])
    return value


def main(url):
    session = connect(url)  # NAOqi: session = qi.Session(); session.connect("tcp://" + ip + ":9559")
    motion_service = session.service("ALMotion")
    posture_service = session.service("ALRobotPosture")

    show("wakeUp", motion_service.wakeUp())
    show("goToPosture", posture_service.goToPosture("StandInit", 0.5))

    # the balancer: both feet fixed, the CoM kept over them
    show("wbEnable", motion_service.wbEnable(True))
    show("wbFootState", motion_service.wbFootState("Fixed", "Legs"))
    show("wbEnableBalanceConstraint", motion_service.wbEnableBalanceConstraint(True, "Legs"))

    # the torso example: 25 cm over the feet
    show("setPositions Torso", motion_service.setPositions("Torso", motion.FRAME_ROBOT, [0.0, 0.0, 0.25, 0.0, 0.0, 0.0],
                                                           0.2, motion.AXIS_MASK_ALL))
    time.sleep(3.0)
    show("getPosition Torso", motion_service.getPosition("Torso", motion.FRAME_ROBOT, True))

    # the left arm under whole-body control, through three targets around where it is
    show("wbEnableEffectorControl LArm", motion_service.wbEnableEffectorControl("LArm", True))
    start = motion_service.getPosition("LArm", motion.FRAME_ROBOT, True)
    for dx, dy, dz in ((0.04, 0.0, 0.04), (0.04, 0.03, 0.08), (0.0, 0.0, 0.0)):
        target = [start[0] + dx, start[1] + dy, start[2] + dz]
        show("wbSetEffectorControl LArm", motion_service.wbSetEffectorControl("LArm", target))
        time.sleep(2.0)
    show("wbEnableEffectorControl LArm off", motion_service.wbEnableEffectorControl("LArm", False))

    # the head: looking up and to the left, then ahead
    show("wbEnableEffectorControl Head", motion_service.wbEnableEffectorControl("Head", True))
    for target in ([0.0, -0.2, 0.3], [0.0, 0.0, 0.0]):
        show("wbSetEffectorControl Head", motion_service.wbSetEffectorControl("Head", target))
        time.sleep(1.5)
    show("wbEnableEffectorControl Head off", motion_service.wbEnableEffectorControl("Head", False))

    # the CoM over the left foot, the right, and back between them
    for leg in ("LLeg", "RLeg", "Legs"):
        show("wbGoToBalance " + leg, motion_service.wbGoToBalance(leg, 2.0))
        show("getCOM", motion_service.getCOM("Body", motion.FRAME_ROBOT, True))

    show("wbEnable off", motion_service.wbEnable(False))
    show("goToPosture", posture_service.goToPosture("StandInit", 0.5))
    show("rest", motion_service.rest())
    print(f"calls: {calls}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "tcp/127.0.0.1:7447")
