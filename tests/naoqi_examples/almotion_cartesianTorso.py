"""From the cartesianTorso example: the torso 3 cm down and back over fixed feet."""
import sys

from zenoqi import connect, motion  # NAOqi: import qi; import motion


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    session.service("ALRobotPosture").goToPosture("StandInit", 0.5)
    frame = motion.FRAME_ROBOT
    start = motion_service.getPosition("Torso", frame, False)
    down = list(start)
    down[2] -= 0.03
    motion_service.positionInterpolations("Torso", frame, [down, start], motion.AXIS_MASK_ALL, [2.0, 4.0])
    print("torso height went down to:", down[2])
    print("torso back to:", motion_service.getPosition("Torso", frame, True)[2] - start[2])
    print("fall manager:", motion_service.getFallManagerState()["state"])


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
