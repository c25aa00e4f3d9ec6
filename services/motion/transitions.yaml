# ALMotion's posture graph: which predefined postures goToPosture can reach from which.
#
# `interpolate`: groups of postures reached from each other by one whole-body joint
# interpolation (timed by the slowest joint at the requested speed); every posture is in one.
# `transitions`: keyframed moves from one posture to another, tuned on the simulated NAO
# (`python -m services.motion.posture_graph --film NAME` renders one). Joints are given for
# the left side (and the head); the right side mirrors them. A keyframe holds the joints it
# does not name; `posture: X` sends every joint to posture X. `t` is the keyframe's duration
# [s]: these moves are run at the speed they were tuned at, whatever the requested speed.
interpolate:
  - [Stand, StandInit, StandZero, Crouch]
  - [Sit, SitRelax]
  - [LyingBack]
  - [LyingBelly]

transitions:
  - name: SitDown
    from: Crouch
    to: SitRelax
    # The patent's Fig. 1e. From the deepest crouch the robot cannot lower its buttocks with
    # its feet flat under its centre of mass (they stay 10 cm up), so: arms back, lean back
    # while the hips close, then straighten the knees at once. The feet slide forward, the
    # buttocks drop the last centimetres and the forearms brake the motion behind.
    keyframes:
      - {t: 1.0, joints: {LShoulderPitch: 2.07, LShoulderRoll: 0.15, LElbowRoll: -0.04, LElbowYaw: -1.2, LWristYaw: 0.0}}
      - {t: 2.9, joints: {LAnklePitch: -0.66, LHipPitch: -1.52}}
      - {t: 0.4, joints: {LKneePitch: 0.0, LAnklePitch: 0.35, LHipPitch: -1.53, LShoulderPitch: 2.04, LElbowRoll: -0.07}}
      - {t: 2.0, joints: {}}
      - {t: 2.0, posture: SitRelax}

  - name: LieDownBelly
    from: Crouch
    to: LyingBelly
    # Lean forward onto straight arms (hands and feet on the floor), head back, stretch the
    # legs, bend the elbows to let the chest down, then the arms along the body.
    keyframes:
      - {t: 1.0, joints: {LShoulderPitch: 0.3, LShoulderRoll: 0.1, LElbowRoll: -0.05, LElbowYaw: -1.2, LHipPitch: -1.53, HeadPitch: -0.67}}
      - {t: 1.0, joints: {}}
      - {t: 1.5, joints: {LKneePitch: 0.3, LHipPitch: -0.3, LAnklePitch: 0.5}}
      - {t: 1.5, joints: {LElbowRoll: -1.3, LShoulderRoll: 0.5}}
      - {t: 1.5, joints: {LKneePitch: 0.0, LHipPitch: 0.0}}
      - {t: 1.5, posture: LyingBelly, joints: {HeadPitch: -0.67}}
      - {t: 1.0, joints: {HeadPitch: 0.0}}

  - name: LieBack
    from: Sit
    to: LyingBack
    # Hips open and the elbows bend behind while the torso goes down on its back, the chin
    # tucked so that the back of the head stays off the floor; the head rests last.
    keyframes:
      - {t: 2.0, joints: {LHipPitch: -0.8, LShoulderPitch: 2.0, LElbowRoll: -1.0, HeadPitch: 0.5}}
      - {t: 2.0, posture: LyingBack, joints: {HeadPitch: 0.5}}
      - {t: 1.0, joints: {HeadPitch: 0.0}}
