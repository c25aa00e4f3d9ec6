# Reference postures of ALRobotPose, recorded from the simulated NAO at rest.
# Regenerate with: python -m services.robotpose.references
references:
- name: StandInit
  class: standing
  pose: Stand
  family: Standing
  joints:
    HeadYaw: -0.0
    HeadPitch: 0.0023
    LShoulderPitch: 1.4054
    LShoulderRoll: 0.2452
    LElbowYaw: -1.3888
    LElbowRoll: -0.9951
    LWristYaw: -0.0001
    LHipYawPitch: -0.0235
    LHipRoll: -0.0054
    LHipPitch: -0.4698
    LKneePitch: 0.6982
    LAnklePitch: -0.3813
    LAnkleRoll: 0.0024
    RHipRoll: 0.0054
    RHipPitch: -0.4698
    RKneePitch: 0.6981
    RAnklePitch: -0.3812
    RAnkleRoll: -0.0024
    RShoulderPitch: 1.4054
    RShoulderRoll: -0.2452
    RElbowYaw: 1.3888
    RElbowRoll: 0.9951
    RWristYaw: 0.0001
  contacts:
    LFoot: true
    RFoot: true
  imu:
    AngleX: -0.0064
    AngleY: 0.1929
- name: Stand
  class: standing
  pose: Stand
  family: Standing
  joints:
    HeadYaw: -0.0
    HeadPitch: 0.0007
    LShoulderPitch: 1.4542
    LShoulderRoll: 0.1465
    LElbowYaw: -1.1995
    LElbowRoll: -0.497
    LWristYaw: -0.0001
    LHipYawPitch: -0.0099
    LHipRoll: -0.0004
    LHipPitch: -0.1764
    LKneePitch: 0.3022
    LAnklePitch: -0.1602
    LAnkleRoll: 0.0007
    RHipRoll: 0.0005
    RHipPitch: -0.1764
    RKneePitch: 0.3021
    RAnklePitch: -0.1602
    RAnkleRoll: -0.0007
    RShoulderPitch: 1.4542
    RShoulderRoll: -0.1465
    RElbowYaw: 1.1995
    RElbowRoll: 0.497
    RWristYaw: 0.0001
  contacts:
    LFoot: true
    RFoot: true
  imu:
    AngleX: -0.0161
    AngleY: 0.0639
- name: StandZero
  class: standing
  pose: Stand
  family: Standing
  joints:
    HeadYaw: -0.0
    HeadPitch: 0.0017
    LShoulderPitch: 0.0179
    LShoulderRoll: -0.0002
    LElbowYaw: 0.0002
    LElbowRoll: -0.0349
    LWristYaw: 0.0001
    LHipYawPitch: -0.0382
    LHipRoll: -0.003
    LHipPitch: -0.0262
    LKneePitch: -0.0298
    LAnklePitch: -0.0323
    LAnkleRoll: 0.0006
    RHipRoll: 0.003
    RHipPitch: -0.0261
    RKneePitch: -0.0297
    RAnklePitch: -0.0322
    RAnkleRoll: -0.0006
    RShoulderPitch: 0.0179
    RShoulderRoll: 0.0002
    RElbowYaw: -0.0002
    RElbowRoll: 0.0349
    RWristYaw: -0.0001
  contacts:
    LFoot: true
    RFoot: true
  imu:
    AngleX: -0.0104
    AngleY: 0.1389
- name: Crouch
  class: crouching
  pose: Crouch
  family: Crouching
  joints:
    HeadYaw: 0.0
    HeadPitch: -0.0005
    LShoulderPitch: 0.9137
    LShoulderRoll: 0.0987
    LElbowYaw: -1.1985
    LElbowRoll: -0.9942
    LWristYaw: -0.0002
    LHipYawPitch: -0.011
    LHipRoll: 0.0001
    LHipPitch: -0.8557
    LKneePitch: 2.116
    LAnklePitch: -1.1911
    LAnkleRoll: 0.0013
    RHipRoll: 0.0004
    RHipPitch: -0.858
    RKneePitch: 2.1158
    RAnklePitch: -1.1885
    RAnkleRoll: -0.0008
    RShoulderPitch: 0.9137
    RShoulderRoll: -0.0987
    RElbowYaw: 1.1985
    RElbowRoll: 0.9942
    RWristYaw: 0.0002
  contacts:
    LFoot: true
    RFoot: true
  imu:
    AngleX: -0.0241
    AngleY: -0.0376
- name: Frog
  class: frog
  pose: Frog
  family: Sitting
  joints:
    HeadYaw: -0.0001
    HeadPitch: 0.0028
    LShoulderPitch: 0.8965
    LShoulderRoll: 0.7898
    LElbowYaw: -1.4863
    LElbowRoll: -0.4631
    LWristYaw: -0.0001
    LHipYawPitch: -0.3361
    LHipRoll: -0.38
    LHipPitch: -1.1937
    LKneePitch: 2.1151
    LAnklePitch: -0.8612
    LAnkleRoll: 0.3524
    RHipRoll: 0.38
    RHipPitch: -1.1926
    RKneePitch: 2.1151
    RAnklePitch: -0.8619
    RAnkleRoll: -0.3521
    RShoulderPitch: 0.8965
    RShoulderRoll: -0.7898
    RElbowYaw: 1.4863
    RElbowRoll: 0.4631
    RWristYaw: 0.0001
  contacts:
    LFoot: true
    RFoot: true
  imu:
    AngleX: -0.0035
    AngleY: 0.2331
- name: Knee
  class: kneeling
  pose: Knee
  family: Kneeling
  joints:
    HeadYaw: 0.0
    HeadPitch: -0.0006
    LShoulderPitch: 2.063
    LShoulderRoll: 0.1744
    LElbowYaw: -0.6373
    LElbowRoll: -0.2509
    LWristYaw: -0.146
    LHipYawPitch: 0.0145
    LHipRoll: -0.0113
    LHipPitch: 0.1066
    LKneePitch: 1.6186
    LAnklePitch: 0.8174
    LAnkleRoll: 0.0002
    RHipRoll: 0.0112
    RHipPitch: 0.1065
    RKneePitch: 1.6185
    RAnklePitch: 0.8174
    RAnkleRoll: -0.0002
    RShoulderPitch: 2.063
    RShoulderRoll: -0.1744
    RElbowYaw: 0.6373
    RElbowRoll: 0.2509
    RWristYaw: 0.146
  contacts:
    LFoot: false
    RFoot: false
  imu:
    AngleX: -0.0242
    AngleY: -0.0461
- name: Sit
  class: sitting arms in front
  pose: Sit
  family: Sitting
  joints:
    HeadYaw: 0.0
    HeadPitch: -0.0005
    LShoulderPitch: 1.0275
    LShoulderRoll: -0.2063
    LElbowYaw: -0.1339
    LElbowRoll: -0.0383
    LWristYaw: -0.0
    LHipYawPitch: -0.0049
    LHipRoll: 0.6492
    LHipPitch: -1.5336
    LKneePitch: -0.0111
    LAnklePitch: 0.4507
    LAnkleRoll: 0.0031
    RHipRoll: -0.6492
    RHipPitch: -1.5336
    RKneePitch: -0.0111
    RAnklePitch: 0.4507
    RAnkleRoll: -0.003
    RShoulderPitch: 1.0275
    RShoulderRoll: 0.2063
    RElbowYaw: 0.1339
    RElbowRoll: 0.0383
    RWristYaw: 0.0
  contacts:
    LFoot: true
    RFoot: true
  imu:
    AngleX: -0.0236
    AngleY: -0.0376
- name: SitRelax
  class: sitting arms behind
  pose: Sit
  family: Sitting
  joints:
    HeadYaw: 0.0001
    HeadPitch: -0.0033
    LShoulderPitch: 1.8836
    LShoulderRoll: 0.1114
    LElbowYaw: -1.1475
    LElbowRoll: -0.0474
    LWristYaw: 0.0
    LHipYawPitch: 0.0078
    LHipRoll: -0.001
    LHipPitch: -1.5336
    LKneePitch: 0.642
    LAnklePitch: -0.4596
    LAnkleRoll: 0.0
    RHipRoll: -0.0009
    RHipPitch: -1.5333
    RKneePitch: 0.6424
    RAnklePitch: -0.4596
    RAnkleRoll: -0.0
    RShoulderPitch: 1.8761
    RShoulderRoll: -0.1076
    RElbowYaw: 1.1477
    RElbowRoll: 0.0526
    RWristYaw: -0.0
  contacts:
    LFoot: false
    RFoot: false
  imu:
    AngleX: -0.0408
    AngleY: -0.257
- name: LyingBack
  class: lying on the back
  pose: Back
  family: LyingBack
  joints:
    HeadYaw: 0.0003
    HeadPitch: -0.0123
    LShoulderPitch: 1.617
    LShoulderRoll: 0.1499
    LElbowYaw: -1.1991
    LElbowRoll: -0.4949
    LWristYaw: -0.0001
    LHipYawPitch: 0.0277
    LHipRoll: -0.0
    LHipPitch: 0.0179
    LKneePitch: 0.0031
    LAnklePitch: 0.0016
    LAnkleRoll: -0.0
    RHipRoll: 0.0002
    RHipPitch: 0.0193
    RKneePitch: 0.0038
    RAnklePitch: 0.0016
    RAnkleRoll: 0.0
    RShoulderPitch: 1.617
    RShoulderRoll: -0.1498
    RElbowYaw: 1.1991
    RElbowRoll: 0.4949
    RWristYaw: 0.0001
  contacts:
    LFoot: false
    RFoot: false
  imu:
    AngleX: -1.3365
    AngleY: -1.4912
- name: LyingBelly
  class: lying on the belly
  pose: Belly
  family: LyingBelly
  joints:
    HeadYaw: -0.0003
    HeadPitch: 0.0122
    LShoulderPitch: 1.635
    LShoulderRoll: 0.2984
    LElbowYaw: -1.1949
    LElbowRoll: -0.4779
    LWristYaw: 0.0001
    LHipYawPitch: -0.0064
    LHipRoll: 0.0001
    LHipPitch: -0.0097
    LKneePitch: 0.0033
    LAnklePitch: 0.0044
    LAnkleRoll: 0.0004
    RHipRoll: -0.0002
    RHipPitch: -0.0097
    RKneePitch: 0.0033
    RAnklePitch: 0.0044
    RAnkleRoll: -0.0004
    RShoulderPitch: 1.6345
    RShoulderRoll: -0.2985
    RElbowYaw: 1.1949
    RElbowRoll: 0.4781
    RWristYaw: -0.0001
  contacts:
    LFoot: true
    RFoot: true
  imu:
    AngleX: 2.5698
    AngleY: 1.4313
- name: LyingLeft
  class: lying on the side
  pose: Left
  family: LyingLeft
  joints:
    HeadYaw: 0.0002
    HeadPitch: 0.0002
    LShoulderPitch: -0.689
    LShoulderRoll: -0.3147
    LElbowYaw: -0.9775
    LElbowRoll: -0.0344
    LWristYaw: 0.1728
    LHipYawPitch: -0.0601
    LHipRoll: -0.0539
    LHipPitch: 0.4844
    LKneePitch: 0.5295
    LAnklePitch: -0.0001
    LAnkleRoll: 0.0018
    RHipRoll: 0.0343
    RHipPitch: 0.4824
    RKneePitch: 0.527
    RAnklePitch: 0.0
    RAnkleRoll: 0.0018
    RShoulderPitch: -0.684
    RShoulderRoll: -0.4065
    RElbowYaw: 0.9767
    RElbowRoll: 0.0419
    RWristYaw: -0.1731
  contacts:
    LFoot: false
    RFoot: false
  imu:
    AngleX: -1.5253
    AngleY: 0.0918
- name: LyingRight
  class: lying on the side
  pose: Right
  family: LyingRight
  joints:
    HeadYaw: -0.0002
    HeadPitch: 0.0002
    LShoulderPitch: -0.684
    LShoulderRoll: 0.4065
    LElbowYaw: -0.9767
    LElbowRoll: -0.0419
    LWristYaw: 0.1731
    LHipYawPitch: -0.0601
    LHipRoll: -0.0343
    LHipPitch: 0.4824
    LKneePitch: 0.527
    LAnklePitch: 0.0
    LAnkleRoll: -0.0018
    RHipRoll: 0.054
    RHipPitch: 0.4844
    RKneePitch: 0.5295
    RAnklePitch: -0.0001
    RAnkleRoll: -0.0018
    RShoulderPitch: -0.689
    RShoulderRoll: 0.3147
    RElbowYaw: 0.9775
    RElbowRoll: 0.0344
    RWristYaw: -0.1728
  contacts:
    LFoot: false
    RFoot: false
  imu:
    AngleX: 1.4841
    AngleY: -0.0561
