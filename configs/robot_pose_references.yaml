# Reference postures of ALRobotPose, recorded from the simulated NAO at rest: each posture,
# then 16 variants set a little off (joints N(0, 0.05), torso N(0, 0.03) rad, seed 100) and settled.
# Then 12 with the head and arms anywhere in their range, moved there and settled.
# Regenerate with: python -m services.robotpose.references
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
  joints: {LHipYawPitch: -0.0331, LHipRoll: -0.004, LHipPitch: -0.4733, LKneePitch: 0.6932, LAnklePitch: -0.3828, LAnkleRoll: -0.0008, RHipRoll: 0.0027, RHipPitch: -0.4743, RKneePitch: 0.6961, RAnklePitch: -0.3849, RAnkleRoll: -0.0006}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0015, AngleY: 0.1871}
- name: StandInit~2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0427, LHipRoll: -0.0048, LHipPitch: -0.4819, LKneePitch: 0.686, LAnklePitch: -0.3933, LAnkleRoll: -0.0005, RHipRoll: 0.005, RHipPitch: -0.4811, RKneePitch: 0.6856, RAnklePitch: -0.3935, RAnkleRoll: 0.0007}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0002, AngleY: 0.2207}
- name: StandInit~3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0405, LHipRoll: -0.0046, LHipPitch: -0.4802, LKneePitch: 0.6877, LAnklePitch: -0.3922, LAnkleRoll: -0.0002, RHipRoll: 0.0049, RHipPitch: -0.4797, RKneePitch: 0.6871, RAnklePitch: -0.3917, RAnkleRoll: 0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0003, AngleY: 0.2144}
- name: StandInit~4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0148, LHipRoll: 0.0004, LHipPitch: -0.4604, LKneePitch: 0.7154, LAnklePitch: -0.3674, LAnkleRoll: 0.0021, RHipRoll: 0.0024, RHipPitch: -0.457, RKneePitch: 0.7083, RAnklePitch: -0.3634, RAnkleRoll: 0.0012}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0035, AngleY: 0.1223}
- name: StandInit~5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0164, LHipRoll: -0.001, LHipPitch: -0.4599, LKneePitch: 0.7106, LAnklePitch: -0.3671, LAnkleRoll: 0.0005, RHipRoll: 0.0012, RHipPitch: -0.46, RKneePitch: 0.7103, RAnklePitch: -0.3667, RAnkleRoll: -0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0002, AngleY: 0.1276}
- name: StandInit~6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.034, LHipRoll: -0.0032, LHipPitch: -0.4741, LKneePitch: 0.6948, LAnklePitch: -0.3846, LAnkleRoll: 0.0001, RHipRoll: 0.0036, RHipPitch: -0.4741, RKneePitch: 0.6939, RAnklePitch: -0.3836, RAnkleRoll: 0.0004}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0005, AngleY: 0.1886}
- name: StandInit~7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0369, LHipRoll: -0.0051, LHipPitch: -0.4765, LKneePitch: 0.6881, LAnklePitch: -0.3867, LAnkleRoll: -0.0014, RHipRoll: 0.0031, RHipPitch: -0.4782, RKneePitch: 0.6929, RAnklePitch: -0.3901, RAnkleRoll: -0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0025, AngleY: 0.2024}
- name: StandInit~8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0239, LHipRoll: -0.0014, LHipPitch: -0.4659, LKneePitch: 0.7058, LAnklePitch: -0.3732, LAnkleRoll: 0.0007, RHipRoll: 0.0022, RHipPitch: -0.4644, RKneePitch: 0.7037, RAnklePitch: -0.3723, RAnkleRoll: 0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.001, AngleY: 0.1501}
- name: StandInit~9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0201, LHipRoll: -0.0001, LHipPitch: -0.4634, LKneePitch: 0.7116, LAnklePitch: -0.3703, LAnkleRoll: 0.0017, RHipRoll: 0.0024, RHipPitch: -0.4603, RKneePitch: 0.7056, RAnklePitch: -0.3669, RAnkleRoll: 0.0013}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.003, AngleY: 0.1358}
- name: StandInit~10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0127, LHipRoll: -0.0012, LHipPitch: -0.4564, LKneePitch: 0.7122, LAnklePitch: -0.3634, LAnkleRoll: -0.0001, RHipRoll: 0.0003, RHipPitch: -0.458, RKneePitch: 0.7146, RAnklePitch: -0.3641, RAnkleRoll: -0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0011, AngleY: 0.1159}
- name: StandInit~11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0235, LHipRoll: -0.0011, LHipPitch: -0.4641, LKneePitch: 0.7075, LAnklePitch: -0.3719, LAnkleRoll: 0.0006, RHipRoll: 0.0021, RHipPitch: -0.4636, RKneePitch: 0.7052, RAnklePitch: -0.3699, RAnkleRoll: 0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0012, AngleY: 0.1449}
- name: StandInit~12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0311, LHipRoll: -0.0045, LHipPitch: -0.4697, LKneePitch: 0.6942, LAnklePitch: -0.3775, LAnkleRoll: -0.0018, RHipRoll: 0.0013, RHipPitch: -0.4724, RKneePitch: 0.7018, RAnklePitch: -0.3827, RAnkleRoll: -0.0018}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0039, AngleY: 0.1757}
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
  joints: {LHipYawPitch: 0.0796, LHipRoll: -0.088, LHipPitch: -0.178, LKneePitch: 0.2833, LAnklePitch: -0.0786, LAnkleRoll: 0.0976, RHipRoll: -0.0013, RHipPitch: -0.0533, RKneePitch: 0.2512, RAnklePitch: -0.1479, RAnkleRoll: 0.0222}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0145, AngleY: -0.1058}
- name: Stand#2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.1048, LHipRoll: -0.0112, LHipPitch: -0.1666, LKneePitch: 0.3403, LAnklePitch: -0.2241, LAnkleRoll: -0.0063, RHipRoll: 0.0223, RHipPitch: -0.1212, RKneePitch: 0.329, RAnklePitch: -0.2592, RAnkleRoll: -0.0264}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0071, AngleY: 0.1254}
- name: Stand#3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0452, LHipRoll: 0.0354, LHipPitch: -0.1604, LKneePitch: 0.213, LAnklePitch: -0.1384, LAnkleRoll: -0.0358, RHipRoll: -0.0118, RHipPitch: -0.1346, RKneePitch: 0.255, RAnklePitch: -0.2066, RAnkleRoll: 0.0101}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0064, AngleY: 0.0534}
- name: Stand#4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0042, LHipRoll: -0.0043, LHipPitch: -0.1948, LKneePitch: 0.3463, LAnklePitch: -0.1652, LAnkleRoll: -0.0023, RHipRoll: -0.0013, RHipPitch: -0.121, RKneePitch: 0.2973, RAnklePitch: -0.1671, RAnkleRoll: 0.0027}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0001, AngleY: -0.0053}
- name: Stand#5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.123, LHipRoll: -0.0151, LHipPitch: -0.1669, LKneePitch: 0.3616, LAnklePitch: -0.2164, LAnkleRoll: 0.0313, RHipRoll: 0.0298, RHipPitch: -0.0948, RKneePitch: 0.275, RAnklePitch: -0.1958, RAnkleRoll: -0.0134}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0142, AngleY: 0.1059}
- name: Stand#6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0723, LHipRoll: 0.0499, LHipPitch: -0.185, LKneePitch: 0.3336, LAnklePitch: -0.0489, LAnkleRoll: -0.0168, RHipRoll: -0.0251, RHipPitch: -0.0974, RKneePitch: 0.2698, RAnklePitch: -0.0755, RAnkleRoll: 0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0335, AngleY: -0.1526}
- name: Stand#7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0224, LHipRoll: 0.0362, LHipPitch: -0.1819, LKneePitch: 0.3893, LAnklePitch: -0.1895, LAnkleRoll: -0.0065, RHipRoll: -0.0016, RHipPitch: -0.1444, RKneePitch: 0.3143, RAnklePitch: -0.1506, RAnkleRoll: 0.0798}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.03, AngleY: -0.0355}
- name: Stand#8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0313, LHipRoll: -0.0719, LHipPitch: -0.1815, LKneePitch: 0.378, LAnklePitch: -0.2162, LAnkleRoll: 0.0554, RHipRoll: -0.059, RHipPitch: -0.2194, RKneePitch: 0.3864, RAnklePitch: -0.1881, RAnkleRoll: 0.0429}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.004, AngleY: -0.0028}
- name: Stand#9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0673, LHipRoll: -0.0295, LHipPitch: -0.1966, LKneePitch: 0.3157, LAnklePitch: -0.1415, LAnkleRoll: 0.0088, RHipRoll: 0.0259, RHipPitch: -0.2013, RKneePitch: 0.3551, RAnklePitch: -0.1774, RAnkleRoll: -0.0335}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0101, AngleY: 0.0697}
- name: Stand#10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0895, LHipRoll: -0.0427, LHipPitch: -0.2464, LKneePitch: 0.4103, LAnklePitch: -0.0577, LAnkleRoll: 0.0255, RHipRoll: 0.0786, RHipPitch: -0.1806, RKneePitch: 0.2906, RAnklePitch: -0.129, RAnkleRoll: -0.0075}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0585, AngleY: -0.1693}
- name: Stand#11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0275, LHipRoll: 0.0561, LHipPitch: -0.1301, LKneePitch: 0.2723, LAnklePitch: -0.1121, LAnkleRoll: -0.05, RHipRoll: 0.0057, RHipPitch: -0.1597, RKneePitch: 0.3088, RAnklePitch: -0.1213, RAnkleRoll: 0.0012}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0003, AngleY: -0.0503}
- name: Stand#12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0113, LHipRoll: 0.0068, LHipPitch: -0.1673, LKneePitch: 0.2942, LAnklePitch: -0.1765, LAnkleRoll: -0.0511, RHipRoll: -0.0411, RHipPitch: -0.1617, RKneePitch: 0.3404, RAnklePitch: -0.1452, RAnkleRoll: 0.0013}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0379, AngleY: -0.0262}
- name: Stand#13
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0223, LHipRoll: 0.0288, LHipPitch: -0.1241, LKneePitch: 0.2642, LAnklePitch: -0.0726, LAnkleRoll: -0.0664, RHipRoll: -0.0051, RHipPitch: -0.1353, RKneePitch: 0.2816, RAnklePitch: -0.0457, RAnkleRoll: -0.0207}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0207, AngleY: -0.1186}
- name: Stand#14
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0209, LHipRoll: 0.0176, LHipPitch: -0.1254, LKneePitch: 0.2793, LAnklePitch: -0.1468, LAnkleRoll: -0.0238, RHipRoll: -0.0108, RHipPitch: -0.1002, RKneePitch: 0.3026, RAnklePitch: -0.1979, RAnkleRoll: 0.0069}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0054, AngleY: 0.0081}
- name: Stand#15
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0032, LHipRoll: 0.0013, LHipPitch: -0.1872, LKneePitch: 0.4161, LAnklePitch: -0.1879, LAnkleRoll: 0.0059, RHipRoll: 0.029, RHipPitch: -0.1944, RKneePitch: 0.399, RAnklePitch: -0.1648, RAnkleRoll: -0.0199}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0041, AngleY: -0.0399}
- name: Stand#16
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0389, LHipRoll: 0.0504, LHipPitch: -0.2197, LKneePitch: 0.2112, LAnklePitch: -0.1895, LAnkleRoll: -0.0512, RHipRoll: 0.042, RHipPitch: -0.2404, RKneePitch: 0.2433, RAnklePitch: -0.2019, RAnkleRoll: -0.0388}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0017, AngleY: 0.2264}
- name: Stand~1
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0158, LHipRoll: -0.0005, LHipPitch: -0.1795, LKneePitch: 0.3, LAnklePitch: -0.163, LAnkleRoll: 0.001, RHipRoll: 0.0009, RHipPitch: -0.1786, RKneePitch: 0.2989, RAnklePitch: -0.1626, RAnkleRoll: -0.0004}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0005, AngleY: 0.053}
- name: Stand~2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0052, LHipRoll: -0.0007, LHipPitch: -0.1706, LKneePitch: 0.3093, LAnklePitch: -0.1519, LAnkleRoll: 0.0011, RHipRoll: 0.0007, RHipPitch: -0.1706, RKneePitch: 0.3093, RAnklePitch: -0.152, RAnkleRoll: -0.0011}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0, AngleY: 0.0156}
- name: Stand~3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0029, LHipRoll: -0.0004, LHipPitch: -0.1716, LKneePitch: 0.3123, LAnklePitch: -0.1515, LAnkleRoll: 0.0025, RHipRoll: 0.0019, RHipPitch: -0.1679, RKneePitch: 0.308, RAnklePitch: -0.1506, RAnkleRoll: -0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.002, AngleY: 0.0114}
- name: Stand~4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0124, LHipRoll: -0.0007, LHipPitch: -0.1762, LKneePitch: 0.3013, LAnklePitch: -0.1598, LAnkleRoll: 0.0004, RHipRoll: 0.0002, RHipPitch: -0.1773, RKneePitch: 0.3028, RAnklePitch: -0.1603, RAnkleRoll: -0.0011}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0007, AngleY: 0.0428}
- name: Stand~5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0004, LHipRoll: 0.0002, LHipPitch: -0.1679, LKneePitch: 0.3112, LAnklePitch: -0.1503, LAnkleRoll: 0.0002, RHipRoll: -0.0002, RHipPitch: -0.1688, RKneePitch: 0.3116, RAnklePitch: -0.1498, RAnkleRoll: -0.0007}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0002, AngleY: 0.0058}
- name: Stand~6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0317, LHipRoll: -0.0022, LHipPitch: -0.1931, LKneePitch: 0.2833, LAnklePitch: -0.1822, LAnkleRoll: 0.0011, RHipRoll: 0.0028, RHipPitch: -0.193, RKneePitch: 0.2821, RAnklePitch: -0.1807, RAnkleRoll: -0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0007, AngleY: 0.1148}
- name: Stand~7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0173, LHipRoll: -0.0012, LHipPitch: -0.1818, LKneePitch: 0.2951, LAnklePitch: -0.167, LAnkleRoll: 0.0006, RHipRoll: 0.0007, RHipPitch: -0.1821, RKneePitch: 0.296, RAnklePitch: -0.1676, RAnkleRoll: -0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0005, AngleY: 0.0656}
- name: Stand~8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0043, LHipRoll: 0.0004, LHipPitch: -0.171, LKneePitch: 0.3093, LAnklePitch: -0.154, LAnkleRoll: 0.0009, RHipRoll: 0.0004, RHipPitch: -0.1709, RKneePitch: 0.3076, RAnklePitch: -0.1524, RAnkleRoll: -0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0007, AngleY: 0.0175}
- name: Stand~9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0094, LHipRoll: -0.0003, LHipPitch: -0.1739, LKneePitch: 0.3042, LAnklePitch: -0.1578, LAnkleRoll: 0.0005, RHipRoll: 0.0001, RHipPitch: -0.1752, RKneePitch: 0.3047, RAnklePitch: -0.1572, RAnkleRoll: -0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0002, AngleY: 0.0333}
- name: Stand~10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0146, LHipRoll: -0.0006, LHipPitch: -0.1797, LKneePitch: 0.2975, LAnklePitch: -0.1651, LAnkleRoll: 0.0005, RHipRoll: 0.0007, RHipPitch: -0.1803, RKneePitch: 0.298, RAnklePitch: -0.1649, RAnkleRoll: -0.0009}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0002, AngleY: 0.0571}
- name: Stand~11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0145, LHipRoll: -0.0003, LHipPitch: -0.1793, LKneePitch: 0.3002, LAnklePitch: -0.1633, LAnkleRoll: 0.0011, RHipRoll: 0.0009, RHipPitch: -0.1784, RKneePitch: 0.2987, RAnklePitch: -0.1625, RAnkleRoll: -0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0007, AngleY: 0.052}
- name: Stand~12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0017, LHipRoll: -0.0013, LHipPitch: -0.1673, LKneePitch: 0.3143, LAnklePitch: -0.1471, LAnkleRoll: 0.002, RHipRoll: 0.0017, RHipPitch: -0.166, RKneePitch: 0.3132, RAnklePitch: -0.1473, RAnkleRoll: -0.0015}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0005, AngleY: -0.0027}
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
  joints: {LHipYawPitch: 0.032, LHipRoll: -0.0798, LHipPitch: -0.0405, LKneePitch: 0.007, LAnklePitch: -0.0643, LAnkleRoll: 0.0764, RHipRoll: 0.0324, RHipPitch: -0.0135, RKneePitch: -0.0857, RAnklePitch: -0.0132, RAnkleRoll: -0.0427}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.006, AngleY: 0.0872}
- name: StandZero#2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0762, LHipRoll: -0.0007, LHipPitch: -0.1217, LKneePitch: 0.0691, LAnklePitch: -0.0127, LAnkleRoll: -0.007, RHipRoll: 0.0562, RHipPitch: 0.024, RKneePitch: -0.0541, RAnklePitch: -0.036, RAnkleRoll: -0.0613}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.007, AngleY: 0.1202}
- name: StandZero#3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0135, LHipRoll: -0.0094, LHipPitch: 0.0319, LKneePitch: -0.0166, LAnklePitch: 0.0017, LAnkleRoll: -0.0046, RHipRoll: -0.0222, RHipPitch: -0.0426, RKneePitch: -0.0317, RAnklePitch: 0.0887, RAnkleRoll: 0.0119}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0085, AngleY: -0.0068}
- name: StandZero#4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0151, LHipRoll: -0.0216, LHipPitch: 0.0059, LKneePitch: 0.0501, LAnklePitch: -0.1007, LAnkleRoll: 0.0197, RHipRoll: -0.0704, RHipPitch: -0.0056, RKneePitch: -0.0085, RAnklePitch: -0.0334, RAnkleRoll: 0.0732}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0004, AngleY: 0.0571}
- name: StandZero#5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0564, LHipRoll: -0.0163, LHipPitch: -0.0654, LKneePitch: 0.0171, LAnklePitch: 0.1157, LAnkleRoll: 0.0094, RHipRoll: -0.0323, RHipPitch: -0.0233, RKneePitch: -0.0055, RAnklePitch: 0.1004, RAnkleRoll: 0.0408}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0045, AngleY: -0.0315}
- name: StandZero#6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0681, LHipRoll: 0.1075, LHipPitch: 0.0143, LKneePitch: -0.0933, LAnklePitch: -0.041, LAnkleRoll: 0.045, RHipRoll: -0.011, RHipPitch: -0.013, RKneePitch: -0.0935, RAnklePitch: -0.0204, RAnkleRoll: -0.008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0268, AngleY: 0.1732}
- name: StandZero#7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.025, LHipRoll: -0.0049, LHipPitch: -0.094, LKneePitch: 0.0255, LAnklePitch: -0.0341, LAnkleRoll: 0.024, RHipRoll: 0.0025, RHipPitch: -0.1124, RKneePitch: -0.0474, RAnklePitch: 0.0574, RAnkleRoll: -0.0151}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0073, AngleY: 0.1204}
- name: StandZero#8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0896, LHipRoll: -0.0355, LHipPitch: -0.0071, LKneePitch: 0.0064, LAnklePitch: -0.1108, LAnkleRoll: 0.0526, RHipRoll: 0.1182, RHipPitch: -0.0806, RKneePitch: 0.0107, RAnklePitch: -0.04, RAnkleRoll: -0.0338}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0248, AngleY: 0.1753}
- name: StandZero#9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0226, LHipRoll: -0.008, LHipPitch: -0.0938, LKneePitch: -0.057, LAnklePitch: 0.0108, LAnkleRoll: 0.037, RHipRoll: -0.0155, RHipPitch: -0.0219, RKneePitch: -0.0929, RAnklePitch: -0.0301, RAnkleRoll: -0.0012}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0192, AngleY: 0.1591}
- name: StandZero#10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0313, LHipRoll: 0.1179, LHipPitch: -0.0303, LKneePitch: -0.0065, LAnklePitch: -0.0849, LAnkleRoll: -0.0017, RHipRoll: 0.0371, RHipPitch: -0.0754, RKneePitch: -0.004, RAnklePitch: -0.0382, RAnkleRoll: 0.0014}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.002, AngleY: 0.1432}
- name: StandZero#11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0824, LHipRoll: -0.0291, LHipPitch: -0.0206, LKneePitch: -0.082, LAnklePitch: 0.0252, LAnkleRoll: 0.0069, RHipRoll: -0.0227, RHipPitch: 0.0276, RKneePitch: 0.0467, RAnklePitch: -0.1536, RAnkleRoll: 0.0165}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0157, AngleY: 0.1378}
- name: StandZero#12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0935, LHipRoll: 0.0217, LHipPitch: -0.0391, LKneePitch: -0.0286, LAnklePitch: -0.0591, LAnkleRoll: -0.0074, RHipRoll: 0.0401, RHipPitch: -0.1142, RKneePitch: -0.0246, RAnklePitch: 0.0142, RAnkleRoll: 0.0355}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0219, AngleY: 0.1934}
- name: StandZero#13
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0252, LHipRoll: 0.017, LHipPitch: 0.0768, LKneePitch: -0.0846, LAnklePitch: 0.0208, LAnkleRoll: -0.014, RHipRoll: -0.028, RHipPitch: -0.0164, RKneePitch: 0.0611, RAnklePitch: -0.0313, RAnkleRoll: 0.062}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0079, AngleY: 0.0044}
- name: StandZero#14
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0426, LHipRoll: 0.0403, LHipPitch: 0.0123, LKneePitch: -0.0583, LAnklePitch: -0.013, LAnkleRoll: 0.0037, RHipRoll: 0.0122, RHipPitch: -0.0376, RKneePitch: -0.0303, RAnklePitch: 0.0136, RAnkleRoll: -0.1062}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0392, AngleY: 0.0875}
- name: StandZero#15
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0537, LHipRoll: -0.0057, LHipPitch: -0.0769, LKneePitch: -0.0671, LAnklePitch: 0.1108, LAnkleRoll: -0.0254, RHipRoll: -0.0261, RHipPitch: -0.0087, RKneePitch: -0.0936, RAnklePitch: 0.0702, RAnkleRoll: 0.0244}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0041, AngleY: 0.0702}
- name: StandZero#16
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0208, LHipRoll: -0.0444, LHipPitch: -0.0806, LKneePitch: 0.0251, LAnklePitch: -0.038, LAnkleRoll: 0.0611, RHipRoll: -0.0002, RHipPitch: -0.0715, RKneePitch: -0.0489, RAnklePitch: 0.0281, RAnkleRoll: 0.024}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0107, AngleY: 0.0787}
- name: StandZero~1
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0191, LHipRoll: -0.0006, LHipPitch: -0.0117, LKneePitch: -0.0134, LAnklePitch: -0.0147, LAnkleRoll: -0.0001, RHipRoll: -0.0001, RHipPitch: -0.0112, RKneePitch: -0.0136, RAnklePitch: -0.0153, RAnkleRoll: -0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0009, AngleY: 0.053}
- name: StandZero~2
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0053, LHipRoll: 0.0006, LHipPitch: 0.0, LKneePitch: 0.0001, LAnklePitch: 0.0, LAnkleRoll: 0.0001, RHipRoll: -0.0007, RHipPitch: 0.0, RKneePitch: 0.0001, RAnklePitch: 0.0, RAnkleRoll: -0.0002}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0001, AngleY: 0.0021}
- name: StandZero~3
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0204, LHipRoll: 0.0, LHipPitch: -0.0119, LKneePitch: -0.014, LAnklePitch: -0.0155, LAnkleRoll: 0.0008, RHipRoll: 0.0006, RHipPitch: -0.0122, RKneePitch: -0.0137, RAnklePitch: -0.015, RAnkleRoll: 0.0001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0008, AngleY: 0.0551}
- name: StandZero~4
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0307, LHipRoll: -0.0014, LHipPitch: -0.0204, LKneePitch: -0.0234, LAnklePitch: -0.0257, LAnkleRoll: 0.0004, RHipRoll: 0.0014, RHipPitch: -0.0204, RKneePitch: -0.0234, RAnklePitch: -0.0256, RAnkleRoll: -0.0004}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0, AngleY: 0.0914}
- name: StandZero~5
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0116, LHipRoll: 0.0004, LHipPitch: -0.0055, LKneePitch: -0.0065, LAnklePitch: -0.0074, LAnkleRoll: 0.0005, RHipRoll: -0.0002, RHipPitch: -0.0056, RKneePitch: -0.0064, RAnklePitch: -0.0072, RAnkleRoll: -0.0002}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0003, AngleY: 0.0266}
- name: StandZero~6
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0008, LHipRoll: 0.0007, LHipPitch: 0.0031, LKneePitch: 0.0037, LAnklePitch: 0.0038, LAnkleRoll: 0.0002, RHipRoll: -0.0007, RHipPitch: 0.0031, RKneePitch: 0.0037, RAnklePitch: 0.0039, RAnkleRoll: -0.0001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0001, AngleY: -0.0117}
- name: StandZero~7
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0305, LHipRoll: -0.0019, LHipPitch: -0.0205, LKneePitch: -0.0232, LAnklePitch: -0.0252, LAnkleRoll: -0.0004, RHipRoll: 0.0007, RHipPitch: -0.0195, RKneePitch: -0.0236, RAnklePitch: -0.0263, RAnkleRoll: -0.001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0014, AngleY: 0.091}
- name: StandZero~8
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0065, LHipRoll: 0.0004, LHipPitch: -0.0017, LKneePitch: -0.002, LAnklePitch: -0.0025, LAnkleRoll: 0.0, RHipRoll: -0.0007, RHipPitch: -0.0017, RKneePitch: -0.002, RAnklePitch: -0.0025, RAnkleRoll: -0.0004}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0004, AngleY: 0.0095}
- name: StandZero~9
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0099, LHipRoll: -0.0007, LHipPitch: 0.0087, LKneePitch: 0.0114, LAnklePitch: 0.0132, LAnkleRoll: 0.0015, RHipRoll: 0.0013, RHipPitch: 0.0107, RKneePitch: 0.0113, RAnklePitch: 0.0114, RAnkleRoll: -0.0008}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0007, AngleY: -0.0427}
- name: StandZero~10
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0087, LHipRoll: 0.0004, LHipPitch: -0.0037, LKneePitch: -0.0044, LAnklePitch: -0.0051, LAnkleRoll: 0.0003, RHipRoll: -0.0004, RHipPitch: -0.0036, RKneePitch: -0.0044, RAnklePitch: -0.0052, RAnkleRoll: -0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0, AngleY: 0.0182}
- name: StandZero~11
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: -0.0061, LHipRoll: 0.0007, LHipPitch: -0.0012, LKneePitch: -0.0013, LAnklePitch: -0.0016, LAnkleRoll: 0.0004, RHipRoll: -0.0004, RHipPitch: -0.0012, RKneePitch: -0.0013, RAnklePitch: -0.0016, RAnkleRoll: -0.0001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0003, AngleY: 0.0071}
- name: StandZero~12
  class: standing
  pose: Stand
  family: Standing
  joints: {LHipYawPitch: 0.0216, LHipRoll: -0.0045, LHipPitch: 0.0164, LKneePitch: 0.0178, LAnklePitch: 0.0183, LAnkleRoll: 0.0026, RHipRoll: 0.0039, RHipPitch: 0.0141, RKneePitch: 0.0178, RAnklePitch: 0.0204, RAnkleRoll: -0.0033}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0006, AngleY: -0.0706}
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
  joints: {LHipYawPitch: -0.0153, LHipRoll: 0.0182, LHipPitch: -0.8479, LKneePitch: 2.1179, LAnklePitch: -1.1726, LAnkleRoll: 0.0201, RHipRoll: 0.0194, RHipPitch: -0.8566, RKneePitch: 2.1034, RAnklePitch: -1.1502, RAnkleRoll: 0.0363}
  contacts: {LFoot: 1.0, RFoot: 0.908}
  imu: {AngleX: -0.0273, AngleY: -0.0865}
- name: Crouch#2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0374, LHipRoll: -0.0404, LHipPitch: -0.9326, LKneePitch: 2.1138, LAnklePitch: -1.1356, LAnkleRoll: -0.0014, RHipRoll: -0.016, RHipPitch: -0.9131, RKneePitch: 2.1164, RAnklePitch: -1.1589, RAnkleRoll: -0.0043}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0152, AngleY: -0.018}
- name: Crouch#3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.1228, LHipRoll: 0.0586, LHipPitch: -0.8641, LKneePitch: 2.1133, LAnklePitch: -1.1925, LAnkleRoll: -0.0898, RHipRoll: -0.0215, RHipPitch: -0.8938, RKneePitch: 2.1176, RAnklePitch: -1.1706, RAnkleRoll: 0.0126}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0077, AngleY: 0.0331}
- name: Crouch#4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0089, LHipRoll: 0.0485, LHipPitch: -0.9385, LKneePitch: 2.1199, LAnklePitch: -1.1841, LAnkleRoll: 0.0352, RHipRoll: 0.0477, RHipPitch: -0.8932, RKneePitch: 2.0999, RAnklePitch: -1.142, RAnkleRoll: 0.0554}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0834, AngleY: -0.0039}
- name: Crouch#5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0358, LHipRoll: -0.039, LHipPitch: -0.8721, LKneePitch: 2.1153, LAnklePitch: -1.1901, LAnkleRoll: 0.0259, RHipRoll: -0.0643, RHipPitch: -0.8065, RKneePitch: 2.0529, RAnklePitch: -1.1907, RAnkleRoll: 0.0914}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0309, AngleY: -0.0283}
- name: Crouch#6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0834, LHipRoll: 0.0355, LHipPitch: -0.8418, LKneePitch: 2.1196, LAnklePitch: -1.1906, LAnkleRoll: 0.0449, RHipRoll: 0.0129, RHipPitch: -0.9778, RKneePitch: 2.1123, RAnklePitch: -1.0449, RAnkleRoll: -0.0088}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0025, AngleY: -0.1478}
- name: Crouch#7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0332, LHipRoll: -0.0106, LHipPitch: -0.8179, LKneePitch: 2.0988, LAnklePitch: -1.1931, LAnkleRoll: 0.0034, RHipRoll: 0.0262, RHipPitch: -0.8385, RKneePitch: 2.1132, RAnklePitch: -1.1876, RAnkleRoll: -0.0379}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0111, AngleY: -0.111}
- name: Crouch#8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0458, LHipRoll: 0.0369, LHipPitch: -0.8614, LKneePitch: 2.1186, LAnklePitch: -1.1756, LAnkleRoll: -0.0069, RHipRoll: 0.0278, RHipPitch: -0.8512, RKneePitch: 2.1006, RAnklePitch: -1.1635, RAnkleRoll: 0.0321}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0286, AngleY: -0.0507}
- name: Crouch#9
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0436, LHipRoll: 0.0599, LHipPitch: -0.8624, LKneePitch: 2.1167, LAnklePitch: -1.1197, LAnkleRoll: -0.0639, RHipRoll: 0.0093, RHipPitch: -0.7953, RKneePitch: 2.117, RAnklePitch: -1.1879, RAnkleRoll: 0.0467}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0069, AngleY: -0.1655}
- name: Crouch#10
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0661, LHipRoll: -0.0534, LHipPitch: -0.9259, LKneePitch: 2.1197, LAnklePitch: -1.1262, LAnkleRoll: 0.0648, RHipRoll: -0.0144, RHipPitch: -0.8461, RKneePitch: 2.1088, RAnklePitch: -1.1903, RAnkleRoll: 0.0302}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0079, AngleY: -0.022}
- name: Crouch#11
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0028, LHipRoll: -0.0749, LHipPitch: -0.81, LKneePitch: 2.1029, LAnklePitch: -1.1931, LAnkleRoll: 0.1227, RHipRoll: -0.0224, RHipPitch: -0.8015, RKneePitch: 2.0868, RAnklePitch: -1.1872, RAnkleRoll: -0.0242}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0437, AngleY: -0.1005}
- name: Crouch#12
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0058, LHipRoll: 0.0844, LHipPitch: -0.8762, LKneePitch: 2.1176, LAnklePitch: -1.1397, LAnkleRoll: -0.0722, RHipRoll: -0.0552, RHipPitch: -0.8174, RKneePitch: 2.1144, RAnklePitch: -1.1913, RAnkleRoll: 0.0286}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0041, AngleY: -0.0991}
- name: Crouch#13
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0134, LHipRoll: 0.0043, LHipPitch: -0.8488, LKneePitch: 2.1138, LAnklePitch: -1.1938, LAnkleRoll: 0.0355, RHipRoll: -0.0109, RHipPitch: -0.8234, RKneePitch: 2.0735, RAnklePitch: -1.182, RAnkleRoll: 0.0373}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0336, AngleY: -0.06}
- name: Crouch#14
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0607, LHipRoll: 0.0088, LHipPitch: -0.9177, LKneePitch: 2.1075, LAnklePitch: -1.1958, LAnkleRoll: -0.0082, RHipRoll: 0.0255, RHipPitch: -0.8954, RKneePitch: 2.0658, RAnklePitch: -1.1778, RAnkleRoll: 0.0338}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0331, AngleY: 0.0509}
- name: Crouch#15
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0699, LHipRoll: -0.0199, LHipPitch: -0.8539, LKneePitch: 2.0708, LAnklePitch: -1.1949, LAnkleRoll: 0.0085, RHipRoll: -0.081, RHipPitch: -0.8788, RKneePitch: 2.0854, RAnklePitch: -1.1881, RAnkleRoll: 0.0658}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0129, AngleY: 0.03}
- name: Crouch#16
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0541, LHipRoll: -0.0629, LHipPitch: -0.8825, LKneePitch: 2.1145, LAnklePitch: -1.191, LAnkleRoll: -0.0377, RHipRoll: -0.0041, RHipPitch: -0.8874, RKneePitch: 2.117, RAnklePitch: -1.1899, RAnkleRoll: -0.0275}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0282, AngleY: -0.0015}
- name: Crouch~1
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0091, LHipRoll: -0.0001, LHipPitch: -0.8539, LKneePitch: 2.1158, LAnklePitch: -1.1909, LAnkleRoll: 0.0007, RHipRoll: -0.0001, RHipPitch: -0.8567, RKneePitch: 2.1163, RAnklePitch: -1.1884, RAnkleRoll: -0.0011}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0003, AngleY: -0.0645}
- name: Crouch~2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0025, LHipRoll: 0.0006, LHipPitch: -0.8452, LKneePitch: 2.1171, LAnklePitch: -1.1902, LAnkleRoll: 0.001, RHipRoll: 0.0004, RHipPitch: -0.8473, RKneePitch: 2.1165, RAnklePitch: -1.1874, RAnkleRoll: 0.0001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0012, AngleY: -0.0838}
- name: Crouch~3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0049, LHipRoll: 0.0002, LHipPitch: -0.8431, LKneePitch: 2.1169, LAnklePitch: -1.19, LAnkleRoll: 0.0004, RHipRoll: -0.0, RHipPitch: -0.8457, RKneePitch: 2.117, RAnklePitch: -1.1874, RAnkleRoll: -0.0002}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0002, AngleY: -0.0878}
- name: Crouch~4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.01, LHipRoll: 0.0004, LHipPitch: -0.8546, LKneePitch: 2.1163, LAnklePitch: -1.1911, LAnkleRoll: 0.0016, RHipRoll: 0.0002, RHipPitch: -0.8566, RKneePitch: 2.1157, RAnklePitch: -1.1884, RAnkleRoll: -0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.001, AngleY: -0.0634}
- name: Crouch~5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.003, LHipRoll: -0.0005, LHipPitch: -0.8487, LKneePitch: 2.1157, LAnklePitch: -1.1903, LAnkleRoll: -0.0001, RHipRoll: -0.0008, RHipPitch: -0.8522, RKneePitch: 2.1172, RAnklePitch: -1.1881, RAnkleRoll: -0.0015}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0016, AngleY: -0.0748}
- name: Crouch~6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.004, LHipRoll: -0.0, LHipPitch: -0.8437, LKneePitch: 2.1166, LAnklePitch: -1.19, LAnkleRoll: 0.0002, RHipRoll: -0.0003, RHipPitch: -0.8467, RKneePitch: 2.1172, RAnklePitch: -1.1875, RAnkleRoll: -0.0006}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0004, AngleY: -0.0862}
- name: Crouch~7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0087, LHipRoll: 0.0012, LHipPitch: -0.854, LKneePitch: 2.1169, LAnklePitch: -1.1912, LAnkleRoll: 0.0021, RHipRoll: 0.0009, RHipPitch: -0.8552, RKneePitch: 2.1153, RAnklePitch: -1.1881, RAnkleRoll: 0.0003}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0024, AngleY: -0.0655}
- name: Crouch~8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0079, LHipRoll: 0.0002, LHipPitch: -0.8408, LKneePitch: 2.1171, LAnklePitch: -1.1898, LAnkleRoll: 0.0003, RHipRoll: 0.0, RHipPitch: -0.8434, RKneePitch: 2.1172, RAnklePitch: -1.1871, RAnkleRoll: -0.0001}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0002, AngleY: -0.0929}
- name: Crouch~9
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0139, LHipRoll: -0.0006, LHipPitch: -0.8372, LKneePitch: 2.1171, LAnklePitch: -1.1872, LAnkleRoll: -0.0005, RHipRoll: -0.0003, RHipPitch: -0.8384, RKneePitch: 2.118, RAnklePitch: -1.1868, RAnkleRoll: -0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.001, AngleY: -0.1035}
- name: Crouch~10
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0022, LHipRoll: -0.0006, LHipPitch: -0.8446, LKneePitch: 2.1161, LAnklePitch: -1.19, LAnkleRoll: -0.0003, RHipRoll: -0.0007, RHipPitch: -0.8483, RKneePitch: 2.1175, RAnklePitch: -1.1878, RAnkleRoll: -0.0013}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0016, AngleY: -0.0834}
- name: Crouch~11
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0022, LHipRoll: 0.0004, LHipPitch: -0.8487, LKneePitch: 2.1166, LAnklePitch: -1.1904, LAnkleRoll: 0.0008, RHipRoll: 0.0002, RHipPitch: -0.8511, RKneePitch: 2.1164, RAnklePitch: -1.1878, RAnkleRoll: -0.0005}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0005, AngleY: -0.0761}
- name: Crouch~12
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0207, LHipRoll: -0.0, LHipPitch: -0.8318, LKneePitch: 2.1183, LAnklePitch: -1.183, LAnkleRoll: 0.0, RHipRoll: 0.0007, RHipPitch: -0.8324, RKneePitch: 2.1178, RAnklePitch: -1.182, RAnkleRoll: 0.0007}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0008, AngleY: -0.1195}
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
  joints: {LHipYawPitch: -0.0375, LHipRoll: 0.0557, LHipPitch: -0.9516, LKneePitch: 2.1147, LAnklePitch: -1.1924, LAnkleRoll: -0.0628, RHipRoll: 0.0722, RHipPitch: -0.9605, RKneePitch: 2.1188, RAnklePitch: -1.1887, RAnkleRoll: -0.0773}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.005, AngleY: 0.0564}
- name: CrouchRest#2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0634, LHipRoll: -0.0277, LHipPitch: -0.815, LKneePitch: 2.1178, LAnklePitch: -1.1853, LAnkleRoll: 0.0305, RHipRoll: -0.0184, RHipPitch: -0.8104, RKneePitch: 2.1174, RAnklePitch: -1.1887, RAnkleRoll: 0.0123}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0002, AngleY: -0.0737}
- name: CrouchRest#3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0284, LHipRoll: -0.0358, LHipPitch: -0.9302, LKneePitch: 2.1171, LAnklePitch: -1.191, LAnkleRoll: 0.0305, RHipRoll: 0.1134, RHipPitch: -0.9304, RKneePitch: 2.1165, RAnklePitch: -1.1898, RAnkleRoll: -0.1194}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.006, AngleY: 0.024}
- name: CrouchRest#4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0027, LHipRoll: -0.0092, LHipPitch: -0.8536, LKneePitch: 2.118, LAnklePitch: -1.1744, LAnkleRoll: 0.0078, RHipRoll: -0.012, RHipPitch: -0.839, RKneePitch: 2.1177, RAnklePitch: -1.1881, RAnkleRoll: 0.0077}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.002, AngleY: -0.0929}
- name: CrouchRest#5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0154, LHipRoll: 0.026, LHipPitch: -0.8818, LKneePitch: 2.1171, LAnklePitch: -1.1917, LAnkleRoll: -0.0246, RHipRoll: -0.0162, RHipPitch: -0.8858, RKneePitch: 2.1174, RAnklePitch: -1.1881, RAnkleRoll: 0.0162}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0006, AngleY: -0.033}
- name: CrouchRest#6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0307, LHipRoll: -0.0396, LHipPitch: -0.8158, LKneePitch: 2.1176, LAnklePitch: -1.1903, LAnkleRoll: 0.0414, RHipRoll: 0.0354, RHipPitch: -0.8178, RKneePitch: 2.1178, RAnklePitch: -1.1883, RAnkleRoll: -0.0383}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0001, AngleY: -0.0904}
- name: CrouchRest#7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0469, LHipRoll: -0.0841, LHipPitch: -0.8162, LKneePitch: 2.1177, LAnklePitch: -1.1914, LAnkleRoll: 0.0917, RHipRoll: 0.0195, RHipPitch: -0.8203, RKneePitch: 2.1176, RAnklePitch: -1.1876, RAnkleRoll: -0.0184}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0048, AngleY: -0.0771}
- name: CrouchRest#8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0277, LHipRoll: -0.0351, LHipPitch: -0.8473, LKneePitch: 2.1166, LAnklePitch: -1.1916, LAnkleRoll: 0.0339, RHipRoll: -0.0519, RHipPitch: -0.8536, RKneePitch: 2.1184, RAnklePitch: -1.1877, RAnkleRoll: 0.0468}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0018, AngleY: -0.0581}
- name: CrouchRest#9
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0025, LHipRoll: 0.0443, LHipPitch: -0.8499, LKneePitch: 2.117, LAnklePitch: -1.1914, LAnkleRoll: -0.0437, RHipRoll: -0.0389, RHipPitch: -0.8553, RKneePitch: 2.1181, RAnklePitch: -1.1876, RAnkleRoll: 0.0368}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0003, AngleY: -0.0742}
- name: CrouchRest#10
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0071, LHipRoll: -0.0331, LHipPitch: -0.873, LKneePitch: 2.1182, LAnklePitch: -1.1909, LAnkleRoll: 0.0354, RHipRoll: -0.0042, RHipPitch: -0.874, RKneePitch: 2.1168, RAnklePitch: -1.1883, RAnkleRoll: 0.0073}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0024, AngleY: -0.0599}
- name: CrouchRest#11
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0275, LHipRoll: -0.0041, LHipPitch: -0.8832, LKneePitch: 2.1192, LAnklePitch: -1.191, LAnkleRoll: 0.0108, RHipRoll: -0.0234, RHipPitch: -0.8802, RKneePitch: 2.1153, RAnklePitch: -1.1889, RAnkleRoll: 0.0276}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0041, AngleY: -0.0263}
- name: CrouchRest#12
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0345, LHipRoll: 0.0221, LHipPitch: -0.8273, LKneePitch: 2.1178, LAnklePitch: -1.1916, LAnkleRoll: -0.0194, RHipRoll: -0.1186, RHipPitch: -0.8564, RKneePitch: 2.1176, RAnklePitch: -1.1625, RAnkleRoll: 0.1128}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0015, AngleY: -0.0748}
- name: CrouchRest#13
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0078, LHipRoll: 0.0032, LHipPitch: -0.8297, LKneePitch: 2.1176, LAnklePitch: -1.1912, LAnkleRoll: -0.0028, RHipRoll: 0.0501, RHipPitch: -0.834, RKneePitch: 2.1179, RAnklePitch: -1.1872, RAnkleRoll: -0.0506}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0007, AngleY: -0.0918}
- name: CrouchRest#14
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: 0.0308, LHipRoll: 0.0842, LHipPitch: -0.8895, LKneePitch: 2.1185, LAnklePitch: -1.191, LAnkleRoll: -0.0777, RHipRoll: 0.0286, RHipPitch: -0.8901, RKneePitch: 2.1166, RAnklePitch: -1.1883, RAnkleRoll: -0.0212}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0053, AngleY: -0.0603}
- name: CrouchRest#15
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {LHipYawPitch: -0.0396, LHipRoll: 0.0281, LHipPitch: -0.8901, LKneePitch: 2.1175, LAnklePitch: -1.1913, LAnkleRoll: -0.025, RHipRoll: -0.0019, RHipPitch: -0.8911, RKneePitch: 2.1166, RAnklePitch: -1.1889, RAnkleRoll: 0.0024}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0015, AngleY: -0.0086}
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
  joints: {LHipYawPitch: -0.3159, LHipRoll: -0.3801, LHipPitch: -1.107, LKneePitch: 2.0823, LAnklePitch: -0.876, LAnkleRoll: 0.2962, RHipRoll: 0.3803, RHipPitch: -1.2469, RKneePitch: 2.1173, RAnklePitch: -0.8208, RAnkleRoll: -0.3315}
  contacts: {LFoot: 1.0, RFoot: 0.792}
  imu: {AngleX: 0.074, AngleY: 0.1644}
- name: Frog#2
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3213, LHipRoll: -0.3808, LHipPitch: -1.2226, LKneePitch: 2.1158, LAnklePitch: -0.9212, LAnkleRoll: 0.4356, RHipRoll: 0.3802, RHipPitch: -1.2092, RKneePitch: 2.1019, RAnklePitch: -0.8304, RAnkleRoll: -0.3273}
  contacts: {LFoot: 0.43, RFoot: 1.0}
  imu: {AngleX: -0.0338, AngleY: 0.2108}
- name: Frog#3
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3459, LHipRoll: -0.3809, LHipPitch: -1.1884, LKneePitch: 2.1144, LAnklePitch: -0.8984, LAnkleRoll: 0.3592, RHipRoll: 0.3802, RHipPitch: -1.2143, RKneePitch: 2.1159, RAnklePitch: -0.8768, RAnkleRoll: -0.3616}
  contacts: {LFoot: 1.0, RFoot: 0.308}
  imu: {AngleX: 0.0056, AngleY: 0.247}
- name: Frog#4
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3013, LHipRoll: -0.3802, LHipPitch: -1.1116, LKneePitch: 2.1177, LAnklePitch: -0.9567, LAnkleRoll: 0.3904, RHipRoll: 0.3807, RHipPitch: -1.1289, RKneePitch: 2.1135, RAnklePitch: -0.8407, RAnkleRoll: -0.4088}
  contacts: {LFoot: 0.421, RFoot: 1.0}
  imu: {AngleX: -0.0033, AngleY: 0.103}
- name: Frog#5
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3538, LHipRoll: -0.3804, LHipPitch: -1.2298, LKneePitch: 2.1175, LAnklePitch: -0.8491, LAnkleRoll: 0.3558, RHipRoll: 0.3794, RHipPitch: -1.1534, RKneePitch: 2.0922, RAnklePitch: -0.8634, RAnkleRoll: -0.3002}
  contacts: {LFoot: 0.242, RFoot: 1.0}
  imu: {AngleX: -0.0527, AngleY: 0.2176}
- name: Frog#6
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.2938, LHipRoll: -0.3799, LHipPitch: -1.151, LKneePitch: 2.1132, LAnklePitch: -0.859, LAnkleRoll: 0.3594, RHipRoll: 0.3801, RHipPitch: -1.1452, RKneePitch: 2.1172, RAnklePitch: -0.8981, RAnkleRoll: -0.3118}
  contacts: {LFoot: 1.0, RFoot: 0.439}
  imu: {AngleX: 0.0074, AngleY: 0.142}
- name: Frog#7
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3032, LHipRoll: -0.38, LHipPitch: -1.2065, LKneePitch: 2.1142, LAnklePitch: -0.8666, LAnkleRoll: 0.3491, RHipRoll: 0.3807, RHipPitch: -1.1966, RKneePitch: 2.0939, RAnklePitch: -0.8374, RAnkleRoll: -0.3491}
  contacts: {LFoot: 0.379, RFoot: 1.0}
  imu: {AngleX: -0.0263, AngleY: 0.1888}
- name: Frog#8
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3862, LHipRoll: -0.3799, LHipPitch: -1.1573, LKneePitch: 2.1121, LAnklePitch: -0.7489, LAnkleRoll: 0.3216, RHipRoll: 0.3802, RHipPitch: -1.2142, RKneePitch: 2.1156, RAnklePitch: -0.732, RAnkleRoll: -0.3466}
  contacts: {LFoot: 0.207, RFoot: 0.0}
  imu: {AngleX: 0.0271, AngleY: 0.1}
- name: Frog#9
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3946, LHipRoll: -0.3806, LHipPitch: -1.1581, LKneePitch: 2.1171, LAnklePitch: -0.921, LAnkleRoll: 0.3478, RHipRoll: 0.3796, RHipPitch: -1.2413, RKneePitch: 2.1131, RAnklePitch: -0.8324, RAnkleRoll: -0.3266}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0011, AngleY: 0.271}
- name: Frog#10
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.2748, LHipRoll: -0.3804, LHipPitch: -1.0414, LKneePitch: 2.1162, LAnklePitch: -0.8658, LAnkleRoll: 0.4249, RHipRoll: 0.3799, RHipPitch: -1.1357, RKneePitch: 2.117, RAnklePitch: -0.8415, RAnkleRoll: -0.3692}
  contacts: {LFoot: 0.685, RFoot: 0.615}
  imu: {AngleX: 0.026, AngleY: 0.0128}
- name: Frog#11
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3087, LHipRoll: -0.3799, LHipPitch: -1.1127, LKneePitch: 2.0935, LAnklePitch: -0.8066, LAnkleRoll: 0.2872, RHipRoll: 0.3802, RHipPitch: -1.1164, RKneePitch: 2.1131, RAnklePitch: -0.8152, RAnkleRoll: -0.3686}
  contacts: {LFoot: 0.527, RFoot: 0.211}
  imu: {AngleX: 0.0263, AngleY: 0.0626}
- name: Frog#12
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.2578, LHipRoll: -0.3801, LHipPitch: -1.224, LKneePitch: 2.1163, LAnklePitch: -0.8357, LAnkleRoll: 0.3639, RHipRoll: 0.3761, RHipPitch: -1.228, RKneePitch: 2.1148, RAnklePitch: -0.8522, RAnkleRoll: -0.2557}
  contacts: {LFoot: 0.823, RFoot: 1.0}
  imu: {AngleX: -0.0129, AngleY: 0.1535}
- name: Frog#13
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3843, LHipRoll: -0.3807, LHipPitch: -1.1915, LKneePitch: 2.1143, LAnklePitch: -0.8845, LAnkleRoll: 0.3895, RHipRoll: 0.3807, RHipPitch: -1.1346, RKneePitch: 2.1165, RAnklePitch: -0.9584, RAnkleRoll: -0.4201}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0001, AngleY: 0.257}
- name: Frog#14
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.2986, LHipRoll: -0.3812, LHipPitch: -1.2189, LKneePitch: 2.0823, LAnklePitch: -0.8698, LAnkleRoll: 0.3906, RHipRoll: 0.3799, RHipPitch: -1.245, RKneePitch: 2.1142, RAnklePitch: -0.8706, RAnkleRoll: -0.3706}
  contacts: {LFoot: 1.0, RFoot: 0.554}
  imu: {AngleX: 0.0428, AngleY: 0.2306}
- name: Frog#15
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.2702, LHipRoll: -0.3799, LHipPitch: -1.1692, LKneePitch: 2.1133, LAnklePitch: -0.8568, LAnkleRoll: 0.3474, RHipRoll: 0.3802, RHipPitch: -1.2162, RKneePitch: 2.1168, RAnklePitch: -0.8505, RAnkleRoll: -0.3029}
  contacts: {LFoot: 1.0, RFoot: 0.851}
  imu: {AngleX: 0.0178, AngleY: 0.1412}
- name: Frog#16
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3795, LHipRoll: -0.3803, LHipPitch: -1.1653, LKneePitch: 2.115, LAnklePitch: -0.8713, LAnkleRoll: 0.3669, RHipRoll: 0.3804, RHipPitch: -1.2037, RKneePitch: 2.0999, RAnklePitch: -0.8289, RAnkleRoll: -0.393}
  contacts: {LFoot: 0.95, RFoot: 0.602}
  imu: {AngleX: -0.0094, AngleY: 0.2245}
- name: Frog~1
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3385, LHipRoll: -0.3799, LHipPitch: -1.194, LKneePitch: 2.1158, LAnklePitch: -0.8602, LAnkleRoll: 0.3531, RHipRoll: 0.3798, RHipPitch: -1.1917, RKneePitch: 2.1147, RAnklePitch: -0.859, RAnkleRoll: -0.3509}
  contacts: {LFoot: 0.809, RFoot: 0.778}
  imu: {AngleX: -0.0028, AngleY: 0.2091}
- name: Frog~2
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3341, LHipRoll: -0.3799, LHipPitch: -1.1909, LKneePitch: 2.1159, LAnklePitch: -0.8567, LAnkleRoll: 0.3517, RHipRoll: 0.3797, RHipPitch: -1.1886, RKneePitch: 2.1151, RAnklePitch: -0.8558, RAnkleRoll: -0.3514}
  contacts: {LFoot: 0.678, RFoot: 0.647}
  imu: {AngleX: -0.0021, AngleY: 0.1983}
- name: Frog~3
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.345, LHipRoll: -0.38, LHipPitch: -1.2, LKneePitch: 2.1156, LAnklePitch: -0.8668, LAnkleRoll: 0.3535, RHipRoll: 0.38, RHipPitch: -1.1964, RKneePitch: 2.1138, RAnklePitch: -0.8657, RAnkleRoll: -0.3479}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: -0.0048, AngleY: 0.2267}
- name: Frog~4
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3429, LHipRoll: -0.38, LHipPitch: -1.1954, LKneePitch: 2.1141, LAnklePitch: -0.8642, LAnkleRoll: 0.349, RHipRoll: 0.38, RHipPitch: -1.198, RKneePitch: 2.1155, RAnklePitch: -0.8649, RAnkleRoll: -0.3535}
  contacts: {LFoot: 0.967, RFoot: 0.993}
  imu: {AngleX: 0.0038, AngleY: 0.2219}
- name: Frog~5
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3453, LHipRoll: -0.3801, LHipPitch: -1.1988, LKneePitch: 2.1146, LAnklePitch: -0.8671, LAnkleRoll: 0.3503, RHipRoll: 0.3801, RHipPitch: -1.1988, RKneePitch: 2.1146, RAnklePitch: -0.8671, RAnkleRoll: -0.3505}
  contacts: {LFoot: 1.0, RFoot: 1.0}
  imu: {AngleX: 0.0002, AngleY: 0.2286}
- name: Frog~6
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.325, LHipRoll: -0.3801, LHipPitch: -1.1888, LKneePitch: 2.1177, LAnklePitch: -0.8502, LAnkleRoll: 0.349, RHipRoll: 0.3792, RHipPitch: -1.1783, RKneePitch: 2.1145, RAnklePitch: -0.8477, RAnkleRoll: -0.3477}
  contacts: {LFoot: 0.458, RFoot: 0.379}
  imu: {AngleX: -0.0095, AngleY: 0.1748}
- name: Frog~7
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3422, LHipRoll: -0.38, LHipPitch: -1.1962, LKneePitch: 2.1147, LAnklePitch: -0.8643, LAnkleRoll: 0.3509, RHipRoll: 0.38, RHipPitch: -1.1966, RKneePitch: 2.115, RAnklePitch: -0.8644, RAnkleRoll: -0.3518}
  contacts: {LFoot: 0.974, RFoot: 0.98}
  imu: {AngleX: 0.0008, AngleY: 0.2209}
- name: Frog~8
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3231, LHipRoll: -0.3795, LHipPitch: -1.1778, LKneePitch: 2.1149, LAnklePitch: -0.8466, LAnkleRoll: 0.3474, RHipRoll: 0.38, RHipPitch: -1.1865, RKneePitch: 2.1176, RAnklePitch: -0.8482, RAnkleRoll: -0.3482}
  contacts: {LFoot: 0.339, RFoot: 0.391}
  imu: {AngleX: 0.0076, AngleY: 0.1697}
- name: Frog~9
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3407, LHipRoll: -0.3799, LHipPitch: -1.1936, LKneePitch: 2.1143, LAnklePitch: -0.8618, LAnkleRoll: 0.3496, RHipRoll: 0.3799, RHipPitch: -1.1962, RKneePitch: 2.1158, RAnklePitch: -0.8631, RAnkleRoll: -0.3535}
  contacts: {LFoot: 0.878, RFoot: 0.901}
  imu: {AngleX: 0.004, AngleY: 0.2161}
- name: Frog~10
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3432, LHipRoll: -0.38, LHipPitch: -1.1968, LKneePitch: 2.1146, LAnklePitch: -0.8649, LAnkleRoll: 0.3506, RHipRoll: 0.38, RHipPitch: -1.1972, RKneePitch: 2.115, RAnklePitch: -0.8651, RAnkleRoll: -0.3516}
  contacts: {LFoot: 0.994, RFoot: 1.0}
  imu: {AngleX: 0.0009, AngleY: 0.2228}
- name: Frog~11
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3384, LHipRoll: -0.3798, LHipPitch: -1.1922, LKneePitch: 2.115, LAnklePitch: -0.8594, LAnkleRoll: 0.3518, RHipRoll: 0.3799, RHipPitch: -1.193, RKneePitch: 2.1155, RAnklePitch: -0.8598, RAnkleRoll: -0.3526}
  contacts: {LFoot: 0.786, RFoot: 0.802}
  imu: {AngleX: 0.0012, AngleY: 0.2089}
- name: Frog~12
  class: frog
  pose: Frog
  family: Sitting
  joints: {LHipYawPitch: -0.3376, LHipRoll: -0.38, LHipPitch: -1.1955, LKneePitch: 2.117, LAnklePitch: -0.8604, LAnkleRoll: 0.3531, RHipRoll: 0.3797, RHipPitch: -1.1881, RKneePitch: 2.1137, RAnklePitch: -0.8569, RAnkleRoll: -0.3481}
  contacts: {LFoot: 0.804, RFoot: 0.691}
  imu: {AngleX: -0.0089, AngleY: 0.2054}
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
  joints: {LHipYawPitch: 0.0171, LHipRoll: -0.0819, LHipPitch: 0.1502, LKneePitch: 1.6525, LAnklePitch: 0.7991, LAnkleRoll: 0.004, RHipRoll: -0.042, RHipPitch: 0.0909, RKneePitch: 1.7027, RAnklePitch: 0.863, RAnkleRoll: 0.0394}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0147, AngleY: -0.1456}
- name: Knee#2
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0264, LHipRoll: -0.0773, LHipPitch: 0.0741, LKneePitch: 1.6643, LAnklePitch: 0.8253, LAnkleRoll: 0.0558, RHipRoll: 0.0021, RHipPitch: 0.0801, RKneePitch: 1.696, RAnklePitch: 0.8835, RAnkleRoll: 0.0928}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0054, AngleY: -0.094}
- name: Knee#3
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0076, LHipRoll: 0.0073, LHipPitch: 0.0906, LKneePitch: 1.5349, LAnklePitch: 0.7781, LAnkleRoll: 0.0511, RHipRoll: 0.046, RHipPitch: 0.0982, RKneePitch: 1.6027, RAnklePitch: 0.8082, RAnkleRoll: 0.1049}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0116, AngleY: 0.0352}
- name: Knee#4
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0146, LHipRoll: -0.0435, LHipPitch: 0.1372, LKneePitch: 1.6386, LAnklePitch: 0.8379, LAnkleRoll: 0.0453, RHipRoll: -0.0377, RHipPitch: 0.167, RKneePitch: 1.6047, RAnklePitch: 0.845, RAnkleRoll: 0.0497}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0063, AngleY: -0.0985}
- name: Knee#5
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0283, LHipRoll: -0.0244, LHipPitch: 0.0788, LKneePitch: 1.6705, LAnklePitch: 0.8684, LAnkleRoll: -0.0144, RHipRoll: 0.1316, RHipPitch: 0.0673, RKneePitch: 1.6898, RAnklePitch: 0.8807, RAnkleRoll: 0.0423}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.027, AngleY: -0.0681}
- name: Knee#6
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0183, LHipRoll: 0.0079, LHipPitch: 0.108, LKneePitch: 1.6254, LAnklePitch: 0.8331, LAnkleRoll: -0.0338, RHipRoll: -0.0592, RHipPitch: 0.1391, RKneePitch: 1.5963, RAnklePitch: 0.8939, RAnkleRoll: 0.0043}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0016, AngleY: -0.0829}
- name: Knee#7
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0494, LHipRoll: -0.0243, LHipPitch: 0.0425, LKneePitch: 1.6274, LAnklePitch: 0.8566, LAnkleRoll: -0.0124, RHipRoll: -0.0562, RHipPitch: 0.1396, RKneePitch: 1.5622, RAnklePitch: 0.8965, RAnkleRoll: -0.0321}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0076, AngleY: 0.0298}
- name: Knee#8
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0414, LHipRoll: -0.1384, LHipPitch: 0.0948, LKneePitch: 1.6192, LAnklePitch: 0.8289, LAnkleRoll: 0.0042, RHipRoll: 0.0956, RHipPitch: 0.1001, RKneePitch: 1.6164, RAnklePitch: 0.8202, RAnkleRoll: 0.0535}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0121, AngleY: -0.0181}
- name: Knee#9
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0104, LHipRoll: 0.1084, LHipPitch: 0.0725, LKneePitch: 1.5363, LAnklePitch: 0.8299, LAnkleRoll: 0.0353, RHipRoll: -0.0523, RHipPitch: -0.0246, RKneePitch: 1.6333, RAnklePitch: 0.8447, RAnkleRoll: -0.0019}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.009, AngleY: 0.0649}
- name: Knee#10
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0523, LHipRoll: 0.0632, LHipPitch: -0.0047, LKneePitch: 1.6771, LAnklePitch: 0.7627, LAnkleRoll: -0.0349, RHipRoll: 0.0044, RHipPitch: 0.0676, RKneePitch: 1.5636, RAnklePitch: 0.7548, RAnkleRoll: 0.0054}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0047, AngleY: 0.0725}
- name: Knee#11
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0394, LHipRoll: 0.0361, LHipPitch: 0.0782, LKneePitch: 1.5792, LAnklePitch: 0.7965, LAnkleRoll: -0.0849, RHipRoll: 0.0195, RHipPitch: 0.0704, RKneePitch: 1.5902, RAnklePitch: 0.8072, RAnkleRoll: -0.011}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0036, AngleY: 0.0364}
- name: Knee#12
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0591, LHipRoll: 0.0126, LHipPitch: 0.0187, LKneePitch: 1.5892, LAnklePitch: 0.7394, LAnkleRoll: 0.0376, RHipRoll: 0.0286, RHipPitch: 0.0925, RKneePitch: 1.4877, RAnklePitch: 0.8397, RAnkleRoll: 0.0239}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0147, AngleY: 0.1296}
- name: Knee#13
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.1049, LHipRoll: -0.0308, LHipPitch: 0.0788, LKneePitch: 1.6572, LAnklePitch: 0.8216, LAnkleRoll: -0.0331, RHipRoll: -0.0009, RHipPitch: 0.1896, RKneePitch: 1.5589, RAnklePitch: 0.8185, RAnkleRoll: -0.096}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0075, AngleY: 0.0029}
- name: Knee#14
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0044, LHipRoll: -0.0336, LHipPitch: 0.1177, LKneePitch: 1.6136, LAnklePitch: 0.7876, LAnkleRoll: 0.0072, RHipRoll: -0.0087, RHipPitch: 0.0693, RKneePitch: 1.6643, RAnklePitch: 0.735, RAnkleRoll: -0.0046}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0047, AngleY: -0.0629}
- name: Knee#15
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0006, LHipRoll: -0.1687, LHipPitch: 0.0712, LKneePitch: 1.5411, LAnklePitch: 0.8238, LAnkleRoll: 0.0168, RHipRoll: 0.0378, RHipPitch: 0.0638, RKneePitch: 1.5472, RAnklePitch: 0.7305, RAnkleRoll: -0.0393}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0381, AngleY: 0.0573}
- name: Knee#16
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0986, LHipRoll: -0.0694, LHipPitch: 0.1141, LKneePitch: 1.5717, LAnklePitch: 0.7861, LAnkleRoll: -0.077, RHipRoll: -0.0038, RHipPitch: 0.049, RKneePitch: 1.6359, RAnklePitch: 0.669, RAnkleRoll: -0.0233}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0132, AngleY: -0.0884}
- name: Knee~1
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.005, LHipRoll: -0.0064, LHipPitch: 0.0905, LKneePitch: 1.6009, LAnklePitch: 0.8172, LAnkleRoll: 0.0001, RHipRoll: 0.0058, RHipPitch: 0.0901, RKneePitch: 1.6011, RAnklePitch: 0.817, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0005, AngleY: -0.0194}
- name: Knee~2
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0041, LHipRoll: -0.0079, LHipPitch: 0.0917, LKneePitch: 1.602, LAnklePitch: 0.8171, LAnkleRoll: 0.0002, RHipRoll: 0.0067, RHipPitch: 0.0908, RKneePitch: 1.6022, RAnklePitch: 0.817, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0008, AngleY: -0.0222}
- name: Knee~3
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0057, LHipRoll: -0.0043, LHipPitch: 0.0887, LKneePitch: 1.6004, LAnklePitch: 0.8173, LAnkleRoll: 0.0002, RHipRoll: 0.0076, RHipPitch: 0.0908, RKneePitch: 1.6, RAnklePitch: 0.817, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0022, AngleY: -0.0174}
- name: Knee~4
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0137, LHipRoll: -0.0063, LHipPitch: 0.0852, LKneePitch: 1.5948, LAnklePitch: 0.8171, LAnkleRoll: 0.0002, RHipRoll: 0.007, RHipPitch: 0.0847, RKneePitch: 1.5957, RAnklePitch: 0.8166, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0004, AngleY: -0.0011}
- name: Knee~5
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0, LHipRoll: -0.0068, LHipPitch: 0.0938, LKneePitch: 1.6043, LAnklePitch: 0.8174, LAnkleRoll: 0.0001, RHipRoll: 0.0063, RHipPitch: 0.0934, RKneePitch: 1.6044, RAnklePitch: 0.8171, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0003, AngleY: -0.0301}
- name: Knee~6
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0034, LHipRoll: -0.0066, LHipPitch: 0.0962, LKneePitch: 1.6077, LAnklePitch: 0.8174, LAnkleRoll: 0.0002, RHipRoll: 0.0074, RHipPitch: 0.0967, RKneePitch: 1.6076, RAnklePitch: 0.8171, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0005, AngleY: -0.0392}
- name: Knee~7
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0067, LHipRoll: -0.0096, LHipPitch: 0.1001, LKneePitch: 1.6103, LAnklePitch: 0.8173, LAnkleRoll: 0.0001, RHipRoll: 0.005, RHipPitch: 0.0975, RKneePitch: 1.6102, RAnklePitch: 0.8172, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0035, AngleY: -0.0471}
- name: Knee~8
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0072, LHipRoll: -0.0072, LHipPitch: 0.0892, LKneePitch: 1.5996, LAnklePitch: 0.8172, LAnkleRoll: 0.0001, RHipRoll: 0.0067, RHipPitch: 0.0888, RKneePitch: 1.5997, RAnklePitch: 0.817, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0004, AngleY: -0.0149}
- name: Knee~9
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0014, LHipRoll: -0.0071, LHipPitch: 0.0953, LKneePitch: 1.6068, LAnklePitch: 0.8171, LAnkleRoll: 0.0002, RHipRoll: 0.0076, RHipPitch: 0.0957, RKneePitch: 1.6067, RAnklePitch: 0.8172, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0003, AngleY: -0.0358}
- name: Knee~10
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0038, LHipRoll: -0.0073, LHipPitch: 0.0972, LKneePitch: 1.6084, LAnklePitch: 0.8173, LAnkleRoll: 0.0001, RHipRoll: 0.0072, RHipPitch: 0.097, RKneePitch: 1.6085, RAnklePitch: 0.817, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0, AngleY: -0.0411}
- name: Knee~11
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: 0.0054, LHipRoll: -0.0075, LHipPitch: 0.0985, LKneePitch: 1.6104, LAnklePitch: 0.817, LAnkleRoll: 0.0002, RHipRoll: 0.0083, RHipPitch: 0.0992, RKneePitch: 1.6102, RAnklePitch: 0.8172, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0006, AngleY: -0.0461}
- name: Knee~12
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {LHipYawPitch: -0.0047, LHipRoll: -0.0062, LHipPitch: 0.0906, LKneePitch: 1.6009, LAnklePitch: 0.8173, LAnkleRoll: 0.0001, RHipRoll: 0.006, RHipPitch: 0.0903, RKneePitch: 1.601, RAnklePitch: 0.817, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0001, AngleY: -0.0196}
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
  joints: {LHipYawPitch: 0.0752, LHipRoll: 0.6093, LHipPitch: -1.4984, LKneePitch: -0.0472, LAnklePitch: 0.4917, LAnkleRoll: -0.0338, RHipRoll: -0.6572, RHipPitch: -1.5365, RKneePitch: 0.0407, RAnklePitch: 0.4281, RAnkleRoll: 0.0348}
  contacts: {LFoot: 0.283, RFoot: 1.0}
  imu: {AngleX: 0.0025, AngleY: -0.1378}
- name: Sit#2
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0207, LHipRoll: 0.5939, LHipPitch: -1.5042, LKneePitch: -0.0141, LAnklePitch: 0.4453, LAnkleRoll: -0.0377, RHipRoll: -0.6586, RHipPitch: -1.5285, RKneePitch: 0.0422, RAnklePitch: 0.4426, RAnkleRoll: 0.0005}
  contacts: {LFoot: 0.327, RFoot: 1.0}
  imu: {AngleX: 0.005, AngleY: -0.0755}
- name: Sit#3
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0012, LHipRoll: 0.677, LHipPitch: -1.5103, LKneePitch: 0.032, LAnklePitch: 0.4596, LAnkleRoll: 0.0043, RHipRoll: -0.6213, RHipPitch: -1.5077, RKneePitch: 0.0049, RAnklePitch: 0.4895, RAnkleRoll: 0.0557}
  contacts: {LFoot: 1.0, RFoot: 0.214}
  imu: {AngleX: -0.0054, AngleY: -0.1001}
- name: Sit#4
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0258, LHipRoll: 0.6963, LHipPitch: -1.4591, LKneePitch: -0.0564, LAnklePitch: 0.559, LAnkleRoll: 0.0161, RHipRoll: -0.6329, RHipPitch: -1.4825, RKneePitch: 0.0051, RAnklePitch: 0.3703, RAnkleRoll: 0.0586}
  contacts: {LFoot: 0.825, RFoot: 0.55}
  imu: {AngleX: -0.0086, AngleY: -0.1288}
- name: Sit#5
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0344, LHipRoll: 0.5798, LHipPitch: -1.5381, LKneePitch: 0.057, LAnklePitch: 0.4879, LAnkleRoll: 0.012, RHipRoll: -0.674, RHipPitch: -1.505, RKneePitch: -0.014, RAnklePitch: 0.4894, RAnkleRoll: 0.0245}
  contacts: {LFoot: 1.0, RFoot: 0.158}
  imu: {AngleX: 0.0136, AngleY: -0.117}
- name: Sit#6
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0226, LHipRoll: 0.6613, LHipPitch: -1.5366, LKneePitch: 0.0458, LAnklePitch: 0.4204, LAnkleRoll: -0.0185, RHipRoll: -0.6543, RHipPitch: -1.486, RKneePitch: -0.0502, RAnklePitch: 0.4128, RAnkleRoll: 0.0307}
  contacts: {LFoot: 0.806, RFoot: 0.572}
  imu: {AngleX: 0.0027, AngleY: -0.1014}
- name: Sit#7
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.1544, LHipRoll: 0.6326, LHipPitch: -1.4974, LKneePitch: 0.0012, LAnklePitch: 0.5194, LAnkleRoll: -0.0964, RHipRoll: -0.5915, RHipPitch: -1.4662, RKneePitch: 0.1038, RAnklePitch: 0.429, RAnkleRoll: -0.0207}
  contacts: {LFoot: 0.0, RFoot: 0.951}
  imu: {AngleX: -0.004, AngleY: -0.2775}
- name: Sit#8
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0135, LHipRoll: 0.6673, LHipPitch: -1.5113, LKneePitch: -0.0891, LAnklePitch: 0.4668, LAnkleRoll: 0.0082, RHipRoll: -0.5899, RHipPitch: -1.5382, RKneePitch: -0.0029, RAnklePitch: 0.3623, RAnkleRoll: -0.0506}
  contacts: {LFoot: 0.274, RFoot: 1.0}
  imu: {AngleX: -0.0119, AngleY: -0.0608}
- name: Sit#9
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0164, LHipRoll: 0.5271, LHipPitch: -1.4228, LKneePitch: -0.0217, LAnklePitch: 0.4096, LAnkleRoll: -0.0086, RHipRoll: -0.6814, RHipPitch: -1.4975, RKneePitch: 0.136, RAnklePitch: 0.4335, RAnkleRoll: -0.0559}
  contacts: {LFoot: 0.635, RFoot: 0.615}
  imu: {AngleX: 0.0126, AngleY: -0.1616}
- name: Sit#10
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0384, LHipRoll: 0.6298, LHipPitch: -1.516, LKneePitch: 0.002, LAnklePitch: 0.4867, LAnkleRoll: -0.017, RHipRoll: -0.5647, RHipPitch: -1.5003, RKneePitch: -0.0119, RAnklePitch: 0.4422, RAnkleRoll: -0.0133}
  contacts: {LFoot: 0.584, RFoot: 0.867}
  imu: {AngleX: -0.0066, AngleY: -0.0621}
- name: Sit#11
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0616, LHipRoll: 0.6324, LHipPitch: -1.5336, LKneePitch: 0.0602, LAnklePitch: 0.4299, LAnkleRoll: -0.0319, RHipRoll: -0.6591, RHipPitch: -1.4942, RKneePitch: 0.0108, RAnklePitch: 0.3761, RAnkleRoll: -0.0329}
  contacts: {LFoot: 0.62, RFoot: 0.869}
  imu: {AngleX: 0.0051, AngleY: -0.0527}
- name: Sit#12
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0263, LHipRoll: 0.6643, LHipPitch: -1.5197, LKneePitch: -0.0328, LAnklePitch: 0.5239, LAnkleRoll: 0.0097, RHipRoll: -0.5008, RHipPitch: -1.533, RKneePitch: 0.0191, RAnklePitch: 0.4415, RAnkleRoll: -0.0359}
  contacts: {LFoot: 0.418, RFoot: 1.0}
  imu: {AngleX: -0.0199, AngleY: -0.0544}
- name: Sit#13
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0409, LHipRoll: 0.6368, LHipPitch: -1.5076, LKneePitch: 0.0344, LAnklePitch: 0.4908, LAnkleRoll: -0.012, RHipRoll: -0.6255, RHipPitch: -1.5355, RKneePitch: 0.1, RAnklePitch: 0.426, RAnkleRoll: -0.0055}
  contacts: {LFoot: 0.671, RFoot: 0.646}
  imu: {AngleX: -0.0028, AngleY: -0.1383}
- name: Sit#14
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.005, LHipRoll: 0.6906, LHipPitch: -1.4948, LKneePitch: -0.0397, LAnklePitch: 0.4679, LAnkleRoll: -0.018, RHipRoll: -0.6332, RHipPitch: -1.4854, RKneePitch: -0.0352, RAnklePitch: 0.4378, RAnkleRoll: -0.0325}
  contacts: {LFoot: 0.008, RFoot: 1.0}
  imu: {AngleX: -0.0076, AngleY: -0.0915}
- name: Sit#15
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.05, LHipRoll: 0.5934, LHipPitch: -1.5375, LKneePitch: -0.0226, LAnklePitch: 0.4055, LAnkleRoll: 0.1207, RHipRoll: -0.6578, RHipPitch: -1.5274, RKneePitch: -0.0795, RAnklePitch: 0.4549, RAnkleRoll: 0.0028}
  contacts: {LFoot: 1.0, RFoot: 0.569}
  imu: {AngleX: 0.0089, AngleY: -0.0066}
- name: Sit#16
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0027, LHipRoll: 0.6898, LHipPitch: -1.5288, LKneePitch: 0.0005, LAnklePitch: 0.4681, LAnkleRoll: 0.0102, RHipRoll: -0.6884, RHipPitch: -1.5368, RKneePitch: 0.0007, RAnklePitch: 0.5109, RAnkleRoll: 0.0394}
  contacts: {LFoot: 0.545, RFoot: 0.915}
  imu: {AngleX: -0.001, AngleY: -0.0762}
- name: Sit~1
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0087, LHipRoll: 0.65, LHipPitch: -1.5239, LKneePitch: -0.0056, LAnklePitch: 0.4518, LAnkleRoll: 0.0028, RHipRoll: -0.6491, RHipPitch: -1.5239, RKneePitch: -0.0055, RAnklePitch: 0.4519, RAnkleRoll: -0.0028}
  contacts: {LFoot: 0.595, RFoot: 0.591}
  imu: {AngleX: -0.0002, AngleY: -0.0813}
- name: Sit~2
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0159, LHipRoll: 0.6486, LHipPitch: -1.519, LKneePitch: -0.0027, LAnklePitch: 0.4526, LAnkleRoll: 0.0024, RHipRoll: -0.651, RHipPitch: -1.5189, RKneePitch: -0.0034, RAnklePitch: 0.4525, RAnkleRoll: -0.0025}
  contacts: {LFoot: 0.511, RFoot: 0.531}
  imu: {AngleX: 0.0007, AngleY: -0.0917}
- name: Sit~3
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0005, LHipRoll: 0.6493, LHipPitch: -1.5295, LKneePitch: -0.0088, LAnklePitch: 0.4508, LAnkleRoll: 0.0029, RHipRoll: -0.6491, RHipPitch: -1.5295, RKneePitch: -0.0088, RAnklePitch: 0.4509, RAnkleRoll: -0.003}
  contacts: {LFoot: 0.68, RFoot: 0.677}
  imu: {AngleX: -0.0001, AngleY: -0.0694}
- name: Sit~4
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0065, LHipRoll: 0.6506, LHipPitch: -1.5337, LKneePitch: -0.0114, LAnklePitch: 0.4504, LAnkleRoll: 0.0035, RHipRoll: -0.6476, RHipPitch: -1.5338, RKneePitch: -0.0105, RAnklePitch: 0.4506, RAnkleRoll: -0.0033}
  contacts: {LFoot: 0.757, RFoot: 0.73}
  imu: {AngleX: -0.0009, AngleY: -0.0599}
- name: Sit~5
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.018, LHipRoll: 0.649, LHipPitch: -1.5176, LKneePitch: -0.0021, LAnklePitch: 0.4528, LAnkleRoll: 0.0022, RHipRoll: -0.6506, RHipPitch: -1.5176, RKneePitch: -0.0025, RAnklePitch: 0.4527, RAnkleRoll: -0.0023}
  contacts: {LFoot: 0.494, RFoot: 0.508}
  imu: {AngleX: 0.0005, AngleY: -0.0947}
- name: Sit~6
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0376, LHipRoll: 0.6392, LHipPitch: -1.504, LKneePitch: 0.0085, LAnklePitch: 0.4546, LAnkleRoll: 0.0015, RHipRoll: -0.6498, RHipPitch: -1.5035, RKneePitch: 0.0043, RAnklePitch: 0.4536, RAnkleRoll: -0.0009}
  contacts: {LFoot: 0.215, RFoot: 0.28}
  imu: {AngleX: 0.0042, AngleY: -0.1237}
- name: Sit~7
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0015, LHipRoll: 0.6494, LHipPitch: -1.5286, LKneePitch: -0.0081, LAnklePitch: 0.4512, LAnkleRoll: 0.0031, RHipRoll: -0.6492, RHipPitch: -1.5286, RKneePitch: -0.008, RAnklePitch: 0.4513, RAnkleRoll: -0.0031}
  contacts: {LFoot: 0.663, RFoot: 0.662}
  imu: {AngleX: -0.0001, AngleY: -0.0712}
- name: Sit~8
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0006, LHipRoll: 0.6492, LHipPitch: -1.5291, LKneePitch: -0.0084, LAnklePitch: 0.4511, LAnkleRoll: 0.0031, RHipRoll: -0.6494, RHipPitch: -1.5291, RKneePitch: -0.0084, RAnklePitch: 0.4511, RAnkleRoll: -0.0031}
  contacts: {LFoot: 0.671, RFoot: 0.673}
  imu: {AngleX: 0.0, AngleY: -0.07}
- name: Sit~9
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0044, LHipRoll: 0.6497, LHipPitch: -1.5268, LKneePitch: -0.0073, LAnklePitch: 0.4511, LAnkleRoll: 0.0029, RHipRoll: -0.6489, RHipPitch: -1.5269, RKneePitch: -0.0072, RAnklePitch: 0.4511, RAnkleRoll: -0.0029}
  contacts: {LFoot: 0.641, RFoot: 0.635}
  imu: {AngleX: -0.0002, AngleY: -0.075}
- name: Sit~10
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0052, LHipRoll: 0.6505, LHipPitch: -1.5261, LKneePitch: -0.0071, LAnklePitch: 0.4517, LAnkleRoll: 0.0029, RHipRoll: -0.6484, RHipPitch: -1.5262, RKneePitch: -0.0066, RAnklePitch: 0.4518, RAnkleRoll: -0.0028}
  contacts: {LFoot: 0.634, RFoot: 0.619}
  imu: {AngleX: -0.0006, AngleY: -0.0764}
- name: Sit~11
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0141, LHipRoll: 0.6484, LHipPitch: -1.5202, LKneePitch: -0.0034, LAnklePitch: 0.4525, LAnkleRoll: 0.0025, RHipRoll: -0.651, RHipPitch: -1.5201, RKneePitch: -0.0041, RAnklePitch: 0.4524, RAnkleRoll: -0.0026}
  contacts: {LFoot: 0.529, RFoot: 0.55}
  imu: {AngleX: 0.0008, AngleY: -0.0891}
- name: Sit~12
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0033, LHipRoll: 0.6511, LHipPitch: -1.5273, LKneePitch: -0.0078, LAnklePitch: 0.4513, LAnkleRoll: 0.0031, RHipRoll: -0.6476, RHipPitch: -1.5275, RKneePitch: -0.007, RAnklePitch: 0.4515, RAnkleRoll: -0.0029}
  contacts: {LFoot: 0.658, RFoot: 0.631}
  imu: {AngleX: -0.001, AngleY: -0.0738}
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
  joints: {LHipYawPitch: -0.0764, LHipRoll: -0.1023, LHipPitch: -1.5359, LKneePitch: 0.5874, LAnklePitch: -0.4105, LAnkleRoll: 0.004, RHipRoll: 0.0109, RHipPitch: -1.5223, RKneePitch: 0.5599, RAnklePitch: -0.463, RAnkleRoll: -0.032}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0041, AngleY: -0.2227}
- name: SitRelax#2
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0136, LHipRoll: 0.0876, LHipPitch: -1.491, LKneePitch: 0.5765, LAnklePitch: -0.463, LAnkleRoll: -0.046, RHipRoll: 0.0114, RHipPitch: -1.5371, RKneePitch: 0.6692, RAnklePitch: -0.4223, RAnkleRoll: 0.0718}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0035, AngleY: -0.2743}
- name: SitRelax#3
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0285, LHipRoll: 0.0358, LHipPitch: -1.4975, LKneePitch: 0.6748, LAnklePitch: -0.4985, LAnkleRoll: 0.0196, RHipRoll: 0.0037, RHipPitch: -1.5087, RKneePitch: 0.687, RAnklePitch: -0.5285, RAnkleRoll: 0.1556}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0025, AngleY: -0.3269}
- name: SitRelax#4
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0404, LHipRoll: -0.0134, LHipPitch: -1.5368, LKneePitch: 0.6337, LAnklePitch: -0.4401, LAnkleRoll: -0.007, RHipRoll: -0.0233, RHipPitch: -1.5247, RKneePitch: 0.6168, RAnklePitch: -0.4078, RAnkleRoll: -0.0136}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0045, AngleY: -0.2969}
- name: SitRelax#5
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.017, LHipRoll: 0.0448, LHipPitch: -1.5153, LKneePitch: 0.6689, LAnklePitch: -0.4776, LAnkleRoll: 0.0194, RHipRoll: 0.0537, RHipPitch: -1.4934, RKneePitch: 0.6074, RAnklePitch: -0.5485, RAnkleRoll: -0.0675}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0012, AngleY: -0.3119}
- name: SitRelax#6
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0051, LHipRoll: 0.05, LHipPitch: -1.5361, LKneePitch: 0.6663, LAnklePitch: -0.4951, LAnkleRoll: -0.0286, RHipRoll: -0.0263, RHipPitch: -1.5351, RKneePitch: 0.6466, RAnklePitch: -0.4701, RAnkleRoll: 0.0109}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0091, AngleY: -0.2863}
- name: SitRelax#7
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0758, LHipRoll: -0.0505, LHipPitch: -1.5217, LKneePitch: 0.6662, LAnklePitch: -0.4253, LAnkleRoll: 0.01, RHipRoll: -0.0882, RHipPitch: -1.5057, RKneePitch: 0.6536, RAnklePitch: -0.4687, RAnkleRoll: -0.0246}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0004, AngleY: -0.3371}
- name: SitRelax#8
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0244, LHipRoll: 0.0169, LHipPitch: -1.4944, LKneePitch: 0.5814, LAnklePitch: -0.4929, LAnkleRoll: -0.0446, RHipRoll: -0.0027, RHipPitch: -1.5376, RKneePitch: 0.6787, RAnklePitch: -0.3996, RAnkleRoll: -0.0222}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0077, AngleY: -0.3035}
- name: SitRelax#9
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0902, LHipRoll: -0.013, LHipPitch: -1.536, LKneePitch: 0.6699, LAnklePitch: -0.5085, LAnkleRoll: -0.0697, RHipRoll: -0.0734, RHipPitch: -1.4794, RKneePitch: 0.5675, RAnklePitch: -0.4813, RAnkleRoll: -0.0779}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0031, AngleY: -0.2413}
- name: SitRelax#10
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0207, LHipRoll: 0.034, LHipPitch: -1.5333, LKneePitch: 0.5954, LAnklePitch: -0.3696, LAnkleRoll: -0.0421, RHipRoll: 0.0356, RHipPitch: -1.5183, RKneePitch: 0.566, RAnklePitch: -0.4463, RAnkleRoll: -0.03}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0075, AngleY: -0.257}
- name: SitRelax#11
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0255, LHipRoll: -0.0113, LHipPitch: -1.5257, LKneePitch: 0.6422, LAnklePitch: -0.5145, LAnkleRoll: 0.0618, RHipRoll: -0.0032, RHipPitch: -1.5277, RKneePitch: 0.6338, RAnklePitch: -0.4384, RAnkleRoll: -0.0837}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.012, AngleY: -0.2941}
- name: SitRelax#12
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0141, LHipRoll: 0.0412, LHipPitch: -1.5004, LKneePitch: 0.6, LAnklePitch: -0.4158, LAnkleRoll: 0.0074, RHipRoll: 0.0336, RHipPitch: -1.5062, RKneePitch: 0.6035, RAnklePitch: -0.4765, RAnkleRoll: -0.114}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0015, AngleY: -0.2884}
- name: SitRelax#13
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: -0.0535, LHipRoll: -0.1733, LHipPitch: -1.5077, LKneePitch: 0.7013, LAnklePitch: -0.4463, LAnkleRoll: 0.0095, RHipRoll: 0.0822, RHipPitch: -1.506, RKneePitch: 0.6909, RAnklePitch: -0.4191, RAnkleRoll: -0.0685}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0044, AngleY: -0.2838}
- name: SitRelax#14
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0437, LHipRoll: 0.0814, LHipPitch: -1.5263, LKneePitch: 0.6881, LAnklePitch: -0.4512, LAnkleRoll: 0.0192, RHipRoll: 0.0089, RHipPitch: -1.479, RKneePitch: 0.583, RAnklePitch: -0.41, RAnkleRoll: 0.0107}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0084, AngleY: -0.3156}
- name: SitRelax#15
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.114, LHipRoll: 0.0313, LHipPitch: -1.4946, LKneePitch: 0.5937, LAnklePitch: -0.5301, LAnkleRoll: 0.0076, RHipRoll: -0.0003, RHipPitch: -1.4869, RKneePitch: 0.6806, RAnklePitch: -0.5289, RAnkleRoll: 0.0356}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 0.0027, AngleY: -0.3852}
- name: SitRelax#16
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {LHipYawPitch: 0.0208, LHipRoll: 0.0603, LHipPitch: -1.5165, LKneePitch: 0.6216, LAnklePitch: -0.4508, LAnkleRoll: -0.0115, RHipRoll: 0.0514, RHipPitch: -1.5379, RKneePitch: 0.6606, RAnklePitch: -0.4942, RAnkleRoll: -0.0091}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -0.0032, AngleY: -0.2867}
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
  joints: {LHipYawPitch: 0.0611, LHipRoll: -0.1525, LHipPitch: 0.1052, LKneePitch: -0.0892, LAnklePitch: -0.0151, LAnkleRoll: 0.0049, RHipRoll: 0.0192, RHipPitch: 0.0696, RKneePitch: 0.0445, RAnklePitch: -0.0283, RAnkleRoll: 0.0514}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -2.2805, AngleY: -1.4825}
- name: LyingBack#2
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0232, LHipRoll: 0.1226, LHipPitch: 0.0006, LKneePitch: 0.0545, LAnklePitch: -0.041, LAnkleRoll: 0.0463, RHipRoll: -0.0277, RHipPitch: 0.0897, RKneePitch: -0.092, RAnklePitch: 0.0183, RAnkleRoll: 0.0616}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -2.1801, AngleY: -1.551}
- name: LyingBack~1
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: -0.0192, LHipRoll: -0.0123, LHipPitch: -0.061, LKneePitch: -0.0405, LAnklePitch: 0.0016, LAnkleRoll: 0.0002, RHipRoll: 0.0035, RHipPitch: 0.0239, RKneePitch: 0.0065, RAnklePitch: 0.0016, RAnkleRoll: 0.0003}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.1218, AngleY: -1.3603}
- name: LyingBack~2
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0337, LHipRoll: -0.0088, LHipPitch: 0.0425, LKneePitch: 0.0163, LAnklePitch: 0.0016, LAnkleRoll: -0.0001, RHipRoll: -0.0003, RHipPitch: 0.005, RKneePitch: -0.0039, RAnklePitch: 0.0016, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.7458, AngleY: -1.3946}
- name: LyingBack~3
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0056, LHipRoll: 0.0014, LHipPitch: -0.0144, LKneePitch: -0.0143, LAnklePitch: 0.0017, LAnkleRoll: 0.0, RHipRoll: -0.0018, RHipPitch: 0.0162, RKneePitch: 0.0019, RAnklePitch: 0.0016, RAnkleRoll: 0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.1481, AngleY: -1.498}
- name: LyingBack~4
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0079, LHipRoll: 0.0017, LHipPitch: -0.0245, LKneePitch: -0.0206, LAnklePitch: 0.0015, LAnkleRoll: 0.0001, RHipRoll: 0.002, RHipPitch: 0.0302, RKneePitch: 0.0098, RAnklePitch: 0.0018, RAnkleRoll: 0.0002}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3533, AngleY: -1.4478}
- name: LyingBack~5
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.025, LHipRoll: 0.0017, LHipPitch: 0.0266, LKneePitch: 0.0081, LAnklePitch: 0.0017, LAnkleRoll: -0.0002, RHipRoll: -0.0106, RHipPitch: 0.0015, RKneePitch: -0.0061, RAnklePitch: 0.0014, RAnkleRoll: -0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.5156, AngleY: -1.5165}
- name: LyingBack~6
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0089, LHipRoll: -0.0107, LHipPitch: 0.0423, LKneePitch: 0.0164, LAnklePitch: 0.0015, LAnkleRoll: -0.0004, RHipRoll: 0.0159, RHipPitch: -0.0263, RKneePitch: -0.0234, RAnklePitch: 0.0014, RAnkleRoll: -0.0003}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.4567, AngleY: -1.3241}
- name: LyingBack~7
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0212, LHipRoll: -0.007, LHipPitch: 0.0408, LKneePitch: 0.0153, LAnklePitch: 0.0016, LAnkleRoll: -0.0001, RHipRoll: 0.0058, RHipPitch: -0.0097, RKneePitch: -0.0116, RAnklePitch: 0.0017, RAnkleRoll: -0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.5398, AngleY: -1.459}
- name: LyingBack~8
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0063, LHipRoll: -0.0071, LHipPitch: 0.03, LKneePitch: 0.0094, LAnklePitch: 0.0014, LAnkleRoll: -0.0002, RHipRoll: 0.0007, RHipPitch: -0.0224, RKneePitch: -0.0185, RAnklePitch: 0.0014, RAnkleRoll: 0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3535, AngleY: -1.4524}
- name: LyingBack~9
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.017, LHipRoll: -0.0006, LHipPitch: -0.012, LKneePitch: -0.013, LAnklePitch: 0.0016, LAnkleRoll: 0.0, RHipRoll: 0.0017, RHipPitch: 0.0326, RKneePitch: 0.011, RAnklePitch: 0.0015, RAnkleRoll: 0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.4501, AngleY: -1.4724}
- name: LyingBack~10
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: -0.0194, LHipRoll: -0.0422, LHipPitch: -0.0716, LKneePitch: -0.0461, LAnklePitch: 0.0015, LAnkleRoll: 0.0004, RHipRoll: 0.0113, RHipPitch: 0.0408, RKneePitch: 0.016, RAnklePitch: 0.0018, RAnkleRoll: 0.0004}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.1755, AngleY: -1.284}
- name: LyingBack~11
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.003, LHipRoll: -0.0076, LHipPitch: -0.0277, LKneePitch: -0.0236, LAnklePitch: 0.0016, LAnkleRoll: 0.0001, RHipRoll: 0.0017, RHipPitch: 0.0246, RKneePitch: 0.007, RAnklePitch: 0.0017, RAnkleRoll: 0.0001}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.2792, AngleY: -1.4474}
- name: LyingBack~12
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {LHipYawPitch: 0.0336, LHipRoll: -0.0003, LHipPitch: 0.0128, LKneePitch: 0.0007, LAnklePitch: 0.0017, LAnkleRoll: -0.0, RHipRoll: 0.0028, RHipPitch: 0.0344, RKneePitch: 0.0116, RAnklePitch: 0.0016, RAnkleRoll: 0.0}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.8049, AngleY: -1.5227}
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
  joints: {LHipYawPitch: 0.0452, LHipRoll: 0.0378, LHipPitch: -0.0042, LKneePitch: -0.0393, LAnklePitch: 0.0955, LAnkleRoll: -0.0064, RHipRoll: 0.03, RHipPitch: -0.0031, RKneePitch: 0.0012, RAnklePitch: -0.0156, RAnkleRoll: -0.0191}
  contacts: {LFoot: 0.785, RFoot: 0.0}
  imu: {AngleX: -3.0469, AngleY: 1.4919}
- name: LyingBelly#2
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0289, LHipRoll: 0.0002, LHipPitch: 0.0273, LKneePitch: -0.0027, LAnklePitch: -0.009, LAnkleRoll: 0.0351, RHipRoll: 0.0107, RHipPitch: 0.0043, RKneePitch: 0.024, RAnklePitch: 0.0103, RAnkleRoll: 0.0056}
  contacts: {LFoot: 0.197, RFoot: 0.857}
  imu: {AngleX: -2.9515, AngleY: 1.4811}
- name: LyingBelly#3
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0266, LHipRoll: 0.0789, LHipPitch: -0.01, LKneePitch: 0.0267, LAnklePitch: -0.0147, LAnkleRoll: 0.0015, RHipRoll: -0.0185, RHipPitch: 0.0133, RKneePitch: -0.0442, RAnklePitch: 0.0363, RAnkleRoll: -0.1308}
  contacts: {LFoot: 0.362, RFoot: 0.741}
  imu: {AngleX: -2.9307, AngleY: 1.4677}
- name: LyingBelly#4
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0403, LHipRoll: 0.0244, LHipPitch: -0.0099, LKneePitch: 0.0321, LAnklePitch: 0.0185, LAnkleRoll: -0.0578, RHipRoll: 0.0148, RHipPitch: -0.0112, RKneePitch: 0.0335, RAnklePitch: -0.012, RAnkleRoll: 0.0305}
  contacts: {LFoot: 0.031, RFoot: 0.56}
  imu: {AngleX: -3.0499, AngleY: 1.5049}
- name: LyingBelly#5
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0672, LHipRoll: 0.0157, LHipPitch: -0.0262, LKneePitch: 0.011, LAnklePitch: -0.0539, LAnkleRoll: 0.0293, RHipRoll: -0.016, RHipPitch: 0.0132, RKneePitch: -0.0628, RAnklePitch: -0.0423, RAnkleRoll: -0.0645}
  contacts: {LFoot: 0.619, RFoot: 0.373}
  imu: {AngleX: -3.0907, AngleY: 1.4892}
- name: LyingBelly#6
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0263, LHipRoll: -0.0322, LHipPitch: 0.0173, LKneePitch: 0.0254, LAnklePitch: 0.0191, LAnkleRoll: 0.0718, RHipRoll: -0.0176, RHipPitch: 0.014, RKneePitch: 0.036, RAnklePitch: -0.018, RAnkleRoll: 0.0386}
  contacts: {LFoot: 0.021, RFoot: 0.333}
  imu: {AngleX: -3.0836, AngleY: 1.5145}
- name: LyingBelly#7
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0067, LHipRoll: 0.1134, LHipPitch: -0.0464, LKneePitch: 0.0241, LAnklePitch: 0.0311, LAnkleRoll: -0.1082, RHipRoll: -0.056, RHipPitch: -0.0454, RKneePitch: 0.0194, RAnklePitch: 0.0204, RAnkleRoll: -0.0279}
  contacts: {LFoot: 0.984, RFoot: 1.0}
  imu: {AngleX: -3.0885, AngleY: 1.4627}
- name: LyingBelly#8
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0729, LHipRoll: -0.075, LHipPitch: -0.0738, LKneePitch: 0.0511, LAnklePitch: 0.0147, LAnkleRoll: -0.0628, RHipRoll: -0.0694, RHipPitch: -0.0769, RKneePitch: 0.0881, RAnklePitch: -0.0233, RAnkleRoll: -0.0444}
  contacts: {LFoot: 0.865, RFoot: 0.621}
  imu: {AngleX: -3.1207, AngleY: 1.4899}
- name: LyingBelly#9
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0244, LHipRoll: 0.0031, LHipPitch: 0.0092, LKneePitch: 0.0342, LAnklePitch: -0.0382, LAnkleRoll: 0.0077, RHipRoll: -0.1086, RHipPitch: 0.0136, RKneePitch: -0.0181, RAnklePitch: 0.0309, RAnkleRoll: -0.0497}
  contacts: {LFoot: 0.235, RFoot: 0.592}
  imu: {AngleX: -2.831, AngleY: 1.4982}
- name: LyingBelly#10
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0744, LHipRoll: -0.035, LHipPitch: 0.0096, LKneePitch: 0.0004, LAnklePitch: 0.0671, LAnkleRoll: -0.0017, RHipRoll: 0.0587, RHipPitch: -0.0274, RKneePitch: 0.0808, RAnklePitch: 0.0067, RAnkleRoll: -0.0325}
  contacts: {LFoot: 0.347, RFoot: 0.021}
  imu: {AngleX: -2.9717, AngleY: 1.4562}
- name: LyingBelly#11
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0203, LHipRoll: 0.0456, LHipPitch: 0.0271, LKneePitch: -0.0766, LAnklePitch: 0.021, LAnkleRoll: -0.0169, RHipRoll: 0.0049, RHipPitch: -0.0484, RKneePitch: 0.0454, RAnklePitch: -0.0074, RAnkleRoll: 0.0204}
  contacts: {LFoot: 0.689, RFoot: 0.241}
  imu: {AngleX: -3.0325, AngleY: 1.4787}
- name: LyingBelly#12
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0777, LHipRoll: 0.0101, LHipPitch: 0.0469, LKneePitch: 0.015, LAnklePitch: 0.0519, LAnkleRoll: 0.1355, RHipRoll: -0.0999, RHipPitch: 0.0365, RKneePitch: 0.0246, RAnklePitch: 0.041, RAnkleRoll: 0.0249}
  contacts: {LFoot: 0.394, RFoot: 0.307}
  imu: {AngleX: -2.9222, AngleY: 1.485}
- name: LyingBelly#13
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0155, LHipRoll: -0.0013, LHipPitch: -0.0019, LKneePitch: -0.0413, LAnklePitch: -0.0205, LAnkleRoll: 0.0601, RHipRoll: 0.0386, RHipPitch: -0.0446, RKneePitch: -0.0107, RAnklePitch: 0.0863, RAnkleRoll: 0.0039}
  contacts: {LFoot: 0.725, RFoot: 0.937}
  imu: {AngleX: -3.0731, AngleY: 1.4779}
- name: LyingBelly#14
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0517, LHipRoll: -0.0333, LHipPitch: 0.0466, LKneePitch: -0.0771, LAnklePitch: 0.0628, LAnkleRoll: 0.0286, RHipRoll: 0.009, RHipPitch: -0.0433, RKneePitch: 0.0944, RAnklePitch: -0.0387, RAnkleRoll: 0.0208}
  contacts: {LFoot: 0.161, RFoot: 0.879}
  imu: {AngleX: -2.8795, AngleY: 1.4593}
- name: LyingBelly~1
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0469, LHipRoll: -0.0094, LHipPitch: -0.0425, LKneePitch: -0.0164, LAnklePitch: -0.0013, LAnkleRoll: -0.0005, RHipRoll: -0.0131, RHipPitch: -0.0188, RKneePitch: -0.0021, RAnklePitch: 0.0027, RAnkleRoll: -0.0013}
  contacts: {LFoot: 0.0, RFoot: 0.289}
  imu: {AngleX: 2.2664, AngleY: 1.3206}
- name: LyingBelly~2
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0109, LHipRoll: -0.0026, LHipPitch: -0.0133, LKneePitch: 0.0003, LAnklePitch: 0.0024, LAnkleRoll: -0.0001, RHipRoll: 0.0086, RHipPitch: -0.0142, RKneePitch: -0.0, RAnklePitch: 0.0023, RAnkleRoll: 0.0015}
  contacts: {LFoot: 0.389, RFoot: 0.38}
  imu: {AngleX: -3.0639, AngleY: 1.4832}
- name: LyingBelly~3
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0189, LHipRoll: -0.0088, LHipPitch: -0.0186, LKneePitch: -0.0029, LAnklePitch: 0.0013, LAnkleRoll: -0.0008, RHipRoll: 0.0071, RHipPitch: 0.0481, RKneePitch: 0.0376, RAnklePitch: 0.0149, RAnkleRoll: 0.0033}
  contacts: {LFoot: 0.312, RFoot: 1.0}
  imu: {AngleX: 1.7141, AngleY: 1.3487}
- name: LyingBelly~4
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0145, LHipRoll: -0.006, LHipPitch: -0.0299, LKneePitch: -0.0095, LAnklePitch: -0.0003, LAnkleRoll: -0.0009, RHipRoll: 0.021, RHipPitch: 0.0023, RKneePitch: 0.0099, RAnklePitch: 0.006, RAnkleRoll: 0.0043}
  contacts: {LFoot: 0.171, RFoot: 0.591}
  imu: {AngleX: 1.8406, AngleY: 1.4521}
- name: LyingBelly~5
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0221, LHipRoll: 0.0049, LHipPitch: -0.0136, LKneePitch: 0.0006, LAnklePitch: 0.003, LAnkleRoll: 0.0008, RHipRoll: 0.0029, RHipPitch: -0.0166, RKneePitch: -0.0013, RAnklePitch: 0.0023, RAnkleRoll: 0.0005}
  contacts: {LFoot: 0.379, RFoot: 0.345}
  imu: {AngleX: -2.9513, AngleY: 1.4664}
- name: LyingBelly~6
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0128, LHipRoll: 0.0058, LHipPitch: 0.0355, LKneePitch: 0.0299, LAnklePitch: 0.0121, LAnkleRoll: -0.0008, RHipRoll: 0.0048, RHipPitch: -0.0108, RKneePitch: 0.0, RAnklePitch: -0.001, RAnkleRoll: 0.0017}
  contacts: {LFoot: 0.968, RFoot: 0.474}
  imu: {AngleX: -1.6849, AngleY: 1.4213}
- name: LyingBelly~7
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.026, LHipRoll: 0.0086, LHipPitch: 0.0281, LKneePitch: 0.0246, LAnklePitch: 0.0094, LAnkleRoll: 0.0009, RHipRoll: 0.003, RHipPitch: 0.0128, RKneePitch: 0.0165, RAnklePitch: 0.0079, RAnkleRoll: 0.0}
  contacts: {LFoot: 0.894, RFoot: 0.704}
  imu: {AngleX: -1.8736, AngleY: 1.5341}
- name: LyingBelly~8
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0726, LHipRoll: 0.0043, LHipPitch: 0.0253, LKneePitch: 0.0239, LAnklePitch: 0.0102, LAnkleRoll: 0.0015, RHipRoll: 0.0186, RHipPitch: 0.0785, RKneePitch: 0.0572, RAnklePitch: 0.0238, RAnkleRoll: 0.0066}
  contacts: {LFoot: 0.861, RFoot: 1.0}
  imu: {AngleX: 1.5825, AngleY: 1.4021}
- name: LyingBelly~9
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: 0.0047, LHipRoll: -0.0051, LHipPitch: -0.0346, LKneePitch: -0.0126, LAnklePitch: -0.0026, LAnkleRoll: -0.0005, RHipRoll: 0.0445, RHipPitch: 0.0301, RKneePitch: 0.0269, RAnklePitch: 0.0118, RAnkleRoll: 0.009}
  contacts: {LFoot: 0.133, RFoot: 1.0}
  imu: {AngleX: 1.7759, AngleY: 1.3302}
- name: LyingBelly~10
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0129, LHipRoll: 0.0018, LHipPitch: -0.0148, LKneePitch: -0.0004, LAnklePitch: 0.0021, LAnkleRoll: -0.0, RHipRoll: 0.01, RHipPitch: -0.0074, RKneePitch: 0.0041, RAnklePitch: 0.0042, RAnkleRoll: 0.0019}
  contacts: {LFoot: 0.376, RFoot: 0.448}
  imu: {AngleX: 2.7515, AngleY: 1.4925}
- name: LyingBelly~11
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0223, LHipRoll: -0.0076, LHipPitch: -0.0421, LKneePitch: -0.016, LAnklePitch: -0.0016, LAnkleRoll: -0.0002, RHipRoll: 0.0239, RHipPitch: 0.0024, RKneePitch: 0.0095, RAnklePitch: 0.0046, RAnkleRoll: 0.0046}
  contacts: {LFoot: 0.0, RFoot: 0.638}
  imu: {AngleX: 1.5391, AngleY: 1.4154}
- name: LyingBelly~12
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {LHipYawPitch: -0.0122, LHipRoll: -0.008, LHipPitch: -0.0415, LKneePitch: -0.0156, LAnklePitch: -0.001, LAnkleRoll: 0.0001, RHipRoll: 0.0335, RHipPitch: 0.0149, RKneePitch: 0.0183, RAnklePitch: 0.0102, RAnkleRoll: 0.0074}
  contacts: {LFoot: 0.0, RFoot: 0.771}
  imu: {AngleX: 1.956, AngleY: 1.3513}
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
  joints: {LHipYawPitch: -0.0216, LHipRoll: -0.0725, LHipPitch: 0.4859, LKneePitch: 0.5119, LAnklePitch: 0.029, LAnkleRoll: 0.0128, RHipRoll: 0.0173, RHipPitch: 0.4726, RKneePitch: 0.5003, RAnklePitch: 0.0124, RAnkleRoll: 0.1021}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -1.3323, AngleY: 0.1604}
- name: LyingLeft#2
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: 0.0011, LHipRoll: -0.048, LHipPitch: 0.4853, LKneePitch: 0.5732, LAnklePitch: 0.0316, LAnkleRoll: 0.0367, RHipRoll: -0.0164, RHipPitch: 0.4737, RKneePitch: 0.5413, RAnklePitch: 0.0243, RAnkleRoll: 0.0529}
  contacts: {LFoot: 0.864, RFoot: 0.0}
  imu: {AngleX: -1.3545, AngleY: 0.1601}
- name: LyingLeft#3
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: 0.005, LHipRoll: -0.0646, LHipPitch: 0.4851, LKneePitch: 0.5012, LAnklePitch: -0.0915, LAnkleRoll: -0.0193, RHipRoll: -0.0261, RHipPitch: 0.4732, RKneePitch: 0.5529, RAnklePitch: 0.0064, RAnkleRoll: -0.0051}
  contacts: {LFoot: 0.223, RFoot: 0.0}
  imu: {AngleX: -1.346, AngleY: 0.1694}
- name: LyingLeft#4
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.1384, LHipRoll: -0.0395, LHipPitch: 0.4859, LKneePitch: 0.5543, LAnklePitch: -0.0415, LAnkleRoll: -0.0152, RHipRoll: -0.0209, RHipPitch: 0.4807, RKneePitch: 0.5574, RAnklePitch: -0.0038, RAnkleRoll: -0.0365}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -1.3695, AngleY: 0.0842}
- name: LyingLeft#5
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.1563, LHipRoll: -0.1542, LHipPitch: 0.4848, LKneePitch: 0.587, LAnklePitch: -0.0231, LAnkleRoll: 0.0102, RHipRoll: 0.0614, RHipPitch: 0.4809, RKneePitch: 0.6377, RAnklePitch: 0.0762, RAnkleRoll: 0.1061}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3464, AngleY: 0.0131}
- name: LyingLeft#6
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0224, LHipRoll: -0.0399, LHipPitch: 0.4853, LKneePitch: 0.5573, LAnklePitch: -0.0195, LAnkleRoll: -0.0561, RHipRoll: 0.0183, RHipPitch: 0.4732, RKneePitch: 0.5099, RAnklePitch: 0.0455, RAnkleRoll: -0.0012}
  contacts: {LFoot: 0.077, RFoot: 0.0}
  imu: {AngleX: -1.3503, AngleY: 0.1604}
- name: LyingLeft#7
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0966, LHipRoll: -0.0783, LHipPitch: 0.4854, LKneePitch: 0.5269, LAnklePitch: 0.0114, LAnkleRoll: 0.0375, RHipRoll: 0.0781, RHipPitch: 0.4759, RKneePitch: 0.5032, RAnklePitch: -0.1, RAnkleRoll: 0.0239}
  contacts: {LFoot: 0.656, RFoot: 0.0}
  imu: {AngleX: -1.3454, AngleY: 0.1094}
- name: LyingLeft#8
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0531, LHipRoll: -0.066, LHipPitch: 0.4853, LKneePitch: 0.5191, LAnklePitch: 0.0378, LAnkleRoll: 0.011, RHipRoll: 0.0509, RHipPitch: 0.4738, RKneePitch: 0.5459, RAnklePitch: -0.0575, RAnkleRoll: -0.0278}
  contacts: {LFoot: 0.422, RFoot: 0.0}
  imu: {AngleX: -1.3448, AngleY: 0.1403}
- name: LyingLeft#9
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.122, LHipRoll: -0.0976, LHipPitch: 0.4852, LKneePitch: 0.4711, LAnklePitch: -0.0428, LAnkleRoll: 0.0645, RHipRoll: -0.0469, RHipPitch: 0.4804, RKneePitch: 0.5201, RAnklePitch: 0.0217, RAnkleRoll: 0.038}
  contacts: {LFoot: 0.09, RFoot: 0.0}
  imu: {AngleX: -1.3505, AngleY: 0.088}
- name: LyingLeft#10
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: 0.0504, LHipRoll: 0.0258, LHipPitch: 0.4858, LKneePitch: 0.471, LAnklePitch: 0.1513, LAnkleRoll: -0.0455, RHipRoll: 0.0038, RHipPitch: 0.4682, RKneePitch: 0.5123, RAnklePitch: -0.0039, RAnkleRoll: -0.042}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -1.3559, AngleY: 0.2864}
- name: LyingLeft#11
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0797, LHipRoll: -0.1017, LHipPitch: 0.485, LKneePitch: 0.6608, LAnklePitch: -0.0412, LAnkleRoll: -0.0005, RHipRoll: 0.0676, RHipPitch: 0.4761, RKneePitch: 0.5154, RAnklePitch: 0.0094, RAnkleRoll: -0.0421}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.336, AngleY: 0.0866}
- name: LyingLeft#12
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0892, LHipRoll: -0.1397, LHipPitch: 0.485, LKneePitch: 0.5675, LAnklePitch: 0.0271, LAnkleRoll: 0.0168, RHipRoll: 0.0833, RHipPitch: 0.4755, RKneePitch: 0.5511, RAnklePitch: -0.0, RAnkleRoll: 0.0274}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3147, AngleY: 0.0861}
- name: LyingLeft#13
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0442, LHipRoll: -0.0397, LHipPitch: 0.4855, LKneePitch: 0.5122, LAnklePitch: 0.0441, LAnkleRoll: -0.0307, RHipRoll: -0.0164, RHipPitch: 0.4751, RKneePitch: 0.4783, RAnklePitch: 0.0842, RAnkleRoll: -0.0151}
  contacts: {LFoot: 0.68, RFoot: 0.0}
  imu: {AngleX: -1.357, AngleY: 0.1554}
- name: LyingLeft#14
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0964, LHipRoll: -0.0825, LHipPitch: 0.4853, LKneePitch: 0.4126, LAnklePitch: 0.0018, LAnkleRoll: -0.0145, RHipRoll: 0.0201, RHipPitch: 0.476, RKneePitch: 0.5445, RAnklePitch: 0.046, RAnkleRoll: -0.0513}
  contacts: {LFoot: 0.052, RFoot: 0.0}
  imu: {AngleX: -1.3477, AngleY: 0.1278}
- name: LyingLeft#15
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0339, LHipRoll: -0.0528, LHipPitch: 0.4853, LKneePitch: 0.5295, LAnklePitch: -0.0509, LAnkleRoll: -0.0288, RHipRoll: 0.0272, RHipPitch: 0.4739, RKneePitch: 0.5987, RAnklePitch: -0.0629, RAnkleRoll: -0.0946}
  contacts: {LFoot: 0.406, RFoot: 0.0}
  imu: {AngleX: -1.3521, AngleY: 0.1502}
- name: LyingLeft#16
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: 0.0195, LHipRoll: -0.1011, LHipPitch: 0.4849, LKneePitch: 0.5875, LAnklePitch: 0.0357, LAnkleRoll: 0.0135, RHipRoll: -0.0011, RHipPitch: 0.4714, RKneePitch: 0.6176, RAnklePitch: 0.0394, RAnkleRoll: -0.0227}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.297, AngleY: 0.1681}
- name: LyingLeft~1
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0426, LHipRoll: -0.0428, LHipPitch: 0.4846, LKneePitch: 0.532, LAnklePitch: -0.0002, LAnkleRoll: 0.002, RHipRoll: 0.0347, RHipPitch: 0.4825, RKneePitch: 0.5273, RAnklePitch: -0.0001, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.5327, AngleY: 0.0162}
- name: LyingLeft~2
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0863, LHipRoll: -0.0911, LHipPitch: 0.4847, LKneePitch: 0.5333, LAnklePitch: 0.0001, LAnkleRoll: 0.0015, RHipRoll: 0.0343, RHipPitch: 0.4822, RKneePitch: 0.5265, RAnklePitch: 0.0002, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.4474, AngleY: 0.0048}
- name: LyingLeft~3
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0273, LHipRoll: -0.0785, LHipPitch: 0.486, LKneePitch: 0.5448, LAnklePitch: 0.0081, LAnkleRoll: -0.0131, RHipRoll: 0.0325, RHipPitch: 0.4682, RKneePitch: 0.5213, RAnklePitch: -0.0005, RAnkleRoll: 0.0017}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -1.2668, AngleY: 0.2555}
- name: LyingLeft~4
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.046, LHipRoll: -0.0697, LHipPitch: 0.4863, LKneePitch: 0.5504, LAnklePitch: 0.0029, LAnkleRoll: -0.0002, RHipRoll: 0.0334, RHipPitch: 0.4736, RKneePitch: 0.5232, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.081, RFoot: 0.0}
  imu: {AngleX: -1.3386, AngleY: 0.1386}
- name: LyingLeft~5
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0473, LHipRoll: -0.0593, LHipPitch: 0.486, LKneePitch: 0.546, LAnklePitch: -0.0001, LAnkleRoll: 0.0015, RHipRoll: 0.0337, RHipPitch: 0.4744, RKneePitch: 0.5237, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.3597, AngleY: 0.1303}
- name: LyingLeft~6
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0207, LHipRoll: -0.011, LHipPitch: 0.4841, LKneePitch: 0.5253, LAnklePitch: -0.0001, LAnkleRoll: 0.0019, RHipRoll: 0.0345, RHipPitch: 0.478, RKneePitch: 0.5256, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: -1.4726, AngleY: 0.1029}
- name: LyingLeft~7
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0615, LHipRoll: -0.0729, LHipPitch: 0.4855, LKneePitch: 0.5442, LAnklePitch: 0.0005, LAnkleRoll: -0.0015, RHipRoll: 0.0332, RHipPitch: 0.4771, RKneePitch: 0.5241, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 0.21, RFoot: 0.0}
  imu: {AngleX: -1.3006, AngleY: 0.0373}
- name: LyingLeft~8
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {LHipYawPitch: -0.0394, LHipRoll: -0.1078, LHipPitch: 0.486, LKneePitch: 0.549, LAnklePitch: 0.0062, LAnkleRoll: -0.0161, RHipRoll: 0.0331, RHipPitch: 0.4722, RKneePitch: 0.5229, RAnklePitch: -0.0003, RAnkleRoll: 0.0018}
  contacts: {LFoot: 1.0, RFoot: 0.0}
  imu: {AngleX: -1.2886, AngleY: 0.1519}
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
  joints: {LHipYawPitch: -0.0754, LHipRoll: -0.0082, LHipPitch: 0.4776, LKneePitch: 0.5931, LAnklePitch: 0.0117, LAnkleRoll: 0.0182, RHipRoll: 0.1357, RHipPitch: 0.4849, RKneePitch: 0.4753, RAnklePitch: -0.0413, RAnkleRoll: -0.0715}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3444, AngleY: 0.0833}
- name: LyingRight#2
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0745, LHipRoll: 0.0755, LHipPitch: 0.4794, LKneePitch: 0.5745, LAnklePitch: -0.0291, LAnkleRoll: -0.0837, RHipRoll: 0.0251, RHipPitch: 0.4859, RKneePitch: 0.4878, RAnklePitch: -0.018, RAnkleRoll: 0.0342}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3706, AngleY: 0.1124}
- name: LyingRight#3
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.1138, LHipRoll: -0.0825, LHipPitch: 0.4767, LKneePitch: 0.5315, LAnklePitch: -0.0061, LAnkleRoll: -0.0639, RHipRoll: 0.0872, RHipPitch: 0.4852, RKneePitch: 0.5408, RAnklePitch: 0.0327, RAnkleRoll: -0.0882}
  contacts: {LFoot: 0.0, RFoot: 0.239}
  imu: {AngleX: 1.3503, AngleY: 0.0877}
- name: LyingRight#4
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0399, LHipRoll: -0.0103, LHipPitch: 0.4748, LKneePitch: 0.5581, LAnklePitch: -0.0732, LAnkleRoll: -0.044, RHipRoll: 0.0607, RHipPitch: 0.4852, RKneePitch: 0.571, RAnklePitch: -0.0084, RAnkleRoll: 0.0772}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3482, AngleY: 0.1374}
- name: LyingRight#5
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0162, LHipRoll: -0.0196, LHipPitch: 0.4728, LKneePitch: 0.5701, LAnklePitch: -0.0166, LAnkleRoll: -0.076, RHipRoll: 0.0634, RHipPitch: 0.4854, RKneePitch: 0.5259, RAnklePitch: 0.0787, RAnkleRoll: -0.0339}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3404, AngleY: 0.1608}
- name: LyingRight#6
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0045, LHipRoll: -0.0457, LHipPitch: 0.4723, LKneePitch: 0.5108, LAnklePitch: 0.0654, LAnkleRoll: -0.0469, RHipRoll: 0.0108, RHipPitch: 0.4853, RKneePitch: 0.7229, RAnklePitch: 0.0288, RAnkleRoll: 0.0244}
  contacts: {LFoot: 0.0, RFoot: 0.187}
  imu: {AngleX: 1.3565, AngleY: 0.1494}
- name: LyingRight#7
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0645, LHipRoll: -0.0274, LHipPitch: 0.4757, LKneePitch: 0.5431, LAnklePitch: 0.0265, LAnkleRoll: 0.0448, RHipRoll: 0.0325, RHipPitch: 0.4855, RKneePitch: 0.6117, RAnklePitch: 0.0918, RAnkleRoll: -0.0176}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3585, AngleY: 0.1293}
- name: LyingRight#8
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0404, LHipRoll: 0.0322, LHipPitch: 0.4766, LKneePitch: 0.478, LAnklePitch: -0.0412, LAnkleRoll: -0.0016, RHipRoll: 0.1089, RHipPitch: 0.485, RKneePitch: 0.506, RAnklePitch: 0.0573, RAnkleRoll: 0.0293}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3431, AngleY: 0.1174}
- name: LyingRight#9
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.1014, LHipRoll: -0.1091, LHipPitch: 0.4737, LKneePitch: 0.5353, LAnklePitch: 0.1005, LAnkleRoll: -0.018, RHipRoll: 0.0658, RHipPitch: 0.4852, RKneePitch: 0.5509, RAnklePitch: -0.048, RAnkleRoll: 0.0965}
  contacts: {LFoot: 0.0, RFoot: 0.143}
  imu: {AngleX: 1.3262, AngleY: 0.1276}
- name: LyingRight#10
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0844, LHipRoll: 0.075, LHipPitch: 0.4783, LKneePitch: 0.5755, LAnklePitch: 0.0162, LAnkleRoll: -0.0589, RHipRoll: 0.0553, RHipPitch: 0.4857, RKneePitch: 0.5359, RAnklePitch: -0.0197, RAnkleRoll: 0.0492}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3434, AngleY: 0.1312}
- name: LyingRight#11
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0704, LHipRoll: -0.0675, LHipPitch: 0.4759, LKneePitch: 0.5613, LAnklePitch: -0.0094, LAnkleRoll: -0.0376, RHipRoll: 0.1347, RHipPitch: 0.4849, RKneePitch: 0.462, RAnklePitch: 0.0478, RAnkleRoll: -0.0298}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.3454, AngleY: 0.0872}
- name: LyingRight#12
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.1034, LHipRoll: -0.0924, LHipPitch: 0.4762, LKneePitch: 0.5418, LAnklePitch: -0.0422, LAnkleRoll: 0.0453, RHipRoll: 0.0214, RHipPitch: 0.4857, RKneePitch: 0.6743, RAnklePitch: 0.0401, RAnkleRoll: -0.004}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3661, AngleY: 0.0989}
- name: LyingRight#13
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0404, LHipRoll: 0.0573, LHipPitch: 0.4763, LKneePitch: 0.5065, LAnklePitch: -0.0539, LAnkleRoll: -0.0018, RHipRoll: 0.046, RHipPitch: 0.4855, RKneePitch: 0.5429, RAnklePitch: 0.019, RAnkleRoll: -0.0164}
  contacts: {LFoot: 0.0, RFoot: 1.0}
  imu: {AngleX: 1.3604, AngleY: 0.1436}
- name: LyingRight#14
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: 0.0361, LHipRoll: -0.0136, LHipPitch: 0.4704, LKneePitch: 0.4325, LAnklePitch: 0.0287, LAnkleRoll: -0.0735, RHipRoll: 0.089, RHipPitch: 0.485, RKneePitch: 0.4882, RAnklePitch: -0.044, RAnkleRoll: -0.0199}
  contacts: {LFoot: 0.0, RFoot: 0.034}
  imu: {AngleX: 1.3263, AngleY: 0.1815}
- name: LyingRight#15
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0842, LHipRoll: 0.0814, LHipPitch: 0.4796, LKneePitch: 0.5918, LAnklePitch: -0.0035, LAnkleRoll: -0.0252, RHipRoll: 0.0798, RHipPitch: 0.4851, RKneePitch: 0.5723, RAnklePitch: 0.0332, RAnkleRoll: -0.0819}
  contacts: {LFoot: 0.0, RFoot: 0.155}
  imu: {AngleX: 1.3494, AngleY: 0.1024}
- name: LyingRight#16
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0966, LHipRoll: -0.0547, LHipPitch: 0.4762, LKneePitch: 0.6108, LAnklePitch: 0.0351, LAnkleRoll: -0.0083, RHipRoll: 0.0431, RHipPitch: 0.4857, RKneePitch: 0.5559, RAnklePitch: 0.02, RAnkleRoll: 0.0061}
  contacts: {LFoot: 0.0, RFoot: 0.881}
  imu: {AngleX: 1.3621, AngleY: 0.1148}
- name: LyingRight~1
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0607, LHipRoll: -0.0338, LHipPitch: 0.4771, LKneePitch: 0.5248, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0635, RHipPitch: 0.4852, RKneePitch: 0.5383, RAnklePitch: -0.0006, RAnkleRoll: -0.0015}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.4015, AngleY: 0.0896}
- name: LyingRight~2
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0254, LHipRoll: -0.0338, LHipPitch: 0.4741, LKneePitch: 0.5238, LAnklePitch: -0.0004, LAnkleRoll: -0.0018, RHipRoll: 0.0205, RHipPitch: 0.4845, RKneePitch: 0.5269, RAnklePitch: -0.0002, RAnkleRoll: -0.0009}
  contacts: {LFoot: 0.0, RFoot: 0.088}
  imu: {AngleX: 1.3875, AngleY: 0.1557}
- name: LyingRight~3
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0783, LHipRoll: -0.0337, LHipPitch: 0.4845, LKneePitch: 0.5296, LAnklePitch: 0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0708, RHipPitch: 0.475, RKneePitch: 0.5224, RAnklePitch: 0.0, RAnkleRoll: -0.0017}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.5833, AngleY: -0.1016}
- name: LyingRight~4
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0549, LHipRoll: -0.0337, LHipPitch: 0.4751, LKneePitch: 0.5238, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0532, RHipPitch: 0.4846, RKneePitch: 0.5255, RAnklePitch: -0.0018, RAnkleRoll: -0.0011}
  contacts: {LFoot: 0.0, RFoot: 0.07}
  imu: {AngleX: 1.3604, AngleY: 0.1369}
- name: LyingRight~5
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {LHipYawPitch: -0.0552, LHipRoll: -0.0334, LHipPitch: 0.4745, LKneePitch: 0.5236, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0688, RHipPitch: 0.4862, RKneePitch: 0.5488, RAnklePitch: -0.0001, RAnkleRoll: -0.0015}
  contacts: {LFoot: 0.0, RFoot: 0.0}
  imu: {AngleX: 1.348, AngleY: 0.1267}
