# Reference postures of ALRobotPose, recorded from the simulated NAO at rest: each posture,
# then 8 variants set a little off (joints N(0, 0.05), torso N(0, 0.03) rad, seed 100) and settled.
# Regenerate with: python -m services.robotpose.references
references:
- name: StandInit
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0001, HeadPitch: 0.0022, LShoulderPitch: 1.4053, LShoulderRoll: 0.2452, LElbowYaw: -1.3888, LElbowRoll: -0.9952, LWristYaw: -0.0001, LHipYawPitch: -0.0245, LHipRoll: -0.003, LHipPitch: -0.4681, LKneePitch: 0.7012, LAnklePitch: -0.377, LAnkleRoll: 0.0008, RHipRoll: 0.0031, RHipPitch: -0.468, RKneePitch: 0.7011, RAnklePitch: -0.3768, RAnkleRoll: -0.0007, RShoulderPitch: 1.4053, RShoulderRoll: -0.2452, RElbowYaw: 1.3888, RElbowRoll: 0.9952, RWristYaw: 0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.007, AngleY: 0.1844}
- name: StandInit#1
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0579, HeadPitch: 0.0153, LShoulderPitch: 1.4454, LShoulderRoll: 0.2721, LElbowYaw: -1.4369, LElbowRoll: -0.9415, LWristYaw: 0.0349, LHipYawPitch: 0.0235, LHipRoll: 0.0308, LHipPitch: -0.4242, LKneePitch: 0.7973, LAnklePitch: -0.4231, LAnkleRoll: 0.0011, RHipRoll: -0.0403, RHipPitch: -0.4231, RKneePitch: 0.7055, RAnklePitch: -0.3384, RAnkleRoll: 0.056, RShoulderPitch: 1.3117, RShoulderRoll: -0.2941, RElbowYaw: 1.3179, RElbowRoll: 0.9833, RWristYaw: -0.0343}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0469, AngleY: 0.0611}
- name: StandInit#2
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0857, HeadPitch: -0.0192, LShoulderPitch: 1.4199, LShoulderRoll: 0.2472, LElbowYaw: -1.3881, LElbowRoll: -1.0512, LWristYaw: 0.0166, LHipYawPitch: 0.0031, LHipRoll: 0.0144, LHipPitch: -0.4159, LKneePitch: 0.6858, LAnklePitch: -0.3636, LAnkleRoll: -0.0205, RHipRoll: 0.0116, RHipPitch: -0.5103, RKneePitch: 0.6875, RAnklePitch: -0.2685, RAnkleRoll: -0.0093, RShoulderPitch: 1.4119, RShoulderRoll: -0.1921, RElbowYaw: 1.4513, RElbowRoll: 1.0852, RWristYaw: -0.0259}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0089, AngleY: 0.1127}
- name: StandInit#3
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0579, HeadPitch: -0.0458, LShoulderPitch: 1.4612, LShoulderRoll: 0.2827, LElbowYaw: -1.3243, LElbowRoll: -1.0412, LWristYaw: -0.0171, LHipYawPitch: -0.0758, LHipRoll: -0.0917, LHipPitch: -0.4704, LKneePitch: 0.7678, LAnklePitch: -0.3189, LAnkleRoll: -0.0233, RHipRoll: -0.0026, RHipPitch: -0.436, RKneePitch: 0.7803, RAnklePitch: -0.372, RAnkleRoll: -0.0287, RShoulderPitch: 1.4386, RShoulderRoll: -0.2545, RElbowYaw: 1.3612, RElbowRoll: 1.0266, RWristYaw: -0.0106}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.017, AngleY: 0.0991}
- name: StandInit#4
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0361, HeadPitch: -0.0438, LShoulderPitch: 1.384, LShoulderRoll: 0.1539, LElbowYaw: -1.3316, LElbowRoll: -0.9908, LWristYaw: 0.023, LHipYawPitch: -0.1193, LHipRoll: 0.002, LHipPitch: -0.4964, LKneePitch: 0.7437, LAnklePitch: -0.4765, LAnkleRoll: 0.0214, RHipRoll: -0.0361, RHipPitch: -0.4723, RKneePitch: 0.6372, RAnklePitch: -0.3881, RAnkleRoll: 0.0472, RShoulderPitch: 1.468, RShoulderRoll: -0.2365, RElbowYaw: 1.3543, RElbowRoll: 1.0247, RWristYaw: 0.0002}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0444, AngleY: 0.3385}
- name: StandInit#5
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0668, HeadPitch: 0.0096, LShoulderPitch: 1.4187, LShoulderRoll: 0.2947, LElbowYaw: -1.415, LElbowRoll: -1.0204, LWristYaw: 0.0253, LHipYawPitch: -0.0204, LHipRoll: -0.0468, LHipPitch: -0.4769, LKneePitch: 0.7295, LAnklePitch: -0.302, LAnkleRoll: 0.0609, RHipRoll: 0.0659, RHipPitch: -0.4272, RKneePitch: 0.7451, RAnklePitch: -0.3621, RAnkleRoll: -0.0468, RShoulderPitch: 1.3967, RShoulderRoll: -0.2912, RElbowYaw: 1.3048, RElbowRoll: 0.9911, RWristYaw: 0.0131}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0196, AngleY: 0.0848}
- name: StandInit#6
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0774, HeadPitch: 0.054, LShoulderPitch: 1.3994, LShoulderRoll: 0.2476, LElbowYaw: -1.3529, LElbowRoll: -1.0229, LWristYaw: 0.1296, LHipYawPitch: 0.0496, LHipRoll: 0.0545, LHipPitch: -0.4407, LKneePitch: 0.6978, LAnklePitch: -0.3211, LAnkleRoll: -0.0415, RHipRoll: -0.0019, RHipPitch: -0.4072, RKneePitch: 0.7154, RAnklePitch: -0.37, RAnkleRoll: 0.0476, RShoulderPitch: 1.4016, RShoulderRoll: -0.2715, RElbowYaw: 1.3629, RElbowRoll: 1.0676, RWristYaw: 0.0017}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0267, AngleY: 0.0514}
- name: StandInit#7
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0523, HeadPitch: 0.0207, LShoulderPitch: 1.431, LShoulderRoll: 0.3272, LElbowYaw: -1.4234, LElbowRoll: -0.9714, LWristYaw: 0.0647, LHipYawPitch: -0.1541, LHipRoll: 0.0825, LHipPitch: -0.5479, LKneePitch: 0.6309, LAnklePitch: -0.3508, LAnkleRoll: -0.0164, RHipRoll: 0.0319, RHipPitch: -0.4603, RKneePitch: 0.6685, RAnklePitch: -0.4376, RAnkleRoll: 0.0135, RShoulderPitch: 1.3073, RShoulderRoll: -0.254, RElbowYaw: 1.4279, RElbowRoll: 0.9382, RWristYaw: 0.0422}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0149, AngleY: 0.4001}
- name: StandInit#8
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0076, HeadPitch: 0.0307, LShoulderPitch: 1.4362, LShoulderRoll: 0.2337, LElbowYaw: -1.286, LElbowRoll: -0.9194, LWristYaw: 0.0502, LHipYawPitch: 0.0445, LHipRoll: 0.0441, LHipPitch: -0.5578, LKneePitch: 0.8196, LAnklePitch: -0.4815, LAnkleRoll: -0.0031, RHipRoll: 0.0237, RHipPitch: -0.4297, RKneePitch: 0.7162, RAnklePitch: -0.5092, RAnkleRoll: 0.023, RShoulderPitch: 1.4175, RShoulderRoll: -0.3456, RElbowYaw: 1.4639, RElbowRoll: 0.988, RWristYaw: -0.0378}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0355, AngleY: 0.2156}
- name: Stand
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0, HeadPitch: 0.0007, LShoulderPitch: 1.4542, LShoulderRoll: 0.1465, LElbowYaw: -1.1995, LElbowRoll: -0.497, LWristYaw: -0.0001, LHipYawPitch: -0.0096, LHipRoll: -0.0005, LHipPitch: -0.1763, LKneePitch: 0.3022, LAnklePitch: -0.1602, LAnkleRoll: 0.0007, RHipRoll: 0.0005, RHipPitch: -0.1763, RKneePitch: 0.3022, RAnklePitch: -0.1601, RAnkleRoll: -0.0007, RShoulderPitch: 1.4542, RShoulderRoll: -0.1465, RElbowYaw: 1.1995, RElbowRoll: 0.497, RWristYaw: 0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0161, AngleY: 0.0635}
- name: Stand#1
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0198, HeadPitch: -0.0185, LShoulderPitch: 1.4113, LShoulderRoll: 0.0905, LElbowYaw: -1.1591, LElbowRoll: -0.4912, LWristYaw: -0.0379, LHipYawPitch: -0.0282, LHipRoll: -0.0597, LHipPitch: -0.0744, LKneePitch: 0.3047, LAnklePitch: -0.1772, LAnkleRoll: 0.066, RHipRoll: -0.0346, RHipPitch: -0.184, RKneePitch: 0.3442, RAnklePitch: -0.1242, RAnkleRoll: 0.0102, RShoulderPitch: 1.4631, RShoulderRoll: -0.1687, RElbowYaw: 1.1439, RElbowRoll: 0.5336, RWristYaw: -0.014}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.023, AngleY: -0.0083}
- name: Stand#2
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0201, HeadPitch: -0.0583, LShoulderPitch: 1.418, LShoulderRoll: 0.0756, LElbowYaw: -1.2614, LElbowRoll: -0.4825, LWristYaw: -0.0262, LHipYawPitch: -0.0484, LHipRoll: -0.0576, LHipPitch: -0.0976, LKneePitch: 0.2936, LAnklePitch: -0.1281, LAnkleRoll: 0.0131, RHipRoll: 0.0375, RHipPitch: -0.1772, RKneePitch: 0.3732, RAnklePitch: -0.1281, RAnkleRoll: -0.0665, RShoulderPitch: 1.4465, RShoulderRoll: -0.1547, RElbowYaw: 1.1932, RElbowRoll: 0.432, RWristYaw: -0.0868}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0053, AngleY: -0.0143}
- name: Stand#3
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0626, HeadPitch: 0.0939, LShoulderPitch: 1.4826, LShoulderRoll: 0.1203, LElbowYaw: -1.0994, LElbowRoll: -0.5762, LWristYaw: -0.0534, LHipYawPitch: -0.0762, LHipRoll: 0.0484, LHipPitch: -0.2342, LKneePitch: 0.3158, LAnklePitch: -0.1736, LAnkleRoll: -0.0479, RHipRoll: -0.0505, RHipPitch: -0.1337, RKneePitch: 0.2496, RAnklePitch: -0.2091, RAnkleRoll: 0.052, RShoulderPitch: 1.4264, RShoulderRoll: -0.0558, RElbowYaw: 1.2674, RElbowRoll: 0.4131, RWristYaw: 0.0061}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0096, AngleY: 0.1696}
- name: Stand#4
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0293, HeadPitch: -0.0308, LShoulderPitch: 1.4406, LShoulderRoll: 0.1342, LElbowYaw: -1.2465, LElbowRoll: -0.4863, LWristYaw: -0.0285, LHipYawPitch: -0.0638, LHipRoll: 0.0523, LHipPitch: -0.1616, LKneePitch: 0.2529, LAnklePitch: -0.2286, LAnkleRoll: -0.0463, RHipRoll: -0.0465, RHipPitch: -0.15, RKneePitch: 0.2545, RAnklePitch: -0.237, RAnkleRoll: 0.0335, RShoulderPitch: 1.4228, RShoulderRoll: -0.1438, RElbowYaw: 1.2889, RElbowRoll: 0.4947, RWristYaw: -0.0316}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0086, AngleY: 0.2041}
- name: Stand#5
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0098, HeadPitch: 0.0223, LShoulderPitch: 1.3704, LShoulderRoll: 0.1264, LElbowYaw: -1.196, LElbowRoll: -0.4724, LWristYaw: 0.0117, LHipYawPitch: -0.0392, LHipRoll: 0.0402, LHipPitch: -0.1716, LKneePitch: 0.1984, LAnklePitch: -0.2254, LAnkleRoll: -0.0309, RHipRoll: -0.0504, RHipPitch: -0.2721, RKneePitch: 0.2763, RAnklePitch: -0.1979, RAnkleRoll: 0.0423, RShoulderPitch: 1.4855, RShoulderRoll: -0.1447, RElbowYaw: 1.1592, RElbowRoll: 0.5607, RWristYaw: 0.0514}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0078, AngleY: 0.2483}
- name: Stand#6
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0078, HeadPitch: 0.0118, LShoulderPitch: 1.4749, LShoulderRoll: 0.0585, LElbowYaw: -1.2043, LElbowRoll: -0.5105, LWristYaw: 0.0219, LHipYawPitch: 0.0272, LHipRoll: -0.0111, LHipPitch: -0.1683, LKneePitch: 0.2733, LAnklePitch: -0.0969, LAnkleRoll: -0.0077, RHipRoll: 0.0492, RHipPitch: -0.1202, RKneePitch: 0.297, RAnklePitch: -0.055, RAnkleRoll: 0.0124, RShoulderPitch: 1.4625, RShoulderRoll: -0.1887, RElbowYaw: 1.157, RElbowRoll: 0.5451, RWristYaw: -0.0965}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0171, AngleY: -0.1202}
- name: Stand#7
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0048, HeadPitch: 0.0148, LShoulderPitch: 1.5065, LShoulderRoll: 0.1218, LElbowYaw: -1.2248, LElbowRoll: -0.5005, LWristYaw: 0.0375, LHipYawPitch: -0.0852, LHipRoll: 0.0822, LHipPitch: -0.1837, LKneePitch: 0.2831, LAnklePitch: -0.1615, LAnkleRoll: -0.0785, RHipRoll: -0.0002, RHipPitch: -0.1682, RKneePitch: 0.3178, RAnklePitch: -0.2083, RAnkleRoll: 0.001, RShoulderPitch: 1.477, RShoulderRoll: -0.2389, RElbowYaw: 1.1919, RElbowRoll: 0.5517, RWristYaw: 0.0845}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0101, AngleY: 0.1433}
- name: Stand#8
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0516, HeadPitch: 0.0575, LShoulderPitch: 1.4244, LShoulderRoll: 0.1726, LElbowYaw: -1.2185, LElbowRoll: -0.4992, LWristYaw: -0.0103, LHipYawPitch: -0.0901, LHipRoll: 0.0372, LHipPitch: -0.2317, LKneePitch: 0.3501, LAnklePitch: -0.3136, LAnkleRoll: -0.0215, RHipRoll: 0.045, RHipPitch: -0.2956, RKneePitch: 0.2851, RAnklePitch: -0.1802, RAnkleRoll: 0.0028, RShoulderPitch: 1.4309, RShoulderRoll: -0.1863, RElbowYaw: 1.2076, RElbowRoll: 0.5249, RWristYaw: 0.048}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0306, AngleY: 0.283}
- name: StandZero
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0, HeadPitch: 0.0017, LShoulderPitch: 0.0179, LShoulderRoll: -0.0002, LElbowYaw: 0.0002, LElbowRoll: -0.0349, LWristYaw: 0.0001, LHipYawPitch: -0.0374, LHipRoll: -0.0029, LHipPitch: -0.0269, LKneePitch: -0.0312, LAnklePitch: -0.0343, LAnkleRoll: 0.0005, RHipRoll: 0.0029, RHipPitch: -0.0269, RKneePitch: -0.0311, RAnklePitch: -0.0342, RAnkleRoll: -0.0005, RShoulderPitch: 0.0179, RShoulderRoll: 0.0002, RElbowYaw: -0.0002, RElbowRoll: 0.0349, RWristYaw: -0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0102, AngleY: 0.1425}
- name: StandZero#1
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0349, HeadPitch: -0.0691, LShoulderPitch: -0.0195, LShoulderRoll: -0.0343, LElbowYaw: -0.002, LElbowRoll: -0.0349, LWristYaw: 0.0982, LHipYawPitch: -0.0168, LHipRoll: 0.0342, LHipPitch: -0.0445, LKneePitch: -0.0883, LAnklePitch: -0.0567, LAnkleRoll: -0.038, RHipRoll: 0.0647, RHipPitch: -0.0004, RKneePitch: -0.0572, RAnklePitch: -0.1275, RAnkleRoll: -0.0384, RShoulderPitch: -0.0132, RShoulderRoll: -0.0373, RElbowYaw: 0.0216, RElbowRoll: 0.089, RWristYaw: 0.1042}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0014, AngleY: 0.2242}
- name: StandZero#2
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0177, HeadPitch: -0.0302, LShoulderPitch: 0.0863, LShoulderRoll: 0.028, LElbowYaw: 0.0073, LElbowRoll: -0.035, LWristYaw: -0.0204, LHipYawPitch: -0.047, LHipRoll: 0.0413, LHipPitch: 0.0351, LKneePitch: -0.0173, LAnklePitch: -0.1089, LAnkleRoll: 0.0973, RHipRoll: 0.0413, RHipPitch: -0.0802, RKneePitch: -0.0035, RAnklePitch: -0.0047, RAnkleRoll: 0.0038, RShoulderPitch: 0.0825, RShoulderRoll: -0.0811, RElbowYaw: 0.0667, RElbowRoll: 0.0348, RWristYaw: -0.0191}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0049, AngleY: 0.1476}
- name: StandZero#3
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0163, HeadPitch: -0.0126, LShoulderPitch: 0.0535, LShoulderRoll: 0.1493, LElbowYaw: 0.0405, LElbowRoll: -0.0352, LWristYaw: 0.0676, LHipYawPitch: 0.0221, LHipRoll: -0.0592, LHipPitch: 0.0488, LKneePitch: -0.0925, LAnklePitch: -0.0019, LAnkleRoll: 0.0761, RHipRoll: -0.0143, RHipPitch: -0.0531, RKneePitch: 0.0562, RAnklePitch: -0.0486, RAnkleRoll: 0.0155, RShoulderPitch: 0.0426, RShoulderRoll: 0.0535, RElbowYaw: 0.0389, RElbowRoll: 0.0349, RWristYaw: -0.0983}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0262, AngleY: 0.0541}
- name: StandZero#4
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0327, HeadPitch: -0.029, LShoulderPitch: 0.0177, LShoulderRoll: 0.0693, LElbowYaw: -0.0738, LElbowRoll: -0.0348, LWristYaw: -0.078, LHipYawPitch: 0.0346, LHipRoll: -0.0034, LHipPitch: -0.0426, LKneePitch: -0.0787, LAnklePitch: 0.0127, LAnkleRoll: 0.0093, RHipRoll: 0.0627, RHipPitch: -0.1022, RKneePitch: -0.0172, RAnklePitch: 0.0171, RAnkleRoll: -0.0512, RShoulderPitch: 0.0617, RShoulderRoll: 0.0768, RElbowYaw: -0.0682, RElbowRoll: 0.0352, RWristYaw: -0.063}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0167, AngleY: 0.1055}
- name: StandZero#5
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0702, HeadPitch: 0.002, LShoulderPitch: 0.1523, LShoulderRoll: -0.0309, LElbowYaw: 0.0324, LElbowRoll: -0.0351, LWristYaw: -0.0246, LHipYawPitch: 0.0184, LHipRoll: 0.0028, LHipPitch: -0.0372, LKneePitch: -0.0503, LAnklePitch: 0.0281, LAnkleRoll: -0.0033, RHipRoll: -0.0339, RHipPitch: 0.0073, RKneePitch: 0.0136, RAnklePitch: -0.0809, RAnkleRoll: 0.0326, RShoulderPitch: -0.0425, RShoulderRoll: -0.0907, RElbowYaw: -0.0165, RElbowRoll: 0.035, RWristYaw: 0.0486}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0113, AngleY: 0.0696}
- name: StandZero#6
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0522, HeadPitch: -0.0001, LShoulderPitch: 0.075, LShoulderRoll: 0.0333, LElbowYaw: -0.0743, LElbowRoll: -0.0394, LWristYaw: 0.0452, LHipYawPitch: -0.157, LHipRoll: 0.0459, LHipPitch: -0.0392, LKneePitch: -0.0765, LAnklePitch: 0.0827, LAnkleRoll: -0.0352, RHipRoll: 0.0283, RHipPitch: -0.0373, RKneePitch: 0.0068, RAnklePitch: 0.0002, RAnkleRoll: -0.0826, RShoulderPitch: 0.077, RShoulderRoll: 0.0557, RElbowYaw: 0.0474, RElbowRoll: 0.0349, RWristYaw: -0.0759}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0324, AngleY: 0.1686}
- name: StandZero#7
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.053, HeadPitch: 0.0027, LShoulderPitch: 0.0519, LShoulderRoll: -0.0499, LElbowYaw: -0.0528, LElbowRoll: -0.0349, LWristYaw: 0.0524, LHipYawPitch: -0.0434, LHipRoll: 0.0233, LHipPitch: -0.0073, LKneePitch: 0.0626, LAnklePitch: 0.0097, LAnkleRoll: -0.0674, RHipRoll: 0.063, RHipPitch: 0.0496, RKneePitch: 0.0483, RAnklePitch: -0.0325, RAnkleRoll: -0.0709, RShoulderPitch: 0.0542, RShoulderRoll: -0.0062, RElbowYaw: -0.0124, RElbowRoll: 0.0349, RWristYaw: 0.0173}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0087, AngleY: -0.0125}
- name: StandZero#8
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0986, HeadPitch: -0.0029, LShoulderPitch: 0.0802, LShoulderRoll: 0.0109, LElbowYaw: 0.0213, LElbowRoll: -0.035, LWristYaw: 0.1125, LHipYawPitch: -0.0109, LHipRoll: 0.0181, LHipPitch: -0.0248, LKneePitch: -0.0617, LAnklePitch: 0.023, LAnkleRoll: -0.0256, RHipRoll: 0.0155, RHipPitch: 0.0115, RKneePitch: -0.0753, RAnklePitch: -0.0013, RAnkleRoll: -0.0145, RShoulderPitch: -0.0629, RShoulderRoll: -0.1068, RElbowYaw: 0.0173, RElbowRoll: 0.0349, RWristYaw: 0.042}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0109, AngleY: 0.0952}
- name: Crouch
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0, HeadPitch: -0.0005, LShoulderPitch: 0.9137, LShoulderRoll: 0.0987, LElbowYaw: -1.1985, LElbowRoll: -0.9942, LWristYaw: -0.0002, LHipYawPitch: -0.0109, LHipRoll: 0.0001, LHipPitch: -0.8557, LKneePitch: 2.116, LAnklePitch: -1.1911, LAnkleRoll: 0.0013, RHipRoll: 0.0003, RHipPitch: -0.858, RKneePitch: 2.1158, RAnklePitch: -1.1885, RAnkleRoll: -0.0008, RShoulderPitch: 0.9137, RShoulderRoll: -0.0987, RElbowYaw: 1.1985, RElbowRoll: 0.9942, RWristYaw: 0.0002}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0241, AngleY: -0.0376}
- name: Crouch#1
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0058, HeadPitch: 0.0234, LShoulderPitch: 1.0098, LShoulderRoll: 0.0972, LElbowYaw: -1.2073, LElbowRoll: -1.0156, LWristYaw: -0.0726, LHipYawPitch: -0.0221, LHipRoll: -0.0512, LHipPitch: -0.9035, LKneePitch: 2.069, LAnklePitch: -1.1619, LAnkleRoll: 0.0247, RHipRoll: -0.0552, RHipPitch: -0.8966, RKneePitch: 2.0931, RAnklePitch: -1.1911, RAnkleRoll: 0.0582, RShoulderPitch: 0.7733, RShoulderRoll: -0.0354, RElbowYaw: 1.258, RElbowRoll: 0.9713, RWristYaw: 0.0074}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0002, AngleY: 0.0341}
- name: Crouch#2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.1035, HeadPitch: -0.0355, LShoulderPitch: 0.9776, LShoulderRoll: 0.0495, LElbowYaw: -1.1366, LElbowRoll: -1.016, LWristYaw: 0.0368, LHipYawPitch: -0.0351, LHipRoll: -0.0161, LHipPitch: -0.8464, LKneePitch: 2.0466, LAnklePitch: -1.1467, LAnkleRoll: -0.0893, RHipRoll: -0.0545, RHipPitch: -0.8699, RKneePitch: 2.1155, RAnklePitch: -1.1919, RAnkleRoll: -0.0191, RShoulderPitch: 0.9278, RShoulderRoll: -0.0762, RElbowYaw: 1.2435, RElbowRoll: 0.9702, RWristYaw: 0.0596}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0512, AngleY: -0.0108}
- name: Crouch#3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.1128, HeadPitch: 0.0117, LShoulderPitch: 0.9508, LShoulderRoll: 0.1204, LElbowYaw: -1.1829, LElbowRoll: -0.8946, LWristYaw: 0.0035, LHipYawPitch: -0.0942, LHipRoll: -0.0225, LHipPitch: -0.8659, LKneePitch: 2.114, LAnklePitch: -1.1947, LAnkleRoll: 0.0579, RHipRoll: 0.067, RHipPitch: -0.8344, RKneePitch: 2.0788, RAnklePitch: -1.1878, RAnkleRoll: -0.0309, RShoulderPitch: 0.8969, RShoulderRoll: -0.06, RElbowYaw: 1.11, RElbowRoll: 0.9873, RWristYaw: 0.0802}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0501, AngleY: 0.0378}
- name: Crouch#4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0018, HeadPitch: -0.0837, LShoulderPitch: 0.8675, LShoulderRoll: 0.1666, LElbowYaw: -1.2324, LElbowRoll: -0.9899, LWristYaw: -0.0036, LHipYawPitch: -0.0708, LHipRoll: 0.0568, LHipPitch: -0.8579, LKneePitch: 2.1133, LAnklePitch: -1.1971, LAnkleRoll: -0.044, RHipRoll: 0.0275, RHipPitch: -0.9211, RKneePitch: 2.1182, RAnklePitch: -1.1447, RAnkleRoll: 0.0006, RShoulderPitch: 0.9136, RShoulderRoll: -0.1475, RElbowYaw: 1.1556, RElbowRoll: 0.9873, RWristYaw: 0.0227}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0294, AngleY: 0.0184}
- name: Crouch#5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0276, HeadPitch: -0.0409, LShoulderPitch: 0.9584, LShoulderRoll: 0.1248, LElbowYaw: -1.1065, LElbowRoll: -0.9442, LWristYaw: 0.0031, LHipYawPitch: -0.0596, LHipRoll: 0.0594, LHipPitch: -0.8459, LKneePitch: 2.1208, LAnklePitch: -1.092, LAnkleRoll: 0.0191, RHipRoll: -0.0195, RHipPitch: -0.8356, RKneePitch: 2.1135, RAnklePitch: -1.0845, RAnkleRoll: -0.0117, RShoulderPitch: 0.8339, RShoulderRoll: -0.1569, RElbowYaw: 1.1555, RElbowRoll: 0.9752, RWristYaw: 0.0163}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.016, AngleY: -0.1264}
- name: Crouch#6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.037, HeadPitch: 0.0145, LShoulderPitch: 0.8899, LShoulderRoll: 0.1463, LElbowYaw: -1.2146, LElbowRoll: -1.0239, LWristYaw: 0.0611, LHipYawPitch: 0.0579, LHipRoll: 0.0426, LHipPitch: -0.8923, LKneePitch: 2.121, LAnklePitch: -1.1273, LAnkleRoll: -0.0301, RHipRoll: -0.0169, RHipPitch: -0.8223, RKneePitch: 2.1128, RAnklePitch: -1.1869, RAnkleRoll: 0.0377, RShoulderPitch: 1.0116, RShoulderRoll: -0.0212, RElbowYaw: 1.1553, RElbowRoll: 0.9137, RWristYaw: 0.0848}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0348, AngleY: -0.1193}
- name: Crouch#7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0803, HeadPitch: 0.0764, LShoulderPitch: 0.8894, LShoulderRoll: 0.0593, LElbowYaw: -1.2085, LElbowRoll: -0.9885, LWristYaw: -0.0787, LHipYawPitch: -0.0837, LHipRoll: -0.0389, LHipPitch: -0.8935, LKneePitch: 2.0711, LAnklePitch: -1.1361, LAnkleRoll: 0.0232, RHipRoll: 0.0184, RHipPitch: -0.9342, RKneePitch: 2.1155, RAnklePitch: -1.1471, RAnkleRoll: -0.0102, RShoulderPitch: 0.9299, RShoulderRoll: -0.0694, RElbowYaw: 1.2757, RElbowRoll: 1.0485, RWristYaw: -0.0259}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0084, AngleY: 0.0426}
- name: Crouch#8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0107, HeadPitch: 0.0163, LShoulderPitch: 0.9134, LShoulderRoll: 0.0898, LElbowYaw: -1.1849, LElbowRoll: -0.9772, LWristYaw: -0.1222, LHipYawPitch: -0.0125, LHipRoll: -0.0288, LHipPitch: -0.8316, LKneePitch: 2.1099, LAnklePitch: -1.1977, LAnkleRoll: 0.0435, RHipRoll: 0.0064, RHipPitch: -0.9081, RKneePitch: 2.1182, RAnklePitch: -1.1547, RAnkleRoll: 0.0469, RShoulderPitch: 0.9511, RShoulderRoll: -0.1106, RElbowYaw: 1.1932, RElbowRoll: 0.9889, RWristYaw: -0.0257}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.043, AngleY: -0.0429}
- name: Frog
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0001, HeadPitch: 0.0028, LShoulderPitch: 0.8965, LShoulderRoll: 0.7898, LElbowYaw: -1.4863, LElbowRoll: -0.4631, LWristYaw: -0.0001, LHipYawPitch: -0.3373, LHipRoll: -0.38, LHipPitch: -1.194, LKneePitch: 2.1151, LAnklePitch: -0.8617, LAnkleRoll: 0.3523, RHipRoll: 0.38, RHipPitch: -1.1933, RKneePitch: 2.115, RAnklePitch: -0.862, RAnkleRoll: -0.3521, RShoulderPitch: 0.8965, RShoulderRoll: -0.7898, RElbowYaw: 1.4863, RElbowRoll: 0.4631, RWristYaw: 0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0032, AngleY: 0.2347}
- name: Frog#1
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0355, HeadPitch: -0.0345, LShoulderPitch: 0.9344, LShoulderRoll: 0.7493, LElbowYaw: -1.3981, LElbowRoll: -0.5113, LWristYaw: 0.1327, LHipYawPitch: -0.3013, LHipRoll: -0.3798, LHipPitch: -1.1731, LKneePitch: 2.1145, LAnklePitch: -0.898, LAnkleRoll: 0.2872, RHipRoll: 0.3801, RHipPitch: -1.1977, RKneePitch: 2.1152, RAnklePitch: -0.8619, RAnkleRoll: -0.3404, RShoulderPitch: 0.9432, RShoulderRoll: -0.8049, RElbowYaw: 1.504, RElbowRoll: 0.5252, RWristYaw: -0.0074}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0018, AngleY: 0.2014}
- name: Frog#2
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.0049, HeadPitch: -0.0105, LShoulderPitch: 0.9584, LShoulderRoll: 0.7756, LElbowYaw: -1.5422, LElbowRoll: -0.4481, LWristYaw: -0.0248, LHipYawPitch: -0.2511, LHipRoll: -0.3801, LHipPitch: -1.1822, LKneePitch: 2.1149, LAnklePitch: -0.8092, LAnkleRoll: 0.3543, RHipRoll: 0.3801, RHipPitch: -1.0276, RKneePitch: 2.0782, RAnklePitch: -0.8608, RAnkleRoll: -0.2991, RShoulderPitch: 0.9595, RShoulderRoll: -0.7946, RElbowYaw: 1.5028, RElbowRoll: 0.4521, RWristYaw: 0.1044}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.1049, AngleY: 0.0612}
- name: Frog#3
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0011, HeadPitch: 0.0711, LShoulderPitch: 0.965, LShoulderRoll: 0.7828, LElbowYaw: -1.4514, LElbowRoll: -0.464, LWristYaw: -0.0718, LHipYawPitch: -0.3097, LHipRoll: -0.3799, LHipPitch: -1.1659, LKneePitch: 2.1171, LAnklePitch: -0.8887, LAnkleRoll: 0.2861, RHipRoll: 0.3798, RHipPitch: -1.17, RKneePitch: 2.1139, RAnklePitch: -0.8551, RAnkleRoll: -0.3424, RShoulderPitch: 0.9054, RShoulderRoll: -0.8022, RElbowYaw: 1.5496, RElbowRoll: 0.4379, RWristYaw: -0.0631}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.01, AngleY: 0.1847}
- name: Frog#4
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0877, HeadPitch: 0.0768, LShoulderPitch: 0.9444, LShoulderRoll: 0.804, LElbowYaw: -1.5178, LElbowRoll: -0.5074, LWristYaw: -0.0078, LHipYawPitch: -0.3579, LHipRoll: -0.3799, LHipPitch: -1.1655, LKneePitch: 2.1142, LAnklePitch: -0.8564, LAnkleRoll: 0.3451, RHipRoll: 0.3801, RHipPitch: -1.1953, RKneePitch: 2.1167, RAnklePitch: -0.8406, RAnkleRoll: -0.3491, RShoulderPitch: 1.0156, RShoulderRoll: -0.7834, RElbowYaw: 1.503, RElbowRoll: 0.4534, RWristYaw: 0.0499}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0071, AngleY: 0.2205}
- name: Frog#5
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0159, HeadPitch: 0.0083, LShoulderPitch: 0.9113, LShoulderRoll: 0.698, LElbowYaw: -1.4261, LElbowRoll: -0.4225, LWristYaw: -0.0242, LHipYawPitch: -0.3077, LHipRoll: -0.3797, LHipPitch: -1.1646, LKneePitch: 2.1172, LAnklePitch: -0.8942, LAnkleRoll: 0.3219, RHipRoll: 0.3806, RHipPitch: -1.2044, RKneePitch: 2.1138, RAnklePitch: -0.7867, RAnkleRoll: -0.3839, RShoulderPitch: 0.9327, RShoulderRoll: -0.8101, RElbowYaw: 1.5041, RElbowRoll: 0.4543, RWristYaw: -0.0171}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0022, AngleY: 0.1583}
- name: Frog#6
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0533, HeadPitch: -0.0294, LShoulderPitch: 0.7833, LShoulderRoll: 0.7734, LElbowYaw: -1.5325, LElbowRoll: -0.4792, LWristYaw: -0.0443, LHipYawPitch: -0.2877, LHipRoll: -0.3802, LHipPitch: -1.2043, LKneePitch: 2.1159, LAnklePitch: -0.9215, LAnkleRoll: 0.3525, RHipRoll: 0.3799, RHipPitch: -1.2333, RKneePitch: 2.1142, RAnklePitch: -0.8996, RAnkleRoll: -0.3167, RShoulderPitch: 0.923, RShoulderRoll: -0.7187, RElbowYaw: 1.4759, RElbowRoll: 0.3993, RWristYaw: -0.0569}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0028, AngleY: 0.2619}
- name: Frog#7
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0721, HeadPitch: -0.0925, LShoulderPitch: 0.9282, LShoulderRoll: 0.8257, LElbowYaw: -1.5568, LElbowRoll: -0.5456, LWristYaw: 0.0476, LHipYawPitch: -0.2623, LHipRoll: -0.3803, LHipPitch: -1.1949, LKneePitch: 2.1135, LAnklePitch: -0.866, LAnkleRoll: 0.4218, RHipRoll: 0.3805, RHipPitch: -1.1858, RKneePitch: 2.0683, RAnklePitch: -0.8535, RAnkleRoll: -0.3834, RShoulderPitch: 0.9485, RShoulderRoll: -0.8598, RElbowYaw: 1.4789, RElbowRoll: 0.4656, RWristYaw: 0.0291}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.063, AngleY: 0.1937}
- name: Frog#8
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0081, HeadPitch: 0.0027, LShoulderPitch: 0.8657, LShoulderRoll: 0.7856, LElbowYaw: -1.5152, LElbowRoll: -0.4075, LWristYaw: 0.0202, LHipYawPitch: -0.3164, LHipRoll: -0.3798, LHipPitch: -1.1298, LKneePitch: 2.1151, LAnklePitch: -0.8221, LAnkleRoll: 0.3252, RHipRoll: 0.3802, RHipPitch: -1.2186, RKneePitch: 2.1147, RAnklePitch: -0.756, RAnkleRoll: -0.3375, RShoulderPitch: 0.9687, RShoulderRoll: -0.8349, RElbowYaw: 1.5037, RElbowRoll: 0.4358, RWristYaw: 0.0161}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: 0.0183, AngleY: 0.1152}
- name: Knee
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.0, HeadPitch: -0.0006, LShoulderPitch: 2.063, LShoulderRoll: 0.1744, LElbowYaw: -0.6373, LElbowRoll: -0.2509, LWristYaw: -0.146, LHipYawPitch: 0.0153, LHipRoll: -0.0099, LHipPitch: 0.1067, LKneePitch: 1.6186, LAnklePitch: 0.8174, LAnkleRoll: 0.0002, RHipRoll: 0.0098, RHipPitch: 0.1065, RKneePitch: 1.6186, RAnklePitch: 0.8174, RAnkleRoll: -0.0002, RShoulderPitch: 2.063, RShoulderRoll: -0.1744, RElbowYaw: 0.6373, RElbowRoll: 0.2509, RWristYaw: 0.146}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0243, AngleY: -0.0467}
- name: Knee#1
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0408, HeadPitch: 0.038, LShoulderPitch: 2.0782, LShoulderRoll: 0.1671, LElbowYaw: -0.6575, LElbowRoll: -0.2945, LWristYaw: -0.1378, LHipYawPitch: -0.06, LHipRoll: -0.0244, LHipPitch: 0.114, LKneePitch: 1.5823, LAnklePitch: 0.7578, LAnkleRoll: 0.0364, RHipRoll: -0.0744, RHipPitch: 0.0788, RKneePitch: 1.6185, RAnklePitch: 0.7852, RAnkleRoll: 0.0186, RShoulderPitch: 2.0691, RShoulderRoll: -0.1586, RElbowYaw: 0.6179, RElbowRoll: 0.2241, RWristYaw: 0.1947}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0242, AngleY: 0.0367}
- name: Knee#2
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.0158, HeadPitch: 0.0742, LShoulderPitch: 2.0782, LShoulderRoll: 0.1641, LElbowYaw: -0.6412, LElbowRoll: -0.2906, LWristYaw: -0.1066, LHipYawPitch: -0.0347, LHipRoll: -0.0379, LHipPitch: 0.0455, LKneePitch: 1.6345, LAnklePitch: 0.9125, LAnkleRoll: -0.0194, RHipRoll: -0.0148, RHipPitch: 0.0964, RKneePitch: 1.6172, RAnklePitch: 0.93, RAnkleRoll: 0.0625, RShoulderPitch: 2.0754, RShoulderRoll: -0.2208, RElbowYaw: 0.7047, RElbowRoll: 0.2777, RWristYaw: 0.1139}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0171, AngleY: 0.0302}
- name: Knee#3
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.0807, HeadPitch: 0.0207, LShoulderPitch: 2.0781, LShoulderRoll: 0.2105, LElbowYaw: -0.5324, LElbowRoll: -0.2935, LWristYaw: -0.0766, LHipYawPitch: -0.0422, LHipRoll: -0.0128, LHipPitch: 0.1266, LKneePitch: 1.6592, LAnklePitch: 0.7761, LAnkleRoll: 0.0608, RHipRoll: 0.1401, RHipPitch: 0.0527, RKneePitch: 1.6618, RAnklePitch: 0.7951, RAnkleRoll: -0.0173, RShoulderPitch: 2.0633, RShoulderRoll: -0.1994, RElbowYaw: 0.6625, RElbowRoll: 0.2575, RWristYaw: 0.0967}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0042, AngleY: 0.0039}
- name: Knee#4
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0885, HeadPitch: -0.0115, LShoulderPitch: 2.0648, LShoulderRoll: 0.1609, LElbowYaw: -0.6505, LElbowRoll: -0.1876, LWristYaw: -0.1736, LHipYawPitch: -0.013, LHipRoll: -0.0354, LHipPitch: 0.0827, LKneePitch: 1.5774, LAnklePitch: 0.8239, LAnkleRoll: 0.0559, RHipRoll: 0.0152, RHipPitch: 0.0765, RKneePitch: 1.5844, RAnklePitch: 0.7444, RAnkleRoll: 0.0934, RShoulderPitch: 2.0496, RShoulderRoll: -0.2209, RElbowYaw: 0.64, RElbowRoll: 0.2412, RWristYaw: 0.204}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0207, AngleY: 0.0396}
- name: Knee#5
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.024, HeadPitch: 0.0654, LShoulderPitch: 2.0479, LShoulderRoll: 0.1902, LElbowYaw: -0.5642, LElbowRoll: -0.2153, LWristYaw: -0.1552, LHipYawPitch: 0.0291, LHipRoll: 0.1373, LHipPitch: 0.0957, LKneePitch: 1.6398, LAnklePitch: 0.7683, LAnkleRoll: 0.0306, RHipRoll: 0.0581, RHipPitch: 0.073, RKneePitch: 1.6627, RAnklePitch: 0.8238, RAnkleRoll: 0.0204, RShoulderPitch: 2.0793, RShoulderRoll: -0.132, RElbowYaw: 0.5978, RElbowRoll: 0.1617, RWristYaw: 0.1434}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0222, AngleY: -0.0672}
- name: Knee#6
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0452, HeadPitch: 0.0759, LShoulderPitch: 2.0764, LShoulderRoll: 0.1133, LElbowYaw: -0.7168, LElbowRoll: -0.1694, LWristYaw: -0.1503, LHipYawPitch: -0.0498, LHipRoll: 0.046, LHipPitch: 0.0999, LKneePitch: 1.6242, LAnklePitch: 0.8191, LAnkleRoll: 0.0066, RHipRoll: 0.0503, RHipPitch: 0.0015, RKneePitch: 1.6029, RAnklePitch: 0.8534, RAnkleRoll: 0.0524, RShoulderPitch: 2.0441, RShoulderRoll: -0.1773, RElbowYaw: 0.5988, RElbowRoll: 0.167, RWristYaw: 0.1187}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0266, AngleY: 0.1227}
- name: Knee#7
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0392, HeadPitch: 0.0116, LShoulderPitch: 2.0751, LShoulderRoll: 0.262, LElbowYaw: -0.6157, LElbowRoll: -0.281, LWristYaw: -0.2271, LHipYawPitch: 0.0049, LHipRoll: 0.0531, LHipPitch: 0.1344, LKneePitch: 1.5783, LAnklePitch: 0.8242, LAnkleRoll: 0.0278, RHipRoll: 0.0147, RHipPitch: 0.0959, RKneePitch: 1.6172, RAnklePitch: 0.867, RAnkleRoll: -0.1222, RShoulderPitch: 1.9314, RShoulderRoll: -0.123, RElbowYaw: 0.6158, RElbowRoll: 0.3059, RWristYaw: 0.2199}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0224, AngleY: -0.0273}
- name: Knee#8
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0384, HeadPitch: -0.004, LShoulderPitch: 2.0214, LShoulderRoll: 0.1322, LElbowYaw: -0.6053, LElbowRoll: -0.3417, LWristYaw: -0.0801, LHipYawPitch: 0.016, LHipRoll: 0.0283, LHipPitch: 0.0769, LKneePitch: 1.5584, LAnklePitch: 0.6908, LAnkleRoll: -0.0338, RHipRoll: 0.0216, RHipPitch: 0.1041, RKneePitch: 1.5426, RAnklePitch: 0.7823, RAnkleRoll: 0.0494, RShoulderPitch: 1.9937, RShoulderRoll: -0.2354, RElbowYaw: 0.7148, RElbowRoll: 0.281, RWristYaw: 0.1908}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0085, AngleY: 0.0418}
- name: Sit
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0, HeadPitch: -0.0005, LShoulderPitch: 1.0275, LShoulderRoll: -0.2063, LElbowYaw: -0.1339, LElbowRoll: -0.0383, LWristYaw: -0.0, LHipYawPitch: -0.0049, LHipRoll: 0.6492, LHipPitch: -1.5336, LKneePitch: -0.0111, LAnklePitch: 0.4507, LAnkleRoll: 0.0031, RHipRoll: -0.6491, RHipPitch: -1.5336, RKneePitch: -0.0111, RAnklePitch: 0.4507, RAnkleRoll: -0.003, RShoulderPitch: 1.0275, RShoulderRoll: 0.2063, RElbowYaw: 0.1339, RElbowRoll: 0.0383, RWristYaw: 0.0}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0236, AngleY: -0.0376}
- name: Sit#1
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0103, HeadPitch: 0.0131, LShoulderPitch: 1.0838, LShoulderRoll: -0.1261, LElbowYaw: -0.1545, LElbowRoll: -0.0348, LWristYaw: -0.034, LHipYawPitch: -0.0285, LHipRoll: 0.6287, LHipPitch: -1.5352, LKneePitch: -0.0631, LAnklePitch: 0.5681, LAnkleRoll: -0.0477, RHipRoll: -0.6783, RHipPitch: -1.5192, RKneePitch: -0.0887, RAnklePitch: 0.5502, RAnkleRoll: 0.0248, RShoulderPitch: 0.9595, RShoulderRoll: 0.207, RElbowYaw: 0.1718, RElbowRoll: 0.0346, RWristYaw: 0.0699}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0146, AngleY: -0.0102}
- name: Sit#2
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0746, HeadPitch: -0.0172, LShoulderPitch: 1.086, LShoulderRoll: -0.2051, LElbowYaw: -0.1621, LElbowRoll: -0.09, LWristYaw: -0.0352, LHipYawPitch: 0.0578, LHipRoll: 0.6394, LHipPitch: -1.537, LKneePitch: 0.0363, LAnklePitch: 0.4478, LAnkleRoll: 0.0863, RHipRoll: -0.6347, RHipPitch: -1.5192, RKneePitch: -0.0309, RAnklePitch: 0.4983, RAnkleRoll: 0.0372, RShoulderPitch: 1.0226, RShoulderRoll: 0.2429, RElbowYaw: 0.1362, RElbowRoll: 0.0346, RWristYaw: 0.0271}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0265, AngleY: -0.0925}
- name: Sit#3
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0242, HeadPitch: 0.0861, LShoulderPitch: 1.0342, LShoulderRoll: -0.2632, LElbowYaw: -0.1428, LElbowRoll: -0.0346, LWristYaw: -0.0189, LHipYawPitch: -0.0526, LHipRoll: 0.6561, LHipPitch: -1.5148, LKneePitch: 0.008, LAnklePitch: 0.4225, LAnkleRoll: -0.0072, RHipRoll: -0.6103, RHipPitch: -1.5364, RKneePitch: 0.0171, RAnklePitch: 0.6109, RAnkleRoll: 0.0126, RShoulderPitch: 1.0394, RShoulderRoll: 0.2147, RElbowYaw: 0.0838, RElbowRoll: 0.088, RWristYaw: -0.0302}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0292, AngleY: -0.0252}
- name: Sit#4
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.084, HeadPitch: -0.0194, LShoulderPitch: 1.0733, LShoulderRoll: -0.2132, LElbowYaw: -0.0548, LElbowRoll: -0.0347, LWristYaw: 0.0044, LHipYawPitch: -0.0046, LHipRoll: 0.6405, LHipPitch: -1.5364, LKneePitch: -0.0053, LAnklePitch: 0.4758, LAnkleRoll: 0.0412, RHipRoll: -0.6399, RHipPitch: -1.5302, RKneePitch: -0.0293, RAnklePitch: 0.5153, RAnkleRoll: -0.0205, RShoulderPitch: 1.0236, RShoulderRoll: 0.2026, RElbowYaw: 0.1273, RElbowRoll: 0.0346, RWristYaw: -0.0012}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0229, AngleY: -0.0371}
- name: Sit#5
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0385, HeadPitch: 0.0394, LShoulderPitch: 0.9547, LShoulderRoll: -0.1885, LElbowYaw: -0.1768, LElbowRoll: -0.0922, LWristYaw: -0.083, LHipYawPitch: 0.0309, LHipRoll: 0.5845, LHipPitch: -1.5098, LKneePitch: -0.0236, LAnklePitch: 0.4906, LAnkleRoll: -0.0252, RHipRoll: -0.6068, RHipPitch: -1.477, RKneePitch: -0.0826, RAnklePitch: 0.4692, RAnkleRoll: 0.0573, RShoulderPitch: 1.0628, RShoulderRoll: 0.14, RElbowYaw: 0.0597, RElbowRoll: 0.0347, RWristYaw: -0.0407}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0224, AngleY: -0.0826}
- name: Sit#6
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0841, HeadPitch: 0.0151, LShoulderPitch: 1.0468, LShoulderRoll: -0.1805, LElbowYaw: -0.1548, LElbowRoll: -0.0902, LWristYaw: -0.0634, LHipYawPitch: 0.0107, LHipRoll: 0.5622, LHipPitch: -1.5385, LKneePitch: 0.0169, LAnklePitch: 0.4978, LAnkleRoll: 0.0335, RHipRoll: -0.5839, RHipPitch: -1.5026, RKneePitch: -0.0522, RAnklePitch: 0.4374, RAnkleRoll: 0.0237, RShoulderPitch: 0.9525, RShoulderRoll: 0.2426, RElbowYaw: 0.1174, RElbowRoll: 0.0346, RWristYaw: -0.0324}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -0.0192, AngleY: -0.0577}
- name: Sit#7
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0821, HeadPitch: 0.0148, LShoulderPitch: 1.0561, LShoulderRoll: -0.1985, LElbowYaw: -0.2611, LElbowRoll: -0.0346, LWristYaw: -0.027, LHipYawPitch: -0.0638, LHipRoll: 0.68, LHipPitch: -1.4804, LKneePitch: -0.0741, LAnklePitch: 0.4438, LAnkleRoll: -0.041, RHipRoll: -0.6574, RHipPitch: -1.4932, RKneePitch: -0.0325, RAnklePitch: 0.3744, RAnkleRoll: 0.0172, RShoulderPitch: 1.0384, RShoulderRoll: 0.2657, RElbowYaw: 0.0727, RElbowRoll: 0.0387, RWristYaw: 0.0853}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0251, AngleY: -0.0136}
- name: Sit#8
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0185, HeadPitch: 0.0276, LShoulderPitch: 0.9926, LShoulderRoll: -0.2631, LElbowYaw: -0.207, LElbowRoll: -0.0802, LWristYaw: 0.0232, LHipYawPitch: 0.064, LHipRoll: 0.6161, LHipPitch: -1.5231, LKneePitch: 0.0279, LAnklePitch: 0.3662, LAnkleRoll: -0.012, RHipRoll: -0.6283, RHipPitch: -1.5244, RKneePitch: 0.0063, RAnklePitch: 0.4461, RAnkleRoll: 0.0593, RShoulderPitch: 1.0502, RShoulderRoll: 0.1957, RElbowYaw: 0.1888, RElbowRoll: 0.0983, RWristYaw: 0.0176}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0271, AngleY: -0.1053}
- name: SitRelax
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0001, HeadPitch: -0.0032, LShoulderPitch: 1.8856, LShoulderRoll: 0.1108, LElbowYaw: -1.1475, LElbowRoll: -0.0464, LWristYaw: 0.0, LHipYawPitch: 0.0061, LHipRoll: -0.0007, LHipPitch: -1.5347, LKneePitch: 0.6409, LAnklePitch: -0.4596, LAnkleRoll: 0.0, RHipRoll: -0.0007, RHipPitch: -1.5345, RKneePitch: 0.6411, RAnklePitch: -0.4596, RAnkleRoll: -0.0, RShoulderPitch: 1.8801, RShoulderRoll: -0.1079, RElbowYaw: 1.1475, RElbowRoll: 0.0502, RWristYaw: -0.0}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0405, AngleY: -0.2547}
- name: SitRelax#1
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0205, HeadPitch: 0.0278, LShoulderPitch: 1.9358, LShoulderRoll: 0.0328, LElbowYaw: -1.1369, LElbowRoll: -0.0735, LWristYaw: -0.0363, LHipYawPitch: -0.0572, LHipRoll: -0.0611, LHipPitch: -1.4946, LKneePitch: 0.6609, LAnklePitch: -0.4423, LAnkleRoll: 0.0377, RHipRoll: -0.0572, RHipPitch: -1.539, RKneePitch: 0.7761, RAnklePitch: -0.4813, RAnkleRoll: -0.0564, RShoulderPitch: 1.8237, RShoulderRoll: -0.1026, RElbowYaw: 1.2121, RElbowRoll: 0.0366, RWristYaw: 0.077}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0333, AngleY: -0.2595}
- name: SitRelax#2
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0173, HeadPitch: 0.0563, LShoulderPitch: 1.8588, LShoulderRoll: 0.0835, LElbowYaw: -1.1508, LElbowRoll: -0.0496, LWristYaw: 0.0218, LHipYawPitch: 0.0226, LHipRoll: -0.09, LHipPitch: -1.5238, LKneePitch: 0.6632, LAnklePitch: -0.4238, LAnkleRoll: 0.0392, RHipRoll: 0.0584, RHipPitch: -1.5365, RKneePitch: 0.7059, RAnklePitch: -0.5619, RAnkleRoll: 0.0358, RShoulderPitch: 1.8914, RShoulderRoll: 0.0073, RElbowYaw: 1.1451, RElbowRoll: 0.0481, RWristYaw: 0.0288}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0507, AngleY: -0.2762}
- name: SitRelax#3
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0727, HeadPitch: 0.0394, LShoulderPitch: 1.9092, LShoulderRoll: 0.1149, LElbowYaw: -1.1206, LElbowRoll: -0.0432, LWristYaw: 0.1339, LHipYawPitch: -0.0193, LHipRoll: -0.0514, LHipPitch: -1.4943, LKneePitch: 0.604, LAnklePitch: -0.4497, LAnkleRoll: -0.0565, RHipRoll: -0.0169, RHipPitch: -1.4821, RKneePitch: 0.6216, RAnklePitch: -0.4319, RAnkleRoll: 0.0516, RShoulderPitch: 1.7892, RShoulderRoll: -0.0441, RElbowYaw: 1.1611, RElbowRoll: 0.076, RWristYaw: -0.011}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0482, AngleY: -0.268}
- name: SitRelax#4
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0179, HeadPitch: 0.0858, LShoulderPitch: 1.9692, LShoulderRoll: 0.0491, LElbowYaw: -1.1745, LElbowRoll: -0.0409, LWristYaw: -0.0124, LHipYawPitch: 0.0025, LHipRoll: 0.053, LHipPitch: -1.5332, LKneePitch: 0.6577, LAnklePitch: -0.4082, LAnkleRoll: -0.0555, RHipRoll: 0.0659, RHipPitch: -1.5071, RKneePitch: 0.5896, RAnklePitch: -0.4814, RAnkleRoll: -0.0576, RShoulderPitch: 1.8658, RShoulderRoll: -0.0506, RElbowYaw: 1.1535, RElbowRoll: 0.0486, RWristYaw: -0.0493}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0441, AngleY: -0.252}
- name: SitRelax#5
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.098, HeadPitch: -0.0587, LShoulderPitch: 1.9655, LShoulderRoll: 0.0994, LElbowYaw: -1.2075, LElbowRoll: -0.0527, LWristYaw: -0.0181, LHipYawPitch: 0.006, LHipRoll: 0.0569, LHipPitch: -1.5036, LKneePitch: 0.5575, LAnklePitch: -0.4565, LAnkleRoll: 0.0741, RHipRoll: 0.0261, RHipPitch: -1.5384, RKneePitch: 0.6378, RAnklePitch: -0.373, RAnkleRoll: 0.0665, RShoulderPitch: 1.8946, RShoulderRoll: -0.0459, RElbowYaw: 1.1357, RElbowRoll: 0.1182, RWristYaw: -0.0652}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0494, AngleY: -0.2452}
- name: SitRelax#6
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0145, HeadPitch: 0.1592, LShoulderPitch: 1.8836, LShoulderRoll: 0.1835, LElbowYaw: -1.1195, LElbowRoll: -0.0466, LWristYaw: -0.0233, LHipYawPitch: -0.0206, LHipRoll: -0.0041, LHipPitch: -1.5367, LKneePitch: 0.635, LAnklePitch: -0.4324, LAnkleRoll: -0.0398, RHipRoll: 0.0662, RHipPitch: -1.5218, RKneePitch: 0.5976, RAnklePitch: -0.4169, RAnkleRoll: 0.01, RShoulderPitch: 1.9242, RShoulderRoll: -0.1521, RElbowYaw: 1.1302, RElbowRoll: 0.0809, RWristYaw: -0.0306}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0404, AngleY: -0.2443}
- name: SitRelax#7
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0391, HeadPitch: -0.0183, LShoulderPitch: 1.8394, LShoulderRoll: 0.042, LElbowYaw: -1.1806, LElbowRoll: -0.0477, LWristYaw: -0.0026, LHipYawPitch: 0.027, LHipRoll: -0.0289, LHipPitch: -1.5314, LKneePitch: 0.6433, LAnklePitch: -0.5519, LAnkleRoll: -0.076, RHipRoll: 0.0633, RHipPitch: -1.4994, RKneePitch: 0.5754, RAnklePitch: -0.4954, RAnkleRoll: 0.0317, RShoulderPitch: 1.8612, RShoulderRoll: -0.0062, RElbowYaw: 1.1693, RElbowRoll: 0.0544, RWristYaw: 0.0174}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0439, AngleY: -0.2619}
- name: SitRelax#8
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0212, HeadPitch: 0.0523, LShoulderPitch: 1.9487, LShoulderRoll: 0.1184, LElbowYaw: -1.0926, LElbowRoll: -0.0479, LWristYaw: 0.0395, LHipYawPitch: -0.0635, LHipRoll: -0.0835, LHipPitch: -1.5366, LKneePitch: 0.6689, LAnklePitch: -0.46, LAnkleRoll: -0.0442, RHipRoll: -0.049, RHipPitch: -1.5194, RKneePitch: 0.6485, RAnklePitch: -0.4237, RAnkleRoll: 0.036, RShoulderPitch: 1.8725, RShoulderRoll: -0.1099, RElbowYaw: 1.224, RElbowRoll: 0.0473, RWristYaw: 0.0143}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.042, AngleY: -0.2309}
- name: LyingBack
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0003, HeadPitch: -0.0123, LShoulderPitch: 1.617, LShoulderRoll: 0.1499, LElbowYaw: -1.1991, LElbowRoll: -0.4949, LWristYaw: -0.0001, LHipYawPitch: 0.0276, LHipRoll: -0.0001, LHipPitch: 0.0179, LKneePitch: 0.0031, LAnklePitch: 0.0016, LAnkleRoll: -0.0, RHipRoll: 0.0003, RHipPitch: 0.0193, RKneePitch: 0.0038, RAnklePitch: 0.0016, RAnkleRoll: 0.0, RShoulderPitch: 1.617, RShoulderRoll: -0.1498, RElbowYaw: 1.1991, RElbowRoll: 0.4949, RWristYaw: 0.0001}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3364, AngleY: -1.4912}
- name: LyingBack#1
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0068, HeadPitch: -0.03, LShoulderPitch: 1.6926, LShoulderRoll: 0.1375, LElbowYaw: -1.1954, LElbowRoll: -0.4016, LWristYaw: 0.0199, LHipYawPitch: 0.0238, LHipRoll: -0.0251, LHipPitch: 0.0711, LKneePitch: -0.0842, LAnklePitch: -0.0236, LAnkleRoll: 0.0018, RHipRoll: -0.1018, RHipPitch: -0.0009, RKneePitch: 0.0265, RAnklePitch: -0.0503, RAnkleRoll: -0.042, RShoulderPitch: 1.5355, RShoulderRoll: -0.0875, RElbowYaw: 1.2678, RElbowRoll: 0.5634, RWristYaw: -0.0343}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.1872, AngleY: -1.5143}
- name: LyingBack#2
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0696, HeadPitch: -0.0546, LShoulderPitch: 1.6664, LShoulderRoll: 0.1748, LElbowYaw: -1.1498, LElbowRoll: -0.4494, LWristYaw: -0.0223, LHipYawPitch: 0.0513, LHipRoll: -0.0206, LHipPitch: -0.0457, LKneePitch: 0.0183, LAnklePitch: -0.0818, LAnkleRoll: 0.0759, RHipRoll: -0.0137, RHipPitch: 0.0498, RKneePitch: -0.0117, RAnklePitch: 0.0129, RAnkleRoll: -0.0489, RShoulderPitch: 1.6695, RShoulderRoll: -0.2046, RElbowYaw: 1.1587, RElbowRoll: 0.6344, RWristYaw: 0.0392}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4797, AngleY: -1.3658}
- name: LyingBack#3
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0168, HeadPitch: -0.0142, LShoulderPitch: 1.6186, LShoulderRoll: 0.0952, LElbowYaw: -1.1518, LElbowRoll: -0.4521, LWristYaw: -0.0552, LHipYawPitch: 0.0352, LHipRoll: 0.0002, LHipPitch: 0.0226, LKneePitch: -0.0564, LAnklePitch: 0.0941, LAnkleRoll: 0.0567, RHipRoll: 0.007, RHipPitch: 0.0948, RKneePitch: -0.0043, RAnklePitch: -0.0006, RAnkleRoll: 0.0282, RShoulderPitch: 1.6562, RShoulderRoll: -0.1479, RElbowYaw: 1.2063, RElbowRoll: 0.5504, RWristYaw: -0.0213}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.5861, AngleY: -1.3313}
- name: LyingBack#4
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0983, HeadPitch: 0.0014, LShoulderPitch: 1.6789, LShoulderRoll: 0.1897, LElbowYaw: -1.1629, LElbowRoll: -0.4685, LWristYaw: -0.0007, LHipYawPitch: 0.0077, LHipRoll: -0.0567, LHipPitch: 0.0249, LKneePitch: 0.054, LAnklePitch: 0.047, LAnkleRoll: -0.0653, RHipRoll: -0.0129, RHipPitch: 0.0288, RKneePitch: 0.0332, RAnklePitch: -0.0473, RAnkleRoll: -0.014, RShoulderPitch: 1.645, RShoulderRoll: -0.2036, RElbowYaw: 1.1688, RElbowRoll: 0.5072, RWristYaw: -0.1009}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.464, AngleY: -1.5099}
- name: LyingBack#5
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0754, HeadPitch: -0.0539, LShoulderPitch: 1.6758, LShoulderRoll: 0.1665, LElbowYaw: -1.1589, LElbowRoll: -0.5518, LWristYaw: 0.0352, LHipYawPitch: 0.0089, LHipRoll: 0.0577, LHipPitch: -0.02, LKneePitch: 0.0116, LAnklePitch: 0.0219, LAnkleRoll: 0.0888, RHipRoll: -0.0421, RHipPitch: 0.0264, RKneePitch: 0.0958, RAnklePitch: -0.0367, RAnkleRoll: -0.0783, RShoulderPitch: 1.5841, RShoulderRoll: -0.1071, RElbowYaw: 1.1119, RElbowRoll: 0.4396, RWristYaw: 0.1118}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4899, AngleY: -1.3662}
- name: LyingBack#6
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0085, HeadPitch: -0.0064, LShoulderPitch: 1.5802, LShoulderRoll: 0.1327, LElbowYaw: -1.2859, LElbowRoll: -0.4735, LWristYaw: 0.0055, LHipYawPitch: 0.1192, LHipRoll: -0.0401, LHipPitch: -0.0183, LKneePitch: -0.0391, LAnklePitch: -0.0179, LAnkleRoll: 0.0283, RHipRoll: -0.0214, RHipPitch: 0.0003, RKneePitch: -0.039, RAnklePitch: 0.0456, RAnkleRoll: -0.0563, RShoulderPitch: 1.5739, RShoulderRoll: -0.1583, RElbowYaw: 1.1996, RElbowRoll: 0.4251, RWristYaw: -0.0325}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4573, AngleY: -1.4737}
- name: LyingBack#7
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0391, HeadPitch: -0.0493, LShoulderPitch: 1.7017, LShoulderRoll: 0.1947, LElbowYaw: -1.1001, LElbowRoll: -0.4121, LWristYaw: 0.0285, LHipYawPitch: 0.0728, LHipRoll: -0.0918, LHipPitch: -0.0376, LKneePitch: -0.0119, LAnklePitch: 0.0406, LAnkleRoll: 0.002, RHipRoll: -0.0625, RHipPitch: 0.0704, RKneePitch: -0.0618, RAnklePitch: 0.0047, RAnkleRoll: -0.0007, RShoulderPitch: 1.596, RShoulderRoll: -0.1457, RElbowYaw: 1.205, RElbowRoll: 0.5693, RWristYaw: -0.0509}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4765, AngleY: -1.3708}
- name: LyingBack#8
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0645, HeadPitch: 0.0027, LShoulderPitch: 1.6219, LShoulderRoll: 0.1777, LElbowYaw: -1.237, LElbowRoll: -0.4411, LWristYaw: 0.0953, LHipYawPitch: 0.0316, LHipRoll: 0.0141, LHipPitch: -0.0025, LKneePitch: -0.0179, LAnklePitch: -0.0242, LAnkleRoll: -0.0411, RHipRoll: -0.0113, RHipPitch: 0.028, RKneePitch: 0.0178, RAnklePitch: -0.0481, RAnkleRoll: 0.0506, RShoulderPitch: 1.6608, RShoulderRoll: -0.0793, RElbowYaw: 1.127, RElbowRoll: 0.5068, RWristYaw: 0.0673}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4355, AngleY: -1.4151}
- name: LyingBelly
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0003, HeadPitch: 0.0122, LShoulderPitch: 1.635, LShoulderRoll: 0.2982, LElbowYaw: -1.1948, LElbowRoll: -0.4779, LWristYaw: 0.0001, LHipYawPitch: -0.0064, LHipRoll: 0.0002, LHipPitch: -0.0097, LKneePitch: 0.0033, LAnklePitch: 0.0044, LAnkleRoll: 0.0004, RHipRoll: -0.0002, RHipPitch: -0.0097, RKneePitch: 0.0033, RAnklePitch: 0.0044, RAnkleRoll: -0.0004, RShoulderPitch: 1.6345, RShoulderRoll: -0.2983, RElbowYaw: 1.1948, RElbowRoll: 0.4782, RWristYaw: -0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.5699, AngleY: 1.4313}
- name: LyingBelly#1
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0385, HeadPitch: -0.0005, LShoulderPitch: 1.6202, LShoulderRoll: 0.3092, LElbowYaw: -1.2196, LElbowRoll: -0.4717, LWristYaw: -0.0467, LHipYawPitch: 0.0618, LHipRoll: -0.0036, LHipPitch: -0.0756, LKneePitch: 0.0146, LAnklePitch: 0.032, LAnkleRoll: -0.1293, RHipRoll: -0.0313, RHipPitch: -0.0988, RKneePitch: 0.0632, RAnklePitch: 0.0874, RAnkleRoll: 0.0553, RShoulderPitch: 1.6761, RShoulderRoll: -0.3051, RElbowYaw: 1.2872, RElbowRoll: 0.5108, RWristYaw: -0.0885}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.4565, AngleY: 1.4189}
- name: LyingBelly#2
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0806, HeadPitch: -0.0768, LShoulderPitch: 1.6805, LShoulderRoll: 0.2945, LElbowYaw: -1.2266, LElbowRoll: -0.5141, LWristYaw: 0.0556, LHipYawPitch: -0.0159, LHipRoll: -0.0584, LHipPitch: 0.0223, LKneePitch: -0.0033, LAnklePitch: 0.0101, LAnkleRoll: 0.005, RHipRoll: -0.0004, RHipPitch: -0.0016, RKneePitch: 0.0258, RAnklePitch: 0.0216, RAnkleRoll: 0.0117, RShoulderPitch: 1.6707, RShoulderRoll: -0.2577, RElbowYaw: 1.1972, RElbowRoll: 0.5526, RWristYaw: -0.0235}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.646, AngleY: 1.4509}
- name: LyingBelly#3
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0157, HeadPitch: 0.005, LShoulderPitch: 1.7005, LShoulderRoll: 0.3135, LElbowYaw: -1.2679, LElbowRoll: -0.5082, LWristYaw: -0.0134, LHipYawPitch: 0.046, LHipRoll: 0.0479, LHipPitch: -0.0136, LKneePitch: 0.0216, LAnklePitch: -0.0075, LAnkleRoll: 0.036, RHipRoll: 0.0254, RHipPitch: 0.0271, RKneePitch: -0.0832, RAnklePitch: -0.0794, RAnkleRoll: -0.1325, RShoulderPitch: 1.6366, RShoulderRoll: -0.3225, RElbowYaw: 1.1812, RElbowRoll: 0.5274, RWristYaw: 0.109}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 2.8673, AngleY: 1.4589}
- name: LyingBelly#4
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.037, HeadPitch: 0.0141, LShoulderPitch: 1.6414, LShoulderRoll: 0.2362, LElbowYaw: -1.2473, LElbowRoll: -0.4539, LWristYaw: 0.07, LHipYawPitch: -0.0372, LHipRoll: -0.0324, LHipPitch: 0.0003, LKneePitch: 0.0317, LAnklePitch: -0.0344, LAnkleRoll: 0.0588, RHipRoll: 0.0585, RHipPitch: -0.0231, RKneePitch: 0.0673, RAnklePitch: -0.0471, RAnkleRoll: 0.0369, RShoulderPitch: 1.6366, RShoulderRoll: -0.259, RElbowYaw: 1.2395, RElbowRoll: 0.5258, RWristYaw: -0.019}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.8196, AngleY: 1.4407}
- name: LyingBelly#5
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0361, HeadPitch: -0.002, LShoulderPitch: 1.6514, LShoulderRoll: 0.2437, LElbowYaw: -1.2208, LElbowRoll: -0.5, LWristYaw: -0.1219, LHipYawPitch: 0.0305, LHipRoll: -0.0871, LHipPitch: -0.0095, LKneePitch: -0.0519, LAnklePitch: 0.1171, LAnkleRoll: -0.0013, RHipRoll: 0.0077, RHipPitch: -0.0034, RKneePitch: -0.0021, RAnklePitch: -0.0416, RAnkleRoll: 0.0859, RShoulderPitch: 1.6427, RShoulderRoll: -0.3573, RElbowYaw: 1.2163, RElbowRoll: 0.4563, RWristYaw: -0.0666}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.4765, AngleY: 1.4365}
- name: LyingBelly#6
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0569, HeadPitch: -0.0499, LShoulderPitch: 1.6323, LShoulderRoll: 0.2265, LElbowYaw: -1.2158, LElbowRoll: -0.5223, LWristYaw: 0.0806, LHipYawPitch: -0.0064, LHipRoll: 0.0689, LHipPitch: 0.0109, LKneePitch: 0.0291, LAnklePitch: -0.0331, LAnkleRoll: -0.0137, RHipRoll: 0.0512, RHipPitch: 0.004, RKneePitch: -0.0528, RAnklePitch: 0.0175, RAnkleRoll: -0.0345, RShoulderPitch: 1.634, RShoulderRoll: -0.2496, RElbowYaw: 1.2322, RElbowRoll: 0.4654, RWristYaw: -0.1072}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 2.4895, AngleY: 1.4065}
- name: LyingBelly#7
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0254, HeadPitch: 0.0072, LShoulderPitch: 1.6135, LShoulderRoll: 0.2934, LElbowYaw: -1.2058, LElbowRoll: -0.4773, LWristYaw: -0.0255, LHipYawPitch: 0.0159, LHipRoll: 0.0087, LHipPitch: -0.0217, LKneePitch: -0.0092, LAnklePitch: -0.0627, LAnkleRoll: 0.0724, RHipRoll: 0.0855, RHipPitch: -0.0757, RKneePitch: 0.0583, RAnklePitch: 0.0672, RAnkleRoll: 0.0343, RShoulderPitch: 1.6338, RShoulderRoll: -0.2134, RElbowYaw: 1.293, RElbowRoll: 0.4434, RWristYaw: -0.0945}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.4521, AngleY: 1.4114}
- name: LyingBelly#8
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0261, HeadPitch: -0.019, LShoulderPitch: 1.6274, LShoulderRoll: 0.2969, LElbowYaw: -1.1966, LElbowRoll: -0.4503, LWristYaw: -0.0637, LHipYawPitch: -0.0158, LHipRoll: 0.0221, LHipPitch: 0.0471, LKneePitch: 0.0107, LAnklePitch: -0.0178, LAnkleRoll: 0.0245, RHipRoll: 0.0092, RHipPitch: 0.0143, RKneePitch: -0.0039, RAnklePitch: -0.056, RAnkleRoll: 0.0192, RShoulderPitch: 1.6029, RShoulderRoll: -0.2896, RElbowYaw: 1.1465, RElbowRoll: 0.4376, RWristYaw: 0.0141}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 2.6143, AngleY: 1.4374}
- name: LyingLeft
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0002, HeadPitch: 0.0018, LShoulderPitch: -0.6992, LShoulderRoll: 0.0184, LElbowYaw: -0.9774, LElbowRoll: -0.0361, LWristYaw: 0.1728, LHipYawPitch: -0.043, LHipRoll: -0.0475, LHipPitch: 0.4849, LKneePitch: 0.5329, LAnklePitch: 0.0001, LAnkleRoll: -0.0011, RHipRoll: 0.0336, RHipPitch: 0.4742, RKneePitch: 0.5237, RAnklePitch: -0.0003, RAnkleRoll: 0.0018, RShoulderPitch: -0.6811, RShoulderRoll: -0.4068, RElbowYaw: 0.9767, RElbowRoll: 0.0409, RWristYaw: -0.1731}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3824, AngleY: 0.2212}
- name: LyingLeft#1
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0127, HeadPitch: 0.1031, LShoulderPitch: -0.7449, LShoulderRoll: 0.068, LElbowYaw: -0.9252, LElbowRoll: -0.0847, LWristYaw: 0.178, LHipYawPitch: -0.0395, LHipRoll: -0.0262, LHipPitch: 0.485, LKneePitch: 0.5667, LAnklePitch: 0.0301, LAnkleRoll: -0.0969, RHipRoll: 0.0935, RHipPitch: 0.4716, RKneePitch: 0.5145, RAnklePitch: 0.0324, RAnkleRoll: -0.0058, RShoulderPitch: -0.6864, RShoulderRoll: -0.3957, RElbowYaw: 0.9117, RElbowRoll: 0.0519, RWristYaw: -0.2577}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -1.365, AngleY: 0.2432}
- name: LyingLeft#2
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0219, HeadPitch: -0.0131, LShoulderPitch: -0.6662, LShoulderRoll: -0.3151, LElbowYaw: -0.9944, LElbowRoll: -0.0342, LWristYaw: 0.1407, LHipYawPitch: -0.1229, LHipRoll: -0.076, LHipPitch: 0.4841, LKneePitch: 0.5118, LAnklePitch: -0.003, LAnkleRoll: -0.0387, RHipRoll: 0.0203, RHipPitch: 0.4844, RKneePitch: 0.5835, RAnklePitch: 0.0294, RAnkleRoll: 0.0167, RShoulderPitch: -0.665, RShoulderRoll: -0.3803, RElbowYaw: 1.0016, RElbowRoll: 0.038, RWristYaw: -0.2124}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.545, AngleY: 0.0113}
- name: LyingLeft#3
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.1095, HeadPitch: 0.0452, LShoulderPitch: -0.6764, LShoulderRoll: 0.0368, LElbowYaw: -0.9634, LElbowRoll: -0.0347, LWristYaw: 0.2308, LHipYawPitch: -0.0538, LHipRoll: -0.1051, LHipPitch: 0.4847, LKneePitch: 0.4299, LAnklePitch: 0.0871, LAnkleRoll: -0.0171, RHipRoll: 0.0195, RHipPitch: 0.4755, RKneePitch: 0.5385, RAnklePitch: -0.0387, RAnkleRoll: -0.0018, RShoulderPitch: -0.5979, RShoulderRoll: -0.2963, RElbowYaw: 0.9925, RElbowRoll: 0.0368, RWristYaw: -0.1539}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3747, AngleY: 0.1963}
- name: LyingLeft#4
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0349, HeadPitch: -0.0994, LShoulderPitch: -0.7297, LShoulderRoll: 0.1188, LElbowYaw: -0.9213, LElbowRoll: -0.1002, LWristYaw: 0.1117, LHipYawPitch: -0.0278, LHipRoll: -0.1252, LHipPitch: 0.4847, LKneePitch: 0.4992, LAnklePitch: 0.0298, LAnkleRoll: -0.0081, RHipRoll: 0.0191, RHipPitch: 0.4739, RKneePitch: 0.4992, RAnklePitch: 0.079, RAnkleRoll: 0.0267, RShoulderPitch: -0.6952, RShoulderRoll: -0.4051, RElbowYaw: 1.0286, RElbowRoll: 0.0944, RWristYaw: -0.2026}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3464, AngleY: 0.2045}
- name: LyingLeft#5
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0338, HeadPitch: 0.0334, LShoulderPitch: -0.6305, LShoulderRoll: -0.0559, LElbowYaw: -0.9732, LElbowRoll: -0.0333, LWristYaw: 0.1801, LHipYawPitch: -0.0909, LHipRoll: -0.0115, LHipPitch: 0.4853, LKneePitch: 0.5648, LAnklePitch: 0.0252, LAnkleRoll: -0.0039, RHipRoll: 0.0105, RHipPitch: 0.4777, RKneePitch: 0.5688, RAnklePitch: -0.0506, RAnkleRoll: -0.0443, RShoulderPitch: -0.6168, RShoulderRoll: -0.4367, RElbowYaw: 1.0248, RElbowRoll: 0.0367, RWristYaw: -0.086}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -1.4127, AngleY: 0.1935}
- name: LyingLeft#6
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.038, HeadPitch: -0.0576, LShoulderPitch: -0.7901, LShoulderRoll: 0.1618, LElbowYaw: -1.0319, LElbowRoll: -0.146, LWristYaw: 0.2016, LHipYawPitch: -0.0302, LHipRoll: -0.0959, LHipPitch: 0.4848, LKneePitch: 0.5809, LAnklePitch: -0.0125, LAnkleRoll: 0.019, RHipRoll: 0.0481, RHipPitch: 0.4726, RKneePitch: 0.5337, RAnklePitch: -0.0298, RAnkleRoll: 0.0787, RShoulderPitch: -0.6626, RShoulderRoll: -0.378, RElbowYaw: 0.925, RElbowRoll: 0.0472, RWristYaw: -0.1886}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3368, AngleY: 0.2177}
- name: LyingLeft#7
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0257, HeadPitch: 0.0087, LShoulderPitch: -0.8347, LShoulderRoll: 0.1072, LElbowYaw: -0.9028, LElbowRoll: -0.0884, LWristYaw: 0.175, LHipYawPitch: -0.028, LHipRoll: -0.0526, LHipPitch: 0.4848, LKneePitch: 0.5514, LAnklePitch: 0.0592, LAnkleRoll: -0.0573, RHipRoll: 0.1236, RHipPitch: 0.4706, RKneePitch: 0.5202, RAnklePitch: 0.0051, RAnkleRoll: -0.0033, RShoulderPitch: -0.6231, RShoulderRoll: -0.4457, RElbowYaw: 0.9222, RElbowRoll: 0.1232, RWristYaw: -0.1505}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3583, AngleY: 0.2386}
- name: LyingLeft#8
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0228, HeadPitch: -0.0399, LShoulderPitch: -0.6932, LShoulderRoll: 0.0331, LElbowYaw: -0.9549, LElbowRoll: -0.0363, LWristYaw: 0.1821, LHipYawPitch: -0.0338, LHipRoll: -0.0654, LHipPitch: 0.4848, LKneePitch: 0.5917, LAnklePitch: -0.1209, LAnkleRoll: 0.007, RHipRoll: 0.0259, RHipPitch: 0.4747, RKneePitch: 0.5105, RAnklePitch: 0.0807, RAnkleRoll: -0.0122, RShoulderPitch: -0.6677, RShoulderRoll: -0.4021, RElbowYaw: 0.9408, RElbowRoll: 0.1012, RWristYaw: -0.2287}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3803, AngleY: 0.204}
- name: LyingRight
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0003, HeadPitch: 0.0018, LShoulderPitch: -0.6811, LShoulderRoll: 0.4068, LElbowYaw: -0.9767, LElbowRoll: -0.0409, LWristYaw: 0.1731, LHipYawPitch: -0.0431, LHipRoll: -0.0336, LHipPitch: 0.4742, LKneePitch: 0.5237, LAnklePitch: -0.0003, LAnkleRoll: -0.0018, RHipRoll: 0.0475, RHipPitch: 0.4849, RKneePitch: 0.5327, RAnklePitch: 0.0001, RAnkleRoll: 0.0011, RShoulderPitch: -0.6989, RShoulderRoll: -0.0182, RElbowYaw: 0.9774, RElbowRoll: 0.0358, RWristYaw: -0.1728}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3456, AngleY: 0.0764}
- name: LyingRight#1
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0168, HeadPitch: -0.0697, LShoulderPitch: -0.6135, LShoulderRoll: 0.3934, LElbowYaw: -0.9448, LElbowRoll: -0.0376, LWristYaw: 0.1996, LHipYawPitch: -0.0829, LHipRoll: -0.0164, LHipPitch: 0.4796, LKneePitch: 0.5529, LAnklePitch: 0.0674, LAnkleRoll: -0.0531, RHipRoll: -0.0472, RHipPitch: 0.485, RKneePitch: 0.5442, RAnklePitch: -0.0061, RAnkleRoll: -0.04, RShoulderPitch: -0.613, RShoulderRoll: 0.2742, RElbowYaw: 1.0258, RElbowRoll: 0.0799, RWristYaw: -0.1912}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.4529, AngleY: 0.0323}
- name: LyingRight#2
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0062, HeadPitch: 0.0315, LShoulderPitch: -0.6739, LShoulderRoll: 0.4473, LElbowYaw: -0.9742, LElbowRoll: -0.0367, LWristYaw: 0.1534, LHipYawPitch: -0.0149, LHipRoll: -0.0838, LHipPitch: 0.472, LKneePitch: 0.6628, LAnklePitch: -0.0352, LAnkleRoll: 0.061, RHipRoll: 0.0533, RHipPitch: 0.4848, RKneePitch: 0.5756, RAnklePitch: -0.0129, RAnkleRoll: -0.0137, RShoulderPitch: -0.7195, RShoulderRoll: -0.0258, RElbowYaw: 1.0304, RElbowRoll: 0.0404, RWristYaw: -0.1641}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3438, AngleY: 0.0788}
- name: LyingRight#3
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0178, HeadPitch: 0.0132, LShoulderPitch: -0.7926, LShoulderRoll: 0.3968, LElbowYaw: -0.9674, LElbowRoll: -0.0368, LWristYaw: 0.1119, LHipYawPitch: -0.0026, LHipRoll: 0.0969, LHipPitch: 0.4759, LKneePitch: 0.5527, LAnklePitch: 0.0089, LAnkleRoll: 0.0167, RHipRoll: 0.0511, RHipPitch: 0.4849, RKneePitch: 0.5524, RAnklePitch: -0.0284, RAnkleRoll: -0.0332, RShoulderPitch: -0.6958, RShoulderRoll: -0.0121, RElbowYaw: 0.9443, RElbowRoll: 0.0426, RWristYaw: -0.1356}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3443, AngleY: 0.0904}
- name: LyingRight#4
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.11, HeadPitch: 0.0582, LShoulderPitch: -0.6413, LShoulderRoll: 0.5, LElbowYaw: -0.9672, LElbowRoll: -0.047, LWristYaw: 0.1439, LHipYawPitch: 0.0159, LHipRoll: -0.0016, LHipPitch: 0.4708, LKneePitch: 0.4938, LAnklePitch: 0.0741, LAnkleRoll: -0.0366, RHipRoll: 0.0053, RHipPitch: 0.4851, RKneePitch: 0.539, RAnklePitch: 0.0119, RAnkleRoll: 0.0014, RShoulderPitch: -0.709, RShoulderRoll: 0.0478, RElbowYaw: 0.9769, RElbowRoll: 0.034, RWristYaw: -0.2229}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3515, AngleY: 0.1578}
- name: LyingRight#5
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0881, HeadPitch: 0.0691, LShoulderPitch: -0.685, LShoulderRoll: 0.4189, LElbowYaw: -0.9848, LElbowRoll: -0.0367, LWristYaw: 0.1606, LHipYawPitch: 0.0002, LHipRoll: -0.014, LHipPitch: 0.4737, LKneePitch: 0.5848, LAnklePitch: -0.0561, LAnkleRoll: -0.0045, RHipRoll: 0.0559, RHipPitch: 0.4848, RKneePitch: 0.6342, RAnklePitch: -0.1123, RAnkleRoll: -0.0633, RShoulderPitch: -0.6527, RShoulderRoll: -0.0074, RElbowYaw: 0.935, RElbowRoll: 0.0343, RWristYaw: -0.1275}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3468, AngleY: 0.0724}
- name: LyingRight#6
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0899, HeadPitch: -0.0117, LShoulderPitch: -0.6796, LShoulderRoll: 0.491, LElbowYaw: -0.9892, LElbowRoll: -0.0357, LWristYaw: 0.1585, LHipYawPitch: 0.03, LHipRoll: -0.0304, LHipPitch: 0.4619, LKneePitch: 0.4564, LAnklePitch: 0.1087, LAnkleRoll: 0.0362, RHipRoll: -0.0939, RHipPitch: 0.4854, RKneePitch: 0.4545, RAnklePitch: 0.019, RAnkleRoll: -0.0777, RShoulderPitch: -0.6275, RShoulderRoll: 0.2924, RElbowYaw: 1.0501, RElbowRoll: 0.0373, RWristYaw: -0.1546}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3528, AngleY: 0.4102}
- name: LyingRight#7
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.061, HeadPitch: 0.0605, LShoulderPitch: -0.7409, LShoulderRoll: 0.4664, LElbowYaw: -0.9562, LElbowRoll: -0.0368, LWristYaw: 0.1739, LHipYawPitch: -0.0722, LHipRoll: 0.0315, LHipPitch: 0.477, LKneePitch: 0.5442, LAnklePitch: 0.0289, LAnkleRoll: -0.0704, RHipRoll: 0.0566, RHipPitch: 0.4848, RKneePitch: 0.6075, RAnklePitch: 0.0949, RAnkleRoll: -0.039, RShoulderPitch: -0.693, RShoulderRoll: -0.078, RElbowYaw: 0.9878, RElbowRoll: 0.079, RWristYaw: -0.1385}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.3295, AngleY: 0.054}
- name: LyingRight#8
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.009, HeadPitch: 0.0681, LShoulderPitch: -0.6615, LShoulderRoll: 0.3849, LElbowYaw: -0.86, LElbowRoll: -0.0471, LWristYaw: 0.1476, LHipYawPitch: -0.0871, LHipRoll: -0.1133, LHipPitch: 0.4763, LKneePitch: 0.424, LAnklePitch: -0.0277, LAnkleRoll: 0.0479, RHipRoll: -0.0127, RHipPitch: 0.4851, RKneePitch: 0.5345, RAnklePitch: 0.0254, RAnkleRoll: -0.0274, RShoulderPitch: -0.6968, RShoulderRoll: 0.1513, RElbowYaw: 0.9074, RElbowRoll: 0.0401, RWristYaw: -0.0425}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.4115, AngleY: 0.0424}
