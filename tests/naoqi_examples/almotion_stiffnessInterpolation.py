"""From the stiffnessInterpolation example: the head's stiffness down to 0.2 and back up to 1.0 over time."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    motion_service.stiffnessInterpolation("Head", [0.2, 1.0], [0.5, 1.0])
    print("head stiffnesses:", motion_service.getStiffnesses("Head"))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
