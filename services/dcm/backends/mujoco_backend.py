"""``mujoco``: the simulated NAO of robot_sim, in the posture and scenario of the config."""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, cast

from pydantic import BaseModel, ConfigDict, Field

from .base import Backend, BackendError, parse_params

if TYPE_CHECKING:
    from zenoqi.robot_sim.sim import NaoSim


class MujocoParams(BaseModel):
    model_config = ConfigDict(extra="forbid")
    posture: str = "Crouch"
    stiffness: float = Field(default=0.0, ge=0.0, le=1.0)
    seed: int = 0
    encoder_noise: float = Field(default=0.0, ge=0.0, le=0.1)
    fsr_noise: float = Field(default=0.0, ge=0.0, le=1.0)
    settle_s: float = Field(default=1.0, ge=0.0, le=10.0)


class MujocoBackend(Backend):
    owns_time = True
    simulated = True  # type: ignore[assignment]  # no real robot behind it

    def configure(self, params: dict[str, Any]) -> None:
        self.params = parse_params("mujoco", MujocoParams, params)
        from zenoqi.robot_sim.description.postures import get
        get(self.params.posture)  # fails now, with the list, on an unknown posture
        self._sim: NaoSim | None = None
        #: MuJoCo's resets seen, and why the simulation is unsound (None: it is sound)
        self._resets, self._unstable = 0, cast("str | None", None)

    @property
    def sim(self) -> NaoSim:
        if self._sim is None:
            raise BackendError("mujoco backend: not activated")
        return self._sim

    def activate(self) -> None:
        from zenoqi.robot_sim.sim import NaoSim
        p = self.params
        self._sim = NaoSim(seed=p.seed, encoder_noise=p.encoder_noise, fsr_noise=p.fsr_noise)
        # settle holding the posture, then leave the stiffness the config asks for
        self.sim.set_posture(p.posture, settle=p.settle_s, stiffness=1.0)
        self.sim.set_stiffness(p.stiffness)
        self._resets, self._unstable = self.sim.resets, None

    def read(self) -> dict[str, Any]:
        if self._unstable is not None:  # until the robot is placed again: its state is MuJoCo's restart, not a robot's
            raise BackendError(f"{self._unstable}; place the simulated robot again (injectFault posture) or "
                               f"restart the DCM")
        try:
            return self.sim.read_sensors()
        except Exception as exc:  # a MuJoCo error is the robot failing
            raise BackendError(f"simulator read failed: {exc}") from exc

    def write(self, positions: dict[str, float], stiffness: dict[str, float]) -> None:
        self.sim.set_targets(positions)
        self.sim.set_stiffness(stiffness)

    def step(self, dt: float) -> None:
        try:
            self.sim.step(dt)
        except Exception as exc:
            raise BackendError(f"simulator step failed: {exc}") from exc
        if self.sim.resets != self._resets:
            self._resets = self.sim.resets
            self._unstable = (f"simulator unstable: MuJoCo reset its state at t={self.sim.time:.3f} s (a position, "
                              f"velocity or acceleration not finite)")
            raise BackendError(self._unstable)
        if not all(abs(x) < 1e3 for x in self.sim.d.qpos[:3]):
            raise BackendError("simulator diverged (torso position not finite)")

    def inject(self, kind: str, params: dict[str, Any]) -> float:
        s = self.sim
        if kind == "push":
            s.push(float(params["direction"]), float(params["impulse"]), float(params.get("duration", 0.05)))
        elif kind == "encoder":
            s.add_encoder_fault(str(params["joint"]), str(params.get("mode", "drift")), float(params["amount"]))
        elif kind == "hold":
            s.hold(bool(params.get("on", True)), float(params.get("lift", 0.0)))
        elif kind == "posture":
            # placed here, settled by the DCM's own cycles (holding the posture), not in this call
            s.set_posture(str(params["name"]), settle=0.0)
            self._resets, self._unstable = s.resets, None  # a sound robot again
            return float(params.get("settle", 1.0))
        else:
            raise ValueError(f"mujoco backend: unknown fault or scenario {kind!r} (push, encoder, hold, posture)")
        return 0.0

    def ground_truth(self) -> dict[str, Any]:
        return self.sim.ground_truth()
