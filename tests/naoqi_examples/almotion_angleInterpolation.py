"""From the angleInterpolation example: the head to a yaw of 1 rad in 1 s, then two keys back, absolute angles."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    motion_service.angleInterpolation("HeadYaw", 1.0, 1.0, True)
    print("yaw after first move:", motion_service.getAngles("HeadYaw", True)[0])
    names = ["HeadYaw", "HeadPitch"]
    angleLists = [[0.5, 0.0], [-0.2, 0.0]]
    timeLists = [[1.0, 2.0], [1.0, 2.0]]
    motion_service.angleInterpolation(names, angleLists, timeLists, True)
    print("head at the end:", motion_service.getAngles(names, True))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
