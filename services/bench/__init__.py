"""``zenoqi bench``: benchmarks that print their figures (never timed tests).

    zenoqi bench memory     remote getData latency, insertData throughput, getListData(100)
    zenoqi bench scheduler  start jitter of the wall-clock scheduler at 10 ms and 20 ms
    zenoqi bench sim        simulator steps per second and real-time factor
    zenoqi bench dcm        DCM cycle jitter and overruns, wall clock, MuJoCo backend
    zenoqi bench fall       fall-manager cycle cost; virtual polygon vs prior art vs tilt on 24 pushes
    zenoqi bench pose       ALRobotPose confusion matrix over perturbed postures, cost per cycle
    zenoqi bench latency    wall clock: fall condition in a DCM frame -> leg stiffness cut at the DCM
    zenoqi bench set        client ``set`` -> the DCM's write to the backend, by RPC and by topic
    zenoqi bench walk       the walk through the processes: speeds, odometry, robustness, get-ups
    zenoqi bench all        all of the above
    zenoqi bench falls      the evaluation suite (minutes; not in all)
    zenoqi bench timing     every service's cycle idle and loaded (not in all)
    zenoqi bench soak       ten minutes under three clients, normal then real-time (not in all)
    zenoqi bench getup      goToPosture("Stand") after 40 seeded falls (not in all)
    zenoqi bench flood      the cycles and ALMotion's frames under a telemetry flood (not in all)
    zenoqi bench protect    the protective movement alone, in one process: the head into the floor
    zenoqi bench wholebody  50 seeded arm and torso targets, the whole-body balancer on and off
    zenoqi bench chaos      SIGKILL each service in turn mid-motion, 40 kills (not in all)
    zenoqi bench lola       the DCM against `zenoqi sim lola`: cycle resampled vs locked to frames
    zenoqi bench view       the cycles without and with `zenoqi view` and a browser watching

One module per benchmark; ``rig`` is what they share (a temporary stack of real processes as
a context manager, loading clients, printing), ``figures`` draws the pictures.
"""
from __future__ import annotations

import argparse
import os
import platform
import sys
from pathlib import Path


def run(args: argparse.Namespace) -> int:
    # imported here: the CLI registers this command on every call, and a benchmark loads only
    # when one runs
    from .dcm import bench_dcm, bench_set
    from .fall import bench_fall
    from .latency import bench_latency
    from .memory import bench_memory
    from .pose import bench_pose
    from .scheduler import bench_scheduler
    from .sim import bench_sim
    from .soak import bench_soak
    from .walk import bench_walk
    print(f"machine: {platform.node()} {platform.machine()} {platform.processor() or ''}, "
          f"Python {platform.python_version()}, {os.cpu_count()} cores")
    from ..runtime.config import config_dir
    print(f"config: the stacks are copied from {config_dir().resolve()}")
    what = args.what
    if what in ("memory", "all"):
        bench_memory()
    if what in ("scheduler", "all"):
        bench_scheduler(args.seconds)
    if what in ("sim", "all"):
        bench_sim()
    if what in ("dcm", "all"):
        bench_dcm(args.dcm_seconds)
    if what in ("fall", "all"):
        bench_fall()
    if what in ("pose", "all"):
        bench_pose()
    if what in ("latency", "all"):
        bench_latency(args.falls if what == "latency" else 10, args.flood if what == "latency" else 0)
    if what in ("set", "all"):
        bench_set()
    if what in ("walk", "all"):  # with bench getup's seeded falls after it (--runs; 0 in "all")
        bench_walk(args.runs if what == "walk" else 0, args.seed, args.figures)
    if what == "falls":  # the evaluation suite (minutes): not part of "all"
        from .falls import bench_falls
        bench_falls(args.figures if args.backend == "mujoco" else str(Path(args.figures) / args.backend), args.backend)
    if what == "timing":
        from .timing import bench_timing
        bench_timing(args.seconds_per_phase, out_dir=args.figures)
    if what == "soak":  # ten minutes: not part of "all"
        bench_soak(args.minutes, idle_minutes=args.idle_minutes, out_dir=args.figures,
                   schedules=("normal", "realtime") if args.sched == "both" else (args.sched,))
    if what == "flood":
        from .flood import bench_flood
        bench_flood(args.seconds_per_phase, args.flood or 2)
    if what == "protect":  # the fall reflex alone, in one process (bench falls: through the processes)
        from .protect import bench_protect
        bench_protect(args.seed)
    if what == "wholebody":  # minutes: not part of "all"
        from .wholebody import bench_wholebody
        bench_wholebody(args.targets, args.seed)
    if what == "getup":  # minutes: not part of "all"
        from .getup import bench_getup
        bench_getup(args.runs, args.seed)
    if what == "lola":
        from .lola import bench_lola
        bench_lola()
    if what == "view":  # the view's cost to the cycles (the 'view' extra): not part of "all"
        from .view import bench_view
        bench_view(args.seconds_per_phase, args.rate, args.browser == "on")
    if what == "chaos":  # minutes: not part of "all"
        from .chaos import bench_chaos
        bench_chaos(args.kills, args.seed, tuple(args.victims.split(",")), args.watchdog == "on")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks that print figures")
    p.add_argument(
        "what",
        choices=[
            "memory",
            "scheduler",
            "sim",
            "dcm",
            "fall",
            "pose",
            "latency",
            "set",
            "walk",
            "falls",
            "timing",
            "soak",
            "chaos",
            "lola",
            "view",
            "getup",
            "flood",
            "protect",
            "wholebody",
            "all",
        ],
    )
    p.add_argument("--dcm-seconds", type=float, default=60.0, help="length of the DCM wall-clock run")
    p.add_argument("--seconds", type=float, default=10.0, help="scheduler run length per period")
    p.add_argument("--minutes", type=float, default=10.0, help="bench soak: length of the loaded phase")
    p.add_argument("--idle-minutes", type=float, default=1.0, help="bench soak: length of the idle phase before it")
    p.add_argument(
        "--sched",
        choices=["both", "normal", "realtime"],
        default="both",
        help="bench soak: every cycle at normal priority, the configs' real-time scheduling, or both in turn",
    )
    p.add_argument("--seconds-per-phase", type=float, default=60.0,
                   help="bench timing: idle and loaded phases; bench view: without and with the view")
    p.add_argument("--backend", choices=["mujoco", "lola"], default="mujoco",
                   help="bench falls: the DCM's backend (lola: through `zenoqi sim lola`, wall clock)")
    p.add_argument("--kills", type=int, default=40, help="bench chaos: how many kills")
    p.add_argument(
        "--seed",
        type=int,
        default=0,
        help="bench chaos: the seed of the kill moments; bench getup and protect: of the pushes; bench wholebody: "
             "of the targets",
    )
    p.add_argument("--runs", type=int, default=40, help="bench getup and walk: how many seeded pushes to get up from")
    p.add_argument("--targets", type=int, default=50, help="bench wholebody: how many seeded arm and torso targets")
    p.add_argument("--victims", default="ALMotion,ALRobotPose,ALMemory,DCM", help="bench chaos: who is killed, in turn")
    p.add_argument("--watchdog", choices=["on", "off"], default="on", help="bench chaos: the DCM's watchdog")
    p.add_argument("--flood", type=int, default=0,
                   help="bench latency: as many falls again while this many clients flood ALMemory with telemetry")
    p.add_argument("--falls", type=int, default=10, help="bench latency: how many pushed falls (a p99 wants 200)")
    p.add_argument("--rate", type=float, default=30.0, help="bench view: frames the view draws per second")
    p.add_argument(
        "--browser", choices=["on", "off"], default="on", help="bench view: a headless Chromium shows the page"
    )
    p.add_argument("--figures", default="out", help="where falls and timing draw their pictures "
                   "(docs/img: the ones docs/BENCHMARKS.md shows)")
    p.set_defaults(func=run)


def main() -> int:
    p = argparse.ArgumentParser(prog="python -m zenoqi.services.bench")
    sub = p.add_subparsers(dest="cmd", required=True)
    register(sub)
    return run(p.parse_args(["bench", *sys.argv[1:]]))

