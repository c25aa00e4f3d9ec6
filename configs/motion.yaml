# ALMotion: motion and the fall manager, 20 ms.
period_ms: 20
realtime: {policy: fifo, priority: 70, lock_memory: true}   # wall clock only; below the DCM (docs/DEPLOYMENT.md)
wake_up_s: 0.5               # stiffness ramp of wakeUp
wake_up_posture: StandInit
rest_posture: Crouch
posture_speed_fraction: 0.5
fall_manager:
  enabled: true
  acting: xcom               # xcom (extrapolated CoM vs the virtual polygon) | virtual (the patent's CoM test) | prior_art (feet polygon) | tilt (IMU threshold)
  h0: 0.045                  # near-contact height [m]: see docs/FALL_MANAGER.md
  contact_on_kg: 0.3         # foot contact from its 4 FSRs, with hysteresis
  contact_off_kg: 0.15
  imu_correction: true       # claim 7: project along the IMU vertical when the foot is not flat
  tilt_tolerance: 0.05       # rad
  margin_m: 0.0
  confirm_cycles: 1
  tilt_threshold: 0.6        # rad, the tilt baseline
  upright_rad: 0.5           # the pre-filter: detect while a foot carries weight or the trunk is this near vertical
  lifted_ms: 500             # ... unless lifted: no foot loaded this long, the trunk held within lifted_tilt_rad
  lifted_tilt_rad: 0.35
  rearm_poses: [Stand, Crouch]   # a fallen robot seen in one of these poses rearm_ms is monitored again
  pose_timeout_s: 1.0
  extremities:
    default: [LFoot, RFoot, LHand, RHand, LFingers, RFingers, LElbow, RElbow, LKnee, RKnee, Buttocks]
  sectors:                   # clockwise positive, x forward [deg]
    Forward: [-60, 60]
    Right: [60, 120]
    Back: [120, -120]
    Left: [-120, -60]
  move_ms: 300               # protective movement, then arms, head and pelvis limp
  settle_ms: 200
  rearm_ms: 1000             # a fallen robot seen upright this long is monitored again
walk:                        # NAOqi's move config names, then the gait's own (docs/WALK.md)
  MaxStepX: 0.08             # m per step
  MaxStepY: 0.185            # m, widest foot separation
  MaxStepTheta: 0.5          # rad per step
  MaxStepFrequency: 1.0
  StepHeight: 0.025          # m
  step_period_s: 0.27        # at MaxStepFrequency 1
  double_support: 0.14
  side_step_period_s: 0.265   # sideways and turning: longer double support
  side_double_support: 0.2
  ramp_x: 0.08               # velocity change per step [m/s, m/s, rad/s]
  ramp_y: 0.05
  ramp_theta: 0.2
  switch_share: 0.6          # FSR step switching: the support foot's share before the lift
  switch_wait_s: 0.04        # longest hold of a lift-off or a landing; 0: on the clock only
  preview_s: 1.0             # ZMP preview horizon
  servo_stiffness: 42.0      # N*m/rad: load compensation for compliant servos; 0 on a real NAO
  gyro_pitch_gain: 0.06
  gyro_roll_gain: 0.12
  tilt_pitch_gain: 0.25      # ankle offset per rad of trunk tilt since the walk began
  tilt_roll_gain: 0.25
  cop_roll_gain: 60.0        # foot damping on the FSRs' centre of pressure
  push_gain: 1.5             # step adjustment: the landing moves with the capture point's offset
  push_threshold_m: 0.015    # ... past this sideways (more while walking sideways)
  push_side_sway_s: 0.15
  push_threshold_back_m: 0.06  # ... past this backwards
  push_threshold_front_m: 0.2  # ... and forwards (the next step catches most of it)
  heading_gain: 0.6          # heading hold: each step turns back this share of the gyro's drift
  imu_heading: true          # sensor odometry heading from AngleZ (false on LoLA: no yaw)
