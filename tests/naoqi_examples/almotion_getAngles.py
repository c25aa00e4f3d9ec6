"""From the getAngles example: the body's commanded and measured angles, joint by joint."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    names = motion_service.getBodyNames("Body")
    commanded = motion_service.getAngles(names, False)
    sensed = motion_service.getAngles(names, True)
    print("joints:", len(names))
    print("largest error:", max(abs(c - s) for c, s in zip(commanded, sensed)))
    print("limits:", len(motion_service.getLimits("Body")))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
