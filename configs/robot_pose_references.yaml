# Reference postures of ALRobotPose, recorded from the simulated NAO at rest: each posture,
# then 8 variants set a little off (joints N(0, 0.05), torso N(0, 0.03) rad, seed 100) and settled.
# Regenerate with: python -m services.robotpose.references
references:
- name: StandInit
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0, HeadPitch: 0.0023, LShoulderPitch: 1.4054, LShoulderRoll: 0.2452, LElbowYaw: -1.3888, LElbowRoll: -0.9951, LWristYaw: -0.0001, LHipYawPitch: -0.0235, LHipRoll: -0.0054, LHipPitch: -0.4698, LKneePitch: 0.6982, LAnklePitch: -0.3813, LAnkleRoll: 0.0024, RHipRoll: 0.0054, RHipPitch: -0.4698, RKneePitch: 0.6981, RAnklePitch: -0.3812, RAnkleRoll: -0.0024, RShoulderPitch: 1.4054, RShoulderRoll: -0.2452, RElbowYaw: 1.3888, RElbowRoll: 0.9951, RWristYaw: 0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0064, AngleY: 0.1929}
- name: StandInit#1
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0579, HeadPitch: 0.0153, LShoulderPitch: 1.4454, LShoulderRoll: 0.2721, LElbowYaw: -1.4369, LElbowRoll: -0.9415, LWristYaw: 0.0349, LHipYawPitch: 0.0236, LHipRoll: 0.0308, LHipPitch: -0.4243, LKneePitch: 0.7973, LAnklePitch: -0.423, LAnkleRoll: 0.0011, RHipRoll: -0.0404, RHipPitch: -0.423, RKneePitch: 0.7055, RAnklePitch: -0.3386, RAnkleRoll: 0.056, RShoulderPitch: 1.3117, RShoulderRoll: -0.2941, RElbowYaw: 1.3179, RElbowRoll: 0.9833, RWristYaw: -0.0343}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0469, AngleY: 0.0611}
- name: StandInit#2
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0857, HeadPitch: -0.0193, LShoulderPitch: 1.4199, LShoulderRoll: 0.2472, LElbowYaw: -1.3881, LElbowRoll: -1.0512, LWristYaw: 0.0166, LHipYawPitch: 0.0035, LHipRoll: 0.0137, LHipPitch: -0.4147, LKneePitch: 0.6866, LAnklePitch: -0.3636, LAnkleRoll: -0.0202, RHipRoll: 0.0121, RHipPitch: -0.5106, RKneePitch: 0.688, RAnklePitch: -0.2669, RAnkleRoll: -0.0099, RShoulderPitch: 1.4119, RShoulderRoll: -0.1921, RElbowYaw: 1.4513, RElbowRoll: 1.0852, RWristYaw: -0.0259}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0089, AngleY: 0.1105}
- name: StandInit#3
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0579, HeadPitch: -0.0459, LShoulderPitch: 1.4612, LShoulderRoll: 0.2827, LElbowYaw: -1.3242, LElbowRoll: -1.0412, LWristYaw: -0.0171, LHipYawPitch: -0.0756, LHipRoll: -0.0907, LHipPitch: -0.4701, LKneePitch: 0.7685, LAnklePitch: -0.3172, LAnkleRoll: -0.0232, RHipRoll: -0.0032, RHipPitch: -0.4349, RKneePitch: 0.7814, RAnklePitch: -0.3714, RAnkleRoll: -0.0281, RShoulderPitch: 1.4386, RShoulderRoll: -0.2545, RElbowYaw: 1.3612, RElbowRoll: 1.0266, RWristYaw: -0.0106}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0165, AngleY: 0.096}
- name: StandInit#4
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0668, HeadPitch: 0.0096, LShoulderPitch: 1.4187, LShoulderRoll: 0.2947, LElbowYaw: -1.415, LElbowRoll: -1.0204, LWristYaw: 0.0253, LHipYawPitch: -0.0205, LHipRoll: -0.0472, LHipPitch: -0.4765, LKneePitch: 0.7298, LAnklePitch: -0.3014, LAnkleRoll: 0.0612, RHipRoll: 0.0665, RHipPitch: -0.4273, RKneePitch: 0.7456, RAnklePitch: -0.3613, RAnkleRoll: -0.0468, RShoulderPitch: 1.3967, RShoulderRoll: -0.2912, RElbowYaw: 1.3048, RElbowRoll: 0.9911, RWristYaw: 0.0131}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0198, AngleY: 0.0836}
- name: StandInit#5
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0774, HeadPitch: 0.054, LShoulderPitch: 1.3994, LShoulderRoll: 0.2476, LElbowYaw: -1.3529, LElbowRoll: -1.0229, LWristYaw: 0.1296, LHipYawPitch: 0.0501, LHipRoll: 0.0541, LHipPitch: -0.4397, LKneePitch: 0.6987, LAnklePitch: -0.3204, LAnkleRoll: -0.0412, RHipRoll: -0.0012, RHipPitch: -0.407, RKneePitch: 0.7163, RAnklePitch: -0.3685, RAnkleRoll: 0.0476, RShoulderPitch: 1.4016, RShoulderRoll: -0.2715, RElbowYaw: 1.3629, RElbowRoll: 1.0676, RWristYaw: 0.0017}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0271, AngleY: 0.0484}
- name: StandInit#6
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0197, HeadPitch: -0.0168, LShoulderPitch: 1.3618, LShoulderRoll: 0.1889, LElbowYaw: -1.3484, LElbowRoll: -0.9896, LWristYaw: -0.0379, LHipYawPitch: -0.0478, LHipRoll: -0.0643, LHipPitch: -0.3732, LKneePitch: 0.7, LAnklePitch: -0.3936, LAnkleRoll: 0.058, RHipRoll: -0.0354, RHipPitch: -0.4701, RKneePitch: 0.7433, RAnklePitch: -0.346, RAnkleRoll: 0.0091, RShoulderPitch: 1.4137, RShoulderRoll: -0.2677, RElbowYaw: 1.3332, RElbowRoll: 1.0319, RWristYaw: -0.014}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0016, AngleY: 0.1253}
- name: StandInit#7
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0201, HeadPitch: -0.0567, LShoulderPitch: 1.3688, LShoulderRoll: 0.1739, LElbowYaw: -1.4507, LElbowRoll: -0.9809, LWristYaw: -0.0262, LHipYawPitch: -0.065, LHipRoll: -0.0614, LHipPitch: -0.3866, LKneePitch: 0.689, LAnklePitch: -0.3443, LAnkleRoll: 0.0125, RHipRoll: 0.0363, RHipPitch: -0.4717, RKneePitch: 0.7744, RAnklePitch: -0.3475, RAnkleRoll: -0.0714, RShoulderPitch: 1.3975, RShoulderRoll: -0.2536, RElbowYaw: 1.3826, RElbowRoll: 0.9301, RWristYaw: -0.0867}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0268, AngleY: 0.1089}
- name: StandInit#8
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0627, HeadPitch: 0.0947, LShoulderPitch: 1.4341, LShoulderRoll: 0.2192, LElbowYaw: -1.2888, LElbowRoll: -1.0743, LWristYaw: -0.0535, LHipYawPitch: -0.087, LHipRoll: 0.0447, LHipPitch: -0.5208, LKneePitch: 0.7203, LAnklePitch: -0.3792, LAnkleRoll: -0.0424, RHipRoll: -0.0398, RHipPitch: -0.4206, RKneePitch: 0.6579, RAnklePitch: -0.4171, RAnkleRoll: 0.0563, RShoulderPitch: 1.378, RShoulderRoll: -0.1541, RElbowYaw: 1.4567, RElbowRoll: 0.911, RWristYaw: 0.0062}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0122, AngleY: 0.2659}
- name: Stand
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0, HeadPitch: 0.0007, LShoulderPitch: 1.4542, LShoulderRoll: 0.1465, LElbowYaw: -1.1995, LElbowRoll: -0.497, LWristYaw: -0.0001, LHipYawPitch: -0.0099, LHipRoll: -0.0004, LHipPitch: -0.1764, LKneePitch: 0.3022, LAnklePitch: -0.1602, LAnkleRoll: 0.0007, RHipRoll: 0.0005, RHipPitch: -0.1764, RKneePitch: 0.3021, RAnklePitch: -0.1602, RAnkleRoll: -0.0007, RShoulderPitch: 1.4542, RShoulderRoll: -0.1465, RElbowYaw: 1.1995, RElbowRoll: 0.497, RWristYaw: 0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0161, AngleY: 0.0639}
- name: Stand#1
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0293, HeadPitch: -0.0308, LShoulderPitch: 1.4405, LShoulderRoll: 0.1342, LElbowYaw: -1.2465, LElbowRoll: -0.4863, LWristYaw: -0.0285, LHipYawPitch: -0.0633, LHipRoll: 0.0518, LHipPitch: -0.1583, LKneePitch: 0.2556, LAnklePitch: -0.2277, LAnkleRoll: -0.0449, RHipRoll: -0.0468, RHipPitch: -0.1507, RKneePitch: 0.2563, RAnklePitch: -0.2315, RAnkleRoll: 0.0324, RShoulderPitch: 1.4226, RShoulderRoll: -0.1439, RElbowYaw: 1.2889, RElbowRoll: 0.4947, RWristYaw: -0.0316}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.011, AngleY: 0.1971}
- name: Stand#2
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0098, HeadPitch: 0.0228, LShoulderPitch: 1.3702, LShoulderRoll: 0.1264, LElbowYaw: -1.196, LElbowRoll: -0.4724, LWristYaw: 0.0117, LHipYawPitch: -0.0386, LHipRoll: 0.0385, LHipPitch: -0.1752, LKneePitch: 0.1922, LAnklePitch: -0.2339, LAnkleRoll: -0.0291, RHipRoll: -0.0472, RHipPitch: -0.2756, RKneePitch: 0.2703, RAnklePitch: -0.2062, RAnkleRoll: 0.043, RShoulderPitch: 1.4853, RShoulderRoll: -0.1447, RElbowYaw: 1.1592, RElbowRoll: 0.5607, RWristYaw: 0.0514}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0083, AngleY: 0.2667}
- name: Stand#3
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0048, HeadPitch: 0.0147, LShoulderPitch: 1.5065, LShoulderRoll: 0.1218, LElbowYaw: -1.2248, LElbowRoll: -0.5005, LWristYaw: 0.0375, LHipYawPitch: -0.0839, LHipRoll: 0.0817, LHipPitch: -0.1807, LKneePitch: 0.2866, LAnklePitch: -0.1578, LAnkleRoll: -0.0776, RHipRoll: 0.0008, RHipPitch: -0.1671, RKneePitch: 0.3212, RAnklePitch: -0.2026, RAnkleRoll: 0.0, RShoulderPitch: 1.4771, RShoulderRoll: -0.2389, RElbowYaw: 1.1919, RElbowRoll: 0.5517, RWristYaw: 0.0845}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0112, AngleY: 0.1321}
- name: Stand#4
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0349, HeadPitch: -0.0703, LShoulderPitch: 1.4163, LShoulderRoll: 0.1129, LElbowYaw: -1.2018, LElbowRoll: -0.4899, LWristYaw: 0.0981, LHipYawPitch: 0.0128, LHipRoll: 0.0357, LHipPitch: -0.1935, LKneePitch: 0.249, LAnklePitch: -0.1817, LAnkleRoll: -0.0368, RHipRoll: 0.0644, RHipPitch: -0.1476, RKneePitch: 0.275, RAnklePitch: -0.2509, RAnkleRoll: -0.039, RShoulderPitch: 1.423, RShoulderRoll: -0.1837, RElbowYaw: 1.2215, RElbowRoll: 0.586, RWristYaw: 0.1043}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.005, AngleY: 0.1387}
- name: Stand#5
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0178, HeadPitch: -0.0313, LShoulderPitch: 1.5217, LShoulderRoll: 0.1742, LElbowYaw: -1.1924, LElbowRoll: -0.4673, LWristYaw: -0.0205, LHipYawPitch: -0.0163, LHipRoll: 0.0507, LHipPitch: -0.1151, LKneePitch: 0.322, LAnklePitch: -0.2315, LAnkleRoll: 0.1012, RHipRoll: 0.0377, RHipPitch: -0.2256, RKneePitch: 0.3288, RAnklePitch: -0.1272, RAnkleRoll: 0.0006, RShoulderPitch: 1.5182, RShoulderRoll: -0.2269, RElbowYaw: 1.2663, RElbowRoll: 0.4842, RWristYaw: -0.019}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0024, AngleY: 0.0569}
- name: Stand#6
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0163, HeadPitch: -0.0135, LShoulderPitch: 1.4909, LShoulderRoll: 0.2933, LElbowYaw: -1.1588, LElbowRoll: -0.5097, LWristYaw: 0.0675, LHipYawPitch: 0.0487, LHipRoll: -0.0699, LHipPitch: -0.1072, LKneePitch: 0.2416, LAnklePitch: -0.1321, LAnkleRoll: 0.0628, RHipRoll: -0.0246, RHipPitch: -0.2002, RKneePitch: 0.3811, RAnklePitch: -0.1773, RAnkleRoll: 0.0046, RShoulderPitch: 1.4796, RShoulderRoll: -0.0942, RElbowYaw: 1.2388, RElbowRoll: 0.4523, RWristYaw: -0.0982}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0043, AngleY: -0.0165}
- name: Stand#7
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0327, HeadPitch: -0.0299, LShoulderPitch: 1.4548, LShoulderRoll: 0.2145, LElbowYaw: -1.2732, LElbowRoll: -0.5069, LWristYaw: -0.0781, LHipYawPitch: 0.0622, LHipRoll: -0.0098, LHipPitch: -0.1994, LKneePitch: 0.2558, LAnklePitch: -0.1091, LAnkleRoll: 0.0056, RHipRoll: 0.0685, RHipPitch: -0.2453, RKneePitch: 0.3135, RAnklePitch: -0.114, RAnkleRoll: -0.0515, RShoulderPitch: 1.4977, RShoulderRoll: -0.0713, RElbowYaw: 1.1318, RElbowRoll: 0.4659, RWristYaw: -0.0629}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.013, AngleY: 0.0273}
- name: Stand#8
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0702, HeadPitch: 0.0011, LShoulderPitch: 1.5876, LShoulderRoll: 0.1162, LElbowYaw: -1.1675, LElbowRoll: -0.4672, LWristYaw: -0.0248, LHipYawPitch: 0.0464, LHipRoll: 0.0019, LHipPitch: -0.1891, LKneePitch: 0.2855, LAnklePitch: -0.0994, LAnkleRoll: -0.0061, RHipRoll: -0.0355, RHipPitch: -0.141, RKneePitch: 0.3432, RAnklePitch: -0.2066, RAnkleRoll: 0.0325, RShoulderPitch: 1.3961, RShoulderRoll: -0.2359, RElbowYaw: 1.1828, RElbowRoll: 0.5136, RWristYaw: 0.0488}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0138, AngleY: -0.0079}
- name: StandZero
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0, HeadPitch: 0.0017, LShoulderPitch: 0.0179, LShoulderRoll: -0.0002, LElbowYaw: 0.0002, LElbowRoll: -0.0349, LWristYaw: 0.0001, LHipYawPitch: -0.0382, LHipRoll: -0.003, LHipPitch: -0.0262, LKneePitch: -0.0298, LAnklePitch: -0.0323, LAnkleRoll: 0.0006, RHipRoll: 0.003, RHipPitch: -0.0261, RKneePitch: -0.0297, RAnklePitch: -0.0322, RAnkleRoll: -0.0006, RShoulderPitch: 0.0179, RShoulderRoll: 0.0002, RElbowYaw: -0.0002, RElbowRoll: 0.0349, RWristYaw: -0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0104, AngleY: 0.1389}
- name: StandZero#1
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0522, HeadPitch: -0.0002, LShoulderPitch: 0.075, LShoulderRoll: 0.0332, LElbowYaw: -0.0743, LElbowRoll: -0.0395, LWristYaw: 0.0452, LHipYawPitch: -0.157, LHipRoll: 0.0417, LHipPitch: -0.0351, LKneePitch: -0.0754, LAnklePitch: 0.0801, LAnkleRoll: -0.0375, RHipRoll: 0.0372, RHipPitch: -0.0404, RKneePitch: 0.0069, RAnklePitch: 0.0031, RAnkleRoll: -0.0797, RShoulderPitch: 0.077, RShoulderRoll: 0.0556, RElbowYaw: 0.0474, RElbowRoll: 0.0349, RWristYaw: -0.0759}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0259, AngleY: 0.1671}
- name: StandZero#2
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.053, HeadPitch: 0.0027, LShoulderPitch: 0.0519, LShoulderRoll: -0.05, LElbowYaw: -0.0528, LElbowRoll: -0.0349, LWristYaw: 0.0524, LHipYawPitch: -0.0435, LHipRoll: 0.0209, LHipPitch: -0.0069, LKneePitch: 0.0626, LAnklePitch: 0.0094, LAnkleRoll: -0.0676, RHipRoll: 0.064, RHipPitch: 0.0492, RKneePitch: 0.0483, RAnklePitch: -0.0321, RAnkleRoll: -0.0721, RShoulderPitch: 0.0542, RShoulderRoll: -0.0062, RElbowYaw: -0.0124, RElbowRoll: 0.0349, RWristYaw: 0.0173}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0078, AngleY: -0.0126}
- name: StandZero#3
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0986, HeadPitch: -0.0029, LShoulderPitch: 0.0802, LShoulderRoll: 0.0109, LElbowYaw: 0.0213, LElbowRoll: -0.035, LWristYaw: 0.1125, LHipYawPitch: -0.012, LHipRoll: 0.0188, LHipPitch: -0.0243, LKneePitch: -0.0618, LAnklePitch: 0.0223, LAnkleRoll: -0.0261, RHipRoll: 0.0149, RHipPitch: 0.0106, RKneePitch: -0.0755, RAnklePitch: -0.0006, RAnkleRoll: -0.0139, RShoulderPitch: -0.0629, RShoulderRoll: -0.1068, RElbowYaw: 0.0173, RElbowRoll: 0.0349, RWristYaw: 0.042}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0108, AngleY: 0.0964}
- name: StandZero#4
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.1036, HeadPitch: -0.0335, LShoulderPitch: 0.0825, LShoulderRoll: -0.0496, LElbowYaw: 0.062, LElbowRoll: -0.0353, LWristYaw: 0.0371, LHipYawPitch: -0.0639, LHipRoll: -0.0244, LHipPitch: -0.0202, LKneePitch: -0.0928, LAnklePitch: 0.0292, LAnkleRoll: -0.093, RHipRoll: -0.0331, RHipPitch: -0.0303, RKneePitch: 0.0094, RAnklePitch: -0.0624, RAnkleRoll: 0.0029, RShoulderPitch: 0.0323, RShoulderRoll: 0.0233, RElbowYaw: 0.0442, RElbowRoll: 0.0348, RWristYaw: 0.0594}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0212, AngleY: 0.15}
- name: StandZero#5
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0017, HeadPitch: -0.0816, LShoulderPitch: -0.0284, LShoulderRoll: 0.0686, LElbowYaw: -0.0337, LElbowRoll: -0.0349, LWristYaw: -0.0034, LHipYawPitch: -0.0948, LHipRoll: 0.0473, LHipPitch: 0.0067, LKneePitch: -0.027, LAnklePitch: -0.0622, LAnkleRoll: -0.0408, RHipRoll: 0.0459, RHipPitch: -0.1204, RKneePitch: 0.0353, RAnklePitch: 0.0028, RAnkleRoll: 0.002, RShoulderPitch: 0.0182, RShoulderRoll: -0.0487, RElbowYaw: -0.0428, RElbowRoll: 0.0353, RWristYaw: 0.0225}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0224, AngleY: 0.1745}
- name: StandZero#6
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0371, HeadPitch: 0.0151, LShoulderPitch: -0.0068, LShoulderRoll: 0.0484, LElbowYaw: -0.016, LElbowRoll: -0.0349, LWristYaw: 0.0613, LHipYawPitch: 0.0483, LHipRoll: 0.0439, LHipPitch: -0.0636, LKneePitch: 0.0461, LAnklePitch: 0.0753, LAnkleRoll: -0.0224, RHipRoll: -0.0099, RHipPitch: 0.0341, RKneePitch: 0.0108, RAnklePitch: 0.0119, RAnkleRoll: 0.0374, RShoulderPitch: 0.116, RShoulderRoll: 0.0786, RElbowYaw: -0.0436, RElbowRoll: 0.0353, RWristYaw: 0.0846}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0411, AngleY: -0.0689}
- name: StandZero#7
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: -0.0803, HeadPitch: 0.0778, LShoulderPitch: -0.006, LShoulderRoll: -0.0394, LElbowYaw: -0.0096, LElbowRoll: -0.0349, LWristYaw: -0.0785, LHipYawPitch: -0.1017, LHipRoll: -0.0375, LHipPitch: -0.0519, LKneePitch: -0.0958, LAnklePitch: 0.0642, LAnkleRoll: 0.0386, RHipRoll: 0.0281, RHipPitch: -0.1072, RKneePitch: 0.0002, RAnklePitch: 0.0227, RAnkleRoll: -0.0088, RShoulderPitch: 0.0347, RShoulderRoll: 0.03, RElbowYaw: 0.0763, RElbowRoll: 0.0539, RWristYaw: -0.0261}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0127, AngleY: 0.1794}
- name: StandZero#8
  class: standing
  pose: Stand
  family: Standing
  joints: {HeadYaw: 0.0565, HeadPitch: -0.0511, LShoulderPitch: 0.0389, LShoulderRoll: 0.0411, LElbowYaw: 0.0274, LElbowRoll: -0.0351, LWristYaw: 0.0285, LHipYawPitch: -0.058, LHipRoll: -0.0485, LHipPitch: -0.0007, LKneePitch: -0.0183, LAnklePitch: 0.0043, LAnkleRoll: 0.0272, RHipRoll: -0.0253, RHipPitch: -0.0328, RKneePitch: 0.0544, RAnklePitch: -0.0407, RAnkleRoll: 0.028, RShoulderPitch: 0.03, RShoulderRoll: 0.0147, RElbowYaw: 0.0133, RElbowRoll: 0.0349, RWristYaw: -0.0536}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0106, AngleY: 0.0812}
- name: Crouch
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0, HeadPitch: -0.0005, LShoulderPitch: 0.9137, LShoulderRoll: 0.0987, LElbowYaw: -1.1985, LElbowRoll: -0.9942, LWristYaw: -0.0002, LHipYawPitch: -0.011, LHipRoll: 0.0001, LHipPitch: -0.8557, LKneePitch: 2.116, LAnklePitch: -1.1911, LAnkleRoll: 0.0013, RHipRoll: 0.0004, RHipPitch: -0.858, RKneePitch: 2.1158, RAnklePitch: -1.1885, RAnkleRoll: -0.0008, RShoulderPitch: 0.9137, RShoulderRoll: -0.0987, RElbowYaw: 1.1985, RElbowRoll: 0.9942, RWristYaw: 0.0002}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0241, AngleY: -0.0376}
- name: Crouch#1
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0354, HeadPitch: -0.038, LShoulderPitch: 0.9511, LShoulderRoll: 0.0586, LElbowYaw: -1.1104, LElbowRoll: -1.0423, LWristYaw: 0.1326, LHipYawPitch: 0.0314, LHipRoll: 0.0566, LHipPitch: -0.843, LKneePitch: 2.1159, LAnklePitch: -1.1928, LAnkleRoll: -0.0577, RHipRoll: 0.0188, RHipPitch: -0.8497, RKneePitch: 2.1159, RAnklePitch: -1.1876, RAnkleRoll: -0.0092, RShoulderPitch: 0.9604, RShoulderRoll: -0.1137, RElbowYaw: 1.2164, RElbowRoll: 1.0564, RWristYaw: -0.0073}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0293, AngleY: -0.0777}
- name: Crouch#2
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.005, HeadPitch: -0.0136, LShoulderPitch: 0.9756, LShoulderRoll: 0.0832, LElbowYaw: -1.2544, LElbowRoll: -0.9799, LWristYaw: -0.0248, LHipYawPitch: 0.0767, LHipRoll: 0.0234, LHipPitch: -0.8167, LKneePitch: 2.117, LAnklePitch: -1.1402, LAnkleRoll: -0.0064, RHipRoll: 0.0009, RHipPitch: -0.7192, RKneePitch: 2.0742, RAnklePitch: -1.1908, RAnkleRoll: 0.0374, RShoulderPitch: 0.9767, RShoulderRoll: -0.1033, RElbowYaw: 1.2149, RElbowRoll: 0.9836, RWristYaw: 0.1045}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0629, AngleY: -0.191}
- name: Crouch#3
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0355, HeadPitch: 0.0395, LShoulderPitch: 0.88, LShoulderRoll: 0.1787, LElbowYaw: -1.225, LElbowRoll: -0.9982, LWristYaw: -0.0026, LHipYawPitch: -0.0075, LHipRoll: -0.0227, LHipPitch: -0.9198, LKneePitch: 2.0883, LAnklePitch: -1.1893, LAnkleRoll: 0.0705, RHipRoll: 0.0242, RHipPitch: -0.8453, RKneePitch: 2.1041, RAnklePitch: -1.1937, RAnkleRoll: 0.0269, RShoulderPitch: 0.9826, RShoulderRoll: -0.0263, RElbowYaw: 1.2227, RElbowRoll: 0.9286, RWristYaw: -0.0281}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0684, AngleY: 0.0512}
- name: Crouch#4
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.001, HeadPitch: 0.0677, LShoulderPitch: 0.9823, LShoulderRoll: 0.0919, LElbowYaw: -1.1636, LElbowRoll: -0.9949, LWristYaw: -0.0718, LHipYawPitch: 0.0236, LHipRoll: 0.0381, LHipPitch: -0.8294, LKneePitch: 2.1173, LAnklePitch: -1.1906, LAnkleRoll: -0.0454, RHipRoll: 0.0379, RHipPitch: -0.8296, RKneePitch: 2.1158, RAnklePitch: -1.1874, RAnkleRoll: -0.0169, RShoulderPitch: 0.9229, RShoulderRoll: -0.1108, RElbowYaw: 1.2618, RElbowRoll: 0.9692, RWristYaw: -0.063}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0314, AngleY: -0.0907}
- name: Crouch#5
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0434, HeadPitch: 0.0306, LShoulderPitch: 0.8573, LShoulderRoll: 0.0517, LElbowYaw: -1.2278, LElbowRoll: -1.0372, LWristYaw: -0.0204, LHipYawPitch: -0.0306, LHipRoll: -0.0426, LHipPitch: -0.903, LKneePitch: 2.1164, LAnklePitch: -1.1722, LAnkleRoll: 0.0034, RHipRoll: 0.0125, RHipPitch: -0.8775, RKneePitch: 2.1135, RAnklePitch: -1.1922, RAnkleRoll: -0.0239, RShoulderPitch: 0.9961, RShoulderRoll: -0.113, RElbowYaw: 1.2213, RElbowRoll: 1.02, RWristYaw: -0.0908}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0101, AngleY: 0.002}
- name: Crouch#6
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0876, HeadPitch: 0.0736, LShoulderPitch: 0.9614, LShoulderRoll: 0.1131, LElbowYaw: -1.2303, LElbowRoll: -1.0385, LWristYaw: -0.0079, LHipYawPitch: -0.0334, LHipRoll: 0.0331, LHipPitch: -0.8383, LKneePitch: 2.1157, LAnklePitch: -1.1917, LAnkleRoll: -0.0248, RHipRoll: -0.0076, RHipPitch: -0.8508, RKneePitch: 2.1166, RAnklePitch: -1.1816, RAnkleRoll: 0.005, RShoulderPitch: 1.0328, RShoulderRoll: -0.0926, RElbowYaw: 1.2154, RElbowRoll: 0.984, RWristYaw: 0.05}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0249, AngleY: -0.0376}
- name: Crouch#7
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: 0.0517, HeadPitch: 0.0328, LShoulderPitch: 0.8495, LShoulderRoll: 0.037, LElbowYaw: -1.2465, LElbowRoll: -0.988, LWristYaw: -0.0378, LHipYawPitch: -0.1026, LHipRoll: -0.0154, LHipPitch: -0.8873, LKneePitch: 2.1063, LAnklePitch: -1.1933, LAnkleRoll: 0.0098, RHipRoll: -0.0157, RHipPitch: -0.8906, RKneePitch: 2.1021, RAnklePitch: -1.1885, RAnkleRoll: 0.0188, RShoulderPitch: 0.8805, RShoulderRoll: -0.1282, RElbowYaw: 1.2364, RElbowRoll: 1.0769, RWristYaw: 0.0696}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0169, AngleY: 0.0729}
- name: Crouch#8
  class: crouching
  pose: Crouch
  family: Crouching
  joints: {HeadYaw: -0.0158, HeadPitch: 0.0051, LShoulderPitch: 0.928, LShoulderRoll: 0.0068, LElbowYaw: -1.1382, LElbowRoll: -0.9536, LWristYaw: -0.0243, LHipYawPitch: 0.0197, LHipRoll: -0.0205, LHipPitch: -0.8316, LKneePitch: 2.1156, LAnklePitch: -1.1796, LAnkleRoll: -0.0133, RHipRoll: 0.0098, RHipPitch: -0.8652, RKneePitch: 2.1169, RAnklePitch: -1.1435, RAnkleRoll: -0.0212, RShoulderPitch: 0.9501, RShoulderRoll: -0.1188, RElbowYaw: 1.2163, RElbowRoll: 0.9856, RWristYaw: -0.017}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0212, AngleY: -0.0979}
- name: Frog
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0001, HeadPitch: 0.0028, LShoulderPitch: 0.8965, LShoulderRoll: 0.7898, LElbowYaw: -1.4863, LElbowRoll: -0.4631, LWristYaw: -0.0001, LHipYawPitch: -0.3361, LHipRoll: -0.38, LHipPitch: -1.1937, LKneePitch: 2.1151, LAnklePitch: -0.8612, LAnkleRoll: 0.3524, RHipRoll: 0.38, RHipPitch: -1.1926, RKneePitch: 2.1151, RAnklePitch: -0.8619, RAnkleRoll: -0.3521, RShoulderPitch: 0.8965, RShoulderRoll: -0.7898, RElbowYaw: 1.4863, RElbowRoll: 0.4631, RWristYaw: 0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0035, AngleY: 0.2331}
- name: Frog#1
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0533, HeadPitch: -0.0294, LShoulderPitch: 0.7833, LShoulderRoll: 0.7734, LElbowYaw: -1.5325, LElbowRoll: -0.4793, LWristYaw: -0.0443, LHipYawPitch: -0.2885, LHipRoll: -0.3802, LHipPitch: -1.2046, LKneePitch: 2.1159, LAnklePitch: -0.9219, LAnkleRoll: 0.3524, RHipRoll: 0.3799, RHipPitch: -1.2337, RKneePitch: 2.1142, RAnklePitch: -0.8997, RAnkleRoll: -0.3169, RShoulderPitch: 0.923, RShoulderRoll: -0.7187, RElbowYaw: 1.4759, RElbowRoll: 0.3993, RWristYaw: -0.0569}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0028, AngleY: 0.263}
- name: Frog#2
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0721, HeadPitch: -0.0925, LShoulderPitch: 0.9282, LShoulderRoll: 0.8257, LElbowYaw: -1.5568, LElbowRoll: -0.5456, LWristYaw: 0.0476, LHipYawPitch: -0.2622, LHipRoll: -0.3803, LHipPitch: -1.1954, LKneePitch: 2.1135, LAnklePitch: -0.8655, LAnkleRoll: 0.4218, RHipRoll: 0.3805, RHipPitch: -1.1853, RKneePitch: 2.0685, RAnklePitch: -0.854, RAnkleRoll: -0.3834, RShoulderPitch: 0.9485, RShoulderRoll: -0.8598, RElbowYaw: 1.4789, RElbowRoll: 0.4656, RWristYaw: 0.0291}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.063, AngleY: 0.1935}
- name: Frog#3
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0081, HeadPitch: 0.0027, LShoulderPitch: 0.8657, LShoulderRoll: 0.7856, LElbowYaw: -1.5152, LElbowRoll: -0.4075, LWristYaw: 0.0202, LHipYawPitch: -0.3166, LHipRoll: -0.3799, LHipPitch: -1.13, LKneePitch: 2.1151, LAnklePitch: -0.8221, LAnkleRoll: 0.3252, RHipRoll: 0.3802, RHipPitch: -1.2184, RKneePitch: 2.1147, RAnklePitch: -0.7562, RAnkleRoll: -0.3376, RShoulderPitch: 0.9687, RShoulderRoll: -0.8349, RElbowYaw: 1.5037, RElbowRoll: 0.4358, RWristYaw: 0.0161}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: 0.0182, AngleY: 0.1155}
- name: Frog#4
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.0291, HeadPitch: 0.0196, LShoulderPitch: 0.9144, LShoulderRoll: 0.8048, LElbowYaw: -1.4841, LElbowRoll: -0.4925, LWristYaw: 0.0379, LHipYawPitch: -0.3217, LHipRoll: -0.3802, LHipPitch: -1.1505, LKneePitch: 2.1163, LAnklePitch: -0.9094, LAnkleRoll: 0.3599, RHipRoll: 0.3797, RHipPitch: -1.1909, RKneePitch: 2.1138, RAnklePitch: -0.8889, RAnkleRoll: -0.2784, RShoulderPitch: 0.9379, RShoulderRoll: -0.7921, RElbowYaw: 1.4203, RElbowRoll: 0.4718, RWristYaw: -0.0407}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0072, AngleY: 0.2244}
- name: Frog#5
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0866, HeadPitch: -0.0047, LShoulderPitch: 0.8949, LShoulderRoll: 0.7828, LElbowYaw: -1.4444, LElbowRoll: -0.3749, LWristYaw: 0.0383, LHipYawPitch: -0.3207, LHipRoll: -0.3801, LHipPitch: -1.2459, LKneePitch: 2.1163, LAnklePitch: -0.8494, LAnkleRoll: 0.3895, RHipRoll: 0.3807, RHipPitch: -1.2906, RKneePitch: 2.1133, RAnklePitch: -0.785, RAnkleRoll: -0.3692, RShoulderPitch: 0.8737, RShoulderRoll: -0.8143, RElbowYaw: 1.5021, RElbowRoll: 0.4118, RWristYaw: -0.0262}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 0.0045, AngleY: 0.2452}
- name: Frog#6
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.0563, HeadPitch: -0.0386, LShoulderPitch: 0.9069, LShoulderRoll: 0.7941, LElbowYaw: -1.4789, LElbowRoll: -0.3913, LWristYaw: -0.0544, LHipYawPitch: -0.377, LHipRoll: -0.3809, LHipPitch: -1.1965, LKneePitch: 2.0875, LAnklePitch: -0.8137, LAnkleRoll: 0.3338, RHipRoll: 0.3802, RHipPitch: -1.1218, RKneePitch: 2.1168, RAnklePitch: -0.9592, RAnkleRoll: -0.3179, RShoulderPitch: 0.8447, RShoulderRoll: -0.7687, RElbowYaw: 1.4973, RElbowRoll: 0.4794, RWristYaw: -0.0037}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0282, AngleY: 0.2512}
- name: Frog#7
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: -0.0453, HeadPitch: 0.0778, LShoulderPitch: 0.9337, LShoulderRoll: 0.7272, LElbowYaw: -1.5662, LElbowRoll: -0.381, LWristYaw: -0.0044, LHipYawPitch: -0.388, LHipRoll: -0.3807, LHipPitch: -1.1946, LKneePitch: 2.1154, LAnklePitch: -0.8692, LAnkleRoll: 0.3387, RHipRoll: 0.3801, RHipPitch: -1.2804, RKneePitch: 2.1146, RAnklePitch: -0.8121, RAnkleRoll: -0.2944, RShoulderPitch: 0.8797, RShoulderRoll: -0.7928, RElbowYaw: 1.4481, RElbowRoll: 0.3787, RWristYaw: -0.0272}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 0.0174, AngleY: 0.2799}
- name: Frog#8
  class: frog
  pose: Frog
  family: Sitting
  joints: {HeadYaw: 0.0529, HeadPitch: 0.0588, LShoulderPitch: 0.9133, LShoulderRoll: 0.829, LElbowYaw: -1.5019, LElbowRoll: -0.4424, LWristYaw: -0.0209, LHipYawPitch: -0.2983, LHipRoll: -0.3812, LHipPitch: -1.204, LKneePitch: 2.1167, LAnklePitch: -0.996, LAnkleRoll: 0.4028, RHipRoll: 0.3799, RHipPitch: -1.2077, RKneePitch: 2.1068, RAnklePitch: -0.964, RAnkleRoll: -0.316, RShoulderPitch: 0.9139, RShoulderRoll: -0.7775, RElbowYaw: 1.5082, RElbowRoll: 0.5282, RWristYaw: -0.0137}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0164, AngleY: 0.3227}
- name: Knee
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.0, HeadPitch: -0.0006, LShoulderPitch: 2.063, LShoulderRoll: 0.1744, LElbowYaw: -0.6373, LElbowRoll: -0.2509, LWristYaw: -0.146, LHipYawPitch: 0.0145, LHipRoll: -0.0113, LHipPitch: 0.1066, LKneePitch: 1.6186, LAnklePitch: 0.8174, LAnkleRoll: 0.0002, RHipRoll: 0.0112, RHipPitch: 0.1065, RKneePitch: 1.6185, RAnklePitch: 0.8174, RAnkleRoll: -0.0002, RShoulderPitch: 2.063, RShoulderRoll: -0.1744, RElbowYaw: 0.6373, RElbowRoll: 0.2509, RWristYaw: 0.146}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0242, AngleY: -0.0461}
- name: Knee#1
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0384, HeadPitch: -0.004, LShoulderPitch: 2.0213, LShoulderRoll: 0.1322, LElbowYaw: -0.6053, LElbowRoll: -0.3417, LWristYaw: -0.0801, LHipYawPitch: 0.0153, LHipRoll: 0.0271, LHipPitch: 0.0756, LKneePitch: 1.5573, LAnklePitch: 0.6907, LAnkleRoll: -0.0338, RHipRoll: 0.0228, RHipPitch: 0.1049, RKneePitch: 1.5429, RAnklePitch: 0.7823, RAnkleRoll: 0.0494, RShoulderPitch: 1.9937, RShoulderRoll: -0.2354, RElbowYaw: 0.7148, RElbowRoll: 0.281, RWristYaw: 0.1908}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0078, AngleY: 0.0447}
- name: Knee#2
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0103, HeadPitch: 0.0146, LShoulderPitch: 2.0771, LShoulderRoll: 0.2553, LElbowYaw: -0.6577, LElbowRoll: -0.2231, LWristYaw: -0.1799, LHipYawPitch: -0.022, LHipRoll: -0.0291, LHipPitch: 0.039, LKneePitch: 1.5522, LAnklePitch: 0.9212, LAnkleRoll: -0.0491, RHipRoll: -0.022, RHipPitch: 0.1106, RKneePitch: 1.5202, RAnklePitch: 0.9165, RAnkleRoll: 0.0279, RShoulderPitch: 1.9928, RShoulderRoll: -0.1737, RElbowYaw: 0.6751, RElbowRoll: 0.1841, RWristYaw: 0.2158}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0018, AngleY: 0.112}
- name: Knee#3
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0747, HeadPitch: -0.0166, LShoulderPitch: 2.0795, LShoulderRoll: 0.1757, LElbowYaw: -0.6657, LElbowRoll: -0.3027, LWristYaw: -0.1811, LHipYawPitch: 0.0642, LHipRoll: -0.0271, LHipPitch: 0.0331, LKneePitch: 1.6544, LAnklePitch: 0.816, LAnkleRoll: 0.0822, RHipRoll: 0.0285, RHipPitch: 0.0729, RKneePitch: 1.6074, RAnklePitch: 0.8628, RAnkleRoll: 0.0374, RShoulderPitch: 2.0568, RShoulderRoll: -0.1376, RElbowYaw: 0.6394, RElbowRoll: 0.1665, RWristYaw: 0.173}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0247, AngleY: -0.0401}
- name: Knee#4
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0242, HeadPitch: 0.0858, LShoulderPitch: 2.0695, LShoulderRoll: 0.117, LElbowYaw: -0.646, LElbowRoll: -0.1586, LWristYaw: -0.1648, LHipYawPitch: -0.031, LHipRoll: -0.0011, LHipPitch: 0.1232, LKneePitch: 1.6358, LAnklePitch: 0.7894, LAnkleRoll: -0.0102, RHipRoll: 0.0509, RHipPitch: 0.103, RKneePitch: 1.6526, RAnklePitch: 0.931, RAnkleRoll: 0.0142, RShoulderPitch: 2.0751, RShoulderRoll: -0.1662, RElbowYaw: 0.5874, RElbowRoll: 0.3002, RWristYaw: 0.1158}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0194, AngleY: -0.0477}
- name: Knee#5
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: 0.084, HeadPitch: -0.0194, LShoulderPitch: 2.0788, LShoulderRoll: 0.1672, LElbowYaw: -0.558, LElbowRoll: -0.151, LWristYaw: -0.1415, LHipYawPitch: 0.0133, LHipRoll: -0.0211, LHipPitch: 0.0979, LKneePitch: 1.6193, LAnklePitch: 0.8432, LAnkleRoll: 0.0376, RHipRoll: 0.0211, RHipPitch: 0.11, RKneePitch: 1.6037, RAnklePitch: 0.8811, RAnkleRoll: -0.0186, RShoulderPitch: 2.0588, RShoulderRoll: -0.178, RElbowYaw: 0.6306, RElbowRoll: 0.2218, RWristYaw: 0.1447}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0238, AngleY: -0.0363}
- name: Knee#6
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0206, HeadPitch: 0.0315, LShoulderPitch: 2.0781, LShoulderRoll: 0.1117, LElbowYaw: -0.6278, LElbowRoll: -0.2742, LWristYaw: -0.1823, LHipYawPitch: -0.0507, LHipRoll: -0.0794, LHipPitch: 0.0591, LKneePitch: 1.6327, LAnklePitch: 0.8346, LAnkleRoll: 0.0379, RHipRoll: -0.0523, RHipPitch: 0.0743, RKneePitch: 1.7551, RAnklePitch: 0.7952, RAnkleRoll: -0.0567, RShoulderPitch: 1.9861, RShoulderRoll: -0.1667, RElbowYaw: 0.7022, RElbowRoll: 0.2317, RWristYaw: 0.223}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.018, AngleY: 0.033}
- name: Knee#7
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0173, HeadPitch: 0.0588, LShoulderPitch: 2.043, LShoulderRoll: 0.1476, LElbowYaw: -0.6404, LElbowRoll: -0.1866, LWristYaw: -0.1242, LHipYawPitch: 0.0314, LHipRoll: -0.1089, LHipPitch: 0.1001, LKneePitch: 1.6462, LAnklePitch: 0.8533, LAnkleRoll: 0.0394, RHipRoll: 0.0703, RHipPitch: 0.0619, RKneePitch: 1.6853, RAnklePitch: 0.7148, RAnkleRoll: 0.0357, RShoulderPitch: 2.0699, RShoulderRoll: -0.0624, RElbowYaw: 0.6352, RElbowRoll: 0.1392, RWristYaw: 0.1747}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0355, AngleY: -0.0783}
- name: Knee#8
  class: kneeling
  pose: Knee
  family: Kneeling
  joints: {HeadYaw: -0.0981, HeadPitch: -0.0547, LShoulderPitch: 2.0772, LShoulderRoll: 0.1736, LElbowYaw: -0.6976, LElbowRoll: -0.1861, LWristYaw: -0.164, LHipYawPitch: 0.0105, LHipRoll: 0.0548, LHipPitch: 0.0814, LKneePitch: 1.5181, LAnklePitch: 0.8207, LAnkleRoll: 0.0743, RHipRoll: 0.0311, RHipPitch: 0.0455, RKneePitch: 1.6107, RAnklePitch: 0.9034, RAnkleRoll: 0.0664, RShoulderPitch: 2.0567, RShoulderRoll: -0.1159, RElbowYaw: 0.6264, RElbowRoll: 0.3277, RWristYaw: 0.0808}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.012, AngleY: 0.0816}
- name: Sit
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0, HeadPitch: -0.0005, LShoulderPitch: 1.0275, LShoulderRoll: -0.2063, LElbowYaw: -0.1339, LElbowRoll: -0.0383, LWristYaw: -0.0, LHipYawPitch: -0.0049, LHipRoll: 0.6492, LHipPitch: -1.5336, LKneePitch: -0.0111, LAnklePitch: 0.4507, LAnkleRoll: 0.0031, RHipRoll: -0.6492, RHipPitch: -1.5336, RKneePitch: -0.0111, RAnklePitch: 0.4507, RAnkleRoll: -0.003, RShoulderPitch: 1.0275, RShoulderRoll: 0.2063, RElbowYaw: 0.1339, RElbowRoll: 0.0383, RWristYaw: 0.0}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0236, AngleY: -0.0376}
- name: Sit#1
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0146, HeadPitch: 0.1621, LShoulderPitch: 1.0178, LShoulderRoll: -0.1285, LElbowYaw: -0.105, LElbowRoll: -0.0347, LWristYaw: -0.0233, LHipYawPitch: -0.0291, LHipRoll: 0.6447, LHipPitch: -1.5368, LKneePitch: -0.02, LAnklePitch: 0.4759, LAnkleRoll: -0.0356, RHipRoll: -0.5797, RHipPitch: -1.5206, RKneePitch: -0.0507, RAnklePitch: 0.4954, RAnkleRoll: 0.0094, RShoulderPitch: 1.0728, RShoulderRoll: 0.1558, RElbowYaw: 0.1149, RElbowRoll: 0.0631, RWristYaw: -0.0305}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0278, AngleY: -0.0178}
- name: Sit#2
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0392, HeadPitch: -0.0156, LShoulderPitch: 0.9818, LShoulderRoll: -0.2667, LElbowYaw: -0.1674, LElbowRoll: -0.0346, LWristYaw: -0.0027, LHipYawPitch: 0.0137, LHipRoll: 0.6199, LHipPitch: -1.5361, LKneePitch: -0.0091, LAnklePitch: 0.3582, LAnkleRoll: -0.0735, RHipRoll: -0.5825, RHipPitch: -1.5007, RKneePitch: -0.0775, RAnklePitch: 0.4141, RAnkleRoll: 0.0292, RShoulderPitch: 1.0113, RShoulderRoll: 0.2944, RElbowYaw: 0.1564, RElbowRoll: 0.0346, RWristYaw: 0.0174}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.026, AngleY: -0.0461}
- name: Sit#3
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0213, HeadPitch: 0.0551, LShoulderPitch: 1.0814, LShoulderRoll: -0.1933, LElbowYaw: -0.0793, LElbowRoll: -0.0347, LWristYaw: 0.0395, LHipYawPitch: -0.0728, LHipRoll: 0.564, LHipPitch: -1.5363, LKneePitch: 0.0192, LAnklePitch: 0.4491, LAnkleRoll: -0.0415, RHipRoll: -0.6972, RHipPitch: -1.531, RKneePitch: -0.0048, RAnklePitch: 0.4879, RAnkleRoll: 0.034, RShoulderPitch: 1.0147, RShoulderRoll: 0.2059, RElbowYaw: 0.2106, RElbowRoll: 0.0346, RWristYaw: 0.0143}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0048, AngleY: -0.0026}
- name: Sit#4
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0065, HeadPitch: -0.0183, LShoulderPitch: 1.1015, LShoulderRoll: -0.218, LElbowYaw: -0.1301, LElbowRoll: -0.0346, LWristYaw: 0.02, LHipYawPitch: -0.0134, LHipRoll: 0.6244, LHipPitch: -1.4898, LKneePitch: -0.0934, LAnklePitch: 0.4248, LAnkleRoll: 0.0049, RHipRoll: -0.7529, RHipPitch: -1.5364, RKneePitch: 0.0099, RAnklePitch: 0.3982, RAnkleRoll: -0.0463, RShoulderPitch: 0.9472, RShoulderRoll: 0.2681, RElbowYaw: 0.2022, RElbowRoll: 0.1057, RWristYaw: -0.0343}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.011, AngleY: -0.0296}
- name: Sit#5
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0694, HeadPitch: -0.0438, LShoulderPitch: 1.0766, LShoulderRoll: -0.1838, LElbowYaw: -0.0843, LElbowRoll: -0.0347, LWristYaw: -0.0222, LHipYawPitch: 0.0213, LHipRoll: 0.6274, LHipPitch: -1.5241, LKneePitch: 0.0096, LAnklePitch: 0.3684, LAnkleRoll: 0.0777, RHipRoll: -0.668, RHipPitch: -1.5127, RKneePitch: -0.0322, RAnklePitch: 0.4605, RAnkleRoll: -0.0539, RShoulderPitch: 1.0801, RShoulderRoll: 0.1493, RElbowYaw: 0.0939, RElbowRoll: 0.1768, RWristYaw: 0.0391}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0201, AngleY: -0.0603}
- name: Sit#6
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0624, HeadPitch: -0.0047, LShoulderPitch: 0.9859, LShoulderRoll: -0.2377, LElbowYaw: -0.1324, LElbowRoll: -0.0346, LWristYaw: 0.0537, LHipYawPitch: -0.0126, LHipRoll: 0.5627, LHipPitch: -1.5213, LKneePitch: -0.0041, LAnklePitch: 0.5192, LAnkleRoll: 0.0226, RHipRoll: -0.5898, RHipPitch: -1.5359, RKneePitch: 0.0187, RAnklePitch: 0.4555, RAnkleRoll: 0.0987, RShoulderPitch: 0.9811, RShoulderRoll: 0.2003, RElbowYaw: 0.1699, RElbowRoll: 0.0346, RWristYaw: 0.0508}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: -0.0221, AngleY: -0.0492}
- name: Sit#7
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0215, HeadPitch: -0.0077, LShoulderPitch: 1.0299, LShoulderRoll: -0.2632, LElbowYaw: -0.0862, LElbowRoll: -0.0346, LWristYaw: -0.0551, LHipYawPitch: 0.0242, LHipRoll: 0.6462, LHipPitch: -1.4856, LKneePitch: -0.0467, LAnklePitch: 0.5481, LAnkleRoll: 0.0553, RHipRoll: -0.6436, RHipPitch: -1.4725, RKneePitch: -0.0274, RAnklePitch: 0.4444, RAnkleRoll: 0.0215, RShoulderPitch: 1.0673, RShoulderRoll: 0.2052, RElbowYaw: 0.1415, RElbowRoll: 0.0931, RWristYaw: -0.0213}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: -0.0289, AngleY: -0.0997}
- name: Sit#8
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0998, HeadPitch: -0.0543, LShoulderPitch: 1.0454, LShoulderRoll: -0.2487, LElbowYaw: -0.1208, LElbowRoll: -0.0552, LWristYaw: -0.0031, LHipYawPitch: -0.0906, LHipRoll: 0.5627, LHipPitch: -1.5395, LKneePitch: 0.0181, LAnklePitch: 0.423, LAnkleRoll: 0.0129, RHipRoll: -0.6081, RHipPitch: -1.4954, RKneePitch: -0.0737, RAnklePitch: 0.4155, RAnkleRoll: -0.0137, RShoulderPitch: 1.0013, RShoulderRoll: 0.1955, RElbowYaw: 0.0317, RElbowRoll: 0.0347, RWristYaw: -0.0647}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -0.0091, AngleY: 0.0201}
- name: SitRelax
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0001, HeadPitch: -0.0033, LShoulderPitch: 1.8836, LShoulderRoll: 0.1114, LElbowYaw: -1.1475, LElbowRoll: -0.0474, LWristYaw: 0.0, LHipYawPitch: 0.0078, LHipRoll: -0.001, LHipPitch: -1.5336, LKneePitch: 0.642, LAnklePitch: -0.4596, LAnkleRoll: 0.0, RHipRoll: -0.0009, RHipPitch: -1.5333, RKneePitch: 0.6424, RAnklePitch: -0.4596, RAnkleRoll: -0.0, RShoulderPitch: 1.8761, RShoulderRoll: -0.1076, RElbowYaw: 1.1477, RElbowRoll: 0.0526, RWristYaw: -0.0}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0408, AngleY: -0.257}
- name: SitRelax#1
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0985, HeadPitch: 0.0103, LShoulderPitch: 1.9432, LShoulderRoll: 0.149, LElbowYaw: -1.113, LElbowRoll: -0.0525, LWristYaw: -0.0006, LHipYawPitch: -0.0065, LHipRoll: -0.0566, LHipPitch: -1.5252, LKneePitch: 0.6943, LAnklePitch: -0.4141, LAnkleRoll: -0.0652, RHipRoll: -0.0121, RHipPitch: -1.5145, RKneePitch: 0.6764, RAnklePitch: -0.5084, RAnkleRoll: -0.014, RShoulderPitch: 1.9145, RShoulderRoll: -0.1628, RElbowYaw: 1.1188, RElbowRoll: 0.0613, RWristYaw: -0.1011}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0413, AngleY: -0.2822}
- name: SitRelax#2
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0756, HeadPitch: -0.0454, LShoulderPitch: 1.944, LShoulderRoll: 0.125, LElbowYaw: -1.1074, LElbowRoll: -0.1062, LWristYaw: 0.0354, LHipYawPitch: -0.0068, LHipRoll: 0.0579, LHipPitch: -1.5143, LKneePitch: 0.6619, LAnklePitch: -0.4392, LAnkleRoll: 0.0885, RHipRoll: -0.0461, RHipPitch: -1.5367, RKneePitch: 0.7232, RAnklePitch: -0.4978, RAnkleRoll: -0.0785, RShoulderPitch: 1.856, RShoulderRoll: -0.0696, RElbowYaw: 1.0604, RElbowRoll: 0.0437, RWristYaw: 0.1117}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0486, AngleY: -0.2683}
- name: SitRelax#3
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0083, HeadPitch: 0.0023, LShoulderPitch: 1.849, LShoulderRoll: 0.0888, LElbowYaw: -1.2347, LElbowRoll: -0.0458, LWristYaw: 0.0056, LHipYawPitch: 0.1048, LHipRoll: -0.0375, LHipPitch: -1.5363, LKneePitch: 0.5992, LAnklePitch: -0.479, LAnkleRoll: 0.0285, RHipRoll: -0.0245, RHipPitch: -1.5348, RKneePitch: 0.6014, RAnklePitch: -0.4156, RAnkleRoll: -0.0564, RShoulderPitch: 1.847, RShoulderRoll: -0.1134, RElbowYaw: 1.1486, RElbowRoll: 0.0435, RWristYaw: -0.0326}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0404, AngleY: -0.293}
- name: SitRelax#4
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0393, HeadPitch: -0.0411, LShoulderPitch: 1.9599, LShoulderRoll: 0.1491, LElbowYaw: -1.0509, LElbowRoll: -0.0581, LWristYaw: 0.0286, LHipYawPitch: 0.0518, LHipRoll: -0.0927, LHipPitch: -1.5233, LKneePitch: 0.6294, LAnklePitch: -0.4205, LAnkleRoll: 0.0021, RHipRoll: -0.0657, RHipPitch: -1.4851, RKneePitch: 0.5773, RAnklePitch: -0.4565, RAnkleRoll: -0.0009, RShoulderPitch: 1.8597, RShoulderRoll: -0.1037, RElbowYaw: 1.1556, RElbowRoll: 0.1208, RWristYaw: -0.051}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0504, AngleY: -0.2903}
- name: SitRelax#5
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0627, HeadPitch: 0.0297, LShoulderPitch: 1.8889, LShoulderRoll: 0.1143, LElbowYaw: -1.1628, LElbowRoll: -0.0493, LWristYaw: 0.0414, LHipYawPitch: 0.0402, LHipRoll: -0.0005, LHipPitch: -1.4995, LKneePitch: 0.633, LAnklePitch: -0.5772, LAnkleRoll: 0.0545, RHipRoll: -0.0299, RHipPitch: -1.5015, RKneePitch: 0.6413, RAnklePitch: -0.4779, RAnkleRoll: -0.0072, RShoulderPitch: 1.9146, RShoulderRoll: -0.1129, RElbowYaw: 1.14, RElbowRoll: 0.0468, RWristYaw: 0.0478}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0438, AngleY: -0.2977}
- name: SitRelax#6
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: 0.0205, HeadPitch: -0.0253, LShoulderPitch: 1.9069, LShoulderRoll: 0.0476, LElbowYaw: -1.1562, LElbowRoll: -0.0447, LWristYaw: 0.0593, LHipYawPitch: -0.0152, LHipRoll: 0.0105, LHipPitch: -1.532, LKneePitch: 0.7379, LAnklePitch: -0.5096, LAnkleRoll: 0.0787, RHipRoll: 0.0142, RHipPitch: -1.4673, RKneePitch: 0.5817, RAnklePitch: -0.4322, RAnkleRoll: -0.0821, RShoulderPitch: 1.9183, RShoulderRoll: -0.1029, RElbowYaw: 1.2388, RElbowRoll: 0.0619, RWristYaw: 0.0263}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0345, AngleY: -0.2728}
- name: SitRelax#7
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0295, HeadPitch: -0.0514, LShoulderPitch: 1.8832, LShoulderRoll: 0.1374, LElbowYaw: -1.1201, LElbowRoll: -0.0526, LWristYaw: -0.0202, LHipYawPitch: -0.0729, LHipRoll: -0.0707, LHipPitch: -1.5369, LKneePitch: 0.6679, LAnklePitch: -0.3839, LAnkleRoll: 0.054, RHipRoll: -0.0181, RHipPitch: -1.5203, RKneePitch: 0.6386, RAnklePitch: -0.4891, RAnkleRoll: -0.0252, RShoulderPitch: 1.9105, RShoulderRoll: -0.1297, RElbowYaw: 1.1308, RElbowRoll: 0.0614, RWristYaw: 0.0166}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0378, AngleY: -0.2262}
- name: SitRelax#8
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints: {HeadYaw: -0.0704, HeadPitch: 0.0835, LShoulderPitch: 1.8936, LShoulderRoll: 0.0646, LElbowYaw: -1.0898, LElbowRoll: -0.1357, LWristYaw: 0.0121, LHipYawPitch: -0.1066, LHipRoll: 0.0519, LHipPitch: -1.5394, LKneePitch: 0.7711, LAnklePitch: -0.5168, LAnkleRoll: 0.0821, RHipRoll: -0.0075, RHipPitch: -1.4944, RKneePitch: 0.6209, RAnklePitch: -0.4783, RAnkleRoll: 0.0717, RShoulderPitch: 1.9258, RShoulderRoll: -0.0678, RElbowYaw: 1.0945, RElbowRoll: 0.0552, RWristYaw: 0.0357}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -0.0351, AngleY: -0.2284}
- name: LyingBack
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0003, HeadPitch: -0.0123, LShoulderPitch: 1.617, LShoulderRoll: 0.1499, LElbowYaw: -1.1991, LElbowRoll: -0.4949, LWristYaw: -0.0001, LHipYawPitch: 0.0277, LHipRoll: -0.0, LHipPitch: 0.0179, LKneePitch: 0.0031, LAnklePitch: 0.0016, LAnkleRoll: -0.0, RHipRoll: 0.0002, RHipPitch: 0.0193, RKneePitch: 0.0038, RAnklePitch: 0.0016, RAnkleRoll: 0.0, RShoulderPitch: 1.617, RShoulderRoll: -0.1498, RElbowYaw: 1.1991, RElbowRoll: 0.4949, RWristYaw: 0.0001}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3365, AngleY: -1.4912}
- name: LyingBack#1
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0645, HeadPitch: 0.0027, LShoulderPitch: 1.6219, LShoulderRoll: 0.1778, LElbowYaw: -1.237, LElbowRoll: -0.4411, LWristYaw: 0.0953, LHipYawPitch: 0.0316, LHipRoll: 0.0143, LHipPitch: -0.0027, LKneePitch: -0.0181, LAnklePitch: -0.0242, LAnkleRoll: -0.041, RHipRoll: -0.0111, RHipPitch: 0.0283, RKneePitch: 0.018, RAnklePitch: -0.0481, RAnkleRoll: 0.0506, RShoulderPitch: 1.6608, RShoulderRoll: -0.0793, RElbowYaw: 1.127, RElbowRoll: 0.5068, RWristYaw: 0.0673}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4365, AngleY: -1.4139}
- name: LyingBack#2
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0593, HeadPitch: -0.0088, LShoulderPitch: 1.6353, LShoulderRoll: 0.1608, LElbowYaw: -1.2205, LElbowRoll: -0.4707, LWristYaw: -0.047, LHipYawPitch: 0.1075, LHipRoll: -0.0028, LHipPitch: -0.0641, LKneePitch: 0.0033, LAnklePitch: 0.0223, LAnkleRoll: -0.1282, RHipRoll: -0.0256, RHipPitch: -0.0551, RKneePitch: 0.0709, RAnklePitch: 0.0824, RAnkleRoll: 0.0543, RShoulderPitch: 1.6315, RShoulderRoll: -0.157, RElbowYaw: 1.292, RElbowRoll: 0.5337, RWristYaw: -0.0883}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3995, AngleY: -1.4264}
- name: LyingBack#3
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: 0.0675, HeadPitch: -0.0027, LShoulderPitch: 1.6004, LShoulderRoll: 0.097, LElbowYaw: -1.2262, LElbowRoll: -0.522, LWristYaw: -0.1222, LHipYawPitch: 0.0623, LHipRoll: -0.0807, LHipPitch: -0.0062, LKneePitch: -0.069, LAnklePitch: 0.1049, LAnkleRoll: 0.0006, RHipRoll: 0.011, RHipPitch: 0.0283, RKneePitch: 0.0001, RAnklePitch: -0.0442, RAnkleRoll: 0.0858, RShoulderPitch: 1.6502, RShoulderRoll: -0.207, RElbowYaw: 1.2179, RElbowRoll: 0.4594, RWristYaw: -0.0663}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4646, AngleY: -1.3626}
- name: LyingBack#4
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0234, HeadPitch: -0.0068, LShoulderPitch: 1.6189, LShoulderRoll: 0.145, LElbowYaw: -1.2073, LElbowRoll: -0.4817, LWristYaw: -0.0258, LHipYawPitch: 0.0432, LHipRoll: 0.0104, LHipPitch: -0.0238, LKneePitch: -0.0276, LAnklePitch: -0.0713, LAnkleRoll: 0.0725, RHipRoll: 0.0922, RHipPitch: -0.0346, RKneePitch: 0.0642, RAnklePitch: 0.0613, RAnkleRoll: 0.0335, RShoulderPitch: 1.6543, RShoulderRoll: -0.0618, RElbowYaw: 1.2931, RElbowRoll: 0.44, RWristYaw: -0.0943}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4547, AngleY: -1.3677}
- name: LyingBack#5
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0928, HeadPitch: -0.0796, LShoulderPitch: 1.7216, LShoulderRoll: 0.1854, LElbowYaw: -1.2469, LElbowRoll: -0.5284, LWristYaw: 0.0837, LHipYawPitch: 0.04, LHipRoll: -0.0705, LHipPitch: -0.0409, LKneePitch: 0.0733, LAnklePitch: 0.0245, LAnkleRoll: 0.0724, RHipRoll: -0.0731, RHipPitch: 0.0016, RKneePitch: 0.0399, RAnklePitch: 0.0609, RAnkleRoll: 0.0565, RShoulderPitch: 1.6631, RShoulderRoll: -0.2025, RElbowYaw: 1.2493, RElbowRoll: 0.4947, RWristYaw: -0.0125}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3775, AngleY: -1.4609}
- name: LyingBack#6
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0217, HeadPitch: -0.0243, LShoulderPitch: 1.6361, LShoulderRoll: 0.1421, LElbowYaw: -1.2167, LElbowRoll: -0.471, LWristYaw: -0.0323, LHipYawPitch: -0.0134, LHipRoll: -0.0032, LHipPitch: 0.0071, LKneePitch: -0.0046, LAnklePitch: -0.0014, LAnkleRoll: -0.0403, RHipRoll: -0.0084, RHipPitch: 0.0506, RKneePitch: 0.0577, RAnklePitch: 0.0309, RAnkleRoll: 0.0152, RShoulderPitch: 1.6371, RShoulderRoll: -0.1213, RElbowYaw: 1.2238, RElbowRoll: 0.484, RWristYaw: -0.0391}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4707, AngleY: -1.3689}
- name: LyingBack#7
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0024, HeadPitch: 0.0561, LShoulderPitch: 1.6398, LShoulderRoll: 0.1065, LElbowYaw: -1.2432, LElbowRoll: -0.5503, LWristYaw: -0.0336, LHipYawPitch: 0.1093, LHipRoll: -0.0817, LHipPitch: -0.0458, LKneePitch: -0.0539, LAnklePitch: 0.0055, LAnkleRoll: 0.0546, RHipRoll: 0.0557, RHipPitch: -0.0103, RKneePitch: 0.0024, RAnklePitch: 0.0229, RAnkleRoll: -0.0176, RShoulderPitch: 1.5996, RShoulderRoll: -0.1006, RElbowYaw: 1.161, RElbowRoll: 0.4961, RWristYaw: -0.0721}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.476, AngleY: -1.3596}
- name: LyingBack#8
  class: lying on the back
  pose: Back
  family: LyingBack
  joints: {HeadYaw: -0.0226, HeadPitch: 0.0378, LShoulderPitch: 1.6272, LShoulderRoll: 0.1695, LElbowYaw: -1.1819, LElbowRoll: -0.5342, LWristYaw: 0.0184, LHipYawPitch: -0.0233, LHipRoll: -0.0002, LHipPitch: -0.0554, LKneePitch: -0.0763, LAnklePitch: -0.0196, LAnkleRoll: 0.0024, RHipRoll: -0.0246, RHipPitch: 0.0862, RKneePitch: -0.0132, RAnklePitch: 0.0217, RAnkleRoll: 0.0137, RShoulderPitch: 1.5765, RShoulderRoll: -0.1871, RElbowYaw: 1.2534, RElbowRoll: 0.482, RWristYaw: 0.003}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4388, AngleY: -1.3791}
- name: LyingBelly
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0003, HeadPitch: 0.0122, LShoulderPitch: 1.635, LShoulderRoll: 0.2984, LElbowYaw: -1.1949, LElbowRoll: -0.4779, LWristYaw: 0.0001, LHipYawPitch: -0.0064, LHipRoll: 0.0001, LHipPitch: -0.0097, LKneePitch: 0.0033, LAnklePitch: 0.0044, LAnkleRoll: 0.0004, RHipRoll: -0.0002, RHipPitch: -0.0097, RKneePitch: 0.0033, RAnklePitch: 0.0044, RAnkleRoll: -0.0004, RShoulderPitch: 1.6345, RShoulderRoll: -0.2985, RElbowYaw: 1.1949, RElbowRoll: 0.4781, RWristYaw: -0.0001}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.5698, AngleY: 1.4313}
- name: LyingBelly#1
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0796, HeadPitch: 0.0334, LShoulderPitch: 1.6144, LShoulderRoll: 0.2884, LElbowYaw: -1.1861, LElbowRoll: -0.4663, LWristYaw: 0.0582, LHipYawPitch: 0.0279, LHipRoll: -0.0585, LHipPitch: 0.0295, LKneePitch: -0.0812, LAnklePitch: 0.0946, LAnkleRoll: -0.0177, RHipRoll: -0.0107, RHipPitch: -0.011, RKneePitch: 0.0582, RAnklePitch: -0.0213, RAnkleRoll: -0.0012, RShoulderPitch: 1.6741, RShoulderRoll: -0.1919, RElbowYaw: 1.216, RElbowRoll: 0.4708, RWristYaw: 0.0191}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.2336, AngleY: 1.417}
- name: LyingBelly#2
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.052, HeadPitch: -0.0016, LShoulderPitch: 1.6979, LShoulderRoll: 0.3345, LElbowYaw: -1.1308, LElbowRoll: -0.5404, LWristYaw: 0.0001, LHipYawPitch: -0.0173, LHipRoll: 0.016, LHipPitch: 0.0493, LKneePitch: 0.034, LAnklePitch: -0.025, LAnkleRoll: 0.0219, RHipRoll: 0.0422, RHipPitch: 0.0211, RKneePitch: 0.0801, RAnklePitch: -0.0316, RAnkleRoll: -0.0335, RShoulderPitch: 1.6628, RShoulderRoll: -0.2844, RElbowYaw: 1.1469, RElbowRoll: 0.4906, RWristYaw: 0.0138}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 2.4208, AngleY: 1.4675}
- name: LyingBelly#3
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0325, HeadPitch: 0.0433, LShoulderPitch: 1.6625, LShoulderRoll: 0.2579, LElbowYaw: -1.1944, LElbowRoll: -0.4843, LWristYaw: 0.0075, LHipYawPitch: -0.018, LHipRoll: 0.0583, LHipPitch: 0.0254, LKneePitch: 0.0195, LAnklePitch: 0.0237, LAnkleRoll: 0.0043, RHipRoll: -0.0223, RHipPitch: -0.0065, RKneePitch: 0.0841, RAnklePitch: -0.0344, RAnkleRoll: -0.0471, RShoulderPitch: 1.6486, RShoulderRoll: -0.3307, RElbowYaw: 1.2488, RElbowRoll: 0.4578, RWristYaw: 0.087}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 2.5112, AngleY: 1.4557}
- name: LyingBelly#4
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.074, HeadPitch: 0.0376, LShoulderPitch: 1.6174, LShoulderRoll: 0.2351, LElbowYaw: -1.1173, LElbowRoll: -0.497, LWristYaw: 0.0231, LHipYawPitch: 0.0854, LHipRoll: 0.1342, LHipPitch: -0.0947, LKneePitch: 0.0862, LAnklePitch: -0.0263, LAnkleRoll: 0.0437, RHipRoll: -0.0734, RHipPitch: -0.0011, RKneePitch: -0.0062, RAnklePitch: -0.0439, RAnkleRoll: 0.0019, RShoulderPitch: 1.6948, RShoulderRoll: -0.3009, RElbowYaw: 1.2254, RElbowRoll: 0.4953, RWristYaw: -0.0268}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.2394, AngleY: 1.4112}
- name: LyingBelly#5
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0343, HeadPitch: -0.0505, LShoulderPitch: 1.6794, LShoulderRoll: 0.3556, LElbowYaw: -1.2484, LElbowRoll: -0.5707, LWristYaw: 0.0289, LHipYawPitch: -0.0044, LHipRoll: -0.0618, LHipPitch: -0.0354, LKneePitch: 0.0463, LAnklePitch: -0.0093, LAnkleRoll: 0.0174, RHipRoll: 0.0159, RHipPitch: -0.0155, RKneePitch: 0.0222, RAnklePitch: -0.0224, RAnkleRoll: 0.0776, RShoulderPitch: 1.6446, RShoulderRoll: -0.2663, RElbowYaw: 1.1421, RElbowRoll: 0.4902, RWristYaw: -0.0156}
  contacts: {LFoot: true, RFoot: true}
  imu: {AngleX: 2.4654, AngleY: 1.4195}
- name: LyingBelly#6
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0181, HeadPitch: 0.0133, LShoulderPitch: 1.6494, LShoulderRoll: 0.3062, LElbowYaw: -1.1183, LElbowRoll: -0.5138, LWristYaw: 0.0024, LHipYawPitch: 0.0076, LHipRoll: -0.0196, LHipPitch: 0.0037, LKneePitch: 0.0026, LAnklePitch: 0.0579, LAnkleRoll: -0.0591, RHipRoll: 0.0886, RHipPitch: -0.0291, RKneePitch: 0.0277, RAnklePitch: 0.0184, RAnkleRoll: -0.0059, RShoulderPitch: 1.68, RShoulderRoll: -0.3346, RElbowYaw: 1.1397, RElbowRoll: 0.5683, RWristYaw: 0.0225}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 2.5554, AngleY: 1.4368}
- name: LyingBelly#7
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: -0.0218, HeadPitch: 0.0142, LShoulderPitch: 1.6309, LShoulderRoll: 0.369, LElbowYaw: -1.1581, LElbowRoll: -0.4124, LWristYaw: 0.0296, LHipYawPitch: -0.0201, LHipRoll: 0.0331, LHipPitch: 0.0198, LKneePitch: 0.0705, LAnklePitch: 0.0209, LAnkleRoll: -0.0482, RHipRoll: -0.096, RHipPitch: 0.0581, RKneePitch: 0.0616, RAnklePitch: -0.0343, RAnkleRoll: -0.0586, RShoulderPitch: 1.7349, RShoulderRoll: -0.3467, RElbowYaw: 1.2233, RElbowRoll: 0.5948, RWristYaw: 0.0075}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: 2.3741, AngleY: 1.4631}
- name: LyingBelly#8
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints: {HeadYaw: 0.0228, HeadPitch: -0.0293, LShoulderPitch: 1.6391, LShoulderRoll: 0.4747, LElbowYaw: -1.1719, LElbowRoll: -0.4581, LWristYaw: 0.0094, LHipYawPitch: -0.0019, LHipRoll: -0.0275, LHipPitch: -0.0132, LKneePitch: 0.0545, LAnklePitch: -0.1194, LAnkleRoll: 0.0051, RHipRoll: -0.0071, RHipPitch: -0.0178, RKneePitch: -0.0033, RAnklePitch: 0.0882, RAnkleRoll: -0.0143, RShoulderPitch: 1.6601, RShoulderRoll: -0.293, RElbowYaw: 1.1568, RElbowRoll: 0.5337, RWristYaw: -0.0557}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 2.5754, AngleY: 1.4379}
- name: LyingLeft
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0002, HeadPitch: 0.0002, LShoulderPitch: -0.689, LShoulderRoll: -0.3147, LElbowYaw: -0.9775, LElbowRoll: -0.0344, LWristYaw: 0.1728, LHipYawPitch: -0.0601, LHipRoll: -0.0539, LHipPitch: 0.4844, LKneePitch: 0.5295, LAnklePitch: -0.0001, LAnkleRoll: 0.0018, RHipRoll: 0.0343, RHipPitch: 0.4824, RKneePitch: 0.527, RAnklePitch: 0.0, RAnkleRoll: 0.0018, RShoulderPitch: -0.684, RShoulderRoll: -0.4065, RElbowYaw: 0.9767, RElbowRoll: 0.0419, RWristYaw: -0.1731}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.5253, AngleY: 0.0918}
- name: LyingLeft#1
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0023, HeadPitch: 0.0387, LShoulderPitch: -0.7479, LShoulderRoll: 0.0799, LElbowYaw: -1.0089, LElbowRoll: -0.0994, LWristYaw: 0.1879, LHipYawPitch: 0.025, LHipRoll: -0.0824, LHipPitch: 0.4848, LKneePitch: 0.5147, LAnklePitch: -0.0673, LAnkleRoll: -0.03, RHipRoll: 0.0332, RHipPitch: 0.4707, RKneePitch: 0.5081, RAnklePitch: 0.1125, RAnkleRoll: 0.0593, RShoulderPitch: -0.663, RShoulderRoll: -0.3506, RElbowYaw: 1.0352, RElbowRoll: 0.1078, RWristYaw: -0.2899}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3527, AngleY: 0.2514}
- name: LyingLeft#2
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.1118, HeadPitch: 0.0596, LShoulderPitch: -0.7083, LShoulderRoll: 0.0959, LElbowYaw: -0.9776, LElbowRoll: -0.0853, LWristYaw: 0.1227, LHipYawPitch: -0.0561, LHipRoll: -0.1, LHipPitch: 0.4849, LKneePitch: 0.5354, LAnklePitch: 0.0069, LAnkleRoll: -0.0073, RHipRoll: 0.0656, RHipPitch: 0.4741, RKneePitch: 0.4944, RAnklePitch: 0.0744, RAnkleRoll: -0.0331, RShoulderPitch: -0.6414, RShoulderRoll: -0.3135, RElbowYaw: 0.9862, RElbowRoll: 0.0367, RWristYaw: -0.2024}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3575, AngleY: 0.1961}
- name: LyingLeft#3
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0092, HeadPitch: 0.1059, LShoulderPitch: -0.7377, LShoulderRoll: -0.2726, LElbowYaw: -0.9761, LElbowRoll: -0.0817, LWristYaw: 0.1389, LHipYawPitch: -0.0619, LHipRoll: 0.0224, LHipPitch: 0.4849, LKneePitch: 0.4464, LAnklePitch: -0.0764, LAnkleRoll: 0.0648, RHipRoll: 0.0221, RHipPitch: 0.4785, RKneePitch: 0.4902, RAnklePitch: -0.0495, RAnkleRoll: -0.0131, RShoulderPitch: -0.7203, RShoulderRoll: -0.3966, RElbowYaw: 1.0415, RElbowRoll: 0.0523, RWristYaw: -0.1963}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.4919, AngleY: 0.1914}
- name: LyingLeft#4
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0902, HeadPitch: 0.0711, LShoulderPitch: -0.6539, LShoulderRoll: 0.0142, LElbowYaw: -1.02, LElbowRoll: -0.0372, LWristYaw: 0.2181, LHipYawPitch: -0.0287, LHipRoll: -0.0426, LHipPitch: 0.4848, LKneePitch: 0.6335, LAnklePitch: -0.1132, LAnkleRoll: -0.0687, RHipRoll: 0.0517, RHipPitch: 0.4738, RKneePitch: 0.5846, RAnklePitch: -0.0561, RAnkleRoll: -0.001, RShoulderPitch: -0.685, RShoulderRoll: -0.3948, RElbowYaw: 0.9684, RElbowRoll: 0.0835, RWristYaw: -0.1857}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3842, AngleY: 0.211}
- name: LyingLeft#5
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: 0.0629, HeadPitch: 0.062, LShoulderPitch: -0.6936, LShoulderRoll: 0.0295, LElbowYaw: -0.9666, LElbowRoll: -0.0352, LWristYaw: 0.2071, LHipYawPitch: -0.0775, LHipRoll: -0.0244, LHipPitch: 0.485, LKneePitch: 0.6098, LAnklePitch: 0.0948, LAnkleRoll: -0.037, RHipRoll: 0.0983, RHipPitch: 0.4743, RKneePitch: 0.5427, RAnklePitch: 0.0289, RAnkleRoll: -0.0669, RShoulderPitch: -0.7408, RShoulderRoll: -0.3478, RElbowYaw: 0.9969, RElbowRoll: 0.1013, RWristYaw: -0.1724}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3863, AngleY: 0.2019}
- name: LyingLeft#6
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0308, HeadPitch: 0.1342, LShoulderPitch: -0.7273, LShoulderRoll: 0.044, LElbowYaw: -0.9142, LElbowRoll: -0.0464, LWristYaw: 0.2455, LHipYawPitch: -0.0029, LHipRoll: -0.0818, LHipPitch: 0.4848, LKneePitch: 0.5537, LAnklePitch: 0.0515, LAnkleRoll: 0.1235, RHipRoll: 0.0146, RHipPitch: 0.4735, RKneePitch: 0.5822, RAnklePitch: -0.0396, RAnkleRoll: 0.0552, RShoulderPitch: -0.6773, RShoulderRoll: -0.4219, RElbowYaw: 1.0171, RElbowRoll: 0.0365, RWristYaw: -0.2598}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: -1.3734, AngleY: 0.2188}
- name: LyingLeft#7
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0517, HeadPitch: -0.0568, LShoulderPitch: -0.6431, LShoulderRoll: -0.0122, LElbowYaw: -0.9259, LElbowRoll: -0.0341, LWristYaw: 0.1801, LHipYawPitch: -0.0845, LHipRoll: -0.0278, LHipPitch: 0.4853, LKneePitch: 0.5766, LAnklePitch: -0.0187, LAnkleRoll: -0.0045, RHipRoll: 0.0468, RHipPitch: 0.4764, RKneePitch: 0.5001, RAnklePitch: -0.0351, RAnkleRoll: -0.0612, RShoulderPitch: -0.6772, RShoulderRoll: -0.4151, RElbowYaw: 0.9672, RElbowRoll: 0.1567, RWristYaw: -0.0758}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -1.3981, AngleY: 0.1941}
- name: LyingLeft#8
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints: {HeadYaw: -0.0669, HeadPitch: 0.0585, LShoulderPitch: -0.6522, LShoulderRoll: 0.0039, LElbowYaw: -0.9746, LElbowRoll: -0.0337, LWristYaw: 0.2253, LHipYawPitch: -0.0352, LHipRoll: -0.0651, LHipPitch: 0.485, LKneePitch: 0.4904, LAnklePitch: -0.0133, LAnkleRoll: 0.0456, RHipRoll: 0.0458, RHipPitch: 0.4739, RKneePitch: 0.458, RAnklePitch: -0.0145, RAnkleRoll: -0.0033, RShoulderPitch: -0.6508, RShoulderRoll: -0.3904, RElbowYaw: 0.9655, RElbowRoll: 0.0368, RWristYaw: -0.2158}
  contacts: {LFoot: true, RFoot: false}
  imu: {AngleX: -1.3821, AngleY: 0.2201}
- name: LyingRight
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0002, HeadPitch: 0.0002, LShoulderPitch: -0.684, LShoulderRoll: 0.4065, LElbowYaw: -0.9767, LElbowRoll: -0.0419, LWristYaw: 0.1731, LHipYawPitch: -0.0601, LHipRoll: -0.0343, LHipPitch: 0.4824, LKneePitch: 0.527, LAnklePitch: 0.0, LAnkleRoll: -0.0018, RHipRoll: 0.054, RHipPitch: 0.4844, RKneePitch: 0.5295, RAnklePitch: -0.0001, RAnkleRoll: -0.0018, RShoulderPitch: -0.689, RShoulderRoll: 0.3147, RElbowYaw: 0.9775, RElbowRoll: 0.0344, RWristYaw: -0.1728}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.4841, AngleY: -0.0561}
- name: LyingRight#1
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0215, HeadPitch: -0.0456, LShoulderPitch: -0.7824, LShoulderRoll: 0.3635, LElbowYaw: -0.9887, LElbowRoll: -0.0376, LWristYaw: 0.1222, LHipYawPitch: -0.1045, LHipRoll: -0.0072, LHipPitch: 0.4819, LKneePitch: 0.5376, LAnklePitch: -0.0297, LAnkleRoll: -0.0621, RHipRoll: -0.043, RHipPitch: 0.485, RKneePitch: 0.4909, RAnklePitch: -0.013, RAnkleRoll: -0.0302, RShoulderPitch: -0.6895, RShoulderRoll: 0.3145, RElbowYaw: 0.9389, RElbowRoll: 0.0484, RWristYaw: -0.2254}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.4773, AngleY: 0.0036}
- name: LyingRight#2
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0243, HeadPitch: 0.0747, LShoulderPitch: -0.6727, LShoulderRoll: 0.4306, LElbowYaw: -0.9815, LElbowRoll: -0.081, LWristYaw: 0.1234, LHipYawPitch: 0.0015, LHipRoll: -0.0112, LHipPitch: 0.4732, LKneePitch: 0.5219, LAnklePitch: 0.0798, LAnkleRoll: -0.03, RHipRoll: 0.0499, RHipPitch: 0.4847, RKneePitch: 0.5598, RAnklePitch: 0.0182, RAnkleRoll: -0.0542, RShoulderPitch: -0.6606, RShoulderRoll: 0.0041, RElbowYaw: 0.9928, RElbowRoll: 0.0364, RWristYaw: -0.0878}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3467, AngleY: 0.09}
- name: LyingRight#3
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0072, HeadPitch: 0.0337, LShoulderPitch: -0.6729, LShoulderRoll: 0.3987, LElbowYaw: -1.062, LElbowRoll: -0.0367, LWristYaw: 0.1203, LHipYawPitch: -0.0503, LHipRoll: -0.006, LHipPitch: 0.4767, LKneePitch: 0.4819, LAnklePitch: 0.0174, LAnkleRoll: 0.0229, RHipRoll: -0.0726, RHipPitch: 0.4854, RKneePitch: 0.5172, RAnklePitch: 0.0506, RAnkleRoll: 0.0792, RShoulderPitch: -0.6511, RShoulderRoll: 0.2603, RElbowYaw: 1.0021, RElbowRoll: 0.0767, RWristYaw: -0.1198}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.4379, AngleY: 0.0881}
- name: LyingRight#4
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0115, HeadPitch: 0.0249, LShoulderPitch: -0.6486, LShoulderRoll: 0.5602, LElbowYaw: -0.9378, LElbowRoll: -0.0985, LWristYaw: 0.1707, LHipYawPitch: -0.0915, LHipRoll: 0.0459, LHipPitch: 0.4799, LKneePitch: 0.5271, LAnklePitch: -0.0742, LAnkleRoll: -0.0316, RHipRoll: 0.0125, RHipPitch: 0.4852, RKneePitch: 0.6005, RAnklePitch: -0.0468, RAnkleRoll: -0.0225, RShoulderPitch: -0.6263, RShoulderRoll: 0.072, RElbowYaw: 0.9663, RElbowRoll: 0.0334, RWristYaw: -0.1367}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3831, AngleY: 0.0322}
- name: LyingRight#5
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.0656, HeadPitch: 0.0392, LShoulderPitch: -0.7446, LShoulderRoll: 0.3992, LElbowYaw: -0.9509, LElbowRoll: -0.1421, LWristYaw: 0.1649, LHipYawPitch: -0.0184, LHipRoll: -0.0134, LHipPitch: 0.4747, LKneePitch: 0.5133, LAnklePitch: 0.0142, LAnkleRoll: 0.0152, RHipRoll: 0.0247, RHipPitch: 0.4849, RKneePitch: 0.4662, RAnklePitch: -0.0151, RAnkleRoll: -0.0419, RShoulderPitch: -0.7602, RShoulderRoll: 0.0972, RElbowYaw: 0.9506, RElbowRoll: 0.0334, RWristYaw: -0.1782}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3855, AngleY: 0.0857}
- name: LyingRight#6
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: 0.0035, HeadPitch: 0.0532, LShoulderPitch: -0.7212, LShoulderRoll: 0.3224, LElbowYaw: -0.9676, LElbowRoll: -0.0367, LWristYaw: 0.0627, LHipYawPitch: 0.0113, LHipRoll: -0.1067, LHipPitch: 0.4697, LKneePitch: 0.4372, LAnklePitch: -0.0191, LAnkleRoll: 0.0121, RHipRoll: 0.0481, RHipPitch: 0.4853, RKneePitch: 0.5182, RAnklePitch: -0.031, RAnkleRoll: 0.0243, RShoulderPitch: -0.6885, RShoulderRoll: -0.0244, RElbowYaw: 0.96, RElbowRoll: 0.0738, RWristYaw: -0.1657}
  contacts: {LFoot: false, RFoot: true}
  imu: {AngleX: 1.3333, AngleY: 0.1139}
- name: LyingRight#7
  class: lying on the side
  pose: Right
  family: LyingRight
  joints: {HeadYaw: -0.05, HeadPitch: -0.0579, LShoulderPitch: -0.7174, LShoulderRoll: 0.4391, LElbowYaw: -0.9436, LElbowRoll: -0.0658, LWristYaw: 0.1855, LHipYawPitch: -0.0168, LHipRoll: -0.0336, LHipPitch: 0.4738, LKneePitch: 0.5296, LAnklePitch: 0.0464, LAnkleRoll: -0.0551, RHipRoll: 0.0624, RHipPitch: 0.4848, RKneePitch: 0.6036, RAnklePitch: -0.0376, RAnkleRoll: -0.0437, RShoulderPitch: -0.6806, RShoulderRoll: -0.0203, RElbowYaw: 1.054, RElbowRoll: 0.0354, RWristYaw: -0.1997}
  contacts: {LFoot: false, RFoot: false}
  imu: {AngleX: 1.345, AngleY: 0.0659}
