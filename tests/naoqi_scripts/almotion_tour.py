"""An ALMotion / ALRobotPosture script written as NAOqi users and nao_driver write them.

It runs unchanged on NAOqi but for the two marked lines (the import and the connect). Every
call prints what it returned; the script ends with the number of calls made.
Usage: python almotion_tour.py tcp/127.0.0.1:7447
"""
import sys
import time

from zenoqi import connect, motion  # NAOqi: import qi; import motion

calls = 0


def show(what, value=None):
    global calls
    calls += 1
    print(f"{what}: {value!r}"[:160])
    return value


def main(url):
    session = connect(url)  # NAOqi: session = qi.Session(); session.connect("tcp://" + ip + ":9559")
    motion_service = session.service("ALMotion")
    posture_service = session.service("ALRobotPosture")

    # waking up, and what the robot is
    show("wakeUp", motion_service.wakeUp())
    show("goToPosture", posture_service.goToPosture("StandInit", 0.5))
    show("getPosture", posture_service.getPosture())
    show("getJointNames", motion_service.getJointNames("Body"))
    show("getSensorNames", motion_service.getSensorNames())
    show("getRobotConfig", motion_service.getRobotConfig())

    # where the effectors are, in each space, measured and commanded
    for effector in ("Head", "LArm", "RLeg", "Torso"):
        show("getPosition " + effector, motion_service.getPosition(effector, motion.FRAME_ROBOT, True))
    show("getPosition world", motion_service.getPosition("LArm", motion.FRAME_WORLD, False))
    show("getTransform", motion_service.getTransform("RArm", motion.FRAME_TORSO, True))
    show("getCOM world", motion_service.getCOM("Body", motion.FRAME_WORLD, True))

    # joints, the NAOqi ways
    show("getBodyNames", motion_service.getBodyNames("LArm"))
    show("getLimits", motion_service.getLimits("HeadYaw"))
    show("getMass", motion_service.getMass("Body"))
    show("getMotionCycleTime", motion_service.getMotionCycleTime())
    show("setStiffnesses", motion_service.setStiffnesses("Head", 1.0))
    show("getStiffnesses", motion_service.getStiffnesses("Head"))
    show("stiffnessInterpolation", motion_service.stiffnessInterpolation("LArm", 1.0, 0.5))
    show("setAngles", motion_service.setAngles("HeadYaw", 0.3, 0.2))
    show("changeAngles", motion_service.changeAngles("HeadYaw", -0.3, 0.2))
    show("angleInterpolationWithSpeed", motion_service.angleInterpolationWithSpeed("HeadPitch", 0.1, 0.3))
    show("angleInterpolationBezier", motion_service.angleInterpolationBezier(
        ["HeadYaw"], [[1.0, 2.0]], [[[0.4, [3, -0.3, 0.0], [3, 0.3, 0.0]], [0.0, [3, -0.3, 0.0], [3, 0.3, 0.0]]]]))
    show("getAngles", motion_service.getAngles("Head", True))
    show("openHand", motion_service.openHand("LHand"))
    show("closeHand", motion_service.closeHand("LHand"))
    show("updateTrackerTarget", motion_service.updateTrackerTarget(0.1, 0.2, 0, False))
    time.sleep(1.0)
    show("isCollision", motion_service.isCollision("Arms"))
    show("setCollisionProtectionEnabled", motion_service.setCollisionProtectionEnabled("Arms", True))
    show("getCollisionProtectionEnabled", motion_service.getCollisionProtectionEnabled("Arms"))
    show("getSummary", motion_service.getSummary())

    # postures, the NAOqi ways
    show("getPostureList", posture_service.getPostureList())
    show("getPostureFamily", posture_service.getPostureFamily())
    show("getPostureFamilyList", posture_service.getPostureFamilyList())
    show("setMaxTryNumber", posture_service.setMaxTryNumber(3))
    show("applyPosture", posture_service.applyPosture("StandInit", 0.5))

    # idle control and the reflexes' switches
    show("setBreathConfig", motion_service.setBreathConfig([["Bpm", 15.0], ["Amplitude", 0.3]]))
    show("getBreathConfig", motion_service.getBreathConfig())
    show("setBreathEnabled", motion_service.setBreathEnabled("Arms", True))
    time.sleep(2.0)
    show("getBreathEnabled", motion_service.getBreathEnabled("Arms"))
    show("setBreathEnabled", motion_service.setBreathEnabled("Arms", False))
    show("setIdlePostureEnabled", motion_service.setIdlePostureEnabled("Head", True))
    show("getIdlePostureEnabled", motion_service.getIdlePostureEnabled("Head"))
    show("setIdlePostureEnabled", motion_service.setIdlePostureEnabled("Head", False))
    show("setSmartStiffnessEnabled", motion_service.setSmartStiffnessEnabled(False))
    show("getSmartStiffnessEnabled", motion_service.getSmartStiffnessEnabled())
    show("setEnableNotifications", motion_service.setEnableNotifications(True))
    show("areNotificationsEnabled", motion_service.areNotificationsEnabled())
    show("setMotionConfig", motion_service.setMotionConfig([["ENABLE_FOOT_CONTACT_PROTECTION", True]]))
    show("getFallManagerEnabled", motion_service.getFallManagerEnabled())
    show("setFallManagerEnabled", motion_service.setFallManagerEnabled(True))

    # Cartesian control of the arms
    left = motion_service.getPosition("LArm", motion.FRAME_TORSO, False)
    up = list(left)
    up[2] += 0.03
    show("setPositions", motion_service.setPositions("LArm", motion.FRAME_TORSO, up, 0.3, motion.AXIS_MASK_VEL))
    time.sleep(1.0)
    paths = []
    for arm in ("LArm", "RArm"):
        p = motion_service.getPosition(arm, motion.FRAME_ROBOT, False)
        a, b = list(p), list(p)
        a[2] -= 0.02
        b[0] += 0.01
        paths.append([a, b])
    show("positionInterpolations", motion_service.positionInterpolations(
        ["LArm", "RArm"], motion.FRAME_ROBOT, paths, motion.AXIS_MASK_VEL, [[1.0, 2.0], [1.0, 2.0]]))
    transform = motion_service.getTransform("LArm", motion.FRAME_TORSO, False)
    transform[11] -= 0.03  # 3 cm down: the z of the row-major 4x4
    show("transformInterpolations", motion_service.transformInterpolations(
        "LArm", motion.FRAME_TORSO, [transform], motion.AXIS_MASK_VEL, [1.5]))
    show("setTransforms", motion_service.setTransforms("LArm", motion.FRAME_TORSO, transform, 0.3,
                                                       motion.AXIS_MASK_VEL))
    time.sleep(1.0)
    show("changePosition", motion_service.changePosition("RArm", motion.FRAME_TORSO, [0.0, 0.0, 0.02, 0.0, 0.0, 0.0],
                                                         0.3, motion.AXIS_MASK_VEL))
    time.sleep(1.0)
    down = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -0.02, 0, 0, 0, 1]  # 2 cm down, applied before the pose
    show("changeTransform", motion_service.changeTransform("RArm", motion.FRAME_TORSO, down, 0.3,
                                                           motion.AXIS_MASK_VEL))
    time.sleep(1.0)
    show("positionInterpolation", motion_service.positionInterpolation(
        "Torso", motion.FRAME_ROBOT, [0.0, 0.0, -0.01, 0.0, 0.0, 0.0], motion.AXIS_MASK_ALL, 1.0, False))
    show("transformInterpolation", motion_service.transformInterpolation(
        "Torso", motion.FRAME_ROBOT, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.01, 0, 0, 0, 1], motion.AXIS_MASK_ALL, 1.0,
        False))

    # the walk, with a move config
    show("moveInit", motion_service.moveInit())
    show("setMoveArmsEnabled", motion_service.setMoveArmsEnabled(False, False))
    show("getMoveArmsEnabled", motion_service.getMoveArmsEnabled("Arms"))
    show("getMoveConfig", motion_service.getMoveConfig("Max"))
    show("moveTo", motion_service.moveTo(0.1, 0.0, 0.0, [["MaxStepX", 0.03], ["StepHeight", 0.02]]))
    show("moveTo controlPoints", motion_service.moveTo([[0.05, 0.0, 0.0], [0.05, 0.0, 0.2]]))
    show("setFootSteps", motion_service.setFootSteps(["LLeg", "RLeg"], [[0.03, 0.1, 0.0], [0.03, -0.1, 0.0]],
                                                      [0.6, 1.2], True))
    show("waitUntilMoveIsFinished", motion_service.waitUntilMoveIsFinished())
    show("setFootStepsWithSpeed", motion_service.setFootStepsWithSpeed(["LLeg", "RLeg"],
                                                                        [[0.03, 0.1, 0.0], [0.03, -0.1, 0.0]],
                                                                        [0.8, 0.8], True))
    show("waitUntilMoveIsFinished", motion_service.waitUntilMoveIsFinished())
    show("moveAlong", motion_service.moveAlong(["Holonomic", ["Line", [0.05, 0.0]], 0.0, 2.0]))
    show("move", motion_service.move(0.05, 0.0, 0.0, [["MaxStepFrequency", 0.8]]))
    time.sleep(1.0)
    show("getRobotVelocity", motion_service.getRobotVelocity())
    show("getNextRobotPosition", motion_service.getNextRobotPosition())
    show("getFootSteps", motion_service.getFootSteps())
    show("getTaskList", motion_service.getTaskList())
    show("areResourcesAvailable", motion_service.areResourcesAvailable(["LLeg"]))
    show("moveToward", motion_service.moveToward(0.5, 0.0, 0.0, [["Frequency", 1.0]]))
    time.sleep(1.0)
    show("killMove", motion_service.killMove())
    show("waitUntilMoveIsFinished", motion_service.waitUntilMoveIsFinished())
    # NAOqi 1.x names still found in old scripts
    show("walkInit", motion_service.walkInit())
    show("setWalkTargetVelocity", motion_service.setWalkTargetVelocity(0.5, 0.0, 0.0, 1.0))
    time.sleep(0.5)
    show("walkIsActive", motion_service.walkIsActive())
    show("stopWalk", motion_service.stopWalk())
    show("waitUntilWalkIsFinished", motion_service.waitUntilWalkIsFinished())
    show("walkTo", motion_service.walkTo(0.05, 0.0, 0.0))
    show("getWalkArmsEnabled", motion_service.getWalkArmsEnabled())
    show("setWalkArmsEnabled", motion_service.setWalkArmsEnabled(False, False))
    show("killWalk", motion_service.killWalk())
    show("getRobotPosition", motion_service.getRobotPosition(True))
    show("killTasksUsingResources", motion_service.killTasksUsingResources(["LLeg"]))

    # tasks: one posted, listed and killed; then everything
    motion_service.post.angleInterpolation("HeadYaw", 0.5, 3.0, True)
    time.sleep(0.5)
    tasks = show("getTaskList", motion_service.getTaskList())
    head = [t for t in tasks if "HeadYaw/Position" in t[4]]  # [name, motion id, broker id, priority, resources, ...]
    show("killTask", motion_service.killTask(head[0][1]) if head else None)
    show("killAll", motion_service.killAll())

    # switches NAOqi has and what they say here
    show("setPushRecoveryEnabled", motion_service.setPushRecoveryEnabled(False))
    show("getPushRecoveryEnabled", motion_service.getPushRecoveryEnabled())
    show("setExternalCollisionProtectionEnabled", motion_service.setExternalCollisionProtectionEnabled("All", False))
    show("getExternalCollisionProtectionEnabled", motion_service.getExternalCollisionProtectionEnabled("All"))

    show("getSupportPolygon", motion_service.getSupportPolygon(motion.FRAME_ROBOT, True))
    show("rest", motion_service.rest())
    show("robotIsWakeUp", motion_service.robotIsWakeUp())
    print(f"calls: {calls}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "tcp/127.0.0.1:7447")
