"""``make run``: the stack on the embedded simulated NAO, driven the way a NAOqi user would.

ALMemory, the DCM (MuJoCo backend, sim clock), ALRobotPose and ALMotion come up as four
processes; a client wakes the robot with ALMotion.wakeUp, reads its posture, support polygon
and CoM, walks it 30 cm with moveTo, pushes it; the fall manager detects the fall, cuts the legs and takes the
protective posture; the events are printed and a filmstrip is saved to ``out/``.

``--view`` (``make run VIEW=1``) starts ``zenoqi view`` beside it: the page shows the run live,
and keeps it to scrub through after the stack stops, until Ctrl-C. ``--screenshot PATH`` records
the run (the DCM's MCAP log), opens it with ``zenoqi view --log`` up to 0.45 s after the push in a
headless Chromium and saves the page: the README's picture.
"""
from __future__ import annotations

import argparse
import shutil
import sys
import threading
import time
from pathlib import Path

import numpy as np
import yaml

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.client import Session
from zenoqi.shared_memory.zconf import Keys

from .runtime.config import StackConfig, config_dir, load_model
from .runtime.launcher import Supervisor

OUT = Path("out")


def prepare_configs(dest: Path, record: Path | None = None) -> Path:
    """Copy configs/ and turn on the simulator's ground truth (for the pictures only) and,
    given a path, the DCM's recording."""
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(config_dir(), dest)
    dcm = yaml.safe_load((dest / "dcm.yaml").read_text())
    dcm["publish_truth"] = True
    if record is not None:
        dcm["record"] = str(record.resolve())
    (dest / "dcm.yaml").write_text(yaml.safe_dump(dcm))
    return dest / "stack.yaml"


def wait_sim(dcm, until_ms: int) -> None:
    while dcm.getTime() < until_ms:
        time.sleep(0.02)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="zenoqi.services.demo", description=__doc__.splitlines()[0])
    ap.add_argument("--view", action="store_true", help="show the run live in the browser (zenoqi view)")
    ap.add_argument("--screenshot", help="with a headless Chromium, save the view just after the push here")
    args = ap.parse_args(argv)
    record = OUT / "demo.mcap" if args.screenshot else None
    stack_path = prepare_configs(OUT / "demo-configs", record)
    stack = load_model(stack_path, StackConfig)
    print("zenoqi demo: starting ALMemory, DCM (MuJoCo NAO V6, sim clock), ALRobotPose, ALMotion ...", flush=True)
    sup = Supervisor(stack_path, log_dir=OUT / "logs", restart=False)
    try:
        sup.start(wait_timeout=60)
    except Exception as exc:
        print(f"could not start the stack: {exc} (logs in {OUT / 'logs'})", file=sys.stderr)
        sup.stop()
        return 1
    view = None
    if args.view:
        from .view.process import spawn  # (the view's own process needs the 'view' extra)
        view, url = spawn(stack_path)
        print(f"the live view: open {url}", flush=True)
    push_s = None
    s = Session(stack.client_zenoh().open(), timeout=10)
    snapshots: list[tuple[float, list[float]]] = []
    marks: list[int] = []  # snapshot indices where the walk and the push begin
    lock = threading.Lock()

    def on_truth(_key, gt):
        with lock:
            if not snapshots or gt["time"] - snapshots[-1][0] >= 0.1:
                snapshots.append((gt["time"], gt["qpos"]))

    truth = s.subscribe(Keys(stack.namespace).truth(), on_truth)
    try:
        print("services alive:", ", ".join(s.services()))
        mem, dcm = s.service("ALMemory"), s.service("DCM")
        motion, pose = s.service("ALMotion"), s.service("ALRobotPose")
        events = []
        for ev in (K.EV_ROBOT_IS_WAKE_UP, K.EV_ROBOT_POSE_CHANGED, K.EV_POSTURE_FAMILY_CHANGED, K.EV_ROBOT_IS_FALLING,
                   K.EV_ROBOT_HAS_FALLEN, K.EV_BACKEND_ERROR):
            mem.subscriber(ev).signal.connect(lambda v, ev=ev: events.append((dcm.getTime(), ev, v)))
        wait_sim(dcm, 500)
        print(f"ALRobotPose: {pose.getActualPoseAndTime()[0]} ({pose.getPostureFamily()})")
        t = dcm.getTime()
        motion.wakeUp()
        print(f"ALMotion.wakeUp(): stiffness on, Crouch -> StandInit ({dcm.getTime() - t} ms of DCM time)")
        wait_sim(dcm, dcm.getTime() + 800)
        weight = mem.getData(K.fsr_total("LFoot")) + mem.getData(K.fsr_total("RFoot"))
        com = motion.getCOM("Body", 2, True)
        poly = np.array(motion.getSupportPolygon(2, True))
        print(f"standing: pose {pose.getPosture()}, FSR total {weight:.2f} kg, CoM {com[2]:.3f} m above the "
              f"ground, support polygon {np.ptp(poly[:, 0]) * 100:.0f} x {np.ptp(poly[:, 1]) * 100:.0f} cm, "
              f"fall manager {motion.getFallManagerState()['state']}")
        with lock:
            marks.append(len(snapshots))
        t = dcm.getTime()
        ok = s.call("ALMotion", "moveTo", 0.3, 0.0, 0.0, _timeout=120)
        x, y, th = motion.getRobotPosition(True)
        print(
            f"ALMotion.moveTo(0.3, 0, 0): {'arrived' if ok else 'stopped'} in {(dcm.getTime() - t) / 1000:.1f} "
            f"s of DCM "
            f"time, odometry ({x:.2f} m, {y:.2f} m, {th:.2f} rad); fall manager still "
            f"{motion.getFallManagerState()['state']} (the virtual polygon keeps the swinging foot)"
        )
        wait_sim(dcm, dcm.getTime() + 600)
        with lock:
            marks.append(len(snapshots))
        t = dcm.getTime()
        dcm.injectFault("push", {"direction": 0.0, "impulse": 3.0})
        print(f"push: 3 N*s forward on the torso at DCM time {t} ms")
        push_s = t / 1000.0
        wait_sim(dcm, t + 2500)
        st = motion.getFallManagerState()
        legs = motion.getStiffnesses("LLeg")[1:] + motion.getStiffnesses("RLeg")[1:]
        print(f"fall manager: {st['state']}, fall sector {st['fall']['sector'] if st['fall'] else None}, "
              f"leg stiffness now max {max(legs):.1f}")
        print("events:")
        for when, name, value in events:
            print(f"  {when:6d} ms  {name}: {value}")
        for n in ("ALMotion", "ALRobotPose", "DCM"):
            print(
                f"{n} cycles: {mem.getData(K.cycle_stats(n, 'Count'))}, overruns "
                f"{mem.getData(K.cycle_stats(n, 'Overruns'))}, exec p50 "
                f"{mem.getData(K.cycle_stats(n, 'ExecP50Ms')):.2f} ms"
            )
    finally:
        truth.undeclare()
        s.close()
        sup.stop()
    try:
        _pictures(snapshots, marks)
        if args.screenshot and push_s is not None and record is not None:
            screenshot(stack_path, record, push_s + 0.45, Path(args.screenshot))
        if view is not None:
            print(f"the view keeps the run at {url}: scrub the timeline at the bottom; Ctrl-C to stop", flush=True)
            try:
                view.wait()
            except KeyboardInterrupt:
                pass
    finally:  # never leave the view behind, holding its ports
        if view is not None and view.poll() is None:
            view.terminate()
            view.wait(timeout=30)
    return 0


def screenshot(stack_path: Path, record: Path, until_s: float, dest: Path) -> None:
    """The view of the recorded run up to ``until_s``, as a headless Chromium shows it."""
    from .view.browser import HeadlessChromium, wait_for_entities
    from .view.process import spawn
    view, url = spawn(stack_path, "--log", str(record), "--until", f"{until_s:.3f}")
    try:
        with HeadlessChromium(1600, 900) as browser:
            browser.open(url)
            wait_for_entities(browser, ["/world/robot/Torso", "/world/ground/virtual_polygon", "/events"])
            time.sleep(5.0)  # the viewer draws what it holds
            browser.screenshot(dest)
        print(f"picture: {dest} (the view of the run {until_s:.2f} s into it, just after the push)")
    finally:
        view.terminate()
        view.wait(timeout=30)


def _pictures(snapshots: list[tuple[float, list[float]]], marks: list[int]) -> None:
    if not snapshots:
        print("no ground truth received: no picture")
        return
    from zenoqi.robot_sim.render import filmstrip, replay_frames, save_png  # first: it picks the GL backend
    if len(marks) == 2:  # three frames of the walk, then five of the push and the fall
        picks = np.concatenate([np.linspace(marks[0], marks[1] - 1, 3), np.linspace(marks[1], len(snapshots) - 1, 5)])
        picks = picks.round().astype(int)
    else:
        picks = np.linspace(len(snapshots) // 3, len(snapshots) - 1, 6).round().astype(int)
    frames = replay_frames([snapshots[i][1] for i in picks])
    path = save_png(filmstrip(frames, columns=4), OUT / "demo_filmstrip.png")
    print(
        f"picture: {path} (walking, push, protected fall; green: soles in contact, red: CoM; "
        f"{snapshots[-1][0]:.1f} s of sim time)"
    )


if __name__ == "__main__":
    sys.exit(main())
