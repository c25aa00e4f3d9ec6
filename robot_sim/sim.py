"""The simulated NAO V6: MuJoCo physics, stiffness-scaled servos, NAOqi-unit sensors.

``NaoSim`` is what a DCM backend drives: joint targets and stiffness in, one sensor dict
(NAOqi keys and units) out per read. A separate :meth:`NaoSim.ground_truth` (contacts of
every body with the floor, body poses, the true CoM) exists for evaluation only.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from zenoqi.shared_memory import keys as K

from .description import motors
from .description import table as nao_table
from .description.mjcf import MJCF
from .description.postures import Posture
from .description.postures import get as get_posture
from .description.table import HAND_SPEED, HANDS  # the hands are kinematic: no finger physics

G = 9.81


@dataclass
class EncoderFault:
    """A broken magnetic rotary encoder (MRE): the reading drifts or jumps, the servo follows it."""

    joint: str
    kind: str  # "drift" [rad/s] or "jump" [rad]
    amount: float
    start: float

    def offset(self, t: float) -> float:
        if t < self.start:
            return 0.0
        return self.amount * (t - self.start) if self.kind == "drift" else self.amount


def rpy_from_quat(q: np.ndarray) -> tuple[float, float, float]:
    """Roll, pitch, yaw (x-y-z extrinsic, NAOqi's AngleX/AngleY/AngleZ) of a wxyz quaternion."""
    flat = np.zeros(9)
    mujoco.mju_quat2Mat(flat, q)
    R = flat.reshape(3, 3)
    roll = float(np.arctan2(R[2, 1], R[2, 2]))
    pitch = float(np.arctan2(-R[2, 0], np.hypot(R[2, 1], R[2, 2])))
    yaw = float(np.arctan2(R[1, 0], R[0, 0]))
    return roll, pitch, yaw


def quat_from_rpy(roll: float, pitch: float, yaw: float = 0.0) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_euler2Quat(q, np.array([roll, pitch, yaw]), "XYZ")
    return q


def lowest_point(m: mujoco.MjModel, d: mujoco.MjData, skip: tuple[int, ...] = ()) -> float:
    """The lowest world z of the model's spheres, cylinders and boxes as posed in ``d``."""
    low = np.inf
    for g in range(m.ngeom):
        if g in skip:
            continue
        pos, R, size = d.geom_xpos[g], d.geom_xmat[g].reshape(3, 3), m.geom_size[g]
        t = m.geom_type[g]
        if t == mujoco.mjtGeom.mjGEOM_SPHERE:
            z = pos[2] - size[0]
        elif t == mujoco.mjtGeom.mjGEOM_CYLINDER:
            axis = R[:, 2]
            radial = size[0] * np.sqrt(max(0.0, 1 - axis[2] ** 2))
            z = pos[2] - abs(axis[2]) * size[1] - radial
        elif t == mujoco.mjtGeom.mjGEOM_BOX:
            z = pos[2] - np.abs(R[2, :]) @ size
        else:
            continue
        low = min(low, z)
    return float(low)


class NaoSim:
    """One simulated NAO on a floor."""

    def __init__(self, seed: int = 0, encoder_noise: float = 0.0, fsr_noise: float = 0.0,
                 model_path: str | Path = MJCF) -> None:
        if encoder_noise < 0 or fsr_noise < 0:
            raise ValueError("noise levels must be >= 0")
        self.m = mujoco.MjModel.from_xml_path(str(model_path))
        self.d = mujoco.MjData(self.m)
        self.rng = np.random.default_rng(seed)
        self.encoder_noise = encoder_noise
        self.fsr_noise = fsr_noise
        m = self.m
        self.hinges = [m.joint(i).name for i in range(m.njnt) if m.jnt_type[i] == mujoco.mjtJoint.mjJNT_HINGE]
        self.qadr = {n: int(m.jnt_qposadr[m.joint(n).id]) for n in self.hinges}
        self.vadr = {n: int(m.jnt_dofadr[m.joint(n).id]) for n in self.hinges}
        self.actuators = [m.actuator(i).name for i in range(m.nu)]
        self.act_index = {n: i for i, n in enumerate(self.actuators)}
        self.act_qadr = np.array([self.qadr[n] for n in self.actuators])
        self.act_vadr = np.array([self.vadr[n] for n in self.actuators])
        self.kp = m.actuator_gainprm[:, 0].copy()
        self.kv = -m.actuator_biasprm[:, 2].copy()
        drives = [motors.joint_motor(n) for n in self.actuators]
        self.stall = np.array([d.stall_torque for d in drives])
        self.no_load = np.array([d.no_load_speed for d in drives])
        # a servo's own friction is in its tuned response; its gear train's shows as it goes limp
        self.friction = m.dof_frictionloss[self.act_vadr].copy()
        self.backdrive = motors.BACKDRIVE_SHARE * self.stall
        self._bounds = np.empty((m.nu, 2))
        self.lower = m.jnt_range[[m.joint(n).id for n in self.actuators], 0].copy()
        self.upper = m.jnt_range[[m.joint(n).id for n in self.actuators], 1].copy()
        self.targets = np.zeros(m.nu)
        self.stiffness = np.zeros(m.nu)
        self.hand = {h: 0.0 for h in HANDS}
        self.hand_target = {h: 0.0 for h in HANDS}
        self.hand_stiffness = {h: 0.0 for h in HANDS}
        self.faults: dict[str, EncoderFault] = {}
        self.torso = m.body("Torso").id
        self.sole_geom = {"LFoot": m.geom("LSole").id, "RFoot": m.geom("RSole").id}
        self.foot_body = {"LFoot": m.body("LAnkleRoll").id, "RFoot": m.body("RAnkleRoll").id}
        self.fsr_local = nao_table.fsr_positions()
        self.floor = m.geom("floor").id
        self._push_force = np.zeros(3)
        self._push_until = -1.0
        self._held: np.ndarray | None = None
        self._force = np.zeros(6)
        self.set_stiffness(0.0)

    # -- time ---------------------------------------------------------------------------
    @property
    def time(self) -> float:
        return float(self.d.time)

    @property
    def timestep(self) -> float:
        return float(self.m.opt.timestep)

    @property
    def resets(self) -> int:
        """How many times MuJoCo has reset the simulation because a position, velocity or
        acceleration was not finite or was huge (it warns and starts again from the model's
        rest pose: the robot jumps there); 0 in a sound run."""
        w = self.d.warning
        return sum(int(w[k].number) for k in (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                                               mujoco.mjtWarning.mjWARN_BADQACC))

    def step(self, dt: float = 0.01) -> None:
        """Advance ``dt`` seconds (a whole number of physics steps)."""
        n = max(1, int(round(dt / self.timestep)))
        for _ in range(n):
            self._apply_servo_faults()
            self._apply_torque_speed()
            if self.d.time < self._push_until:
                self.d.xfrc_applied[self.torso, :3] = self._push_force
            else:
                self.d.xfrc_applied[self.torso, :3] = 0.0
            mujoco.mj_step(self.m, self.d)
            if self._held is not None:
                self.d.qpos[:7] = self._held
                self.d.qvel[:6] = 0.0
        for h in HANDS:
            if self.hand_stiffness[h] > 0:
                delta = self.hand_target[h] - self.hand[h]
                self.hand[h] += float(np.clip(delta, -HAND_SPEED * n * self.timestep, HAND_SPEED * n * self.timestep))

    # -- commands -----------------------------------------------------------------------
    def set_targets(self, targets: dict[str, float]) -> dict[str, float]:
        """Set joint position targets; returns the clamped values of targets outside the limits."""
        clamped = {}
        for name, v in targets.items():
            if name in HANDS:
                self.hand_target[name] = float(np.clip(v, 0.0, 1.0))
                continue
            if name == "RHipYawPitch":
                continue  # follows LHipYawPitch
            i = self._act(name)
            c = float(np.clip(v, self.lower[i], self.upper[i]))
            if c != v:
                clamped[name] = c
            self.targets[i] = c
        self._apply_servo_faults()
        return clamped

    def set_stiffness(self, value: float | dict[str, float]) -> None:
        """NAOqi stiffness 0..1: scales the servo gain, damping and torque range; the gear
        train's back-drive friction grows as the stiffness goes (``motors.BACKDRIVE_SHARE``)."""
        if isinstance(value, dict):
            for name, s in value.items():
                if not 0.0 <= s <= 1.0:
                    raise ValueError(f"stiffness of {name} must be in [0, 1], got {s}")
                if name in HANDS:
                    self.hand_stiffness[name] = float(s)
                elif name != "RHipYawPitch":
                    self.stiffness[self._act(name)] = float(s)
        else:
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"stiffness must be in [0, 1], got {value}")
            self.stiffness[:] = value
            for h in HANDS:
                self.hand_stiffness[h] = float(value)
        stiff = self.stiffness
        self.m.actuator_gainprm[:, 0] = self.kp * stiff
        self.m.actuator_biasprm[:, 1] = -self.kp * stiff
        self.m.actuator_biasprm[:, 2] = -self.kv * stiff
        self.m.dof_frictionloss[self.act_vadr] = self.friction + (1.0 - stiff) * self.backdrive
        self._apply_torque_speed()

    def _apply_torque_speed(self) -> None:
        # each servo's torque range: its motor's torque-speed envelope, scaled by stiffness
        bounds = motors.torque_bounds(self.stall, self.no_load, self.d.qvel[self.act_vadr], self._bounds)
        np.multiply(bounds, self.stiffness[:, None], out=self.m.actuator_forcerange)

    def _act(self, name: str) -> int:
        try:
            return self.act_index[name]
        except KeyError:
            raise ValueError(f"unknown joint {name!r}") from None

    def push(self, direction_deg: float, impulse: float, duration: float = 0.05) -> None:
        """An impulse [N*s] at the torso, horizontal; 0 deg forward, +90 right (clockwise)."""
        if not 0 < duration <= 1.0:
            raise ValueError(f"push duration must be in (0, 1] s, got {duration}")
        if impulse < 0 or impulse > 50:
            raise ValueError(f"push impulse must be in [0, 50] N*s, got {impulse}")
        a = np.deg2rad(direction_deg)
        self._push_force = impulse / duration * np.array([np.cos(a), -np.sin(a), 0.0])
        self._push_until = self.time + duration

    def hold(self, on: bool = True, lift: float = 0.0) -> None:
        """Hold the torso still in the air (a person carrying the robot), or let go."""
        if on:
            self.d.qpos[2] += lift
            self._held = self.d.qpos[:7].copy()
            self.d.qvel[:6] = 0.0
            mujoco.mj_forward(self.m, self.d)
        else:
            self._held = None

    def add_encoder_fault(self, joint: str, kind: str, amount: float, start: float | None = None) -> None:
        if kind not in ("drift", "jump"):
            raise ValueError(f"encoder fault kind must be 'drift' or 'jump', got {kind!r}")
        self._act(joint)
        self.faults[joint] = EncoderFault(joint, kind, float(amount), self.time if start is None else start)

    def _apply_servo_faults(self) -> None:
        # the servo regulates the faulty reading: the true angle moves by minus the offset
        ctrl = self.targets.copy()
        for j, f in self.faults.items():
            i = self.act_index[j]
            ctrl[i] = np.clip(ctrl[i] - f.offset(self.time), self.lower[i], self.upper[i])
        self.d.ctrl[:] = ctrl

    # -- state set-up ---------------------------------------------------------------------
    def set_joint_angles(self, angles: dict[str, float]) -> None:
        for name, v in angles.items():
            if name in HANDS:
                self.hand[name] = self.hand_target[name] = float(v)
                continue
            if name not in self.qadr:
                raise ValueError(f"unknown joint {name!r}")
            self.d.qpos[self.qadr[name]] = v
        self.d.qpos[self.qadr["RHipYawPitch"]] = self.d.qpos[self.qadr["LHipYawPitch"]]
        self.d.qvel[:] = 0.0
        self.targets[:] = np.clip([self.d.qpos[a] for a in self.act_qadr], self.lower, self.upper)
        mujoco.mj_forward(self.m, self.d)

    def place_on_floor(self, x: float = 0.0, y: float = 0.0, roll: float = 0.0, pitch: float = 0.0,
                       yaw: float = 0.0, clearance: float = 0.002) -> None:
        """Put the torso at (x, y) with that attitude, its lowest geom ``clearance`` above the floor."""
        self.d.qpos[0:3] = [x, y, 1.0]
        self.d.qpos[3:7] = quat_from_rpy(roll, pitch, yaw)
        self.d.qvel[:] = 0.0
        mujoco.mj_forward(self.m, self.d)
        self.d.qpos[2] -= self.lowest_point() - clearance
        mujoco.mj_forward(self.m, self.d)

    def lowest_point(self) -> float:
        """The lowest z of any robot collision geom (cylinders, spheres, boxes)."""
        return lowest_point(self.m, self.d, skip=(self.floor,))

    def set_posture(self, posture: str | Posture, settle: float = 1.5, stiffness: float = 1.0) -> None:
        """Put the robot in a named posture on the floor and let it come to rest."""
        p = get_posture(posture) if isinstance(posture, str) else posture
        self.d.time = 0.0
        self._held = None
        self._push_until = -1.0  # time restarts at 0: a push or fault timed on the old clock must go
        self.faults.clear()
        self.set_joint_angles(p.angles)
        self.set_stiffness(stiffness)
        self.place_on_floor(roll=p.torso_roll, pitch=p.torso_pitch)
        self.settle(settle)
        self.d.time = 0.0

    def settle(self, seconds: float) -> None:
        self.step(seconds)

    # -- sensors -----------------------------------------------------------------------------
    def joint_angles(self) -> dict[str, float]:
        return {n: float(self.d.qpos[a]) for n, a in self.qadr.items()}

    def _foot_loads(self) -> dict[str, np.ndarray]:
        """Per foot, the load [kg] on its 4 FSRs from the sole's floor contacts (bilinear split)."""
        loads = {foot: np.zeros(4) for foot in K.FEET}
        d = self.d
        for i in range(d.ncon):
            c = d.contact[i]
            for foot, g in self.sole_geom.items():
                if c.geom1 == g or c.geom2 == g:
                    mujoco.mj_contactForce(self.m, d, i, self._force)
                    fn = abs(self._force[0]) / G
                    b = self.foot_body[foot]
                    p = d.xmat[b].reshape(3, 3).T @ (c.pos - d.xpos[b])
                    pts = self.fsr_local[foot]
                    xf, xr = pts[[0, 1], 0].mean(), pts[[2, 3], 0].mean()
                    yl, yr = pts[[0, 2], 1].mean(), pts[[1, 3], 1].mean()
                    u = np.clip((p[0] - xr) / (xf - xr), 0, 1)
                    v = np.clip((p[1] - yr) / (yl - yr), 0, 1)
                    loads[foot] += fn * np.array([u * v, u * (1 - v), (1 - u) * v, (1 - u) * (1 - v)])
        if self.fsr_noise:
            for foot in loads:
                loads[foot] = np.maximum(0.0, loads[foot] + self.rng.normal(0, self.fsr_noise, 4))
        return loads

    def read_sensors(self) -> dict[str, float]:
        """One frame of every sensor under its NAOqi key, in NAOqi units."""
        d = self.d
        out: dict[str, float] = {}
        noise = self.rng.normal(0.0, self.encoder_noise, len(self.hinges)) if self.encoder_noise else None
        for i, n in enumerate(self.hinges):
            q = float(d.qpos[self.qadr[n]])
            if n in self.faults:
                q += self.faults[n].offset(self.time)
            elif n == "RHipYawPitch" and "LHipYawPitch" in self.faults:
                q += self.faults["LHipYawPitch"].offset(self.time)
            if noise is not None:
                q += float(noise[i])
            out[K.joint_position_sensor(n)] = q
        for h in HANDS:
            out[K.joint_position_sensor(h)] = self.hand[h]
        force = d.actuator_force
        for i, n in enumerate(self.actuators):
            # NAO's motors: about 1 A per N*m at the joint after the gearbox (order of magnitude)
            out[K.joint_current(n)] = float(abs(force[i]))
            out[K.joint_temperature(n)] = 30.0
            out[K.joint_temperature_status(n)] = 0
            out[K.joint_position_actuator(n)] = float(self.targets[i])
            out[K.joint_hardness_actuator(n)] = float(self.stiffness[i])
        for h in HANDS:
            out[K.joint_current(h)] = 0.0
            out[K.joint_temperature(h)] = 30.0
            out[K.joint_temperature_status(h)] = 0
            out[K.joint_position_actuator(h)] = self.hand_target[h]
            out[K.joint_hardness_actuator(h)] = self.hand_stiffness[h]
        for n in ("RHipYawPitch",):
            out[K.joint_current(n)] = 0.0
            out[K.joint_temperature(n)] = 30.0
            out[K.joint_temperature_status(n)] = 0
            out[K.joint_position_actuator(n)] = out[K.joint_position_actuator("LHipYawPitch")]
            out[K.joint_hardness_actuator(n)] = out[K.joint_hardness_actuator("LHipYawPitch")]
        loads = self._foot_loads()
        for foot in K.FEET:
            ld = loads[foot]
            for p, v in zip(K.FSR_POINTS, ld):
                out[K.fsr(foot, p)] = float(v)
            total = float(ld.sum())
            out[K.fsr_total(foot)] = total
            cop = nao_table.center_of_pressure(ld, self.fsr_local[foot])
            out[K.fsr_cop(foot, "X")] = float(cop[0])
            out[K.fsr_cop(foot, "Y")] = float(cop[1])
        roll, pitch, yaw = rpy_from_quat(d.sensor("torso_quat").data)
        acc = d.sensor("accelerometer").data
        gyro = d.sensor("gyrometer").data
        out[K.inertial("AngleX")] = roll
        out[K.inertial("AngleY")] = pitch
        out[K.inertial("AngleZ")] = yaw
        # NAOqi's accelerometer reads the gravity vector in torso axes (AccZ ~ -9.81 upright)
        out[K.inertial("AccelerometerX")] = float(-acc[0])
        out[K.inertial("AccelerometerY")] = float(-acc[1])
        out[K.inertial("AccelerometerZ")] = float(-acc[2])
        out[K.inertial("GyroscopeX")] = float(gyro[0])
        out[K.inertial("GyroscopeY")] = float(gyro[1])
        out[K.inertial("GyroscopeZ")] = float(gyro[2])
        out[K.BATTERY_CHARGE] = max(0.0, 1.0 - self.time / (90 * 60.0))
        out[K.BATTERY_CURRENT] = -1.5
        out[K.BATTERY_TEMPERATURE] = 35.0
        for t in K.TOUCH:
            out[K.touch(t)] = 0.0
        return out

    # -- ground truth (evaluation only; services never see it) -------------------------------
    def com(self) -> np.ndarray:
        return self.d.subtree_com[self.torso].copy()

    def floor_contacts(self) -> dict[str, float]:
        """Body name -> total normal force [N] of its contacts with the floor."""
        out: dict[str, float] = {}
        d, m = self.d, self.m
        for i in range(d.ncon):
            c = d.contact[i]
            other = c.geom2 if c.geom1 == self.floor else c.geom1 if c.geom2 == self.floor else None
            if other is None:
                continue
            mujoco.mj_contactForce(m, d, i, self._force)
            name = m.body(m.geom_bodyid[other]).name
            out[name] = out.get(name, 0.0) + abs(float(self._force[0]))
        return out

    def ground_truth(self) -> dict:
        d, m = self.d, self.m
        return {
            "time": self.time,
            "com": self.com().tolist(),
            "contacts": self.floor_contacts(),
            "qpos": d.qpos.tolist(),
            "torso_pos": d.xpos[self.torso].tolist(),
            "torso_quat": d.xquat[self.torso].tolist(),
            "bodies": {m.body(b).name: d.xpos[b].tolist() for b in range(1, m.nbody)},
        }
