"""``pathbot send``: plan a map, send the path to the robot and, with --wait, see it arrive."""

from __future__ import annotations

import argparse
import sys

from .args import KEY_HELP, MAP_HELP, address, link_key, timeout_ok
from .record import add_record_option, open_recorder


def add_parser(sub) -> None:
    d = sub.add_parser("send", help="plan a map and send the path to the robot",
                       description="Plan with the map's settings, send the path, start; with "
                                   "--wait, poll until the robot arrives.")
    d.add_argument("map", nargs="?", help=MAP_HELP)
    d.add_argument("--robot", type=address, default=("127.0.0.1", 3333),
                   help="HOST:PORT (default 127.0.0.1:3333, the robot-sim of make run)")
    d.add_argument("--wait", action="store_true", help="wait for arrival; exit 0 only on arrival")
    d.add_argument("--timeout", type=float, default=120.0,
                   help="seconds for all of it: connecting, upload and --wait (default 120)")
    d.add_argument("--key-file", help=KEY_HELP)
    d.add_argument("--shortcut", action="store_true", help="line-of-sight shortcut waypoints")
    d.add_argument("--no-localize", action="store_true",
                   help="with --wait, do not match the lidar's scans to the map (odometry alone)")
    add_record_option(d)
    d.set_defaults(func=run)


def say(text: str, warning: bool) -> None:
    """A line of progress as it happens: warnings and errors to stderr."""
    print(text, file=sys.stderr if warning else sys.stdout, flush=True)


def run(args: argparse.Namespace) -> int:
    from ..link.send import send_map
    if not timeout_ok(args):
        return 2
    key = link_key(args)
    rec = open_recorder(args, "send")
    try:
        result = send_map(args.map, args.robot, wait=args.wait, timeout=args.timeout,
                          shortcut_on=args.shortcut, key=key, recorder=rec,
                          localize=not args.no_localize, say=say)
    finally:
        if rec is not None:
            rec.close()
    if result.pose is not None:
        print(result.summary())
    if result.stopped:
        print(f"the robot stopped: {result.stopped}", file=sys.stderr)
    if rec is not None:
        print(f"recorded {rec.lines} events to {rec.path}")
    return result.code
