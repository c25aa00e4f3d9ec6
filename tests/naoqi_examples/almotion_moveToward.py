"""From the moveToward example: a normalised velocity with a move config, then a turn, then stop."""
import sys
import time

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    start = motion_service.getRobotPosition(False)
    motion_service.moveToward(0.5, 0.0, 0.0, [["Frequency", 1.0]])
    deadline = time.time() + 30.0
    while motion_service.getRobotPosition(False)[0] - start[0] < 0.06 and time.time() < deadline:
        time.sleep(0.1)
    motion_service.moveToward(0.0, 0.0, 0.5)
    deadline = time.time() + 30.0
    while motion_service.getRobotPosition(False)[2] - start[2] < 0.2 and time.time() < deadline:
        time.sleep(0.1)
    motion_service.stopMove()
    motion_service.waitUntilMoveIsFinished()
    end = motion_service.getRobotPosition(False)
    print("moved:", [end[0] - start[0], end[2] - start[2]])


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
