"""From the getPosition / getTransform / getCOM examples: where the effectors and the CoM are, in each frame."""
import sys

from zenoqi import connect, motion  # NAOqi: import qi; import motion


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)
    for name in ("Head", "LArm", "RArm", "LLeg", "RLeg", "Torso"):
        print(name + ":", motion_service.getPosition(name, motion.FRAME_ROBOT, True))
    T = motion_service.getTransform("LArm", motion.FRAME_TORSO, True)
    print("transform rows:", len(T))
    print("com:", motion_service.getCOM("Body", motion.FRAME_ROBOT, True))
    print("mass:", motion_service.getMass("Body"))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
