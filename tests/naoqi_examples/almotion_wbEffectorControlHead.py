"""From the whole-body head example: the balancer on, the head turned by whole-body control, then off."""
import sys
import time

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)
    motion_service.wbEnable(True)
    motion_service.wbFootState("Fixed", "Legs")
    motion_service.wbEnableBalanceConstraint(True, "Legs")
    motion_service.wbEnableEffectorControl("Head", True)
    motion_service.wbSetEffectorControl("Head", [0.0, 0.0, 0.4])
    deadline = time.time() + 30.0
    while motion_service.getAngles("HeadYaw", True)[0] < 0.3 and time.time() < deadline:
        time.sleep(0.1)
    print("head yaw:", motion_service.getAngles("HeadYaw", True)[0])
    motion_service.wbEnableEffectorControl("Head", False)
    motion_service.wbEnable(False)
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)
    print("fall manager:", motion_service.getFallManagerState()["state"])


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
