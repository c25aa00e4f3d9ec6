"""``mock``: mirrors every command into the sensors (Position/Sensor = last target)."""
from __future__ import annotations

from typing import Any

from zenoqi.shared_memory import keys as K

from .base import Backend


class MockBackend(Backend):
    owns_time = False
    simulated = True  # type: ignore[assignment]  # no real robot behind it
    leds = K.LED_KEYS

    def configure(self, params: dict[str, Any]) -> None:
        unknown = set(params) - {"initial"}
        if unknown:
            raise ValueError(f"mock backend: unknown parameter(s) {sorted(unknown)}")
        self.positions = {j: 0.0 for j in K.BODY_JOINTS}
        self.stiffness = {j: 0.0 for j in K.BODY_JOINTS}
        self.positions.update(params.get("initial", {}))
        self.led_values = {k: 0.0 for k in self.leds}

    def activate(self) -> None:
        pass

    def read(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for j in K.BODY_JOINTS:
            out[K.joint_position_sensor(j)] = self.positions[j]
            out[K.joint_position_actuator(j)] = self.positions[j]
            out[K.joint_hardness_actuator(j)] = self.stiffness[j]
        for foot in K.FEET:
            for p in K.FSR_POINTS:
                out[K.fsr(foot, p)] = 5.36 / 8
            out[K.fsr_total(foot)] = 5.36 / 2
        for n in K.INERTIAL:
            out[K.inertial(n)] = -9.81 if n == "AccelerometerZ" else 0.0
        out[K.BATTERY_CHARGE] = 1.0
        out.update(self.led_values)
        return out

    def write(self, positions: dict[str, float], stiffness: dict[str, float]) -> None:
        self.positions.update(positions)
        self.stiffness.update(stiffness)
        if "LHipYawPitch" in positions:
            self.positions["RHipYawPitch"] = positions["LHipYawPitch"]

    def write_leds(self, values: dict[str, float]) -> None:
        self.led_values.update(values)
