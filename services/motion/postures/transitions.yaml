# ALMotion's posture graph: which predefined postures goToPosture can reach from which.
#
# `interpolate`: groups of postures reached from each other by one whole-body joint
# interpolation (timed by the slowest joint at the requested speed); every posture is in one.
# `transitions`: keyframed moves from one posture to another, tuned on the simulated NAO
# (`python -m zenoqi.services.motion.postures.graph --film NAME` renders one). Joints are given for
# the left side (and the head); the right side mirrors them. A keyframe holds the joints it
# does not name; `posture: X` sends every joint to posture X. `t` is the keyframe's duration
# [s]: these moves are run at the speed they were tuned at, whatever the requested speed.
# `expect`: where the keyframe leaves the robot when it ends, as its tuning run on the simulator
# left it (`python -m zenoqi.services.motion.postures.graph --expect NAME` prints them): the trunk's
# inertial [AngleX, AngleY] and whether the feet carry the robot. goToPosture checks each one
# (within 0.7 rad of that attitude; the feet over 2.5 kg); a phase that ends elsewhere stops the
# move there, and the next try plans from the pose the robot is in.
interpolate:
  - [Stand, StandInit, StandZero, Crouch]
  - [Sit]
  - [SitRelax]
  - [LyingBack]
  - [LyingBelly]
  - [LyingLeft]
  - [LyingRight]
# where a plan may start but goToPosture does not go (NAOqi offers the eight others)
start_only: [LyingLeft, LyingRight]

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

  - name: SitUp
    from: SitRelax
    to: Sit
    # Legs first, hands still on the floor behind: straightening the knees lays the thighs
    # flat and brings the torso upright over the buttocks; only then do the arms come forward.
    # (Both at once, the hands leave while the torso still leans back, and it falls back.)
    keyframes:
      - {t: 1.5, joints: {LHipRoll: 0.637, LHipPitch: -1.53, LKneePitch: 0.0, LAnklePitch: 0.454}}
      - {t: 1.2, posture: Sit}

  - name: SitBack
    from: Sit
    to: SitRelax
    # Elbows bent so that the hands clear the floor, arms swung back, then the hands planted
    # behind and the knees drawn up.
    keyframes:
      - {t: 0.8, joints: {LShoulderPitch: 1.0, LShoulderRoll: 0.3, LElbowYaw: -1.5, LElbowRoll: -1.5}}
      - {t: 0.8, joints: {LShoulderPitch: 1.95}}
      - {t: 1.5, posture: SitRelax}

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

  - name: StandUpFromBelly
    from: LyingBelly
    to: Crouch
    # Found by a cross-entropy search on the simulator, in two halves (docs/POSTURES.md): a
    # push-up with the arms out to the sides that pikes the hips up onto forearms and feet; the
    # legs drawn in and splayed (HipYawPitch -1) into a frog squat on hands and feet, the CoM
    # 8 cm in front of the ankles; then arms swung forward while the knees open, the robot
    # drops onto its knees for an instant and rocks back onto its feet as the arms come
    # down, into Crouch. The rocking half was then searched again, scored over jittered copies.
    keyframes:
      - {t: 0.2, joints: {HeadPitch: -0.261, LAnklePitch: -0.281, LElbowRoll: -0.527, LElbowYaw: -0.947, LHipPitch: -0.17, LKneePitch: 0.095, LShoulderPitch: 0.785, LShoulderRoll: 1.013}, expect: {trunk: [-3.14, 1.39], feet: false}}
      - {t: 0.45, joints: {HeadPitch: -0.67, LAnklePitch: 0.017, LElbowRoll: -0.041, LElbowYaw: -2.0, LHipPitch: -1.005, LKneePitch: 0.252, LShoulderPitch: -0.276, LShoulderRoll: 1.3}, expect: {trunk: [-3.14, 1.05], feet: false}}
      - {t: 1.66, joints: {HeadPitch: -0.602, LAnklePitch: 0.235, LElbowRoll: -0.04, LElbowYaw: -1.782, LHipPitch: -1.244, LKneePitch: 0.158, LShoulderPitch: -0.742, LShoulderRoll: 0.064}, expect: {trunk: [3.12, 1.0], feet: false}}
      - {t: 1.0, joints: {}, expect: {trunk: [-3.14, 0.99], feet: false}}
      - {t: 0.63, joints: {HeadPitch: -0.467, LAnklePitch: -0.156, LElbowRoll: -0.361, LElbowYaw: -1.39, LHipPitch: -1.351, LHipRoll: 0.457, LHipYawPitch: -0.397, LKneePitch: 1.603, LShoulderPitch: -0.396, LShoulderRoll: 0.883}, expect: {trunk: [-3.12, 1.29], feet: false}}
      - {t: 1.03, joints: {HeadPitch: -0.441, LAnklePitch: -0.8, LElbowRoll: -0.187, LElbowYaw: -1.398, LHipPitch: -1.53, LHipRoll: 0.757, LHipYawPitch: -0.906, LKneePitch: 1.44, LShoulderPitch: -0.831, LShoulderRoll: 0.467}, expect: {trunk: [-3.14, 1.2], feet: false}}
      - {t: 0.54, joints: {HeadPitch: -0.566, LAnklePitch: -0.922, LElbowRoll: -0.155, LElbowYaw: 0.302, LHipPitch: -1.528, LHipRoll: 0.744, LHipYawPitch: -1.008, LKneePitch: 1.721, LShoulderPitch: 0.295, LShoulderRoll: -0.219}, expect: {trunk: [0.0, 0.87], feet: false}}
      - {t: 0.5, joints: {}, expect: {trunk: [-0.0, 0.76], feet: false}}
      - {t: 0.29, joints: {HeadPitch: -0.661, LAnklePitch: -0.865, LAnkleRoll: 0.048, LElbowRoll: -0.151, LElbowYaw: -1.298, LHipPitch: -1.456, LHipRoll: 0.699, LHipYawPitch: -0.781, LKneePitch: 1.784, LShoulderPitch: -0.402, LShoulderRoll: -0.31}, expect: {trunk: [-0.0, 1.08], feet: false}}
      - {t: 0.67, joints: {HeadPitch: -0.67, LAnklePitch: -1.091, LAnkleRoll: 0.074, LElbowRoll: -0.181, LElbowYaw: -1.149, LHipPitch: -1.36, LHipRoll: 0.784, LHipYawPitch: -0.934, LKneePitch: 1.938, LShoulderPitch: 1.495, LShoulderRoll: -0.114}, expect: {trunk: [-0.0, 0.91], feet: false}}
      - {t: 0.58, joints: {HeadPitch: -0.183, LAnklePitch: -0.863, LAnkleRoll: -0.139, LElbowRoll: -0.041, LElbowYaw: -1.025, LHipPitch: -1.359, LHipRoll: 0.748, LHipYawPitch: -0.284, LKneePitch: 2.11, LShoulderPitch: 0.5, LShoulderRoll: -0.101}, expect: {trunk: [0.0, 0.6], feet: true}}
      - {t: 1.5, posture: Crouch, expect: {trunk: [-0.0, 0.02], feet: true}}
      - {t: 0.5, joints: {}, expect: {trunk: [-0.01, -0.06], feet: true}}

  - name: RollOntoBelly
    from: LyingBack
    to: LyingBelly
    # Found by the same search as StandUpFromBelly: the left arm swung overhead, the left knee
    # drawn up and the head turned while the right leg stretches back; the robot rolls onto its
    # side, the left arm and leg swing across, and it rolls on onto its belly. Both sides are
    # named: this move is not symmetric.
    keyframes:
      - {t: 0.79, joints: {HeadYaw: -2.0, LElbowRoll: -0.374, LHipPitch: -0.853, LHipRoll: -0.306, LKneePitch: 1.376, LShoulderPitch: -2.0, LShoulderRoll: -0.032, RElbowRoll: 0.55, RHipPitch: 0.48, RHipRoll: 0.11, RKneePitch: 0.551, RShoulderPitch: 1.282, RShoulderRoll: 0.185}, expect: {trunk: [-1.56, -0.73], feet: false}}
      - {t: 0.76, joints: {HeadYaw: -0.675, LElbowRoll: -0.333, LHipPitch: -0.944, LHipRoll: -0.133, LKneePitch: 2.11, LShoulderPitch: 2.08, LShoulderRoll: 0.658, RElbowRoll: 0.722, RHipPitch: -0.423, RHipRoll: 0.29, RKneePitch: 0.076, RShoulderPitch: -0.269, RShoulderRoll: -0.633}, expect: {trunk: [-1.17, -1.45], feet: false}}
      - {t: 0.57, joints: {HeadYaw: 2.0, LElbowRoll: -0.522, LHipPitch: -0.577, LHipRoll: -0.221, LKneePitch: 0.284, LShoulderPitch: 0.199, LShoulderRoll: -0.178, RElbowRoll: 0.552, RHipPitch: 0.48, RHipRoll: 0.193, RKneePitch: 0.596, RShoulderPitch: 0.244, RShoulderRoll: 0.31}, expect: {trunk: [1.72, -0.66], feet: false}}
      - {t: 1.5, posture: LyingBelly, expect: {trunk: [1.64, 0.87], feet: false}}

  - name: LieBack
    from: Sit
    to: LyingBack
    # The forearms go behind and take the torso's weight while the hips open, in two steps,
    # so that the back lands slowly; the chin stays tucked so that the back of the head stays
    # off the floor; the head rests last.
    keyframes:
      - {t: 2.0, joints: {LHipPitch: -1.0, LShoulderPitch: 1.85, LShoulderRoll: 0.0, LElbowYaw: -0.95, LElbowRoll: -1.3, LKneePitch: 0.1, HeadPitch: 0.51}}
      - {t: 2.4, joints: {LHipPitch: -0.3, LShoulderRoll: 0.2, LElbowRoll: -0.9, LKneePitch: 0.0}}
      - {t: 1.8, posture: LyingBack, joints: {HeadPitch: 0.51}}
      - {t: 1.5, joints: {HeadPitch: 0.0}}

  - name: RollOntoBackFromLeft
    from: LyingLeft
    to: LyingBack
    # From a side, straightening the body is enough: with the limbs along it the robot cannot
    # stay on its side and rolls onto its back (tried on the simulator from both sides; onto
    # the belly it never went), from where RollOntoBelly and StandUpFromBelly take over.
    keyframes:
      - {t: 1.5, posture: LyingBack, expect: {trunk: [-1.35, 0.07], feet: false}}
      - {t: 0.8, joints: {}, expect: {trunk: [-1.72, -1.39], feet: false}}

  - name: RollOntoBackFromRight
    from: LyingRight
    to: LyingBack
    keyframes:
      - {t: 1.5, posture: LyingBack, expect: {trunk: [1.35, 0.08], feet: false}}
      - {t: 0.8, joints: {}, expect: {trunk: [1.72, -1.39], feet: false}}
