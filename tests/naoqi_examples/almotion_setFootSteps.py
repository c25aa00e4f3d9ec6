"""From the setFootSteps example: two steps given one by one, each foot 4 cm ahead of the other."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    start = motion_service.getRobotPosition(False)
    legName = ["LLeg", "RLeg"]
    footSteps = [[0.04, 0.1, 0.0], [0.04, -0.1, 0.0]]
    timeList = [0.6, 1.2]
    motion_service.setFootSteps(legName, footSteps, timeList, False)
    motion_service.waitUntilMoveIsFinished()
    end = motion_service.getRobotPosition(False)
    print("moved x:", end[0] - start[0])


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
