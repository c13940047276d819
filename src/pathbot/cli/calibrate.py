"""``pathbot calibrate``: the UMBmark odometry calibration (docs/CALIBRATION.md) as a guided
run. On robot-sim the robot's true pose is where it stopped; on a real robot you measure it.

Drive a square clockwise and counter-clockwise on odometry alone, measure where the robot
stopped, and correct the wheel-radius ratio and the track width (Borenstein & Feng 1996).
Needs open floor a little larger than the square.
"""

from __future__ import annotations

import argparse
import sys

from .args import add_robot_option, command


def add_parser(sub) -> None:
    c = command(sub, "calibrate", "calibrate the wheel radii and track width (UMBmark)", __doc__)
    add_robot_option(c)
    c.add_argument("--side", type=float, default=1.0, help="the square's side, metres (default 1)")
    c.add_argument("--runs", type=int, default=1, help="squares each way per round (default 1)")
    c.add_argument("--rounds", type=int, default=3, help="rounds at most (default 3)")
    c.add_argument("--save", action="store_true", help="saveParams at the end: keep it over a restart")
    c.add_argument("--measure", action="store_true",
                   help="ask where it stopped even on robot-sim (default: robot-sim's true pose)")
    c.add_argument("--key-file", help="file with the robot's link key (docs/SECURITY.md)")
    c.set_defaults(func=run)


def ask_position(_client, direction: str, _start) -> tuple[float, float]:
    """A real robot: the user measures where its centre stopped, against the start mark."""
    while True:
        text = input(f"{direction} square done. Where did the robot's centre stop, from the start "
                     f"mark: forward (along the first leg) and right, in cm? ")
        try:
            fwd, right = (float(v) for v in text.replace(",", " ").split())
            return fwd / 100.0, right / 100.0
        except ValueError:
            print("two numbers, e.g. '3.5 -1.2'", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    from ..link import LinkError, RobotClient
    from ..link import calibration as K
    from ..link.keys import resolve_key
    from ..link.protocol import parse_address
    from ..link.tuning import save_params
    host, port = parse_address(args.robot)
    try:
        with RobotClient(host, port, key=resolve_key(args.key_file)) as c:
            measure = K.true_pose_measure if K.is_robot_sim(c) and not args.measure else ask_position
            print(f"UMBmark, {args.side:g} m squares, up to {args.rounds} rounds "
                  f"({'true pose of robot-sim' if measure is K.true_pose_measure else 'measured by you'})")

            def show(r: K.Round) -> None:
                g, a = r.geometry, r.correction.after
                print(f"  error cw {_cm(r.cw)} ccw {_cm(r.ccw)} | radii {g.left_radius * 1000:.3f}/"
                      f"{g.right_radius * 1000:.3f} mm track {g.track * 1000:.2f} mm -> "
                      f"{a.left_radius * 1000:.3f}/{a.right_radius * 1000:.3f} mm, {a.track * 1000:.2f} mm")
            rounds = K.run_umbmark(c, args.side, args.runs, args.rounds, measure, on_round=show)
            final = K.square_error(c, args.side, measure)
            first = rounds[0].error
            print(f"return error: before {first * 100:.2f} cm, after {final * 100:.2f} cm "
                  f"({first / final if final > 0 else float('inf'):.1f}x smaller)")
            if args.save:
                save_params(c)
                print("saved on the robot (saveParams)")
            else:
                print("set on the robot, not saved: run with --save, or saveParams, to keep it")
    except (LinkError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


def _cm(p: tuple[float, float]) -> str:
    return f"({p[0] * 100:+.1f}, {p[1] * 100:+.1f}) cm"
