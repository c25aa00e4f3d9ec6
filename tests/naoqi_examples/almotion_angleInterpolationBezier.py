"""From the angleInterpolationBezier example: HeadYaw through two keys given with their Bezier handles."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    names = ["HeadYaw"]
    times = [[1.0, 2.0]]
    keys = [[[0.6, [3, -0.3, 0.0], [3, 0.3, 0.0]], [0.0, [3, -0.3, 0.0], [3, 0.3, 0.0]]]]
    motion_service.angleInterpolationBezier(names, times, keys)
    print("yaw at the end:", motion_service.getAngles("HeadYaw", True)[0])


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
