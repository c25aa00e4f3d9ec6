"""``zenoqi bench wholebody``: seeded arm and torso targets, the whole-body balancer on and off.

Through the four processes, sim clock. Each target is played twice from StandInit, awake:
once with ``wbEnable(True)``, ``wbFootState("Fixed", "Legs")`` and
``wbEnableBalanceConstraint(True, "Legs")``, once without, by the same NAOqi call:
``setPositions`` of an arm (a hand position drawn by putting the arm's joints anywhere in their
range and taking the hand's place: there is an arm pose for it, though the IK from where the arm
is may not find it, or self-collision protection refuse it) or of the torso (a height and a lean,
at x = y = 0 in FRAME_ROBOT, as NAOqi's torso example). Scored: a fall (the fall manager left
Monitoring, or the torso ended below 20 cm), the CoM's final margin inside the polygon of the
feet (the fall manager's own projection and polygon), and the time the effector took to reach
its target (1 cm, 0.05 rad), within 4 s.
"""
from __future__ import annotations

import sys

import numpy as np

from zenoqi.robot_sim.description.geometry import signed_distance
from zenoqi.robot_sim.description.postures import get
from zenoqi.robot_sim.description.table import joint_limits
from zenoqi.services.motion.cartesian import frames as F
from zenoqi.services.motion.cartesian.ik import EffectorModel
from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory import motion

from .harness import Rig

#: the arms' joints drawn for a hand target (the wrist turns the hand about its own point)
ARM_JOINTS = {"LArm": ("LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll"),
              "RArm": ("RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll")}
#: torso targets: height [m], roll and pitch [rad] drawn uniformly over these
TORSO_Z, TORSO_ROLL, TORSO_PITCH = (0.23, 0.30), (-0.12, 0.12), (-0.2, 0.3)
REACH_M, REACH_RAD, WAIT_MS = 0.01, 0.05, 4000.0


def targets(n: int = 50, seed: int = 0) -> list[tuple[str, list[float]]]:
    """``n`` (effector, Position6D in FRAME_ROBOT) targets: two arm targets for each torso one."""
    rng = np.random.default_rng(seed)
    limits = joint_limits()
    stand = get("StandInit").angles
    model = EffectorModel()
    out: list[tuple[str, list[float]]] = []
    for i in range(n):
        if i % 3 == 2:
            out.append(("Torso", [0.0, 0.0, float(rng.uniform(*TORSO_Z)), float(rng.uniform(*TORSO_ROLL)),
                                  float(rng.uniform(*TORSO_PITCH)), 0.0]))
            continue
        arm = "LArm" if i % 3 == 0 else "RArm"
        angles = dict(stand)
        angles.update({j: float(rng.uniform(limits[j][0], limits[j][1])) for j in ARM_JOINTS[arm]})
        model.set(angles)
        lf, rf = model.transform("LLeg"), model.transform("RLeg")
        robot_T_torso = F.robot_from_torso(lf, rf, lf[:3, 2] + rf[:3, 2])
        hand = (robot_T_torso @ model.transform(arm))[:3, 3]
        out.append((arm, [*map(float, hand), 0.0, 0.0, 0.0]))
    return out


def play(rig: Rig, effector: str, target: list[float], balancer: bool) -> dict:
    m = rig.motion
    m.wbEnable(False)
    rig.reset(True)
    if balancer:
        m.wbEnable(True)
        m.wbFootState("Fixed", "Legs")
        m.wbEnableBalanceConstraint(True, "Legs")
        rig.wait(300)
    t0 = rig.now_ms
    refused = None
    try:
        m.setPositions(effector, motion.FRAME_ROBOT, target, 0.3 if effector == "Torso" else 0.5,
                       motion.AXIS_MASK_ALL if effector == "Torso" else motion.AXIS_MASK_VEL)
    except Exception as exc:  # a refusal is a result
        refused = f"{type(exc).__name__}: {exc}"
    reached = None
    while rig.now_ms - t0 < WAIT_MS and refused is None:
        if reached is None and _there(m, effector, target):
            reached = rig.now_ms - t0
        if m.getFallManagerState()["state"] != "Monitoring":
            break
        rig.wait(50)
    fell = m.getFallManagerState()["state"] != "Monitoring" or rig.torso_z < 0.2
    margin = None
    if not fell:  # the fall manager's own CoM projection and feet polygon: one frame
        mem = rig.s.service("ALMemory")
        com, poly = mem.getData(K.FM_COM_PROJECTION), mem.getData(K.FM_FIRST_POLYGON)
        if len(poly) >= 3 and len(com) >= 2:
            margin = -signed_distance(np.asarray(poly, float), np.asarray(com[:2], float))
    m.wbEnable(False)
    return {"fell": fell, "margin": margin, "reached_ms": reached, "refused": refused}


def _there(m, effector: str, target: list[float]) -> bool:
    p = m.getPosition(effector, motion.FRAME_ROBOT, True)
    if effector == "Torso":  # the height and the orientation (the balancer places x and y)
        return abs(p[2] - target[2]) < REACH_M and max(abs(a - b) for a, b in zip(p[3:5], target[3:5])) < REACH_RAD
    return float(np.linalg.norm(np.subtract(p[:3], target[:3]))) < REACH_M


def bench_wholebody(n: int = 50, seed: int = 0) -> None:
    goals = targets(n, seed)
    print(f"wholebody: {len(goals)} targets (seed {seed}: {sum(e != 'Torso' for e, _ in goals)} hands, "
          f"{sum(e == 'Torso' for e, _ in goals)} torso poses), each with the balancer on and off, through the "
          "processes (sim clock)")
    rig = Rig()
    res: dict[str, list[dict]] = {"on": [], "off": []}
    try:
        for i, (eff, tgt) in enumerate(goals, 1):
            for mode in ("on", "off"):
                r = play(rig, eff, tgt, mode == "on")
                r["effector"] = eff
                res[mode].append(r)
            on, off = res["on"][-1], res["off"][-1]
            print(f"  [{i}/{len(goals)}] {eff} {[round(v, 3) for v in tgt]}: on {_line(on)}; off {_line(off)}",
                  file=sys.stderr, flush=True)
    finally:
        rig.close()
    print(f"{'':14s} {'targets':>8s} {'falls':>6s} {'refused':>8s} {'reached':>8s} {'reach p50':>10s} "
          f"{'margin p50':>11s} {'margin min':>11s}")
    for mode in ("on", "off"):
        for kind in ("hands", "torso", "all"):
            rows = [r for r in res[mode] if kind == "all" or (r["effector"] == "Torso") == (kind == "torso")]
            reach = [r["reached_ms"] for r in rows if r["reached_ms"] is not None]
            margins = [r["margin"] for r in rows if r["margin"] is not None]
            print(f"{'balancer ' + mode + ', ' + kind:14s} {len(rows):8d} {sum(r['fell'] for r in rows):6d} "
                  f"{sum(r['refused'] is not None for r in rows):8d} {len(reach):8d} "
                  f"{(f'{np.median(reach):7.0f} ms') if reach else '-':>10s} "
                  f"{(f'{100 * np.median(margins):8.1f} cm') if margins else '-':>11s} "
                  f"{(f'{100 * np.min(margins):8.1f} cm') if margins else '-':>11s}")


def _line(r: dict) -> str:
    if r["refused"]:
        return "refused"
    return ("FELL" if r["fell"] else f"margin {100 * (r['margin'] or 0):.1f} cm") + \
        (f", reached in {r['reached_ms']:.0f} ms" if r["reached_ms"] is not None else ", not reached")
