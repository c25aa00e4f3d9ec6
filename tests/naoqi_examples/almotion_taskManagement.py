"""From the motion task examples: a slow head move posted, listed with getTaskList, killed through
its resources; then one posted and stopped."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    motion_service = session.service("ALMotion")
    motion_service.wakeUp()
    motion_service.angleInterpolation(["HeadYaw", "HeadPitch"], [0.0, 0.0], [1.0, 1.0], True)
    taskId = motion_service.post.angleInterpolation("HeadYaw", 1.2, 4.0, True)
    while not [t for t in motion_service.getTaskList() if t[2] == taskId]:
        motion_service.wait(taskId, 50)
    print("listed:", [t[0] for t in motion_service.getTaskList() if t[2] == taskId])
    print("available:", motion_service.areResourcesAvailable(["HeadYaw"]))
    motion_service.killTasksUsingResources(["HeadYaw"])
    print("still running:", motion_service.wait(taskId, 2000))
    print("available after:", motion_service.areResourcesAvailable(["HeadYaw"]))
    taskId = motion_service.post.angleInterpolation("HeadYaw", -1.2, 4.0, True)
    motion_service.stop(taskId)
    print("running after stop:", motion_service.wait(taskId, 2000))
    print("yaw:", motion_service.getAngles("HeadYaw", True)[0])
    motion_service.angleInterpolation("HeadYaw", 0.0, 1.0, True)


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
