"""The DCM backend seam, after ros2_control's hardware interface.

configure(params) -> activate() -> [read() / write(positions, stiffness) / step(dt)]* -> deactivate()

``read`` returns every sensor under its NAOqi key; ``write`` takes joint targets and
stiffness by joint name. A backend that owns time (a simulator) advances in ``step``.
"""
from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

P = TypeVar("P", bound=BaseModel)


def parse_params(backend: str, model: type[P], params: dict[str, Any]) -> P:
    """``backend_params`` validated; a ValueError names the backend, the field and the problem."""
    try:
        return model.model_validate(params)
    except ValidationError as exc:
        e = exc.errors()[0]
        raise ValueError(f"{backend} backend: {'.'.join(map(str, e['loc']))}: {e['msg']}") from None


class BackendError(RuntimeError):
    """The robot (or what stands in for it) failed: socket gone, simulator error, end of log."""


class Backend(ABC):
    #: True when the backend is the clock (simulation, replay): the DCM steps it
    owns_time: bool = False

    @property
    def simulated(self) -> bool:
        """Whether no real robot is behind this backend (a simulator, a recording, a mock):
        only then does the DCM take ``injectFault``. A real robot's is not."""
        return False
    #: the LED actuator keys this robot has (the DCM accepts ``set`` on these)
    leds: tuple[str, ...] = ()

    @abstractmethod
    def configure(self, params: dict[str, Any]) -> None:
        """Validate parameters and prepare; raise ValueError naming a bad parameter."""

    @abstractmethod
    def activate(self) -> None:
        """Connect / start; after this read() and write() work."""

    @abstractmethod
    def read(self) -> dict[str, Any]:
        """The latest sensor values under NAOqi keys."""

    @abstractmethod
    def write(self, positions: dict[str, float], stiffness: dict[str, float]) -> None:
        """Send joint targets [rad] and stiffness [0..1] by joint name."""

    def write_leds(self, values: dict[str, float]) -> None:
        """Send LED intensities [0..1] by NAOqi LED actuator key (only keys in ``leds``)."""

    def end_cycle(self) -> None:
        """The DCM has written all of this cycle's values (a robot-paced backend may send now)."""

    def wait_frame(self, timeout: float) -> bool:
        """Block until the robot's next frame (robot-paced backends that lock the DCM's cycle to
        their frames); False when none came within ``timeout`` s. Others: no such pacing."""
        raise NotImplementedError(f"{type(self).__name__} has no frames to lock to")

    def stats(self) -> dict[str, Any]:
        """Backend figures worth showing in the DCM's status (frames exchanged, ...)."""
        return {}

    def step(self, dt: float) -> None:
        """Advance the backend's own time (simulators); real robots ignore it."""

    def deactivate(self) -> None:
        """Disconnect; the backend may be activated again."""

    # optional hooks for fault injection and scenarios
    def inject(self, kind: str, params: dict[str, Any]) -> float:
        """Apply a fault or scenario event; the seconds of robot time it needs to come to rest
        (the DCM's cycles run them: the call waits for them, the cycle does not)."""
        raise ValueError(f"backend {type(self).__name__} does not support fault {kind!r}")

    def ground_truth(self) -> dict[str, Any] | None:
        return None
