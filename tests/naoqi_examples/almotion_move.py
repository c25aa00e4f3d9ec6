"""From the move example: a velocity command, the walk running for a few seconds, then stopped."""
import sys
import time

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    start = motion_service.getRobotPosition(False)
    motion_service.move(0.1, 0.0, 0.0)
    deadline = time.time() + 30.0  # walk until 5 cm are behind (on a slow simulator, 3 s are not)
    while motion_service.getRobotPosition(False)[0] - start[0] < 0.05 and time.time() < deadline:
        time.sleep(0.1)
    print("velocity:", motion_service.getRobotVelocity())
    motion_service.stopMove()
    motion_service.waitUntilMoveIsFinished()
    end = motion_service.getRobotPosition(False)
    print("moved x:", end[0] - start[0])
    print("active:", motion_service.moveIsActive())


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
