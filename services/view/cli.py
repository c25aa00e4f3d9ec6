"""``zenoqi view``: the robot live in a browser, or a DCM recording frame by frame.

    zenoqi view                          the stack of configs/stack.yaml, live
    zenoqi view --connect tcp/ROBOT:7447 a robot elsewhere
    zenoqi view --log out/run.mcap       a recording (configs/dcm.yaml ``record:``)

It prints the page's address (``--open`` opens a browser) and serves until Ctrl-C (or
``--seconds``).
"""
from __future__ import annotations

import argparse
import signal
import sys
import threading
import time
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    v = sub.add_parser("view", help="the robot, its polygons and its fall manager, live in a browser (Rerun)")
    v.add_argument("--log", help="show this MCAP recording of the DCM instead of a live stack")
    v.add_argument("--web-port", type=int, default=9090, help="the page's port (default 9090)")
    v.add_argument("--grpc-port", type=int, default=9876, help="Rerun's data port (default 9876)")
    v.add_argument("--rate", type=float, default=30.0, help="live frames drawn per second (default 30)")
    v.add_argument("--every", type=int, default=1, help="from a log: draw every N-th frame (default 1)")
    v.add_argument("--until", type=float, default=None, help="from a log: stop at this DCM time [s]")
    v.add_argument("--save", help="also write everything shown to this .rrd file (Rerun's own format)")
    v.add_argument("--seconds", type=float, default=None, help="serve this long, then exit")
    v.add_argument("--open", action="store_true", help="open the page in the default browser")
    v.set_defaults(func=cmd_view)


def _stack_parts(args: argparse.Namespace):
    """The stack, and ALMotion's and ALRobotPose's configs (for a log: their pipeline and classifier)."""
    from zenoqi.services.motion.config import MotionConfig
    from zenoqi.services.robotpose.config import RobotPoseConfig
    from zenoqi.services.runtime.config import StackConfig, load_model, resolve_file
    path = resolve_file(args.stack, "stack.yaml")
    stack = load_model(path, StackConfig)
    print(f"zenoqi view: config {path.resolve()}", flush=True)

    def service(name: str, model):
        entry = stack.services.get(name)
        return load_model(path.parent / entry.config, model) if entry and entry.config else model()
    return stack, path.parent, service("ALMotion", MotionConfig), service("ALRobotPose", RobotPoseConfig)


def cmd_view(args: argparse.Namespace) -> int:
    import importlib.util
    if importlib.util.find_spec("rerun") is None:  # an optional dependency: the view's extra
        print("error: zenoqi view needs Rerun's SDK, which zenoqi installs as its 'view' extra: "
              "pip install 'zenoqi[view]'", file=sys.stderr)
        return 2
    from zenoqi.services.motion.fall_manager.pipeline import FallPipeline

    from .scene import Scene
    from .server import serve
    from .sources import LiveSource, play_log

    if args.rate <= 0 or args.every < 1:
        print("error: --rate must be > 0 and --every >= 1", file=sys.stderr)
        return 2
    if args.log and not Path(args.log).is_file():
        print(f"error: no recording at {args.log}", file=sys.stderr)
        return 2
    stack, config_dir, motion, robotpose = _stack_parts(args)
    view = serve(args.web_port, args.grpc_port, args.save, open_browser=args.open)
    # live, the polygons and decisions are ALMotion's own; a log has only frames: its pipeline is ours
    scene = Scene(view.recording, FallPipeline(motion.fall_manager) if args.log else None,
                  local_decisions=bool(args.log))
    done = threading.Event()
    signal.signal(signal.SIGINT, lambda *_: done.set())
    signal.signal(signal.SIGTERM, lambda *_: done.set())
    source = None
    session = None
    try:
        if args.log:
            from zenoqi.services.robotpose.estimator import PoseEstimator
            n = play_log(args.log, scene, PoseEstimator(robotpose, config_dir).pose_of, args.until, args.every)
            print(f"zenoqi view: {n} frames of {args.log} logged", flush=True)
            print(f"zenoqi view: open {view.url}", flush=True)
        else:
            from zenoqi.services.cli import session_for
            session = session_for(args)
            source = LiveSource(session, scene, args.rate)
            print(f"zenoqi view: open {view.url}", flush=True)
        start = time.monotonic()
        while not done.wait(1.0):
            if args.seconds is not None and time.monotonic() - start >= args.seconds:
                break
        if source is not None:
            print(f"zenoqi view: {source.frames_logged} of {source.frames_seen} frames drawn", flush=True)
    finally:
        if source is not None:
            source.close()
        if session is not None:
            session.close()
        view.recording.flush()
        view.recording.disconnect()
    return 0
