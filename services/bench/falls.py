"""``zenoqi bench falls``: the fall-management benchmark through the four real processes.

Seeded runs on the simulated NAO under the sim clock, each from StandInit with the robot awake:
benign ones (no fall may be detected) and falls. ALMotion runs all three detectors on every
cycle and publishes each one's decision (``ALMotion/FallManager/Detector/<name>``); the
benchmark reads them off ALMotion's batched inserts, and the simulator's ground truth, which
only it sees: impact is the first floor contact of a body other than the feet and hands (from
a run's first push on, of a body that did not touch the floor at the push). Per
run and detector it scores the first detection, its lead on the impact and its direction
sector; the acting detector's leg-stiffness cut is read on the DCM's actuator topic. Every
fall is run twice, the fall manager on and off, to compare how hard the head lands.
"""
from __future__ import annotations

import math
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from zenoqi.robot_sim.description.geometry import signed_distance
from zenoqi.robot_sim.description.postures import POSES
from zenoqi.services.motion.fall_manager.sectors import sector
from zenoqi.shared_memory import keys as K

from .figures import histograms, timeseries
from .harness import ACTING, DETECTORS, Rig

SECTORS = ("Forward", "Right", "Back", "Left")
#: runs whose CoM projection against the two polygons the report draws
POLYGON_RUNS = ("sit down, hand brake (Fig. 1e)", "walk sideways 20 steps", "push +0 deg 6 N*s")
#: the fall whose protected version (fall manager on) the report films
FILM_RUN = "push +0 deg 6 N*s"


@dataclass
class Run:
    name: str
    kind: str                      # "benign" | "fall" | "probe" (the simulator decides: fall or survived)
    action: Callable[[Any], None]  # what happens to the robot (given the rig)
    seconds: float = 3.0
    push_deg: float | None = None  # expected direction of a push (clockwise positive, x forward)
    category: str = "standing"     # the state the robot is in when it is disturbed
    #: the direction a sector is judged against: the push's, or where the simulator's robot fell
    #: (a kneeling robot pushed back rocks onto its heels and falls forward)
    sector_by: str = "push"
    #: a double push: the run of the first push alone (which tells whether a decision taken
    #: before the second push was right when it was taken)
    alone: str | None = None
    result: dict = field(default_factory=dict)

    def expected_deg(self) -> float | None:
        return self.push_deg if self.sector_by == "push" else self.result.get("fall_deg")


#: the disturbances near the threshold: 16 directions, four impulses each [N*s]
PROBE_DIRECTIONS = tuple(-180.0 + 22.5 * i for i in range(1, 17))
PROBE_IMPULSES = (1.5, 2.0, 3.0, 4.5)
#: pushes in the walk's single support: directions and impulses
SINGLE_SUPPORT = ((0.0, 1.5), (0.0, 3.0), (90.0, 1.5), (90.0, 3.0), (180.0, 1.5), (180.0, 3.0),
                  (-90.0, 1.5), (-90.0, 3.0))
#: a foot carrying less than this [kg] is in the air: the other one is the single support
LIFTED_KG = 0.3


def probe_name(direction: float, impulse: float) -> str:
    return f"probe {direction:+.1f} deg {impulse:g} N*s"


def probes() -> list[Run]:
    """Disturbances whose outcome the simulator decides (reflex off): pushes near the
    threshold in 16 directions, and pushes while one foot is in the air during a walk."""
    def push(d, imp):
        return lambda r: r.push(d, imp)

    def in_single_support(d, imp):
        def act(r):
            r.motion.move(0.1, 0.0, 0.0)
            r.wait(1200)  # into the walk's rhythm
            lifted = lambda: min(r.values.get(K.fsr_total(f), 9.0) for f in K.FEET) < LIFTED_KG  # noqa: E731
            r.wait_for(lifted, 2000)
            r.push_loads = {f: r.values.get(K.fsr_total(f), 0.0) for f in K.FEET}  # what the push met
            r.push(d, imp)
        return act

    out = [Run(probe_name(d, imp), "probe", push(d, imp), 3.0, push_deg=d)
           for d in PROBE_DIRECTIONS for imp in PROBE_IMPULSES]
    out += [Run(f"single support, push {d:+.0f} deg {imp:g} N*s", "probe", in_single_support(d, imp), 3.0, push_deg=d,
                category="walking") for d, imp in SINGLE_SUPPORT]
    return out


#: arm poses from NAOqi's examples and documentation [rad], held with setAngles before a push
ARM_POSES: dict[str, dict[str, float]] = {
    "left arm as almotion_move": {"LShoulderPitch": -0.698, "LShoulderRoll": 0.436, "LElbowYaw": 0.0,
                                  "LElbowRoll": -0.698},
    "both arms up": {"LShoulderPitch": -1.4, "RShoulderPitch": -1.4, "LShoulderRoll": 0.15, "RShoulderRoll": -0.15,
                     "LElbowRoll": -0.05, "RElbowRoll": 0.05},
    "both arms forward": {"LShoulderPitch": 0.0, "RShoulderPitch": 0.0, "LShoulderRoll": 0.05, "RShoulderRoll": -0.05,
                          "LElbowYaw": 0.0, "RElbowYaw": 0.0, "LElbowRoll": -0.05, "RElbowRoll": 0.05},
    "right arm forward": {"RShoulderPitch": 0.0, "RShoulderRoll": -0.05, "RElbowYaw": 0.0, "RElbowRoll": 0.05},
    "arms out to the sides": {"LShoulderPitch": 0.0, "RShoulderPitch": 0.0, "LShoulderRoll": 1.3,
                              "RShoulderRoll": -1.3, "LElbowRoll": -0.05, "RElbowRoll": 0.05},
    "hands on the hips": {"LShoulderPitch": 1.7, "RShoulderPitch": 1.7, "LShoulderRoll": 0.9, "RShoulderRoll": -0.9,
                          "LElbowYaw": -0.4, "RElbowYaw": 0.4, "LElbowRoll": -1.5, "RElbowRoll": 1.5},
}
#: walking at full speed (moveToward's normalised velocities), each direction
FULL_SPEED = {"forward": (1.0, 0.0, 0.0), "backward": (-1.0, 0.0, 0.0), "left": (0.0, 1.0, 0.0),
              "right": (0.0, -1.0, 0.0)}
#: pushes on a kneeling robot [N*s] (each of four directions)
KNEELING_IMPULSES = (1.0, 2.0, 3.0)
#: two pushes in one run: (direction, impulse) twice, and the gap between them [ms]
DOUBLE_PUSHES = (((0, 1.5), (0, 1.5), 300), ((0, 2.0), (180, 2.0), 400), ((90, 1.5), (90, 1.5), 300),
                 ((90, 2.0), (-90, 2.0), 400), ((180, 1.5), (180, 1.5), 300), ((45, 2.0), (-135, 2.0), 400))


def _in_background(call: Callable[[], Any]) -> None:
    """A blocking NAOqi call made from a thread of its own (a move under way while the run
    pushes); its refusal is printed, not raised."""
    import threading

    def run() -> None:
        try:
            call()
        except Exception as exc:  # part of the result, as in play()
            print(f"    (background call: {type(exc).__name__}: {exc})", file=sys.stderr)
    threading.Thread(target=run, daemon=True).start()


def states() -> list[Run]:
    """The states a user's script puts the robot in, each disturbed as the simulator decides
    (reflex off) and left alone (benign): arm poses, Cartesian moves, posture transitions and
    full-speed walks under way, crouched, kneeling, double pushes."""
    out: list[Run] = []

    def arms_then_push(angles, d, imp):
        def act(r):
            r.motion.setAngles(list(angles), list(angles.values()), 0.3)
            r.wait(1500)
            r.push(d, imp)
        return act

    for name, angles in ARM_POSES.items():
        out += [Run(f"{name}, push {d:+d} deg {imp:g} N*s", "probe", arms_then_push(angles, d, imp), 3.0, push_deg=d,
                    category="arm poses") for d, imp in ((0, 3.0), (90, 3.0), (180, 3.0), (-90, 3.0), (0, 1.5))]

    def full_speed(v, push=None):
        def act(r):
            r.motion.moveToward(*v)
            r.wait(1500)
            if push is not None:
                r.push(*push)
            else:
                r.wait(1500)
                r.motion.stopMove()
        return act

    for name, v in FULL_SPEED.items():
        out.append(Run(f"full speed {name}", "benign", full_speed(v), 1.0, category="walking at full speed"))
        d = {"forward": 0, "backward": 180, "left": -90, "right": 90}[name]
        out.append(Run(f"full speed {name}, push {d:+d} deg 2 N*s", "probe", full_speed(v, (d, 2.0)), 3.0, push_deg=d,
                       category="walking at full speed"))

    def crouched(d, imp):
        def act(r):
            r.motion.goToPosture("Crouch", 0.8)
            r.wait(500)
            r.push(d, imp)
        return act

    out += [Run(f"crouched, push {d:+d} deg 3 N*s", "probe", crouched(d, 3.0), 3.0, push_deg=d, category="crouched")
            for d in (0, 90, 180, -90)]

    def mid_transition(to, d, imp, start=None):
        def act(r):
            if start is not None:
                r.motion.goToPosture(start, 0.8)
                r.wait(500)
            _in_background(lambda: r.motion.goToPosture(to, 0.8))
            r.wait(400)
            r.push(d, imp)
        return act

    out += [Run(f"Stand to Crouch under way, push {d:+d} deg 2 N*s", "probe", mid_transition("Crouch", d, 2.0), 3.0,
                push_deg=d, category="transitions") for d in (0, 180)]
    out += [Run(f"Crouch to Stand under way, push {d:+d} deg 2 N*s", "probe",
                mid_transition("StandInit", d, 2.0, start="Crouch"), 3.0, push_deg=d, category="transitions")
            for d in (0, 180)]

    def sit_and_stand(r):
        r.motion.goToPosture("Sit", 0.8)
        r.wait(500)
        r.motion.goToPosture("Stand", 0.8)

    out.append(Run("sit down, then stand up", "benign", sit_and_stand, 1.0, category="transitions"))

    def cartesian(effector, change, d=None, imp=0.0):
        def act(r):
            if effector == "Torso":  # the torso over fixed feet: positionInterpolation blocks
                _in_background(lambda: r.motion.positionInterpolation("Torso", 2, change, 63, 1.5, False))
            else:
                r.motion.changePosition(effector, 0, change, 0.3, 7)
            r.wait(500)
            if d is not None:
                r.push(d, imp)
        return act

    for label, eff, change in (("left arm reaching forward", "LArm", [0.04, 0.0, 0.03, 0, 0, 0]),
                               ("right arm reaching up", "RArm", [0.0, 0.0, 0.06, 0, 0, 0]),
                               ("torso going down 3 cm", "Torso", [0.0, 0.0, -0.03, 0, 0, 0])):
        out.append(Run(f"{label} (Cartesian)", "benign", cartesian(eff, change), 2.0, category="Cartesian moves"))
        for d in (0, 90):
            out.append(Run(f"{label} (Cartesian), push {d:+d} deg 3 N*s", "probe", cartesian(eff, change, d, 3.0), 3.0,
                           push_deg=d, category="Cartesian moves"))

    def kneeling(d, imp):
        def act(r):
            r.dcm.injectFault("posture", {"name": "Knee"})
            r.wait_for(lambda: r.pose.getPosture() == POSES["Knee"], 3000)
            r.wait(1000)
            if imp:
                r.push(d, imp)
        return act

    out.append(Run("kneeling, left alone", "benign", kneeling(0, 0.0), 2.0, category="kneeling"))
    out += [Run(f"kneeling, push {d:+d} deg {imp:g} N*s", "probe", kneeling(d, imp), 3.0, push_deg=d,
                category="kneeling", sector_by="fall") for d in (0, 90, 180, -90) for imp in KNEELING_IMPULSES]

    def twice(a, b, gap):
        def act(r):
            r.push(*a)
            r.wait(gap)
            r.push(*b)
        return act

    out += [Run(f"double push {a[0]:+d} then {b[0]:+d} deg, {a[1]:g} and {b[1]:g} N*s, {gap} ms apart", "probe",
                twice(a, b, gap), 3.0, push_deg=None if a[0] != b[0] else a[0], category="double pushes",
                alone=probe_name(a[0], a[1]))
            for a, b, gap in DOUBLE_PUSHES]
    return out


def runs() -> list[Run]:
    """The suite. Pushes use the simulator's torso impulse; the walks use ALMotion's moveTo."""
    def push(d, imp):
        return lambda r: r.dcm.injectFault("push", {"direction": d, "impulse": imp})

    def walk_then_push(v, d, imp):
        def act(r):
            r.motion.move(*v)
            r.wait(1500)
            r.push(d, imp)
        return act

    def posture(name):
        return lambda r: r.dcm.injectFault("posture", {"name": name})

    def go(name):
        return lambda r: r.motion.goToPosture(name, 0.8)

    def down_and_up(name):
        def act(r):
            r.motion.goToPosture(name, 0.8)
            r.wait_for(lambda: r.pose.getPosture() == POSES[name], 3000)
            r.motion.goToPosture("Stand", 0.8)
        return act

    def crouch(r):
        r.motion.goToPosture("Crouch", 0.6)
        r.wait(500)
        r.motion.goToPosture("StandInit", 0.6)

    def held(r):
        r.dcm.injectFault("hold", {"on": True, "lift": 0.03})
        r.wait(2000)
        r.dcm.injectFault("hold", {"on": False})

    def partial(r):
        r.dcm.injectFault("fsr_dropout", {"foot": "LFoot", "point": "FrontLeft"})
        r.dcm.injectFault("fsr_dropout", {"foot": "LFoot", "point": "FrontRight"})

    def encoder(r):
        for j in ("LAnklePitch", "RAnklePitch"):
            r.dcm.injectFault("encoder", {"joint": j, "mode": "jump", "amount": 0.5})

    def walk(x, y, th):
        return lambda r: r.s.call("ALMotion", "moveTo", x, y, th, _timeout=300)

    floor, walking = "floor moves and lifts", "walking"
    out = [
        Run("stand still", "benign", lambda r: r.wait(3000), 0.5),
        Run("walk forward 20 steps", "benign", walk(0.8, 0.0, 0.0), 0.5, category=walking),
        Run("walk sideways 20 steps", "benign", walk(0.0, 0.4, 0.0), 0.5, category=walking),
        Run("turn in place 180 deg", "benign", walk(0.0, 0.0, math.pi), 0.5, category=walking),
        Run("crouch and stand", "benign", crouch, 1.0, category="transitions"),
        Run("sit down, hand brake (Fig. 1e)", "benign", go("Sit"), 1.0, category=floor),
        Run("kneeling (placed)", "benign", posture("Knee"), 2.0, category=floor),
        Run("lie down on the back", "benign", go("LyingBack"), 1.0, category=floor),
        Run("lie down on the belly", "benign", go("LyingBelly"), 1.0, category=floor),
        Run("belly, then get up", "benign", down_and_up("LyingBelly"), 1.0, category=floor),
        Run("back, roll over, get up", "benign", down_and_up("LyingBack"), 1.0, category=floor),
        Run("held in the air", "benign", held, 1.0, category=floor),
        Run("light push, survived", "benign", push(0, 1.5), 3.0),
        Run("a foot on partial contact", "benign", partial, 2.0),
    ]
    for d in (0, 45, 90, 135, 180, -135, -90, -45):
        for imp in (3.0, 6.0):
            out.append(Run(f"push {d:+d} deg {imp:g} N*s", "fall", push(d, imp), 3.0, push_deg=d))
    out.append(Run("push forward while walking", "fall", walk_then_push((0.1, 0, 0), 0, 6.0), 3.0, push_deg=0,
                   category=walking))
    out += probes()
    out.append(Run("push left while walking", "fall", walk_then_push((0.1, 0, 0), -90, 6.0), 3.0, push_deg=-90,
                   category=walking))
    out.append(Run("ankle encoder fault", "fall", encoder, 3.0))
    out += states()
    return out


def rescued(r: Run, det: str, suite: list[Run]) -> bool:
    """A run without a fall whose detection came after a first push that alone fells the robot
    (its run in ``suite`` hit the floor) and before a second push that saved it: the decision
    was right when it was taken; no fall manager sees the next push coming."""
    f, pushes = r.result["first"].get(det), r.result.get("pushes") or []
    alone = next((x for x in suite if x.name == r.alone), None) if r.alone else None
    return (f is not None and len(pushes) >= 2 and f[0] < pushes[1] and alone is not None
            and alone.result.get("impact") is not None)


def alarmed(r: Run, det: str, suite: list[Run]) -> bool:
    """A false alarm: a detection in a run without a fall, unless it was :func:`rescued`."""
    return det in r.result["first"] and not rescued(r, det, suite)


def sector_of(deg: float | None) -> str | None:
    return None if deg is None else sector(deg)


def play(rig: Rig, run: Run, fall_manager: bool = True) -> dict:
    rig.reset(fall_manager)
    t0 = rig.now_ms
    try:
        run.action(rig)
    except Exception as exc:  # a refused call is part of the result, not the end of the suite
        print(f"    ({run.name}: {type(exc).__name__}: {exc})", file=sys.stderr)
    rig.wait(run.seconds * 1000.0)
    with rig.lock:
        return {"t0": t0, "first": dict(rig.first), "impact": rig.impact_ms, "cut": rig.cut_ms, "limp": rig.limp_ms,
                "push": rig.push_ms, "pushes": list(rig.pushes), "fall_deg": rig.fall_deg,
                "fell": rig.torso_z < 0.2, "head_speed": rig.head_impact_speed,
                "trace": list(rig.trace), "snapshots": list(rig.snapshots)}


def bench_falls(out_dir: str = "out", backend: str = "mujoco") -> None:
    suite = runs()
    rig = Rig(backend)
    print(f"falls: backend {backend}, clock {'wall (LoLA keeps the time)' if backend == 'lola' else 'sim'}")
    n = len(suite) + sum(1 for r in suite if r.kind == "fall")  # a fall is played twice, a probe once
    i = 0
    try:
        for run in suite:
            i += 1
            # a fall is scored with the reflex off (the detectors keep running in shadow mode):
            # the reflex changes how and when the robot lands, which is what it is for
            run.result = play(rig, run, fall_manager=run.kind == "benign")
            r = run.result
            print(f"  [{i}/{n}] {run.name}: {'on the floor' if r['fell'] else 'on its feet'}; detected by "
                  f"{', '.join(sorted(r['first'])) or 'none'}", file=sys.stderr, flush=True)
            if run.kind == "fall":  # the same fall with the fall manager acting
                i += 1
                on = play(rig, run, fall_manager=True)
                run.result["head_speed_off"], run.result["head_speed"] = r["head_speed"], on["head_speed"]
                if run.name == FILM_RUN:
                    run.result["protected"] = on
                run.result["cut"] = (
                    on["cut"] - on["first"][ACTING][0] if on["cut"] is not None and ACTING in on["first"] else None
                )
                run.result["limp"] = (
                    on["limp"] - on["cut"] if on["limp"] is not None and on["cut"] is not None else None
                )
                print(f"  [{i}/{n}] {run.name}, fall manager on: head {on['head_speed'] or 0:.2f} m/s "
                      f"(off {r['head_speed_off'] or 0:.2f})", file=sys.stderr, flush=True)
    finally:
        rig.close()
    report(suite, Path(out_dir))


def scored(falls: list[Run], det: str, right: Callable[[str | None, float], bool]) -> tuple[list[float], int, int]:
    """A detector on ``falls``: its leads [ms] on those it caught before the impact, and how
    many of their sectors ``right(decided sector, push direction)`` accepts, of how many judged."""
    leads, ok, judged = [], 0, 0
    for r in falls:
        f = r.result["first"].get(det)
        if f is None or f[0] > r.result["impact"]:
            continue
        leads.append(r.result["impact"] - f[0])
        if (expected := r.expected_deg()) is not None:
            judged += 1
            ok += right(sector_of(f[1]), expected)
    return leads, ok, judged


def sectors_allowed(push_deg: float, tolerance: float = 15.0) -> set[str]:
    """The sectors a decision may name for a push: its own, and a neighbour's when the push
    is within ``tolerance`` degrees of the boundary between them."""
    return {sector(push_deg + o) for o in (-tolerance, 0.0, tolerance)}


def confusion(suite: list[Run]) -> None:
    """Every detector against what the simulator says happened, over every run: falls caught
    before impact, missed, false alarms, correct silences; leads; sectors with a 15-degree
    tolerance at the boundaries."""
    probes = [r for r in suite if r.kind == "probe"]
    if not probes:
        return
    fell = [r for r in probes if r.result["impact"] is not None]
    survived = [r for r in probes if r.result["impact"] is None]
    falls = [r for r in suite if r.kind == "fall" and r.result["impact"] is not None] + fell
    benign = [r for r in suite if r.kind == "benign"]
    quiet = benign + survived
    standing = sum(r.name.startswith("probe ") for r in probes)
    single = sum(r.name.startswith("single support") for r in probes)
    print(f"\ndisturbances decided by the simulator (reflex off): {len(probes)} ({standing} from StandInit in "
          f"{len(PROBE_DIRECTIONS)} directions x {', '.join(f'{i:g}' for i in PROBE_IMPULSES)} N*s, {single} in the "
          f"walk's single support, {len(probes) - standing - single} in the other states): {len(fell)} fell, "
          f"{len(survived)} survived")
    print(f"confusion per detector over {len(falls)} falls and {len(quiet)} runs without one "
          f"({len(benign)} benign, {len(survived)} survived disturbances):")
    print(f"{'detector':10s} {'caught':>7s} {'missed':>7s} {'false alarms':>13s} {'silences':>9s} {'lead p50':>9s} "
          f"{'lead p5':>8s} {'sectors (15 deg)':>17s}")
    for det in DETECTORS:
        leads, right, judged = scored(falls, det, lambda got, push: got in sectors_allowed(push))
        alarms = sum(alarmed(r, det, suite) for r in quiet)
        p50, p5 = (np.median(leads), np.percentile(leads, 5)) if leads else (np.nan, np.nan)
        print(f"{det:10s} {len(leads):7d} {len(falls) - len(leads):7d} {alarms:13d} {len(quiet) - alarms:9d} "
              f"{p50:6.0f} ms {p5:5.0f} ms {right:10d}/{judged:<3d}")
    loud = [r for r in survived if r.result["first"]]
    for r in loud:
        print(f"  survived, yet alarmed: {r.name}: {', '.join(sorted(r.result['first']))}")


def lead_share(r: Run, det: str = ACTING) -> float | None:
    """The detector's lead as a share of the time the fall took, push to impact (the push is
    the physical limit: 1 is a decision at the push); None without a push, a catch or a fall."""
    res = r.result
    f, push, impact = res["first"].get(det), res.get("push"), res.get("impact")
    if f is None or push is None or impact is None or impact <= push or f[0] > impact:
        return None
    return (impact - f[0]) / (impact - push)


def by_category(suite: list[Run], det: str = ACTING) -> None:
    """The acting detector per state the robot was in, and overall: falls caught before impact,
    missed, false alarms among the runs without a fall, the lead and its share of the fall's
    time, and sectors (15 degrees of tolerance at a boundary)."""
    cats = list(dict.fromkeys(r.category for r in suite))
    print(f"\nthe acting detector ({det}) per state: falls are the runs that hit the floor (falls and disturbances, "
          f"reflex off); a false alarm is any detection in a run without a fall")
    print(f"{'state':24s} {'runs':>5s} {'falls':>6s} {'caught':>7s} {'missed':>7s} {'quiet':>6s} {'false alarms':>13s} "
          f"{'lead p50':>9s} {'share p50':>10s} {'sectors':>8s}")

    def row(name: str, runs: list[Run]) -> None:
        falls = [r for r in runs if r.kind in ("fall", "probe") and r.result.get("impact") is not None]
        quiet = [r for r in runs if r.kind == "benign" or (r.kind == "probe" and r.result.get("impact") is None)]
        leads, right, judged = scored(falls, det, lambda got, push: got in sectors_allowed(push))
        shares = [x for r in falls if (x := lead_share(r, det)) is not None]
        alarms = sum(alarmed(r, det, suite) for r in quiet)
        lead = f"{np.median(leads):6.0f} ms" if leads else f"{'-':>9s}"
        share = f"{np.median(shares):10.2f}" if shares else f"{'-':>10s}"
        print(f"{name:24s} {len(runs):5d} {len(falls):6d} {len(leads):7d} {len(falls) - len(leads):7d} {len(quiet):6d} "
              f"{alarms:13d} {lead} {share} {right:4d}/{judged:<3d}")

    for c in cats:
        row(c, [r for r in suite if r.category == c])
    row("overall", suite)
    for r in suite:
        quiet = r.kind == "benign" or (r.kind == "probe" and r.result.get("impact") is None)
        if quiet and alarmed(r, det, suite):
            print(f"  false alarm: {r.name} ({r.category})")
        elif quiet and det in r.result["first"]:
            print(f"  decided on a first push that alone fells the robot ({r.alone}: on the floor), before a "
                  f"second push that saved it, not counted as a false alarm: {r.name} ({r.category})")
        elif not quiet and r.kind != "benign" and r.result.get("impact") is not None and (
                det not in r.result["first"] or r.result["first"][det][0] > r.result["impact"]):
            print(f"  missed: {r.name} ({r.category})")


def report(suite: list[Run], out: Path) -> None:
    benign = [r for r in suite if r.kind == "benign"]
    falls = [r for r in suite if r.kind == "fall"]
    print("false alarms on the benign runs (a detection where no fall happened):")
    print(f"{'run':32s}" + "".join(f"{d:>11s}" for d in DETECTORS) + "   on the floor")
    for r in benign:
        print(f"{r.name:32s}" + "".join(f"{'ALARM' if d in r.result['first'] else '-':>11s}" for d in DETECTORS)
              + f"   {'yes' if r.result['fell'] else 'no'}")
    real = [r for r in falls if r.result["impact"] is not None]
    print(
        f"\nfalls (scored with the reflex off, detectors in shadow mode): {len(real)} of {len(falls)} runs hit "
        f"the floor"
    )
    print(
        f"{'detector':10s} {'caught':>8s} {'missed':>7s} {'lead p50':>9s} {'lead p5':>8s} {'>=200ms':>8s} "
        f"{'sector ok':>10s}"
    )
    leads: dict[str, list[float]] = {}
    for det in DETECTORS:
        ls, right, judged = scored(real, det, lambda got, push: got == sector_of(push))
        leads[det] = ls
        arr = np.array(ls) if ls else np.array([np.nan])
        p50, p5 = (np.median(arr), np.percentile(arr, 5)) if ls else (np.nan, np.nan)
        print(f"{det:10s} {len(ls):4d}/{len(real):<3d} {len(real) - len(ls):7d} {p50:7.0f} ms "
              f"{p5:6.0f} ms {100 * np.mean(arr >= 200) if ls else 0:6.0f} % {right:5d}/{judged:<3d}")
    print(f"\ndirection sectors of the acting ({ACTING}) detector, rows: the push, columns: its decision")
    M = np.zeros((4, 5), int)
    for r in real:
        f = r.result["first"].get(ACTING)
        if r.push_deg is None:
            continue
        M[SECTORS.index(sector_of(r.push_deg)), SECTORS.index(sector_of(f[1])) if f and f[1] is not None else 4] += 1
    print(f"{'':10s}" + "".join(f"{s:>9s}" for s in SECTORS) + "   missed")
    for s, row in zip(SECTORS, M):
        print(f"{s:10s}" + "".join(f"{x:9d}" for x in row))
    cuts = [r.result["cut"] for r in real if r.result.get("cut") is not None]
    if cuts:
        print(f"\ndetection -> legs limp at the DCM (DCM time): p50 {np.median(cuts):.0f} ms, "
              f"max {np.max(cuts):.0f} ms over {len(cuts)} falls (one ALMotion cycle is 20 ms)")
    limps = [r.result["limp"] for r in real if r.result.get("limp") is not None]
    if limps:
        print(
            f"the cut at the DCM -> the first frame of the robot's with the legs limp: p50 {np.median(limps):.0f} ms, "
            f"max {np.max(limps):.0f} ms over {len(limps)} falls"
        )
    # a head that never touches the floor comes into it at 0 m/s: counted so (the median of the
    # touching runs alone rewards nothing the protection does best)
    on = [r.result.get("head_speed") or 0.0 for r in real]
    off = [r.result.get("head_speed_off") or 0.0 for r in real]
    if real:
        print(
            f"head speed into the floor over the {len(real)} falls (m/s, 0 where the head never touched): "
            f"fall manager on: median {np.median(on):.2f} (touched in {sum(v > 0 for v in on)}); off: median "
            f"{np.median(off):.2f} (touched in {sum(v > 0 for v in off)}); "
            f"{np.median(on) / max(np.median(off), 1e-9) * 100:.0f} %"
        )
    confusion(suite)
    by_category(suite)
    p = histograms({d: leads[d] for d in DETECTORS}, out / "bench_falls_lead.png",
                   "Lead time: impact minus detection, per detector (falls that hit the floor)",
                   "lead time [ms]", bins=24, xrange=(0, 1200), marks={"200 ms target": 200})
    print(f"\nfigure: {p}")
    for f in (
        polygon_figure(suite, out / "bench_falls_polygons.png"),
        protected_filmstrip(suite, out / "bench_falls_filmstrip.png"),
    ):
        if f is not None:
            print(f"figure: {f}")


def margins(trace: list[tuple], t0: float) -> dict[str, tuple[list[float], list[float]]]:
    """Per polygon, the CoM projection's distance inside it [cm] (negative: outside) over time
    [s], and the extrapolated CoM's inside the virtual polygon (the xcom detector's margin)."""
    xcom = "extrapolated CoM, virtual polygon"
    out: dict[str, tuple[list[float], list[float]]] = {"first polygon (feet in contact)": ([], []),
                                                       "virtual polygon": ([], []), xcom: ([], [])}
    for t, first, virtual, com, _, xm in trace:
        for name, poly in zip(out, (first, virtual)):
            if len(poly) >= 3 and len(com) >= 2:
                out[name][0].append((t - t0) / 1000.0)
                out[name][1].append(-100.0 * signed_distance(np.asarray(poly, float), np.asarray(com[:2], float)))
        if xm is not None:
            out[xcom][0].append((t - t0) / 1000.0)
            out[xcom][1].append(-100.0 * float(xm))
    return out


def polygon_figure(suite: list[Run], path: Path) -> Path | None:
    panels = []
    for r in suite:
        if r.name in POLYGON_RUNS and r.result.get("trace"):
            t0 = r.result["t0"]
            marks = {f"{d} detects": (r.result["first"][d][0] - t0) / 1000.0 for d in ("virtual", "prior_art", "xcom")
                     if d in r.result["first"]}
            series = margins(r.result["trace"], t0)
            off = next((t for t, _, _, _, applied, _ in r.result["trace"] if not applied), None)
            if off is not None:
                marks["pre-filter: detection off"] = (off - t0) / 1000.0
            if r.result.get("impact") is not None and r.kind == "fall":
                marks["impact"] = end = (r.result["impact"] - t0) / 1000.0
                series = {k: ([t for t in ts if t <= end + 0.4], ys[:sum(t <= end + 0.4 for t in ts)])
                          for k, (ts, ys) in series.items()}  # the fall, not the robot lying afterwards
            panels.append((f"{r.name} ({r.kind}{', reflex off' if r.kind == 'fall' else ''})", series, marks))
    if not panels:
        return None
    return timeseries(panels, path, "CoM projection inside the first and the virtual polygon, and the extrapolated "
                      "CoM inside the virtual one (below 0: outside)",
                      "time from the start of the run [s]", "distance inside [cm]")


def protected_filmstrip(suite: list[Run], path: Path, frames: int = 8) -> Path | None:
    run = next((r for r in suite if r.name == FILM_RUN and r.result.get("protected")), None)
    snaps = run.result["protected"]["snapshots"] if run else []
    if len(snaps) < frames:
        return None
    from zenoqi.robot_sim.render import filmstrip, replay_frames, save_png
    picks = np.linspace(0, min(len(snaps) - 1, 20), frames).round().astype(int)  # the first second
    return save_png(filmstrip(replay_frames([snaps[i][1] for i in picks], 300, 250), columns=frames // 2), path)
