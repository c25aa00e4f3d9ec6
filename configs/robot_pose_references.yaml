# Reference postures of ALRobotPose, recorded from the simulated NAO at rest: each posture,
# then 16 variants set a little off (joints N(0, 0.05), torso N(0, 0.03) rad, seed 100) and settled.
# Regenerate with: python -m services.robotpose.references
references:
- name: StandInit
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0, HeadPitch: 0.0021, LShoulderPitch: 1.4055, LShoulderRoll: 0.2453, LElbowYaw: -1.3889, LElbowRoll: -0.9951, LWristYaw: -0.0, LHipYawPitch: -0.0245, LHipRoll: -0.0031, LHipPitch: -0.468, LKneePitch: 0.7014, LAnklePitch: -0.3766, LAnkleRoll: 0.0009, RHipRoll: 0.0031, RHipPitch: -0.4679, RKneePitch: 0.7013, RAnklePitch: -0.3765, RAnkleRoll: -0.0008, RShoulderPitch: 1.4055, RShoulderRoll: -0.2453, RElbowYaw: 1.3889, RElbowRoll: 0.9952, RWristYaw: 0.0}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0001, AngleY: 0.1608}
- name: StandInit#1
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0579, HeadPitch: 0.0155, LShoulderPitch: 1.4454, LShoulderRoll: 0.2721, LElbowYaw: -1.4369, LElbowRoll: -0.9414, LWristYaw: 0.035, LHipYawPitch: 0.0231, LHipRoll: 0.0307, LHipPitch: -0.4242, LKneePitch: 0.7975, LAnklePitch: -0.4231, LAnkleRoll: 0.0014, RHipRoll: -0.0404, RHipPitch: -0.4231, RKneePitch: 0.7057, RAnklePitch: -0.3384, RAnkleRoll: 0.0561, RShoulderPitch: 1.3115, RShoulderRoll: -0.2941, RElbowYaw: 1.3179, RElbowRoll: 0.9834, RWristYaw: -0.0344}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0306, AngleY: 0.0357}
- name: StandInit#2
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0857, HeadPitch: -0.0192, LShoulderPitch: 1.4197, LShoulderRoll: 0.2473, LElbowYaw: -1.3879, LElbowRoll: -1.0512, LWristYaw: 0.0167, LHipYawPitch: 0.0032, LHipRoll: 0.0143, LHipPitch: -0.4158, LKneePitch: 0.6856, LAnklePitch: -0.3635, LAnkleRoll: -0.0205, RHipRoll: 0.0115, RHipPitch: -0.5103, RKneePitch: 0.6877, RAnklePitch: -0.2686, RAnkleRoll: -0.0094, RShoulderPitch: 1.4118, RShoulderRoll: -0.1921, RElbowYaw: 1.4514, RElbowRoll: 1.0852, RWristYaw: -0.026}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0035, AngleY: 0.0897}
- name: StandInit#3
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0579, HeadPitch: -0.0459, LShoulderPitch: 1.4612, LShoulderRoll: 0.2826, LElbowYaw: -1.3243, LElbowRoll: -1.0411, LWristYaw: -0.017, LHipYawPitch: -0.0762, LHipRoll: -0.0917, LHipPitch: -0.4705, LKneePitch: 0.7679, LAnklePitch: -0.319, LAnkleRoll: -0.0233, RHipRoll: -0.0025, RHipPitch: -0.436, RKneePitch: 0.78, RAnklePitch: -0.372, RAnkleRoll: -0.0287, RShoulderPitch: 1.4386, RShoulderRoll: -0.2547, RElbowYaw: 1.3612, RElbowRoll: 1.0266, RWristYaw: -0.0107}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0302, AngleY: 0.0786}
- name: StandInit#4
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0362, HeadPitch: -0.0438, LShoulderPitch: 1.3838, LShoulderRoll: 0.1539, LElbowYaw: -1.3316, LElbowRoll: -0.9908, LWristYaw: 0.0231, LHipYawPitch: -0.1193, LHipRoll: 0.002, LHipPitch: -0.4964, LKneePitch: 0.7437, LAnklePitch: -0.4765, LAnkleRoll: 0.0213, RHipRoll: -0.0362, RHipPitch: -0.4723, RKneePitch: 0.6373, RAnklePitch: -0.3881, RAnkleRoll: 0.0474, RShoulderPitch: 1.4679, RShoulderRoll: -0.2367, RElbowYaw: 1.3544, RElbowRoll: 1.0247, RWristYaw: 0.0002}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.049, AngleY: 0.3123}
- name: StandInit#5
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0668, HeadPitch: 0.0096, LShoulderPitch: 1.4185, LShoulderRoll: 0.2948, LElbowYaw: -1.415, LElbowRoll: -1.0206, LWristYaw: 0.0254, LHipYawPitch: -0.0204, LHipRoll: -0.0469, LHipPitch: -0.4769, LKneePitch: 0.7291, LAnklePitch: -0.3019, LAnkleRoll: 0.0609, RHipRoll: 0.0659, RHipPitch: -0.4272, RKneePitch: 0.7449, RAnklePitch: -0.3622, RAnkleRoll: -0.047, RShoulderPitch: 1.3966, RShoulderRoll: -0.291, RElbowYaw: 1.3049, RElbowRoll: 0.9911, RWristYaw: 0.013}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.005, AngleY: 0.0615}
- name: StandInit#6
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0773, HeadPitch: 0.054, LShoulderPitch: 1.3993, LShoulderRoll: 0.2477, LElbowYaw: -1.353, LElbowRoll: -1.023, LWristYaw: 0.1297, LHipYawPitch: 0.0492, LHipRoll: 0.0545, LHipPitch: -0.4406, LKneePitch: 0.6976, LAnklePitch: -0.321, LAnkleRoll: -0.0415, RHipRoll: -0.0018, RHipPitch: -0.4073, RKneePitch: 0.7155, RAnklePitch: -0.3701, RAnkleRoll: 0.0479, RShoulderPitch: 1.4014, RShoulderRoll: -0.2715, RElbowYaw: 1.3629, RElbowRoll: 1.0676, RWristYaw: 0.0016}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0097, AngleY: 0.0278}
- name: StandInit#7
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0523, HeadPitch: 0.0206, LShoulderPitch: 1.4311, LShoulderRoll: 0.3274, LElbowYaw: -1.4235, LElbowRoll: -0.9716, LWristYaw: 0.0648, LHipYawPitch: -0.1546, LHipRoll: 0.082, LHipPitch: -0.5481, LKneePitch: 0.6323, LAnklePitch: -0.3474, LAnkleRoll: -0.0162, RHipRoll: 0.0319, RHipPitch: -0.4584, RKneePitch: 0.6697, RAnklePitch: -0.4378, RAnkleRoll: 0.0133, RShoulderPitch: 1.3073, RShoulderRoll: -0.2537, RElbowYaw: 1.4279, RElbowRoll: 0.9384, RWristYaw: 0.0421}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0054, AngleY: 0.3737}
- name: StandInit#8
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0076, HeadPitch: 0.0307, LShoulderPitch: 1.4363, LShoulderRoll: 0.2338, LElbowYaw: -1.286, LElbowRoll: -0.9196, LWristYaw: 0.0503, LHipYawPitch: 0.0447, LHipRoll: 0.0442, LHipPitch: -0.5575, LKneePitch: 0.8194, LAnklePitch: -0.4812, LAnkleRoll: -0.0031, RHipRoll: 0.0236, RHipPitch: -0.4298, RKneePitch: 0.7166, RAnklePitch: -0.5091, RAnkleRoll: 0.0233, RShoulderPitch: 1.4176, RShoulderRoll: -0.3455, RElbowYaw: 1.4639, RElbowRoll: 0.9881, RWristYaw: -0.0378}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0307, AngleY: 0.1901}
- name: StandInit#9
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0197, HeadPitch: -0.017, LShoulderPitch: 1.3621, LShoulderRoll: 0.1891, LElbowYaw: -1.3485, LElbowRoll: -0.9895, LWristYaw: -0.0378, LHipYawPitch: -0.0475, LHipRoll: -0.0627, LHipPitch: -0.3725, LKneePitch: 0.7005, LAnklePitch: -0.3954, LAnkleRoll: 0.0586, RHipRoll: -0.0381, RHipPitch: -0.4711, RKneePitch: 0.7425, RAnklePitch: -0.345, RAnkleRoll: 0.0078, RShoulderPitch: 1.4139, RShoulderRoll: -0.2674, RElbowYaw: 1.3331, RElbowRoll: 1.0319, RWristYaw: -0.014}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0074, AngleY: 0.1035}
- name: StandInit#10
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.02, HeadPitch: -0.0568, LShoulderPitch: 1.3687, LShoulderRoll: 0.1741, LElbowYaw: -1.4506, LElbowRoll: -0.9809, LWristYaw: -0.0261, LHipYawPitch: -0.0651, LHipRoll: -0.0585, LHipPitch: -0.3886, LKneePitch: 0.6888, LAnklePitch: -0.3425, LAnkleRoll: 0.0113, RHipRoll: 0.0339, RHipPitch: -0.4703, RKneePitch: 0.7746, RAnklePitch: -0.3494, RAnkleRoll: -0.0691, RShoulderPitch: 1.3974, RShoulderRoll: -0.2534, RElbowYaw: 1.3826, RElbowRoll: 0.9301, RWristYaw: -0.0868}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0387, AngleY: 0.0891}
- name: StandInit#11
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0626, HeadPitch: 0.0953, LShoulderPitch: 1.4339, LShoulderRoll: 0.2193, LElbowYaw: -1.2888, LElbowRoll: -1.0744, LWristYaw: -0.0534, LHipYawPitch: -0.0891, LHipRoll: 0.0451, LHipPitch: -0.5256, LKneePitch: 0.7136, LAnklePitch: -0.3885, LAnkleRoll: -0.045, RHipRoll: -0.0418, RHipPitch: -0.4248, RKneePitch: 0.6509, RAnklePitch: -0.427, RAnkleRoll: 0.0574, RShoulderPitch: 1.3778, RShoulderRoll: -0.154, RElbowYaw: 1.4567, RElbowRoll: 0.911, RWristYaw: 0.0061}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0097, AngleY: 0.2649}
- name: StandInit#12
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0293, HeadPitch: -0.0287, LShoulderPitch: 1.3909, LShoulderRoll: 0.2338, LElbowYaw: -1.4362, LElbowRoll: -0.9845, LWristYaw: -0.0284, LHipYawPitch: -0.085, LHipRoll: 0.0606, LHipPitch: -0.472, LKneePitch: 0.6355, LAnklePitch: -0.4598, LAnkleRoll: -0.028, RHipRoll: -0.0491, RHipPitch: -0.4305, RKneePitch: 0.6574, RAnklePitch: -0.4566, RAnkleRoll: 0.0329, RShoulderPitch: 1.373, RShoulderRoll: -0.2415, RElbowYaw: 1.4778, RElbowRoll: 0.9932, RWristYaw: -0.0317}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0493, AngleY: 0.3547}
- name: StandInit#13
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0076, HeadPitch: 0.0143, LShoulderPitch: 1.4245, LShoulderRoll: 0.1572, LElbowYaw: -1.3938, LElbowRoll: -1.0089, LWristYaw: 0.022, LHipYawPitch: 0.0077, LHipRoll: -0.0072, LHipPitch: -0.4575, LKneePitch: 0.6767, LAnklePitch: -0.3078, LAnkleRoll: 0.0078, RHipRoll: 0.0542, RHipPitch: -0.4295, RKneePitch: 0.6652, RAnklePitch: -0.3169, RAnkleRoll: 0.0125, RShoulderPitch: 1.4121, RShoulderRoll: -0.2873, RElbowYaw: 1.3462, RElbowRoll: 1.0437, RWristYaw: -0.0965}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0172, AngleY: 0.0785}
- name: StandInit#14
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0169, HeadPitch: 0.0826, LShoulderPitch: 1.42, LShoulderRoll: 0.1832, LElbowYaw: -1.4231, LElbowRoll: -1.0501, LWristYaw: -0.0618, LHipYawPitch: 0.091, LHipRoll: 0.0132, LHipPitch: -0.4574, LKneePitch: 0.7512, LAnklePitch: -0.3218, LAnkleRoll: -0.0202, RHipRoll: -0.0741, RHipPitch: -0.4196, RKneePitch: 0.709, RAnklePitch: -0.3193, RAnkleRoll: 0.0359, RShoulderPitch: 1.3368, RShoulderRoll: -0.2787, RElbowYaw: 1.4605, RElbowRoll: 0.9604, RWristYaw: 0.0219}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0142, AngleY: -0.037}
- name: StandInit#15
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0457, HeadPitch: -0.0995, LShoulderPitch: 1.4584, LShoulderRoll: 0.2181, LElbowYaw: -1.4215, LElbowRoll: -0.9239, LWristYaw: -0.027, LHipYawPitch: 0.0528, LHipRoll: -0.0197, LHipPitch: -0.4527, LKneePitch: 0.7556, LAnklePitch: -0.318, LAnkleRoll: 0.0038, RHipRoll: 0.0867, RHipPitch: -0.4599, RKneePitch: 0.8104, RAnklePitch: -0.3686, RAnkleRoll: -0.0461, RShoulderPitch: 1.4156, RShoulderRoll: -0.2435, RElbowYaw: 1.4905, RElbowRoll: 0.9107, RWristYaw: -0.0245}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0119, AngleY: -0.0227}
- name: StandInit#16
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0048, HeadPitch: 0.0163, LShoulderPitch: 1.4579, LShoulderRoll: 0.2201, LElbowYaw: -1.4141, LElbowRoll: -0.9985, LWristYaw: 0.0375, LHipYawPitch: -0.0986, LHipRoll: 0.0795, LHipPitch: -0.4755, LKneePitch: 0.6829, LAnklePitch: -0.3778, LAnkleRoll: -0.0813, RHipRoll: 0.0004, RHipPitch: -0.4596, RKneePitch: 0.7169, RAnklePitch: -0.4248, RAnkleRoll: 0.001, RShoulderPitch: 1.4284, RShoulderRoll: -0.3382, RElbowYaw: 1.381, RElbowRoll: 1.0498, RWristYaw: 0.0844}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0087, AngleY: 0.2395}
- name: Stand
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0, HeadPitch: 0.0008, LShoulderPitch: 1.4542, LShoulderRoll: 0.1467, LElbowYaw: -1.1997, LElbowRoll: -0.4972, LWristYaw: -0.0, LHipYawPitch: -0.0092, LHipRoll: -0.0005, LHipPitch: -0.176, LKneePitch: 0.3025, LAnklePitch: -0.1599, LAnkleRoll: 0.0008, RHipRoll: 0.0005, RHipPitch: -0.1759, RKneePitch: 0.3025, RAnklePitch: -0.1598, RAnkleRoll: -0.0008, RShoulderPitch: 1.4542, RShoulderRoll: -0.1467, RElbowYaw: 1.1997, RElbowRoll: 0.4972, RWristYaw: 0.0}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0, AngleY: 0.039}
- name: Stand#1
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0516, HeadPitch: 0.0576, LShoulderPitch: 1.4244, LShoulderRoll: 0.1726, LElbowYaw: -1.2185, LElbowRoll: -0.4992, LWristYaw: -0.0103, LHipYawPitch: -0.09, LHipRoll: 0.0372, LHipPitch: -0.2318, LKneePitch: 0.3504, LAnklePitch: -0.3135, LAnkleRoll: -0.0216, RHipRoll: 0.0449, RHipPitch: -0.2956, RKneePitch: 0.2854, RAnklePitch: -0.1802, RAnkleRoll: 0.0027, RShoulderPitch: 1.4308, RShoulderRoll: -0.1864, RElbowYaw: 1.2076, RElbowRoll: 0.5249, RWristYaw: 0.048}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.031, AngleY: 0.2578}
- name: Stand#2
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.035, HeadPitch: -0.0703, LShoulderPitch: 1.4162, LShoulderRoll: 0.113, LElbowYaw: -1.2019, LElbowRoll: -0.4899, LWristYaw: 0.0981, LHipYawPitch: 0.0119, LHipRoll: 0.0353, LHipPitch: -0.1943, LKneePitch: 0.2479, LAnklePitch: -0.1823, LAnkleRoll: -0.0365, RHipRoll: 0.0652, RHipPitch: -0.1481, RKneePitch: 0.2741, RAnklePitch: -0.2521, RAnkleRoll: -0.0386, RShoulderPitch: 1.423, RShoulderRoll: -0.1836, RElbowYaw: 1.2215, RElbowRoll: 0.586, RWristYaw: 0.1043}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0054, AngleY: 0.1193}
- name: Stand#3
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0178, HeadPitch: -0.0315, LShoulderPitch: 1.5216, LShoulderRoll: 0.1743, LElbowYaw: -1.1926, LElbowRoll: -0.4675, LWristYaw: -0.0205, LHipYawPitch: -0.0166, LHipRoll: 0.0504, LHipPitch: -0.1152, LKneePitch: 0.322, LAnklePitch: -0.2313, LAnkleRoll: 0.1008, RHipRoll: 0.0379, RHipPitch: -0.2256, RKneePitch: 0.3291, RAnklePitch: -0.1274, RAnkleRoll: 0.001, RShoulderPitch: 1.5185, RShoulderRoll: -0.2267, RElbowYaw: 1.2663, RElbowRoll: 0.4843, RWristYaw: -0.019}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0186, AngleY: 0.0352}
- name: Stand#4
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0163, HeadPitch: -0.0136, LShoulderPitch: 1.4911, LShoulderRoll: 0.2931, LElbowYaw: -1.1588, LElbowRoll: -0.5097, LWristYaw: 0.0675, LHipYawPitch: 0.0489, LHipRoll: -0.0687, LHipPitch: -0.1069, LKneePitch: 0.2421, LAnklePitch: -0.1316, LAnkleRoll: 0.0624, RHipRoll: -0.0257, RHipPitch: -0.1999, RKneePitch: 0.3818, RAnklePitch: -0.1769, RAnkleRoll: 0.0047, RShoulderPitch: 1.4798, RShoulderRoll: -0.0944, RElbowYaw: 1.2389, RElbowRoll: 0.4523, RWristYaw: -0.0982}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0182, AngleY: -0.0403}
- name: Stand#5
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0327, HeadPitch: -0.0302, LShoulderPitch: 1.4551, LShoulderRoll: 0.2143, LElbowYaw: -1.2731, LElbowRoll: -0.5069, LWristYaw: -0.078, LHipYawPitch: 0.063, LHipRoll: -0.0088, LHipPitch: -0.196, LKneePitch: 0.2563, LAnklePitch: -0.1114, LAnkleRoll: 0.0041, RHipRoll: 0.0652, RHipPitch: -0.2482, RKneePitch: 0.3139, RAnklePitch: -0.1105, RAnkleRoll: -0.0513, RShoulderPitch: 1.498, RShoulderRoll: -0.0716, RElbowYaw: 1.1318, RElbowRoll: 0.4657, RWristYaw: -0.0629}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0067, AngleY: 0.0023}
- name: Stand#6
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0702, HeadPitch: 0.0009, LShoulderPitch: 1.5877, LShoulderRoll: 0.1163, LElbowYaw: -1.1676, LElbowRoll: -0.4672, LWristYaw: -0.0247, LHipYawPitch: 0.0461, LHipRoll: 0.0015, LHipPitch: -0.1896, LKneePitch: 0.2856, LAnklePitch: -0.099, LAnkleRoll: -0.0057, RHipRoll: -0.035, RHipPitch: -0.1405, RKneePitch: 0.343, RAnklePitch: -0.2069, RAnkleRoll: 0.0321, RShoulderPitch: 1.3963, RShoulderRoll: -0.2359, RElbowYaw: 1.1827, RElbowRoll: 0.5136, RWristYaw: 0.0487}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0074, AngleY: -0.0306}
- name: Stand#7
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0523, HeadPitch: -0.0013, LShoulderPitch: 1.5106, LShoulderRoll: 0.1795, LElbowYaw: -1.2738, LElbowRoll: -0.5371, LWristYaw: 0.0451, LHipYawPitch: -0.131, LHipRoll: 0.0502, LHipPitch: -0.1851, LKneePitch: 0.2534, LAnklePitch: -0.0404, LAnkleRoll: -0.0405, RHipRoll: 0.0182, RHipPitch: -0.1901, RKneePitch: 0.3445, RAnklePitch: -0.1261, RAnkleRoll: -0.0858, RShoulderPitch: 1.5124, RShoulderRoll: -0.0918, RElbowYaw: 1.2473, RElbowRoll: 0.5225, RWristYaw: -0.0758}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0116, AngleY: 0.063}
- name: Stand#8
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.053, HeadPitch: 0.002, LShoulderPitch: 1.4899, LShoulderRoll: 0.0975, LElbowYaw: -1.2526, LElbowRoll: -0.466, LWristYaw: 0.0523, LHipYawPitch: -0.0175, LHipRoll: 0.0241, LHipPitch: -0.1577, LKneePitch: 0.3916, LAnklePitch: -0.1187, LAnkleRoll: -0.0677, RHipRoll: 0.0636, RHipPitch: -0.1032, RKneePitch: 0.3811, RAnklePitch: -0.1606, RAnkleRoll: -0.068, RShoulderPitch: 1.4921, RShoulderRoll: -0.1524, RElbowYaw: 1.1874, RElbowRoll: 0.4626, RWristYaw: 0.0174}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0091, AngleY: -0.1062}
- name: Stand#9
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0987, HeadPitch: -0.0038, LShoulderPitch: 1.5164, LShoulderRoll: 0.1578, LElbowYaw: -1.1784, LElbowRoll: -0.4879, LWristYaw: 0.1124, LHipYawPitch: 0.016, LHipRoll: 0.021, LHipPitch: -0.1746, LKneePitch: 0.2694, LAnklePitch: -0.1041, LAnkleRoll: -0.0241, RHipRoll: 0.0157, RHipPitch: -0.1399, RKneePitch: 0.2578, RAnklePitch: -0.1288, RAnkleRoll: -0.0119, RShoulderPitch: 1.3756, RShoulderRoll: -0.2514, RElbowYaw: 1.2167, RElbowRoll: 0.4968, RWristYaw: 0.042}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0015, AngleY: -0.0024}
- name: Stand#10
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0058, HeadPitch: 0.0258, LShoulderPitch: 1.5476, LShoulderRoll: 0.145, LElbowYaw: -1.2083, LElbowRoll: -0.5198, LWristYaw: -0.0725, LHipYawPitch: -0.0321, LHipRoll: -0.0707, LHipPitch: -0.2439, LKneePitch: 0.1918, LAnklePitch: -0.1408, LAnkleRoll: 0.024, RHipRoll: -0.038, RHipPitch: -0.208, RKneePitch: 0.2467, RAnklePitch: -0.2314, RAnkleRoll: 0.0624, RShoulderPitch: 1.3127, RShoulderRoll: -0.0837, RElbowYaw: 1.2587, RElbowRoll: 0.4744, RWristYaw: 0.0072}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0125, AngleY: 0.2161}
- name: Stand#11
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.1036, HeadPitch: -0.035, LShoulderPitch: 1.5184, LShoulderRoll: 0.0976, LElbowYaw: -1.1378, LElbowRoll: -0.519, LWristYaw: 0.037, LHipYawPitch: -0.0289, LHipRoll: -0.0226, LHipPitch: -0.1715, LKneePitch: 0.2146, LAnklePitch: -0.0981, LAnkleRoll: -0.0915, RHipRoll: -0.0438, RHipPitch: -0.1745, RKneePitch: 0.3555, RAnklePitch: -0.1798, RAnkleRoll: -0.0143, RShoulderPitch: 1.4687, RShoulderRoll: -0.1241, RElbowYaw: 1.2442, RElbowRoll: 0.4731, RWristYaw: 0.0594}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0575, AngleY: 0.0182}
- name: Stand#12
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.1128, HeadPitch: 0.0138, LShoulderPitch: 1.4886, LShoulderRoll: 0.1679, LElbowYaw: -1.1838, LElbowRoll: -0.3991, LWristYaw: 0.0036, LHipYawPitch: -0.0987, LHipRoll: -0.0396, LHipPitch: -0.1743, LKneePitch: 0.2608, LAnklePitch: -0.2179, LAnkleRoll: 0.0462, RHipRoll: 0.0711, RHipPitch: -0.1741, RKneePitch: 0.2284, RAnklePitch: -0.1823, RAnkleRoll: -0.0294, RShoulderPitch: 1.4356, RShoulderRoll: -0.1081, RElbowYaw: 1.1113, RElbowRoll: 0.491, RWristYaw: 0.08}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0144, AngleY: 0.2006}
- name: Stand#13
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0019, HeadPitch: -0.0827, LShoulderPitch: 1.4083, LShoulderRoll: 0.2139, LElbowYaw: -1.2332, LElbowRoll: -0.4927, LWristYaw: -0.0035, LHipYawPitch: -0.0662, LHipRoll: 0.0498, LHipPitch: -0.1434, LKneePitch: 0.3086, LAnklePitch: -0.19, LAnkleRoll: -0.0482, RHipRoll: 0.0383, RHipPitch: -0.2701, RKneePitch: 0.3656, RAnklePitch: -0.123, RAnkleRoll: 0.0018, RShoulderPitch: 1.454, RShoulderRoll: -0.1952, RElbowYaw: 1.1568, RElbowRoll: 0.4904, RWristYaw: 0.0226}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0018, AngleY: 0.0718}
- name: Stand#14
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0803, HeadPitch: 0.0771, LShoulderPitch: 1.4299, LShoulderRoll: 0.1076, LElbowYaw: -1.2094, LElbowRoll: -0.4913, LWristYaw: -0.0785, LHipYawPitch: -0.0743, LHipRoll: -0.0365, LHipPitch: -0.1959, LKneePitch: 0.2061, LAnklePitch: -0.065, LAnkleRoll: 0.0297, RHipRoll: 0.0214, RHipPitch: -0.2673, RKneePitch: 0.3174, RAnklePitch: -0.1092, RAnkleRoll: -0.0101, RShoulderPitch: 1.4704, RShoulderRoll: -0.1172, RElbowYaw: 1.2761, RElbowRoll: 0.5513, RWristYaw: -0.0261}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0096, AngleY: 0.1077}
- name: Stand#15
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0106, HeadPitch: 0.0189, LShoulderPitch: 1.4521, LShoulderRoll: 0.138, LElbowYaw: -1.1858, LElbowRoll: -0.4803, LWristYaw: -0.122, LHipYawPitch: -0.0203, LHipRoll: -0.037, LHipPitch: -0.1313, LKneePitch: 0.2629, LAnklePitch: -0.2621, LAnkleRoll: 0.0507, RHipRoll: 0.0194, RHipPitch: -0.2628, RKneePitch: 0.3058, RAnklePitch: -0.1806, RAnkleRoll: 0.0479, RShoulderPitch: 1.4896, RShoulderRoll: -0.1579, RElbowYaw: 1.1943, RElbowRoll: 0.4922, RWristYaw: -0.0259}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0253, AngleY: 0.1482}
- name: Stand#16
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0567, HeadPitch: -0.0526, LShoulderPitch: 1.4764, LShoulderRoll: 0.1875, LElbowYaw: -1.1721, LElbowRoll: -0.5002, LWristYaw: 0.0284, LHipYawPitch: -0.0288, LHipRoll: -0.0464, LHipPitch: -0.1405, LKneePitch: 0.3188, LAnklePitch: -0.1238, LAnkleRoll: 0.0277, RHipRoll: -0.0282, RHipPitch: -0.19, RKneePitch: 0.3877, RAnklePitch: -0.1583, RAnkleRoll: 0.0259, RShoulderPitch: 1.4678, RShoulderRoll: -0.132, RElbowYaw: 1.2131, RElbowRoll: 0.5277, RWristYaw: -0.0535}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0096, AngleY: -0.0331}
- name: StandZero
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0, HeadPitch: 0.0016, LShoulderPitch: 0.0179, LShoulderRoll: -0.0001, LElbowYaw: 0.0001, LElbowRoll: -0.0349, LWristYaw: 0.0, LHipYawPitch: -0.0374, LHipRoll: -0.0029, LHipPitch: -0.0267, LKneePitch: -0.0312, LAnklePitch: -0.0344, LAnkleRoll: 0.0007, RHipRoll: 0.003, RHipPitch: -0.0267, RKneePitch: -0.0311, RAnklePitch: -0.0344, RAnkleRoll: -0.0006, RShoulderPitch: 0.0179, RShoulderRoll: 0.0001, RElbowYaw: -0.0001, RElbowRoll: 0.0349, RWristYaw: -0.0}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0, AngleY: 0.1194}
- name: StandZero#1
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0354, HeadPitch: -0.0357, LShoulderPitch: 0.0556, LShoulderRoll: -0.041, LElbowYaw: 0.0881, LElbowRoll: -0.0483, LWristYaw: 0.1327, LHipYawPitch: 0.0017, LHipRoll: 0.0533, LHipPitch: -0.0108, LKneePitch: 0.0111, LAnklePitch: -0.0776, LAnkleRoll: -0.0518, RHipRoll: 0.027, RHipPitch: -0.0227, RKneePitch: -0.0296, RAnklePitch: -0.0262, RAnkleRoll: -0.0149, RShoulderPitch: 0.0645, RShoulderRoll: -0.0148, RElbowYaw: 0.0178, RElbowRoll: 0.0622, RWristYaw: -0.0075}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0054, AngleY: 0.0771}
- name: StandZero#2
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.005, HeadPitch: -0.0106, LShoulderPitch: 0.0792, LShoulderRoll: -0.0157, LElbowYaw: -0.0555, LElbowRoll: -0.0348, LWristYaw: -0.0246, LHipYawPitch: 0.0427, LHipRoll: 0.0142, LHipPitch: -0.0122, LKneePitch: -0.0418, LAnklePitch: 0.0228, LAnkleRoll: -0.0087, RHipRoll: -0.0059, RHipPitch: 0.1311, RKneePitch: -0.0903, RAnklePitch: -0.0507, RAnkleRoll: 0.0211, RShoulderPitch: 0.08, RShoulderRoll: -0.0045, RElbowYaw: 0.0164, RElbowRoll: 0.0349, RWristYaw: 0.1043}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0049, AngleY: -0.0018}
- name: StandZero#3
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0011, HeadPitch: 0.069, LShoulderPitch: 0.0868, LShoulderRoll: -0.0073, LElbowYaw: 0.0349, LElbowRoll: -0.0349, LWristYaw: -0.0717, LHipYawPitch: 0.0017, LHipRoll: 0.0252, LHipPitch: -0.0035, LKneePitch: 0.068, LAnklePitch: -0.0647, LAnkleRoll: -0.0487, RHipRoll: 0.0546, RHipPitch: 0.0156, RKneePitch: -0.012, RAnklePitch: -0.0039, RAnkleRoll: -0.0158, RShoulderPitch: 0.0268, RShoulderRoll: -0.0122, RElbowYaw: 0.0631, RElbowRoll: 0.0348, RWristYaw: -0.0632}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0029, AngleY: -0.0011}
- name: StandZero#4
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0434, HeadPitch: 0.0324, LShoulderPitch: -0.0385, LShoulderRoll: -0.0479, LElbowYaw: -0.029, LElbowRoll: -0.0428, LWristYaw: -0.0202, LHipYawPitch: -0.0533, LHipRoll: -0.0556, LHipPitch: -0.1058, LKneePitch: 0.0635, LAnklePitch: -0.0333, LAnkleRoll: 0.0017, RHipRoll: 0.02, RHipPitch: -0.0077, RKneePitch: -0.0371, RAnklePitch: -0.0347, RAnkleRoll: -0.03, RShoulderPitch: 0.101, RShoulderRoll: -0.0145, RElbowYaw: 0.0226, RElbowRoll: 0.0349, RWristYaw: -0.091}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0153, AngleY: 0.1164}
- name: StandZero#5
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0877, HeadPitch: 0.0748, LShoulderPitch: 0.0662, LShoulderRoll: 0.0144, LElbowYaw: -0.0316, LElbowRoll: -0.044, LWristYaw: -0.0077, LHipYawPitch: -0.0514, LHipRoll: 0.0344, LHipPitch: 0.0023, LKneePitch: 0.0216, LAnklePitch: -0.0276, LAnkleRoll: -0.028, RHipRoll: -0.0075, RHipPitch: -0.019, RKneePitch: 0.0086, RAnklePitch: 0.0051, RAnkleRoll: 0.0068, RShoulderPitch: 0.1378, RShoulderRoll: 0.0061, RElbowYaw: 0.0166, RElbowRoll: 0.0349, RWristYaw: 0.0498}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0012, AngleY: 0.0407}
- name: StandZero#6
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0158, HeadPitch: 0.0065, LShoulderPitch: 0.0321, LShoulderRoll: -0.0932, LElbowYaw: 0.0605, LElbowRoll: -0.0353, LWristYaw: -0.0241, LHipYawPitch: 0.002, LHipRoll: -0.0278, LHipPitch: -0.0045, LKneePitch: 0.0714, LAnklePitch: -0.0673, LAnkleRoll: -0.0136, RHipRoll: 0.013, RHipPitch: -0.0211, RKneePitch: -0.0395, RAnklePitch: 0.0613, RAnkleRoll: -0.029, RShoulderPitch: 0.0541, RShoulderRoll: -0.0204, RElbowYaw: 0.0177, RElbowRoll: 0.0349, RWristYaw: -0.0172}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.012, AngleY: -0.0024}
- name: StandZero#7
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0532, HeadPitch: -0.0318, LShoulderPitch: -0.0959, LShoulderRoll: -0.017, LElbowYaw: -0.046, LElbowRoll: -0.0349, LWristYaw: -0.0442, LHipYawPitch: 0.0214, LHipRoll: -0.0131, LHipPitch: -0.0261, LKneePitch: 0.0395, LAnklePitch: -0.0793, LAnkleRoll: 0.0131, RHipRoll: -0.0397, RHipPitch: -0.0636, RKneePitch: 0.0628, RAnklePitch: -0.0649, RAnkleRoll: 0.0382, RShoulderPitch: 0.0452, RShoulderRoll: 0.0714, RElbowYaw: -0.0108, RElbowRoll: 0.0349, RWristYaw: -0.057}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0005, AngleY: 0.051}
- name: StandZero#8
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.072, HeadPitch: -0.0931, LShoulderPitch: 0.0493, LShoulderRoll: 0.0349, LElbowYaw: -0.0703, LElbowRoll: -0.0828, LWristYaw: 0.0477, LHipYawPitch: 0.032, LHipRoll: -0.0798, LHipPitch: -0.0405, LKneePitch: 0.007, LAnklePitch: -0.0643, LAnkleRoll: 0.0764, RHipRoll: 0.0324, RHipPitch: -0.0135, RKneePitch: -0.0857, RAnklePitch: -0.0132, RAnkleRoll: -0.0427, RShoulderPitch: 0.0704, RShoulderRoll: -0.0712, RElbowYaw: -0.0072, RElbowRoll: 0.0349, RWristYaw: 0.029}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.006, AngleY: 0.0872}
- name: StandZero#9
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0259, HeadPitch: 0.0138, LShoulderPitch: 0.0284, LShoulderRoll: 0.0492, LElbowYaw: -0.0771, LElbowRoll: -0.0373, LWristYaw: 0.002, LHipYawPitch: -0.0762, LHipRoll: -0.0007, LHipPitch: -0.1217, LKneePitch: 0.0691, LAnklePitch: -0.0127, LAnkleRoll: -0.007, RHipRoll: 0.0562, RHipPitch: 0.024, RKneePitch: -0.0541, RAnklePitch: -0.036, RAnkleRoll: -0.0613, RShoulderPitch: 0.0301, RShoulderRoll: 0.004, RElbowYaw: 0.0532, RElbowRoll: 0.0348, RWristYaw: 0.0612}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.007, AngleY: 0.1202}
- name: StandZero#10
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0081, HeadPitch: 0.0015, LShoulderPitch: -0.0139, LShoulderRoll: -0.005, LElbowYaw: -0.0285, LElbowRoll: -0.0349, LWristYaw: 0.0203, LHipYawPitch: -0.0135, LHipRoll: -0.0094, LHipPitch: 0.0319, LKneePitch: -0.0166, LAnklePitch: 0.0017, LAnkleRoll: -0.0046, RHipRoll: -0.0222, RHipPitch: -0.0426, RKneePitch: -0.0317, RAnklePitch: 0.0887, RAnkleRoll: 0.0119, RShoulderPitch: 0.09, RShoulderRoll: -0.0452, RElbowYaw: 0.0173, RElbowRoll: 0.0349, RWristYaw: 0.016}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0085, AngleY: -0.0068}
- name: StandZero#11
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0291, HeadPitch: 0.0178, LShoulderPitch: 0.0361, LShoulderRoll: 0.015, LElbowYaw: 0.0021, LElbowRoll: -0.0349, LWristYaw: 0.038, LHipYawPitch: -0.0151, LHipRoll: -0.0216, LHipPitch: 0.0059, LKneePitch: 0.0501, LAnklePitch: -0.1007, LAnkleRoll: 0.0197, RHipRoll: -0.0704, RHipPitch: -0.0056, RKneePitch: -0.0085, RAnklePitch: -0.0334, RAnkleRoll: 0.0732, RShoulderPitch: 0.0596, RShoulderRoll: -0.0022, RElbowYaw: -0.0659, RElbowRoll: 0.0354, RWristYaw: -0.0408}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0004, AngleY: 0.0571}
- name: StandZero#12
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0157, HeadPitch: 0.0736, LShoulderPitch: 0.0572, LShoulderRoll: -0.0108, LElbowYaw: -0.0035, LElbowRoll: -0.0395, LWristYaw: 0.0394, LHipYawPitch: -0.0564, LHipRoll: -0.0163, LHipPitch: -0.0654, LKneePitch: 0.0171, LAnklePitch: 0.1157, LAnkleRoll: 0.0094, RHipRoll: -0.0323, RHipPitch: -0.0233, RKneePitch: -0.0055, RAnklePitch: 0.1004, RAnkleRoll: 0.0408, RShoulderPitch: 0.0314, RShoulderRoll: -0.047, RElbowYaw: 0.0673, RElbowRoll: 0.0348, RWristYaw: -0.0321}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0045, AngleY: -0.0315}
- name: StandZero#13
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0598, HeadPitch: 0.0283, LShoulderPitch: -0.0152, LShoulderRoll: 0.0205, LElbowYaw: 0.0818, LElbowRoll: -0.0356, LWristYaw: -0.0145, LHipYawPitch: -0.0681, LHipRoll: 0.1075, LHipPitch: 0.0143, LKneePitch: -0.0933, LAnklePitch: -0.041, LAnkleRoll: 0.045, RHipRoll: -0.011, RHipPitch: -0.013, RKneePitch: -0.0935, RAnklePitch: -0.0204, RAnkleRoll: -0.008, RShoulderPitch: 0.0608, RShoulderRoll: -0.0106, RElbowYaw: -0.0258, RElbowRoll: 0.0795, RWristYaw: 0.0493}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0268, AngleY: 0.1732}
- name: StandZero#14
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0866, HeadPitch: -0.0059, LShoulderPitch: 0.0168, LShoulderRoll: -0.0073, LElbowYaw: 0.0422, LElbowRoll: -0.0352, LWristYaw: 0.0384, LHipYawPitch: -0.025, LHipRoll: -0.0049, LHipPitch: -0.094, LKneePitch: 0.0255, LAnklePitch: -0.0341, LAnkleRoll: 0.024, RHipRoll: 0.0025, RHipPitch: -0.1124, RKneePitch: -0.0474, RAnklePitch: 0.0574, RAnkleRoll: -0.0151, RShoulderPitch: -0.0043, RShoulderRoll: -0.0248, RElbowYaw: 0.0156, RElbowRoll: 0.0349, RWristYaw: -0.0263}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0073, AngleY: 0.1204}
- name: StandZero#15
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0807, HeadPitch: 0.0229, LShoulderPitch: 0.0338, LShoulderRoll: 0.0367, LElbowYaw: 0.1052, LElbowRoll: -0.043, LWristYaw: 0.0694, LHipYawPitch: -0.0896, LHipRoll: -0.0355, LHipPitch: -0.0071, LKneePitch: 0.0064, LAnklePitch: -0.1108, LAnkleRoll: 0.0526, RHipRoll: 0.1182, RHipPitch: -0.0806, RKneePitch: 0.0107, RAnklePitch: -0.04, RAnkleRoll: -0.0338, RShoulderPitch: 0.0187, RShoulderRoll: -0.0241, RElbowYaw: 0.0251, RElbowRoll: 0.0349, RWristYaw: -0.0493}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0248, AngleY: 0.1753}
- name: StandZero#16
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0262, HeadPitch: -0.0428, LShoulderPitch: 0.0087, LShoulderRoll: -0.0783, LElbowYaw: 0.0846, LElbowRoll: -0.0353, LWristYaw: 0.0093, LHipYawPitch: -0.0226, LHipRoll: -0.008, LHipPitch: -0.0938, LKneePitch: -0.057, LAnklePitch: 0.0108, LAnkleRoll: 0.037, RHipRoll: -0.0155, RHipPitch: -0.0219, RKneePitch: -0.0929, RAnklePitch: -0.0301, RAnkleRoll: -0.0012, RShoulderPitch: 0.0434, RShoulderRoll: -0.0081, RElbowYaw: -0.0716, RElbowRoll: 0.0354, RWristYaw: -0.0389}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0192, AngleY: 0.1591}
- name: Crouch
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0, HeadPitch: -0.0004, LShoulderPitch: 0.9138, LShoulderRoll: 0.0987, LElbowYaw: -1.1986, LElbowRoll: -0.9942, LWristYaw: -0.0, LHipYawPitch: -0.0113, LHipRoll: -0.0, LHipPitch: -0.8555, LKneePitch: 2.116, LAnklePitch: -1.1911, LAnkleRoll: 0.0015, RHipRoll: 0.0005, RHipPitch: -0.8578, RKneePitch: 2.1158, RAnklePitch: -1.1885, RAnkleRoll: -0.001, RShoulderPitch: 0.9138, RShoulderRoll: -0.0987, RElbowYaw: 1.1985, RElbowRoll: 0.9942, RWristYaw: 0.0}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0006, AngleY: -0.0611}
- name: Crouch#1
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0241, HeadPitch: 0.0659, LShoulderPitch: 0.8984, LShoulderRoll: 0.115, LElbowYaw: -1.1253, LElbowRoll: -0.9586, LWristYaw: -0.0092, LHipYawPitch: -0.0028, LHipRoll: 0.1135, LHipPitch: -0.8785, LKneePitch: 2.1174, LAnklePitch: -1.1941, LAnkleRoll: -0.0024, RHipRoll: 0.0309, RHipPitch: -0.8857, RKneePitch: 2.1144, RAnklePitch: -1.1852, RAnkleRoll: 0.0033, RShoulderPitch: 0.9424, RShoulderRoll: -0.0564, RElbowYaw: 1.1594, RElbowRoll: 0.9048, RWristYaw: -0.0025}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0056, AngleY: -0.0416}
- name: Crouch#2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0563, HeadPitch: -0.0425, LShoulderPitch: 0.925, LShoulderRoll: 0.1035, LElbowYaw: -1.1909, LElbowRoll: -0.9221, LWristYaw: -0.0544, LHipYawPitch: -0.0498, LHipRoll: -0.017, LHipPitch: -0.8447, LKneePitch: 2.1128, LAnklePitch: -1.1394, LAnkleRoll: 0.0108, RHipRoll: -0.029, RHipPitch: -0.8005, RKneePitch: 2.1165, RAnklePitch: -1.1882, RAnkleRoll: 0.0179, RShoulderPitch: 0.8622, RShoulderRoll: -0.0775, RElbowYaw: 1.2095, RElbowRoll: 1.0109, RWristYaw: -0.0038}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0091, AngleY: -0.093}
- name: Crouch#3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0452, HeadPitch: 0.0746, LShoulderPitch: 0.9513, LShoulderRoll: 0.0373, LElbowYaw: -1.279, LElbowRoll: -0.9115, LWristYaw: -0.0044, LHipYawPitch: -0.0687, LHipRoll: 0.0327, LHipPitch: -0.8816, LKneePitch: 2.1155, LAnklePitch: -1.1947, LAnkleRoll: -0.007, RHipRoll: 0.0261, RHipPitch: -0.9317, RKneePitch: 2.1152, RAnklePitch: -1.1453, RAnkleRoll: 0.0336, RShoulderPitch: 0.8969, RShoulderRoll: -0.1012, RElbowYaw: 1.1599, RElbowRoll: 0.9094, RWristYaw: -0.0272}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0213, AngleY: 0.01}
- name: Crouch#4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0564, HeadPitch: -0.0302, LShoulderPitch: 0.9365, LShoulderRoll: 0.0892, LElbowYaw: -1.1785, LElbowRoll: -1.0319, LWristYaw: -0.0074, LHipYawPitch: -0.0076, LHipRoll: 0.0149, LHipPitch: -0.7829, LKneePitch: 2.0792, LAnklePitch: -1.1898, LAnkleRoll: -0.0294, RHipRoll: -0.0365, RHipPitch: -0.8305, RKneePitch: 2.1174, RAnklePitch: -1.184, RAnkleRoll: 0.0625, RShoulderPitch: 0.8605, RShoulderRoll: -0.0956, RElbowYaw: 1.1789, RElbowRoll: 0.9375, RWristYaw: 0.0175}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0149, AngleY: -0.0996}
- name: Crouch#5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0392, HeadPitch: 0.0113, LShoulderPitch: 0.926, LShoulderRoll: 0.1872, LElbowYaw: -1.1766, LElbowRoll: -1.0242, LWristYaw: -0.0812, LHipYawPitch: -0.0186, LHipRoll: 0.0379, LHipPitch: -0.8261, LKneePitch: 2.1137, LAnklePitch: -1.1904, LAnkleRoll: 0.005, RHipRoll: 0.0211, RHipPitch: -0.8617, RKneePitch: 2.1154, RAnklePitch: -1.1551, RAnkleRoll: -0.1026, RShoulderPitch: 0.7811, RShoulderRoll: -0.0465, RElbowYaw: 1.1769, RElbowRoll: 1.0506, RWristYaw: 0.074}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0349, AngleY: -0.0846}
- name: Crouch#6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.053, HeadPitch: 0.0543, LShoulderPitch: 0.9317, LShoulderRoll: 0.1384, LElbowYaw: -1.2142, LElbowRoll: -0.973, LWristYaw: -0.0208, LHipYawPitch: 0.0282, LHipRoll: -0.0553, LHipPitch: -0.8642, LKneePitch: 2.1172, LAnklePitch: -1.1933, LAnkleRoll: 0.0637, RHipRoll: -0.0193, RHipPitch: -0.8677, RKneePitch: 2.1142, RAnklePitch: -1.1877, RAnkleRoll: 0.0275, RShoulderPitch: 0.9316, RShoulderRoll: -0.0871, RElbowYaw: 1.2209, RElbowRoll: 1.059, RWristYaw: -0.0138}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0062, AngleY: -0.0791}
- name: Crouch#7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0555, HeadPitch: -0.0196, LShoulderPitch: 0.8679, LShoulderRoll: 0.1542, LElbowYaw: -1.2013, LElbowRoll: -0.9442, LWristYaw: 0.0292, LHipYawPitch: -0.0649, LHipRoll: 0.0143, LHipPitch: -0.8655, LKneePitch: 2.0886, LAnklePitch: -1.1604, LAnkleRoll: -0.0319, RHipRoll: -0.007, RHipPitch: -0.8319, RKneePitch: 2.0948, RAnklePitch: -1.1945, RAnkleRoll: -0.0075, RShoulderPitch: 0.858, RShoulderRoll: -0.0931, RElbowYaw: 1.2231, RElbowRoll: 0.9659, RWristYaw: -0.0627}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0118, AngleY: -0.0196}
- name: Crouch#8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0383, HeadPitch: -0.0046, LShoulderPitch: 0.8729, LShoulderRoll: 0.0566, LElbowYaw: -1.1663, LElbowRoll: -1.0857, LWristYaw: 0.0659, LHipYawPitch: -0.0037, LHipRoll: 0.0443, LHipPitch: -0.8811, LKneePitch: 2.1054, LAnklePitch: -1.1917, LAnkleRoll: -0.0243, RHipRoll: -0.0073, RHipPitch: -0.8549, RKneePitch: 2.0795, RAnklePitch: -1.1903, RAnkleRoll: 0.0327, RShoulderPitch: 0.8447, RShoulderRoll: -0.1591, RElbowYaw: 1.276, RElbowRoll: 1.0241, RWristYaw: 0.0449}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0214, AngleY: -0.0303}
- name: Crouch#9
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0103, HeadPitch: 0.0122, LShoulderPitch: 0.9739, LShoulderRoll: 0.1797, LElbowYaw: -1.2189, LElbowRoll: -0.9653, LWristYaw: -0.034, LHipYawPitch: -0.0267, LHipRoll: 0.0025, LHipPitch: -0.9031, LKneePitch: 2.0997, LAnklePitch: -1.0688, LAnkleRoll: -0.0253, RHipRoll: -0.0304, RHipPitch: -0.8431, RKneePitch: 2.0868, RAnklePitch: -1.1142, RAnkleRoll: 0.0267, RShoulderPitch: 0.8461, RShoulderRoll: -0.098, RElbowYaw: 1.2364, RElbowRoll: 0.9268, RWristYaw: 0.0699}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0008, AngleY: -0.1102}
- name: Crouch#10
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0748, HeadPitch: -0.0163, LShoulderPitch: 0.9718, LShoulderRoll: 0.1, LElbowYaw: -1.2273, LElbowRoll: -1.0461, LWristYaw: -0.0352, LHipYawPitch: 0.039, LHipRoll: -0.0323, LHipPitch: -0.9088, LKneePitch: 2.1186, LAnklePitch: -1.1918, LAnkleRoll: 0.0674, RHipRoll: 0.0055, RHipPitch: -0.9127, RKneePitch: 2.0895, RAnklePitch: -1.1596, RAnkleRoll: 0.0295, RShoulderPitch: 0.9079, RShoulderRoll: -0.0616, RElbowYaw: 1.2007, RElbowRoll: 0.9096, RWristYaw: 0.0271}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0321, AngleY: -0.0446}
- name: Crouch#11
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0242, HeadPitch: 0.0855, LShoulderPitch: 0.9212, LShoulderRoll: 0.0419, LElbowYaw: -1.2076, LElbowRoll: -0.9016, LWristYaw: -0.0189, LHipYawPitch: -0.0501, LHipRoll: 0.0174, LHipPitch: -0.8002, LKneePitch: 2.12, LAnklePitch: -1.1811, LAnkleRoll: 0.0025, RHipRoll: 0.0221, RHipPitch: -0.8953, RKneePitch: 2.1131, RAnklePitch: -1.0735, RAnkleRoll: -0.0042, RShoulderPitch: 0.9263, RShoulderRoll: -0.09, RElbowYaw: 1.1483, RElbowRoll: 1.044, RWristYaw: -0.0301}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0177, AngleY: -0.106}
- name: Crouch#12
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0839, HeadPitch: -0.0197, LShoulderPitch: 0.9601, LShoulderRoll: 0.0919, LElbowYaw: -1.1193, LElbowRoll: -0.894, LWristYaw: 0.0044, LHipYawPitch: -0.0082, LHipRoll: -0.0196, LHipPitch: -0.8457, LKneePitch: 2.1174, LAnklePitch: -1.1712, LAnkleRoll: 0.0299, RHipRoll: 0.017, RHipPitch: -0.8665, RKneePitch: 2.1134, RAnklePitch: -1.1455, RAnkleRoll: -0.0127, RShoulderPitch: 0.9103, RShoulderRoll: -0.1024, RElbowYaw: 1.1919, RElbowRoll: 0.9651, RWristYaw: -0.0011}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0071, AngleY: -0.0951}
- name: Crouch#13
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0384, HeadPitch: 0.0391, LShoulderPitch: 0.8402, LShoulderRoll: 0.1169, LElbowYaw: -1.2415, LElbowRoll: -1.0487, LWristYaw: -0.083, LHipYawPitch: 0.0335, LHipRoll: -0.043, LHipPitch: -0.841, LKneePitch: 2.1152, LAnklePitch: -1.1571, LAnkleRoll: 0.0035, RHipRoll: 0.0192, RHipPitch: -0.784, RKneePitch: 2.0867, RAnklePitch: -1.1856, RAnkleRoll: 0.0331, RShoulderPitch: 0.9492, RShoulderRoll: -0.1652, RElbowYaw: 1.1238, RElbowRoll: 0.9529, RWristYaw: -0.0407}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0148, AngleY: -0.1409}
- name: Crouch#14
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0841, HeadPitch: 0.0163, LShoulderPitch: 0.9322, LShoulderRoll: 0.1245, LElbowYaw: -1.2198, LElbowRoll: -1.046, LWristYaw: -0.0634, LHipYawPitch: -0.0078, LHipRoll: -0.0643, LHipPitch: -0.9409, LKneePitch: 2.1137, LAnklePitch: -1.189, LAnkleRoll: 0.0603, RHipRoll: 0.0427, RHipPitch: -0.936, RKneePitch: 2.1038, RAnklePitch: -1.1874, RAnkleRoll: -0.0051, RShoulderPitch: 0.8372, RShoulderRoll: -0.0622, RElbowYaw: 1.1819, RElbowRoll: 0.9798, RWristYaw: -0.0324}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.013, AngleY: 0.0243}
- name: Crouch#15
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0821, HeadPitch: 0.0147, LShoulderPitch: 0.943, LShoulderRoll: 0.1059, LElbowYaw: -1.326, LElbowRoll: -0.9714, LWristYaw: -0.027, LHipYawPitch: -0.0664, LHipRoll: 0.0347, LHipPitch: -0.7966, LKneePitch: 2.0953, LAnklePitch: -1.1925, LAnkleRoll: -0.0428, RHipRoll: -0.0199, RHipPitch: -0.8206, RKneePitch: 2.1136, RAnklePitch: -1.1885, RAnkleRoll: 0.0066, RShoulderPitch: 0.9252, RShoulderRoll: -0.0394, RElbowYaw: 1.1374, RElbowRoll: 0.9947, RWristYaw: 0.0854}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0123, AngleY: -0.0581}
- name: Crouch#16
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0185, HeadPitch: 0.0278, LShoulderPitch: 0.8781, LShoulderRoll: 0.042, LElbowYaw: -1.2723, LElbowRoll: -1.0367, LWristYaw: 0.0232, LHipYawPitch: 0.0604, LHipRoll: -0.0138, LHipPitch: -0.8431, LKneePitch: 2.1168, LAnklePitch: -1.192, LAnkleRoll: 0.0091, RHipRoll: -0.0049, RHipPitch: -0.8474, RKneePitch: 2.1164, RAnklePitch: -1.188, RAnkleRoll: 0.0331, RShoulderPitch: 0.9359, RShoulderRoll: -0.109, RElbowYaw: 1.2535, RElbowRoll: 1.0546, RWristYaw: 0.0176}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0056, AngleY: -0.1243}
- name: CrouchRest
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0, HeadPitch: -0.001, LShoulderPitch: 1.5793, LShoulderRoll: -0.0094, LElbowYaw: -1.2, LElbowRoll: -0.0987, LWristYaw: -0.0, LHipYawPitch: 0.0086, LHipRoll: -0.001, LHipPitch: -0.841, LKneePitch: 2.1178, LAnklePitch: -1.1908, LAnkleRoll: 0.0017, RHipRoll: 0.0015, RHipPitch: -0.8438, RKneePitch: 2.1176, RAnklePitch: -1.1878, RAnkleRoll: -0.0011, RShoulderPitch: 1.5793, RShoulderRoll: 0.0112, RElbowYaw: 1.2, RElbowRoll: 0.0986, RWristYaw: 0.0}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0006, AngleY: -0.0927}
- name: CrouchRest#1
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0206, HeadPitch: 0.0311, LShoulderPitch: 1.5483, LShoulderRoll: 0.0108, LElbowYaw: -1.1903, LElbowRoll: -0.1226, LWristYaw: -0.0363, LHipYawPitch: -0.0588, LHipRoll: -0.0496, LHipPitch: -0.8753, LKneePitch: 2.117, LAnklePitch: -1.1898, LAnkleRoll: 0.0496, RHipRoll: -0.0142, RHipPitch: -0.8745, RKneePitch: 2.1173, RAnklePitch: -1.1898, RAnkleRoll: 0.0101, RShoulderPitch: 1.4926, RShoulderRoll: 0.0084, RElbowYaw: 1.265, RElbowRoll: 0.0792, RWristYaw: 0.077}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0003, AngleY: -0.0111}
- name: CrouchRest#2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0174, HeadPitch: 0.0593, LShoulderPitch: 1.5411, LShoulderRoll: -0.0038, LElbowYaw: -1.2033, LElbowRoll: -0.0348, LWristYaw: 0.0218, LHipYawPitch: 0.0253, LHipRoll: -0.0908, LHipPitch: -0.8646, LKneePitch: 2.1178, LAnklePitch: -1.1907, LAnkleRoll: 0.0934, RHipRoll: 0.0438, RHipPitch: -0.8667, RKneePitch: 2.1174, RAnklePitch: -1.1883, RAnkleRoll: -0.0386, RShoulderPitch: 1.5318, RShoulderRoll: -0.0135, RElbowYaw: 1.1981, RElbowRoll: 0.0347, RWristYaw: 0.0288}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0044, AngleY: -0.0807}
- name: CrouchRest#3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0981, HeadPitch: -0.0569, LShoulderPitch: 1.5851, LShoulderRoll: -0.0105, LElbowYaw: -1.2603, LElbowRoll: -0.0348, LWristYaw: -0.0181, LHipYawPitch: 0.0103, LHipRoll: -0.0215, LHipPitch: -0.8448, LKneePitch: 2.1183, LAnklePitch: -1.1912, LAnkleRoll: 0.029, RHipRoll: -0.0033, RHipPitch: -0.8835, RKneePitch: 2.1174, RAnklePitch: -1.1523, RAnkleRoll: 0.0107, RShoulderPitch: 1.6105, RShoulderRoll: -0.0121, RElbowYaw: 1.1887, RElbowRoll: 0.1754, RWristYaw: -0.0652}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0069, AngleY: -0.09}
- name: CrouchRest#4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0146, HeadPitch: 0.162, LShoulderPitch: 1.5325, LShoulderRoll: -0.0473, LElbowYaw: -1.1711, LElbowRoll: -0.0347, LWristYaw: -0.0233, LHipYawPitch: -0.0122, LHipRoll: 0.0086, LHipPitch: -0.8392, LKneePitch: 2.1174, LAnklePitch: -1.192, LAnkleRoll: -0.0066, RHipRoll: 0.0519, RHipPitch: -0.845, RKneePitch: 2.1176, RAnklePitch: -1.1868, RAnkleRoll: -0.0512, RShoulderPitch: 1.5554, RShoulderRoll: 0.0284, RElbowYaw: 1.181, RElbowRoll: 0.1236, RWristYaw: -0.0305}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0002, AngleY: -0.0778}
- name: CrouchRest#5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0213, HeadPitch: 0.0553, LShoulderPitch: 1.5568, LShoulderRoll: -0.0195, LElbowYaw: -1.1453, LElbowRoll: -0.0447, LWristYaw: 0.0395, LHipYawPitch: -0.0606, LHipRoll: -0.0674, LHipPitch: -0.8429, LKneePitch: 2.1174, LAnklePitch: -1.1925, LAnkleRoll: 0.0756, RHipRoll: -0.026, RHipPitch: -0.8526, RKneePitch: 2.1172, RAnklePitch: -1.1835, RAnkleRoll: 0.0282, RShoulderPitch: 1.4905, RShoulderRoll: 0.0298, RElbowYaw: 1.2766, RElbowRoll: 0.0347, RWristYaw: 0.0143}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0046, AngleY: -0.0391}
- name: CrouchRest#6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0998, HeadPitch: -0.0535, LShoulderPitch: 1.5196, LShoulderRoll: 0.0214, LElbowYaw: -1.1868, LElbowRoll: -0.1168, LWristYaw: -0.0031, LHipYawPitch: -0.0922, LHipRoll: -0.1019, LHipPitch: -0.9386, LKneePitch: 2.1182, LAnklePitch: -1.1922, LAnkleRoll: 0.1094, RHipRoll: 0.0487, RHipPitch: -0.9362, RKneePitch: 2.115, RAnklePitch: -1.1893, RAnkleRoll: -0.0359, RShoulderPitch: 1.4768, RShoulderRoll: 0.0349, RElbowYaw: 1.0978, RElbowRoll: 0.0616, RWristYaw: -0.0647}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0093, AngleY: 0.0771}
- name: CrouchRest#7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0756, HeadPitch: -0.043, LShoulderPitch: 1.5764, LShoulderRoll: -0.0635, LElbowYaw: -1.1595, LElbowRoll: -0.1559, LWristYaw: 0.0353, LHipYawPitch: -0.0052, LHipRoll: 0.0577, LHipPitch: -0.8455, LKneePitch: 2.1175, LAnklePitch: -1.1837, LAnkleRoll: -0.0551, RHipRoll: -0.0106, RHipPitch: -0.8409, RKneePitch: 2.118, RAnklePitch: -1.1884, RAnkleRoll: 0.0069, RShoulderPitch: 1.5567, RShoulderRoll: -0.0497, RElbowYaw: 1.1131, RElbowRoll: 0.0433, RWristYaw: 0.1117}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0, AngleY: -0.0854}
- name: CrouchRest#8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0296, HeadPitch: -0.0488, LShoulderPitch: 1.5022, LShoulderRoll: -0.0213, LElbowYaw: -1.1715, LElbowRoll: -0.1031, LWristYaw: -0.0202, LHipYawPitch: -0.0752, LHipRoll: -0.0674, LHipPitch: -0.8856, LKneePitch: 2.1166, LAnklePitch: -1.1912, LAnkleRoll: 0.0685, RHipRoll: 0.0032, RHipPitch: -0.8876, RKneePitch: 2.1173, RAnklePitch: -1.1894, RAnkleRoll: -0.0042, RShoulderPitch: 1.5353, RShoulderRoll: 0.0191, RElbowYaw: 1.1817, RElbowRoll: 0.1068, RWristYaw: 0.0166}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0017, AngleY: 0.0131}
- name: CrouchRest#9
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0705, HeadPitch: 0.0874, LShoulderPitch: 1.4854, LShoulderRoll: 0.0398, LElbowYaw: -1.1425, LElbowRoll: -0.2024, LWristYaw: 0.0121, LHipYawPitch: -0.1122, LHipRoll: -0.0246, LHipPitch: -0.8983, LKneePitch: 2.1183, LAnklePitch: -1.1921, LAnkleRoll: 0.0286, RHipRoll: -0.0456, RHipPitch: -0.8966, RKneePitch: 2.115, RAnklePitch: -1.1892, RAnkleRoll: 0.0504, RShoulderPitch: 1.5377, RShoulderRoll: 0.007, RElbowYaw: 1.1477, RElbowRoll: 0.1064, RWristYaw: 0.0357}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0033, AngleY: 0.0511}
- name: CrouchRest#10
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0641, HeadPitch: 0.0146, LShoulderPitch: 1.531, LShoulderRoll: -0.0279, LElbowYaw: -1.2375, LElbowRoll: -0.0459, LWristYaw: 0.0954, LHipYawPitch: 0.0039, LHipRoll: 0.0252, LHipPitch: -0.8566, LKneePitch: 2.1178, LAnklePitch: -1.1909, LAnkleRoll: -0.0244, RHipRoll: -0.0297, RHipPitch: -0.8585, RKneePitch: 2.1173, RAnklePitch: -1.1883, RAnkleRoll: 0.0305, RShoulderPitch: 1.5466, RShoulderRoll: -0.019, RElbowYaw: 1.1282, RElbowRoll: 0.1103, RWristYaw: 0.0672}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0008, AngleY: -0.0737}
- name: CrouchRest#11
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0597, HeadPitch: 0.0027, LShoulderPitch: 1.5431, LShoulderRoll: -0.0174, LElbowYaw: -1.2211, LElbowRoll: -0.0751, LWristYaw: -0.0468, LHipYawPitch: 0.0699, LHipRoll: 0.017, LHipPitch: -0.9189, LKneePitch: 2.1178, LAnklePitch: -1.1921, LAnkleRoll: -0.0152, RHipRoll: -0.0258, RHipPitch: -0.9242, RKneePitch: 2.1171, RAnklePitch: -1.1869, RAnkleRoll: 0.0302, RShoulderPitch: 1.5627, RShoulderRoll: 0.0171, RElbowYaw: 1.2928, RElbowRoll: 0.137, RWristYaw: -0.0884}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0018, AngleY: -0.0563}
- name: CrouchRest#12
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0702, HeadPitch: 0.0321, LShoulderPitch: 1.4896, LShoulderRoll: 0.0093, LElbowYaw: -1.2531, LElbowRoll: -0.0796, LWristYaw: 0.0698, LHipYawPitch: -0.0617, LHipRoll: -0.0594, LHipPitch: -0.876, LKneePitch: 2.1167, LAnklePitch: -1.1923, LAnkleRoll: 0.0616, RHipRoll: 0.0458, RHipPitch: -0.8815, RKneePitch: 2.1174, RAnklePitch: -1.1881, RAnkleRoll: -0.0466, RShoulderPitch: 1.5285, RShoulderRoll: -0.0041, RElbowYaw: 1.2419, RElbowRoll: 0.1337, RWristYaw: -0.0189}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0008, AngleY: -0.0046}
- name: CrouchRest#13
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0237, HeadPitch: 0.0056, LShoulderPitch: 1.5045, LShoulderRoll: -0.0005, LElbowYaw: -1.2078, LElbowRoll: -0.0865, LWristYaw: -0.0256, LHipYawPitch: -0.0055, LHipRoll: -0.0465, LHipPitch: -0.8878, LKneePitch: 2.1174, LAnklePitch: -1.1924, LAnkleRoll: 0.0528, RHipRoll: 0.0703, RHipPitch: -0.9221, RKneePitch: 2.1173, RAnklePitch: -1.1591, RAnkleRoll: -0.0654, RShoulderPitch: 1.5389, RShoulderRoll: 0.0015, RElbowYaw: 1.2939, RElbowRoll: 0.0449, RWristYaw: -0.0944}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0044, AngleY: -0.0331}
- name: CrouchRest#14
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0527, HeadPitch: -0.0448, LShoulderPitch: 1.5525, LShoulderRoll: -0.0243, LElbowYaw: -1.2125, LElbowRoll: -0.1195, LWristYaw: 0.0337, LHipYawPitch: -0.0813, LHipRoll: 0.022, LHipPitch: -0.9265, LKneePitch: 2.1165, LAnklePitch: -1.1929, LAnkleRoll: -0.0218, RHipRoll: -0.0291, RHipPitch: -0.9317, RKneePitch: 2.1168, RAnklePitch: -1.1884, RAnkleRoll: 0.0303, RShoulderPitch: 1.481, RShoulderRoll: 0.0069, RElbowYaw: 1.1512, RElbowRoll: 0.1617, RWristYaw: -0.0545}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0004, AngleY: 0.0608}
- name: CrouchRest#15
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0932, HeadPitch: -0.0694, LShoulderPitch: 1.6066, LShoulderRoll: -0.0199, LElbowYaw: -1.2475, LElbowRoll: -0.1328, LWristYaw: 0.0838, LHipYawPitch: 0.0139, LHipRoll: -0.0746, LHipPitch: -0.8454, LKneePitch: 2.1182, LAnklePitch: -1.1908, LAnkleRoll: 0.0757, RHipRoll: -0.0672, RHipPitch: -0.8474, RKneePitch: 2.1173, RAnklePitch: -1.1879, RAnkleRoll: 0.0682, RShoulderPitch: 1.5625, RShoulderRoll: 0.0352, RElbowYaw: 1.2501, RElbowRoll: 0.0988, RWristYaw: -0.0127}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0019, AngleY: -0.0924}
- name: CrouchRest#16
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.029, HeadPitch: -0.087, LShoulderPitch: 1.5501, LShoulderRoll: -0.0325, LElbowYaw: -1.1699, LElbowRoll: -0.1159, LWristYaw: -0.0056, LHipYawPitch: -0.0633, LHipRoll: -0.0262, LHipPitch: -0.8437, LKneePitch: 2.1176, LAnklePitch: -1.1923, LAnkleRoll: 0.0316, RHipRoll: 0.0304, RHipPitch: -0.8486, RKneePitch: 2.1171, RAnklePitch: -1.1873, RAnkleRoll: -0.0304, RShoulderPitch: 1.496, RShoulderRoll: 0.0229, RElbowYaw: 1.2889, RElbowRoll: 0.0347, RWristYaw: 0.0085}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0016, AngleY: -0.037}
- name: Frog
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.0, HeadPitch: 0.0025, LShoulderPitch: 0.8967, LShoulderRoll: 0.7901, LElbowYaw: -1.4863, LElbowRoll: -0.4629, LWristYaw: -0.0, LHipYawPitch: -0.3375, LHipRoll: -0.38, LHipPitch: -1.1939, LKneePitch: 2.1151, LAnklePitch: -0.8615, LAnkleRoll: 0.3523, RHipRoll: 0.38, RHipPitch: -1.1934, RKneePitch: 2.1151, RAnklePitch: -0.8617, RAnkleRoll: -0.3521, RShoulderPitch: 0.8968, RShoulderRoll: -0.79, RElbowYaw: 1.4862, RElbowRoll: 0.463, RWristYaw: 0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0002, AngleY: 0.2117}
- name: Frog#1
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0221, HeadPitch: -0.0094, LShoulderPitch: 0.9151, LShoulderRoll: 0.7801, LElbowYaw: -1.5036, LElbowRoll: -0.4398, LWristYaw: -0.0322, LHipYawPitch: -0.3902, LHipRoll: -0.3802, LHipPitch: -1.2111, LKneePitch: 2.1162, LAnklePitch: -0.8459, LAnkleRoll: 0.3047, RHipRoll: 0.3799, RHipPitch: -1.1725, RKneePitch: 2.113, RAnklePitch: -0.846, RAnkleRoll: -0.3367, RShoulderPitch: 0.9165, RShoulderRoll: -0.7634, RElbowYaw: 1.5111, RElbowRoll: 0.452, RWristYaw: -0.0392}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: -0.0167, AngleY: 0.223}
- name: Frog#2
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.0769, HeadPitch: 0.0441, LShoulderPitch: 0.9472, LShoulderRoll: 0.7448, LElbowYaw: -1.4794, LElbowRoll: -0.561, LWristYaw: -0.0753, LHipYawPitch: -0.1413, LHipRoll: -0.3802, LHipPitch: -1.1851, LKneePitch: 2.1111, LAnklePitch: -0.8053, LAnkleRoll: 0.3761, RHipRoll: 0.3795, RHipPitch: -1.1931, RKneePitch: 2.1169, RAnklePitch: -0.838, RAnkleRoll: -0.2838, RShoulderPitch: 0.8858, RShoulderRoll: -0.7822, RElbowYaw: 1.48, RElbowRoll: 0.5537, RWristYaw: -0.0603}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0034, AngleY: 0.0174}
- name: Frog#3
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0518, HeadPitch: -0.0117, LShoulderPitch: 0.9651, LShoulderRoll: 0.8261, LElbowYaw: -1.4227, LElbowRoll: -0.5217, LWristYaw: -0.0, LHipYawPitch: -0.3484, LHipRoll: -0.3806, LHipPitch: -1.1182, LKneePitch: 2.1147, LAnklePitch: -0.9043, LAnkleRoll: 0.3557, RHipRoll: 0.3802, RHipPitch: -1.1789, RKneePitch: 2.1166, RAnklePitch: -0.8783, RAnkleRoll: -0.3756, RShoulderPitch: 0.9366, RShoulderRoll: -0.7754, RElbowYaw: 1.4373, RElbowRoll: 0.469, RWristYaw: 0.014}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: 0.013, AngleY: 0.1915}
- name: Frog#4
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.034, HeadPitch: -0.1006, LShoulderPitch: 0.8681, LShoulderRoll: 0.7857, LElbowYaw: -1.4304, LElbowRoll: -0.5207, LWristYaw: -0.0611, LHipYawPitch: -0.303, LHipRoll: -0.38, LHipPitch: -1.076, LKneePitch: 2.1072, LAnklePitch: -0.823, LAnkleRoll: 0.3343, RHipRoll: 0.3802, RHipPitch: -1.2025, RKneePitch: 2.1156, RAnklePitch: -0.7489, RAnkleRoll: -0.3273, RShoulderPitch: 0.8835, RShoulderRoll: -0.7894, RElbowYaw: 1.5387, RElbowRoll: 0.5159, RWristYaw: -0.0293}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0521, AngleY: 0.0513}
- name: Frog#5
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.1094, HeadPitch: 0.0564, LShoulderPitch: 0.9058, LShoulderRoll: 0.7261, LElbowYaw: -1.4058, LElbowRoll: -0.4678, LWristYaw: 0.0229, LHipYawPitch: -0.2575, LHipRoll: -0.3806, LHipPitch: -1.2827, LKneePitch: 2.1159, LAnklePitch: -0.8912, LAnkleRoll: 0.3793, RHipRoll: 0.3807, RHipPitch: -1.2288, RKneePitch: 2.1001, RAnklePitch: -0.926, RAnkleRoll: -0.3311, RShoulderPitch: 0.8863, RShoulderRoll: -0.7948, RElbowYaw: 1.5184, RElbowRoll: 0.4854, RWristYaw: -0.0265}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0263, AngleY: 0.2613}
- name: Frog#6
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.0386, HeadPitch: -0.0576, LShoulderPitch: 0.8096, LShoulderRoll: 0.8499, LElbowYaw: -1.5419, LElbowRoll: -0.5603, LWristYaw: 0.0287, LHipYawPitch: -0.3272, LHipRoll: -0.3804, LHipPitch: -1.2099, LKneePitch: 2.1166, LAnklePitch: -0.8753, LAnkleRoll: 0.3609, RHipRoll: 0.3799, RHipPitch: -1.2122, RKneePitch: 2.1138, RAnklePitch: -0.8911, RAnkleRoll: -0.2777, RShoulderPitch: 0.9146, RShoulderRoll: -0.7612, RElbowYaw: 1.4344, RElbowRoll: 0.4695, RWristYaw: -0.0155}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0072, AngleY: 0.2297}
- name: Frog#7
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0215, HeadPitch: 0.0041, LShoulderPitch: 0.8973, LShoulderRoll: 0.8608, LElbowYaw: -1.449, LElbowRoll: -0.3949, LWristYaw: 0.0294, LHipYawPitch: -0.3485, LHipRoll: -0.3798, LHipPitch: -1.1807, LKneePitch: 2.1154, LAnklePitch: -0.8356, LAnkleRoll: 0.2999, RHipRoll: 0.3806, RHipPitch: -1.0971, RKneePitch: 2.1162, RAnklePitch: -0.8978, RAnkleRoll: -0.3924, RShoulderPitch: 0.9714, RShoulderRoll: -0.8393, RElbowYaw: 1.5167, RElbowRoll: 0.5848, RWristYaw: 0.0077}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0123, AngleY: 0.1547}
- name: Frog#8
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.023, HeadPitch: -0.0396, LShoulderPitch: 0.9016, LShoulderRoll: 0.9668, LElbowYaw: -1.4637, LElbowRoll: -0.4427, LWristYaw: 0.0093, LHipYawPitch: -0.3224, LHipRoll: -0.3802, LHipPitch: -1.1549, LKneePitch: 2.1182, LAnklePitch: -0.9561, LAnkleRoll: 0.3483, RHipRoll: 0.3804, RHipPitch: -1.2347, RKneePitch: 2.1005, RAnklePitch: -0.801, RAnkleRoll: -0.3509, RShoulderPitch: 0.9103, RShoulderRoll: -0.7854, RElbowYaw: 1.4504, RElbowRoll: 0.523, RWristYaw: -0.0555}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: -0.0139, AngleY: 0.2026}
- name: Frog#9
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0174, HeadPitch: 0.0139, LShoulderPitch: 0.8995, LShoulderRoll: 0.8031, LElbowYaw: -1.5198, LElbowRoll: -0.4446, LWristYaw: 0.0372, LHipYawPitch: -0.2993, LHipRoll: -0.3798, LHipPitch: -1.1938, LKneePitch: 2.1139, LAnklePitch: -0.8996, LAnkleRoll: 0.3114, RHipRoll: 0.3802, RHipPitch: -1.26, RKneePitch: 2.1166, RAnklePitch: -0.8451, RAnkleRoll: -0.331, RShoulderPitch: 0.7859, RShoulderRoll: -0.8011, RElbowYaw: 1.4957, RElbowRoll: 0.4665, RWristYaw: -0.0611}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0171, AngleY: 0.2139}
- name: Frog#10
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.111, HeadPitch: 0.0593, LShoulderPitch: 0.89, LShoulderRoll: 0.8054, LElbowYaw: -1.487, LElbowRoll: -0.5054, LWristYaw: -0.0502, LHipYawPitch: -0.3498, LHipRoll: -0.38, LHipPitch: -1.1578, LKneePitch: 2.1166, LAnklePitch: -0.8339, LAnkleRoll: 0.3362, RHipRoll: 0.3803, RHipPitch: -1.1777, RKneePitch: 2.1096, RAnklePitch: -0.7873, RAnkleRoll: -0.3737, RShoulderPitch: 0.9365, RShoulderRoll: -0.6978, RElbowYaw: 1.4961, RElbowRoll: 0.4565, RWristYaw: -0.0291}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: -0.0034, AngleY: 0.1445}
- name: Frog#11
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.0891, HeadPitch: 0.0732, LShoulderPitch: 0.9403, LShoulderRoll: 0.756, LElbowYaw: -1.529, LElbowRoll: -0.4616, LWristYaw: 0.0453, LHipYawPitch: -0.3345, LHipRoll: -0.3762, LHipPitch: -1.2087, LKneePitch: 2.1096, LAnklePitch: -0.9887, LAnkleRoll: 0.2875, RHipRoll: 0.3805, RHipPitch: -1.2669, RKneePitch: 2.1165, RAnklePitch: -0.9335, RAnkleRoll: -0.3426, RShoulderPitch: 0.892, RShoulderRoll: -0.7777, RElbowYaw: 1.4779, RElbowRoll: 0.506, RWristYaw: -0.0125}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0147, AngleY: 0.3405}
- name: Frog#12
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.062, HeadPitch: 0.0615, LShoulderPitch: 0.9035, LShoulderRoll: 0.7721, LElbowYaw: -1.476, LElbowRoll: -0.4221, LWristYaw: 0.0342, LHipYawPitch: -0.363, LHipRoll: -0.38, LHipPitch: -1.1884, LKneePitch: 2.1149, LAnklePitch: -0.7569, LAnkleRoll: 0.3098, RHipRoll: 0.3802, RHipPitch: -1.1753, RKneePitch: 2.1172, RAnklePitch: -0.8062, RAnkleRoll: -0.4111, RShoulderPitch: 0.8389, RShoulderRoll: -0.7331, RElbowYaw: 1.507, RElbowRoll: 0.5226, RWristYaw: 0.0008}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -0.0003, AngleY: 0.1054}
- name: Frog#13
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0079, HeadPitch: 0.0704, LShoulderPitch: 0.8946, LShoulderRoll: 0.8473, LElbowYaw: -1.5566, LElbowRoll: -0.4477, LWristYaw: 0.1303, LHipYawPitch: -0.2787, LHipRoll: -0.3794, LHipPitch: -1.2812, LKneePitch: 2.1046, LAnklePitch: -0.8622, LAnkleRoll: 0.3287, RHipRoll: 0.38, RHipPitch: -1.2203, RKneePitch: 2.0701, RAnklePitch: -0.8707, RAnkleRoll: -0.2958, RShoulderPitch: 0.9163, RShoulderRoll: -0.81, RElbowYaw: 1.6029, RElbowRoll: 0.4578, RWristYaw: -0.0255}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -0.0464, AngleY: 0.2408}
- name: Frog#14
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.03, HeadPitch: -0.0437, LShoulderPitch: 0.8865, LShoulderRoll: 0.7894, LElbowYaw: -1.5056, LElbowRoll: -0.4715, LWristYaw: 0.0191, LHipYawPitch: -0.296, LHipRoll: -0.3799, LHipPitch: -1.2111, LKneePitch: 2.1151, LAnklePitch: -0.8015, LAnkleRoll: 0.3253, RHipRoll: 0.3801, RHipPitch: -1.2243, RKneePitch: 2.1167, RAnklePitch: -0.7843, RAnkleRoll: -0.3613, RShoulderPitch: 0.9713, RShoulderRoll: -0.8107, RElbowYaw: 1.4327, RElbowRoll: 0.5271, RWristYaw: -0.0036}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: 0.0072, AngleY: 0.1305}
- name: Frog#15
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0679, HeadPitch: 0.0608, LShoulderPitch: 0.9429, LShoulderRoll: 0.7896, LElbowYaw: -1.4834, LElbowRoll: -0.4064, LWristYaw: 0.0525, LHipYawPitch: -0.3275, LHipRoll: -0.3804, LHipPitch: -1.2022, LKneePitch: 2.102, LAnklePitch: -0.8737, LAnkleRoll: 0.395, RHipRoll: 0.3805, RHipPitch: -1.1668, RKneePitch: 2.0732, RAnklePitch: -0.8775, RAnkleRoll: -0.337, RShoulderPitch: 0.9261, RShoulderRoll: -0.773, RElbowYaw: 1.4752, RElbowRoll: 0.405, RWristYaw: -0.0426}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0422, AngleY: 0.2321}
- name: Frog#16
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.0639, HeadPitch: -0.0016, LShoulderPitch: 0.9176, LShoulderRoll: 0.8075, LElbowYaw: -1.4739, LElbowRoll: -0.4572, LWristYaw: -0.0472, LHipYawPitch: -0.3634, LHipRoll: -0.3798, LHipPitch: -1.0906, LKneePitch: 2.1145, LAnklePitch: -0.7915, LAnkleRoll: 0.3472, RHipRoll: 0.3802, RHipPitch: -1.1663, RKneePitch: 2.1173, RAnklePitch: -0.7658, RAnkleRoll: -0.3303, RShoulderPitch: 0.8174, RShoulderRoll: -0.7704, RElbowYaw: 1.4116, RElbowRoll: 0.6081, RWristYaw: 0.0235}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0313, AngleY: 0.0719}
- name: Knee
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.0, HeadPitch: -0.0005, LShoulderPitch: 2.063, LShoulderRoll: 0.1745, LElbowYaw: -0.6373, LElbowRoll: -0.251, LWristYaw: -0.146, LHipYawPitch: 0.0151, LHipRoll: -0.0099, LHipPitch: 0.1069, LKneePitch: 1.6186, LAnklePitch: 0.8175, LAnkleRoll: 0.0001, RHipRoll: 0.0098, RHipPitch: 0.1064, RKneePitch: 1.619, RAnklePitch: 0.8171, RAnkleRoll: -0.0001, RShoulderPitch: 2.063, RShoulderRoll: -0.1745, RElbowYaw: 0.6372, RElbowRoll: 0.251, RWristYaw: 0.146}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0001, AngleY: -0.0704}
- name: Knee#1
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0317, HeadPitch: -0.0871, LShoulderPitch: 2.0764, LShoulderRoll: 0.165, LElbowYaw: -0.569, LElbowRoll: -0.248, LWristYaw: -0.1831, LHipYawPitch: -0.0276, LHipRoll: -0.0074, LHipPitch: 0.0517, LKneePitch: 1.5277, LAnklePitch: 0.8479, LAnkleRoll: 0.0137, RHipRoll: 0.0547, RHipPitch: 0.0922, RKneePitch: 1.6379, RAnklePitch: 0.8037, RAnkleRoll: 0.082, RShoulderPitch: 2.0217, RShoulderRoll: -0.14, RElbowYaw: 0.6436, RElbowRoll: 0.2154, RWristYaw: 0.1311}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0251, AngleY: 0.1083}
- name: Knee#2
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0344, HeadPitch: 0.0284, LShoulderPitch: 2.0809, LShoulderRoll: 0.2052, LElbowYaw: -0.621, LElbowRoll: -0.2455, LWristYaw: -0.1306, LHipYawPitch: 0.0381, LHipRoll: 0.0524, LHipPitch: 0.1598, LKneePitch: 1.6413, LAnklePitch: 0.8626, LAnkleRoll: -0.0583, RHipRoll: -0.0236, RHipPitch: 0.0873, RKneePitch: 1.7181, RAnklePitch: 0.7927, RAnkleRoll: 0.1064, RShoulderPitch: 2.0273, RShoulderRoll: -0.2199, RElbowYaw: 0.6909, RElbowRoll: 0.2825, RWristYaw: 0.1211}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0031, AngleY: -0.1664}
- name: Knee#3
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0503, HeadPitch: 0.0657, LShoulderPitch: 2.0584, LShoulderRoll: 0.065, LElbowYaw: -0.6215, LElbowRoll: -0.1859, LWristYaw: -0.1075, LHipYawPitch: -0.0581, LHipRoll: 0.0059, LHipPitch: 0.1967, LKneePitch: 1.6912, LAnklePitch: 0.8508, LAnkleRoll: -0.0011, RHipRoll: -0.0016, RHipPitch: 0.0735, RKneePitch: 1.6458, RAnklePitch: 0.7974, RAnkleRoll: 0.0305, RShoulderPitch: 1.9952, RShoulderRoll: -0.1099, RElbowYaw: 0.6433, RElbowRoll: 0.2116, RWristYaw: 0.241}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0259, AngleY: -0.0122}
- name: Knee#4
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.0187, HeadPitch: 0.0015, LShoulderPitch: 2.0562, LShoulderRoll: 0.0782, LElbowYaw: -0.6963, LElbowRoll: -0.1672, LWristYaw: -0.1207, LHipYawPitch: -0.0275, LHipRoll: 0.0934, LHipPitch: 0.0739, LKneePitch: 1.5408, LAnklePitch: 0.7811, LAnkleRoll: -0.0278, RHipRoll: 0.1258, RHipPitch: 0.0929, RKneePitch: 1.6593, RAnklePitch: 0.7897, RAnkleRoll: -0.0053, RShoulderPitch: 2.0777, RShoulderRoll: -0.2309, RElbowYaw: 0.6254, RElbowRoll: 0.2789, RWristYaw: 0.1166}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.033, AngleY: 0.0708}
- name: Knee#5
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.1286, HeadPitch: 0.0391, LShoulderPitch: 2.0649, LShoulderRoll: 0.2402, LElbowYaw: -0.5705, LElbowRoll: -0.2764, LWristYaw: -0.1036, LHipYawPitch: 0.031, LHipRoll: 0.011, LHipPitch: -0.0121, LKneePitch: 1.6205, LAnklePitch: 0.8134, LAnkleRoll: -0.079, RHipRoll: -0.0031, RHipPitch: -0.0066, RKneePitch: 1.6163, RAnklePitch: 0.7899, RAnkleRoll: -0.0693, RShoulderPitch: 2.0782, RShoulderRoll: -0.2556, RElbowYaw: 0.6409, RElbowRoll: 0.2631, RWristYaw: 0.1928}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0011, AngleY: 0.036}
- name: Knee#6
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.012, HeadPitch: 0.0242, LShoulderPitch: 2.0787, LShoulderRoll: 0.1763, LElbowYaw: -0.6489, LElbowRoll: -0.2889, LWristYaw: -0.1099, LHipYawPitch: 0.0102, LHipRoll: -0.0747, LHipPitch: 0.0832, LKneePitch: 1.6592, LAnklePitch: 0.7677, LAnkleRoll: -0.0299, RHipRoll: 0.0974, RHipPitch: 0.059, RKneePitch: 1.6353, RAnklePitch: 0.7411, RAnkleRoll: -0.03, RShoulderPitch: 2.0782, RShoulderRoll: -0.0244, RElbowYaw: 0.6758, RElbowRoll: 0.1939, RWristYaw: 0.1435}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0019, AngleY: -0.0368}
- name: Knee#7
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0171, HeadPitch: -0.0489, LShoulderPitch: 2.0216, LShoulderRoll: 0.2136, LElbowYaw: -0.6221, LElbowRoll: -0.2947, LWristYaw: -0.1322, LHipYawPitch: -0.0146, LHipRoll: 0.0828, LHipPitch: 0.111, LKneePitch: 1.6021, LAnklePitch: 0.8412, LAnkleRoll: -0.0318, RHipRoll: -0.012, RHipPitch: 0.1249, RKneePitch: 1.5829, RAnklePitch: 0.7894, RAnkleRoll: -0.0349, RShoulderPitch: 2.0781, RShoulderRoll: -0.1761, RElbowYaw: 0.6094, RElbowRoll: 0.1407, RWristYaw: 0.0337}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0002, AngleY: -0.0336}
- name: Knee#8
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0648, HeadPitch: 0.037, LShoulderPitch: 2.0004, LShoulderRoll: 0.1216, LElbowYaw: -0.6648, LElbowRoll: -0.3196, LWristYaw: -0.1514, LHipYawPitch: -0.0234, LHipRoll: -0.059, LHipPitch: 0.1466, LKneePitch: 1.5575, LAnklePitch: 0.8007, LAnkleRoll: -0.0507, RHipRoll: 0.029, RHipPitch: 0.1212, RKneePitch: 1.5861, RAnklePitch: 0.8318, RAnkleRoll: 0.0168, RShoulderPitch: 1.9994, RShoulderRoll: -0.1811, RElbowYaw: 0.6623, RElbowRoll: 0.151, RWristYaw: 0.1377}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0059, AngleY: -0.0218}
- name: Knee#9
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0114, HeadPitch: 0.0054, LShoulderPitch: 2.0776, LShoulderRoll: 0.1933, LElbowYaw: -0.6225, LElbowRoll: -0.1811, LWristYaw: -0.0744, LHipYawPitch: -0.038, LHipRoll: 0.0412, LHipPitch: 0.029, LKneePitch: 1.6332, LAnklePitch: 0.7745, LAnkleRoll: 0.0659, RHipRoll: 0.0353, RHipPitch: 0.0852, RKneePitch: 1.5744, RAnklePitch: 0.8457, RAnkleRoll: -0.0333, RShoulderPitch: 2.0782, RShoulderRoll: -0.2179, RElbowYaw: 0.7794, RElbowRoll: 0.2828, RWristYaw: 0.1838}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0088, AngleY: 0.0328}
- name: Knee#10
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.0231, HeadPitch: -0.0284, LShoulderPitch: 2.0141, LShoulderRoll: 0.09, LElbowYaw: -0.6926, LElbowRoll: -0.2929, LWristYaw: -0.1237, LHipYawPitch: -0.0122, LHipRoll: -0.0267, LHipPitch: 0.1897, LKneePitch: 1.6178, LAnklePitch: 0.7751, LAnkleRoll: 0.0479, RHipRoll: 0.0538, RHipPitch: 0.1098, RKneePitch: 1.6772, RAnklePitch: 0.8064, RAnkleRoll: -0.0535, RShoulderPitch: 2.0799, RShoulderRoll: -0.2206, RElbowYaw: 0.6779, RElbowRoll: 0.2534, RWristYaw: 0.0834}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.003, AngleY: -0.116}
- name: Knee#11
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0998, HeadPitch: 0.0381, LShoulderPitch: 2.0772, LShoulderRoll: 0.1583, LElbowYaw: -0.6021, LElbowRoll: -0.2293, LWristYaw: -0.1649, LHipYawPitch: -0.0728, LHipRoll: -0.0151, LHipPitch: 0.1688, LKneePitch: 1.656, LAnklePitch: 0.8523, LAnkleRoll: -0.0612, RHipRoll: -0.0129, RHipPitch: 0.0719, RKneePitch: 1.5901, RAnklePitch: 0.853, RAnkleRoll: -0.0685, RShoulderPitch: 2.0453, RShoulderRoll: -0.1766, RElbowYaw: 0.6382, RElbowRoll: 0.2747, RWristYaw: 0.0919}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0294, AngleY: 0.0569}
- name: Knee#12
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0359, HeadPitch: 0.0076, LShoulderPitch: 2.0782, LShoulderRoll: 0.1578, LElbowYaw: -0.579, LElbowRoll: -0.314, LWristYaw: -0.1142, LHipYawPitch: 0.021, LHipRoll: 0.0073, LHipPitch: 0.0994, LKneePitch: 1.5354, LAnklePitch: 0.7619, LAnkleRoll: -0.0406, RHipRoll: -0.0047, RHipPitch: 0.1436, RKneePitch: 1.5349, RAnklePitch: 0.8188, RAnkleRoll: -0.0456, RShoulderPitch: 2.0245, RShoulderRoll: -0.2012, RElbowYaw: 0.6544, RElbowRoll: 0.1837, RWristYaw: 0.1239}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0107, AngleY: 0.0165}
- name: Knee#13
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0585, HeadPitch: -0.0347, LShoulderPitch: 2.0773, LShoulderRoll: 0.2193, LElbowYaw: -0.6464, LElbowRoll: -0.2501, LWristYaw: -0.1513, LHipYawPitch: 0.0135, LHipRoll: -0.0115, LHipPitch: 0.0342, LKneePitch: 1.531, LAnklePitch: 0.799, LAnkleRoll: -0.0134, RHipRoll: -0.0282, RHipPitch: 0.0765, RKneePitch: 1.5735, RAnklePitch: 0.7708, RAnkleRoll: 0.1413, RShoulderPitch: 2.0504, RShoulderRoll: -0.1776, RElbowYaw: 0.6619, RElbowRoll: 0.2284, RWristYaw: 0.1409}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0101, AngleY: 0.0935}
- name: Knee#14
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0412, HeadPitch: -0.0567, LShoulderPitch: 2.0759, LShoulderRoll: 0.1554, LElbowYaw: -0.6257, LElbowRoll: -0.2521, LWristYaw: -0.1496, LHipYawPitch: -0.0296, LHipRoll: -0.065, LHipPitch: 0.0644, LKneePitch: 1.7059, LAnklePitch: 0.7767, LAnkleRoll: -0.0533, RHipRoll: 0.0608, RHipPitch: 0.1523, RKneePitch: 1.6128, RAnklePitch: 0.8779, RAnkleRoll: -0.0077, RShoulderPitch: 2.0585, RShoulderRoll: -0.1034, RElbowYaw: 0.7136, RElbowRoll: 0.2443, RWristYaw: 0.2242}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0018, AngleY: -0.0813}
- name: Knee#15
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0912, HeadPitch: 0.0381, LShoulderPitch: 2.0803, LShoulderRoll: 0.0884, LElbowYaw: -0.6817, LElbowRoll: -0.2351, LWristYaw: -0.1181, LHipYawPitch: 0.1085, LHipRoll: -0.0232, LHipPitch: 0.1202, LKneePitch: 1.6901, LAnklePitch: 0.8608, LAnkleRoll: -0.0138, RHipRoll: 0.0366, RHipPitch: 0.0734, RKneePitch: 1.6647, RAnklePitch: 0.797, RAnkleRoll: -0.0303, RShoulderPitch: 2.065, RShoulderRoll: -0.1683, RElbowYaw: 0.5617, RElbowRoll: 0.2643, RWristYaw: 0.0317}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0076, AngleY: -0.1548}
- name: Knee#16
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.0244, HeadPitch: -0.0948, LShoulderPitch: 2.0789, LShoulderRoll: 0.0084, LElbowYaw: -0.7172, LElbowRoll: -0.2471, LWristYaw: -0.2022, LHipYawPitch: -0.0201, LHipRoll: 0.0254, LHipPitch: 0.1484, LKneePitch: 1.5691, LAnklePitch: 0.8479, LAnkleRoll: -0.0217, RHipRoll: 0.0521, RHipPitch: 0.1139, RKneePitch: 1.6065, RAnklePitch: 0.814, RAnkleRoll: 0.0147, RShoulderPitch: 2.079, RShoulderRoll: -0.1357, RElbowYaw: 0.5804, RElbowRoll: 0.2772, RWristYaw: 0.1999}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0049, AngleY: -0.0388}
- name: Sit
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0, HeadPitch: -0.0006, LShoulderPitch: 1.0278, LShoulderRoll: -0.2063, LElbowYaw: -0.134, LElbowRoll: -0.0383, LWristYaw: -0.0, LHipYawPitch: -0.0048, LHipRoll: 0.649, LHipPitch: -1.5338, LKneePitch: -0.011, LAnklePitch: 0.4509, LAnkleRoll: 0.0028, RHipRoll: -0.6489, RHipPitch: -1.5338, RKneePitch: -0.011, RAnklePitch: 0.4509, RAnkleRoll: -0.0028, RShoulderPitch: 1.0278, RShoulderRoll: 0.2063, RElbowYaw: 0.134, RElbowRoll: 0.0383, RWristYaw: 0.0}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0, AngleY: -0.0611}
- name: Sit#1
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.01, HeadPitch: -0.0257, LShoulderPitch: 1.0267, LShoulderRoll: -0.3033, LElbowYaw: -0.0833, LElbowRoll: -0.0346, LWristYaw: -0.0658, LHipYawPitch: 0.0645, LHipRoll: 0.6504, LHipPitch: -1.5378, LKneePitch: 0.0414, LAnklePitch: 0.4694, LAnkleRoll: 0.0684, RHipRoll: -0.6853, RHipPitch: -1.4968, RKneePitch: -0.0389, RAnklePitch: 0.4405, RAnkleRoll: -0.0427, RShoulderPitch: 0.9761, RShoulderRoll: 0.2204, RElbowYaw: 0.1445, RElbowRoll: 0.0346, RWristYaw: 0.0558}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: 0.008, AngleY: -0.125}
- name: Sit#2
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0831, HeadPitch: 0.0231, LShoulderPitch: 0.9914, LShoulderRoll: -0.2231, LElbowYaw: -0.0933, LElbowRoll: -0.0923, LWristYaw: 0.084, LHipYawPitch: 0.0138, LHipRoll: 0.6905, LHipPitch: -1.538, LKneePitch: 0.0231, LAnklePitch: 0.3992, LAnkleRoll: -0.0802, RHipRoll: -0.6251, RHipPitch: -1.5101, RKneePitch: -0.0353, RAnklePitch: 0.521, RAnkleRoll: -0.0536, RShoulderPitch: 0.9642, RShoulderRoll: 0.2792, RElbowYaw: 0.2121, RElbowRoll: 0.0743, RWristYaw: -0.0242}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -0.0051, AngleY: -0.0865}
- name: Sit#3
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0401, HeadPitch: 0.0595, LShoulderPitch: 1.0584, LShoulderRoll: -0.2206, LElbowYaw: -0.1827, LElbowRoll: -0.036, LWristYaw: 0.0327, LHipYawPitch: -0.062, LHipRoll: 0.687, LHipPitch: -1.5334, LKneePitch: -0.07, LAnklePitch: 0.5031, LAnkleRoll: 0.0443, RHipRoll: -0.6437, RHipPitch: -1.5363, RKneePitch: -0.0631, RAnklePitch: 0.4166, RAnkleRoll: 0.0577, RShoulderPitch: 1.0705, RShoulderRoll: 0.2453, RElbowYaw: 0.1513, RElbowRoll: 0.0346, RWristYaw: 0.0287}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0052, AngleY: 0.0025}
- name: Sit#4
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0199, HeadPitch: -0.0557, LShoulderPitch: 1.033, LShoulderRoll: -0.2337, LElbowYaw: -0.1016, LElbowRoll: -0.0346, LWristYaw: -0.0577, LHipYawPitch: 0.0397, LHipRoll: 0.6629, LHipPitch: -1.5075, LKneePitch: -0.0611, LAnklePitch: 0.4003, LAnkleRoll: 0.0181, RHipRoll: -0.5904, RHipPitch: -1.5367, RKneePitch: -0.0295, RAnklePitch: 0.4389, RAnkleRoll: 0.0953, RShoulderPitch: 1.0934, RShoulderRoll: 0.2974, RElbowYaw: 0.1731, RElbowRoll: 0.1186, RWristYaw: -0.0448}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0108, AngleY: -0.0866}
- name: Sit#5
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.1444, HeadPitch: 0.0125, LShoulderPitch: 1.0732, LShoulderRoll: -0.1377, LElbowYaw: -0.1782, LElbowRoll: -0.0733, LWristYaw: 0.0192, LHipYawPitch: 0.0411, LHipRoll: 0.5847, LHipPitch: -1.5049, LKneePitch: -0.0603, LAnklePitch: 0.476, LAnkleRoll: -0.012, RHipRoll: -0.6266, RHipPitch: -1.5364, RKneePitch: 0.0141, RAnklePitch: 0.4171, RAnkleRoll: -0.0139, RShoulderPitch: 0.968, RShoulderRoll: 0.2163, RElbowYaw: 0.0868, RElbowRoll: 0.0347, RWristYaw: 0.0167}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0025, AngleY: -0.0984}
- name: Sit#6
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0049, HeadPitch: 0.079, LShoulderPitch: 1.0146, LShoulderRoll: -0.1857, LElbowYaw: -0.1629, LElbowRoll: -0.0346, LWristYaw: 0.0833, LHipYawPitch: -0.0171, LHipRoll: 0.4912, LHipPitch: -1.5364, LKneePitch: -0.0532, LAnklePitch: 0.4343, LAnkleRoll: 0.1375, RHipRoll: -0.6395, RHipPitch: -1.5188, RKneePitch: -0.0918, RAnklePitch: 0.3511, RAnkleRoll: -0.0223, RShoulderPitch: 0.9877, RShoulderRoll: 0.1792, RElbowYaw: 0.15, RElbowRoll: 0.0346, RWristYaw: 0.0186}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0183, AngleY: -0.0178}
- name: Sit#7
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0049, HeadPitch: -0.0587, LShoulderPitch: 1.0631, LShoulderRoll: -0.1709, LElbowYaw: -0.0918, LElbowRoll: -0.0571, LWristYaw: -0.0292, LHipYawPitch: -0.0053, LHipRoll: 0.6137, LHipPitch: -1.5312, LKneePitch: 0.0048, LAnklePitch: 0.441, LAnkleRoll: -0.0753, RHipRoll: -0.5965, RHipPitch: -1.536, RKneePitch: 0.022, RAnklePitch: 0.4528, RAnkleRoll: 0.0022, RShoulderPitch: 1.0188, RShoulderRoll: 0.3098, RElbowYaw: 0.1207, RElbowRoll: 0.0346, RWristYaw: 0.1032}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0024, AngleY: -0.0737}
- name: Sit#8
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0145, HeadPitch: 0.0224, LShoulderPitch: 0.9995, LShoulderRoll: -0.1479, LElbowYaw: -0.13, LElbowRoll: -0.1269, LWristYaw: -0.0008, LHipYawPitch: -0.1041, LHipRoll: 0.7061, LHipPitch: -1.5368, LKneePitch: -0.0424, LAnklePitch: 0.4875, LAnkleRoll: 0.0303, RHipRoll: -0.6026, RHipPitch: -1.5255, RKneePitch: -0.0615, RAnklePitch: 0.5003, RAnkleRoll: -0.0268, RShoulderPitch: 1.0534, RShoulderRoll: 0.2551, RElbowYaw: 0.173, RElbowRoll: 0.1084, RWristYaw: 0.0095}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0116, AngleY: 0.0231}
- name: Sit#9
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.075, HeadPitch: -0.0602, LShoulderPitch: 1.0886, LShoulderRoll: -0.2231, LElbowYaw: -0.1363, LElbowRoll: -0.0404, LWristYaw: 0.0894, LHipYawPitch: 0.0994, LHipRoll: 0.6473, LHipPitch: -1.4945, LKneePitch: 0.0018, LAnklePitch: 0.4144, LAnkleRoll: 0.0312, RHipRoll: -0.6645, RHipPitch: -1.5379, RKneePitch: 0.0767, RAnklePitch: 0.4229, RAnkleRoll: 0.0781, RShoulderPitch: 1.0908, RShoulderRoll: 0.2483, RElbowYaw: 0.1163, RElbowRoll: 0.0346, RWristYaw: 0.0795}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: -0.0015, AngleY: -0.1715}
- name: Sit#10
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0466, HeadPitch: 0.0261, LShoulderPitch: 0.997, LShoulderRoll: -0.2982, LElbowYaw: -0.1846, LElbowRoll: -0.0345, LWristYaw: -0.0404, LHipYawPitch: 0.0437, LHipRoll: 0.699, LHipPitch: -1.5371, LKneePitch: -0.0053, LAnklePitch: 0.4348, LAnkleRoll: -0.0039, RHipRoll: -0.683, RHipPitch: -1.5138, RKneePitch: -0.0638, RAnklePitch: 0.4983, RAnkleRoll: -0.0083, RShoulderPitch: 1.1034, RShoulderRoll: 0.2106, RElbowYaw: 0.1766, RElbowRoll: 0.0507, RWristYaw: 0.0149}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0004, AngleY: -0.0937}
- name: Sit#11
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0439, HeadPitch: -0.056, LShoulderPitch: 1.0698, LShoulderRoll: -0.2993, LElbowYaw: -0.1555, LElbowRoll: -0.0346, LWristYaw: -0.0592, LHipYawPitch: -0.0183, LHipRoll: 0.6685, LHipPitch: -1.5366, LKneePitch: -0.0273, LAnklePitch: 0.3801, LAnkleRoll: 0.0067, RHipRoll: -0.6605, RHipPitch: -1.5256, RKneePitch: -0.0694, RAnklePitch: 0.5039, RAnkleRoll: -0.0341, RShoulderPitch: 1.0984, RShoulderRoll: 0.176, RElbowYaw: 0.063, RElbowRoll: 0.0899, RWristYaw: 0.0037}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0001, AngleY: -0.0358}
- name: Sit#12
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.1644, HeadPitch: -0.0462, LShoulderPitch: 1.0623, LShoulderRoll: -0.156, LElbowYaw: -0.1653, LElbowRoll: -0.0346, LWristYaw: 0.0563, LHipYawPitch: -0.0976, LHipRoll: 0.6279, LHipPitch: -1.492, LKneePitch: -0.0784, LAnklePitch: 0.4356, LAnkleRoll: -0.0096, RHipRoll: -0.6445, RHipPitch: -1.5308, RKneePitch: 0.0445, RAnklePitch: 0.4564, RAnkleRoll: 0.0084, RShoulderPitch: 1.0298, RShoulderRoll: 0.2589, RElbowYaw: 0.1777, RElbowRoll: 0.0432, RWristYaw: -0.0957}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: -0.0027, AngleY: -0.0209}
- name: Sit#13
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0262, HeadPitch: 0.0259, LShoulderPitch: 1.0327, LShoulderRoll: -0.1916, LElbowYaw: -0.1446, LElbowRoll: -0.0346, LWristYaw: 0.0989, LHipYawPitch: 0.0182, LHipRoll: 0.6376, LHipPitch: -1.4737, LKneePitch: -0.076, LAnklePitch: 0.4383, LAnkleRoll: -0.0356, RHipRoll: -0.5969, RHipPitch: -1.5151, RKneePitch: -0.0134, RAnklePitch: 0.4816, RAnkleRoll: 0.0552, RShoulderPitch: 1.0445, RShoulderRoll: 0.2693, RElbowYaw: 0.1696, RElbowRoll: 0.0454, RWristYaw: 0.0268}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.007, AngleY: -0.0987}
- name: Sit#14
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.006, HeadPitch: -0.0207, LShoulderPitch: 0.9786, LShoulderRoll: -0.231, LElbowYaw: -0.1792, LElbowRoll: -0.0539, LWristYaw: -0.0091, LHipYawPitch: -0.0748, LHipRoll: 0.7824, LHipPitch: -1.539, LKneePitch: 0.076, LAnklePitch: 0.4218, LAnkleRoll: -0.0597, RHipRoll: -0.614, RHipPitch: -1.4927, RKneePitch: -0.0427, RAnklePitch: 0.336, RAnkleRoll: 0.0264, RShoulderPitch: 1.0546, RShoulderRoll: 0.205, RElbowYaw: 0.1311, RElbowRoll: 0.0346, RWristYaw: 0.0677}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -0.0153, AngleY: -0.0433}
- name: Sit#15
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0106, HeadPitch: 0.0048, LShoulderPitch: 1.0108, LShoulderRoll: -0.1513, LElbowYaw: -0.1646, LElbowRoll: -0.0347, LWristYaw: 0.014, LHipYawPitch: -0.0441, LHipRoll: 0.6157, LHipPitch: -1.5377, LKneePitch: 0.0416, LAnklePitch: 0.3585, LAnkleRoll: 0.0869, RHipRoll: -0.6841, RHipPitch: -1.5224, RKneePitch: -0.0078, RAnklePitch: 0.4112, RAnkleRoll: -0.0548, RShoulderPitch: 0.9657, RShoulderRoll: 0.2118, RElbowYaw: 0.193, RElbowRoll: 0.0475, RWristYaw: 0.0058}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0098, AngleY: -0.0371}
- name: Sit#16
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0112, HeadPitch: -0.0809, LShoulderPitch: 1.0634, LShoulderRoll: -0.0807, LElbowYaw: -0.2248, LElbowRoll: -0.088, LWristYaw: -0.0102, LHipYawPitch: -0.0841, LHipRoll: 0.7114, LHipPitch: -1.5364, LKneePitch: 0.0325, LAnklePitch: 0.4233, LAnkleRoll: -0.0331, RHipRoll: -0.7354, RHipPitch: -1.5102, RKneePitch: -0.0073, RAnklePitch: 0.4307, RAnkleRoll: -0.0137, RShoulderPitch: 1.0177, RShoulderRoll: 0.1953, RElbowYaw: 0.1981, RElbowRoll: 0.0748, RWristYaw: 0.0743}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0044, AngleY: -0.0212}
- name: SitRelax
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0001, HeadPitch: -0.0035, LShoulderPitch: 1.8905, LShoulderRoll: 0.1105, LElbowYaw: -1.1476, LElbowRoll: -0.0437, LWristYaw: 0.0, LHipYawPitch: 0.0019, LHipRoll: -0.0, LHipPitch: -1.5361, LKneePitch: 0.6377, LAnklePitch: -0.4593, LAnkleRoll: 0.0, RHipRoll: 0.0005, RHipPitch: -1.5362, RKneePitch: 0.6374, RAnklePitch: -0.4594, RAnkleRoll: 0.0, RShoulderPitch: 1.8927, RShoulderRoll: -0.1114, RElbowYaw: 1.1476, RElbowRoll: 0.0422, RWristYaw: -0.0}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0002, AngleY: -0.2747}
- name: SitRelax#1
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0082, HeadPitch: -0.0416, LShoulderPitch: 1.8461, LShoulderRoll: 0.1159, LElbowYaw: -1.1395, LElbowRoll: -0.0356, LWristYaw: 0.0303, LHipYawPitch: -0.0034, LHipRoll: 0.0633, LHipPitch: -1.4353, LKneePitch: 0.7066, LAnklePitch: -0.481, LAnkleRoll: 0.0262, RHipRoll: -0.1515, RHipPitch: -1.4828, RKneePitch: 0.6504, RAnklePitch: -0.4394, RAnkleRoll: -0.022, RShoulderPitch: 1.868, RShoulderRoll: -0.1676, RElbowYaw: 1.0729, RElbowRoll: 0.0633, RWristYaw: -0.0034}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0056, AngleY: -0.369}
- name: SitRelax#2
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.067, HeadPitch: 0.0239, LShoulderPitch: 1.9087, LShoulderRoll: 0.1282, LElbowYaw: -1.1211, LElbowRoll: -0.0428, LWristYaw: 0.0781, LHipYawPitch: -0.0643, LHipRoll: 0.0125, LHipPitch: -1.5368, LKneePitch: 0.6537, LAnklePitch: -0.5289, LAnkleRoll: -0.0064, RHipRoll: 0.0384, RHipPitch: -1.5359, RKneePitch: 0.6518, RAnklePitch: -0.463, RAnkleRoll: -0.1123, RShoulderPitch: 1.9224, RShoulderRoll: -0.0885, RElbowYaw: 1.0874, RElbowRoll: 0.0387, RWristYaw: -0.0765}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0038, AngleY: -0.2461}
- name: SitRelax#3
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0686, HeadPitch: 0.0483, LShoulderPitch: 1.881, LShoulderRoll: 0.0517, LElbowYaw: -1.2506, LElbowRoll: -0.0551, LWristYaw: -0.0136, LHipYawPitch: 0.0467, LHipRoll: -0.0723, LHipPitch: -1.5369, LKneePitch: 0.7125, LAnklePitch: -0.4863, LAnkleRoll: -0.0149, RHipRoll: 0.0195, RHipPitch: -1.515, RKneePitch: 0.6629, RAnklePitch: -0.5356, RAnkleRoll: -0.0581, RShoulderPitch: 1.8623, RShoulderRoll: -0.0622, RElbowYaw: 1.1423, RElbowRoll: 0.0761, RWristYaw: 0.0048}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0026, AngleY: -0.32}
- name: SitRelax#4
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0004, HeadPitch: 0.0434, LShoulderPitch: 1.9046, LShoulderRoll: 0.1485, LElbowYaw: -1.141, LElbowRoll: -0.1512, LWristYaw: -0.0183, LHipYawPitch: 0.015, LHipRoll: -0.0013, LHipPitch: -1.5364, LKneePitch: 0.612, LAnklePitch: -0.5186, LAnkleRoll: 0.0833, RHipRoll: 0.0656, RHipPitch: -1.5179, RKneePitch: 0.5664, RAnklePitch: -0.4223, RAnkleRoll: -0.0857, RShoulderPitch: 1.8827, RShoulderRoll: -0.1377, RElbowYaw: 1.0655, RElbowRoll: 0.0499, RWristYaw: -0.0571}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0016, AngleY: -0.2768}
- name: SitRelax#5
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.1157, HeadPitch: 0.0572, LShoulderPitch: 1.829, LShoulderRoll: 0.1462, LElbowYaw: -1.2488, LElbowRoll: -0.048, LWristYaw: 0.0746, LHipYawPitch: 0.0249, LHipRoll: -0.0476, LHipPitch: -1.5238, LKneePitch: 0.6259, LAnklePitch: -0.4957, LAnkleRoll: 0.027, RHipRoll: -0.033, RHipPitch: -1.5196, RKneePitch: 0.6194, RAnklePitch: -0.3574, RAnkleRoll: -0.0353, RShoulderPitch: 1.8955, RShoulderRoll: -0.2077, RElbowYaw: 1.1735, RElbowRoll: 0.0429, RWristYaw: 0.0284}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0069, AngleY: -0.2996}
- name: SitRelax#6
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0386, HeadPitch: -0.0402, LShoulderPitch: 1.8139, LShoulderRoll: 0.1308, LElbowYaw: -1.2029, LElbowRoll: -0.0527, LWristYaw: 0.089, LHipYawPitch: 0.0243, LHipRoll: 0.0042, LHipPitch: -1.5156, LKneePitch: 0.6972, LAnklePitch: -0.4768, LAnkleRoll: 0.1556, RHipRoll: -0.0193, RHipPitch: -1.5063, RKneePitch: 0.684, RAnklePitch: -0.5041, RAnkleRoll: 0.0668, RShoulderPitch: 1.8793, RShoulderRoll: -0.1094, RElbowYaw: 1.2137, RElbowRoll: 0.0417, RWristYaw: 0.084}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.002, AngleY: -0.3248}
- name: SitRelax#7
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0019, HeadPitch: 0.0963, LShoulderPitch: 1.9185, LShoulderRoll: 0.1248, LElbowYaw: -1.0987, LElbowRoll: -0.0576, LWristYaw: -0.0175, LHipYawPitch: -0.0189, LHipRoll: -0.0571, LHipPitch: -1.5003, LKneePitch: 0.6102, LAnklePitch: -0.4443, LAnkleRoll: 0.0097, RHipRoll: -0.0877, RHipPitch: -1.5175, RKneePitch: 0.6526, RAnklePitch: -0.4662, RAnkleRoll: -0.0748, RShoulderPitch: 1.9204, RShoulderRoll: -0.2023, RElbowYaw: 1.1784, RElbowRoll: 0.0453, RWristYaw: 0.0238}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0079, AngleY: -0.2874}
- name: SitRelax#8
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0271, HeadPitch: -0.0363, LShoulderPitch: 1.9211, LShoulderRoll: 0.0417, LElbowYaw: -1.2093, LElbowRoll: -0.0408, LWristYaw: -0.0425, LHipYawPitch: -0.0303, LHipRoll: 0.0704, LHipPitch: -1.5286, LKneePitch: 0.6175, LAnklePitch: -0.4582, LAnkleRoll: -0.015, RHipRoll: 0.0074, RHipPitch: -1.5369, RKneePitch: 0.6161, RAnklePitch: -0.4859, RAnkleRoll: 0.0547, RShoulderPitch: 1.8109, RShoulderRoll: -0.1161, RElbowYaw: 1.1759, RElbowRoll: 0.0412, RWristYaw: -0.0014}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.006, AngleY: -0.2473}
- name: SitRelax#9
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0522, HeadPitch: -0.0391, LShoulderPitch: 1.8625, LShoulderRoll: 0.0969, LElbowYaw: -1.1457, LElbowRoll: -0.0426, LWristYaw: -0.0136, LHipYawPitch: 0.0368, LHipRoll: -0.024, LHipPitch: -1.5022, LKneePitch: 0.6854, LAnklePitch: -0.3639, LAnkleRoll: -0.0495, RHipRoll: 0.0766, RHipPitch: -1.4857, RKneePitch: 0.645, RAnklePitch: -0.5201, RAnkleRoll: -0.0211, RShoulderPitch: 1.8595, RShoulderRoll: -0.1316, RElbowYaw: 1.0585, RElbowRoll: 0.041, RWristYaw: -0.0428}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0032, AngleY: -0.3375}
- name: SitRelax#10
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0757, HeadPitch: -0.0547, LShoulderPitch: 1.9669, LShoulderRoll: 0.0661, LElbowYaw: -1.1398, LElbowRoll: -0.0413, LWristYaw: -0.0554, LHipYawPitch: -0.0038, LHipRoll: -0.0607, LHipPitch: -1.5369, LKneePitch: 0.6411, LAnklePitch: -0.3822, LAnkleRoll: 0.0502, RHipRoll: 0.0022, RHipPitch: -1.5222, RKneePitch: 0.6089, RAnklePitch: -0.5321, RAnkleRoll: -0.0355, RShoulderPitch: 1.872, RShoulderRoll: -0.1254, RElbowYaw: 1.1389, RElbowRoll: 0.047, RWristYaw: 0.0772}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0033, AngleY: -0.2734}
- name: SitRelax#11
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0212, HeadPitch: 0.0114, LShoulderPitch: 1.9116, LShoulderRoll: 0.0835, LElbowYaw: -1.0755, LElbowRoll: -0.0741, LWristYaw: -0.0185, LHipYawPitch: -0.0026, LHipRoll: -0.0204, LHipPitch: -1.4942, LKneePitch: 0.515, LAnklePitch: -0.493, LAnkleRoll: -0.0675, RHipRoll: 0.0175, RHipPitch: -1.5392, RKneePitch: 0.6487, RAnklePitch: -0.4867, RAnkleRoll: -0.0543, RShoulderPitch: 1.8193, RShoulderRoll: -0.1436, RElbowYaw: 1.1518, RElbowRoll: 0.0838, RWristYaw: -0.0253}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0063, AngleY: -0.2747}
- name: SitRelax#12
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0606, HeadPitch: 0.0536, LShoulderPitch: 2.0252, LShoulderRoll: 0.1149, LElbowYaw: -1.1105, LElbowRoll: -0.0602, LWristYaw: 0.1034, LHipYawPitch: -0.0754, LHipRoll: 0.0614, LHipPitch: -1.5183, LKneePitch: 0.673, LAnklePitch: -0.3945, LAnkleRoll: -0.0044, RHipRoll: 0.0055, RHipPitch: -1.4948, RKneePitch: 0.6216, RAnklePitch: -0.4632, RAnkleRoll: 0.0588, RShoulderPitch: 1.898, RShoulderRoll: -0.1322, RElbowYaw: 1.1642, RElbowRoll: 0.0667, RWristYaw: 0.1009}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0035, AngleY: -0.2632}
- name: SitRelax#13
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0008, HeadPitch: 0.0271, LShoulderPitch: 1.9947, LShoulderRoll: 0.1544, LElbowYaw: -1.1221, LElbowRoll: -0.0513, LWristYaw: 0.0637, LHipYawPitch: 0.0437, LHipRoll: -0.0199, LHipPitch: -1.441, LKneePitch: 0.5881, LAnklePitch: -0.4629, LAnkleRoll: -0.055, RHipRoll: -0.0824, RHipPitch: -1.4515, RKneePitch: 0.6212, RAnklePitch: -0.5068, RAnkleRoll: 0.0273, RShoulderPitch: 1.7302, RShoulderRoll: -0.1215, RElbowYaw: 1.1913, RElbowRoll: 0.1647, RWristYaw: 0.0352}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0057, AngleY: -0.3601}
- name: SitRelax#14
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0081, HeadPitch: -0.051, LShoulderPitch: 1.9224, LShoulderRoll: 0.1063, LElbowYaw: -1.132, LElbowRoll: -0.0387, LWristYaw: 0.054, LHipYawPitch: 0.0227, LHipRoll: 0.0395, LHipPitch: -1.5377, LKneePitch: 0.6333, LAnklePitch: -0.3966, LAnkleRoll: -0.0198, RHipRoll: -0.0085, RHipPitch: -1.5163, RKneePitch: 0.5726, RAnklePitch: -0.5241, RAnkleRoll: 0.006, RShoulderPitch: 1.8689, RShoulderRoll: -0.1711, RElbowYaw: 1.2229, RElbowRoll: 0.0574, RWristYaw: -0.0437}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0062, AngleY: -0.2826}
- name: SitRelax#15
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0259, HeadPitch: 0.0141, LShoulderPitch: 2.038, LShoulderRoll: 0.1041, LElbowYaw: -1.2013, LElbowRoll: -0.0899, LWristYaw: -0.0185, LHipYawPitch: 0.0355, LHipRoll: 0.0336, LHipPitch: -1.5382, LKneePitch: 0.84, LAnklePitch: -0.4628, LAnkleRoll: -0.013, RHipRoll: 0.0221, RHipPitch: -1.4741, RKneePitch: 0.6259, RAnklePitch: -0.4559, RAnkleRoll: 0.0292, RShoulderPitch: 1.7997, RShoulderRoll: 0.0301, RElbowYaw: 1.1037, RElbowRoll: 0.1577, RWristYaw: 0.0244}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0114, AngleY: -0.3533}
- name: SitRelax#16
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0426, HeadPitch: 0.0138, LShoulderPitch: 1.8915, LShoulderRoll: 0.0809, LElbowYaw: -1.1772, LElbowRoll: -0.0977, LWristYaw: 0.0134, LHipYawPitch: -0.0606, LHipRoll: 0.1023, LHipPitch: -1.5215, LKneePitch: 0.6606, LAnklePitch: -0.3909, LAnkleRoll: 0.0416, RHipRoll: -0.0473, RHipPitch: -1.5368, RKneePitch: 0.6667, RAnklePitch: -0.4117, RAnkleRoll: -0.0533, RShoulderPitch: 1.8518, RShoulderRoll: -0.1784, RElbowYaw: 1.1775, RElbowRoll: 0.0419, RWristYaw: 0.0421}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 0.0109, AngleY: -0.2529}
- name: LyingBack
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0001, HeadPitch: -0.0121, LShoulderPitch: 1.6167, LShoulderRoll: 0.1499, LElbowYaw: -1.1993, LElbowRoll: -0.4951, LWristYaw: -0.0, LHipYawPitch: 0.0278, LHipRoll: -0.0001, LHipPitch: 0.018, LKneePitch: 0.0032, LAnklePitch: 0.0017, LAnkleRoll: -0.0, RHipRoll: 0.0001, RHipPitch: 0.0191, RKneePitch: 0.0039, RAnklePitch: 0.0017, RAnkleRoll: 0.0, RShoulderPitch: 1.6167, RShoulderRoll: -0.15, RElbowYaw: 1.1993, RElbowRoll: 0.4951, RWristYaw: 0.0}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -2.4639, AngleY: -1.5664}
- name: LyingBack#1
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0394, HeadPitch: 0.0444, LShoulderPitch: 1.6042, LShoulderRoll: 0.1203, LElbowYaw: -1.284, LElbowRoll: -0.5343, LWristYaw: 0.0131, LHipYawPitch: 0.0497, LHipRoll: 0.0174, LHipPitch: 0.0191, LKneePitch: 0.0451, LAnklePitch: -0.017, LAnkleRoll: -0.0049, RHipRoll: 0.0646, RHipPitch: 0.0135, RKneePitch: 0.0869, RAnklePitch: -0.0081, RAnkleRoll: -0.0237, RShoulderPitch: 1.6248, RShoulderRoll: -0.0576, RElbowYaw: 1.1815, RElbowRoll: 0.4538, RWristYaw: 0.0208}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -2.3929, AngleY: -1.5195}
- name: LyingBack#2
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0129, HeadPitch: -0.0067, LShoulderPitch: 1.6328, LShoulderRoll: 0.1596, LElbowYaw: -1.2566, LElbowRoll: -0.5338, LWristYaw: -0.0339, LHipYawPitch: 0.0353, LHipRoll: 0.0619, LHipPitch: 0.0504, LKneePitch: 0.0181, LAnklePitch: 0.0114, LAnkleRoll: -0.0111, RHipRoll: -0.0051, RHipPitch: 0.068, RKneePitch: 0.0487, RAnklePitch: 0.0197, RAnkleRoll: 0.0798, RShoulderPitch: 1.6195, RShoulderRoll: -0.1707, RElbowYaw: 1.2079, RElbowRoll: 0.5278, RWristYaw: 0.0127}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -2.3129, AngleY: -1.4998}
- name: LyingBack#3
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.008, HeadPitch: -0.0081, LShoulderPitch: 1.5647, LShoulderRoll: 0.186, LElbowYaw: -1.2688, LElbowRoll: -0.3392, LWristYaw: 0.002, LHipYawPitch: 0.0141, LHipRoll: 0.0038, LHipPitch: 0.0838, LKneePitch: -0.0418, LAnklePitch: 0.0049, LAnkleRoll: -0.0032, RHipRoll: -0.0044, RHipPitch: 0.0584, RKneePitch: 0.0356, RAnklePitch: 0.0373, RAnkleRoll: 0.0562, RShoulderPitch: 1.6171, RShoulderRoll: -0.1111, RElbowYaw: 1.1853, RElbowRoll: 0.415, RWristYaw: 0.0015}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -2.4485, AngleY: -1.5291}
- name: LyingBelly
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0001, HeadPitch: 0.012, LShoulderPitch: 1.6345, LShoulderRoll: 0.298, LElbowYaw: -1.1945, LElbowRoll: -0.4783, LWristYaw: 0.0, LHipYawPitch: -0.0072, LHipRoll: 0.0009, LHipPitch: -0.01, LKneePitch: 0.0029, LAnklePitch: 0.004, LAnkleRoll: 0.0001, RHipRoll: -0.0008, RHipPitch: -0.01, RKneePitch: 0.0029, RAnklePitch: 0.004, RAnkleRoll: -0.0001, RShoulderPitch: 1.634, RShoulderRoll: -0.2981, RElbowYaw: 1.1946, RElbowRoll: 0.4786, RWristYaw: -0.0}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -3.1366, AngleY: 1.4747}
- name: LyingBelly#1
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0128, HeadPitch: 0.0795, LShoulderPitch: 1.6916, LShoulderRoll: 0.3163, LElbowYaw: -1.2254, LElbowRoll: -0.5093, LWristYaw: -0.0007, LHipYawPitch: 0.046, LHipRoll: 0.0736, LHipPitch: -0.0226, LKneePitch: 0.0762, LAnklePitch: 0.0001, LAnkleRoll: 0.0019, RHipRoll: -0.0632, RHipPitch: 0.0268, RKneePitch: 0.0004, RAnklePitch: -0.0594, RAnkleRoll: 0.0414, RShoulderPitch: 1.6465, RShoulderRoll: -0.2943, RElbowYaw: 1.2034, RElbowRoll: 0.4574, RWristYaw: 0.1164}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -2.9905, AngleY: 1.5109}
- name: LyingBelly#2
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0139, HeadPitch: 0.0145, LShoulderPitch: 1.6514, LShoulderRoll: 0.3933, LElbowYaw: -1.2622, LElbowRoll: -0.4381, LWristYaw: -0.0071, LHipYawPitch: -0.0482, LHipRoll: 0.0718, LHipPitch: 0.0874, LKneePitch: -0.0497, LAnklePitch: -0.0076, LAnkleRoll: 0.0269, RHipRoll: 0.0049, RHipPitch: 0.0035, RKneePitch: 0.1039, RAnklePitch: -0.0595, RAnkleRoll: -0.0001, RShoulderPitch: 1.6444, RShoulderRoll: -0.2492, RElbowYaw: 1.1182, RElbowRoll: 0.5032, RWristYaw: -0.0625}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: -2.9657, AngleY: 1.4937}
- name: LyingBelly#3
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0207, HeadPitch: 0.0496, LShoulderPitch: 1.6647, LShoulderRoll: 0.2642, LElbowYaw: -1.2084, LElbowRoll: -0.4965, LWristYaw: 0.0304, LHipYawPitch: 0.0259, LHipRoll: -0.0074, LHipPitch: -0.0147, LKneePitch: -0.0022, LAnklePitch: 0.0628, LAnkleRoll: 0.0259, RHipRoll: -0.0224, RHipPitch: 0.018, RKneePitch: -0.0659, RAnklePitch: 0.0093, RAnkleRoll: 0.0236, RShoulderPitch: 1.6487, RShoulderRoll: -0.3007, RElbowYaw: 1.2349, RElbowRoll: 0.5075, RWristYaw: 0.0455}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: -2.909, AngleY: 1.4833}
- name: LyingBelly#4
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0208, HeadPitch: -0.0388, LShoulderPitch: 1.6457, LShoulderRoll: 0.3067, LElbowYaw: -1.1808, LElbowRoll: -0.5126, LWristYaw: -0.021, LHipYawPitch: 0.0109, LHipRoll: 0.0374, LHipPitch: 0.0035, LKneePitch: -0.0736, LAnklePitch: -0.0589, LAnkleRoll: 0.028, RHipRoll: 0.0062, RHipPitch: -0.0731, RKneePitch: 0.0233, RAnklePitch: -0.0218, RAnkleRoll: 0.0071, RShoulderPitch: 1.5732, RShoulderRoll: -0.3301, RElbowYaw: 1.1317, RElbowRoll: 0.4381, RWristYaw: 0.0296}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -2.9765, AngleY: 1.4484}
- name: LyingBelly#5
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.01, HeadPitch: 0.1061, LShoulderPitch: 1.5824, LShoulderRoll: 0.2712, LElbowYaw: -1.1143, LElbowRoll: -0.5013, LWristYaw: 0.0466, LHipYawPitch: -0.1214, LHipRoll: 0.0918, LHipPitch: -0.0294, LKneePitch: 0.0319, LAnklePitch: 0.022, LAnkleRoll: 0.0491, RHipRoll: 0.0754, RHipPitch: 0.0229, RKneePitch: -0.0385, RAnklePitch: 0.0513, RAnkleRoll: 0.0049, RShoulderPitch: 1.5532, RShoulderRoll: -0.3679, RElbowYaw: 1.1375, RElbowRoll: 0.4609, RWristYaw: 0.0252}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -3.0615, AngleY: 1.4442}
- name: LyingBelly#6
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.022, HeadPitch: 0.0364, LShoulderPitch: 1.6624, LShoulderRoll: 0.3174, LElbowYaw: -1.1075, LElbowRoll: -0.491, LWristYaw: -0.056, LHipYawPitch: 0.0459, LHipRoll: 0.0827, LHipPitch: 0.0283, LKneePitch: 0.0072, LAnklePitch: -0.0152, LAnkleRoll: 0.0433, RHipRoll: 0.024, RHipPitch: -0.0322, RKneePitch: 0.0237, RAnklePitch: 0.051, RAnkleRoll: -0.002, RShoulderPitch: 1.6078, RShoulderRoll: -0.264, RElbowYaw: 1.0982, RElbowRoll: 0.434, RWristYaw: -0.0162}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: -2.8962, AngleY: 1.4979}
- name: LyingBelly#7
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0061, HeadPitch: 0.0101, LShoulderPitch: 1.6055, LShoulderRoll: 0.2561, LElbowYaw: -1.1783, LElbowRoll: -0.4421, LWristYaw: 0.0027, LHipYawPitch: -0.009, LHipRoll: 0.027, LHipPitch: -0.0061, LKneePitch: 0.0061, LAnklePitch: -0.1067, LAnkleRoll: -0.0292, RHipRoll: -0.0162, RHipPitch: 0.0181, RKneePitch: -0.0653, RAnklePitch: -0.0087, RAnkleRoll: -0.0126, RShoulderPitch: 1.7057, RShoulderRoll: -0.3007, RElbowYaw: 1.208, RElbowRoll: 0.5834, RWristYaw: -0.0011}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -3.1104, AngleY: 1.4667}
- name: LyingBelly#8
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0019, HeadPitch: 0.0111, LShoulderPitch: 1.6465, LShoulderRoll: 0.2808, LElbowYaw: -1.2218, LElbowRoll: -0.4998, LWristYaw: 0.0656, LHipYawPitch: 0.0431, LHipRoll: -0.0152, LHipPitch: -0.0358, LKneePitch: -0.0134, LAnklePitch: -0.0019, LAnkleRoll: 0.0625, RHipRoll: -0.0174, RHipPitch: -0.0307, RKneePitch: -0.0318, RAnklePitch: 0.0177, RAnkleRoll: -0.0074, RShoulderPitch: 1.5976, RShoulderRoll: -0.3306, RElbowYaw: 1.2459, RElbowRoll: 0.4113, RWristYaw: 0.0017}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -3.1094, AngleY: 1.4711}
- name: LyingLeft
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0002, HeadPitch: 0.0017, LShoulderPitch: -0.7061, LShoulderRoll: 0.0548, LElbowYaw: -0.9765, LElbowRoll: -0.0597, LWristYaw: 0.1729, LHipYawPitch: -0.0524, LHipRoll: -0.0608, LHipPitch: 0.4852, LKneePitch: 0.5365, LAnklePitch: -0.0004, LAnkleRoll: -0.0004, RHipRoll: 0.0334, RHipPitch: 0.4744, RKneePitch: 0.5238, RAnklePitch: -0.0003, RAnkleRoll: 0.0018, RShoulderPitch: -0.6808, RShoulderRoll: -0.4069, RElbowYaw: 0.9767, RElbowRoll: 0.0409, RWristYaw: -0.173}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3494, AngleY: 0.1373}
- name: LyingLeft#1
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.1275, HeadPitch: -0.0239, LShoulderPitch: -0.7088, LShoulderRoll: 0.0743, LElbowYaw: -0.9462, LElbowRoll: -0.0561, LWristYaw: 0.1179, LHipYawPitch: -0.079, LHipRoll: -0.0883, LHipPitch: 0.4852, LKneePitch: 0.5053, LAnklePitch: 0.0307, LAnkleRoll: -0.0342, RHipRoll: 0.1016, RHipPitch: 0.4744, RKneePitch: 0.6023, RAnklePitch: -0.0877, RAnkleRoll: 0.0136, RShoulderPitch: -0.6772, RShoulderRoll: -0.2956, RElbowYaw: 0.9565, RElbowRoll: 0.126, RWristYaw: -0.1475}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3472, AngleY: 0.1126}
- name: LyingLeft#2
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0223, HeadPitch: 0.0764, LShoulderPitch: -0.6444, LShoulderRoll: 0.1122, LElbowYaw: -0.9384, LElbowRoll: -0.0773, LWristYaw: 0.3015, LHipYawPitch: -0.0097, LHipRoll: -0.1803, LHipPitch: 0.4847, LKneePitch: 0.5925, LAnklePitch: 0.0263, LAnkleRoll: 0.0617, RHipRoll: -0.1453, RHipPitch: 0.4792, RKneePitch: 0.5252, RAnklePitch: -0.0215, RAnkleRoll: -0.0114, RShoulderPitch: -0.7362, RShoulderRoll: -0.4322, RElbowYaw: 0.999, RElbowRoll: 0.1374, RWristYaw: -0.0982}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3291, AngleY: 0.0816}
- name: LyingLeft#3
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.002, HeadPitch: -0.0207, LShoulderPitch: -0.7555, LShoulderRoll: 0.1512, LElbowYaw: -0.874, LElbowRoll: -0.0562, LWristYaw: 0.1423, LHipYawPitch: -0.0668, LHipRoll: -0.2046, LHipPitch: 0.4845, LKneePitch: 0.5106, LAnklePitch: 0.0563, LAnkleRoll: 0.0196, RHipRoll: 0.0701, RHipPitch: 0.4773, RKneePitch: 0.5285, RAnklePitch: -0.0076, RAnkleRoll: -0.0199, RShoulderPitch: -0.5849, RShoulderRoll: -0.4185, RElbowYaw: 0.9589, RElbowRoll: 0.0575, RWristYaw: -0.179}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3334, AngleY: 0.0389}
- name: LyingLeft#4
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0318, HeadPitch: -0.1042, LShoulderPitch: -0.6151, LShoulderRoll: 0.0091, LElbowYaw: -0.9837, LElbowRoll: -0.0474, LWristYaw: 0.0948, LHipYawPitch: -0.0744, LHipRoll: -0.0367, LHipPitch: 0.4855, LKneePitch: 0.506, LAnklePitch: 0.0668, LAnkleRoll: -0.0508, RHipRoll: -0.012, RHipPitch: 0.4764, RKneePitch: 0.4878, RAnklePitch: 0.0075, RAnkleRoll: 0.0224, RShoulderPitch: -0.6171, RShoulderRoll: -0.38, RElbowYaw: 0.9061, RElbowRoll: 0.0947, RWristYaw: -0.1754}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -1.3577, AngleY: 0.1442}
- name: LyingLeft#5
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0672, HeadPitch: 0.0165, LShoulderPitch: -0.6467, LShoulderRoll: 0.0793, LElbowYaw: -0.9953, LElbowRoll: -0.0595, LWristYaw: 0.1707, LHipYawPitch: -0.1258, LHipRoll: -0.0927, LHipPitch: 0.4852, LKneePitch: 0.5054, LAnklePitch: -0.0562, LAnkleRoll: 0.0026, RHipRoll: 0.0238, RHipPitch: 0.4792, RKneePitch: 0.3895, RAnklePitch: 0.0332, RAnkleRoll: -0.0077, RShoulderPitch: -0.7235, RShoulderRoll: -0.4151, RElbowYaw: 0.9463, RElbowRoll: 0.038, RWristYaw: -0.1272}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3474, AngleY: 0.087}
- name: LyingLeft#6
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0379, HeadPitch: 0.0167, LShoulderPitch: -0.7149, LShoulderRoll: 0.0661, LElbowYaw: -0.973, LElbowRoll: -0.0783, LWristYaw: 0.0506, LHipYawPitch: -0.0446, LHipRoll: -0.0499, LHipPitch: 0.4856, LKneePitch: 0.5654, LAnklePitch: -0.0372, LAnkleRoll: -0.0295, RHipRoll: -0.0291, RHipPitch: 0.4755, RKneePitch: 0.4635, RAnklePitch: -0.064, RAnkleRoll: -0.056, RShoulderPitch: -0.6943, RShoulderRoll: -0.3801, RElbowYaw: 0.9651, RElbowRoll: 0.0368, RWristYaw: -0.1532}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -1.3463, AngleY: 0.145}
- name: LyingLeft#7
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0268, HeadPitch: 0.0217, LShoulderPitch: -0.7227, LShoulderRoll: 0.1546, LElbowYaw: -1.0465, LElbowRoll: -0.1437, LWristYaw: 0.1405, LHipYawPitch: -0.0617, LHipRoll: -0.1003, LHipPitch: 0.4851, LKneePitch: 0.5772, LAnklePitch: 0.0502, LAnkleRoll: -0.039, RHipRoll: -0.0103, RHipPitch: 0.4757, RKneePitch: 0.5309, RAnklePitch: -0.0344, RAnkleRoll: 0.0146, RShoulderPitch: -0.6581, RShoulderRoll: -0.4175, RElbowYaw: 0.9463, RElbowRoll: 0.1345, RWristYaw: -0.1267}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.316, AngleY: 0.1235}
- name: LyingLeft#8
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0556, HeadPitch: 0.0637, LShoulderPitch: -0.709, LShoulderRoll: -0.0074, LElbowYaw: -0.9688, LElbowRoll: -0.0621, LWristYaw: 0.2321, LHipYawPitch: 0.0596, LHipRoll: -0.0139, LHipPitch: 0.4854, LKneePitch: 0.5289, LAnklePitch: 0.0491, LAnkleRoll: -0.0642, RHipRoll: 0.0416, RHipPitch: 0.4687, RKneePitch: 0.5158, RAnklePitch: 0.0469, RAnkleRoll: 0.0149, RShoulderPitch: -0.7003, RShoulderRoll: -0.3532, RElbowYaw: 0.9926, RElbowRoll: 0.0902, RWristYaw: -0.2477}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -1.3519, AngleY: 0.2188}
- name: LyingLeft#9
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0076, HeadPitch: 0.0399, LShoulderPitch: -0.6885, LShoulderRoll: 0.0597, LElbowYaw: -0.9992, LElbowRoll: -0.0736, LWristYaw: 0.2494, LHipYawPitch: -0.0335, LHipRoll: -0.0784, LHipPitch: 0.4851, LKneePitch: 0.5032, LAnklePitch: 0.0081, LAnkleRoll: 0.0164, RHipRoll: 0.0537, RHipPitch: 0.4733, RKneePitch: 0.4399, RAnklePitch: -0.0128, RAnkleRoll: -0.0849, RShoulderPitch: -0.7427, RShoulderRoll: -0.3626, RElbowYaw: 1.0259, RElbowRoll: 0.0366, RWristYaw: -0.2107}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3414, AngleY: 0.1455}
- name: LyingLeft#10
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0012, HeadPitch: 0.1144, LShoulderPitch: -0.7813, LShoulderRoll: 0.0624, LElbowYaw: -1.0454, LElbowRoll: -0.0685, LWristYaw: 0.1046, LHipYawPitch: 0.0359, LHipRoll: -0.097, LHipPitch: 0.4848, LKneePitch: 0.4625, LAnklePitch: -0.0094, LAnkleRoll: 0.0946, RHipRoll: 0.085, RHipPitch: 0.4696, RKneePitch: 0.5998, RAnklePitch: 0.0244, RAnkleRoll: -0.0152, RShoulderPitch: -0.6471, RShoulderRoll: -0.4305, RElbowYaw: 0.8696, RElbowRoll: 0.0371, RWristYaw: -0.0737}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3405, AngleY: 0.17}
- name: LyingLeft#11
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0358, HeadPitch: 0.0476, LShoulderPitch: -0.7089, LShoulderRoll: 0.0463, LElbowYaw: -0.9561, LElbowRoll: -0.0716, LWristYaw: 0.1644, LHipYawPitch: -0.0382, LHipRoll: -0.0261, LHipPitch: 0.4853, LKneePitch: 0.5552, LAnklePitch: 0.0203, LAnkleRoll: -0.0985, RHipRoll: -0.0013, RHipPitch: 0.4738, RKneePitch: 0.5233, RAnklePitch: -0.0271, RAnkleRoll: -0.017, RShoulderPitch: -0.7149, RShoulderRoll: -0.4557, RElbowYaw: 0.9736, RElbowRoll: 0.0939, RWristYaw: -0.1635}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3478, AngleY: 0.165}
- name: LyingLeft#12
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.01, HeadPitch: -0.0155, LShoulderPitch: -0.6546, LShoulderRoll: 0.1016, LElbowYaw: -0.9969, LElbowRoll: -0.0633, LWristYaw: 0.1979, LHipYawPitch: -0.1752, LHipRoll: -0.0763, LHipPitch: 0.4853, LKneePitch: 0.5641, LAnklePitch: 0.0131, LAnkleRoll: -0.029, RHipRoll: 0.1092, RHipPitch: 0.4791, RKneePitch: 0.5006, RAnklePitch: -0.0202, RAnkleRoll: -0.0038, RShoulderPitch: -0.6349, RShoulderRoll: -0.4002, RElbowYaw: 0.9899, RElbowRoll: 0.0366, RWristYaw: -0.1931}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3494, AngleY: 0.0625}
- name: LyingLeft#13
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0587, HeadPitch: -0.0304, LShoulderPitch: -0.7329, LShoulderRoll: 0.0589, LElbowYaw: -1.0243, LElbowRoll: -0.0575, LWristYaw: 0.1494, LHipYawPitch: -0.077, LHipRoll: -0.054, LHipPitch: 0.4852, LKneePitch: 0.5098, LAnklePitch: 0.0526, LAnkleRoll: -0.057, RHipRoll: -0.0159, RHipPitch: 0.4767, RKneePitch: 0.5835, RAnklePitch: 0.0241, RAnkleRoll: 0.0581, RShoulderPitch: -0.6792, RShoulderRoll: -0.424, RElbowYaw: 1.015, RElbowRoll: 0.0367, RWristYaw: -0.1276}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3511, AngleY: 0.1354}
- name: LyingLeft#14
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0327, HeadPitch: 0.0146, LShoulderPitch: -0.7452, LShoulderRoll: 0.0603, LElbowYaw: -1.0338, LElbowRoll: -0.093, LWristYaw: 0.2906, LHipYawPitch: 0.0225, LHipRoll: -0.0504, LHipPitch: 0.4852, LKneePitch: 0.5426, LAnklePitch: 0.0047, LAnkleRoll: -0.0196, RHipRoll: 0.0577, RHipPitch: 0.4703, RKneePitch: 0.525, RAnklePitch: -0.0075, RAnkleRoll: -0.0513, RShoulderPitch: -0.7371, RShoulderRoll: -0.3845, RElbowYaw: 0.9778, RElbowRoll: 0.0551, RWristYaw: -0.177}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -1.3392, AngleY: 0.184}
- name: LyingLeft#15
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0845, HeadPitch: -0.0112, LShoulderPitch: -0.6707, LShoulderRoll: 0.0882, LElbowYaw: -0.8871, LElbowRoll: -0.0935, LWristYaw: 0.2049, LHipYawPitch: -0.0961, LHipRoll: 0.0229, LHipPitch: 0.4861, LKneePitch: 0.6, LAnklePitch: 0.0156, LAnkleRoll: -0.0866, RHipRoll: -0.0369, RHipPitch: 0.4797, RKneePitch: 0.5857, RAnklePitch: 0.0018, RAnkleRoll: -0.0146, RShoulderPitch: -0.744, RShoulderRoll: -0.3748, RElbowYaw: 0.9822, RElbowRoll: 0.1191, RWristYaw: -0.1608}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -1.3826, AngleY: 0.0887}
- name: LyingLeft#16
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0679, HeadPitch: -0.0332, LShoulderPitch: -0.709, LShoulderRoll: 0.0431, LElbowYaw: -0.9454, LElbowRoll: -0.06, LWristYaw: 0.1474, LHipYawPitch: -0.0198, LHipRoll: -0.0588, LHipPitch: 0.4851, LKneePitch: 0.5214, LAnklePitch: 0.0626, LAnkleRoll: 0.0172, RHipRoll: 0.0726, RHipPitch: 0.472, RKneePitch: 0.4613, RAnklePitch: 0.0842, RAnkleRoll: -0.0032, RShoulderPitch: -0.6235, RShoulderRoll: -0.3751, RElbowYaw: 1.0168, RElbowRoll: 0.0585, RWristYaw: -0.1869}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3478, AngleY: 0.1576}
- name: LyingRight
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0003, HeadPitch: 0.0017, LShoulderPitch: -0.6808, LShoulderRoll: 0.4069, LElbowYaw: -0.9767, LElbowRoll: -0.0409, LWristYaw: 0.173, LHipYawPitch: -0.0524, LHipRoll: -0.0334, LHipPitch: 0.4744, LKneePitch: 0.5238, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0608, RHipPitch: 0.4852, RKneePitch: 0.5365, RAnklePitch: -0.0004, RAnkleRoll: 0.0004, RShoulderPitch: -0.7061, RShoulderRoll: -0.0549, RElbowYaw: 0.9765, RElbowRoll: 0.0597, RWristYaw: -0.1729}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3494, AngleY: 0.1372}
- name: LyingRight#1
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0177, HeadPitch: 0.0706, LShoulderPitch: -0.8092, LShoulderRoll: 0.4257, LElbowYaw: -0.9263, LElbowRoll: -0.0369, LWristYaw: 0.126, LHipYawPitch: -0.0028, LHipRoll: -0.0175, LHipPitch: 0.4722, LKneePitch: 0.5152, LAnklePitch: 0.0691, LAnkleRoll: 0.0365, RHipRoll: 0.0667, RHipPitch: 0.4854, RKneePitch: 0.5198, RAnklePitch: 0.0281, RAnkleRoll: 0.0015, RShoulderPitch: -0.7205, RShoulderRoll: -0.0769, RElbowYaw: 1.063, RElbowRoll: 0.1081, RWristYaw: -0.1821}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3331, AngleY: 0.1702}
- name: LyingRight#2
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0104, HeadPitch: -0.0067, LShoulderPitch: -0.7215, LShoulderRoll: 0.3762, LElbowYaw: -0.9318, LElbowRoll: -0.037, LWristYaw: 0.2111, LHipYawPitch: 0.0476, LHipRoll: -0.1098, LHipPitch: 0.469, LKneePitch: 0.5423, LAnklePitch: 0.0532, LAnkleRoll: -0.0258, RHipRoll: 0.059, RHipPitch: 0.485, RKneePitch: 0.5812, RAnklePitch: -0.0533, RAnkleRoll: -0.0125, RShoulderPitch: -0.619, RShoulderRoll: -0.0026, RElbowYaw: 0.9536, RElbowRoll: 0.0601, RWristYaw: -0.2641}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.348, AngleY: 0.1759}
- name: LyingRight#3
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0265, HeadPitch: -0.0294, LShoulderPitch: -0.6194, LShoulderRoll: 0.3889, LElbowYaw: -1.0307, LElbowRoll: -0.0364, LWristYaw: 0.1495, LHipYawPitch: 0.0281, LHipRoll: -0.0705, LHipPitch: 0.4697, LKneePitch: 0.5029, LAnklePitch: -0.0273, LAnkleRoll: -0.015, RHipRoll: 0.0477, RHipPitch: 0.4853, RKneePitch: 0.5648, RAnklePitch: -0.0171, RAnkleRoll: 0.0237, RShoulderPitch: -0.7224, RShoulderRoll: -0.0564, RElbowYaw: 0.9774, RElbowRoll: 0.0919, RWristYaw: -0.1552}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3387, AngleY: 0.184}
- name: LyingRight#4
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0567, HeadPitch: -0.0571, LShoulderPitch: -0.6621, LShoulderRoll: 0.4581, LElbowYaw: -0.9091, LElbowRoll: -0.037, LWristYaw: 0.2729, LHipYawPitch: -0.0058, LHipRoll: -0.032, LHipPitch: 0.4733, LKneePitch: 0.6092, LAnklePitch: -0.0201, LAnkleRoll: 0.0084, RHipRoll: 0.0486, RHipPitch: 0.4855, RKneePitch: 0.5797, RAnklePitch: 0.0582, RAnkleRoll: -0.0792, RShoulderPitch: -0.7329, RShoulderRoll: -0.0226, RElbowYaw: 0.9883, RElbowRoll: 0.0373, RWristYaw: -0.1319}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3621, AngleY: 0.1505}
- name: LyingRight#5
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0745, HeadPitch: -0.026, LShoulderPitch: -0.6595, LShoulderRoll: 0.3968, LElbowYaw: -1.0143, LElbowRoll: -0.185, LWristYaw: 0.1986, LHipYawPitch: 0.0386, LHipRoll: -0.0678, LHipPitch: 0.4708, LKneePitch: 0.5125, LAnklePitch: -0.0027, LAnkleRoll: 0.0301, RHipRoll: 0.1184, RHipPitch: 0.4849, RKneePitch: 0.5308, RAnklePitch: 0.0001, RAnkleRoll: -0.0013, RShoulderPitch: -0.6695, RShoulderRoll: -0.0577, RElbowYaw: 1.0104, RElbowRoll: 0.0758, RWristYaw: -0.1855}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3361, AngleY: 0.1477}
- name: LyingRight#6
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.015, HeadPitch: -0.1115, LShoulderPitch: -0.6944, LShoulderRoll: 0.4176, LElbowYaw: -0.998, LElbowRoll: -0.0408, LWristYaw: 0.1727, LHipYawPitch: -0.0937, LHipRoll: -0.0325, LHipPitch: 0.4775, LKneePitch: 0.5294, LAnklePitch: -0.0099, LAnkleRoll: 0.0337, RHipRoll: 0.1029, RHipPitch: 0.4851, RKneePitch: 0.5766, RAnklePitch: -0.0175, RAnkleRoll: -0.0312, RShoulderPitch: -0.6089, RShoulderRoll: -0.0816, RElbowYaw: 0.9854, RElbowRoll: 0.0685, RWristYaw: -0.1964}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3437, AngleY: 0.085}
- name: LyingRight#7
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0186, HeadPitch: 0.0874, LShoulderPitch: -0.7217, LShoulderRoll: 0.3861, LElbowYaw: -0.9798, LElbowRoll: -0.1042, LWristYaw: 0.2, LHipYawPitch: -0.0849, LHipRoll: 0.0456, LHipPitch: 0.4786, LKneePitch: 0.5519, LAnklePitch: -0.018, LAnkleRoll: -0.0003, RHipRoll: 0.0455, RHipPitch: 0.4853, RKneePitch: 0.6372, RAnklePitch: -0.0107, RAnkleRoll: -0.014, RShoulderPitch: -0.7119, RShoulderRoll: -0.0651, RElbowYaw: 1.0053, RElbowRoll: 0.0506, RWristYaw: -0.1662}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3578, AngleY: 0.1066}
- name: LyingRight#8
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0155, HeadPitch: 0.0726, LShoulderPitch: -0.7083, LShoulderRoll: 0.3826, LElbowYaw: -1.0486, LElbowRoll: -0.0362, LWristYaw: 0.1976, LHipYawPitch: -0.0619, LHipRoll: -0.0034, LHipPitch: 0.4759, LKneePitch: 0.4555, LAnklePitch: -0.0785, LAnkleRoll: -0.0913, RHipRoll: 0.0114, RHipPitch: 0.486, RKneePitch: 0.6635, RAnklePitch: -0.0315, RAnkleRoll: 0.0046, RShoulderPitch: -0.7579, RShoulderRoll: -0.0341, RElbowYaw: 0.9073, RElbowRoll: 0.0349, RWristYaw: -0.2523}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3678, AngleY: 0.1379}
- name: LyingRight#9
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0653, HeadPitch: 0.0098, LShoulderPitch: -0.6323, LShoulderRoll: 0.3895, LElbowYaw: -0.9486, LElbowRoll: -0.1038, LWristYaw: 0.1275, LHipYawPitch: 0.0367, LHipRoll: -0.0164, LHipPitch: 0.4706, LKneePitch: 0.5212, LAnklePitch: -0.061, LAnkleRoll: 0.0284, RHipRoll: 0.0624, RHipPitch: 0.4856, RKneePitch: 0.62, RAnklePitch: -0.0232, RAnkleRoll: -0.0183, RShoulderPitch: -0.6789, RShoulderRoll: -0.0925, RElbowYaw: 1.0403, RElbowRoll: 0.1464, RWristYaw: -0.1424}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3203, AngleY: 0.1854}
- name: LyingRight#10
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0152, HeadPitch: 0.047, LShoulderPitch: -0.6551, LShoulderRoll: 0.3015, LElbowYaw: -0.9845, LElbowRoll: -0.0368, LWristYaw: 0.107, LHipYawPitch: -0.0331, LHipRoll: -0.0144, LHipPitch: 0.4745, LKneePitch: 0.5737, LAnklePitch: 0.0179, LAnkleRoll: 0.0387, RHipRoll: 0.0809, RHipPitch: 0.4857, RKneePitch: 0.5115, RAnklePitch: -0.0495, RAnkleRoll: -0.0556, RShoulderPitch: -0.6166, RShoulderRoll: -0.0376, RElbowYaw: 0.9638, RElbowRoll: 0.0691, RWristYaw: -0.2112}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3469, AngleY: 0.1369}
- name: LyingRight#11
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0078, HeadPitch: 0.038, LShoulderPitch: -0.6924, LShoulderRoll: 0.3783, LElbowYaw: -0.9948, LElbowRoll: -0.0367, LWristYaw: 0.2113, LHipYawPitch: -0.0521, LHipRoll: -0.0856, LHipPitch: 0.4739, LKneePitch: 0.4808, LAnklePitch: -0.0471, LAnkleRoll: -0.006, RHipRoll: 0.0496, RHipPitch: 0.4857, RKneePitch: 0.5923, RAnklePitch: -0.0345, RAnkleRoll: -0.0464, RShoulderPitch: -0.6926, RShoulderRoll: -0.0286, RElbowYaw: 1.0061, RElbowRoll: 0.0345, RWristYaw: -0.2824}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3648, AngleY: 0.123}
- name: LyingRight#12
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0135, HeadPitch: 0.0174, LShoulderPitch: -0.6693, LShoulderRoll: 0.4593, LElbowYaw: -0.9841, LElbowRoll: -0.0367, LWristYaw: 0.2, LHipYawPitch: -0.0359, LHipRoll: -0.1413, LHipPitch: 0.4709, LKneePitch: 0.5407, LAnklePitch: 0.0051, LAnkleRoll: -0.0199, RHipRoll: 0.058, RHipPitch: 0.4853, RKneePitch: 0.4762, RAnklePitch: 0.0837, RAnkleRoll: -0.0113, RShoulderPitch: -0.7314, RShoulderRoll: -0.0402, RElbowYaw: 0.9069, RElbowRoll: 0.0516, RWristYaw: -0.1378}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3512, AngleY: 0.1574}
- name: LyingRight#13
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0721, HeadPitch: -0.0152, LShoulderPitch: -0.7078, LShoulderRoll: 0.3883, LElbowYaw: -0.9467, LElbowRoll: -0.0368, LWristYaw: 0.1512, LHipYawPitch: 0.0197, LHipRoll: -0.0649, LHipPitch: 0.4709, LKneePitch: 0.5632, LAnklePitch: 0.0196, LAnkleRoll: 0.0704, RHipRoll: 0.0548, RHipPitch: 0.4853, RKneePitch: 0.5129, RAnklePitch: 0.0404, RAnkleRoll: -0.0629, RShoulderPitch: -0.6982, RShoulderRoll: -0.0005, RElbowYaw: 0.9932, RElbowRoll: 0.0391, RWristYaw: -0.2169}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3593, AngleY: 0.1713}
- name: LyingRight#14
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0078, HeadPitch: -0.0202, LShoulderPitch: -0.7395, LShoulderRoll: 0.36, LElbowYaw: -1.0163, LElbowRoll: -0.0573, LWristYaw: 0.2989, LHipYawPitch: -0.0571, LHipRoll: 0.0078, LHipPitch: 0.4747, LKneePitch: 0.6012, LAnklePitch: -0.0523, LAnkleRoll: 0.0852, RHipRoll: 0.0542, RHipPitch: 0.4853, RKneePitch: 0.5446, RAnklePitch: 0.0518, RAnkleRoll: 0.0531, RShoulderPitch: -0.7248, RShoulderRoll: -0.0954, RElbowYaw: 1.0471, RElbowRoll: 0.109, RWristYaw: -0.1628}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3338, AngleY: 0.15}
- name: LyingRight#15
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0802, HeadPitch: 0.036, LShoulderPitch: -0.7553, LShoulderRoll: 0.3439, LElbowYaw: -0.9739, LElbowRoll: -0.094, LWristYaw: 0.1771, LHipYawPitch: -0.0759, LHipRoll: -0.029, LHipPitch: 0.4748, LKneePitch: 0.562, LAnklePitch: -0.0807, LAnkleRoll: 0.1056, RHipRoll: 0.0777, RHipPitch: 0.4852, RKneePitch: 0.5317, RAnklePitch: -0.0279, RAnkleRoll: 0.0788, RShoulderPitch: -0.698, RShoulderRoll: -0.1276, RElbowYaw: 0.9728, RElbowRoll: 0.1279, RWristYaw: -0.152}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3209, AngleY: 0.1381}
- name: LyingRight#16
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0062, HeadPitch: 0.0866, LShoulderPitch: -0.7243, LShoulderRoll: 0.3364, LElbowYaw: -1.06, LElbowRoll: -0.0364, LWristYaw: 0.1427, LHipYawPitch: 0.0069, LHipRoll: -0.1058, LHipPitch: 0.4707, LKneePitch: 0.5476, LAnklePitch: 0.0021, LAnkleRoll: -0.0633, RHipRoll: 0.0904, RHipPitch: 0.485, RKneePitch: 0.5912, RAnklePitch: 0.0003, RAnkleRoll: 0.0732, RShoulderPitch: -0.7337, RShoulderRoll: -0.0818, RElbowYaw: 1.0578, RElbowRoll: 0.0839, RWristYaw: -0.1158}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3381, AngleY: 0.1427}
