"""``pathbot localize``: Monte Carlo localization of a live robot on a known map, from its
lidar scans; prints the estimate and its spread (and, on robot-sim, the error in truth).

Read the robot's lidar turns, match them to MAP with a particle filter (AMCL's models) and
send each estimate back as a pose correction. Starts from the pose the robot believes, or,
with --global, from anywhere on the map.
"""

from __future__ import annotations

import argparse
import math
import sys
import time

from .args import add_robot_option, command


def add_parser(sub) -> None:
    c = command(sub, "localize", "find the robot on the map from its lidar (Monte Carlo localization)",
                 __doc__)
    c.add_argument("map", nargs="?", help="map file, any format pathbot reads (default: m02.json)")
    add_robot_option(c)
    c.add_argument("--global", dest="global_", action="store_true",
                   help="global localization: the start is unknown")
    c.add_argument("--seconds", type=float, default=10.0,
                   help="robot seconds to run (by the scans' clock; default 10)")
    c.add_argument("--no-correct", action="store_true", help="only watch: send no corrections")
    c.add_argument("--timeout", type=float, default=120.0, help="wall seconds at most (default 120)")
    c.add_argument("--key-file", help="file with the robot's link key (docs/SECURITY.md)")
    c.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..link import LinkError, RobotClient
    from ..link.keys import resolve_key
    from ..link.localizer import RobotLocalizer
    from ..link.protocol import parse_address
    from ..link.telemetry import TelemetrySampler
    from ..maps.errors import MapError
    from ..maps.loader import load_any
    from ..sim.world import walls_of
    if not (0 < args.seconds <= 3600 and 0 < args.timeout <= 86400):
        print("error: --seconds takes 0..3600 and --timeout 0..86400", file=sys.stderr)
        return 2
    try:
        doc = load_any(args.map)
        host, port = parse_address(args.robot)
    except (MapError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    walls = walls_of(doc.grid)
    deadline = time.monotonic() + args.timeout
    try:
        with RobotClient(host, port, key=resolve_key(args.key_file), deadline=deadline) as c:
            c.load_world(walls, doc.cell_size, doc.robot.radius)  # robot-sim only
            loc = RobotLocalizer(c.request, walls, doc.cell_size, correct=not args.no_correct)
            if args.global_:
                loc.start_global()
            else:
                loc.start_at(c.pose())
            truth = TelemetrySampler(c)
            first = None
            while time.monotonic() < deadline:
                est = loc.poll()
                if loc.available is False:
                    print(f"error: {loc.problem}", file=sys.stderr)
                    return 1
                if est is None:
                    time.sleep(0.01)
                    continue
                first = est.stamp_us if first is None else first
                if (est.stamp_us - first) / 1e6 >= args.seconds:
                    break
            else:
                print("error: out of time (--timeout)", file=sys.stderr)
                return 1
            true = truth.true_pose()
    except (LinkError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"{est.status}: x {est.x:.3f} y {est.y:.3f} m theta {est.theta:+.3f} rad; spread "
          f"{est.sd_xy * 100:.1f} cm {math.degrees(est.sd_theta):.1f} deg; {est.fit:.0%} of returns fit; "
          f"{est.particles} particles; {loc.stats.updates} scans ({loc.stats.skipped} skipped), "
          f"{loc.stats.corrections} corrections")
    if true is not None:
        err = math.hypot(est.x - true[0], est.y - true[1])
        dth = math.degrees((est.theta - true[2] + math.pi) % (2 * math.pi) - math.pi)
        print(f"robot-sim's true pose {true[0]:.3f} {true[1]:.3f} {true[2]:+.3f}: error {err * 100:.1f} cm "
              f"{dth:+.1f} deg")
    return 0 if est.status == "localized" else 1
