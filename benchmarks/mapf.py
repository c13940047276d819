#!/usr/bin/env python3
"""Multi-agent path finding on the MovingAI MAPF maps (../shared/benchmarks/mapf): per map and
solver, the agent count rising (the scenario's first N agents) until the solver fails within
the time limit; each run's time, sum of costs and makespan, and CBS's optimum where it is
found in time (the gap of the others to it).

Targets (issue 36): LaCAM solves 200 agents on random-32-32-10 in 0.5 s or less, and 100 on
warehouse-10-20-10-2-1 in 1 s or less."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from pathbot.maps.movingai import load_map, load_scenarios  # noqa: E402
from pathbot.planning.mapf import from_grid, solve_instance  # noqa: E402

DATA = ROOT.parent / "shared" / "benchmarks" / "mapf"
MAPS = ["random-32-32-10", "room-32-32-4", "maze-32-32-2", "empty-32-32", "den312d",
        "warehouse-10-20-10-2-1"]
COUNTS = [5, 10, 20, 50, 100, 200, 400]
TARGETS = {("random-32-32-10", 200): 0.5, ("warehouse-10-20-10-2-1", 100): 1.0}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", nargs="*", default=MAPS)
    ap.add_argument("--time-limit", type=float, default=10.0, help="seconds a run (default 10)")
    ap.add_argument("--solvers", nargs="*", default=["lacam", "prioritized", "cbs"])
    args = ap.parse_args()
    if not DATA.is_dir():
        print(f"skipped: {DATA} is not present")
        return 0
    got: dict[tuple[str, int], float | None] = {}
    print(f"{'map':24} {'solver':12} {'agents':>6} {'solved':>6} {'time s':>8} {'sum of costs':>12} "
          f"{'makespan':>8} {'gap':>7}")
    for name in args.maps:
        grid = load_map(DATA / f"{name}.map")
        scens = load_scenarios(DATA / f"{name}-random-1.scen")
        optimum: dict[int, int] = {}
        order = sorted(args.solvers, key=lambda s: s != "cbs")  # CBS first: the others' gap to it
        for solver in order:
            for n in (c for c in COUNTS if c <= len(scens)):
                inst = from_grid(grid, [s.start for s in scens[:n]], [s.goal for s in scens[:n]])
                r = solve_instance(inst, solver, args.time_limit)
                if solver == "lacam":
                    got[(name, n)] = r.elapsed_s if r.solved else None
                if r.solved and solver == "cbs":
                    optimum[n] = r.sum_of_costs
                best = optimum.get(n)
                gap = f"{(r.sum_of_costs - best) / best * 100:6.1f}%" if r.solved and best else ""
                soc, span = (r.sum_of_costs, r.makespan) if r.solved else ("", "")
                print(f"{name:24} {solver:12} {n:6d} {'yes' if r.solved else 'no':>6} {r.elapsed_s:8.3f} "
                      f"{soc:>12} {span:>8} {gap:>7}", flush=True)
                if not r.solved:
                    break
    ok = True
    for (name, n), limit in TARGETS.items():
        if name not in args.maps:
            continue
        t = got.get((name, n))
        met = t is not None and t <= limit
        ok &= met
        shown = f"{t:.2f} s" if t is not None else "not solved"
        print(f"target LaCAM {n} agents on {name} in <= {limit:g} s: {shown} {'met' if met else 'MISSED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
