"""``make run``: the stack on the embedded simulated NAO, driven the way a NAOqi user would.

ALMemory and the DCM (MuJoCo backend, sim clock) come up as separate processes; a client
wakes the robot (stiffness, then StandInit through DCM timed commands), reads its sensors
through ALMemory, pushes it, prints what happens and saves a filmstrip to ``out/``.
"""
from __future__ import annotations

import shutil
import sys
import threading
import time
from pathlib import Path

import numpy as np
import yaml

from robot_sim.postures import get as posture
from shared_memory import keys as K
from shared_memory.client import Session

from .runtime.config import StackConfig, config_dir, load_model
from .runtime.launcher import Supervisor

OUT = Path("out")


def prepare_configs(dest: Path) -> Path:
    """Copy configs/ and turn on the simulator's ground truth (for the pictures only)."""
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(config_dir(), dest)
    dcm = yaml.safe_load((dest / "dcm.yaml").read_text())
    dcm["publish_truth"] = True
    (dest / "dcm.yaml").write_text(yaml.safe_dump(dcm))
    return dest / "stack.yaml"


def wait_sim(dcm, until_ms: int) -> None:
    while dcm.getTime() < until_ms:
        time.sleep(0.02)


def main() -> int:
    stack_path = prepare_configs(OUT / "demo-configs")
    stack = load_model(stack_path, StackConfig)
    print("zenoqi demo: starting ALMemory and DCM (MuJoCo NAO V6, sim clock) ...", flush=True)
    sup = Supervisor(stack_path, log_dir=OUT / "logs", restart=False)
    try:
        sup.start(wait_timeout=60)
    except Exception as exc:
        print(f"could not start the stack: {exc} (logs in {OUT / 'logs'})", file=sys.stderr)
        sup.stop()
        return 1
    s = Session(stack.client_zenoh().open(), timeout=10)
    snapshots: list[tuple[float, list[float]]] = []
    lock = threading.Lock()

    def on_truth(_key, gt):
        with lock:
            if not snapshots or gt["time"] - snapshots[-1][0] >= 0.1:
                snapshots.append((gt["time"], gt["qpos"]))

    truth = s.subscribe(f"{stack.namespace}/sim/truth", on_truth)
    try:
        print("services alive:", ", ".join(s.services()))
        mem, dcm = s.service("ALMemory"), s.service("DCM")
        events = []
        for ev in ("DCM/BackendError", "ALMotion/RobotIsFalling", "robotHasFallen"):
            mem.subscriber(ev).signal.connect(lambda v, ev=ev: events.append((ev, v)))

        # wake up: stiffness on, then StandInit in 1.5 s (one alias, time-separate form)
        joints = [j for j in K.MOTOR_JOINTS if j not in ("LHand", "RHand")]
        dcm.createAlias(["body/hardness", [K.joint_hardness_actuator(j) for j in joints]])
        dcm.createAlias(["body/position", [K.joint_position_actuator(j) for j in joints]])
        t = dcm.getTime()
        dcm.setAlias(["body/hardness", "ClearAll", "time-separate", 0, [t + 10], [[1.0] for _ in joints]])
        target = posture("StandInit").angles
        dcm.setAlias(["body/position", "ClearAll", "time-separate", 0, [t + 1500], [[target[j]] for j in joints]])
        print(f"wakeUp: stiffness 1, StandInit over 1.5 s (DCM time {t} ms)")
        wait_sim(dcm, t + 2500)
        weight = mem.getData(K.fsr_total("LFoot")) + mem.getData(K.fsr_total("RFoot"))
        pitch = mem.getData(K.inertial("AngleY"))
        print(f"standing: FSR total {weight:.2f} kg, torso AngleY {np.degrees(pitch):.1f} deg, "
              f"DCM cycles {mem.getData('DCM/CycleStats/Count')}, "
              f"exec p50 {mem.getData('DCM/CycleStats/ExecP50Ms'):.2f} ms")

        t = dcm.getTime()
        dcm.injectFault("push", {"direction": 0.0, "impulse": 3.0})
        print(f"push: 3 N*s forward at DCM time {t} ms")
        wait_sim(dcm, t + 2000)
        pitch = mem.getData(K.inertial("AngleY"))
        weight = mem.getData(K.fsr_total("LFoot")) + mem.getData(K.fsr_total("RFoot"))
        print(f"after the push: torso AngleY {np.degrees(pitch):.1f} deg, FSR total {weight:.2f} kg")
        print("fall manager: not in this build yet (ALMotion, issue #6): the robot falls unprotected")
        for name, value in events:
            print(f"event {name}: {value}")
    finally:
        truth.undeclare()
        s.close()
        sup.stop()
    _pictures(snapshots)
    return 0


def _pictures(snapshots: list[tuple[float, list[float]]]) -> None:
    if not snapshots:
        print("no ground truth received: no picture")
        return
    import mujoco

    from robot_sim.render import Renderer, filmstrip, save_png
    from robot_sim.sim import NaoSim
    sim = NaoSim()
    rend = Renderer(sim, width=360, height=300)
    picks = np.linspace(0, len(snapshots) - 1, 6).round().astype(int)
    frames = []
    for i in picks:
        sim.d.qpos[:] = snapshots[i][1]
        mujoco.mj_forward(sim.m, sim.d)
        frames.append(rend.render(overlays=False))
    rend.close()
    path = save_png(filmstrip(frames), OUT / "demo_filmstrip.png")
    print(f"picture: {path} (wake up, stand, push, fall; {snapshots[-1][0]:.1f} s of sim time)")


if __name__ == "__main__":
    sys.exit(main())
