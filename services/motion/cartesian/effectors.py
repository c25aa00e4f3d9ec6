"""NAOqi's six effectors: a point on a body, and the joints that move it.

NAOqi defines an effector as a fixed point at the end of a chain: ``Head`` at the neck
(the HeadPitch joint), ``LArm``/``RArm`` at the hand (the table's ``LArm``/``RArm`` frames, on
the wrist), ``LLeg``/``RLeg`` at the sole centre under the ankle, and ``Torso`` at the torso
origin. Each is a frame of the shared model (``robot_sim/description``), so FK here and in
the simulator agree by construction.
"""
from __future__ import annotations

from dataclasses import dataclass

from zenoqi.shared_memory.errors import BadArgumentsError

LEG_L = ("LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll")
LEG_R = ("RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll")


@dataclass(frozen=True)
class Effector:
    name: str
    #: the model frame that carries the point (a body or a site of the MJCF)
    frame: str
    #: the joints inverse kinematics may move for it (RHipYawPitch follows LHipYawPitch)
    joints: tuple[str, ...]


EFFECTORS: dict[str, Effector] = {e.name: e for e in (
    Effector("Head", "HeadPitch", ("HeadYaw", "HeadPitch")),
    Effector("LArm", "LArm", ("LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw")),
    Effector("RArm", "RArm", ("RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw")),
    Effector("LLeg", "LLeg", LEG_L),
    Effector("RLeg", "RLeg", LEG_R),
    # the torso moves over feet that stay where they are: both legs move
    Effector("Torso", "Torso", LEG_L + LEG_R[1:]),
)}


def effector(name: object, what: str) -> Effector:
    """The effector called ``name``; the error names the method and the known effectors."""
    if not isinstance(name, str) or name not in EFFECTORS:
        raise BadArgumentsError(f"ALMotion.{what}: unknown effector {name!r}; effectors are "
                                f"{', '.join(EFFECTORS)}")
    return EFFECTORS[name]
