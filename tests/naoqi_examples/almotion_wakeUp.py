"""From the wakeUp / rest example: the robot wakes (stiff, standing), then rests (crouched, limp)."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    print("awake:", motion_service.robotIsWakeUp())
    print("stiffness after wakeUp:", min(motion_service.getStiffnesses("Body")))
    motion_service.rest()
    print("awake after rest:", motion_service.robotIsWakeUp())
    print("stiffness after rest:", max(motion_service.getStiffnesses("Body")))
    motion_service.wakeUp()


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
