"""goToPosture: the posture graph and its keyframed transitions (``graph``,
``transitions.yaml``), the runner that plays a plan as a motion task (``runner``), and NAOqi's
ALRobotPosture surface (``robot_posture``). The keyframe search that found the get-ups and the
transitions' filmstrips are offline tools, in ``lab/``."""
