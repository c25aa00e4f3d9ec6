"""From the post examples: a walk posted, a loop that runs while wait says the call still runs, then the result."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    taskId = motion_service.post.moveTo(0.1, 0.0, 0.0)
    loops = 0
    while motion_service.wait(taskId, 100):
        loops += 1
    print("loops while walking:", loops)
    print("running:", motion_service.isRunning(taskId))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
