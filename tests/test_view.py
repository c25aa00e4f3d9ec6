"""``zenoqi view`` through real parts: the four services as processes, the view as a
subprocess, Rerun's web viewer in a real headless Chromium; the screenshot must show the robot,
and the viewer's own recording (``window._handle.save_recording()``) the robot's bodies, both
polygons and the CoM. The view of a DCM recording (MCAP) and the pure posing are tested too."""
from __future__ import annotations

import io
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from housekeeping import record_part

from zenoqi.services.bench.rig import free_ports, stack

pytest.importorskip("rerun")
pytest.importorskip("websocket")
from zenoqi.services.view.body import RobotBody, ground_to_world, rotation_rpy  # noqa: E402
from zenoqi.services.view.browser import HeadlessChromium, find_chromium, wait_for_entities  # noqa: E402
from zenoqi.services.view.process import ViewProcess, spawn  # noqa: E402

BODIES = ("Torso", "HeadPitch", "LKneePitch", "RKneePitch", "LAnkleRoll", "RAnkleRoll", "LElbowRoll", "RElbowRoll")
GROUND = ("first_polygon", "virtual_polygon", "com")
needs_browser = pytest.mark.skipif(find_chromium() is None, reason="no Chromium (make test installs it when root)")


#: the view and its browser are what a person looks at: favoured as a desktop favours the window
#: in front (on a busy machine the software-rendered viewer otherwise took minutes to load)
NICE = -10


def start_view(stack_path, *extra: str) -> tuple[ViewProcess, str]:
    web, grpc = free_ports(2)
    return spawn(stack_path, "--web-port", str(web), "--grpc-port", str(grpc), "--seconds", "420", *extra, nice=NICE)


def stop_view(p: ViewProcess) -> str:
    """Stop it as Ctrl-C would; it must exit cleanly and say what it drew."""
    p.send_signal(signal.SIGINT)
    try:
        status = p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()  # a view that does not stop is ended, and the test fails
        p.wait()
        raise AssertionError("zenoqi view did not stop in 30 s on SIGINT:\n" + "".join(p.lines)[-2000:]) from None
    assert status == 0, "".join(p.lines)
    time.sleep(0.2)  # the drain thread's last lines
    return "".join(p.lines)


def robot_pixels(png: bytes) -> int:
    """Light, nearly grey pixels (the white robot) in the 3D view (the left 60 % of the page),
    0 unless that view is the blueprint's dark one (a loading page is light all over)."""
    from PIL import Image
    img = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    h, w, _ = img.shape
    view = img[int(0.1 * h):int(0.9 * h), :int(0.6 * w)]
    if np.median(view) > 90:
        return 0
    light = (view.min(axis=2) > 150) & (view.max(axis=2) - view.min(axis=2) < 30)
    return int(light.sum())


def test_pose_from_a_frame_stands_the_robot_on_the_floor():
    from zenoqi.robot_sim.sim import NaoSim
    sim = NaoSim(seed=1)
    sim.set_posture("StandInit")
    body = RobotBody()
    values = sim.read_sensors()
    poses = body.pose(values)
    truth = body.pose({}, qpos=sim.d.qpos.tolist())
    # measured joints and the inertial unit alone put the bodies within a few mm of the truth (xy shifted)
    offset = truth["Torso"][0][:2] - poses["Torso"][0][:2]
    for name in BODIES:
        assert np.allclose(poses[name][0][:2] + offset, truth[name][0][:2], atol=0.01), name
        assert abs(poses[name][0][2] - truth[name][0][2]) < 0.01, name
    R = rotation_rpy(0.1, -0.2, 0.3)
    assert np.allclose(R @ R.T, np.eye(3)) and np.isclose(np.linalg.det(R), 1.0)
    with pytest.raises(ValueError, match="qpos has 3 values"):
        body.pose({}, qpos=[0.0, 0.0, 0.0])


def test_ground_frame_points_land_on_the_floor_under_the_feet():
    from zenoqi.robot_sim.sim import NaoSim
    from zenoqi.services.motion.fall_manager.config import FallManagerConfig
    from zenoqi.services.motion.fall_manager.pipeline import FallPipeline
    sim = NaoSim(seed=2)
    sim.set_posture("StandInit")
    sim.set_stiffness(1.0)
    pipe = FallPipeline(FallManagerConfig())
    values = sim.read_sensors()
    pipe.step(values, 0.0, "Stand")
    body = RobotBody()
    body.pose({}, qpos=sim.d.qpos.tolist())
    s = pipe.support
    poly = ground_to_world(body.torso_transform(), s.to_torso, s.first_polygon)
    feet = [sim.d.xpos[sim.m.body(b).id][:2] for b in ("LAnkleRoll", "RAnkleRoll")]
    lo, hi = poly[:, :2].min(axis=0), poly[:, :2].max(axis=0)
    for f in feet:  # both ankles stand inside the polygon's box, on the floor
        assert np.all(f > lo) and np.all(f < hi), (f, lo, hi)
    assert np.allclose(poly[:, 2], 0.002)


def test_live_the_view_draws_the_polygons_almotion_publishes():
    """Live, the scene has no pipeline of its own: it lays ALMotion's published polygons on the
    floor with the ground frame ALMotion publishes beside them (a recomputed polygon, without
    ALMotion's walking and landing inputs, could disagree with the margins it shows)."""
    import threading

    import rerun as rr

    from zenoqi.robot_sim.sim import NaoSim
    from zenoqi.services.motion.fall_manager.config import FallManagerConfig
    from zenoqi.services.motion.fall_manager.guard import FallGuard
    from zenoqi.services.view.scene import Scene
    from zenoqi.shared_memory import keys as K
    sim = NaoSim(seed=2)
    sim.set_posture("StandInit")
    sim.set_stiffness(1.0)
    guard = FallGuard(FallManagerConfig(), threading.Lock(), lambda _c: None, lambda *_a: None)
    assert guard.judge_start("Stand", 0.0, 0.0, 0.0) == "Monitoring"
    values = sim.read_sensors()
    guard.on_frame(values, 10.0, {"pose": "Stand", "raw": "Stand"}, False, None)
    keys = guard.keys(0)
    assert len(keys[K.FM_GROUND_FRAME]) == 4 and len(keys[K.FM_FIRST_POLYGON]) >= 4
    scene = Scene(rr.RecordingStream("zenoqi-test"), None)  # no pipeline: it must not need one
    scene.memory(keys)
    scene.frame(0.01, values, sim.d.qpos.tolist())
    first, virtual, com, _xcom, to_torso = scene._published
    assert np.allclose(first, keys[K.FM_FIRST_POLYGON]) and np.allclose(virtual, keys[K.FM_VIRTUAL_POLYGON])
    assert np.allclose(to_torso, guard.pipeline.support.to_torso) and np.allclose(com, keys[K.FM_COM_PROJECTION])
    scene.memory({**keys, K.FM_GROUND_FRAME: "not a matrix"})  # a bad key draws nothing new, and breaks nothing
    scene.frame(0.02, values, sim.d.qpos.tolist())


@needs_browser
def test_live_view_in_a_browser_shows_the_robot_polygons_and_com(tmp_path):
    shot = tmp_path / "view.png"
    with stack(["ALMemory", "DCM", "ALRobotPose", "ALMotion"], "sim", {"DCM": {"publish_truth": True}}) as st:
        st.session.service("ALMotion").wakeUp()
        view, url = start_view(st.dir / "stack.yaml", "--rate", "10")
        try:
            with HeadlessChromium(nice=NICE) as browser:
                t0 = time.monotonic()
                browser.open(url)
                want = (
                    [f"/world/robot/{b}" for b in BODIES] + [f"/world/ground/{g}" for g in GROUND] + ["/world/status"]
                )
                found = wait_for_entities(
                    browser, want, timeout_s=300.0
                )  # a busy machine: 150 s once fell 3 entities short
                record_part("browser: headless Chromium loaded the live view", time.monotonic() - t0)
                assert "Transform3D" in found["/world/robot/Torso"]
                assert "Ellipsoids3D" in found["/world/robot/Torso/spheres"]
                assert "Boxes3D" in found["/world/robot/LAnkleRoll/boxes"]
                assert "LineStrips3D" in found["/world/ground/virtual_polygon"]
                assert "Points3D" in found["/world/ground/com"]
                time.sleep(3.0)  # a few frames drawn after the data came
                png = browser.screenshot(shot)
                assert robot_pixels(png) > 1500, f"no robot in the 3D view ({robot_pixels(png)} light pixels): {shot}"
        finally:
            out = stop_view(view)
            print(out)  # shown when the test fails
    assert "frames drawn" in out


@needs_browser
def test_view_of_a_dcm_recording(tmp_path):
    rec = tmp_path / "run.mcap"
    with stack(["ALMemory", "DCM", "ALRobotPose", "ALMotion"], "sim", {"DCM": {"record": str(rec)}}) as st:
        st.session.service("ALMotion").wakeUp()
        dcm = st.session.service("DCM")
        t = dcm.getTime()
        dcm.injectFault("push", {"direction": 0.0, "impulse": 3.0})
        while dcm.getTime() < t + 2500:
            time.sleep(0.05)
    saved = tmp_path / "view.rrd"
    view, url = start_view(st.dir / "stack.yaml", "--log", str(rec), "--every", "2", "--save", str(saved))
    try:
        with HeadlessChromium(nice=NICE) as browser:
            browser.open(url)
            wait_for_entities(browser, ["/world/robot/Torso", "/world/ground/virtual_polygon", "/events"])
    finally:
        stop_view(view)
    # the replayed fall manager decided the fall, from the recorded frames alone
    log = subprocess.run([sys.executable, "-m", "rerun_cli", "rrd", "print", "-vvv", str(saved)],
                         capture_output=True, text=True, timeout=60).stdout
    assert "robotHasFallen (replayed)" in log and "stiffness -> 0" in log


def test_spawning_the_view_imports_neither_rerun_nor_mujoco():
    """The demo spawns the view and then renders with OSMesa: importing MuJoCo first (through
    the view's modules) had it pick another GL backend, and the demo's pictures failed."""
    code = ("import sys, zenoqi.services.view.process; "
            "bad = [m for m in ('mujoco', 'rerun') if m in sys.modules]; sys.exit(bool(bad) and str(bad))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stdout + out.stderr
