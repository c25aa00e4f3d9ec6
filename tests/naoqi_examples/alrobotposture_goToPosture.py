"""From the ALRobotPosture example: to Sit, to Stand, with the posture and family said after each."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    posture_service = session.service("ALRobotPosture")
    motion_service.wakeUp()
    print("postures:", posture_service.getPostureList())
    posture_service.goToPosture("Sit", 0.8)
    print("after Sit:", [posture_service.getPosture(), posture_service.getPostureFamily()])
    posture_service.goToPosture("StandInit", 0.5)
    print("after StandInit:", [posture_service.getPosture(), posture_service.getPostureFamily()])
    print("again:", posture_service.goToPosture("StandInit", 0.5))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
