"""From the changeAngles example: the head turned by 0.25 rad, twice, relative to where it is."""
import sys
import time

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    motion_service.angleInterpolation("HeadYaw", 0.0, 1.0, True)
    for _ in range(2):
        goal = motion_service.getAngles("HeadYaw", True)[0] + 0.25
        motion_service.changeAngles("HeadYaw", 0.25, 0.2)
        deadline = time.time() + 20.0
        while abs(motion_service.getAngles("HeadYaw", True)[0] - goal) > 0.03 and time.time() < deadline:
            time.sleep(0.1)
    print("yaw after two changes:", motion_service.getAngles("HeadYaw", True)[0])
    motion_service.angleInterpolation("HeadYaw", 0.0, 1.0, True)


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
