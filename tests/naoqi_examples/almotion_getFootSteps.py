"""From the getFootSteps example: while walking, the feet now, the steps that can no longer change
and those that can."""
import sys
import time

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    motion_service.moveTo(0.02, 0.0, 0.0)
    motion_service.move(0.1, 0.0, 0.0)
    footSteps = motion_service.getFootSteps()
    deadline = time.time() + 30.0
    while not footSteps[2] and time.time() < deadline:  # the walk's first steps planned
        time.sleep(0.1)
        footSteps = motion_service.getFootSteps()
    motion_service.stopMove()
    motion_service.waitUntilMoveIsFinished()
    print("parts:", len(footSteps))
    print("feet now:", footSteps[0])
    print("steps that cannot change:", len(footSteps[1]))
    print("steps that can:", len(footSteps[2]))
    print("legs:", sorted({s[0] for s in footSteps[1] + footSteps[2]}))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
