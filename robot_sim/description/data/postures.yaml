# Joint angles [rad] of NAOqi's predefined postures and of the patent's Fig. 9 postures, with
# the torso attitude [roll, pitch] [rad] the robot is dropped in before it settles at rest.
# Joints not named are 0. Arms are symmetric: R* mirror L* (roll and yaw change sign).
arms_down: &arms_down {LShoulderPitch: 1.45, LShoulderRoll: 0.15, LElbowYaw: -1.2, LElbowRoll: -0.5, LWristYaw: 0.0}
postures:
  StandInit:
    family: Standing
    torso: [0.0, 0.0]
    joints: {<<: *arms_down, LShoulderPitch: 1.4, LShoulderRoll: 0.25, LElbowYaw: -1.39, LElbowRoll: -1.0,
             LHipPitch: -0.45, LKneePitch: 0.70, LAnklePitch: -0.35}
  Stand:
    family: Standing
    torso: [0.0, 0.0]
    joints: {<<: *arms_down, LHipPitch: -0.17, LKneePitch: 0.30, LAnklePitch: -0.15}
  StandZero:
    family: Standing
    torso: [0.0, 0.0]
    joints: {}
  Crouch:
    family: Crouching
    torso: [0.0, 0.0]
    joints: {LShoulderPitch: 0.9, LShoulderRoll: 0.1, LElbowYaw: -1.2, LElbowRoll: -1.0,
             LHipPitch: -0.85, LKneePitch: 2.11, LAnklePitch: -1.18}
  Frog:
    family: Sitting
    torso: [-0.062, -0.131]
    joints: {LShoulderPitch: 0.889, LShoulderRoll: 0.802, LElbowYaw: -1.488, LElbowRoll: -0.467, LHipYawPitch: -0.306, LHipRoll: -0.66, LHipPitch: -1.173, LKneePitch: 2.11, LAnklePitch: -0.837, LAnkleRoll: 0.343}
  Knee:
    family: Kneeling
    torso: [-0.04, 0.093]
    joints: {LShoulderPitch: 2.069, LShoulderRoll: 0.178, LElbowYaw: -0.637, LElbowRoll: -0.25, LWristYaw: -0.146, LHipPitch: 0.093, LKneePitch: 1.608, LAnklePitch: 0.819}
  Sit:
    # the patent's "sitting with arms in front": legs stretched and apart, hands forward
    family: Sitting
    torso: [0.0, -0.045]
    joints: {LShoulderPitch: 1.017, LShoulderRoll: -0.208, LElbowYaw: -0.134, LElbowRoll: -0.04,
             LHipRoll: 0.637, LHipPitch: -1.53, LKneePitch: 0.0, LAnklePitch: 0.454}
  SitRelax:
    family: Sitting
    torso: [0.043, -0.435]
    joints: {LShoulderPitch: 1.903, LShoulderRoll: 0.104, LElbowYaw: -1.147, LElbowRoll: -0.0349, LHipPitch: -1.535, LKneePitch: 0.639, LAnklePitch: -0.461, LHipRoll: 0.002}
  LyingBack:
    family: LyingBack
    torso: [0.0, -1.5708]
    joints: {<<: *arms_down, LShoulderPitch: 1.6}
  LyingBelly:
    family: LyingBelly
    torso: [0.0, 1.5708]
    joints: {<<: *arms_down, LShoulderPitch: 1.6, LShoulderRoll: 0.3}
  LyingLeft:
    family: LyingLeft
    torso: [-1.539, -0.28]
    joints: {LShoulderPitch: -0.685, LShoulderRoll: 0.422, LElbowYaw: -0.977, LElbowRoll: -0.039, LWristYaw: 0.173, LHipPitch: 1.723, LKneePitch: 0.528}
  LyingRight:
    family: LyingRight
    mirror_of: LyingLeft
