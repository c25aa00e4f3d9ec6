"""goToPosture: the posture graph and its keyframed transitions (``graph``,
``transitions.yaml``), the runner that plays a plan as a motion task (``runner``), NAOqi's
ALRobotPosture surface (``robot_posture``), and the keyframe search that found the get-ups
(``keyframe_search``, ``searches/``)."""
