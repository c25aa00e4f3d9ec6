# ALRobotPose: posture classification (patent claim 6), 20 ms.
period_ms: 20
realtime: {policy: fifo, priority: 60, lock_memory: true}   # wall clock only; the posture pre-filter (docs/DEPLOYMENT.md)
references: robot_pose_references.yaml   # regenerate: python -m zenoqi.services.robotpose.references
threshold: 0.2          # accepted when distance < threshold x sum of weights
weights: {joint: 1.0, contact: 6.0, imu: 3.0, joint_scale: 0.35, contact_scale: 1.0, imu_scale: 0.3}
stable_ms: 500          # robotPoseChanged after the pose held this long (NAOqi's default)
contact_full_kg: 1.0     # a foot's load is compared as a share of this (capped at 1)
