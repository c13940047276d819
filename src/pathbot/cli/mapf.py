"""``pathbot mapf``: several agents on one map, planned together.

Reads a MovingAI MAPF scenario (the first N agents of a .scen file: each line's start and
goal) on a map in any format pathbot reads, or without one places N agents at random (--seed)
in the map's largest connected area, solves it by the MovingAI MAPF rules (4-connected
moves and waits, no two agents in one cell or swapping along an edge at one step) and prints
the solved count, the sum of costs, the makespan and the time; with the optimal solver (cbs)
also the gap of the others. --json writes each agent's path as a list of cells, one a step."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from .args import command


def add_parser(sub) -> None:
    from ..planning.mapf import SOLVERS
    p = command(sub, "mapf", "plan several agents at once (multi-agent path finding)", __doc__)
    p.add_argument("map", help="the map (MovingAI .map, pathbot .json, ...)")
    p.add_argument("--agents", "-n", type=int, required=True, help="how many agents: the scenario's first N")
    p.add_argument("--scen", help="MovingAI MAPF scenario file (default: MAP's MAP-random-1.scen beside it)")
    p.add_argument("--solver", choices=list(SOLVERS), default="lacam",
                   help="; ".join(f"{s.name}: {s.about}" for s in SOLVERS.values()) + " (default lacam)")
    p.add_argument("--seed", type=int, default=1,
                   help="without a scenario: the random starts and goals (default 1)")
    p.add_argument("--time-limit", type=float, default=10.0, metavar="S", help="seconds (default 10)")
    p.add_argument("--gap", action="store_true", help="also solve with cbs and print the gap to its optimum")
    p.add_argument("--json", metavar="OUT", help="write each agent's path, a cell a step")
    p.set_defaults(func=run)


def default_scen(map_path: str) -> Path:
    p = Path(map_path)
    return p.with_name(f"{p.stem}-random-1.scen")


def random_agents(grid, n: int, seed: int) -> tuple[list, list]:
    """n distinct starts and n distinct goals, at random in the largest connected free area
    (4-connected, as the agents move)."""
    import random

    from ..planning.mapf.instance import bfs, from_grid
    free = [(x, y) for y in range(grid.height) for x in range(grid.width) if grid.is_free(x, y)]
    if not free:
        raise ValueError("the map has no free cell")
    whole = from_grid(grid, [free[0]], [free[0]])
    seen: set[int] = set()
    best: list[int] = []
    for v in range(len(whole.cells)):
        if v not in seen:
            area = [u for u, d in enumerate(bfs(whole.neighbours, v)) if d < 1 << 30]
            seen.update(area)
            best = max(best, area, key=len)
    if len(best) < n:
        raise ValueError(f"the largest connected area has {len(best)} free cells, too few for {n} agents")
    rng = random.Random(seed)
    return ([whole.cells[v] for v in rng.sample(best, n)], [whole.cells[v] for v in rng.sample(best, n)])


def run(args: argparse.Namespace) -> int:
    from ..files import atomic_write
    from ..maps.loader import load_any
    from ..maps.movingai import load_scenarios
    from ..planning.mapf import InstanceError, solve
    if args.agents < 1:
        raise ValueError("--agents must be at least 1")
    grid = load_any(args.map).grid
    scen = Path(args.scen) if args.scen else default_scen(args.map)
    if args.scen or scen.exists():
        scens = load_scenarios(scen)
        if len(scens) < args.agents:
            raise ValueError(f"the scenario has {len(scens)} agents, not {args.agents}")
        starts, goals = [s.start for s in scens[:args.agents]], [s.goal for s in scens[:args.agents]]
    else:
        starts, goals = random_agents(grid, args.agents, args.seed)
        print(f"agents placed at random (seed {args.seed}): no {scen.name} beside the map")
    try:
        r = solve(grid, starts, goals, args.solver, args.time_limit)
    except InstanceError as e:
        raise ValueError(str(e)) from None
    print(f"map           {args.map}")
    print(f"solver        {r.solver}")
    print(f"agents        {args.agents}")
    print(f"solved        {args.agents if r.solved else 0} of {args.agents}")
    print(f"time          {r.elapsed_s:.3f} s")
    if not r.solved:
        print(f"reason        {r.reason}")
        return 1
    print(f"sum_of_costs  {r.sum_of_costs}")
    print(f"makespan      {r.makespan}")
    if args.gap and r.solver != "cbs":
        best = solve(grid, starts, goals, "cbs", args.time_limit)
        if best.solved:
            gap = (r.sum_of_costs - best.sum_of_costs) / best.sum_of_costs * 100
            print(f"optimum       {best.sum_of_costs} (cbs, {best.elapsed_s:.3f} s): gap {gap:.1f} %")
        else:
            print(f"optimum       unknown: {best.reason}")
    if args.json:
        atomic_write(Path(args.json), json.dumps({
            "map": args.map, "solver": r.solver, "sum_of_costs": r.sum_of_costs, "makespan": r.makespan,
            "paths": [[list(c) for c in p] for p in r.paths]}).encode())
    return 0
