"""From the transformInterpolations example: the right arm's hand moved by a transform, 3 cm up, position only."""
import sys

from zenoqi import connect, motion  # NAOqi: import qi; import motion


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)
    frame = motion.FRAME_TORSO
    T = motion_service.getTransform("RArm", frame, False)
    T[11] += 0.03
    motion_service.transformInterpolations("RArm", frame, [T], motion.AXIS_MASK_VEL, [1.5])
    got = motion_service.getTransform("RArm", frame, True)
    print("height off by:", abs(got[11] - T[11]))
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
