# Reference postures of ALRobotPose, recorded from the simulated NAO at rest: each posture,
# then 16 variants set a little off (joints N(0, 0.05), torso N(0, 0.03) rad, seed 100) and settled.
# Then 12 with the head and arms anywhere in their range (seed 101), moved there
# and settled.
# Regenerate with: python -m zenoqi.services.robotpose.references
references:
- name: StandInit
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0245, LHipRoll: -0.0031, LHipPitch: -0.468, LKneePitch: 0.7014, LAnklePitch: -0.3766, LAnkleRoll: 0.0009, RHipRoll: 0.0031, RHipPitch: -0.4679, RKneePitch: 0.7013, RAnklePitch: -0.3765, RAnkleRoll: -0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0001, AngleY: 0.1608}
- name: StandInit#1
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0231, LHipRoll: 0.0307, LHipPitch: -0.4242, LKneePitch: 0.7975, LAnklePitch: -0.4231, LAnkleRoll: 0.0014, RHipRoll: -0.0404, RHipPitch: -0.4231, RKneePitch: 0.7057, RAnklePitch: -0.3384, RAnkleRoll: 0.0561}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0306, AngleY: 0.0357}
- name: StandInit#2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0032, LHipRoll: 0.0143, LHipPitch: -0.4158, LKneePitch: 0.6856, LAnklePitch: -0.3635, LAnkleRoll: -0.0205, RHipRoll: 0.0115, RHipPitch: -0.5103, RKneePitch: 0.6877, RAnklePitch: -0.2686, RAnkleRoll: -0.0094}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0035, AngleY: 0.0897}
- name: StandInit#3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0762, LHipRoll: -0.0917, LHipPitch: -0.4705, LKneePitch: 0.7679, LAnklePitch: -0.319, LAnkleRoll: -0.0233, RHipRoll: -0.0025, RHipPitch: -0.436, RKneePitch: 0.78, RAnklePitch: -0.372, RAnkleRoll: -0.0287}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0302, AngleY: 0.0786}
- name: StandInit#4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.1193, LHipRoll: 0.002, LHipPitch: -0.4964, LKneePitch: 0.7437, LAnklePitch: -0.4765, LAnkleRoll: 0.0213, RHipRoll: -0.0362, RHipPitch: -0.4723, RKneePitch: 0.6373, RAnklePitch: -0.3881, RAnkleRoll: 0.0474}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.049, AngleY: 0.3123}
- name: StandInit#5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0204, LHipRoll: -0.0469, LHipPitch: -0.4769, LKneePitch: 0.7291, LAnklePitch: -0.3019, LAnkleRoll: 0.0609, RHipRoll: 0.0659, RHipPitch: -0.4272, RKneePitch: 0.7449, RAnklePitch: -0.3622, RAnkleRoll: -0.047}
  contacts: {LFoot: 1.0, RFoot: 0.82}
  imu: {AngleX: -0.005, AngleY: 0.0615}
- name: StandInit#6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0492, LHipRoll: 0.0545, LHipPitch: -0.4406, LKneePitch: 0.6976, LAnklePitch: -0.321, LAnkleRoll: -0.0415, RHipRoll: -0.0018, RHipPitch: -0.4073, RKneePitch: 0.7155, RAnklePitch: -0.3701, RAnkleRoll: 0.0479}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0097, AngleY: 0.0278}
- name: StandInit#7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.1546, LHipRoll: 0.082, LHipPitch: -0.5481, LKneePitch: 0.6323, LAnklePitch: -0.3474, LAnkleRoll: -0.0162, RHipRoll: 0.0319, RHipPitch: -0.4584, RKneePitch: 0.6697, RAnklePitch: -0.4378, RAnkleRoll: 0.0133}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0054, AngleY: 0.3737}
- name: StandInit#8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0447, LHipRoll: 0.0442, LHipPitch: -0.5575, LKneePitch: 0.8194, LAnklePitch: -0.4812, LAnkleRoll: -0.0031, RHipRoll: 0.0236, RHipPitch: -0.4298, RKneePitch: 0.7166, RAnklePitch: -0.5091, RAnkleRoll: 0.0233}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0307, AngleY: 0.1901}
- name: StandInit#9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0475, LHipRoll: -0.0627, LHipPitch: -0.3725, LKneePitch: 0.7005, LAnklePitch: -0.3954, LAnkleRoll: 0.0586, RHipRoll: -0.0381, RHipPitch: -0.4711, RKneePitch: 0.7425, RAnklePitch: -0.345, RAnkleRoll: 0.0078}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0074, AngleY: 0.1035}
- name: StandInit#10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0651, LHipRoll: -0.0585, LHipPitch: -0.3886, LKneePitch: 0.6888, LAnklePitch: -0.3425, LAnkleRoll: 0.0113, RHipRoll: 0.0339, RHipPitch: -0.4703, RKneePitch: 0.7746, RAnklePitch: -0.3494, RAnkleRoll: -0.0691}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0387, AngleY: 0.0891}
- name: StandInit#11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0891, LHipRoll: 0.0451, LHipPitch: -0.5256, LKneePitch: 0.7136, LAnklePitch: -0.3885, LAnkleRoll: -0.045, RHipRoll: -0.0418, RHipPitch: -0.4248, RKneePitch: 0.6509, RAnklePitch: -0.427, RAnkleRoll: 0.0574}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0097, AngleY: 0.2649}
- name: StandInit#12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.085, LHipRoll: 0.0606, LHipPitch: -0.472, LKneePitch: 0.6355, LAnklePitch: -0.4598, LAnkleRoll: -0.028, RHipRoll: -0.0491, RHipPitch: -0.4305, RKneePitch: 0.6574, RAnklePitch: -0.4566, RAnkleRoll: 0.0329}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0493, AngleY: 0.3547}
- name: StandInit#13
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0077, LHipRoll: -0.0072, LHipPitch: -0.4575, LKneePitch: 0.6767, LAnklePitch: -0.3078, LAnkleRoll: 0.0078, RHipRoll: 0.0542, RHipPitch: -0.4295, RKneePitch: 0.6652, RAnklePitch: -0.3169, RAnkleRoll: 0.0125}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0172, AngleY: 0.0785}
- name: StandInit#14
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.091, LHipRoll: 0.0132, LHipPitch: -0.4574, LKneePitch: 0.7512, LAnklePitch: -0.3218, LAnkleRoll: -0.0202, RHipRoll: -0.0741, RHipPitch: -0.4196, RKneePitch: 0.709, RAnklePitch: -0.3193, RAnkleRoll: 0.0359}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0142, AngleY: -0.037}
- name: StandInit#15
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0528, LHipRoll: -0.0197, LHipPitch: -0.4527, LKneePitch: 0.7556, LAnklePitch: -0.318, LAnkleRoll: 0.0038, RHipRoll: 0.0867, RHipPitch: -0.4599, RKneePitch: 0.8104, RAnklePitch: -0.3686, RAnkleRoll: -0.0461}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0119, AngleY: -0.0227}
- name: StandInit#16
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0986, LHipRoll: 0.0795, LHipPitch: -0.4755, LKneePitch: 0.6829, LAnklePitch: -0.3778, LAnkleRoll: -0.0813, RHipRoll: 0.0004, RHipPitch: -0.4596, RKneePitch: 0.7169, RAnklePitch: -0.4248, RAnkleRoll: 0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0087, AngleY: 0.2395}
- name: StandInit~1
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0327, LHipRoll: -0.0023, LHipPitch: -0.4748, LKneePitch: 0.6975, LAnklePitch: -0.3855, LAnkleRoll: 0.0013, RHipRoll: 0.0045, RHipPitch: -0.4724, RKneePitch: 0.6923, RAnklePitch: -0.3821, RAnkleRoll: 0.0013}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0027, AngleY: 0.1863}
- name: StandInit~2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0219, LHipRoll: -0.0019, LHipPitch: -0.4645, LKneePitch: 0.7049, LAnklePitch: -0.372, LAnkleRoll: 0.0001, RHipRoll: 0.0016, RHipPitch: -0.4645, RKneePitch: 0.7057, RAnklePitch: -0.3727, RAnkleRoll: -0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0004, AngleY: 0.147}
- name: StandInit~3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0388, LHipRoll: -0.003, LHipPitch: -0.4798, LKneePitch: 0.6924, LAnklePitch: -0.3925, LAnkleRoll: 0.0014, RHipRoll: 0.0059, RHipPitch: -0.4774, RKneePitch: 0.6858, RAnklePitch: -0.3875, RAnkleRoll: 0.0019}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0035, AngleY: 0.2082}
- name: StandInit~4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.032, LHipRoll: -0.0045, LHipPitch: -0.4722, LKneePitch: 0.6922, LAnklePitch: -0.3807, LAnkleRoll: -0.0016, RHipRoll: 0.0019, RHipPitch: -0.474, RKneePitch: 0.6986, RAnklePitch: -0.3855, RAnkleRoll: -0.0016}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0033, AngleY: 0.1841}
- name: StandInit~5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0257, LHipRoll: -0.001, LHipPitch: -0.4691, LKneePitch: 0.7046, LAnklePitch: -0.3793, LAnkleRoll: 0.0019, RHipRoll: 0.0037, RHipPitch: -0.4667, RKneePitch: 0.6979, RAnklePitch: -0.3745, RAnkleRoll: 0.0014}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0034, AngleY: 0.1621}
- name: StandInit~6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0203, LHipRoll: -0.0025, LHipPitch: -0.4605, LKneePitch: 0.7051, LAnklePitch: -0.3674, LAnkleRoll: -0.0013, RHipRoll: 0.0001, RHipPitch: -0.4638, RKneePitch: 0.7114, RAnklePitch: -0.3705, RAnkleRoll: -0.0017}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0031, AngleY: 0.137}
- name: StandInit~7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.022, LHipRoll: -0.0008, LHipPitch: -0.4652, LKneePitch: 0.7077, LAnklePitch: -0.374, LAnkleRoll: 0.0014, RHipRoll: 0.0027, RHipPitch: -0.4636, RKneePitch: 0.703, RAnklePitch: -0.3706, RAnkleRoll: 0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0024, AngleY: 0.1469}
- name: StandInit~8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0183, LHipRoll: -0.0012, LHipPitch: -0.4603, LKneePitch: 0.7097, LAnklePitch: -0.3672, LAnkleRoll: 0.0001, RHipRoll: 0.001, RHipPitch: -0.4608, RKneePitch: 0.7103, RAnklePitch: -0.3672, RAnkleRoll: -0.0004}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0003, AngleY: 0.1304}
- name: StandInit~9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0128, LHipRoll: 0.0004, LHipPitch: -0.4584, LKneePitch: 0.7165, LAnklePitch: -0.3639, LAnkleRoll: 0.0015, RHipRoll: 0.0016, RHipPitch: -0.4554, RKneePitch: 0.7115, RAnklePitch: -0.3618, RAnkleRoll: 0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0024, AngleY: 0.1141}
- name: StandInit~10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0065, LHipRoll: -0.0009, LHipPitch: -0.4513, LKneePitch: 0.7172, LAnklePitch: -0.3558, LAnkleRoll: -0.0006, RHipRoll: -0.0008, RHipPitch: -0.4531, RKneePitch: 0.7216, RAnklePitch: -0.3584, RAnkleRoll: -0.0014}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0022, AngleY: 0.0935}
- name: StandInit~11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0272, LHipRoll: -0.0026, LHipPitch: -0.4687, LKneePitch: 0.6999, LAnklePitch: -0.3777, LAnkleRoll: -0.0, RHipRoll: 0.0023, RHipPitch: -0.4691, RKneePitch: 0.7006, RAnklePitch: -0.3779, RAnkleRoll: -0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0004, AngleY: 0.166}
- name: StandInit~12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0225, LHipRoll: -0.0012, LHipPitch: -0.4645, LKneePitch: 0.7069, LAnklePitch: -0.3728, LAnkleRoll: 0.0008, RHipRoll: 0.0022, RHipPitch: -0.464, RKneePitch: 0.7046, RAnklePitch: -0.3708, RAnkleRoll: 0.0004}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0012, AngleY: 0.1462}
- name: Stand
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0092, LHipRoll: -0.0005, LHipPitch: -0.176, LKneePitch: 0.3025, LAnklePitch: -0.1599, LAnkleRoll: 0.0008, RHipRoll: 0.0005, RHipPitch: -0.1759, RKneePitch: 0.3025, RAnklePitch: -0.1598, RAnkleRoll: -0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0, AngleY: 0.039}
- name: Stand#1
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.09, LHipRoll: 0.0372, LHipPitch: -0.2318, LKneePitch: 0.3504, LAnklePitch: -0.3135, LAnkleRoll: -0.0216, RHipRoll: 0.0449, RHipPitch: -0.2956, RKneePitch: 0.2854, RAnklePitch: -0.1802, RAnkleRoll: 0.0027}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.031, AngleY: 0.2578}
- name: Stand#2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0119, LHipRoll: 0.0353, LHipPitch: -0.1943, LKneePitch: 0.2479, LAnklePitch: -0.1823, LAnkleRoll: -0.0365, RHipRoll: 0.0652, RHipPitch: -0.1481, RKneePitch: 0.2741, RAnklePitch: -0.2521, RAnkleRoll: -0.0386}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0054, AngleY: 0.1193}
- name: Stand#3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0166, LHipRoll: 0.0504, LHipPitch: -0.1152, LKneePitch: 0.322, LAnklePitch: -0.2313, LAnkleRoll: 0.1008, RHipRoll: 0.0379, RHipPitch: -0.2256, RKneePitch: 0.3291, RAnklePitch: -0.1274, RAnkleRoll: 0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0186, AngleY: 0.0352}
- name: Stand#4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0489, LHipRoll: -0.0687, LHipPitch: -0.1069, LKneePitch: 0.2421, LAnklePitch: -0.1316, LAnkleRoll: 0.0624, RHipRoll: -0.0257, RHipPitch: -0.1999, RKneePitch: 0.3818, RAnklePitch: -0.1769, RAnkleRoll: 0.0047}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0182, AngleY: -0.0403}
- name: Stand#5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.063, LHipRoll: -0.0088, LHipPitch: -0.196, LKneePitch: 0.2563, LAnklePitch: -0.1114, LAnkleRoll: 0.0041, RHipRoll: 0.0652, RHipPitch: -0.2482, RKneePitch: 0.3139, RAnklePitch: -0.1105, RAnkleRoll: -0.0513}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0067, AngleY: 0.0023}
- name: Stand#6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0461, LHipRoll: 0.0015, LHipPitch: -0.1896, LKneePitch: 0.2856, LAnklePitch: -0.099, LAnkleRoll: -0.0057, RHipRoll: -0.035, RHipPitch: -0.1405, RKneePitch: 0.343, RAnklePitch: -0.2069, RAnkleRoll: 0.0321}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0074, AngleY: -0.0306}
- name: Stand#7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.131, LHipRoll: 0.0502, LHipPitch: -0.1851, LKneePitch: 0.2534, LAnklePitch: -0.0404, LAnkleRoll: -0.0405, RHipRoll: 0.0182, RHipPitch: -0.1901, RKneePitch: 0.3445, RAnklePitch: -0.1261, RAnkleRoll: -0.0858}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0116, AngleY: 0.063}
- name: Stand#8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0175, LHipRoll: 0.0241, LHipPitch: -0.1577, LKneePitch: 0.3916, LAnklePitch: -0.1187, LAnkleRoll: -0.0677, RHipRoll: 0.0636, RHipPitch: -0.1032, RKneePitch: 0.3811, RAnklePitch: -0.1606, RAnkleRoll: -0.068}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0091, AngleY: -0.1062}
- name: Stand#9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.016, LHipRoll: 0.021, LHipPitch: -0.1746, LKneePitch: 0.2694, LAnklePitch: -0.1041, LAnkleRoll: -0.0241, RHipRoll: 0.0157, RHipPitch: -0.1399, RKneePitch: 0.2578, RAnklePitch: -0.1288, RAnkleRoll: -0.0119}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0015, AngleY: -0.0024}
- name: Stand#10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0321, LHipRoll: -0.0707, LHipPitch: -0.2439, LKneePitch: 0.1918, LAnklePitch: -0.1408, LAnkleRoll: 0.024, RHipRoll: -0.038, RHipPitch: -0.208, RKneePitch: 0.2467, RAnklePitch: -0.2314, RAnkleRoll: 0.0624}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0125, AngleY: 0.2161}
- name: Stand#11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0289, LHipRoll: -0.0226, LHipPitch: -0.1715, LKneePitch: 0.2146, LAnklePitch: -0.0981, LAnkleRoll: -0.0915, RHipRoll: -0.0438, RHipPitch: -0.1745, RKneePitch: 0.3555, RAnklePitch: -0.1798, RAnkleRoll: -0.0143}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0575, AngleY: 0.0182}
- name: Stand#12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0987, LHipRoll: -0.0396, LHipPitch: -0.1743, LKneePitch: 0.2608, LAnklePitch: -0.2179, LAnkleRoll: 0.0462, RHipRoll: 0.0711, RHipPitch: -0.1741, RKneePitch: 0.2284, RAnklePitch: -0.1823, RAnkleRoll: -0.0294}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0144, AngleY: 0.2006}
- name: Stand#13
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0662, LHipRoll: 0.0498, LHipPitch: -0.1434, LKneePitch: 0.3086, LAnklePitch: -0.19, LAnkleRoll: -0.0482, RHipRoll: 0.0383, RHipPitch: -0.2701, RKneePitch: 0.3656, RAnklePitch: -0.123, RAnkleRoll: 0.0018}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0018, AngleY: 0.0718}
- name: Stand#14
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0743, LHipRoll: -0.0365, LHipPitch: -0.1959, LKneePitch: 0.2061, LAnklePitch: -0.065, LAnkleRoll: 0.0297, RHipRoll: 0.0214, RHipPitch: -0.2673, RKneePitch: 0.3174, RAnklePitch: -0.1092, RAnkleRoll: -0.0101}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0096, AngleY: 0.1077}
- name: Stand#15
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0203, LHipRoll: -0.037, LHipPitch: -0.1313, LKneePitch: 0.2629, LAnklePitch: -0.2621, LAnkleRoll: 0.0507, RHipRoll: 0.0194, RHipPitch: -0.2628, RKneePitch: 0.3058, RAnklePitch: -0.1806, RAnkleRoll: 0.0479}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0253, AngleY: 0.1482}
- name: Stand#16
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0288, LHipRoll: -0.0464, LHipPitch: -0.1405, LKneePitch: 0.3188, LAnklePitch: -0.1238, LAnkleRoll: 0.0277, RHipRoll: -0.0282, RHipPitch: -0.19, RKneePitch: 0.3877, RAnklePitch: -0.1583, RAnkleRoll: 0.0259}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0096, AngleY: -0.0331}
- name: Stand~1
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0045, LHipRoll: 0.0001, LHipPitch: -0.1716, LKneePitch: 0.3082, LAnklePitch: -0.1546, LAnkleRoll: 0.0009, RHipRoll: 0.0003, RHipPitch: -0.1712, RKneePitch: 0.3072, RAnklePitch: -0.154, RAnkleRoll: -0.0004}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0004, AngleY: 0.0199}
- name: Stand~2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0165, LHipRoll: -0.0007, LHipPitch: -0.1808, LKneePitch: 0.2976, LAnklePitch: -0.1659, LAnkleRoll: 0.001, RHipRoll: 0.001, RHipPitch: -0.1807, RKneePitch: 0.2968, RAnklePitch: -0.1651, RAnkleRoll: -0.0006}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0004, AngleY: 0.0603}
- name: Stand~3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0068, LHipRoll: -0.0002, LHipPitch: -0.1731, LKneePitch: 0.3057, LAnklePitch: -0.1557, LAnkleRoll: 0.0006, RHipRoll: 0.0001, RHipPitch: -0.1731, RKneePitch: 0.3062, RAnklePitch: -0.1562, RAnkleRoll: -0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0002, AngleY: 0.0269}
- name: Stand~4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0113, LHipRoll: -0.0006, LHipPitch: -0.175, LKneePitch: 0.303, LAnklePitch: -0.1581, LAnkleRoll: 0.0004, RHipRoll: 0.0001, RHipPitch: -0.1758, RKneePitch: 0.3041, RAnklePitch: -0.1585, RAnkleRoll: -0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0005, AngleY: 0.0373}
- name: Stand~5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0216, LHipRoll: -0.0012, LHipPitch: -0.1836, LKneePitch: 0.2935, LAnklePitch: -0.1695, LAnkleRoll: 0.0007, RHipRoll: 0.0012, RHipPitch: -0.1844, RKneePitch: 0.2937, RAnklePitch: -0.1689, RAnkleRoll: -0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0001, AngleY: 0.0746}
- name: Stand~6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0133, LHipRoll: -0.0008, LHipPitch: -0.1789, LKneePitch: 0.2986, LAnklePitch: -0.1629, LAnkleRoll: 0.0004, RHipRoll: 0.0004, RHipPitch: -0.1791, RKneePitch: 0.2998, RAnklePitch: -0.164, RAnkleRoll: -0.0011}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0006, AngleY: 0.0521}
- name: Stand~7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0153, LHipRoll: -0.0011, LHipPitch: -0.1804, LKneePitch: 0.2966, LAnklePitch: -0.1646, LAnkleRoll: 0.0004, RHipRoll: 0.0005, RHipPitch: -0.1803, RKneePitch: 0.2982, RAnklePitch: -0.1663, RAnkleRoll: -0.0012}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0008, AngleY: 0.0587}
- name: Stand~8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.007, LHipRoll: -0.0003, LHipPitch: -0.1728, LKneePitch: 0.3053, LAnklePitch: -0.1563, LAnkleRoll: 0.0005, RHipRoll: -0.0, RHipPitch: -0.1739, RKneePitch: 0.3062, RAnklePitch: -0.1561, RAnkleRoll: -0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0004, AngleY: 0.0277}
- name: Stand~9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0027, LHipRoll: 0.0001, LHipPitch: -0.166, LKneePitch: 0.3135, LAnklePitch: -0.1476, LAnkleRoll: 0.0004, RHipRoll: -0.0004, RHipPitch: -0.1664, RKneePitch: 0.314, RAnklePitch: -0.1478, RAnkleRoll: -0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0002, AngleY: -0.0034}
- name: Stand~10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0002, LHipRoll: -0.0002, LHipPitch: -0.1662, LKneePitch: 0.3117, LAnklePitch: -0.148, LAnkleRoll: -0.0001, RHipRoll: -0.0007, RHipPitch: -0.1682, RKneePitch: 0.3142, RAnklePitch: -0.1485, RAnkleRoll: -0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0011, AngleY: 0.001}
- name: Stand~11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0162, LHipRoll: -0.0014, LHipPitch: -0.1797, LKneePitch: 0.2964, LAnklePitch: -0.1631, LAnkleRoll: -0.0, RHipRoll: 0.0002, RHipPitch: -0.1804, RKneePitch: 0.2997, RAnklePitch: -0.1659, RAnkleRoll: -0.0016}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0016, AngleY: 0.0575}
- name: Stand~12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0119, LHipRoll: -0.0004, LHipPitch: -0.177, LKneePitch: 0.3019, LAnklePitch: -0.1602, LAnkleRoll: 0.0007, RHipRoll: 0.0004, RHipPitch: -0.1764, RKneePitch: 0.3018, RAnklePitch: -0.1605, RAnkleRoll: -0.0007}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0001, AngleY: 0.0429}
- name: StandZero
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0374, LHipRoll: -0.0029, LHipPitch: -0.0267, LKneePitch: -0.0312, LAnklePitch: -0.0344, LAnkleRoll: 0.0007, RHipRoll: 0.003, RHipPitch: -0.0267, RKneePitch: -0.0311, RAnklePitch: -0.0344, RAnkleRoll: -0.0006}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0, AngleY: 0.1194}
- name: StandZero#1
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0017, LHipRoll: 0.0533, LHipPitch: -0.0108, LKneePitch: 0.0111, LAnklePitch: -0.0776, LAnkleRoll: -0.0518, RHipRoll: 0.027, RHipPitch: -0.0227, RKneePitch: -0.0296, RAnklePitch: -0.0262, RAnkleRoll: -0.0149}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0054, AngleY: 0.0771}
- name: StandZero#2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0427, LHipRoll: 0.0142, LHipPitch: -0.0122, LKneePitch: -0.0418, LAnklePitch: 0.0228, LAnkleRoll: -0.0087, RHipRoll: -0.0059, RHipPitch: 0.1311, RKneePitch: -0.0903, RAnklePitch: -0.0507, RAnkleRoll: 0.0211}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0049, AngleY: -0.0018}
- name: StandZero#3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0017, LHipRoll: 0.0252, LHipPitch: -0.0035, LKneePitch: 0.068, LAnklePitch: -0.0647, LAnkleRoll: -0.0487, RHipRoll: 0.0546, RHipPitch: 0.0156, RKneePitch: -0.012, RAnklePitch: -0.0039, RAnkleRoll: -0.0158}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0029, AngleY: -0.0011}
- name: StandZero#4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0533, LHipRoll: -0.0556, LHipPitch: -0.1058, LKneePitch: 0.0635, LAnklePitch: -0.0333, LAnkleRoll: 0.0017, RHipRoll: 0.02, RHipPitch: -0.0077, RKneePitch: -0.0371, RAnklePitch: -0.0347, RAnkleRoll: -0.03}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0153, AngleY: 0.1164}
- name: StandZero#5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0514, LHipRoll: 0.0344, LHipPitch: 0.0023, LKneePitch: 0.0216, LAnklePitch: -0.0276, LAnkleRoll: -0.028, RHipRoll: -0.0075, RHipPitch: -0.019, RKneePitch: 0.0086, RAnklePitch: 0.0051, RAnkleRoll: 0.0068}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0012, AngleY: 0.0407}
- name: StandZero#6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.002, LHipRoll: -0.0278, LHipPitch: -0.0045, LKneePitch: 0.0714, LAnklePitch: -0.0673, LAnkleRoll: -0.0136, RHipRoll: 0.013, RHipPitch: -0.0211, RKneePitch: -0.0395, RAnklePitch: 0.0613, RAnkleRoll: -0.029}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.012, AngleY: -0.0024}
- name: StandZero#7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0214, LHipRoll: -0.0131, LHipPitch: -0.0261, LKneePitch: 0.0395, LAnklePitch: -0.0793, LAnkleRoll: 0.0131, RHipRoll: -0.0397, RHipPitch: -0.0636, RKneePitch: 0.0628, RAnklePitch: -0.0649, RAnkleRoll: 0.0382}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0005, AngleY: 0.051}
- name: StandZero#8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.032, LHipRoll: -0.0798, LHipPitch: -0.0405, LKneePitch: 0.007, LAnklePitch: -0.0643, LAnkleRoll: 0.0764, RHipRoll: 0.0324, RHipPitch: -0.0135, RKneePitch: -0.0857, RAnklePitch: -0.0132, RAnkleRoll: -0.0427}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.006, AngleY: 0.0872}
- name: StandZero#9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0762, LHipRoll: -0.0007, LHipPitch: -0.1217, LKneePitch: 0.0691, LAnklePitch: -0.0127, LAnkleRoll: -0.007, RHipRoll: 0.0562, RHipPitch: 0.024, RKneePitch: -0.0541, RAnklePitch: -0.036, RAnkleRoll: -0.0613}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.007, AngleY: 0.1202}
- name: StandZero#10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0135, LHipRoll: -0.0094, LHipPitch: 0.0319, LKneePitch: -0.0166, LAnklePitch: 0.0017, LAnkleRoll: -0.0046, RHipRoll: -0.0222, RHipPitch: -0.0426, RKneePitch: -0.0317, RAnklePitch: 0.0887, RAnkleRoll: 0.0119}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0085, AngleY: -0.0068}
- name: StandZero#11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0151, LHipRoll: -0.0216, LHipPitch: 0.0059, LKneePitch: 0.0501, LAnklePitch: -0.1007, LAnkleRoll: 0.0197, RHipRoll: -0.0704, RHipPitch: -0.0056, RKneePitch: -0.0085, RAnklePitch: -0.0334, RAnkleRoll: 0.0732}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0004, AngleY: 0.0571}
- name: StandZero#12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0564, LHipRoll: -0.0163, LHipPitch: -0.0654, LKneePitch: 0.0171, LAnklePitch: 0.1157, LAnkleRoll: 0.0094, RHipRoll: -0.0323, RHipPitch: -0.0233, RKneePitch: -0.0055, RAnklePitch: 0.1004, RAnkleRoll: 0.0408}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0045, AngleY: -0.0315}
- name: StandZero#13
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0681, LHipRoll: 0.1075, LHipPitch: 0.0143, LKneePitch: -0.0933, LAnklePitch: -0.041, LAnkleRoll: 0.045, RHipRoll: -0.011, RHipPitch: -0.013, RKneePitch: -0.0935, RAnklePitch: -0.0204, RAnkleRoll: -0.008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0268, AngleY: 0.1732}
- name: StandZero#14
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.025, LHipRoll: -0.0049, LHipPitch: -0.094, LKneePitch: 0.0255, LAnklePitch: -0.0341, LAnkleRoll: 0.024, RHipRoll: 0.0025, RHipPitch: -0.1124, RKneePitch: -0.0474, RAnklePitch: 0.0574, RAnkleRoll: -0.0151}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0073, AngleY: 0.1204}
- name: StandZero#15
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0896, LHipRoll: -0.0355, LHipPitch: -0.0071, LKneePitch: 0.0064, LAnklePitch: -0.1108, LAnkleRoll: 0.0526, RHipRoll: 0.1182, RHipPitch: -0.0806, RKneePitch: 0.0107, RAnklePitch: -0.04, RAnkleRoll: -0.0338}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0248, AngleY: 0.1753}
- name: StandZero#16
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0226, LHipRoll: -0.008, LHipPitch: -0.0938, LKneePitch: -0.057, LAnklePitch: 0.0108, LAnkleRoll: 0.037, RHipRoll: -0.0155, RHipPitch: -0.0219, RKneePitch: -0.0929, RAnklePitch: -0.0301, RAnkleRoll: -0.0012}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0192, AngleY: 0.1591}
- name: StandZero~1
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0328, LHipRoll: -0.0018, LHipPitch: -0.0219, LKneePitch: -0.025, LAnklePitch: -0.0274, LAnkleRoll: 0.0, RHipRoll: 0.0014, RHipPitch: -0.0213, RKneePitch: -0.0251, RAnklePitch: -0.028, RAnkleRoll: -0.0006}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0006, AngleY: 0.0979}
- name: StandZero~2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0138, LHipRoll: -0.0, LHipPitch: -0.0072, LKneePitch: -0.0081, LAnklePitch: -0.009, LAnkleRoll: 0.0001, RHipRoll: -0.0003, RHipPitch: -0.007, RKneePitch: -0.0082, RAnklePitch: -0.0092, RAnkleRoll: -0.0006}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0005, AngleY: 0.0333}
- name: StandZero~3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0048, LHipRoll: 0.0003, LHipPitch: -0.0, LKneePitch: -0.0001, LAnklePitch: -0.0005, LAnkleRoll: -0.0001, RHipRoll: -0.0008, RHipPitch: -0.0003, RKneePitch: -0.0002, RAnklePitch: -0.0003, RAnkleRoll: -0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0006, AngleY: 0.0026}
- name: StandZero~4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0013, LHipRoll: 0.0007, LHipPitch: 0.0043, LKneePitch: 0.0048, LAnklePitch: 0.005, LAnkleRoll: -0.0001, RHipRoll: -0.0009, RHipPitch: 0.0042, RKneePitch: 0.0048, RAnklePitch: 0.005, RAnkleRoll: -0.0001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0002, AngleY: -0.0168}
- name: StandZero~5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0238, LHipRoll: -0.0002, LHipPitch: -0.0145, LKneePitch: -0.0177, LAnklePitch: -0.0199, LAnkleRoll: 0.0009, RHipRoll: 0.0011, RHipPitch: -0.0153, RKneePitch: -0.0173, RAnklePitch: -0.019, RAnkleRoll: 0.0001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.001, AngleY: 0.0685}
- name: StandZero~6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0085, LHipRoll: 0.0005, LHipPitch: -0.0026, LKneePitch: -0.0028, LAnklePitch: -0.0032, LAnkleRoll: 0.0002, RHipRoll: -0.0005, RHipPitch: -0.0025, RKneePitch: -0.0028, RAnklePitch: -0.0033, RAnkleRoll: -0.0002}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0, AngleY: 0.0134}
- name: StandZero~7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0041, LHipRoll: 0.0003, LHipPitch: 0.0065, LKneePitch: 0.007, LAnklePitch: 0.007, LAnkleRoll: -0.0006, RHipRoll: -0.0013, RHipPitch: 0.0056, RKneePitch: 0.007, RAnklePitch: 0.0077, RAnkleRoll: -0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0012, AngleY: -0.0252}
- name: StandZero~8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0086, LHipRoll: -0.0001, LHipPitch: -0.0032, LKneePitch: -0.0037, LAnklePitch: -0.0044, LAnkleRoll: -0.0002, RHipRoll: -0.0009, RHipPitch: -0.0034, RKneePitch: -0.0039, RAnklePitch: -0.0044, RAnkleRoll: -0.0009}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0011, AngleY: 0.0165}
- name: StandZero~9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0066, LHipRoll: 0.0004, LHipPitch: -0.0014, LKneePitch: -0.0015, LAnklePitch: -0.0019, LAnkleRoll: 0.0001, RHipRoll: -0.0007, RHipPitch: -0.0014, RKneePitch: -0.0016, RAnklePitch: -0.0019, RAnkleRoll: -0.0004}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0003, AngleY: 0.0082}
- name: StandZero~10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0057, LHipRoll: 0.0011, LHipPitch: 0.0073, LKneePitch: 0.0084, LAnklePitch: 0.0089, LAnkleRoll: 0.0001, RHipRoll: -0.0007, RHipPitch: 0.0074, RKneePitch: 0.0084, RAnklePitch: 0.0089, RAnkleRoll: 0.0004}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0005, AngleY: -0.0308}
- name: StandZero~11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0168, LHipRoll: -0.0027, LHipPitch: 0.0113, LKneePitch: 0.0152, LAnklePitch: 0.018, LAnkleRoll: 0.003, RHipRoll: 0.0036, RHipPitch: 0.0146, RKneePitch: 0.0152, RAnklePitch: 0.015, RAnkleRoll: -0.0019}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0009, AngleY: -0.0592}
- name: StandZero~12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0167, LHipRoll: 0.0001, LHipPitch: -0.0095, LKneePitch: -0.0113, LAnklePitch: -0.0127, LAnkleRoll: 0.0006, RHipRoll: 0.0003, RHipPitch: -0.0095, RKneePitch: -0.0111, RAnklePitch: -0.0126, RAnkleRoll: -0.0002}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0004, AngleY: 0.0446}
- name: Crouch
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0113, LHipRoll: -0.0, LHipPitch: -0.8555, LKneePitch: 2.116, LAnklePitch: -1.1911, LAnkleRoll: 0.0015, RHipRoll: 0.0005, RHipPitch: -0.8578, RKneePitch: 2.1158, RAnklePitch: -1.1885, RAnkleRoll: -0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0006, AngleY: -0.0611}
- name: Crouch#1
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0028, LHipRoll: 0.1135, LHipPitch: -0.8785, LKneePitch: 2.1174, LAnklePitch: -1.1941, LAnkleRoll: -0.0024, RHipRoll: 0.0309, RHipPitch: -0.8857, RKneePitch: 2.1144, RAnklePitch: -1.1852, RAnkleRoll: 0.0033}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0056, AngleY: -0.0416}
- name: Crouch#2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0498, LHipRoll: -0.017, LHipPitch: -0.8447, LKneePitch: 2.1128, LAnklePitch: -1.1394, LAnkleRoll: 0.0108, RHipRoll: -0.029, RHipPitch: -0.8005, RKneePitch: 2.1165, RAnklePitch: -1.1882, RAnkleRoll: 0.0179}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0091, AngleY: -0.093}
- name: Crouch#3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0687, LHipRoll: 0.0327, LHipPitch: -0.8816, LKneePitch: 2.1155, LAnklePitch: -1.1947, LAnkleRoll: -0.007, RHipRoll: 0.0261, RHipPitch: -0.9317, RKneePitch: 2.1152, RAnklePitch: -1.1453, RAnkleRoll: 0.0336}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0213, AngleY: 0.01}
- name: Crouch#4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0076, LHipRoll: 0.0149, LHipPitch: -0.7829, LKneePitch: 2.0792, LAnklePitch: -1.1898, LAnkleRoll: -0.0294, RHipRoll: -0.0365, RHipPitch: -0.8305, RKneePitch: 2.1174, RAnklePitch: -1.184, RAnkleRoll: 0.0625}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0149, AngleY: -0.0996}
- name: Crouch#5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0186, LHipRoll: 0.0379, LHipPitch: -0.8261, LKneePitch: 2.1137, LAnklePitch: -1.1904, LAnkleRoll: 0.005, RHipRoll: 0.0211, RHipPitch: -0.8617, RKneePitch: 2.1154, RAnklePitch: -1.1551, RAnkleRoll: -0.1026}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0349, AngleY: -0.0846}
- name: Crouch#6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0282, LHipRoll: -0.0553, LHipPitch: -0.8642, LKneePitch: 2.1172, LAnklePitch: -1.1933, LAnkleRoll: 0.0637, RHipRoll: -0.0193, RHipPitch: -0.8677, RKneePitch: 2.1142, RAnklePitch: -1.1877, RAnkleRoll: 0.0275}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0062, AngleY: -0.0791}
- name: Crouch#7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0649, LHipRoll: 0.0143, LHipPitch: -0.8655, LKneePitch: 2.0886, LAnklePitch: -1.1604, LAnkleRoll: -0.0319, RHipRoll: -0.007, RHipPitch: -0.8319, RKneePitch: 2.0948, RAnklePitch: -1.1945, RAnkleRoll: -0.0075}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0118, AngleY: -0.0196}
- name: Crouch#8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0037, LHipRoll: 0.0443, LHipPitch: -0.8811, LKneePitch: 2.1054, LAnklePitch: -1.1917, LAnkleRoll: -0.0243, RHipRoll: -0.0073, RHipPitch: -0.8549, RKneePitch: 2.0795, RAnklePitch: -1.1903, RAnkleRoll: 0.0327}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0214, AngleY: -0.0303}
- name: Crouch#9
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0267, LHipRoll: 0.0025, LHipPitch: -0.9031, LKneePitch: 2.0997, LAnklePitch: -1.0688, LAnkleRoll: -0.0253, RHipRoll: -0.0304, RHipPitch: -0.8431, RKneePitch: 2.0868, RAnklePitch: -1.1142, RAnkleRoll: 0.0267}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0008, AngleY: -0.1102}
- name: Crouch#10
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.039, LHipRoll: -0.0323, LHipPitch: -0.9088, LKneePitch: 2.1186, LAnklePitch: -1.1918, LAnkleRoll: 0.0674, RHipRoll: 0.0055, RHipPitch: -0.9127, RKneePitch: 2.0895, RAnklePitch: -1.1596, RAnkleRoll: 0.0295}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0321, AngleY: -0.0446}
- name: Crouch#11
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0501, LHipRoll: 0.0174, LHipPitch: -0.8002, LKneePitch: 2.12, LAnklePitch: -1.1811, LAnkleRoll: 0.0025, RHipRoll: 0.0221, RHipPitch: -0.8953, RKneePitch: 2.1131, RAnklePitch: -1.0735, RAnkleRoll: -0.0042}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0177, AngleY: -0.106}
- name: Crouch#12
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0082, LHipRoll: -0.0196, LHipPitch: -0.8457, LKneePitch: 2.1174, LAnklePitch: -1.1712, LAnkleRoll: 0.0299, RHipRoll: 0.017, RHipPitch: -0.8665, RKneePitch: 2.1134, RAnklePitch: -1.1455, RAnkleRoll: -0.0127}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0071, AngleY: -0.0951}
- name: Crouch#13
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0335, LHipRoll: -0.043, LHipPitch: -0.841, LKneePitch: 2.1152, LAnklePitch: -1.1571, LAnkleRoll: 0.0035, RHipRoll: 0.0192, RHipPitch: -0.784, RKneePitch: 2.0867, RAnklePitch: -1.1856, RAnkleRoll: 0.0331}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0148, AngleY: -0.1409}
- name: Crouch#14
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0078, LHipRoll: -0.0643, LHipPitch: -0.9409, LKneePitch: 2.1137, LAnklePitch: -1.189, LAnkleRoll: 0.0603, RHipRoll: 0.0427, RHipPitch: -0.936, RKneePitch: 2.1038, RAnklePitch: -1.1874, RAnkleRoll: -0.0051}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.013, AngleY: 0.0243}
- name: Crouch#15
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0664, LHipRoll: 0.0347, LHipPitch: -0.7966, LKneePitch: 2.0953, LAnklePitch: -1.1925, LAnkleRoll: -0.0428, RHipRoll: -0.0199, RHipPitch: -0.8206, RKneePitch: 2.1136, RAnklePitch: -1.1885, RAnkleRoll: 0.0066}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0123, AngleY: -0.0581}
- name: Crouch#16
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0604, LHipRoll: -0.0138, LHipPitch: -0.8431, LKneePitch: 2.1168, LAnklePitch: -1.192, LAnkleRoll: 0.0091, RHipRoll: -0.0049, RHipPitch: -0.8474, RKneePitch: 2.1164, RAnklePitch: -1.188, RAnkleRoll: 0.0331}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0056, AngleY: -0.1243}
- name: Crouch~1
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0111, LHipRoll: -0.0002, LHipPitch: -0.8555, LKneePitch: 2.1156, LAnklePitch: -1.191, LAnkleRoll: 0.0008, RHipRoll: -0.0002, RHipPitch: -0.8583, RKneePitch: 2.1162, RAnklePitch: -1.1887, RAnkleRoll: -0.0013}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0005, AngleY: -0.061}
- name: Crouch~2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0076, LHipRoll: 0.0004, LHipPitch: -0.8414, LKneePitch: 2.1173, LAnklePitch: -1.1899, LAnkleRoll: 0.0006, RHipRoll: 0.0003, RHipPitch: -0.8437, RKneePitch: 2.1169, RAnklePitch: -1.1871, RAnkleRoll: 0.0001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0009, AngleY: -0.0921}
- name: Crouch~3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0003, LHipRoll: 0.0017, LHipPitch: -0.8481, LKneePitch: 2.1179, LAnklePitch: -1.1906, LAnkleRoll: 0.0023, RHipRoll: 0.0014, RHipPitch: -0.8486, RKneePitch: 2.1154, RAnklePitch: -1.1873, RAnkleRoll: 0.0012}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0037, AngleY: -0.0794}
- name: Crouch~4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0141, LHipRoll: 0.0003, LHipPitch: -0.837, LKneePitch: 2.1179, LAnklePitch: -1.1888, LAnkleRoll: 0.0005, RHipRoll: 0.0006, RHipPitch: -0.8384, RKneePitch: 2.1172, RAnklePitch: -1.1867, RAnkleRoll: 0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0011, AngleY: -0.103}
- name: Crouch~5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.012, LHipRoll: -0.0005, LHipPitch: -0.8382, LKneePitch: 2.117, LAnklePitch: -1.1882, LAnkleRoll: -0.0004, RHipRoll: -0.0003, RHipPitch: -0.8402, RKneePitch: 2.1178, RAnklePitch: -1.187, RAnkleRoll: -0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0009, AngleY: -0.1}
- name: Crouch~6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.009, LHipRoll: -0.0006, LHipPitch: -0.8401, LKneePitch: 2.1166, LAnklePitch: -1.1895, LAnkleRoll: -0.0004, RHipRoll: -0.0006, RHipPitch: -0.8434, RKneePitch: 2.1178, RAnklePitch: -1.1872, RAnkleRoll: -0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0013, AngleY: -0.0942}
- name: Crouch~7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0125, LHipRoll: 0.0003, LHipPitch: -0.8564, LKneePitch: 2.116, LAnklePitch: -1.1912, LAnkleRoll: 0.0015, RHipRoll: 0.0004, RHipPitch: -0.8584, RKneePitch: 2.1156, RAnklePitch: -1.1886, RAnkleRoll: -0.0007}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0009, AngleY: -0.0594}
- name: Crouch~8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.008, LHipRoll: 0.0012, LHipPitch: -0.8415, LKneePitch: 2.118, LAnklePitch: -1.19, LAnkleRoll: 0.0014, RHipRoll: 0.0011, RHipPitch: -0.8427, RKneePitch: 2.1163, RAnklePitch: -1.187, RAnkleRoll: 0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0026, AngleY: -0.0929}
- name: Crouch~9
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0077, LHipRoll: 0.0018, LHipPitch: -0.8423, LKneePitch: 2.1186, LAnklePitch: -1.1902, LAnkleRoll: 0.0022, RHipRoll: 0.0017, RHipPitch: -0.8426, RKneePitch: 2.1157, RAnklePitch: -1.1869, RAnkleRoll: 0.0017}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0042, AngleY: -0.0922}
- name: Crouch~10
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0153, LHipRoll: 0.0003, LHipPitch: -0.8363, LKneePitch: 2.118, LAnklePitch: -1.1883, LAnkleRoll: 0.0005, RHipRoll: 0.0007, RHipPitch: -0.8374, RKneePitch: 2.1173, RAnklePitch: -1.1865, RAnkleRoll: 0.0006}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0012, AngleY: -0.1052}
- name: Crouch~11
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0119, LHipRoll: -0.0011, LHipPitch: -0.8383, LKneePitch: 2.1165, LAnklePitch: -1.1874, LAnkleRoll: -0.001, RHipRoll: -0.0009, RHipPitch: -0.8404, RKneePitch: 2.1183, RAnklePitch: -1.187, RAnkleRoll: -0.0011}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0023, AngleY: -0.1001}
- name: Crouch~12
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0183, LHipRoll: -0.0002, LHipPitch: -0.8342, LKneePitch: 2.1179, LAnklePitch: -1.1852, LAnkleRoll: -0.0001, RHipRoll: 0.0004, RHipPitch: -0.8345, RKneePitch: 2.1178, RAnklePitch: -1.1848, RAnkleRoll: 0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0002, AngleY: -0.1127}
- name: CrouchRest
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0086, LHipRoll: -0.001, LHipPitch: -0.841, LKneePitch: 2.1178, LAnklePitch: -1.1908, LAnkleRoll: 0.0017, RHipRoll: 0.0015, RHipPitch: -0.8438, RKneePitch: 2.1176, RAnklePitch: -1.1878, RAnkleRoll: -0.0011}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0006, AngleY: -0.0927}
- name: CrouchRest#1
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0588, LHipRoll: -0.0496, LHipPitch: -0.8753, LKneePitch: 2.117, LAnklePitch: -1.1898, LAnkleRoll: 0.0496, RHipRoll: -0.0142, RHipPitch: -0.8745, RKneePitch: 2.1173, RAnklePitch: -1.1898, RAnkleRoll: 0.0101}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0003, AngleY: -0.0111}
- name: CrouchRest#2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0253, LHipRoll: -0.0908, LHipPitch: -0.8646, LKneePitch: 2.1178, LAnklePitch: -1.1907, LAnkleRoll: 0.0934, RHipRoll: 0.0438, RHipPitch: -0.8667, RKneePitch: 2.1174, RAnklePitch: -1.1883, RAnkleRoll: -0.0386}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0044, AngleY: -0.0807}
- name: CrouchRest#3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0103, LHipRoll: -0.0215, LHipPitch: -0.8448, LKneePitch: 2.1183, LAnklePitch: -1.1912, LAnkleRoll: 0.029, RHipRoll: -0.0033, RHipPitch: -0.8835, RKneePitch: 2.1174, RAnklePitch: -1.1523, RAnkleRoll: 0.0107}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0069, AngleY: -0.09}
- name: CrouchRest#4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0122, LHipRoll: 0.0086, LHipPitch: -0.8392, LKneePitch: 2.1174, LAnklePitch: -1.192, LAnkleRoll: -0.0066, RHipRoll: 0.0519, RHipPitch: -0.845, RKneePitch: 2.1176, RAnklePitch: -1.1868, RAnkleRoll: -0.0512}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0002, AngleY: -0.0778}
- name: CrouchRest#5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0606, LHipRoll: -0.0674, LHipPitch: -0.8429, LKneePitch: 2.1174, LAnklePitch: -1.1925, LAnkleRoll: 0.0756, RHipRoll: -0.026, RHipPitch: -0.8526, RKneePitch: 2.1172, RAnklePitch: -1.1835, RAnkleRoll: 0.0282}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0046, AngleY: -0.0391}
- name: CrouchRest#6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0922, LHipRoll: -0.1019, LHipPitch: -0.9386, LKneePitch: 2.1182, LAnklePitch: -1.1922, LAnkleRoll: 0.1094, RHipRoll: 0.0487, RHipPitch: -0.9362, RKneePitch: 2.115, RAnklePitch: -1.1893, RAnkleRoll: -0.0359}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0093, AngleY: 0.0771}
- name: CrouchRest#7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0052, LHipRoll: 0.0577, LHipPitch: -0.8455, LKneePitch: 2.1175, LAnklePitch: -1.1837, LAnkleRoll: -0.0551, RHipRoll: -0.0106, RHipPitch: -0.8409, RKneePitch: 2.118, RAnklePitch: -1.1884, RAnkleRoll: 0.0069}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0, AngleY: -0.0854}
- name: CrouchRest#8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0752, LHipRoll: -0.0674, LHipPitch: -0.8856, LKneePitch: 2.1166, LAnklePitch: -1.1912, LAnkleRoll: 0.0685, RHipRoll: 0.0032, RHipPitch: -0.8876, RKneePitch: 2.1173, RAnklePitch: -1.1894, RAnkleRoll: -0.0042}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0017, AngleY: 0.0131}
- name: CrouchRest#9
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.1122, LHipRoll: -0.0246, LHipPitch: -0.8983, LKneePitch: 2.1183, LAnklePitch: -1.1921, LAnkleRoll: 0.0286, RHipRoll: -0.0456, RHipPitch: -0.8966, RKneePitch: 2.115, RAnklePitch: -1.1892, RAnkleRoll: 0.0504}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0033, AngleY: 0.0511}
- name: CrouchRest#10
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0039, LHipRoll: 0.0252, LHipPitch: -0.8566, LKneePitch: 2.1178, LAnklePitch: -1.1909, LAnkleRoll: -0.0244, RHipRoll: -0.0297, RHipPitch: -0.8585, RKneePitch: 2.1173, RAnklePitch: -1.1883, RAnkleRoll: 0.0305}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0008, AngleY: -0.0737}
- name: CrouchRest#11
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0699, LHipRoll: 0.017, LHipPitch: -0.9189, LKneePitch: 2.1178, LAnklePitch: -1.1921, LAnkleRoll: -0.0152, RHipRoll: -0.0258, RHipPitch: -0.9242, RKneePitch: 2.1171, RAnklePitch: -1.1869, RAnkleRoll: 0.0302}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0018, AngleY: -0.0563}
- name: CrouchRest#12
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0617, LHipRoll: -0.0594, LHipPitch: -0.876, LKneePitch: 2.1167, LAnklePitch: -1.1923, LAnkleRoll: 0.0616, RHipRoll: 0.0458, RHipPitch: -0.8815, RKneePitch: 2.1174, RAnklePitch: -1.1881, RAnkleRoll: -0.0466}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0008, AngleY: -0.0046}
- name: CrouchRest#13
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0055, LHipRoll: -0.0465, LHipPitch: -0.8878, LKneePitch: 2.1174, LAnklePitch: -1.1924, LAnkleRoll: 0.0528, RHipRoll: 0.0703, RHipPitch: -0.9221, RKneePitch: 2.1173, RAnklePitch: -1.1591, RAnkleRoll: -0.0654}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0044, AngleY: -0.0331}
- name: CrouchRest#14
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0813, LHipRoll: 0.022, LHipPitch: -0.9265, LKneePitch: 2.1165, LAnklePitch: -1.1929, LAnkleRoll: -0.0218, RHipRoll: -0.0291, RHipPitch: -0.9317, RKneePitch: 2.1168, RAnklePitch: -1.1884, RAnkleRoll: 0.0303}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0004, AngleY: 0.0608}
- name: CrouchRest#15
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0139, LHipRoll: -0.0746, LHipPitch: -0.8454, LKneePitch: 2.1182, LAnklePitch: -1.1908, LAnkleRoll: 0.0757, RHipRoll: -0.0672, RHipPitch: -0.8474, RKneePitch: 2.1173, RAnklePitch: -1.1879, RAnkleRoll: 0.0682}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0019, AngleY: -0.0924}
- name: CrouchRest#16
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0633, LHipRoll: -0.0262, LHipPitch: -0.8437, LKneePitch: 2.1176, LAnklePitch: -1.1923, LAnkleRoll: 0.0316, RHipRoll: 0.0304, RHipPitch: -0.8486, RKneePitch: 2.1171, RAnklePitch: -1.1873, RAnkleRoll: -0.0304}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0016, AngleY: -0.037}
- name: Frog
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3375, LHipRoll: -0.38, LHipPitch: -1.1939, LKneePitch: 2.1151, LAnklePitch: -0.8615, LAnkleRoll: 0.3523, RHipRoll: 0.38, RHipPitch: -1.1934, RKneePitch: 2.1151, RAnklePitch: -0.8617, RAnkleRoll: -0.3521}
  contacts: {LFoot: 0.886, RFoot: 0.897}
  imu: {AngleX: -0.0002, AngleY: 0.2117}
- name: Frog#1
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3902, LHipRoll: -0.3802, LHipPitch: -1.2111, LKneePitch: 2.1162, LAnklePitch: -0.8459, LAnkleRoll: 0.3047, RHipRoll: 0.3799, RHipPitch: -1.1725, RKneePitch: 2.113, RAnklePitch: -0.846, RAnkleRoll: -0.3367}
  contacts: {LFoot: 0.259, RFoot: 1.0}
  imu: {AngleX: -0.0167, AngleY: 0.223}
- name: Frog#2
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.1413, LHipRoll: -0.3802, LHipPitch: -1.1851, LKneePitch: 2.1111, LAnklePitch: -0.8053, LAnkleRoll: 0.3761, RHipRoll: 0.3795, RHipPitch: -1.1931, RKneePitch: 2.1169, RAnklePitch: -0.838, RAnkleRoll: -0.2838}
  contacts: {LFoot: 0.801, RFoot: 1.0}
  imu: {AngleX: 0.0034, AngleY: 0.0174}
- name: Frog#3
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3484, LHipRoll: -0.3806, LHipPitch: -1.1182, LKneePitch: 2.1147, LAnklePitch: -0.9043, LAnkleRoll: 0.3557, RHipRoll: 0.3802, RHipPitch: -1.1789, RKneePitch: 2.1166, RAnklePitch: -0.8783, RAnkleRoll: -0.3756}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: 0.013, AngleY: 0.1915}
- name: Frog#4
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.303, LHipRoll: -0.38, LHipPitch: -1.076, LKneePitch: 2.1072, LAnklePitch: -0.823, LAnkleRoll: 0.3343, RHipRoll: 0.3802, RHipPitch: -1.2025, RKneePitch: 2.1156, RAnklePitch: -0.7489, RAnkleRoll: -0.3273}
  contacts: {LFoot: 0.595, RFoot: 0.909}
  imu: {AngleX: 0.0521, AngleY: 0.0513}
- name: Frog#5
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.2575, LHipRoll: -0.3806, LHipPitch: -1.2827, LKneePitch: 2.1159, LAnklePitch: -0.8912, LAnkleRoll: 0.3793, RHipRoll: 0.3807, RHipPitch: -1.2288, RKneePitch: 2.1001, RAnklePitch: -0.926, RAnkleRoll: -0.3311}
  contacts: {LFoot: 0.844, RFoot: 1.0}
  imu: {AngleX: -0.0263, AngleY: 0.2613}
- name: Frog#6
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3272, LHipRoll: -0.3804, LHipPitch: -1.2099, LKneePitch: 2.1166, LAnklePitch: -0.8753, LAnkleRoll: 0.3609, RHipRoll: 0.3799, RHipPitch: -1.2122, RKneePitch: 2.1138, RAnklePitch: -0.8911, RAnkleRoll: -0.2777}
  contacts: {LFoot: 0.983, RFoot: 1.0}
  imu: {AngleX: -0.0072, AngleY: 0.2297}
- name: Frog#7
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3485, LHipRoll: -0.3798, LHipPitch: -1.1807, LKneePitch: 2.1154, LAnklePitch: -0.8356, LAnkleRoll: 0.2999, RHipRoll: 0.3806, RHipPitch: -1.0971, RKneePitch: 2.1162, RAnklePitch: -0.8978, RAnkleRoll: -0.3924}
  contacts: {LFoot: 0.555, RFoot: 0.977}
  imu: {AngleX: -0.0123, AngleY: 0.1547}
- name: Frog#8
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3224, LHipRoll: -0.3802, LHipPitch: -1.1549, LKneePitch: 2.1182, LAnklePitch: -0.9561, LAnkleRoll: 0.3483, RHipRoll: 0.3804, RHipPitch: -1.2347, RKneePitch: 2.1005, RAnklePitch: -0.801, RAnkleRoll: -0.3509}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: -0.0139, AngleY: 0.2026}
- name: Frog#9
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.2993, LHipRoll: -0.3798, LHipPitch: -1.1938, LKneePitch: 2.1139, LAnklePitch: -0.8996, LAnkleRoll: 0.3114, RHipRoll: 0.3802, RHipPitch: -1.26, RKneePitch: 2.1166, RAnklePitch: -0.8451, RAnkleRoll: -0.331}
  contacts: {LFoot: 1.0, RFoot: 0.652}
  imu: {AngleX: 0.0171, AngleY: 0.2139}
- name: Frog#10
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3498, LHipRoll: -0.38, LHipPitch: -1.1578, LKneePitch: 2.1166, LAnklePitch: -0.8339, LAnkleRoll: 0.3362, RHipRoll: 0.3803, RHipPitch: -1.1777, RKneePitch: 2.1096, RAnklePitch: -0.7873, RAnkleRoll: -0.3737}
  contacts: {LFoot: 0.17, RFoot: 0.884}
  imu: {AngleX: -0.0034, AngleY: 0.1445}
- name: Frog#11
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3345, LHipRoll: -0.3762, LHipPitch: -1.2087, LKneePitch: 2.1096, LAnklePitch: -0.9887, LAnkleRoll: 0.2875, RHipRoll: 0.3805, RHipPitch: -1.2669, RKneePitch: 2.1165, RAnklePitch: -0.9335, RAnkleRoll: -0.3426}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0147, AngleY: 0.3405}
- name: Frog#12
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.363, LHipRoll: -0.38, LHipPitch: -1.1884, LKneePitch: 2.1149, LAnklePitch: -0.7569, LAnkleRoll: 0.3098, RHipRoll: 0.3802, RHipPitch: -1.1753, RKneePitch: 2.1172, RAnklePitch: -0.8062, RAnkleRoll: -0.4111}
  contacts: {LFoot: 0.584, RFoot: 0.0}
  imu: {AngleX: -0.0003, AngleY: 0.1054}
- name: Frog#13
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.2787, LHipRoll: -0.3794, LHipPitch: -1.2812, LKneePitch: 2.1046, LAnklePitch: -0.8622, LAnkleRoll: 0.3287, RHipRoll: 0.38, RHipPitch: -1.2203, RKneePitch: 2.0701, RAnklePitch: -0.8707, RAnkleRoll: -0.2958}
  contacts: {LFoot: 1.0, RFoot: 0.253}
  imu: {AngleX: -0.0464, AngleY: 0.2408}
- name: Frog#14
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.296, LHipRoll: -0.3799, LHipPitch: -1.2111, LKneePitch: 2.1151, LAnklePitch: -0.8015, LAnkleRoll: 0.3253, RHipRoll: 0.3801, RHipPitch: -1.2243, RKneePitch: 2.1167, RAnklePitch: -0.7843, RAnkleRoll: -0.3613}
  contacts: {LFoot: 0.601, RFoot: 0.29}
  imu: {AngleX: 0.0072, AngleY: 0.1305}
- name: Frog#15
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3275, LHipRoll: -0.3804, LHipPitch: -1.2022, LKneePitch: 2.102, LAnklePitch: -0.8737, LAnkleRoll: 0.395, RHipRoll: 0.3805, RHipPitch: -1.1668, RKneePitch: 2.0732, RAnklePitch: -0.8775, RAnkleRoll: -0.337}
  contacts: {LFoot: 0.808, RFoot: 0.956}
  imu: {AngleX: -0.0422, AngleY: 0.2321}
- name: Frog#16
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3634, LHipRoll: -0.3798, LHipPitch: -1.0906, LKneePitch: 2.1145, LAnklePitch: -0.7915, LAnkleRoll: 0.3472, RHipRoll: 0.3802, RHipPitch: -1.1663, RKneePitch: 2.1173, RAnklePitch: -0.7658, RAnkleRoll: -0.3303}
  contacts: {LFoot: 0.625, RFoot: 0.393}
  imu: {AngleX: 0.0313, AngleY: 0.0719}
- name: Frog~1
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3415, LHipRoll: -0.38, LHipPitch: -1.1959, LKneePitch: 2.115, LAnklePitch: -0.8633, LAnkleRoll: 0.352, RHipRoll: 0.38, RHipPitch: -1.1952, RKneePitch: 2.1149, RAnklePitch: -0.8634, RAnkleRoll: -0.3514}
  contacts: {LFoot: 0.933, RFoot: 0.927}
  imu: {AngleX: -0.0005, AngleY: 0.2184}
- name: Frog~2
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3324, LHipRoll: -0.3799, LHipPitch: -1.1902, LKneePitch: 2.1162, LAnklePitch: -0.8556, LAnkleRoll: 0.3513, RHipRoll: 0.3797, RHipPitch: -1.1871, RKneePitch: 2.1151, RAnklePitch: -0.8544, RAnkleRoll: -0.3508}
  contacts: {LFoot: 0.642, RFoot: 0.601}
  imu: {AngleX: -0.0029, AngleY: 0.1941}
- name: Frog~3
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3442, LHipRoll: -0.38, LHipPitch: -1.1984, LKneePitch: 2.1151, LAnklePitch: -0.8658, LAnkleRoll: 0.3519, RHipRoll: 0.38, RHipPitch: -1.1969, RKneePitch: 2.1144, RAnklePitch: -0.8655, RAnkleRoll: -0.3499}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0017, AngleY: 0.225}
- name: Frog~4
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3299, LHipRoll: -0.3797, LHipPitch: -1.1848, LKneePitch: 2.1151, LAnklePitch: -0.8522, LAnkleRoll: 0.35, RHipRoll: 0.3799, RHipPitch: -1.1888, RKneePitch: 2.1165, RAnklePitch: -0.8536, RAnkleRoll: -0.3505}
  contacts: {LFoot: 0.522, RFoot: 0.573}
  imu: {AngleX: 0.004, AngleY: 0.1874}
- name: Frog~5
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3388, LHipRoll: -0.3799, LHipPitch: -1.1918, LKneePitch: 2.1142, LAnklePitch: -0.8602, LAnkleRoll: 0.3493, RHipRoll: 0.38, RHipPitch: -1.1956, RKneePitch: 2.1161, RAnklePitch: -0.862, RAnkleRoll: -0.3533}
  contacts: {LFoot: 0.824, RFoot: 0.863}
  imu: {AngleX: 0.0051, AngleY: 0.2116}
- name: Frog~6
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3436, LHipRoll: -0.38, LHipPitch: -1.1971, LKneePitch: 2.1146, LAnklePitch: -0.8653, LAnkleRoll: 0.3504, RHipRoll: 0.38, RHipPitch: -1.1977, RKneePitch: 2.115, RAnklePitch: -0.8655, RAnkleRoll: -0.3516}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0011, AngleY: 0.224}
- name: Frog~7
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3393, LHipRoll: -0.3799, LHipPitch: -1.1941, LKneePitch: 2.1154, LAnklePitch: -0.8605, LAnkleRoll: 0.3528, RHipRoll: 0.3798, RHipPitch: -1.1928, RKneePitch: 2.115, RAnklePitch: -0.8604, RAnkleRoll: -0.3514}
  contacts: {LFoot: 0.823, RFoot: 0.806}
  imu: {AngleX: -0.0013, AngleY: 0.2114}
- name: Frog~8
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3367, LHipRoll: -0.3798, LHipPitch: -1.1912, LKneePitch: 2.1151, LAnklePitch: -0.8581, LAnkleRoll: 0.352, RHipRoll: 0.3799, RHipPitch: -1.1923, RKneePitch: 2.1156, RAnklePitch: -0.8587, RAnkleRoll: -0.3524}
  contacts: {LFoot: 0.744, RFoot: 0.759}
  imu: {AngleX: 0.0014, AngleY: 0.2053}
- name: Frog~9
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3458, LHipRoll: -0.3801, LHipPitch: -1.2005, LKneePitch: 2.1152, LAnklePitch: -0.868, LAnkleRoll: 0.3524, RHipRoll: 0.3801, RHipPitch: -1.1978, RKneePitch: 2.1139, RAnklePitch: -0.8671, RAnkleRoll: -0.3481}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0036, AngleY: 0.2297}
- name: Frog~10
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3384, LHipRoll: -0.3799, LHipPitch: -1.1935, LKneePitch: 2.1153, LAnklePitch: -0.8603, LAnkleRoll: 0.3527, RHipRoll: 0.3799, RHipPitch: -1.193, RKneePitch: 2.1151, RAnklePitch: -0.8602, RAnkleRoll: -0.3521}
  contacts: {LFoot: 0.824, RFoot: 0.822}
  imu: {AngleX: -0.0004, AngleY: 0.2105}
- name: Frog~11
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3441, LHipRoll: -0.38, LHipPitch: -1.1975, LKneePitch: 2.1148, LAnklePitch: -0.8652, LAnkleRoll: 0.3512, RHipRoll: 0.38, RHipPitch: -1.1972, RKneePitch: 2.1147, RAnklePitch: -0.8651, RAnkleRoll: -0.3509}
  contacts: {LFoot: 1.0, RFoot: 0.997}
  imu: {AngleX: -0.0003, AngleY: 0.224}
- name: Frog~12
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3394, LHipRoll: -0.3798, LHipPitch: -1.1897, LKneePitch: 2.1136, LAnklePitch: -0.8583, LAnkleRoll: 0.3478, RHipRoll: 0.38, RHipPitch: -1.1962, RKneePitch: 2.1168, RAnklePitch: -0.8616, RAnkleRoll: -0.3536}
  contacts: {LFoot: 0.745, RFoot: 0.845}
  imu: {AngleX: 0.0086, AngleY: 0.2096}
- name: Knee
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0151, LHipRoll: -0.0099, LHipPitch: 0.1069, LKneePitch: 1.6186, LAnklePitch: 0.8175, LAnkleRoll: 0.0001, RHipRoll: 0.0098, RHipPitch: 0.1064, RKneePitch: 1.619, RAnklePitch: 0.8171, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0001, AngleY: -0.0704}
- name: Knee#1
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0276, LHipRoll: -0.0074, LHipPitch: 0.0517, LKneePitch: 1.5277, LAnklePitch: 0.8479, LAnkleRoll: 0.0137, RHipRoll: 0.0547, RHipPitch: 0.0922, RKneePitch: 1.6379, RAnklePitch: 0.8037, RAnkleRoll: 0.082}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0251, AngleY: 0.1083}
- name: Knee#2
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0381, LHipRoll: 0.0524, LHipPitch: 0.1598, LKneePitch: 1.6413, LAnklePitch: 0.8626, LAnkleRoll: -0.0583, RHipRoll: -0.0236, RHipPitch: 0.0873, RKneePitch: 1.7181, RAnklePitch: 0.7927, RAnkleRoll: 0.1064}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0031, AngleY: -0.1664}
- name: Knee#3
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0581, LHipRoll: 0.0059, LHipPitch: 0.1967, LKneePitch: 1.6912, LAnklePitch: 0.8508, LAnkleRoll: -0.0011, RHipRoll: -0.0016, RHipPitch: 0.0735, RKneePitch: 1.6458, RAnklePitch: 0.7974, RAnkleRoll: 0.0305}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0259, AngleY: -0.0122}
- name: Knee#4
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0275, LHipRoll: 0.0934, LHipPitch: 0.0739, LKneePitch: 1.5408, LAnklePitch: 0.7811, LAnkleRoll: -0.0278, RHipRoll: 0.1258, RHipPitch: 0.0929, RKneePitch: 1.6593, RAnklePitch: 0.7897, RAnkleRoll: -0.0053}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.033, AngleY: 0.0708}
- name: Knee#5
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.031, LHipRoll: 0.011, LHipPitch: -0.0121, LKneePitch: 1.6205, LAnklePitch: 0.8134, LAnkleRoll: -0.079, RHipRoll: -0.0031, RHipPitch: -0.0066, RKneePitch: 1.6163, RAnklePitch: 0.7899, RAnkleRoll: -0.0693}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0011, AngleY: 0.036}
- name: Knee#6
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0102, LHipRoll: -0.0747, LHipPitch: 0.0832, LKneePitch: 1.6592, LAnklePitch: 0.7677, LAnkleRoll: -0.0299, RHipRoll: 0.0974, RHipPitch: 0.059, RKneePitch: 1.6353, RAnklePitch: 0.7411, RAnkleRoll: -0.03}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0019, AngleY: -0.0368}
- name: Knee#7
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0146, LHipRoll: 0.0828, LHipPitch: 0.111, LKneePitch: 1.6021, LAnklePitch: 0.8412, LAnkleRoll: -0.0318, RHipRoll: -0.012, RHipPitch: 0.1249, RKneePitch: 1.5829, RAnklePitch: 0.7894, RAnkleRoll: -0.0349}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0002, AngleY: -0.0336}
- name: Knee#8
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0234, LHipRoll: -0.059, LHipPitch: 0.1466, LKneePitch: 1.5575, LAnklePitch: 0.8007, LAnkleRoll: -0.0507, RHipRoll: 0.029, RHipPitch: 0.1212, RKneePitch: 1.5861, RAnklePitch: 0.8318, RAnkleRoll: 0.0168}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0059, AngleY: -0.0218}
- name: Knee#9
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.038, LHipRoll: 0.0412, LHipPitch: 0.029, LKneePitch: 1.6332, LAnklePitch: 0.7745, LAnkleRoll: 0.0659, RHipRoll: 0.0353, RHipPitch: 0.0852, RKneePitch: 1.5744, RAnklePitch: 0.8457, RAnkleRoll: -0.0333}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0088, AngleY: 0.0328}
- name: Knee#10
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0122, LHipRoll: -0.0267, LHipPitch: 0.1897, LKneePitch: 1.6178, LAnklePitch: 0.7751, LAnkleRoll: 0.0479, RHipRoll: 0.0538, RHipPitch: 0.1098, RKneePitch: 1.6772, RAnklePitch: 0.8064, RAnkleRoll: -0.0535}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.003, AngleY: -0.116}
- name: Knee#11
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0728, LHipRoll: -0.0151, LHipPitch: 0.1688, LKneePitch: 1.656, LAnklePitch: 0.8523, LAnkleRoll: -0.0612, RHipRoll: -0.0129, RHipPitch: 0.0719, RKneePitch: 1.5901, RAnklePitch: 0.853, RAnkleRoll: -0.0685}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0294, AngleY: 0.0569}
- name: Knee#12
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.021, LHipRoll: 0.0073, LHipPitch: 0.0994, LKneePitch: 1.5354, LAnklePitch: 0.7619, LAnkleRoll: -0.0406, RHipRoll: -0.0047, RHipPitch: 0.1436, RKneePitch: 1.5349, RAnklePitch: 0.8188, RAnkleRoll: -0.0456}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0107, AngleY: 0.0165}
- name: Knee#13
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0135, LHipRoll: -0.0115, LHipPitch: 0.0342, LKneePitch: 1.531, LAnklePitch: 0.799, LAnkleRoll: -0.0134, RHipRoll: -0.0282, RHipPitch: 0.0765, RKneePitch: 1.5735, RAnklePitch: 0.7708, RAnkleRoll: 0.1413}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0101, AngleY: 0.0935}
- name: Knee#14
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0296, LHipRoll: -0.065, LHipPitch: 0.0644, LKneePitch: 1.7059, LAnklePitch: 0.7767, LAnkleRoll: -0.0533, RHipRoll: 0.0608, RHipPitch: 0.1523, RKneePitch: 1.6128, RAnklePitch: 0.8779, RAnkleRoll: -0.0077}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0018, AngleY: -0.0813}
- name: Knee#15
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.1085, LHipRoll: -0.0232, LHipPitch: 0.1202, LKneePitch: 1.6901, LAnklePitch: 0.8608, LAnkleRoll: -0.0138, RHipRoll: 0.0366, RHipPitch: 0.0734, RKneePitch: 1.6647, RAnklePitch: 0.797, RAnkleRoll: -0.0303}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0076, AngleY: -0.1548}
- name: Knee#16
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0201, LHipRoll: 0.0254, LHipPitch: 0.1484, LKneePitch: 1.5691, LAnklePitch: 0.8479, LAnkleRoll: -0.0217, RHipRoll: 0.0521, RHipPitch: 0.1139, RKneePitch: 1.6065, RAnklePitch: 0.814, RAnkleRoll: 0.0147}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0049, AngleY: -0.0388}
- name: Knee~1
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0053, LHipRoll: -0.006, LHipPitch: 0.0899, LKneePitch: 1.6008, LAnklePitch: 0.8172, LAnkleRoll: 0.0002, RHipRoll: 0.0063, RHipPitch: 0.0902, RKneePitch: 1.6007, RAnklePitch: 0.8171, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0002, AngleY: -0.0186}
- name: Knee~2
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0103, LHipRoll: -0.0085, LHipPitch: 0.088, LKneePitch: 1.5965, LAnklePitch: 0.8171, LAnkleRoll: 0.0001, RHipRoll: 0.0039, RHipPitch: 0.0851, RKneePitch: 1.5972, RAnklePitch: 0.8171, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.003, AngleY: -0.0071}
- name: Knee~3
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0039, LHipRoll: -0.006, LHipPitch: 0.0904, LKneePitch: 1.6024, LAnklePitch: 0.817, LAnkleRoll: 0.0002, RHipRoll: 0.0085, RHipPitch: 0.0923, RKneePitch: 1.6019, RAnklePitch: 0.817, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0018, AngleY: -0.0226}
- name: Knee~4
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0057, LHipRoll: -0.0076, LHipPitch: 0.0982, LKneePitch: 1.6093, LAnklePitch: 0.8174, LAnkleRoll: 0.0001, RHipRoll: 0.0069, RHipPitch: 0.0977, RKneePitch: 1.6093, RAnklePitch: 0.8171, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0005, AngleY: -0.0443}
- name: Knee~5
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.007, LHipRoll: -0.004, LHipPitch: 0.0876, LKneePitch: 1.599, LAnklePitch: 0.8174, LAnkleRoll: 0.0001, RHipRoll: 0.0074, RHipPitch: 0.0896, RKneePitch: 1.5988, RAnklePitch: 0.817, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0023, AngleY: -0.0138}
- name: Knee~6
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.002, LHipRoll: -0.0075, LHipPitch: 0.0929, LKneePitch: 1.6032, LAnklePitch: 0.8172, LAnkleRoll: 0.0002, RHipRoll: 0.0054, RHipPitch: 0.0918, RKneePitch: 1.6032, RAnklePitch: 0.8172, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0014, AngleY: -0.0261}
- name: Knee~7
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0024, LHipRoll: -0.0068, LHipPitch: 0.0963, LKneePitch: 1.6075, LAnklePitch: 0.8173, LAnkleRoll: 0.0002, RHipRoll: 0.0071, RHipPitch: 0.0964, RKneePitch: 1.6076, RAnklePitch: 0.8171, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0002, AngleY: -0.0383}
- name: Knee~8
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0139, LHipRoll: -0.0059, LHipPitch: 0.0844, LKneePitch: 1.5941, LAnklePitch: 0.8172, LAnkleRoll: 0.0002, RHipRoll: 0.0063, RHipPitch: 0.084, RKneePitch: 1.5948, RAnklePitch: 0.8169, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0002, AngleY: 0.0007}
- name: Knee~9
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0002, LHipRoll: -0.0063, LHipPitch: 0.0934, LKneePitch: 1.6047, LAnklePitch: 0.8173, LAnkleRoll: 0.0001, RHipRoll: 0.0069, RHipPitch: 0.0938, RKneePitch: 1.6047, RAnklePitch: 0.8171, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0004, AngleY: -0.0303}
- name: Knee~10
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0079, LHipRoll: -0.0098, LHipPitch: 0.102, LKneePitch: 1.6118, LAnklePitch: 0.8172, LAnkleRoll: 0.0001, RHipRoll: 0.0054, RHipPitch: 0.0991, RKneePitch: 1.6119, RAnklePitch: 0.8172, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0034, AngleY: -0.0515}
- name: Knee~11
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0088, LHipRoll: -0.0092, LHipPitch: 0.1021, LKneePitch: 1.6133, LAnklePitch: 0.8173, LAnkleRoll: 0.0001, RHipRoll: 0.0086, RHipPitch: 0.1013, RKneePitch: 1.6136, RAnklePitch: 0.817, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0005, AngleY: -0.0549}
- name: Knee~12
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0158, LHipRoll: -0.0094, LHipPitch: 0.107, LKneePitch: 1.6184, LAnklePitch: 0.8174, LAnkleRoll: 0.0001, RHipRoll: 0.0072, RHipPitch: 0.1057, RKneePitch: 1.6181, RAnklePitch: 0.8172, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0018, AngleY: -0.0701}
- name: Sit
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0048, LHipRoll: 0.649, LHipPitch: -1.5338, LKneePitch: -0.011, LAnklePitch: 0.4509, LAnkleRoll: 0.0028, RHipRoll: -0.6489, RHipPitch: -1.5338, RKneePitch: -0.011, RAnklePitch: 0.4509, RAnkleRoll: -0.0028}
  contacts: {LFoot: 0.736, RFoot: 0.735}
  imu: {AngleX: -0.0, AngleY: -0.0611}
- name: Sit#1
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0645, LHipRoll: 0.6504, LHipPitch: -1.5378, LKneePitch: 0.0414, LAnklePitch: 0.4694, LAnkleRoll: 0.0684, RHipRoll: -0.6853, RHipPitch: -1.4968, RKneePitch: -0.0389, RAnklePitch: 0.4405, RAnkleRoll: -0.0427}
  contacts: {LFoot: 1.0, RFoot: 0.036}
  imu: {AngleX: 0.008, AngleY: -0.125}
- name: Sit#2
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0138, LHipRoll: 0.6905, LHipPitch: -1.538, LKneePitch: 0.0231, LAnklePitch: 0.3992, LAnkleRoll: -0.0802, RHipRoll: -0.6251, RHipPitch: -1.5101, RKneePitch: -0.0353, RAnklePitch: 0.521, RAnkleRoll: -0.0536}
  contacts: {LFoot: 1.0, RFoot: 0.251}
  imu: {AngleX: -0.0051, AngleY: -0.0865}
- name: Sit#3
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.062, LHipRoll: 0.687, LHipPitch: -1.5334, LKneePitch: -0.07, LAnklePitch: 0.5031, LAnkleRoll: 0.0443, RHipRoll: -0.6437, RHipPitch: -1.5363, RKneePitch: -0.0631, RAnklePitch: 0.4166, RAnkleRoll: 0.0577}
  contacts: {LFoot: 0.685, RFoot: 0.737}
  imu: {AngleX: -0.0052, AngleY: 0.0025}
- name: Sit#4
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0397, LHipRoll: 0.6629, LHipPitch: -1.5075, LKneePitch: -0.0611, LAnklePitch: 0.4003, LAnkleRoll: 0.0181, RHipRoll: -0.5904, RHipPitch: -1.5367, RKneePitch: -0.0295, RAnklePitch: 0.4389, RAnkleRoll: 0.0953}
  contacts: {LFoot: 0.517, RFoot: 0.88}
  imu: {AngleX: -0.0108, AngleY: -0.0866}
- name: Sit#5
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0411, LHipRoll: 0.5847, LHipPitch: -1.5049, LKneePitch: -0.0603, LAnklePitch: 0.476, LAnkleRoll: -0.012, RHipRoll: -0.6266, RHipPitch: -1.5364, RKneePitch: 0.0141, RAnklePitch: 0.4171, RAnkleRoll: -0.0139}
  contacts: {LFoot: 0.646, RFoot: 0.746}
  imu: {AngleX: 0.0025, AngleY: -0.0984}
- name: Sit#6
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0171, LHipRoll: 0.4912, LHipPitch: -1.5364, LKneePitch: -0.0532, LAnklePitch: 0.4343, LAnkleRoll: 0.1375, RHipRoll: -0.6395, RHipPitch: -1.5188, RKneePitch: -0.0918, RAnklePitch: 0.3511, RAnkleRoll: -0.0223}
  contacts: {LFoot: 0.736, RFoot: 0.818}
  imu: {AngleX: 0.0183, AngleY: -0.0178}
- name: Sit#7
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0053, LHipRoll: 0.6137, LHipPitch: -1.5312, LKneePitch: 0.0048, LAnklePitch: 0.441, LAnkleRoll: -0.0753, RHipRoll: -0.5965, RHipPitch: -1.536, RKneePitch: 0.022, RAnklePitch: 0.4528, RAnkleRoll: 0.0022}
  contacts: {LFoot: 0.741, RFoot: 0.68}
  imu: {AngleX: -0.0024, AngleY: -0.0737}
- name: Sit#8
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.1041, LHipRoll: 0.7061, LHipPitch: -1.5368, LKneePitch: -0.0424, LAnklePitch: 0.4875, LAnkleRoll: 0.0303, RHipRoll: -0.6026, RHipPitch: -1.5255, RKneePitch: -0.0615, RAnklePitch: 0.5003, RAnkleRoll: -0.0268}
  contacts: {LFoot: 0.894, RFoot: 0.781}
  imu: {AngleX: -0.0116, AngleY: 0.0231}
- name: Sit#9
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0994, LHipRoll: 0.6473, LHipPitch: -1.4945, LKneePitch: 0.0018, LAnklePitch: 0.4144, LAnkleRoll: 0.0312, RHipRoll: -0.6645, RHipPitch: -1.5379, RKneePitch: 0.0767, RAnklePitch: 0.4229, RAnkleRoll: 0.0781}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: -0.0015, AngleY: -0.1715}
- name: Sit#10
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0437, LHipRoll: 0.699, LHipPitch: -1.5371, LKneePitch: -0.0053, LAnklePitch: 0.4348, LAnkleRoll: -0.0039, RHipRoll: -0.683, RHipPitch: -1.5138, RKneePitch: -0.0638, RAnklePitch: 0.4983, RAnkleRoll: -0.0083}
  contacts: {LFoot: 1.0, RFoot: 0.309}
  imu: {AngleX: 0.0004, AngleY: -0.0937}
- name: Sit#11
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0183, LHipRoll: 0.6685, LHipPitch: -1.5366, LKneePitch: -0.0273, LAnklePitch: 0.3801, LAnkleRoll: 0.0067, RHipRoll: -0.6605, RHipPitch: -1.5256, RKneePitch: -0.0694, RAnklePitch: 0.5039, RAnkleRoll: -0.0341}
  contacts: {LFoot: 0.804, RFoot: 0.578}
  imu: {AngleX: -0.0001, AngleY: -0.0358}
- name: Sit#12
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0976, LHipRoll: 0.6279, LHipPitch: -1.492, LKneePitch: -0.0784, LAnklePitch: 0.4356, LAnkleRoll: -0.0096, RHipRoll: -0.6445, RHipPitch: -1.5308, RKneePitch: 0.0445, RAnklePitch: 0.4564, RAnkleRoll: 0.0084}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: -0.0027, AngleY: -0.0209}
- name: Sit#13
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0182, LHipRoll: 0.6376, LHipPitch: -1.4737, LKneePitch: -0.076, LAnklePitch: 0.4383, LAnkleRoll: -0.0356, RHipRoll: -0.5969, RHipPitch: -1.5151, RKneePitch: -0.0134, RAnklePitch: 0.4816, RAnkleRoll: 0.0552}
  contacts: {LFoot: 1.0, RFoot: 0.341}
  imu: {AngleX: -0.007, AngleY: -0.0987}
- name: Sit#14
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0748, LHipRoll: 0.7824, LHipPitch: -1.539, LKneePitch: 0.076, LAnklePitch: 0.4218, LAnkleRoll: -0.0597, RHipRoll: -0.614, RHipPitch: -1.4927, RKneePitch: -0.0427, RAnklePitch: 0.336, RAnkleRoll: 0.0264}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -0.0153, AngleY: -0.0433}
- name: Sit#15
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0441, LHipRoll: 0.6157, LHipPitch: -1.5377, LKneePitch: 0.0416, LAnklePitch: 0.3585, LAnkleRoll: 0.0869, RHipRoll: -0.6841, RHipPitch: -1.5224, RKneePitch: -0.0078, RAnklePitch: 0.4112, RAnkleRoll: -0.0548}
  contacts: {LFoot: 1.0, RFoot: 0.432}
  imu: {AngleX: 0.0098, AngleY: -0.0371}
- name: Sit#16
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0841, LHipRoll: 0.7114, LHipPitch: -1.5364, LKneePitch: 0.0325, LAnklePitch: 0.4233, LAnkleRoll: -0.0331, RHipRoll: -0.7354, RHipPitch: -1.5102, RKneePitch: -0.0073, RAnklePitch: 0.4307, RAnkleRoll: -0.0137}
  contacts: {LFoot: 0.74, RFoot: 0.821}
  imu: {AngleX: 0.0044, AngleY: -0.0212}
- name: Sit~1
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0169, LHipRoll: 0.6478, LHipPitch: -1.519, LKneePitch: -0.0025, LAnklePitch: 0.4527, LAnkleRoll: 0.0023, RHipRoll: -0.6508, RHipPitch: -1.5189, RKneePitch: -0.0033, RAnklePitch: 0.4525, RAnkleRoll: -0.002}
  contacts: {LFoot: 0.505, RFoot: 0.53}
  imu: {AngleX: 0.0009, AngleY: -0.0925}
- name: Sit~2
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0035, LHipRoll: 0.6501, LHipPitch: -1.532, LKneePitch: -0.0102, LAnklePitch: 0.4507, LAnkleRoll: 0.0033, RHipRoll: -0.6482, RHipPitch: -1.5321, RKneePitch: -0.0097, RAnklePitch: 0.4508, RAnkleRoll: -0.0032}
  contacts: {LFoot: 0.722, RFoot: 0.707}
  imu: {AngleX: -0.0006, AngleY: -0.0639}
- name: Sit~3
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0315, LHipRoll: 0.6397, LHipPitch: -1.5088, LKneePitch: 0.0069, LAnklePitch: 0.4561, LAnkleRoll: 0.0012, RHipRoll: -0.6575, RHipPitch: -1.5094, RKneePitch: 0.0002, RAnklePitch: 0.4537, RAnkleRoll: -0.0005}
  contacts: {LFoot: 0.335, RFoot: 0.429}
  imu: {AngleX: 0.0091, AngleY: -0.1124}
- name: Sit~4
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0145, LHipRoll: 0.6506, LHipPitch: -1.5201, LKneePitch: -0.0037, LAnklePitch: 0.4522, LAnkleRoll: 0.0026, RHipRoll: -0.6488, RHipPitch: -1.5202, RKneePitch: -0.0034, RAnklePitch: 0.4523, RAnkleRoll: -0.0025}
  contacts: {LFoot: 0.543, RFoot: 0.531}
  imu: {AngleX: -0.0005, AngleY: -0.0895}
- name: Sit~5
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0023, LHipRoll: 0.6488, LHipPitch: -1.531, LKneePitch: -0.0094, LAnklePitch: 0.4508, LAnkleRoll: 0.0032, RHipRoll: -0.6496, RHipPitch: -1.531, RKneePitch: -0.0096, RAnklePitch: 0.4508, RAnkleRoll: -0.0032}
  contacts: {LFoot: 0.7, RFoot: 0.705}
  imu: {AngleX: 0.0002, AngleY: -0.0658}
- name: Sit~6
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.009, LHipRoll: 0.6483, LHipPitch: -1.5359, LKneePitch: -0.012, LAnklePitch: 0.4503, LAnkleRoll: 0.0034, RHipRoll: -0.6497, RHipPitch: -1.5359, RKneePitch: -0.0123, RAnklePitch: 0.4503, RAnkleRoll: -0.0033}
  contacts: {LFoot: 0.771, RFoot: 0.777}
  imu: {AngleX: 0.0004, AngleY: -0.0558}
- name: Sit~7
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0089, LHipRoll: 0.6487, LHipPitch: -1.5236, LKneePitch: -0.0052, LAnklePitch: 0.452, LAnkleRoll: 0.0027, RHipRoll: -0.6505, RHipPitch: -1.5235, RKneePitch: -0.0058, RAnklePitch: 0.452, RAnkleRoll: -0.0028}
  contacts: {LFoot: 0.582, RFoot: 0.598}
  imu: {AngleX: 0.0005, AngleY: -0.0818}
- name: Sit~8
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0012, LHipRoll: 0.6513, LHipPitch: -1.5304, LKneePitch: -0.0098, LAnklePitch: 0.4507, LAnkleRoll: 0.0033, RHipRoll: -0.6471, RHipPitch: -1.5305, RKneePitch: -0.0086, RAnklePitch: 0.4509, RAnkleRoll: -0.0031}
  contacts: {LFoot: 0.71, RFoot: 0.676}
  imu: {AngleX: -0.0013, AngleY: -0.0671}
- name: Sit~9
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0113, LHipRoll: 0.6492, LHipPitch: -1.522, LKneePitch: -0.0046, LAnklePitch: 0.4522, LAnkleRoll: 0.0022, RHipRoll: -0.6492, RHipPitch: -1.5221, RKneePitch: -0.0046, RAnklePitch: 0.4522, RAnkleRoll: -0.0021}
  contacts: {LFoot: 0.567, RFoot: 0.568}
  imu: {AngleX: -0.0, AngleY: -0.0852}
- name: Sit~10
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0021, LHipRoll: 0.6474, LHipPitch: -1.5312, LKneePitch: -0.0089, LAnklePitch: 0.4509, LAnkleRoll: 0.0031, RHipRoll: -0.6511, RHipPitch: -1.531, RKneePitch: -0.01, RAnklePitch: 0.4508, RAnkleRoll: -0.0033}
  contacts: {LFoot: 0.685, RFoot: 0.715}
  imu: {AngleX: 0.0011, AngleY: -0.0659}
- name: Sit~11
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0168, LHipRoll: 0.6517, LHipPitch: -1.5181, LKneePitch: -0.0031, LAnklePitch: 0.4525, LAnkleRoll: 0.0025, RHipRoll: -0.648, RHipPitch: -1.5184, RKneePitch: -0.0022, RAnklePitch: 0.4527, RAnkleRoll: -0.0024}
  contacts: {LFoot: 0.525, RFoot: 0.498}
  imu: {AngleX: -0.0011, AngleY: -0.0931}
- name: Sit~12
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0003, LHipRoll: 0.6493, LHipPitch: -1.5297, LKneePitch: -0.0087, LAnklePitch: 0.451, LAnkleRoll: 0.0032, RHipRoll: -0.6493, RHipPitch: -1.5297, RKneePitch: -0.0087, RAnklePitch: 0.4511, RAnkleRoll: -0.0031}
  contacts: {LFoot: 0.681, RFoot: 0.681}
  imu: {AngleX: -0.0, AngleY: -0.0687}
- name: SitRelax
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0019, LHipRoll: -0.0, LHipPitch: -1.5361, LKneePitch: 0.6377, LAnklePitch: -0.4593, LAnkleRoll: 0.0, RHipRoll: 0.0005, RHipPitch: -1.5362, RKneePitch: 0.6374, RAnklePitch: -0.4594, RAnkleRoll: 0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0002, AngleY: -0.2747}
- name: SitRelax#1
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0034, LHipRoll: 0.0633, LHipPitch: -1.4353, LKneePitch: 0.7066, LAnklePitch: -0.481, LAnkleRoll: 0.0262, RHipRoll: -0.1515, RHipPitch: -1.4828, RKneePitch: 0.6504, RAnklePitch: -0.4394, RAnkleRoll: -0.022}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0056, AngleY: -0.369}
- name: SitRelax#2
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0643, LHipRoll: 0.0125, LHipPitch: -1.5368, LKneePitch: 0.6537, LAnklePitch: -0.5289, LAnkleRoll: -0.0064, RHipRoll: 0.0384, RHipPitch: -1.5359, RKneePitch: 0.6518, RAnklePitch: -0.463, RAnkleRoll: -0.1123}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0038, AngleY: -0.2461}
- name: SitRelax#3
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0467, LHipRoll: -0.0723, LHipPitch: -1.5369, LKneePitch: 0.7125, LAnklePitch: -0.4863, LAnkleRoll: -0.0149, RHipRoll: 0.0195, RHipPitch: -1.515, RKneePitch: 0.6629, RAnklePitch: -0.5356, RAnkleRoll: -0.0581}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0026, AngleY: -0.32}
- name: SitRelax#4
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.015, LHipRoll: -0.0013, LHipPitch: -1.5364, LKneePitch: 0.612, LAnklePitch: -0.5186, LAnkleRoll: 0.0833, RHipRoll: 0.0656, RHipPitch: -1.5179, RKneePitch: 0.5664, RAnklePitch: -0.4223, RAnkleRoll: -0.0857}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0016, AngleY: -0.2768}
- name: SitRelax#5
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0249, LHipRoll: -0.0476, LHipPitch: -1.5238, LKneePitch: 0.6259, LAnklePitch: -0.4957, LAnkleRoll: 0.027, RHipRoll: -0.033, RHipPitch: -1.5196, RKneePitch: 0.6194, RAnklePitch: -0.3574, RAnkleRoll: -0.0353}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0069, AngleY: -0.2996}
- name: SitRelax#6
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0243, LHipRoll: 0.0042, LHipPitch: -1.5156, LKneePitch: 0.6972, LAnklePitch: -0.4768, LAnkleRoll: 0.1556, RHipRoll: -0.0193, RHipPitch: -1.5063, RKneePitch: 0.684, RAnklePitch: -0.5041, RAnkleRoll: 0.0668}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.002, AngleY: -0.3248}
- name: SitRelax#7
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0189, LHipRoll: -0.0571, LHipPitch: -1.5003, LKneePitch: 0.6102, LAnklePitch: -0.4443, LAnkleRoll: 0.0097, RHipRoll: -0.0877, RHipPitch: -1.5175, RKneePitch: 0.6526, RAnklePitch: -0.4662, RAnkleRoll: -0.0748}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0079, AngleY: -0.2874}
- name: SitRelax#8
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0303, LHipRoll: 0.0704, LHipPitch: -1.5286, LKneePitch: 0.6175, LAnklePitch: -0.4582, LAnkleRoll: -0.015, RHipRoll: 0.0074, RHipPitch: -1.5369, RKneePitch: 0.6161, RAnklePitch: -0.4859, RAnkleRoll: 0.0547}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.006, AngleY: -0.2473}
- name: SitRelax#9
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0368, LHipRoll: -0.024, LHipPitch: -1.5022, LKneePitch: 0.6854, LAnklePitch: -0.3639, LAnkleRoll: -0.0495, RHipRoll: 0.0766, RHipPitch: -1.4857, RKneePitch: 0.645, RAnklePitch: -0.5201, RAnkleRoll: -0.0211}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0032, AngleY: -0.3375}
- name: SitRelax#10
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0038, LHipRoll: -0.0607, LHipPitch: -1.5369, LKneePitch: 0.6411, LAnklePitch: -0.3822, LAnkleRoll: 0.0502, RHipRoll: 0.0022, RHipPitch: -1.5222, RKneePitch: 0.6089, RAnklePitch: -0.5321, RAnkleRoll: -0.0355}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0033, AngleY: -0.2734}
- name: SitRelax#11
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0026, LHipRoll: -0.0204, LHipPitch: -1.4942, LKneePitch: 0.515, LAnklePitch: -0.493, LAnkleRoll: -0.0675, RHipRoll: 0.0175, RHipPitch: -1.5392, RKneePitch: 0.6487, RAnklePitch: -0.4867, RAnkleRoll: -0.0543}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0063, AngleY: -0.2747}
- name: SitRelax#12
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0754, LHipRoll: 0.0614, LHipPitch: -1.5183, LKneePitch: 0.673, LAnklePitch: -0.3945, LAnkleRoll: -0.0044, RHipRoll: 0.0055, RHipPitch: -1.4948, RKneePitch: 0.6216, RAnklePitch: -0.4632, RAnkleRoll: 0.0588}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0035, AngleY: -0.2632}
- name: SitRelax#13
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0437, LHipRoll: -0.0199, LHipPitch: -1.441, LKneePitch: 0.5881, LAnklePitch: -0.4629, LAnkleRoll: -0.055, RHipRoll: -0.0824, RHipPitch: -1.4515, RKneePitch: 0.6212, RAnklePitch: -0.5068, RAnkleRoll: 0.0273}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0057, AngleY: -0.3601}
- name: SitRelax#14
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0227, LHipRoll: 0.0395, LHipPitch: -1.5377, LKneePitch: 0.6333, LAnklePitch: -0.3966, LAnkleRoll: -0.0198, RHipRoll: -0.0085, RHipPitch: -1.5163, RKneePitch: 0.5726, RAnklePitch: -0.5241, RAnkleRoll: 0.006}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0062, AngleY: -0.2826}
- name: SitRelax#15
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0355, LHipRoll: 0.0336, LHipPitch: -1.5382, LKneePitch: 0.84, LAnklePitch: -0.4628, LAnkleRoll: -0.013, RHipRoll: 0.0221, RHipPitch: -1.4741, RKneePitch: 0.6259, RAnklePitch: -0.4559, RAnkleRoll: 0.0292}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0114, AngleY: -0.3533}
- name: SitRelax#16
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0606, LHipRoll: 0.1023, LHipPitch: -1.5215, LKneePitch: 0.6606, LAnklePitch: -0.3909, LAnkleRoll: 0.0416, RHipRoll: -0.0473, RHipPitch: -1.5368, RKneePitch: 0.6667, RAnklePitch: -0.4117, RAnkleRoll: -0.0533}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0109, AngleY: -0.2529}
- name: SitRelax~1
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0322, LHipRoll: -0.0018, LHipPitch: -1.5326, LKneePitch: 0.6443, LAnklePitch: -0.4598, LAnkleRoll: 0.0003, RHipRoll: -0.0001, RHipPitch: -1.4941, RKneePitch: 0.6545, RAnklePitch: -0.4597, RAnkleRoll: 0.0002}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.1244, AngleY: -0.4026}
- name: LyingBack
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0278, LHipRoll: -0.0001, LHipPitch: 0.018, LKneePitch: 0.0032, LAnklePitch: 0.0017, LAnkleRoll: -0.0, RHipRoll: 0.0001, RHipPitch: 0.0191, RKneePitch: 0.0039, RAnklePitch: 0.0017, RAnkleRoll: 0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -2.4639, AngleY: -1.5664}
- name: LyingBack#1
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0497, LHipRoll: 0.0174, LHipPitch: 0.0191, LKneePitch: 0.0451, LAnklePitch: -0.017, LAnkleRoll: -0.0049, RHipRoll: 0.0646, RHipPitch: 0.0135, RKneePitch: 0.0869, RAnklePitch: -0.0081, RAnkleRoll: -0.0237}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -2.3929, AngleY: -1.5195}
- name: LyingBack#2
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0353, LHipRoll: 0.0619, LHipPitch: 0.0504, LKneePitch: 0.0181, LAnklePitch: 0.0114, LAnkleRoll: -0.0111, RHipRoll: -0.0051, RHipPitch: 0.068, RKneePitch: 0.0487, RAnklePitch: 0.0197, RAnkleRoll: 0.0798}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -2.3129, AngleY: -1.4998}
- name: LyingBack#3
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0141, LHipRoll: 0.0038, LHipPitch: 0.0838, LKneePitch: -0.0418, LAnklePitch: 0.0049, LAnkleRoll: -0.0032, RHipRoll: -0.0044, RHipPitch: 0.0584, RKneePitch: 0.0356, RAnklePitch: 0.0373, RAnkleRoll: 0.0562}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -2.4485, AngleY: -1.5291}
- name: LyingBack~1
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0218, LHipRoll: 0.0035, LHipPitch: -0.0122, LKneePitch: -0.0135, LAnklePitch: 0.0015, LAnkleRoll: 0.0001, RHipRoll: 0.0038, RHipPitch: 0.0401, RKneePitch: 0.0149, RAnklePitch: 0.0017, RAnkleRoll: 0.0002}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.5301, AngleY: -1.4565}
- name: LyingBack~2
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.021, LHipRoll: -0.0084, LHipPitch: -0.0132, LKneePitch: -0.0138, LAnklePitch: 0.0016, LAnkleRoll: 0.0001, RHipRoll: 0.0062, RHipPitch: 0.0429, RKneePitch: 0.0164, RAnklePitch: 0.0016, RAnkleRoll: 0.0003}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.5366, AngleY: -1.4452}
- name: LyingBack~3
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: -0.0335, LHipRoll: -0.0126, LHipPitch: -0.0467, LKneePitch: -0.0327, LAnklePitch: 0.0017, LAnkleRoll: 0.0, RHipRoll: 0.0014, RHipPitch: -0.0075, RKneePitch: -0.0102, RAnklePitch: 0.0017, RAnkleRoll: 0.0002}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.8019, AngleY: -1.4464}
- name: LyingBack~4
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: -0.0127, LHipRoll: -0.0022, LHipPitch: 0.0122, LKneePitch: 0.0002, LAnklePitch: 0.0017, LAnkleRoll: -0.0002, RHipRoll: 0.012, RHipPitch: -0.0335, RKneePitch: -0.0249, RAnklePitch: 0.0016, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.0824, AngleY: -1.454}
- name: LyingBack~5
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: -0.0316, LHipRoll: -0.014, LHipPitch: -0.0599, LKneePitch: -0.0398, LAnklePitch: 0.0016, LAnkleRoll: 0.0001, RHipRoll: 0.0005, RHipPitch: 0.0049, RKneePitch: -0.0039, RAnklePitch: 0.0018, RAnkleRoll: 0.0003}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.968, AngleY: -1.3939}
- name: LyingBack~6
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: -0.042, LHipRoll: -0.0029, LHipPitch: -0.0497, LKneePitch: -0.0339, LAnklePitch: 0.0016, LAnkleRoll: 0.0002, RHipRoll: 0.0026, RHipPitch: -0.0182, RKneePitch: -0.0157, RAnklePitch: 0.0017, RAnkleRoll: 0.0002}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.6181, AngleY: -1.4492}
- name: LyingBack~7
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0327, LHipRoll: 0.0001, LHipPitch: 0.0137, LKneePitch: 0.0004, LAnklePitch: 0.0017, LAnkleRoll: -0.0, RHipRoll: 0.0028, RHipPitch: 0.0324, RKneePitch: 0.011, RAnklePitch: 0.0016, RAnkleRoll: 0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.8111, AngleY: -1.5281}
- name: LyingBack~8
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: -0.0008, LHipRoll: 0.0105, LHipPitch: -0.0104, LKneePitch: -0.012, LAnklePitch: 0.0015, LAnkleRoll: -0.0002, RHipRoll: -0.0014, RHipPitch: 0.0005, RKneePitch: -0.0061, RAnklePitch: 0.0017, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.5286, AngleY: -1.5239}
- name: LyingBack~9
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: -0.0307, LHipRoll: -0.0095, LHipPitch: 0.0297, LKneePitch: 0.0101, LAnklePitch: 0.0018, LAnkleRoll: -0.0004, RHipRoll: 0.0304, RHipPitch: -0.0791, RKneePitch: -0.0497, RAnklePitch: 0.0016, RAnkleRoll: -0.0003}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.1091, AngleY: -1.2907}
- name: LyingBack~10
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0102, LHipRoll: 0.003, LHipPitch: -0.0216, LKneePitch: -0.0183, LAnklePitch: 0.0014, LAnkleRoll: 0.0, RHipRoll: 0.0041, RHipPitch: 0.0325, RKneePitch: 0.0114, RAnklePitch: 0.0016, RAnkleRoll: 0.0002}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3944, AngleY: -1.4501}
- name: LyingBack~11
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.021, LHipRoll: -0.0054, LHipPitch: 0.0422, LKneePitch: 0.0161, LAnklePitch: 0.0018, LAnkleRoll: -0.0002, RHipRoll: -0.0081, RHipPitch: -0.0163, RKneePitch: -0.0166, RAnklePitch: 0.0014, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.5209, AngleY: -1.4429}
- name: LyingBack~12
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0123, LHipRoll: -0.0051, LHipPitch: -0.0201, LKneePitch: -0.0187, LAnklePitch: 0.0016, LAnkleRoll: 0.0001, RHipRoll: 0.0069, RHipPitch: 0.0342, RKneePitch: 0.0121, RAnklePitch: 0.0018, RAnkleRoll: 0.0002}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.4182, AngleY: -1.4472}
- name: LyingBelly
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0072, LHipRoll: 0.0009, LHipPitch: -0.01, LKneePitch: 0.0029, LAnklePitch: 0.004, LAnkleRoll: 0.0001, RHipRoll: -0.0008, RHipPitch: -0.01, RKneePitch: 0.0029, RAnklePitch: 0.004, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.42, RFoot: 0.419}
  imu: {AngleX: -3.1366, AngleY: 1.4747}
- name: LyingBelly#1
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.046, LHipRoll: 0.0736, LHipPitch: -0.0226, LKneePitch: 0.0762, LAnklePitch: 0.0001, LAnkleRoll: 0.0019, RHipRoll: -0.0632, RHipPitch: 0.0268, RKneePitch: 0.0004, RAnklePitch: -0.0594, RAnkleRoll: 0.0414}
  contacts: {LFoot: 0.865, RFoot: 0.044}
  imu: {AngleX: -2.9905, AngleY: 1.5109}
- name: LyingBelly#2
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0482, LHipRoll: 0.0718, LHipPitch: 0.0874, LKneePitch: -0.0497, LAnklePitch: -0.0076, LAnkleRoll: 0.0269, RHipRoll: 0.0049, RHipPitch: 0.0035, RKneePitch: 0.1039, RAnklePitch: -0.0595, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.12, RFoot: 0.848}
  imu: {AngleX: -2.9657, AngleY: 1.4937}
- name: LyingBelly#3
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0259, LHipRoll: -0.0074, LHipPitch: -0.0147, LKneePitch: -0.0022, LAnklePitch: 0.0628, LAnkleRoll: 0.0259, RHipRoll: -0.0224, RHipPitch: 0.018, RKneePitch: -0.0659, RAnklePitch: 0.0093, RAnkleRoll: 0.0236}
  contacts: {LFoot: 0.044, RFoot: 0.925}
  imu: {AngleX: -2.909, AngleY: 1.4833}
- name: LyingBelly#4
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0109, LHipRoll: 0.0374, LHipPitch: 0.0035, LKneePitch: -0.0736, LAnklePitch: -0.0589, LAnkleRoll: 0.028, RHipRoll: 0.0062, RHipPitch: -0.0731, RKneePitch: 0.0233, RAnklePitch: -0.0218, RAnkleRoll: 0.0071}
  contacts: {LFoot: 0.569, RFoot: 0.819}
  imu: {AngleX: -2.9765, AngleY: 1.4484}
- name: LyingBelly#5
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.1214, LHipRoll: 0.0918, LHipPitch: -0.0294, LKneePitch: 0.0319, LAnklePitch: 0.022, LAnkleRoll: 0.0491, RHipRoll: 0.0754, RHipPitch: 0.0229, RKneePitch: -0.0385, RAnklePitch: 0.0513, RAnkleRoll: 0.0049}
  contacts: {LFoot: 1.0, RFoot: 0.184}
  imu: {AngleX: -3.0615, AngleY: 1.4442}
- name: LyingBelly#6
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0459, LHipRoll: 0.0827, LHipPitch: 0.0283, LKneePitch: 0.0072, LAnklePitch: -0.0152, LAnkleRoll: 0.0433, RHipRoll: 0.024, RHipPitch: -0.0322, RKneePitch: 0.0237, RAnklePitch: 0.051, RAnkleRoll: -0.002}
  contacts: {LFoot: 0.0, RFoot: 0.648}
  imu: {AngleX: -2.8962, AngleY: 1.4979}
- name: LyingBelly#7
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.009, LHipRoll: 0.027, LHipPitch: -0.0061, LKneePitch: 0.0061, LAnklePitch: -0.1067, LAnkleRoll: -0.0292, RHipRoll: -0.0162, RHipPitch: 0.0181, RKneePitch: -0.0653, RAnklePitch: -0.0087, RAnkleRoll: -0.0126}
  contacts: {LFoot: 0.923, RFoot: 0.966}
  imu: {AngleX: -3.1104, AngleY: 1.4667}
- name: LyingBelly#8
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0431, LHipRoll: -0.0152, LHipPitch: -0.0358, LKneePitch: -0.0134, LAnklePitch: -0.0019, LAnkleRoll: 0.0625, RHipRoll: -0.0174, RHipPitch: -0.0307, RKneePitch: -0.0318, RAnklePitch: 0.0177, RAnkleRoll: -0.0074}
  contacts: {LFoot: 0.322, RFoot: 0.76}
  imu: {AngleX: -3.1094, AngleY: 1.4711}
- name: LyingBelly~1
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0404, LHipRoll: -0.0064, LHipPitch: -0.0421, LKneePitch: -0.0164, LAnklePitch: -0.0016, LAnkleRoll: -0.0005, RHipRoll: -0.0215, RHipPitch: -0.003, RKneePitch: 0.0033, RAnklePitch: -0.0025, RAnkleRoll: -0.0061}
  contacts: {LFoot: 0.03, RFoot: 0.598}
  imu: {AngleX: 1.8567, AngleY: 1.4401}
- name: LyingBelly~2
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0129, LHipRoll: 0.0008, LHipPitch: -0.0226, LKneePitch: -0.0047, LAnklePitch: 0.0014, LAnkleRoll: 0.0004, RHipRoll: 0.0027, RHipPitch: 0.0078, RKneePitch: 0.0133, RAnklePitch: 0.0067, RAnkleRoll: 0.0009}
  contacts: {LFoot: 0.272, RFoot: 0.651}
  imu: {AngleX: 2.1274, AngleY: 1.4514}
- name: LyingBelly~3
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0107, LHipRoll: -0.0132, LHipPitch: 0.0296, LKneePitch: 0.0255, LAnklePitch: 0.0092, LAnkleRoll: -0.0023, RHipRoll: -0.0148, RHipPitch: -0.0084, RKneePitch: 0.0021, RAnklePitch: 0.0005, RAnkleRoll: -0.0016}
  contacts: {LFoot: 0.952, RFoot: 0.514}
  imu: {AngleX: -1.7686, AngleY: 1.4484}
- name: LyingBelly~4
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0023, LHipRoll: 0.0039, LHipPitch: -0.0012, LKneePitch: 0.0077, LAnklePitch: 0.0041, LAnkleRoll: 0.0005, RHipRoll: 0.0068, RHipPitch: 0.003, RKneePitch: 0.0092, RAnklePitch: 0.0039, RAnkleRoll: 0.0005}
  contacts: {LFoot: 0.543, RFoot: 0.607}
  imu: {AngleX: 2.7941, AngleY: 1.5393}
- name: LyingBelly~5
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0182, LHipRoll: -0.0139, LHipPitch: 0.0077, LKneePitch: 0.0134, LAnklePitch: 0.0072, LAnkleRoll: -0.0034, RHipRoll: 0.007, RHipPitch: -0.0369, RKneePitch: -0.0126, RAnklePitch: -0.0002, RAnkleRoll: 0.0004}
  contacts: {LFoot: 0.662, RFoot: 0.06}
  imu: {AngleX: -1.8739, AngleY: 1.4102}
- name: LyingBelly~6
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0114, LHipRoll: -0.005, LHipPitch: -0.0294, LKneePitch: -0.0094, LAnklePitch: -0.0008, LAnkleRoll: -0.0007, RHipRoll: 0.0096, RHipPitch: 0.0127, RKneePitch: 0.0167, RAnklePitch: 0.0087, RAnkleRoll: 0.003}
  contacts: {LFoot: 0.182, RFoot: 0.706}
  imu: {AngleX: 1.8779, AngleY: 1.4198}
- name: LyingBelly~7
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0034, LHipRoll: -0.0463, LHipPitch: 0.0335, LKneePitch: 0.0285, LAnklePitch: 0.0117, LAnkleRoll: -0.0094, RHipRoll: 0.0129, RHipPitch: -0.0413, RKneePitch: -0.0158, RAnklePitch: -0.0014, RAnkleRoll: 0.0004}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -1.8863, AngleY: 1.2444}
- name: LyingBelly~8
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0128, LHipRoll: -0.0195, LHipPitch: -0.0154, LKneePitch: -0.0017, LAnklePitch: 0.0002, LAnkleRoll: -0.0042, RHipRoll: -0.0128, RHipPitch: -0.0148, RKneePitch: -0.0017, RAnklePitch: -0.0003, RAnkleRoll: -0.0012}
  contacts: {LFoot: 0.389, RFoot: 0.412}
  imu: {AngleX: 2.9845, AngleY: 1.532}
- name: LyingBelly~9
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0217, LHipRoll: -0.0028, LHipPitch: 0.0236, LKneePitch: 0.0217, LAnklePitch: 0.0076, LAnkleRoll: -0.0005, RHipRoll: 0.0146, RHipPitch: 0.0166, RKneePitch: 0.0203, RAnklePitch: 0.0118, RAnkleRoll: 0.0037}
  contacts: {LFoot: 0.857, RFoot: 0.716}
  imu: {AngleX: -2.5781, AngleY: 1.5516}
- name: LyingBelly~10
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0547, LHipRoll: -0.0023, LHipPitch: 0.0231, LKneePitch: 0.0223, LAnklePitch: 0.0092, LAnkleRoll: 0.0001, RHipRoll: 0.015, RHipPitch: 0.0509, RKneePitch: 0.0399, RAnklePitch: 0.0166, RAnkleRoll: 0.0049}
  contacts: {LFoot: 0.836, RFoot: 1.0}
  imu: {AngleX: 1.7235, AngleY: 1.4906}
- name: LyingBelly~11
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0053, LHipRoll: 0.0042, LHipPitch: 0.006, LKneePitch: 0.0112, LAnklePitch: 0.0049, LAnkleRoll: 0.0007, RHipRoll: 0.0173, RHipPitch: 0.0046, RKneePitch: 0.0124, RAnklePitch: 0.0076, RAnkleRoll: 0.0034}
  contacts: {LFoot: 0.634, RFoot: 0.598}
  imu: {AngleX: -3.1285, AngleY: 1.5572}
- name: LyingBelly~12
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0046, LHipRoll: -0.0437, LHipPitch: 0.0221, LKneePitch: 0.0231, LAnklePitch: 0.0122, LAnkleRoll: -0.0092, RHipRoll: 0.0084, RHipPitch: -0.0408, RKneePitch: -0.0152, RAnklePitch: -0.0009, RAnkleRoll: -0.0002}
  contacts: {LFoot: 0.897, RFoot: 0.019}
  imu: {AngleX: -1.6535, AngleY: 1.3401}
- name: LyingLeft
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0524, LHipRoll: -0.0608, LHipPitch: 0.4852, LKneePitch: 0.5365, LAnklePitch: -0.0004, LAnkleRoll: -0.0004, RHipRoll: 0.0334, RHipPitch: 0.4744, RKneePitch: 0.5238, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.201, RFoot: 0.0}
  imu: {AngleX: -1.3494, AngleY: 0.1373}
- name: LyingLeft#1
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.079, LHipRoll: -0.0883, LHipPitch: 0.4852, LKneePitch: 0.5053, LAnklePitch: 0.0307, LAnkleRoll: -0.0342, RHipRoll: 0.1016, RHipPitch: 0.4744, RKneePitch: 0.6023, RAnklePitch: -0.0877, RAnkleRoll: 0.0136}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3472, AngleY: 0.1126}
- name: LyingLeft#2
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0097, LHipRoll: -0.1803, LHipPitch: 0.4847, LKneePitch: 0.5925, LAnklePitch: 0.0263, LAnkleRoll: 0.0617, RHipRoll: -0.1453, RHipPitch: 0.4792, RKneePitch: 0.5252, RAnklePitch: -0.0215, RAnkleRoll: -0.0114}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3291, AngleY: 0.0816}
- name: LyingLeft#3
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0668, LHipRoll: -0.2046, LHipPitch: 0.4845, LKneePitch: 0.5106, LAnklePitch: 0.0563, LAnkleRoll: 0.0196, RHipRoll: 0.0701, RHipPitch: 0.4773, RKneePitch: 0.5285, RAnklePitch: -0.0076, RAnkleRoll: -0.0199}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3334, AngleY: 0.0389}
- name: LyingLeft#4
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0744, LHipRoll: -0.0367, LHipPitch: 0.4855, LKneePitch: 0.506, LAnklePitch: 0.0668, LAnkleRoll: -0.0508, RHipRoll: -0.012, RHipPitch: 0.4764, RKneePitch: 0.4878, RAnklePitch: 0.0075, RAnkleRoll: 0.0224}
  contacts: {LFoot: 0.377, RFoot: 0.0}
  imu: {AngleX: -1.3577, AngleY: 0.1442}
- name: LyingLeft#5
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.1258, LHipRoll: -0.0927, LHipPitch: 0.4852, LKneePitch: 0.5054, LAnklePitch: -0.0562, LAnkleRoll: 0.0026, RHipRoll: 0.0238, RHipPitch: 0.4792, RKneePitch: 0.3895, RAnklePitch: 0.0332, RAnkleRoll: -0.0077}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3474, AngleY: 0.087}
- name: LyingLeft#6
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0446, LHipRoll: -0.0499, LHipPitch: 0.4856, LKneePitch: 0.5654, LAnklePitch: -0.0372, LAnkleRoll: -0.0295, RHipRoll: -0.0291, RHipPitch: 0.4755, RKneePitch: 0.4635, RAnklePitch: -0.064, RAnkleRoll: -0.056}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -1.3463, AngleY: 0.145}
- name: LyingLeft#7
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0617, LHipRoll: -0.1003, LHipPitch: 0.4851, LKneePitch: 0.5772, LAnklePitch: 0.0502, LAnkleRoll: -0.039, RHipRoll: -0.0103, RHipPitch: 0.4757, RKneePitch: 0.5309, RAnklePitch: -0.0344, RAnkleRoll: 0.0146}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.316, AngleY: 0.1235}
- name: LyingLeft#8
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: 0.0596, LHipRoll: -0.0139, LHipPitch: 0.4854, LKneePitch: 0.5289, LAnklePitch: 0.0491, LAnkleRoll: -0.0642, RHipRoll: 0.0416, RHipPitch: 0.4687, RKneePitch: 0.5158, RAnklePitch: 0.0469, RAnkleRoll: 0.0149}
  contacts: {LFoot: 0.767, RFoot: 0.0}
  imu: {AngleX: -1.3519, AngleY: 0.2188}
- name: LyingLeft#9
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0335, LHipRoll: -0.0784, LHipPitch: 0.4851, LKneePitch: 0.5032, LAnklePitch: 0.0081, LAnkleRoll: 0.0164, RHipRoll: 0.0537, RHipPitch: 0.4733, RKneePitch: 0.4399, RAnklePitch: -0.0128, RAnkleRoll: -0.0849}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3414, AngleY: 0.1455}
- name: LyingLeft#10
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: 0.0359, LHipRoll: -0.097, LHipPitch: 0.4848, LKneePitch: 0.4625, LAnklePitch: -0.0094, LAnkleRoll: 0.0946, RHipRoll: 0.085, RHipPitch: 0.4696, RKneePitch: 0.5998, RAnklePitch: 0.0244, RAnkleRoll: -0.0152}
  contacts: {LFoot: 0.204, RFoot: 0.0}
  imu: {AngleX: -1.3405, AngleY: 0.17}
- name: LyingLeft#11
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0382, LHipRoll: -0.0261, LHipPitch: 0.4853, LKneePitch: 0.5552, LAnklePitch: 0.0203, LAnkleRoll: -0.0985, RHipRoll: -0.0013, RHipPitch: 0.4738, RKneePitch: 0.5233, RAnklePitch: -0.0271, RAnkleRoll: -0.017}
  contacts: {LFoot: 0.221, RFoot: 0.0}
  imu: {AngleX: -1.3478, AngleY: 0.165}
- name: LyingLeft#12
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.1752, LHipRoll: -0.0763, LHipPitch: 0.4853, LKneePitch: 0.5641, LAnklePitch: 0.0131, LAnkleRoll: -0.029, RHipRoll: 0.1092, RHipPitch: 0.4791, RKneePitch: 0.5006, RAnklePitch: -0.0202, RAnkleRoll: -0.0038}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3494, AngleY: 0.0625}
- name: LyingLeft#13
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.077, LHipRoll: -0.054, LHipPitch: 0.4852, LKneePitch: 0.5098, LAnklePitch: 0.0526, LAnkleRoll: -0.057, RHipRoll: -0.0159, RHipPitch: 0.4767, RKneePitch: 0.5835, RAnklePitch: 0.0241, RAnkleRoll: 0.0581}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3511, AngleY: 0.1354}
- name: LyingLeft#14
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: 0.0225, LHipRoll: -0.0504, LHipPitch: 0.4852, LKneePitch: 0.5426, LAnklePitch: 0.0047, LAnkleRoll: -0.0196, RHipRoll: 0.0577, RHipPitch: 0.4703, RKneePitch: 0.525, RAnklePitch: -0.0075, RAnkleRoll: -0.0513}
  contacts: {LFoot: 0.861, RFoot: 0.0}
  imu: {AngleX: -1.3392, AngleY: 0.184}
- name: LyingLeft#15
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0961, LHipRoll: 0.0229, LHipPitch: 0.4861, LKneePitch: 0.6, LAnklePitch: 0.0156, LAnkleRoll: -0.0866, RHipRoll: -0.0369, RHipPitch: 0.4797, RKneePitch: 0.5857, RAnklePitch: 0.0018, RAnkleRoll: -0.0146}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -1.3826, AngleY: 0.0887}
- name: LyingLeft#16
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0198, LHipRoll: -0.0588, LHipPitch: 0.4851, LKneePitch: 0.5214, LAnklePitch: 0.0626, LAnkleRoll: 0.0172, RHipRoll: 0.0726, RHipPitch: 0.472, RKneePitch: 0.4613, RAnklePitch: 0.0842, RAnkleRoll: -0.0032}
  contacts: {LFoot: 0.164, RFoot: 0.0}
  imu: {AngleX: -1.3478, AngleY: 0.1576}
- name: LyingLeft~1
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.058, LHipRoll: -0.0594, LHipPitch: 0.4853, LKneePitch: 0.5406, LAnklePitch: -0.0006, LAnkleRoll: 0.0015, RHipRoll: 0.0337, RHipPitch: 0.4762, RKneePitch: 0.5242, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3872, AngleY: 0.1046}
- name: LyingLeft~2
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0307, LHipRoll: -0.0246, LHipPitch: 0.484, LKneePitch: 0.5263, LAnklePitch: -0.0002, LAnkleRoll: 0.0018, RHipRoll: 0.0343, RHipPitch: 0.4813, RKneePitch: 0.5269, RAnklePitch: -0.0002, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.5245, AngleY: 0.0462}
- name: LyingLeft~3
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0467, LHipRoll: -0.0537, LHipPitch: 0.4852, LKneePitch: 0.5357, LAnklePitch: -0.0001, LAnkleRoll: 0.0012, RHipRoll: 0.0335, RHipPitch: 0.4743, RKneePitch: 0.5235, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.058, RFoot: 0.0}
  imu: {AngleX: -1.3572, AngleY: 0.1402}
- name: LyingLeft~4
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0416, LHipRoll: -0.0431, LHipPitch: 0.4853, LKneePitch: 0.5396, LAnklePitch: 0.0011, LAnkleRoll: 0.0004, RHipRoll: 0.0336, RHipPitch: 0.474, RKneePitch: 0.5237, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.074, RFoot: 0.0}
  imu: {AngleX: -1.3658, AngleY: 0.1419}
- name: LyingLeft~5
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0185, LHipRoll: -0.1018, LHipPitch: 0.4874, LKneePitch: 0.5619, LAnklePitch: 0.0169, LAnkleRoll: -0.0193, RHipRoll: 0.0308, RHipPitch: 0.4644, RKneePitch: 0.5201, RAnklePitch: -0.0005, RAnkleRoll: 0.0018}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -1.2004, AngleY: 0.311}
- name: LyingLeft~6
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0575, LHipRoll: -0.0537, LHipPitch: 0.4756, LKneePitch: 0.5132, LAnklePitch: -0.0044, LAnkleRoll: -0.0003, RHipRoll: 0.0338, RHipPitch: 0.4751, RKneePitch: 0.5242, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.288, RFoot: 0.0}
  imu: {AngleX: -1.3616, AngleY: 0.1408}
- name: LyingRight
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0524, LHipRoll: -0.0334, LHipPitch: 0.4744, LKneePitch: 0.5238, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0608, RHipPitch: 0.4852, RKneePitch: 0.5365, RAnklePitch: -0.0004, RAnkleRoll: 0.0004}
  contacts: {LFoot: 0.0, RFoot: 0.204}
  imu: {AngleX: 1.3494, AngleY: 0.1372}
- name: LyingRight#1
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0028, LHipRoll: -0.0175, LHipPitch: 0.4722, LKneePitch: 0.5152, LAnklePitch: 0.0691, LAnkleRoll: 0.0365, RHipRoll: 0.0667, RHipPitch: 0.4854, RKneePitch: 0.5198, RAnklePitch: 0.0281, RAnkleRoll: 0.0015}
  contacts: {LFoot: 0.0, RFoot: 0.777}
  imu: {AngleX: 1.3331, AngleY: 0.1702}
- name: LyingRight#2
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: 0.0476, LHipRoll: -0.1098, LHipPitch: 0.469, LKneePitch: 0.5423, LAnklePitch: 0.0532, LAnkleRoll: -0.0258, RHipRoll: 0.059, RHipPitch: 0.485, RKneePitch: 0.5812, RAnklePitch: -0.0533, RAnkleRoll: -0.0125}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.348, AngleY: 0.1759}
- name: LyingRight#3
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: 0.0281, LHipRoll: -0.0705, LHipPitch: 0.4697, LKneePitch: 0.5029, LAnklePitch: -0.0273, LAnkleRoll: -0.015, RHipRoll: 0.0477, RHipPitch: 0.4853, RKneePitch: 0.5648, RAnklePitch: -0.0171, RAnkleRoll: 0.0237}
  contacts: {LFoot: 0.0, RFoot: 0.98}
  imu: {AngleX: 1.3387, AngleY: 0.184}
- name: LyingRight#4
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0058, LHipRoll: -0.032, LHipPitch: 0.4733, LKneePitch: 0.6092, LAnklePitch: -0.0201, LAnkleRoll: 0.0084, RHipRoll: 0.0486, RHipPitch: 0.4855, RKneePitch: 0.5797, RAnklePitch: 0.0582, RAnkleRoll: -0.0792}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3621, AngleY: 0.1505}
- name: LyingRight#5
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: 0.0386, LHipRoll: -0.0678, LHipPitch: 0.4708, LKneePitch: 0.5125, LAnklePitch: -0.0027, LAnkleRoll: 0.0301, RHipRoll: 0.1184, RHipPitch: 0.4849, RKneePitch: 0.5308, RAnklePitch: 0.0001, RAnkleRoll: -0.0013}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3361, AngleY: 0.1477}
- name: LyingRight#6
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0937, LHipRoll: -0.0325, LHipPitch: 0.4775, LKneePitch: 0.5294, LAnklePitch: -0.0099, LAnkleRoll: 0.0337, RHipRoll: 0.1029, RHipPitch: 0.4851, RKneePitch: 0.5766, RAnklePitch: -0.0175, RAnkleRoll: -0.0312}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3437, AngleY: 0.085}
- name: LyingRight#7
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0849, LHipRoll: 0.0456, LHipPitch: 0.4786, LKneePitch: 0.5519, LAnklePitch: -0.018, LAnkleRoll: -0.0003, RHipRoll: 0.0455, RHipPitch: 0.4853, RKneePitch: 0.6372, RAnklePitch: -0.0107, RAnkleRoll: -0.014}
  contacts: {LFoot: 0.0, RFoot: 0.453}
  imu: {AngleX: 1.3578, AngleY: 0.1066}
- name: LyingRight#8
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0619, LHipRoll: -0.0034, LHipPitch: 0.4759, LKneePitch: 0.4555, LAnklePitch: -0.0785, LAnkleRoll: -0.0913, RHipRoll: 0.0114, RHipPitch: 0.486, RKneePitch: 0.6635, RAnklePitch: -0.0315, RAnkleRoll: 0.0046}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3678, AngleY: 0.1379}
- name: LyingRight#9
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: 0.0367, LHipRoll: -0.0164, LHipPitch: 0.4706, LKneePitch: 0.5212, LAnklePitch: -0.061, LAnkleRoll: 0.0284, RHipRoll: 0.0624, RHipPitch: 0.4856, RKneePitch: 0.62, RAnklePitch: -0.0232, RAnkleRoll: -0.0183}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3203, AngleY: 0.1854}
- name: LyingRight#10
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0331, LHipRoll: -0.0144, LHipPitch: 0.4745, LKneePitch: 0.5737, LAnklePitch: 0.0179, LAnkleRoll: 0.0387, RHipRoll: 0.0809, RHipPitch: 0.4857, RKneePitch: 0.5115, RAnklePitch: -0.0495, RAnkleRoll: -0.0556}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3469, AngleY: 0.1369}
- name: LyingRight#11
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0521, LHipRoll: -0.0856, LHipPitch: 0.4739, LKneePitch: 0.4808, LAnklePitch: -0.0471, LAnkleRoll: -0.006, RHipRoll: 0.0496, RHipPitch: 0.4857, RKneePitch: 0.5923, RAnklePitch: -0.0345, RAnkleRoll: -0.0464}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3648, AngleY: 0.123}
- name: LyingRight#12
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0359, LHipRoll: -0.1413, LHipPitch: 0.4709, LKneePitch: 0.5407, LAnklePitch: 0.0051, LAnkleRoll: -0.0199, RHipRoll: 0.058, RHipPitch: 0.4853, RKneePitch: 0.4762, RAnklePitch: 0.0837, RAnkleRoll: -0.0113}
  contacts: {LFoot: 0.0, RFoot: 0.55}
  imu: {AngleX: 1.3512, AngleY: 0.1574}
- name: LyingRight#13
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: 0.0197, LHipRoll: -0.0649, LHipPitch: 0.4709, LKneePitch: 0.5632, LAnklePitch: 0.0196, LAnkleRoll: 0.0704, RHipRoll: 0.0548, RHipPitch: 0.4853, RKneePitch: 0.5129, RAnklePitch: 0.0404, RAnkleRoll: -0.0629}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3593, AngleY: 0.1713}
- name: LyingRight#14
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0571, LHipRoll: 0.0078, LHipPitch: 0.4747, LKneePitch: 0.6012, LAnklePitch: -0.0523, LAnkleRoll: 0.0852, RHipRoll: 0.0542, RHipPitch: 0.4853, RKneePitch: 0.5446, RAnklePitch: 0.0518, RAnkleRoll: 0.0531}
  contacts: {LFoot: 0.0, RFoot: 0.252}
  imu: {AngleX: 1.3338, AngleY: 0.15}
- name: LyingRight#15
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0759, LHipRoll: -0.029, LHipPitch: 0.4748, LKneePitch: 0.562, LAnklePitch: -0.0807, LAnkleRoll: 0.1056, RHipRoll: 0.0777, RHipPitch: 0.4852, RKneePitch: 0.5317, RAnklePitch: -0.0279, RAnkleRoll: 0.0788}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3209, AngleY: 0.1381}
- name: LyingRight#16
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: 0.0069, LHipRoll: -0.1058, LHipPitch: 0.4707, LKneePitch: 0.5476, LAnklePitch: 0.0021, LAnkleRoll: -0.0633, RHipRoll: 0.0904, RHipPitch: 0.485, RKneePitch: 0.5912, RAnklePitch: 0.0003, RAnkleRoll: 0.0732}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3381, AngleY: 0.1427}
- name: LyingRight~1
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0681, LHipRoll: -0.0342, LHipPitch: 0.4785, LKneePitch: 0.5251, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0731, RHipPitch: 0.4852, RKneePitch: 0.5401, RAnklePitch: -0.0005, RAnkleRoll: -0.0015}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.4168, AngleY: 0.0653}
- name: LyingRight~2
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0511, LHipRoll: -0.0337, LHipPitch: 0.4759, LKneePitch: 0.5242, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0489, RHipPitch: 0.4851, RKneePitch: 0.5386, RAnklePitch: -0.0007, RAnkleRoll: -0.0015}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.394, AngleY: 0.1113}
- name: LyingRight~3
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0465, LHipRoll: -0.0332, LHipPitch: 0.4728, LKneePitch: 0.5231, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.1085, RHipPitch: 0.4865, RKneePitch: 0.5543, RAnklePitch: 0.0071, RAnkleRoll: 0.0124}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.2908, AngleY: 0.1444}
- name: LyingRight~4
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0505, LHipRoll: -0.0338, LHipPitch: 0.4763, LKneePitch: 0.5243, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0498, RHipPitch: 0.4852, RKneePitch: 0.5388, RAnklePitch: -0.0007, RAnkleRoll: -0.0015}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.4013, AngleY: 0.1055}
- name: LyingRight~5
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0411, LHipRoll: -0.0342, LHipPitch: 0.4788, LKneePitch: 0.5255, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0317, RHipPitch: 0.483, RKneePitch: 0.5236, RAnklePitch: -0.0006, RAnkleRoll: -0.0016}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.4659, AngleY: 0.0795}
- name: LyingRight~6
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0452, LHipRoll: -0.0335, LHipPitch: 0.4727, LKneePitch: 0.5228, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0929, RHipPitch: 0.4863, RKneePitch: 0.5526, RAnklePitch: 0.0062, RAnkleRoll: 0.0098}
  contacts: {LFoot: 0.0, RFoot: 0.894}
  imu: {AngleX: 1.3078, AngleY: 0.1438}
- name: LyingRight~7
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0223, LHipRoll: -0.0343, LHipPitch: 0.477, LKneePitch: 0.5252, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0142, RHipPitch: 0.4844, RKneePitch: 0.5273, RAnklePitch: -0.0004, RAnkleRoll: -0.0017}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.4618, AngleY: 0.1071}
- name: LyingRight~8
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0532, LHipRoll: -0.0337, LHipPitch: 0.475, LKneePitch: 0.5238, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0517, RHipPitch: 0.4848, RKneePitch: 0.5297, RAnklePitch: -0.0007, RAnkleRoll: -0.0015}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3616, AngleY: 0.1365}
