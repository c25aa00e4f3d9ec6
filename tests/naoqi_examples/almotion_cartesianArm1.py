"""From the cartesianArm1 example: the left arm's hand along a path in FRAME_TORSO, position axes only."""
import sys

from zenoqi import connect, motion  # NAOqi: import qi; import motion


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)
    effector = "LArm"
    frame = motion.FRAME_TORSO
    axisMask = motion.AXIS_MASK_VEL
    useSensorValues = False
    current = motion_service.getPosition(effector, frame, useSensorValues)
    targetPos = list(current)
    targetPos[1] += 0.03
    targetPos[2] += 0.04
    motion_service.positionInterpolations(effector, frame, [targetPos, current], axisMask, [1.0, 2.0])
    final = motion_service.getPosition(effector, frame, useSensorValues)
    print("back at the start:", max(abs(a - b) for a, b in zip(final[:3], current[:3])))
    motion_service.positionInterpolations(effector, frame, targetPos, axisMask, 1.0)
    there = motion_service.getPosition(effector, frame, True)
    print("at the target:", max(abs(a - b) for a, b in zip(there[:3], targetPos[:3])))
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
