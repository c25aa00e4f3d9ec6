"""From the robot position example: where the walk will end, asked while walking, against where it did."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    task = motion_service.post.moveTo(0.2, 0.0, 0.0)
    while not motion_service.moveIsActive():
        motion_service.wait(task, 50)
    nextPosition = motion_service.getNextRobotPosition()
    motion_service.wait(task, 0)
    print("next:", nextPosition)
    print("reached:", motion_service.getRobotPosition(True))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
