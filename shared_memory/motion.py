"""NAOqi SDK's ``motion`` constants, importable next to ``connect``::

    from zenoqi import connect, motion
    session.service("ALMotion").getPosition("Head", motion.FRAME_TORSO, True)
"""
#: spaces (frames) of ALMotion's Cartesian methods
FRAME_TORSO = 0
FRAME_WORLD = 1
FRAME_ROBOT = 2
#: NAOqi's older names of the same spaces
SPACE_TORSO, SPACE_WORLD, SPACE_NAO = FRAME_TORSO, FRAME_WORLD, FRAME_ROBOT
FRAMES = (FRAME_TORSO, FRAME_WORLD, FRAME_ROBOT)
#: a motion relative to where the robot is, or absolute (angleInterpolation's isAbsolute)
MVT_RELATIVE = 0
MVT_ABSOLUTE = 1
#: the angles or positions commanded, or measured (the useSensors flags)
COMMANDS = 0
SENSORS = 1
#: NAOqi 1.x's interpolation types (a linear ramp, or a smooth one)
INTERPOLATION_LINEAR = 0
INTERPOLATION_SMOOTH = 1
#: NAOqi's degree <-> radian factors
TO_RAD = 0.017453292519943295
TO_DEG = 57.29577951308232
#: the axes a Cartesian command controls (bit mask)
AXIS_MASK_X = 1
AXIS_MASK_Y = 2
AXIS_MASK_Z = 4
AXIS_MASK_WX = 8
AXIS_MASK_WY = 16
AXIS_MASK_WZ = 32
AXIS_MASK_VEL = AXIS_MASK_X | AXIS_MASK_Y | AXIS_MASK_Z
AXIS_MASK_ROT = AXIS_MASK_WX | AXIS_MASK_WY | AXIS_MASK_WZ
AXIS_MASK_ALL = AXIS_MASK_VEL | AXIS_MASK_ROT
