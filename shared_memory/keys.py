"""NAOqi's names: joints, chains and the ALMemory keys the DCM publishes."""
from __future__ import annotations

#: The 25 motors in LoLA's order (RHipYawPitch is not a motor: it follows LHipYawPitch).
MOTOR_JOINTS: tuple[str, ...] = (
    "HeadYaw", "HeadPitch",
    "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw",
    "LHand", "RHand",
)

#: The 26 joint names in NAOqi's Body order (ALMotion.getBodyNames("Body")).
BODY_JOINTS: tuple[str, ...] = (
    "HeadYaw", "HeadPitch",
    "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw", "LHand",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw", "RHand",
)

CHAINS: dict[str, tuple[str, ...]] = {
    "Head": ("HeadYaw", "HeadPitch"),
    "LArm": ("LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw", "LHand"),
    "LLeg": ("LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll"),
    "RLeg": ("RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll"),
    "RArm": ("RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw", "RHand"),
}
CHAINS["Body"] = BODY_JOINTS
CHAINS["JointActuators"] = tuple(j for j in BODY_JOINTS if j != "RHipYawPitch")
CHAINS["Joints"] = BODY_JOINTS
CHAINS["Arms"] = CHAINS["LArm"] + CHAINS["RArm"]
CHAINS["Legs"] = CHAINS["LLeg"] + CHAINS["RLeg"]

FSR_POINTS: tuple[str, ...] = ("FrontLeft", "FrontRight", "RearLeft", "RearRight")
FEET: tuple[str, ...] = ("LFoot", "RFoot")
INERTIAL: tuple[str, ...] = (
    "AngleX", "AngleY", "AngleZ", "GyroscopeX", "GyroscopeY", "GyroscopeZ",
    "AccelerometerX", "AccelerometerY", "AccelerometerZ",
)
TOUCH: tuple[str, ...] = (
    "Head/Touch/Front", "Head/Touch/Middle", "Head/Touch/Rear", "ChestBoard/Button",
    "LHand/Touch/Back", "LHand/Touch/Left", "LHand/Touch/Right",
    "RHand/Touch/Back", "RHand/Touch/Left", "RHand/Touch/Right",
    "LFoot/Bumper/Left", "LFoot/Bumper/Right", "RFoot/Bumper/Left", "RFoot/Bumper/Right",
)

DEV = "Device/SubDeviceList"


def expand(names: str | list[str] | tuple[str, ...]) -> list[str]:
    """Expand chain names ("LLeg", "Body", ...) into joints, as ALMotion does.

    Raises ``ValueError`` naming the first unknown name.
    """
    if isinstance(names, str):
        names = [names]
    out: list[str] = []
    for n in names:
        if n in CHAINS:
            out.extend(CHAINS[n])
        elif n in BODY_JOINTS:
            out.append(n)
        else:
            raise ValueError(f"unknown joint or chain name {n!r}")
    return out


def joint_position_sensor(j: str) -> str:
    return f"{DEV}/{j}/Position/Sensor/Value"


def joint_position_actuator(j: str) -> str:
    return f"{DEV}/{j}/Position/Actuator/Value"


def joint_hardness_actuator(j: str) -> str:
    return f"{DEV}/{j}/Hardness/Actuator/Value"


def joint_current(j: str) -> str:
    return f"{DEV}/{j}/ElectricCurrent/Sensor/Value"


def joint_temperature(j: str) -> str:
    return f"{DEV}/{j}/Temperature/Sensor/Value"


def joint_temperature_status(j: str) -> str:
    return f"{DEV}/{j}/Temperature/Sensor/Status"


def fsr(foot: str, point: str) -> str:
    return f"{DEV}/{foot}/FSR/{point}/Sensor/Value"


def fsr_total(foot: str) -> str:
    return f"{DEV}/{foot}/FSR/TotalWeight/Sensor/Value"


def fsr_cop(foot: str, axis: str) -> str:
    return f"{DEV}/{foot}/FSR/CenterOfPressure/{axis}/Sensor/Value"


def inertial(name: str) -> str:
    return f"{DEV}/InertialSensor/{name}/Sensor/Value"


def touch(name: str) -> str:
    return f"{DEV}/{name}/Sensor/Value"


BATTERY_CHARGE = f"{DEV}/Battery/Charge/Sensor/Value"
BATTERY_CURRENT = f"{DEV}/Battery/Current/Sensor/Value"
BATTERY_TEMPERATURE = f"{DEV}/Battery/Temperature/Sensor/Value"

def led(name: str) -> str:
    return f"{DEV}/{name}/Actuator/Value"


_RGB = ("Red", "Green", "Blue")
#: NAO V6's LED actuators grouped as LoLA's command fields, in each field's order (eyes are
#: planar: the 8 reds, then greens, then blues, going round from 0 degrees).
LEDS: dict[str, tuple[str, ...]] = {
    "Chest": tuple(led(f"ChestBoard/Led/{c}") for c in _RGB),
    "LFoot": tuple(led(f"LFoot/Led/{c}") for c in _RGB),
    "RFoot": tuple(led(f"RFoot/Led/{c}") for c in _RGB),
    "LEar": tuple(led(f"Ears/Led/Left/{a}Deg") for a in range(0, 360, 36)),
    "REar": tuple(led(f"Ears/Led/Right/{a}Deg") for a in range(0, 360, 36)),
    "LEye": tuple(led(f"Face/Led/{c}/Left/{a}Deg") for c in _RGB for a in range(0, 360, 45)),
    "REye": tuple(led(f"Face/Led/{c}/Right/{a}Deg") for c in _RGB for a in range(0, 360, 45)),
    "Skull": tuple(led(f"Head/Led/{n}") for n in (
        "Front/Left/0", "Front/Left/1", "Front/Right/0", "Front/Right/1", "Middle/Left/0", "Middle/Right/0",
        "Rear/Left/0", "Rear/Left/1", "Rear/Left/2", "Rear/Right/0", "Rear/Right/1", "Rear/Right/2")),
}
LED_KEYS: tuple[str, ...] = tuple(k for group in LEDS.values() for k in group)

SONAR_LEFT = f"{DEV}/US/Left/Sensor/Value"
SONAR_RIGHT = f"{DEV}/US/Right/Sensor/Value"
BATTERY_STATUS = f"{DEV}/Battery/Status/Sensor/Value"

#: Every actuator a DCM accepts in ``set``: Position and Hardness of every motor.
ACTUATOR_KEYS: tuple[str, ...] = tuple(
    k for j in MOTOR_JOINTS for k in (joint_position_actuator(j), joint_hardness_actuator(j))
)


# -- DCM commands ---------------------------------------------------------------------------
#: the DCM's update types for ``set`` (NAOqi's names)
MERGE, CLEAR_ALL, CLEAR_AFTER, CLEAR_BEFORE = "Merge", "ClearAll", "ClearAfter", "ClearBefore"


def device_name(key: str) -> str:
    """The actuator's name as ``DCM.set`` takes it: the ALMemory key without ``Device/SubDeviceList/``."""
    return key[len(DEV) + 1:] if key.startswith(DEV + "/") else key


def dcm_command(key: str, points: list, update: str = CLEAR_ALL) -> list:
    """One ``DCM.set`` command: ``[actuator, update, [[value, time_ms], ...]]``."""
    return [device_name(key), update, [[float(v), float(t)] for v, t in points]]


def position_command(joint: str, points: list, update: str = CLEAR_ALL) -> list:
    return dcm_command(joint_position_actuator(joint), points, update)


def hardness_command(joint: str, points: list, update: str = CLEAR_ALL) -> list:
    return dcm_command(joint_hardness_actuator(joint), points, update)


# -- what the DCM publishes in ALMemory -----------------------------------------------------
DCM_CYCLE = "DCM/Cycle"              # the latest frame's cycle number (ALMemory writes it)
DCM_TIME = "DCM/Time"                # and its DCM time [s]
DCM_STATUS = "DCM/Status"
DCM_CLAMPED = "DCM/Clamped"
DCM_LAST_ERROR = "DCM/LastError"
DCM_COMMANDER = "DCM/Commander"
DCM_LOCKSTEP_TIMEOUTS = "DCM/LockstepTimeouts"
DCM_LOCKSTEP_RESENDS = "DCM/LockstepResends"
EV_BACKEND_ERROR = "DCM/BackendError"
EV_BACKEND_RECOVERED = "DCM/BackendRecovered"
EV_COMMANDER_LOST = "DCM/CommanderLost"
EV_COMMANDER_RETURNED = "DCM/CommanderReturned"


CYCLE_STATS = "CycleStats"


def cycle_stats(service: str, field: str) -> str:
    """A service's cycle statistic (``Count``, ``Overruns``, ``JitterP99Ms``, ...)."""
    return f"{service}/{CYCLE_STATS}/{field}"


# -- what ALMemory publishes about itself ----------------------------------------------------
EV_KEY_ADDED = "ALMemory/KeyAdded"
EV_KEY_REMOVED = "ALMemory/KeyRemoved"
ALMEMORY_LAST_ERROR = "ALMemory/LastError"
ALMEMORY_FRAMES_REFUSED = "ALMemory/FramesRefused"

# -- what ALRobotPose publishes (NAOqi's robotPose key and events) ------------------------------
ROBOT_POSE = "robotPose"
ROBOT_POSE_SINCE = "robotPoseSince"
POSE_FAMILY = "ALRobotPose/PostureFamily"
POSE_RAW = "ALRobotPose/RawPose"
POSE_DISTANCE = "ALRobotPose/Distance"
EV_ROBOT_POSE_CHANGED = "robotPoseChanged"
EV_POSTURE_FAMILY_CHANGED = "PostureFamilyChanged"

# -- what ALMotion publishes in ALMemory ----------------------------------------------------
FALL_MANAGER = "ALMotion/FallManager"
FM_STATE = f"{FALL_MANAGER}/State"
FM_ENABLED = f"{FALL_MANAGER}/Enabled"
FM_CYCLE_MS = f"{FALL_MANAGER}/CycleMs"
FM_FIRST_POLYGON = f"{FALL_MANAGER}/FirstPolygon"
FM_VIRTUAL_POLYGON = f"{FALL_MANAGER}/VirtualPolygon"
FM_COM_PROJECTION = f"{FALL_MANAGER}/CoMProjection"
FM_NEAR_CONTACT = f"{FALL_MANAGER}/NearContact"
FM_FOOT_TILT = f"{FALL_MANAGER}/FootTilt"
FM_DIRECTION = f"{FALL_MANAGER}/Direction"
FM_SECTOR = f"{FALL_MANAGER}/Sector"
FM_DECISION_TIME = f"{FALL_MANAGER}/DecisionTime"
#: the ground frame the polygons are in, as the torso sees it (4x4, row-major nested lists):
#: what places them in 3D (the live view draws ALMotion's own polygons with it)
FM_GROUND_FRAME = f"{FALL_MANAGER}/GroundFrame"
#: the extrapolated CoM's ground point (the acting detector's), [] when there is none
FM_XCOM = f"{FALL_MANAGER}/ExtrapolatedCoM"
#: the pre-filter's verdict on the last frame: "detecting", "deliberate move", "lifted" or
#: "on the floor" (docs/FALL_MANAGER.md)
FM_PREFILTER = f"{FALL_MANAGER}/PreFilter"
#: the robot is lifted (no foot loaded, the trunk held upright): raised (True, then False) on change
EV_LIFTED = f"{FALL_MANAGER}/Lifted"
#: NAOqi's: 1.0 while a foot carries weight; per foot; the event when it changes (a bool)
FOOT_CONTACT = "footContact"
LEFT_FOOT_CONTACT = "leftFootContact"
RIGHT_FOOT_CONTACT = "rightFootContact"
EV_FOOT_CONTACT_CHANGED = "footContactChanged"


def fm_detector(name: str) -> str:
    """A detector's decision of the last cycle (``virtual``, ``prior_art``, ``tilt``)."""
    return f"{FALL_MANAGER}/Detector/{name}"


#: the whole-body balancer (wbEnable): on; holding the legs now; the CoM's distance from its
#: target [m] (-1 while idle); its margin inside the support polygon [m]
WB_ENABLED = "ALMotion/WholeBody/Enabled"
WB_BALANCING = "ALMotion/WholeBody/Balancing"
WB_BALANCE_ERROR = "ALMotion/WholeBody/BalanceError"
WB_COM_MARGIN = "ALMotion/WholeBody/CoMMargin"

MOTION_SAFE_STATE = "ALMotion/SafeState"
WALK_ACTIVE = "ALMotion/Walk/Active"
WALK_ODOMETRY = "ALMotion/Walk/Odometry"
WALK_SENSOR_ODOMETRY = "ALMotion/Walk/SensorOdometry"
MOTION_TASKS = "ALMotion/Tasks"

# ALMotion's events (NAOqi's names where NAOqi has them)
EV_ROBOT_IS_FALLING = "ALMotion/RobotIsFalling"
EV_ROBOT_HAS_FALLEN = "robotHasFallen"
EV_ROBOT_IS_WAKE_UP = "robotIsWakeUp"
EV_MOVE_FAILED = "ALMotion/MoveFailed"
#: zenoqi's: a keyframed posture move stopped because a phase ended elsewhere than planned
EV_POSTURE_PHASE_FAILED = "ALMotion/PostureMoveFailed"
EV_SENSOR_FRAMES_LOST = "ALMotion/SensorFramesLost"
#: zenoqi's: a Cartesian target out of the chain's reach, gone to as near as it can
#: ({method, effector, distanceLeft m, angleLeft rad})
EV_CARTESIAN_OUT_OF_REACH = "ALMotion/Cartesian/OutOfReach"
EV_SENSOR_FRAMES_RESUMED = "ALMotion/SensorFramesResumed"
#: NAOqi's notification event (ALNotificationManager's): what ALMotion tells a person
EV_NOTIFICATION_ADDED = "ALNotificationManager/NotificationAdded"
