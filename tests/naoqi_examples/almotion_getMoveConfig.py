"""From the move config example: the walk's default, minimum and maximum settings."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    for which in ("Default", "Min", "Max"):
        config = dict(motion_service.getMoveConfig(which))
        print(which + ":", [config["MaxStepX"], config["MaxStepY"], config["MaxStepFrequency"], config["StepHeight"]])


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
