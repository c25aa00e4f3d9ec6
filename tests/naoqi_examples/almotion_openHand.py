"""From the openHand / closeHand example: the left hand opened, then closed."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    motion_service.openHand("LHand")
    print("open:", motion_service.getAngles("LHand", True)[0])
    motion_service.closeHand("LHand")
    print("closed:", motion_service.getAngles("LHand", True)[0])


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
