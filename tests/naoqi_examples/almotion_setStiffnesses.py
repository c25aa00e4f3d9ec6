"""From the setStiffnesses example: the head's stiffness set, then read back a moment later."""
import sys
import time

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    motion_service.setStiffnesses("Head", 0.6)
    deadline = time.time() + 10.0  # applied on the next cycles
    while motion_service.getStiffnesses("Head")[0] != 0.6 and time.time() < deadline:
        time.sleep(0.05)
    print("head stiffnesses:", motion_service.getStiffnesses("Head"))
    motion_service.setStiffnesses(["HeadYaw", "HeadPitch"], [1.0, 1.0])
    deadline = time.time() + 10.0
    while motion_service.getStiffnesses("Head") != [1.0, 1.0] and time.time() < deadline:
        time.sleep(0.05)
    print("head stiffnesses after:", motion_service.getStiffnesses("Head"))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
