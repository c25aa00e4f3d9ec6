"""NAO V6 LoLA messages, pure: a sensor frame to NAOqi keys, commands to a command map.

LoLA speaks msgpack with the *old* spec (strings as raw bytes, no bin type) and float32
values. A sensor frame is a map of named arrays (``Position``, ``FSR``, ...); fields are read
by name because encoders disagree on their order. Joint arrays follow LoLA's 25-motor order
(:data:`zenoqi.shared_memory.keys.MOTOR_JOINTS`): there is no RHipYawPitch, which follows
LHipYawPitch mechanically and is reported as a copy of it.
"""
from __future__ import annotations

from typing import Any

import msgpack
import numpy as np

from zenoqi.shared_memory import keys as K

from .table import center_of_pressure, fsr_positions

#: field -> length of every field a NAO V6 frame carries (RobotConfig holds 4 strings)
SENSOR_FIELDS: dict[str, int] = {
    "Position": 25, "Stiffness": 25, "Current": 25, "Temperature": 25, "Status": 25,
    "Accelerometer": 3, "Gyroscope": 3, "Angles": 2, "FSR": 8, "Touch": 14, "Sonar": 2,
    "Battery": 4, "RobotConfig": 4,
}
#: the fields a frame must have for the DCM to publish it
REQUIRED = ("Position", "Stiffness", "Current", "Temperature", "Accelerometer", "Gyroscope", "Angles", "FSR")

#: LoLA's Touch order, as NAOqi touch-sensor names
TOUCH_ORDER: tuple[str, ...] = (
    "ChestBoard/Button", "Head/Touch/Front", "Head/Touch/Middle", "Head/Touch/Rear",
    "LFoot/Bumper/Left", "LFoot/Bumper/Right", "LHand/Touch/Back", "LHand/Touch/Left", "LHand/Touch/Right",
    "RFoot/Bumper/Left", "RFoot/Bumper/Right", "RHand/Touch/Back", "RHand/Touch/Left", "RHand/Touch/Right",
)
#: LoLA's Battery order (nao_lola's enum swaps Status and Current: see docs/BACKENDS.md)
BATTERY_ORDER: tuple[str, ...] = (K.BATTERY_CHARGE, K.BATTERY_STATUS, K.BATTERY_CURRENT, K.BATTERY_TEMPERATURE)

_FSR_POS = fsr_positions()


class ProtocolError(ValueError):
    """A frame that is not a NAO V6 LoLA sensor frame; the message names the field."""


def unpacker() -> msgpack.Unpacker:
    """A streaming decoder for the socket: frames may arrive split or several at once."""
    return msgpack.Unpacker(raw=True, strict_map_key=False, max_buffer_size=1 << 20)


def normalise(raw: Any) -> dict[str, list]:
    """A decoded frame with str keys, every known field checked for type and length."""
    if not isinstance(raw, dict):
        raise ProtocolError(f"LoLA frame must be a map, got {type(raw).__name__}")
    out: dict[str, list] = {}
    for k, v in raw.items():
        name = k.decode("ascii", "replace") if isinstance(k, bytes) else str(k)
        n = SENSOR_FIELDS.get(name)
        if n is None:
            continue  # newer firmware may add fields: ignore what we do not know
        if not isinstance(v, (list, tuple)) or len(v) != n:
            raise ProtocolError(f"LoLA field {name!r}: {n} values expected, got {v!r:.60}")
        if name == "RobotConfig":
            out[name] = [x.decode("ascii", "replace") if isinstance(x, bytes) else str(x) for x in v]
        else:
            if not all(isinstance(x, (int, float)) for x in v):
                raise ProtocolError(f"LoLA field {name!r}: numbers expected")
            out[name] = [float(x) for x in v]
    missing = [f for f in REQUIRED if f not in out]
    if missing:
        raise ProtocolError(f"LoLA frame lacks field(s) {missing}")
    return out


def to_naoqi(frame: dict[str, list], commanded: dict[str, float],
             acc_signs: tuple[float, float, float] = (1.0, 1.0, 1.0),
             gyro_signs: tuple[float, float, float] = (1.0, 1.0, 1.0), angle_z: float = 0.0) -> dict[str, float]:
    """One normalised frame as DCM values under NAOqi keys.

    ``commanded`` holds the joint targets last sent (``Position/Actuator/Value``). The sign
    tuples map LoLA's IMU axes onto NAOqi's (accelerometer reading about -9.81 on Z upright).
    ``angle_z``: the yaw, which LoLA does not give (the backend integrates the gyroscope, as
    NAOqi's AngleZ is).
    """
    out: dict[str, float] = {}
    for i, j in enumerate(K.MOTOR_JOINTS):
        out[K.joint_position_sensor(j)] = frame["Position"][i]
        out[K.joint_hardness_actuator(j)] = frame["Stiffness"][i]
        out[K.joint_current(j)] = frame["Current"][i]
        out[K.joint_temperature(j)] = frame["Temperature"][i]
        if "Status" in frame:
            out[K.joint_temperature_status(j)] = frame["Status"][i]
        out[K.joint_position_actuator(j)] = commanded.get(j, frame["Position"][i])
    for suffix in (K.joint_position_sensor, K.joint_hardness_actuator, K.joint_current,
                   K.joint_temperature, K.joint_temperature_status, K.joint_position_actuator):
        left = suffix("LHipYawPitch")
        if left in out:
            out[suffix("RHipYawPitch")] = out[left]
    for axis, a, g, s_a, s_g in zip("XYZ", frame["Accelerometer"], frame["Gyroscope"], acc_signs, gyro_signs):
        out[K.inertial(f"Accelerometer{axis}")] = s_a * a
        out[K.inertial(f"Gyroscope{axis}")] = s_g * g
    out[K.inertial("AngleX")], out[K.inertial("AngleY")] = frame["Angles"]
    out[K.inertial("AngleZ")] = angle_z
    fsr = np.asarray(frame["FSR"], float).reshape(2, 4)
    for foot, loads in zip(K.FEET, fsr):
        for p, v in zip(K.FSR_POINTS, loads):
            out[K.fsr(foot, p)] = float(v)
        out[K.fsr_total(foot)] = float(loads.sum())
        cop = center_of_pressure(loads, _FSR_POS[foot])
        out[K.fsr_cop(foot, "X")], out[K.fsr_cop(foot, "Y")] = float(cop[0]), float(cop[1])
    for name, v in zip(TOUCH_ORDER, frame.get("Touch", ())):
        out[K.touch(name)] = v
    if "Sonar" in frame:
        out[K.SONAR_LEFT], out[K.SONAR_RIGHT] = frame["Sonar"]
    for key, v in zip(BATTERY_ORDER, frame.get("Battery", ())):
        out[key] = v
    return out


def command_map(
    positions: dict[str, float], stiffness: dict[str, float], leds: dict[str, float]
) -> dict[str, list[float]]:
    """The command map for LoLA: 25 targets, 25 stiffnesses and every LED field.

    A joint or LED missing from the dicts is sent as 0 (stiffness 0: limp, the safe default).
    """
    out = {"Position": [float(positions.get(j, 0.0)) for j in K.MOTOR_JOINTS],
           "Stiffness": [float(stiffness.get(j, 0.0)) for j in K.MOTOR_JOINTS]}
    for field, keys in K.LEDS.items():
        out[field] = [float(leds.get(k, 0.0)) for k in keys]
    return out


def pack(message: dict[str, Any]) -> bytes:
    """Old-spec msgpack (raw strings) with float32 values, as LoLA expects."""
    return msgpack.packb(message, use_bin_type=False, use_single_float=True)
