"""From the setAngles example: a non-blocking head turn at 10 % of the maximum speed, the script waiting meanwhile."""
import sys
import time

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    motion_service.setAngles("HeadYaw", 0.5, 0.1)
    print("returned at once, yaw:", motion_service.getAngles("HeadYaw", True)[0])
    deadline = time.time() + 20.0
    while abs(motion_service.getAngles("HeadYaw", True)[0] - 0.5) > 0.03 and time.time() < deadline:
        time.sleep(0.1)
    print("yaw after waiting:", motion_service.getAngles("HeadYaw", True)[0])
    motion_service.angleInterpolation("HeadYaw", 0.0, 1.0, True)


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
