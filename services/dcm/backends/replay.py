"""``replay``: a recorded MCAP log played back as if it were the robot.

Each ``step`` moves to the next recorded frame (the log is the clock); ``read`` returns it.
Commands are accepted and kept (``commands``) but move nothing: the log already says what
the robot did. At the end of the log the backend either loops or fails with a clear error,
which puts the DCM in its error state.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict

from ..recorder import read_frames
from .base import Backend, BackendError, parse_params


class ReplayParams(BaseModel):
    model_config = ConfigDict(extra="forbid")
    path: str
    loop: bool = False


class ReplayBackend(Backend):
    owns_time = True
    simulated = True  # type: ignore[assignment]  # no real robot behind it

    def configure(self, params: dict[str, Any]) -> None:
        self.params = parse_params("replay", ReplayParams, params)
        if not Path(self.params.path).is_file():
            raise ValueError(f"replay backend: no log file at {self.params.path!r}")
        self.frames: list[dict[str, Any]] = []
        self.commands: list[tuple[dict[str, float], dict[str, float]]] = []

    def activate(self) -> None:
        try:
            self.frames = [f["values"] for f in read_frames(self.params.path)]
        except Exception as exc:
            raise BackendError(f"replay backend: cannot read {self.params.path}: {exc}") from exc
        if not self.frames:
            raise BackendError(f"replay backend: {self.params.path} holds no DCM frame")
        self.index = 0

    def read(self) -> dict[str, Any]:
        return dict(self.frames[self.index])

    def write(self, positions: dict[str, float], stiffness: dict[str, float]) -> None:
        self.commands.append((dict(positions), dict(stiffness)))
        del self.commands[:-100]

    def step(self, dt: float) -> None:
        if self.index + 1 < len(self.frames):
            self.index += 1
        elif self.params.loop:
            self.index = 0
        else:
            raise BackendError(f"replay backend: end of log after {len(self.frames)} frames")
