#!/usr/bin/env python3
"""Monte Carlo localization against robot-sim's truth: random routes on the bundled maps (and
MovingAI maps from ../shared) with robot-sim's default wheel errors and lidar, localized by
the laptop as ``pathbot send --wait`` does.

Per map it prints the RMS and the largest error of each estimate against robot-sim's true
pose at the scan's time (position and heading), the update time at the default particle
count and the rate one core could keep (a global start's larger clouds apart), the robot
seconds a global localization takes to come within 10 cm while the robot drives a route
(its start unknown to the localizer), and the robot seconds to recover from a kidnapping
mid-route. Targets: RMS <= 2 cm and <= 1 deg, largest <= 5 cm, <= 10 ms an update, global
<= 10 s and kidnap recovery <= 15 s on m02 and warehouse. LOCALIZATION_VERBOSE=1 prints
the estimates more than 5 cm off while tracking, 2 also each of the global localizations.
"""

from __future__ import annotations

import argparse
import math
import os
import random
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from arrival import component, queries  # noqa: E402

from pathbot.link import RobotClient, RobotError  # noqa: E402
from pathbot.link.localizer import RobotLocalizer  # noqa: E402
from pathbot.maps.doc import RobotParams  # noqa: E402
from pathbot.maps.loader import load_any  # noqa: E402
from pathbot.planning import inflate, plan_waypoints, to_metres  # noqa: E402
from pathbot.sim.world import walls_of  # noqa: E402

BUNDLED = ["maps/m02.json", "maps/warehouse.json", "maps/campus256.json"]
MOVINGAI = ["arena.map", "64room_005.map"]
TARGETED = ("m02.json", "warehouse.json")  # the global and kidnap targets hold on these
NEAR = 0.10  # m: found, for global localization and recovery
VERBOSE = int(os.environ.get("LOCALIZATION_VERBOSE") or 0)
GLOBAL_ROUTE = 4.0  # m: global localization is measured on routes at least this long


def start_sim(exe: str, time_scale: float, seed: int) -> tuple[subprocess.Popen, int]:
    p = subprocess.Popen([exe, "--port", "0", "--quiet", "--time-scale", str(time_scale),
                          "--seed", str(seed)], stdout=subprocess.PIPE, text=True)
    word, port = p.stdout.readline().split()
    assert word == "LISTENING"
    return p, int(port)


def truth(c: RobotClient, stamp_us: int) -> tuple[float, float, float] | None:
    """robot-sim's true pose at robot time stamp_us (None if older than its 12.8 s)."""
    try:
        x, y, th = (float(v) for v in c.request(f"simTruePose {stamp_us}").split())
    except RobotError:
        return None
    return x, y, th


def angle(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def track(c: RobotClient, loc: RobotLocalizer, points, limit_s: float, kidnap=None) -> dict:
    """Drive ``points`` localizing; errors of every estimate. With ``kidnap`` (x, y, theta),
    the robot is carried there after its second waypoint, stopped once the localizer loses it,
    and the robot seconds until the estimate is within NEAR of the truth are measured."""
    c.send_path(points, start=False)
    loc.start_at(c.pose())
    c.path_start()
    pos, head, recovery = [], [], None
    kidnapped_at = None
    not_localized = 0
    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline:
        est = loc.poll()
        if est is None:
            st = c.status()
            ended = st["state"] in ("arrived", "blocked", "fault")
            if ended or (st["state"] == "stopped" and kidnap is None):
                break
            if kidnap is not None and kidnapped_at is None and int(st["wp"]) >= 2:
                c.request(f"simKidnap {kidnap[0]} {kidnap[1]} {kidnap[2]}")
                kidnapped_at = int(c.request("getTelemetry").split()[0]) * 1000
            time.sleep(0.005)
            continue
        true = truth(c, est.stamp_us)
        if true is None:  # a turn matched more than 12.8 s late (a long global search)
            continue
        tx, ty, tth = true
        err = math.hypot(est.x - tx, est.y - ty)
        not_localized = 0 if est.status == "localized" else not_localized + 1
        if not_localized == 4:
            c.stop()  # as send --wait does: never drive blind
        if kidnapped_at is None:
            pos.append(err)
            head.append(abs(angle(est.theta - tth)))
            if VERBOSE and err > 0.05:
                print(f"    tracking: {err:.2f} m off, {est.status}, fit {est.fit:.2f}, n={est.particles}, "
                      f"restarts {loc.mcl.restarts}")
        elif est.stamp_us > kidnapped_at and est.status == "localized" and err < NEAR:
            recovery = (est.stamp_us - kidnapped_at) / 1e6
            c.stop()
            break
        elif (est.stamp_us - kidnapped_at) / 1e6 > 60:
            break
    return {"pos": pos, "head": head, "recovery": recovery}


def global_time(c: RobotClient, loc: RobotLocalizer, points, limit_s: float = 30.0) -> float | None:
    """The robot drives ``points`` from their start, which the localizer is not told (it
    starts globally and sends no corrections): robot seconds until within NEAR. A robot that
    stands may never know which of a warehouse's look-alike aisles it is in; one that drives
    sees the aisle's end (so only routes of GLOBAL_ROUTE or more are used)."""
    c.send_path(points)
    loc.correct = False
    loc.start_global()
    first = None
    for est in loc.estimates(time.monotonic() + 120, idle_s=0.005):
        first = est.stamp_us if first is None else first
        true = truth(c, est.stamp_us)
        if true is None:
            continue
        tx, ty, _ = true
        if VERBOSE > 1:
            print(f"    {(est.stamp_us - first) / 1e6:5.1f}s {est.status} n={est.particles} "
                  f"sd={est.sd_xy:.2f} fit={est.fit:.2f} err={math.hypot(est.x - tx, est.y - ty):.2f} "
                  f"restarts={loc.mcl.restarts}")
        if est.status == "localized" and math.hypot(est.x - tx, est.y - ty) < NEAR:
            c.stop()
            loc.correct = True
            return (est.stamp_us - first) / 1e6
        if (est.stamp_us - first) / 1e6 > limit_s:
            break
    c.stop()
    loc.correct = True
    return None


def run_map(exe: str, path: str, routes: int, seed: int, scale: float, max_len: float) -> dict:
    doc = load_any(path)
    if doc.source == "movingai":  # no robot section: the thesis robot on 0.1 m cells
        doc.cell_size, doc.robot = 0.1, RobotParams(radius=0.07, tolerance=0.3)
    rng = random.Random(seed)
    body = doc.robot.body(doc.cell_size)
    open_cells = component(inflate(doc.grid, body + 0.3 / doc.cell_size, edge=True)) or component(
        inflate(doc.grid, body, edge=True))
    sim, port = start_sim(exe, scale, seed)
    out = {"pos": [], "head": [], "ms": [], "global_ms": [], "global": [], "kidnap": []}
    try:
        with RobotClient("127.0.0.1", port, timeout=30.0) as c:
            walls = walls_of(doc.grid)
            c.load_world(walls, doc.cell_size, doc.robot.radius)
            loc = RobotLocalizer(c.request, walls, doc.cell_size, seed=seed)
            for i, r in enumerate(queries(doc, body, routes, rng, max_len)):
                points = to_metres(plan_waypoints(r), doc.cell_size)
                cell = rng.choice(open_cells)
                spot = ((cell[0] + 0.5) * doc.cell_size, (cell[1] + 0.5) * doc.cell_size,
                        rng.uniform(-math.pi, math.pi))
                res = track(c, loc, points, 600.0, kidnap=spot if i == 0 and len(points) > 3 else None)
                out["pos"] += res["pos"]
                out["head"] += res["head"]
                if i == 0 and len(points) > 3:
                    out["kidnap"].append(res["recovery"])
                if r.cost * doc.cell_size >= GLOBAL_ROUTE:
                    out["global"].append(global_time(c, loc, points))
            out["ms"], out["global_ms"] = loc.stats.update_ms, loc.stats.global_ms
            out["bytes_a_scan"] = loc.stats.scan_bytes / max(1, loc.stats.updates + loc.stats.skipped)
    finally:
        sim.terminate()
        sim.wait(5)
    return out


def rms(v: list[float]) -> float:
    return math.sqrt(sum(x * x for x in v) / len(v)) if v else float("nan")


def worst(v: list[float | None]) -> str:
    if not v:
        return "   -  "
    if any(x is None for x in v):
        return " never"
    return f"{max(v):5.1f}s"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot-sim", default=str(ROOT / "build/host/robot-sim"))
    ap.add_argument("--routes", type=int, default=3, help="random routes a map (default 3)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time-scale", type=float, default=4.0, help="robot-sim's time scale (default 4)")
    ap.add_argument("--max-length", type=float, default=25.0, help="longest route, m (default 25)")
    ap.add_argument("--maps", nargs="*", help="maps to use (default: bundled + MovingAI from ../shared)")
    args = ap.parse_args()
    maps = args.maps or [str(ROOT / m) for m in BUNDLED] + [
        str(p) for p in (ROOT.parent / "shared/benchmarks/movingai" / m for m in MOVINGAI) if p.exists()]
    print(f"{args.routes} routes a map, time scale {args.time_scale:g}, robot-sim's defaults "
          "(LD06 lidar, wheels 0.5 % apart, track 1.5 % wide, no oracle)")
    print(f"{'map':<18} {'RMS cm':>7} {'max cm':>7} {'RMS deg':>8} {'max deg':>8} {'update ms':>10} "
          f"{'p95 ms':>7} {'rate Hz':>8} {'global ms':>10} {'global':>7} {'kidnap':>7}")
    met = True
    for m in maps:
        r = run_map(args.robot_sim, m, args.routes, args.seed, args.time_scale, args.max_length)
        pos, head, ms = r["pos"], [math.degrees(h) for h in r["head"]], sorted(r["ms"])
        mean_ms = statistics.fmean(ms) if ms else float("nan")
        p95 = ms[int(0.95 * (len(ms) - 1))] if ms else float("nan")
        name = Path(m).name
        print(f"{name:<18} {rms(pos) * 100:7.2f} {max(pos, default=0) * 100:7.2f} {rms(head):8.2f} "
              f"{max(head, default=0):8.2f} {mean_ms:10.2f} {p95:7.2f} {1000 / mean_ms:8.0f} "
              f"{statistics.fmean(r['global_ms'] or [math.nan]):10.1f} "
              f"{worst(r['global']):>7} {worst(r['kidnap']):>7}", flush=True)
        ok = rms(pos) <= 0.02 and rms(head) <= 1.0 and max(pos, default=0) <= 0.05 and mean_ms <= 10
        if name in TARGETED:
            g, k = r["global"], r["kidnap"]
            ok = ok and all(x is not None and x <= 10 for x in g)
            ok = ok and all(x is not None and x <= 15 for x in k)
        met = met and ok
        print(f"  global {r['global']}, kidnap {r['kidnap']}", flush=True)
        scan_bytes = r["bytes_a_scan"]
    print(f"scan stream: {scan_bytes:.0f} bytes a turn read, {scan_bytes * 10 / 1000:.1f} kB/s at the "
          "LD06's 10 turns a second (plus 40 bytes a line when sealed)")
    print(f"target {'met' if met else 'MISSED'}: RMS <= 2 cm and 1 deg, largest <= 5 cm, "
          "<= 10 ms an update; global <= 10 s, kidnap recovery <= 15 s on m02 and warehouse")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main())
