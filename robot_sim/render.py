"""Offscreen pictures of the simulated NAO: PNG of a state, GIF of a run, optional overlays.

Uses MuJoCo's renderer; on a machine without a GPU it runs on OSMesa (``MUJOCO_GL=osmesa``,
set by the package unless the caller chose a backend). Overlays: the support polygon of the soles in
contact (green) and the ground projection of the true CoM (red).
"""
from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
from PIL import Image

from .description.geometry import convex_hull
from .sim import NaoSim


def sole_polygon(sim: NaoSim, min_force: float = 1.0) -> np.ndarray:
    """Ground-truth support polygon: hull of the sole-box corners of the feet touching the floor."""
    contacts = sim.floor_contacts()
    corners = []
    for foot, body in (("LSole", "LAnkleRoll"), ("RSole", "RAnkleRoll")):
        if contacts.get(body, 0.0) < min_force:
            continue
        g = sim.m.geom(foot).id
        pos, R, half = sim.d.geom_xpos[g], sim.d.geom_xmat[g].reshape(3, 3), sim.m.geom_size[g]
        for sx in (-1, 1):
            for sy in (-1, 1):
                corners.append((pos + R @ (half * [sx, sy, -1]))[:2])
    return convex_hull(np.array(corners)) if corners else np.zeros((0, 2))


class Renderer:
    """A reusable offscreen renderer with a camera that follows the robot."""

    def __init__(self, sim: NaoSim, width: int = 640, height: int = 480, azimuth: float = 135.0,
                 elevation: float = -20.0, distance: float = 1.3) -> None:
        self.sim = sim
        self.r = mujoco.Renderer(sim.m, height, width)
        self.cam = mujoco.MjvCamera()
        self.cam.azimuth, self.cam.elevation, self.cam.distance = azimuth, elevation, distance

    def _add(self, scene, type_, size, pos, rgba, mat=None) -> None:
        mat = np.eye(3) if mat is None else mat
        if scene.ngeom >= scene.maxgeom:
            return
        mujoco.mjv_initGeom(scene.geoms[scene.ngeom], type_, np.asarray(size, float), np.asarray(pos, float),
                            np.asarray(mat, float).flatten(), np.asarray(rgba, np.float32))
        scene.ngeom += 1

    def _line(self, scene, a, b, rgba, width=0.006) -> None:
        if scene.ngeom >= scene.maxgeom:
            return
        g = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3), np.eye(3).flatten(),
                            np.asarray(rgba, np.float32))
        mujoco.mjv_connector(g, mujoco.mjtGeom.mjGEOM_CAPSULE, width, np.asarray(a, float), np.asarray(b, float))
        scene.ngeom += 1

    def render(self, overlays: bool = True, polygon: np.ndarray | None = None) -> np.ndarray:
        d = self.sim.d
        self.cam.lookat[:] = [d.qpos[0], d.qpos[1], 0.2]
        self.r.update_scene(d, self.cam)
        if overlays:
            scene = self.r.scene
            poly = sole_polygon(self.sim) if polygon is None else polygon
            z = 0.003
            for i in range(len(poly)):
                a, b = poly[i], poly[(i + 1) % len(poly)]
                self._line(scene, [a[0], a[1], z], [b[0], b[1], z], [0.1, 0.9, 0.2, 1])
            com = self.sim.com()
            self._add(scene, mujoco.mjtGeom.mjGEOM_SPHERE, [0.012, 0, 0], [com[0], com[1], z], [0.9, 0.1, 0.1, 1])
            self._line(scene, com, [com[0], com[1], z], [0.9, 0.1, 0.1, 0.6], width=0.002)
        return self.r.render().copy()

    def close(self) -> None:
        self.r.close()


def save_png(image: np.ndarray, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(path)
    return path


def save_gif(frames: list[np.ndarray], path: str | Path, fps: float = 20.0) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    imgs = [Image.fromarray(f) for f in frames]
    imgs[0].save(path, save_all=True, append_images=imgs[1:], duration=int(1000 / fps), loop=0, optimize=True)
    return path


def filmstrip(frames: list[np.ndarray], columns: int | None = None) -> np.ndarray:
    """Frames side by side (one row unless ``columns`` wraps them)."""
    cols = columns or len(frames)
    rows = -(-len(frames) // cols)
    h, w, _ = frames[0].shape
    out = np.full((rows * h, cols * w, 3), 255, np.uint8)
    for i, f in enumerate(frames):
        r, c = divmod(i, cols)
        out[r * h:(r + 1) * h, c * w:(c + 1) * w] = f
    return out


def replay_frames(qposes: list, width: int = 360, height: int = 300, overlays: bool = True) -> list[np.ndarray]:
    """Pictures of recorded states (the ground truth's ``qpos`` vectors), one per state."""
    sim = NaoSim()
    rend = Renderer(sim, width=width, height=height)
    frames = []
    try:
        for q in qposes:
            sim.d.qpos[:] = q
            mujoco.mj_forward(sim.m, sim.d)
            frames.append(rend.render(overlays=overlays))
    finally:
        rend.close()
    return frames
