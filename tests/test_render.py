"""Offscreen pictures through OSMesa, and the CLI that makes them."""
import subprocess
import sys

import numpy as np
from PIL import Image

from zenoqi.robot_sim.render import Renderer, convex_hull, sole_polygon
from zenoqi.robot_sim.sim import NaoSim


def test_convex_hull():
    pts = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]])
    assert len(convex_hull(pts)) == 4


def test_render_with_overlays(tmp_path):
    s = NaoSim()
    s.set_posture("StandInit", settle=0.5)
    assert len(sole_polygon(s)) >= 4
    r = Renderer(s, width=160, height=120)
    img = r.render()
    plain = r.render(overlays=False)
    r.close()
    assert img.shape == (120, 160, 3) and img.std() > 10
    assert (img != plain).any()  # the overlay drew something


def test_cli_render(tmp_path):
    out = tmp_path / "held.png"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "zenoqi.services.cli",
            "sim",
            "render",
            "held",
            "--param",
            "duration=0.3",
            "--out",
            str(out),
            "--width",
            "120",
            "--height",
            "90",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    assert Image.open(out).size == (120, 90)
    r = subprocess.run([sys.executable, "-m", "zenoqi.services.cli", "sim", "render", "dance", "--out", str(out)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "unknown scenario 'dance'" in r.stderr
