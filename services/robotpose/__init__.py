"""ALRobotPose: posture classification, the fall manager's pre-filter (claim 6)."""
