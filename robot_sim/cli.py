"""``zenoqi sim``: render a scenario of the simulated NAO to a PNG (last state), a filmstrip or a GIF."""
from __future__ import annotations

import argparse
import sys

import yaml


def cmd_render(args: argparse.Namespace) -> int:
    from . import scenarios
    params = {}
    for item in args.param or []:
        k, sep, v = item.partition("=")
        if not sep:
            print(f"error: --param takes NAME=VALUE, got {item!r}", file=sys.stderr)
            return 2
        params[k] = yaml.safe_load(v)
    try:
        sc = scenarios.build(args.scenario, params)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    from .render import Renderer, filmstrip, save_gif, save_png
    from .sim import NaoSim
    sim = NaoSim(seed=args.seed)
    rend = Renderer(sim, width=args.width, height=args.height)
    frames = []
    every = max(1, round(1.0 / (args.fps * 0.01)))
    count = [0]

    def grab(s: NaoSim) -> None:
        count[0] += 1
        if args.out.endswith((".gif", "strip.png")) and count[0] % every == 0:
            frames.append(rend.render(overlays=not args.no_overlay))
        if count[0] % 100 == 0:
            print(f"\r{args.scenario}: t = {s.time:5.2f} / {sc.duration:.2f} s", end="", file=sys.stderr, flush=True)

    scenarios.run(sc, seed=args.seed, on_step=grab, sim=sim)
    print(file=sys.stderr)
    if args.out.endswith(".gif"):
        save_gif(frames, args.out, fps=args.fps)
    elif args.out.endswith("strip.png"):
        step = max(1, len(frames) // 6)
        save_png(filmstrip(frames[::step][:6]), args.out)
    else:
        save_png(rend.render(overlays=not args.no_overlay), args.out)
    rend.close()
    print(args.out)
    return 0


def cmd_lola(args: argparse.Namespace) -> int:
    from .lola_server import main
    try:
        return main(args)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


def cmd_list(args: argparse.Namespace) -> int:
    from . import scenarios
    print("\n".join(scenarios.names()))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("sim", help="the simulated NAO: scenarios and pictures")
    ssub = p.add_subparsers(dest="sim_command", required=True)
    r = ssub.add_parser("render", help="run a scenario and save a picture (.png), a filmstrip (*strip.png) or a .gif")
    r.add_argument("scenario", help="e.g. stand, push, held, lying_back, posture:Sit ('zenoqi sim list')")
    r.add_argument("--out", required=True)
    r.add_argument("--param", action="append", help="scenario parameter NAME=VALUE, e.g. direction=90")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--fps", type=float, default=10.0)
    r.add_argument("--width", type=int, default=480)
    r.add_argument("--height", type=int, default=360)
    r.add_argument("--no-overlay", action="store_true")
    r.set_defaults(func=cmd_render)
    ls = ssub.add_parser("list", help="scenario names")
    ls.set_defaults(func=cmd_list)
    lo = ssub.add_parser("lola", help="the simulated NAO as a LoLA robot on a Unix socket (12 ms frames, real time)")
    lo.add_argument("--socket", default="/tmp/robocup", help="LoLA's socket (the control channel is <socket>.control)")
    lo.add_argument("--scenario", default="stand", help="where the robot starts and what happens ('zenoqi sim list')")
    lo.add_argument("--posture", default="Crouch", help="the stand scenario's posture (a NAO at rest crouches)")
    lo.add_argument("--stiffness", type=float, default=None, help="stiffness at start (default: the scenario's)")
    lo.add_argument("--seed", type=int, default=0)
    lo.add_argument("--encoder-noise", type=float, default=0.0, help="rad, standard deviation")
    lo.add_argument("--fsr-noise", type=float, default=0.0, help="kg, standard deviation")
    lo.add_argument("--seconds", type=float, default=None, help="stop after this long (default: until SIGINT/SIGTERM)")
    lo.set_defaults(func=cmd_lola)
