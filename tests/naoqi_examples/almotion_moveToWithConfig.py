"""From the move config example: moveTo with short steps (MaxStepX), the walk slower but arriving."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    start = motion_service.getRobotPosition(False)
    ok = motion_service.moveTo(0.15, 0.0, 0.0, [["MaxStepX", 0.02], ["StepHeight", 0.02]])
    end = motion_service.getRobotPosition(False)
    print("arrived:", ok)
    print("moved x:", end[0] - start[0])
    print("default MaxStepX:", dict(motion_service.getMoveConfig("Default"))["MaxStepX"])


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
