#!/usr/bin/env python3
"""Exploration runs on MovingAI maps of 256x256 and larger: every time what the robot senses
blocks its path, D* Lite re-plans, and A* plans from scratch on the same known map from
the same cell, in the same run. Prints each map's numbers and, last, the median speed-up
of a re-plan over A* from scratch as ``N.Nx``. Target: at least 5x.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from pathbot.maps.movingai import load_map, load_scenarios  # noqa: E402
from pathbot.planning import PlanOptions, plan  # noqa: E402
from pathbot.sim.explore import Explorer  # noqa: E402
from pathbot.sim.rangefinder import SensorSpec  # noqa: E402

DATA = ROOT.parent / "shared" / "benchmarks" / "movingai"
MAPS = ["Boston_0_256", "Paris_1_256", "random512-40-5", "maze512-32-9"]
OPTIONS = PlanOptions(heuristic="octile")  # 8-connected, corner correction on
SENSOR = SensorSpec(rays=61, fov=360.0, range_m=8.0)  # cells of 1 m


def run_map(name: str, queries: int) -> list[tuple[float, float]]:
    grid = load_map(DATA / f"{name}.map")
    scens = load_scenarios(DATA / f"{name}.map.scen")
    scens = scens[len(scens) // 2::max(1, len(scens) // (2 * queries))][:queries]  # long ones
    pairs = []
    for s in scens:
        e = Explorer(grid, s.start, s.goal, OPTIONS, SENSOR, 1.0)

        def compare(ex, seconds):
            t0 = time.perf_counter()
            plan(ex.planner.raw, ex.pos, ex.goal, OPTIONS)
            pairs.append((seconds, time.perf_counter() - t0))
        e.on_replan = compare
        r = e.run()
        if r.collisions:
            raise SystemExit(f"{name}: {r.collisions} collisions")
    return pairs


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--queries", type=int, default=2, help="exploration runs per map (default 2)")
    args = ap.parse_args()
    if not DATA.is_dir():
        print(f"skipped: {DATA} is not present")
        return 0
    ratios = []
    print(f"{'map':18} {'replans':>8} {'D* Lite ms':>11} {'A* ms':>9} {'speed-up':>9}")
    for name in MAPS:
        pairs = run_map(name, args.queries)
        if not pairs:
            continue
        d = statistics.median(p[0] for p in pairs) * 1000
        a = statistics.median(p[1] for p in pairs) * 1000
        ratios += [p[1] / p[0] for p in pairs if p[0] > 0]
        print(f"{name:18} {len(pairs):8} {d:11.3f} {a:9.3f} {a / d:8.1f}x", flush=True)
    median = statistics.median(ratios)
    print(f"median re-plan speed-up over A* from scratch (target 5x): {median:.1f}x")
    print(f"target 5x: {'met' if median >= 5 else 'MISSED'}")
    return 0 if median >= 5 else 1


if __name__ == "__main__":
    sys.exit(main())
