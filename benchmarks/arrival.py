#!/usr/bin/env python3
"""Plan, send, arrive: random queries on the bundled maps (and MovingAI maps from ../shared),
each planned with default options for the robot's body, driven to the end by robot-sim with
the map's walls and its honest defaults (a lidar, uncalibrated wheels, no oracle), the
laptop localizing the robot as ``pathbot send --wait`` does.

Per map and in total it prints: arrived (the robot says so and its true pose is within the
map's goal tolerance), collisions, the largest cross-track distance of the true pose from
the sent polyline (robot-sim's xtrack_max_m), the largest distance of the true pose from the
goal, and the drive time (simulated) against the path length at the follower's cruise speed. The last line is
``arrived A/N, collisions C``. Target: every query arrives (in truth within 3 cm of the
goal and the map's tolerance), no collision, also with ``--busy K`` busy-loop processes.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import random
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from pathbot.link import RobotClient  # noqa: E402
from pathbot.link.localizer import RobotLocalizer  # noqa: E402
from pathbot.link.protocol import parse_status  # noqa: E402
from pathbot.link.send import wait_for_end  # noqa: E402
from pathbot.link.telemetry import TelemetrySampler  # noqa: E402
from pathbot.maps.doc import RobotParams  # noqa: E402
from pathbot.maps.loader import load_any  # noqa: E402
from pathbot.planning import inflate, plan_body, plan_waypoints, to_metres  # noqa: E402
from pathbot.sim.world import walls_of  # noqa: E402

BUNDLED = ["maps/m02.json", "maps/warehouse.json", "maps/campus256.json"]
MOVINGAI = ["arena.map", "den312d.map", "64room_005.map", "Boston_0_256.map"]
CRUISE = 0.25  # m/s, the firmware's follower speed (RobotConfig::follower_speed)


def busy_loop() -> None:
    while True:
        pass


MISS = 0.03  # m: the true pose this close to the goal at the end


def start_sim(exe: str, time_scale: float, oracle: bool = False) -> tuple[subprocess.Popen, int]:
    extra = ["--fix-interval", "0.2"] if oracle else []
    if time_scale > 1:  # the laptop's localizer sees every turn, as at real time
        extra.append("--scan-pace")
    p = subprocess.Popen([exe, "--port", "0", "--quiet", "--time-scale", str(time_scale), *extra],
                         stdout=subprocess.PIPE, text=True)
    word, port = p.stdout.readline().split()
    assert word == "LISTENING"
    return p, int(port)


def stats(c: RobotClient) -> dict[str, float]:
    return {k: float(v) for k, v in parse_status(c.request("simStats")).items()}


def component(body) -> list[tuple[int, int]]:
    """The largest 4-connected region of cells the body fits: any two of its cells are joined."""
    seen, best = set(), []
    for y in range(body.height):
        for x in range(body.width):
            if (x, y) in seen or not body.is_free(x, y):
                continue
            region, todo = [], [(x, y)]
            seen.add((x, y))
            while todo:
                cx, cy = todo.pop()
                region.append((cx, cy))
                for n in ((cx + 1, cy), (cx - 1, cy), (cx, cy + 1), (cx, cy - 1)):
                    if n not in seen and body.is_free(*n):
                        seen.add(n)
                        todo.append(n)
            if len(region) > len(best):
                best = region
    return best


def queries(doc, radius: float, n: int, rng: random.Random, max_len: float) -> list:
    """n random (start, goal) pairs in the largest region the body fits, at most max_len
    metres apart by their path."""
    free = component(inflate(doc.grid, radius, edge=True))
    out, tries = [], 0
    while len(out) < n and tries < 200 * n:
        tries += 1
        s, g = rng.choice(free), rng.choice(free)
        if s == g or math.dist(s, g) * doc.cell_size > max_len:
            continue
        r = plan_body(doc.grid, s, g, doc.options, radius)
        if r.found and r.cost * doc.cell_size <= max_len:
            out.append(r)
    return out


def drive(c: RobotClient, r, doc, wall_clock_limit: float, localize: bool = True) -> dict:
    points = to_metres(plan_waypoints(r), doc.cell_size)
    c.request("simStats reset")
    c.send_path(points, start=not localize)
    loc = None
    if localize:
        loc = RobotLocalizer(c.request, walls_of(doc.grid), doc.cell_size)
        loc.start_at(c.pose())
        c.path_start()
    st = wait_for_end(c, time.monotonic() + wall_clock_limit, None, TelemetrySampler(c), loc)
    s = stats(c)
    tx, ty, _ = c.true_pose()
    gx, gy = points[-1]
    miss = ((tx - gx) ** 2 + (ty - gy) ** 2) ** 0.5
    return {"state": st["state"], "reason": st.get("reason", ""), "collisions": int(st["collisions"]),
            "xtrack": s["xtrack_max_m"], "drive_s": s["run_s"], "length": r.cost * doc.cell_size,
            "miss": miss, "tolerance": min(MISS, doc.robot.tolerance * doc.cell_size)}


def run_map(exe: str, path: str, n: int, seed: int, time_scale: float, max_len: float,
            oracle: bool = False, localize: bool = True) -> list[dict]:
    doc = load_any(path)
    if doc.source == "movingai":  # no robot section: the thesis robot on 0.1 m cells
        doc.cell_size, doc.robot = 0.1, RobotParams(radius=0.07, tolerance=0.3)
    radius = doc.robot.body(doc.cell_size)
    rng = random.Random(seed)
    sim, port = start_sim(exe, time_scale, oracle)
    runs = []
    try:
        with RobotClient("127.0.0.1", port, timeout=30.0) as c:
            c.load_world(walls_of(doc.grid), doc.cell_size, doc.robot.radius)
            for r in queries(doc, radius, n, rng, max_len):
                runs.append(drive(c, r, doc, wall_clock_limit=600.0, localize=localize))
    finally:
        sim.terminate()
        sim.wait(5)
    return runs


def summary(name: str, runs: list[dict]) -> str:
    arrived = sum(1 for r in runs if r["state"] == "arrived" and r["miss"] <= r["tolerance"])
    coll = sum(r["collisions"] for r in runs)
    xt = max((r["xtrack"] for r in runs), default=0.0)
    ratio = sum(r["drive_s"] for r in runs) / max(1e-9, sum(r["length"] / CRUISE for r in runs))
    miss = max((r["miss"] for r in runs), default=0.0)
    return (f"{name:<22} arrived {arrived:>3}/{len(runs):<3} collisions {coll:<3} "
            f"max cross-track {xt * 100:4.1f} cm  max goal miss {miss * 100:4.1f} cm  "
            f"drive time {ratio:.2f}x length/cruise")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot-sim", default=str(ROOT / "build/host/robot-sim"))
    ap.add_argument("--queries", type=int, default=30, help="queries a map (default 30)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time-scale", type=float, default=8.0,
                    help="robot-sim's time scale (default 8: the laptop localizes in real time and "
                         "skips scans it cannot keep up with)")
    ap.add_argument("--max-length", type=float, default=60.0, help="longest path driven, m (default 60)")
    ap.add_argument("--busy", type=int, default=0, help="busy-loop processes to run beside it")
    ap.add_argument("--oracle", action="store_true",
                    help="robot-sim feeds its true pose as fixes (--fix-interval 0.2): for comparison")
    ap.add_argument("--no-localize", action="store_true", help="no localizer: odometry alone")
    ap.add_argument("--maps", nargs="*", help="maps to use (default: bundled + MovingAI from ../shared)")
    args = ap.parse_args()
    maps = args.maps or [str(ROOT / m) for m in BUNDLED] + [
        str(p) for p in (ROOT.parent / "shared/benchmarks/movingai" / m for m in MOVINGAI) if p.exists()]
    hogs = [multiprocessing.Process(target=busy_loop, daemon=True) for _ in range(args.busy)]
    for h in hogs:
        h.start()
    total: list[dict] = []
    try:
        print(f"{args.queries} queries a map, time scale {args.time_scale:g}, {args.busy} busy processes, "
              f"oracle fixes {'on' if args.oracle else 'off'}, "
              f"localizer {'off' if args.no_localize else 'on'}")
        for m in maps:
            runs = run_map(args.robot_sim, m, args.queries, args.seed, args.time_scale, args.max_length,
                           args.oracle, not args.no_localize)
            total += runs
            print(summary(Path(m).name, runs), flush=True)
            for i, r in enumerate(runs):
                if r["state"] != "arrived" or r["collisions"] or r["miss"] > r["tolerance"]:
                    print(f"  query {i}: {r['state']} ({r['reason']}), {r['miss']:.3f} m from the goal")
    finally:
        for h in hogs:
            h.terminate()
    print(summary("total", total))
    arrived = sum(1 for r in total if r["state"] == "arrived" and r["miss"] <= r["tolerance"])
    coll = sum(r["collisions"] for r in total)
    met = arrived == len(total) and coll == 0
    print(f"target {'met' if met else 'MISSED'}: every query arrives (true pose within 3 cm), "
          "no collision")
    print(f"arrived {arrived}/{len(total)}, collisions {coll}")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main())
