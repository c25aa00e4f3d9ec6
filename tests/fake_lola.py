"""A fake NAO V6 LoLA for the tests: the robot's side of the /tmp/robocup socket.

It is written from the protocol description (docs/BACKENDS.md), not from zenoqi's encoder, so
that a mistake in the backend does not cancel out here: its own joint order, old-spec
msgpack (raw strings), float32 values, 896-byte frames every 12 ms, fields in B-Human's order
rather than the table's. It answers as a robot would: joints with stiffness move toward their
targets. It writes what it saw to a JSON stats file (every 25 frames and at exit), which the
tests read: replies per frame, the last command by joint name, protocol violations.

    python tests/fake_lola.py --socket /tmp/x/robocup --stats /tmp/x/stats.json [--close-after N]
"""
from __future__ import annotations

import argparse
import json
import os
import select
import signal
import socket
import sys
import time
from typing import Any

import msgpack

JOINTS = ["HeadYaw", "HeadPitch", "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll",
          "LWristYaw", "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch",
          "LAnkleRoll", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
          "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw", "LHand", "RHand"]
LED_FIELDS = {"LEar": 10, "REar": 10, "LEye": 24, "REye": 24, "Chest": 3, "LFoot": 3, "RFoot": 3, "Skull": 12}
FRAME_BYTES = 896
#: a recognisable, distinct start angle per joint, so a shuffled order shows up in the tests
START = [round(0.02 * (i + 1) * (-1) ** i, 4) for i in range(25)]


class Robot:
    def __init__(self) -> None:
        self.position = list(START)
        self.stiffness = [0.0] * 25
        self.target = list(START)

    def step(self) -> None:
        for i in range(25):
            if self.stiffness[i] > 0:
                self.position[i] += 0.3 * (self.target[i] - self.position[i])

    def frame(self, config: list[str]) -> dict:
        # B-Human's field order, not the documentation table's: clients must read by name
        return {
            "Stiffness": self.stiffness, "Position": self.position, "Temperature": [31.0] * 25,
            "Current": [0.05] * 25, "Battery": [0.87, 1.0, -1.1, 33.0],
            "Accelerometer": [0.05, -0.02, -9.80], "Gyroscope": [0.001, -0.002, 0.0],
            "Angles": [0.01, -0.02], "Sonar": [1.2, 2.5],
            "FSR": [0.7, 0.6, 0.7, 0.6, 0.6, 0.7, 0.6, 0.7],
            "Touch": [0.0] * 13 + [1.0], "Status": [0] * 25, "RobotConfig": config,
        }


def pack(obj) -> bytes:
    return msgpack.packb(obj, use_bin_type=False, use_single_float=True)


def robot_config_for_896(robot: Robot) -> list[str]:
    """RobotConfig strings sized so that a frame is exactly LoLA's 896 bytes."""
    base = ["P0000074A05S93P00001", "6.0.0", "P0000073A07S94700033", "6.0.0"]
    size = len(pack(robot.frame(base)))
    base[1] = "6.0.0" + "x" * (FRAME_BYTES - size)
    return base


def check_reply(raw_bytes: bytes, reply) -> str | None:
    """Why a command map is not what LoLA accepts, or None."""
    if not isinstance(reply, dict):
        return "reply is not a map"
    fields = {k.decode() if isinstance(k, bytes) else k: v for k, v in reply.items()}
    for name, n in {"Position": 25, "Stiffness": 25, **LED_FIELDS}.items():
        if name not in fields:
            return f"reply lacks {name}"
        if not isinstance(fields[name], list) or len(fields[name]) != n:
            return f"reply {name}: {n} values expected"
    if pack(reply) != raw_bytes:  # re-encoding as old-spec float32 must give the same bytes
        return "reply is not old-spec msgpack with float32 values"
    return None


def main(args: argparse.Namespace) -> int:
    if os.path.exists(args.socket):
        os.unlink(args.socket)
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.bind(args.socket)
    server.listen(1)
    stats: dict[str, Any] = {"frames": 0, "replies": 0, "extra_replies": 0, "late_replies": 0, "violations": [],
             "frame_bytes": [], "last_command": {}, "leds": {}, "connected": False}
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))

    def dump() -> None:
        tmp = args.stats + ".tmp"
        with open(tmp, "w") as f:
            json.dump(stats, f)
        os.replace(tmp, args.stats)

    dump()
    server.settimeout(0.2)
    conn = None
    while conn is None and not stop:
        try:
            conn, _ = server.accept()
        except TimeoutError:
            continue
    if conn is None:
        return 0
    stats["connected"] = True
    robot = Robot()
    config = robot_config_for_896(robot)
    unpacker = msgpack.Unpacker(raw=True)
    period = args.period_ms / 1000.0
    next_t = time.monotonic()
    pending = 0  # frames sent whose reply has not come
    try:
        while not stop:
            if args.close_after and stats["frames"] >= args.close_after:
                break
            robot.step()
            data = pack(robot.frame(config))
            if args.garble_at and stats["frames"] == args.garble_at:
                data = pack({"Position": [0.0] * 25})  # a frame without the rest
            if pending:
                stats["late_replies"] += 1
            conn.sendall(data)
            stats["frames"] += 1
            pending += 1
            if len(stats["frame_bytes"]) < 5:
                stats["frame_bytes"].append(len(data))
            next_t += period
            while True:
                wait = next_t - time.monotonic()
                if wait <= 0:
                    break
                r, _, _ = select.select([conn], [], [], wait)
                if not r:
                    continue
                chunk = conn.recv(65536)
                if not chunk:
                    stop.append(1)
                    break
                unpacker.feed(chunk)
                for reply in unpacker:
                    raw = pack(reply)
                    why = check_reply(raw, reply)
                    if why and len(stats["violations"]) < 10:
                        stats["violations"].append(why)
                    stats["replies"] += 1
                    if pending == 0:
                        stats["extra_replies"] += 1
                    pending = max(0, pending - 1)
                    if why is None:
                        f = {k.decode(): v for k, v in reply.items()}
                        robot.target = list(f["Position"])
                        robot.stiffness = list(f["Stiffness"])
                        stats["last_command"] = {j: [p, s] for j, p, s in zip(JOINTS, f["Position"], f["Stiffness"])}
                        stats["leds"] = {k: f[k] for k in LED_FIELDS}
            if stats["frames"] % 25 == 0:
                dump()
    finally:
        dump()
        conn.close()
        server.close()
        os.unlink(args.socket)
    return 0


def parse(argv: list[str] | None = None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--socket", required=True)
    ap.add_argument("--stats", required=True)
    ap.add_argument("--period-ms", type=float, default=12.0)
    ap.add_argument("--close-after", type=int, default=0, help="close the socket after N frames")
    ap.add_argument("--garble-at", type=int, default=0, help="send a malformed frame as frame N")
    return ap.parse_args(argv)


if __name__ == "__main__":
    sys.exit(main(parse()))
