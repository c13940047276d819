"""``pathbot robots``: the robots on the network (mDNS)."""

from __future__ import annotations

import argparse
import sys

from .args import timeout_ok


def add_parser(sub) -> None:
    r = sub.add_parser("robots", help="list the robots on the network (mDNS)",
                       description="Browse _pathbot._tcp over mDNS and print each robot's name, "
                                   "address, port and versions; exit 0 even when none answer.")
    r.add_argument("--timeout", type=float, default=3.0, help="seconds to listen (default 3)")
    r.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..link.discovery import browse
    if not timeout_ok(args):
        return 2
    found = browse(args.timeout)
    for robot in found:
        print(robot.line())
    if not found:
        print(f"no robots found in {args.timeout:g} s", file=sys.stderr)
    return 0
