"""What the view shows, logged to a Rerun recording: one method per kind of input.

Entities (Rerun paths), on the ``dcm_time`` timeline (the DCM's clock, seconds):

- ``world/robot/<Body>``: each body's pose; its collision primitives under it (static);
- ``world/ground/first_polygon``, ``world/ground/virtual_polygon``: the patent's two support
  polygons laid on the floor; ``world/ground/com`` and ``world/ground/xcom``: the CoM's ground
  projection and the extrapolated CoM (live: ALMotion's own, as it publishes them with their
  ground frame; from a log: the same :class:`FallPipeline` run on the recorded frames);
- ``world/status``: a label over the robot: posture, fall manager state, fall sector;
- ``events``: every ALMemory event as a text log (the timeline of what happened);
- ``fall_manager/<detector>``: each detector's margin outside its polygon [m] (tilt: rad);
- ``cycles/jitter_p99_ms/<Service>``, ``cycles/overruns/<Service>``: from the CycleStats keys.

Live, the fall manager's state and decisions are ALMotion's own (its ALMemory keys); from a log
they are the local pipeline's, with ALRobotPose's classifier giving the posture pre-filter.
"""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from zenoqi.shared_memory import keys as K

from .body import ROBOT_RGB, SOLE_RGB, RobotBody, ground_to_world

FIRST_RGB, VIRTUAL_RGB, COM_RGB, XCOM_RGB = (60, 200, 90), (255, 170, 40), (230, 40, 40), (200, 60, 230)
DETECTORS = ("virtual", "prior_art", "tilt", "xcom")
CYCLE_SERVICES = ("DCM", "ALRobotPose", "ALMotion")


def blueprint() -> rrb.Blueprint:
    """The robot in 3D on the left; events, the detectors' margins and the cycles on the right."""
    robot = rrb.Spatial3DView(
        origin="/world", name="robot", background=[38, 42, 50],
        eye_controls=rrb.EyeControls3D(position=[0.85, -0.7, 0.5], look_target=[0.0, 0.0, 0.18],
                                       eye_up=[0, 0, 1], tracking_entity="/world/robot/Torso"))
    side = rrb.Vertical(
        rrb.TextLogView(origin="/events", name="events"),
        rrb.TimeSeriesView(origin="/fall_manager", name="fall manager: margin outside the polygon (m)"),
        rrb.TimeSeriesView(origin="/cycles/jitter_p99_ms", name="cycle start jitter p99 (ms)"),
        rrb.TimeSeriesView(origin="/cycles/overruns", name="cycle overruns"),
        row_shares=[3, 2, 2, 2])
    return rrb.Blueprint(rrb.Horizontal(robot, side, column_shares=[3, 2]),
                         rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed"),
                         rrb.TimePanel(state="collapsed"))


def _shapes(body: RobotBody, name: str) -> list[tuple[str, Any]]:
    """The static Rerun archetypes of one body's primitives, one per kind."""
    out = []
    colour = SOLE_RGB if name.endswith("AnkleRoll") else ROBOT_RGB
    by_kind: dict[str, list] = {}
    for s in body.shapes[name]:
        by_kind.setdefault(s.kind, []).append(s)
    for kind, shapes in by_kind.items():
        centres = [s.centre for s in shapes]
        quats = [rr.Quaternion(xyzw=s.quat_xyzw) for s in shapes]
        colours = [SOLE_RGB if s.name.endswith("Sole") else colour for s in shapes]
        arch: rr.Ellipsoids3D | rr.Cylinders3D | rr.Boxes3D
        if kind == "sphere":
            arch = rr.Ellipsoids3D(radii=[s.size[0] for s in shapes], centers=centres, quaternions=quats,
                                   colors=colours, fill_mode="solid")
        elif kind == "cylinder":
            arch = rr.Cylinders3D(radii=[s.size[0] for s in shapes], lengths=[2 * s.size[1] for s in shapes],
                                  centers=centres, quaternions=quats, colors=colours, fill_mode="solid")
        else:
            arch = rr.Boxes3D(half_sizes=[s.size for s in shapes], centers=centres, quaternions=quats,
                              colors=colours, fill_mode="solid")
        out.append(({"sphere": "spheres", "cylinder": "cylinders", "box": "boxes"}[kind], arch))
    return out


def _loop(points: np.ndarray) -> np.ndarray:
    return np.vstack([points, points[:1]]) if len(points) else points


class Scene:
    """Logs frames, ALMemory values and events of one robot to ``recording``."""

    def __init__(self, recording: rr.RecordingStream, pipeline, local_decisions: bool = False,
                 body: RobotBody | None = None) -> None:
        self.rec = recording
        self.body = body or RobotBody()
        self.pipeline = pipeline
        self.local_decisions = local_decisions
        self.time_s = 0.0
        self.frames = 0
        self.pose: str | None = None
        self.odometry = (0.0, 0.0)
        self.state = "Monitoring"
        self.sector: str | None = None
        self._overruns: dict[str, int] = {}
        #: live: ALMotion's latest support (first, virtual, com, xcom, ground frame), or None
        self._published: tuple | None = None
        for name in self.body.bodies:
            for sub, arch in _shapes(self.body, name):
                self.rec.log(f"world/robot/{name}/{sub}", arch, static=True)
        self.rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)

    # -- inputs ------------------------------------------------------------------------------
    def at(self, time_s: float) -> None:
        self.time_s = float(time_s)
        self.rec.set_time("dcm_time", duration=self.time_s)

    def frame(self, time_s: float, values: Mapping[str, Any], qpos: list[float] | None = None) -> None:
        """One DCM frame: the bodies, the polygons, the CoM and the extrapolated CoM (live:
        ALMotion's latest, as it published them; from a log: the local pipeline's)."""
        self.at(time_s)
        rec = self.rec
        poses = self.body.pose(values, self.odometry, qpos)
        for name, (pos, quat) in poses.items():
            rec.log(f"world/robot/{name}", rr.Transform3D(translation=pos, quaternion=rr.Quaternion(xyzw=quat)))
        if self.local_decisions:
            event = self.pipeline.step(values, time_s * 1000.0, self.pose)
            s = self.pipeline.support
            xcom = self.pipeline.manager.detectors["xcom"].point
            support = (s.first_polygon, s.virtual_polygon, s.com, xcom, s.to_torso) if s is not None else None
        else:
            support = self._published
        self._support(support)
        if self.local_decisions:
            m = self.pipeline.manager
            for n, d in m.decisions.items():
                self._margin(n, d.margin)
            if m.state != self.state or (m.fall_sector and m.fall_sector != self.sector):
                self.state, self.sector = m.state, m.fall_sector or self.sector
                self.event(time_s, f"{K.FM_STATE} (replayed)", m.state)
            for name, value in event.events.items():
                self.event(time_s, f"{name} (replayed)", value)
        self._status(poses["Torso"][0])
        self.frames += 1

    def _support(self, support: tuple | None) -> None:
        """The two polygons, the CoM's projection and the extrapolated CoM, laid on the floor
        from their ground frame (``support``: first, virtual, com, xcom or None, to_torso)."""
        rec = self.rec
        if support is None or support[4] is None:  # off its feet: no support polygon to draw
            for e in ("first_polygon", "virtual_polygon", "com", "xcom"):
                rec.log(f"world/ground/{e}", rr.Clear(recursive=False))
            return
        first_p, virtual_p, com, xcom, to_torso = support
        torso = self.body.torso_transform()
        first = ground_to_world(torso, to_torso, first_p)
        virtual = ground_to_world(torso, to_torso, virtual_p, lift=0.004)
        rec.log("world/ground/first_polygon", rr.LineStrips3D([_loop(first)], colors=[FIRST_RGB], radii=0.004))
        rec.log("world/ground/virtual_polygon", rr.LineStrips3D([_loop(virtual)], colors=[VIRTUAL_RGB], radii=0.003))
        rec.log("world/ground/com", rr.Points3D(ground_to_world(torso, to_torso, com, 0.006),
                                                colors=[COM_RGB], radii=0.012))
        if xcom is not None:
            rec.log("world/ground/xcom", rr.Points3D(ground_to_world(torso, to_torso, xcom, 0.006),
                                                     colors=[XCOM_RGB], radii=0.009))

    def memory(self, batch: Mapping[str, Any]) -> None:
        """Values inserted into ALMemory: the fall manager's, the posture's, the cycles'."""
        self.at(self.time_s)
        if K.WALK_ODOMETRY in batch and isinstance(batch[K.WALK_ODOMETRY], list) and len(batch[K.WALK_ODOMETRY]) >= 2:
            self.odometry = (float(batch[K.WALK_ODOMETRY][0]), float(batch[K.WALK_ODOMETRY][1]))
        if isinstance(batch.get(K.ROBOT_POSE), str):
            self.pose = batch[K.ROBOT_POSE]
        if not self.local_decisions:
            self._take_support(batch)
            if isinstance(batch.get(K.FM_STATE), str):
                self.state = batch[K.FM_STATE]
            if isinstance(batch.get(K.FM_SECTOR), str):
                self.sector = batch[K.FM_SECTOR]
            for n in DETECTORS:
                d = batch.get(K.fm_detector(n))
                if isinstance(d, dict):
                    self._margin(n, d.get("margin"))
        for service in CYCLE_SERVICES:
            p99 = batch.get(K.cycle_stats(service, "JitterP99Ms"))
            if isinstance(p99, (int, float)):
                self.rec.log(f"cycles/jitter_p99_ms/{service}", rr.Scalars(float(p99)))
            over = batch.get(K.cycle_stats(service, "Overruns"))
            if isinstance(over, int):
                self.rec.log(f"cycles/overruns/{service}", rr.Scalars(float(over)))

    def _take_support(self, batch: Mapping[str, Any]) -> None:
        """ALMotion's published polygons, CoM and ground frame (its fall check's own)."""
        if K.FM_GROUND_FRAME not in batch:
            return
        frame = batch.get(K.FM_GROUND_FRAME)
        try:
            to_torso = np.asarray(frame, float).reshape(4, 4) if frame else None
            first = np.asarray(batch.get(K.FM_FIRST_POLYGON) or [], float).reshape(-1, 2)
            virtual = np.asarray(batch.get(K.FM_VIRTUAL_POLYGON) or [], float).reshape(-1, 2)
            com = np.asarray(batch.get(K.FM_COM_PROJECTION) or [0.0, 0.0], float).reshape(2)
            xcom_v = batch.get(K.FM_XCOM)
            xcom = np.asarray(xcom_v, float).reshape(2) if xcom_v else None
        except (TypeError, ValueError):  # not what ALMotion publishes: nothing drawn from it
            return
        ok = to_torso is not None and len(first) >= 1 and len(virtual) >= 1
        self._published = (first, virtual, com, xcom, to_torso) if ok else None

    def event(self, time_s: float, name: str, value: Any) -> None:
        self.at(max(time_s, self.time_s))
        level = rr.TextLogLevel.WARN if "Fall" in name or "Lost" in name or "Failed" in name else rr.TextLogLevel.INFO
        self.rec.log("events", rr.TextLog(f"{name}: {value}", level=level))

    # -- helpers -----------------------------------------------------------------------------
    def _margin(self, detector: str, margin: Any) -> None:
        if isinstance(margin, (int, float)) and np.isfinite(margin):
            self.rec.log(f"fall_manager/{detector}", rr.Scalars(float(margin)))

    def _status(self, torso: np.ndarray) -> None:
        text = f"{self.pose or 'pose ?'} | fall manager: {self.state}"
        if self.state != "Monitoring" and self.sector:
            text += f" ({self.sector})"
        self.rec.log("world/status", rr.Points3D([[torso[0], torso[1], 0.62]], radii=0.001, labels=[text],
                                                 colors=[[255, 255, 255]], show_labels=True))
