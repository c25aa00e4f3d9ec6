"""From the cartesianArm2 example: both arms at once, each to its own target."""
import sys

from zenoqi import connect, motion  # NAOqi: import qi; import motion


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)
    frame = motion.FRAME_TORSO
    effectors = ["LArm", "RArm"]
    targets = []
    for effector, dy in zip(effectors, (0.03, -0.03)):
        p = motion_service.getPosition(effector, frame, False)
        targets.append([p[0] + 0.02, p[1] + dy, p[2] + 0.03, p[3], p[4], p[5]])
    motion_service.positionInterpolations(effectors, frame, targets, [motion.AXIS_MASK_VEL] * 2, [1.5, 1.5])
    for effector, target in zip(effectors, targets):
        got = motion_service.getPosition(effector, frame, True)
        print(effector + " off by:", max(abs(a - b) for a, b in zip(got[:3], target[:3])))
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
