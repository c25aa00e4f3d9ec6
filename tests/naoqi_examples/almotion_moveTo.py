"""From the moveTo example: 20 cm forward, then where the robot says it is."""
import math
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    initRobotPosition = motion_service.getRobotPosition(False)
    motion_service.moveTo(0.2, 0.0, 0.0)
    endRobotPosition = motion_service.getRobotPosition(False)
    dx = endRobotPosition[0] - initRobotPosition[0]
    dy = endRobotPosition[1] - initRobotPosition[1]
    print("robot move:", [math.cos(initRobotPosition[2]) * dx + math.sin(initRobotPosition[2]) * dy,
                          -math.sin(initRobotPosition[2]) * dx + math.cos(initRobotPosition[2]) * dy])


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
