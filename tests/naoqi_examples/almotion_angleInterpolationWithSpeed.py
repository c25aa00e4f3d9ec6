"""From the angleInterpolationWithSpeed example: the left arm to a pose at 20 % of its maximum speed."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    names = ["LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll"]
    angles = [1.2, 0.3, -1.0, -0.6]
    motion_service.angleInterpolationWithSpeed(names, angles, 0.2)
    print("target:", angles)
    print("arm:", motion_service.getAngles(names, True))
    motion_service.angleInterpolationWithSpeed(names, [1.4, 0.2, -1.2, -0.5], 0.2)


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
