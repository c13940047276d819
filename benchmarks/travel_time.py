#!/usr/bin/env python3
"""The time objective on robot-sim: for each map, the robot's body plan with the length and
the time objective, each driven to the end by robot-sim with the map's walls. Prints the
predicted and the measured drive time (simulated seconds, so the host's load changes
nothing) and how much faster the time path drove.

Targets (issue 22): every measured time within 10 % of its prediction; on maze-like maps the
time path drives faster than the length path."""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from pathbot.link import RobotClient  # noqa: E402
from pathbot.link.measure import timed_drive  # noqa: E402
from pathbot.maps.generate import generate  # noqa: E402
from pathbot.maps.loader import load_any, save_any  # noqa: E402
from pathbot.planning import plan_body, plan_waypoints, to_metres  # noqa: E402
from pathbot.planning.travel_time import DriveModel, predict  # noqa: E402
from pathbot.sim.world import walls_of  # noqa: E402


def maps(tmp: Path) -> list[tuple[str, Path]]:
    out = [(n, ROOT / "maps" / f"{n}.json") for n in ("m02", "warehouse")]
    doc = load_any(ROOT / "maps" / "m02.json")
    for kind, seed in (("rooms", 3), ("maze", 5)):
        g = generate(kind, 40, 30, seed=seed, scale=4)
        g.robot, g.cell_size, g.options = doc.robot, doc.cell_size, doc.options
        save_any(g, tmp / f"{kind}.json")
        out.append((f"generated {kind} 40x30", tmp / f"{kind}.json"))
    return out


def drive(exe: str, doc, points, scale: float) -> tuple[float, dict]:
    p = subprocess.Popen([exe, "--port", "0", "--quiet", "--time-scale", str(scale)],
                         stdout=subprocess.PIPE, text=True)
    try:
        port = int(p.stdout.readline().split()[1])
        with RobotClient("127.0.0.1", port, timeout=20) as c:
            c.load_world(walls_of(doc.grid), doc.cell_size, doc.robot.radius)
            return timed_drive(c, points, walls=walls_of(doc.grid), cell_size=doc.cell_size)
    finally:
        p.kill()
        p.wait()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot-sim", default=str(ROOT / "build" / "host" / "robot-sim"))
    ap.add_argument("--time-scale", type=float, default=50.0)
    args = ap.parse_args()
    ok_pred, faster = True, []
    print(f"{'map':24s} {'objective':9s} {'waypoints':>9s} {'predicted s':>11s} {'measured s':>10s} "
          f"{'error':>6s} {'state':>8s}")
    with tempfile.TemporaryDirectory() as tmp:
        for name, path in maps(Path(tmp)):
            doc = load_any(path)
            measured = {}
            for objective in ("length", "time"):
                opts = replace(doc.options, objective=objective, cell_size=doc.cell_size)
                r = plan_body(doc.grid, doc.start, doc.goal, opts, doc.robot.body(doc.cell_size))
                if not r.found:
                    print(f"{name:24s} {objective:9s} no path: {r.reason}")
                    continue
                points = to_metres(plan_waypoints(r), doc.cell_size)
                pred = predict(points, DriveModel(cell_size=doc.cell_size))
                secs, status = drive(args.robot_sim, doc, points, args.time_scale)
                err = (secs - pred) / pred
                ok_pred &= abs(err) <= 0.10 and status.get("state") == "arrived"
                measured[objective] = secs
                print(f"{name:24s} {objective:9s} {len(points):9d} {pred:11.2f} {secs:10.2f} "
                      f"{100 * err:+5.1f}% {status.get('state', '?'):>8s}", flush=True)
            if len(measured) == 2:
                gain = 1 - measured["time"] / measured["length"]
                faster.append((name, gain))
                print(f"{name:24s} the time path drove {100 * gain:.1f} % faster")
    print(f"target predictions within 10 %: {'met' if ok_pred else 'MISSED'}")
    maze_like = [g for n, g in faster if not n.startswith("generated maze")]  # a perfect maze has one way
    met = bool(maze_like) and all(g > 0 for g in maze_like)
    print(f"target the time path drives faster on maze-like maps: {'met' if met else 'MISSED'}")
    return 0 if ok_pred and met else 1


if __name__ == "__main__":
    sys.exit(main())
