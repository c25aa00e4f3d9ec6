# NAO's joint motors: which DC motor and gearbox drives each joint.
# Source: Aldebaran's hardware documentation, "Motors" pages for NAO V3.2 and V3.3 (their
# "Motor type 1/2" numbering swaps between the two pages; a V6 page was not found). Motor
# figures are at the motor shaft; at the joint, torque is multiplied and speed divided by the
# reduction ratio. Aldebaran quotes joint stall torques "without the ratio efficiency", so
# these are upper bounds.
# Cross-check: no_load_rpm / ratio equals nao_v6_model.yaml's velocity limit of every joint
# within 0.5 % (tests/test_motors.py), which says the V6 kept these motors and ratios; the
# wrist's ratio C is chosen by that check (V3.3 lists ratios C and D without the joints).
motors:
  RE-Max 24: {stall_torque_mNm: 59.5, nominal_torque_mNm: 12.3, no_load_rpm: 8000}
  RE-Max 17: {stall_torque_mNm: 15.1, nominal_torque_mNm: 3.4, no_load_rpm: 11900}
gearboxes:       # reduction ratio by (motor, type)
  RE-Max 24: {A: 201.3, B: 130.85}
  RE-Max 17: {A: 150.27, B: 173.22, C: 50.61, D: 36.24}
joints:          # joint (side-less): [motor, gearbox type]
  HeadYaw:       [RE-Max 17, A]
  HeadPitch:     [RE-Max 17, B]
  ShoulderPitch: [RE-Max 17, A]
  ShoulderRoll:  [RE-Max 17, B]
  ElbowYaw:      [RE-Max 17, A]
  ElbowRoll:     [RE-Max 17, B]
  WristYaw:      [RE-Max 17, C]
  HipYawPitch:   [RE-Max 24, A]
  HipRoll:       [RE-Max 24, A]
  HipPitch:      [RE-Max 24, B]
  KneePitch:     [RE-Max 24, B]
  AnklePitch:    [RE-Max 24, B]
  AnkleRoll:     [RE-Max 24, A]
