"""The ``pathbot`` command line: plan, bench and the tools built on them."""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

from .maps import MapError
from .planning import ALGORITHMS, HEURISTICS, Grid, PlanOptions, plan, shortcut, turn_points
from .render_ascii import render


def _cell(text: str) -> tuple[int, int]:
    try:
        x, y = (int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y (two whole numbers), got {text!r}") from None
    return x, y


def add_planner_options(p: argparse.ArgumentParser) -> None:
    """The planner options shared by every subcommand that plans."""
    g = p.add_argument_group("planner")
    g.add_argument("--algorithm", "-a", choices=ALGORITHMS, default=None,
                   help="search algorithm (default astar)")
    g.add_argument("--heuristic", choices=HEURISTICS, default=None,
                   help="heuristic (default octile)")
    g.add_argument("--weight", "-k", type=float, default=None,
                   help="gain K on the heuristic; K > 1 is weighted A* (default 1)")
    g.add_argument("--d1", type=float, default=None, help="octile straight cost D1 (default 1)")
    g.add_argument("--d2", type=float, default=None,
                   help="octile diagonal cost D2 (default sqrt 2)")
    g.add_argument("--no-diagonal", dest="diagonal", action="store_false", default=None,
                   help="4-connected moves only")
    g.add_argument("--no-correction", dest="corner_correction", action="store_false",
                   default=None, help="allow diagonals to cut between blocked corners")
    g.add_argument("--inflate", dest="inflation", type=float, default=None,
                   help="robot radius in cells: walls grow by it before planning")
    g.add_argument("--inflate-m", type=float, default=None,
                   help="robot radius in metres (needs a cell size from the map or --cell-size)")


def options_from_args(args: argparse.Namespace, base: PlanOptions | None = None,
                      cell_size: float | None = None) -> PlanOptions:
    """PlanOptions from parsed arguments, over ``base`` for the ones not given."""
    fields = dict((base or PlanOptions()).__dict__)
    for name in ("algorithm", "heuristic", "weight", "d1", "d2", "diagonal",
                 "corner_correction", "inflation"):
        v = getattr(args, name, None)
        if v is not None:
            fields[name] = v
    radius_m = getattr(args, "inflate_m", None)
    if radius_m is not None:
        if not cell_size:
            raise ValueError("--inflate-m needs a cell size: use a .json map or --cell-size")
        fields["inflation"] = radius_m / cell_size
    return PlanOptions(**fields)


def load_grid(path: str) -> Grid:
    """Any supported map file as a Grid."""
    from .maps.loader import load_any
    return load_any(path).grid


def cmd_plan(args: argparse.Namespace) -> int:
    from .maps.loader import load_any
    loaded = load_any(args.map)
    start = args.start or loaded.start
    goal = args.goal or loaded.goal
    if start is None or goal is None:
        print("error: give --start X,Y and --goal X,Y (this map has none)", file=sys.stderr)
        return 2
    cell_size = args.cell_size or (None if Path(args.map).suffix == ".map" else loaded.cell_size)
    opts = options_from_args(args, loaded.options, cell_size)
    result = plan(loaded.grid, start, goal, opts)
    print(f"map        {args.map} ({loaded.grid.width}x{loaded.grid.height})")
    print(f"query      {start} -> {goal}")
    print(f"algorithm  {result.algorithm}" + (f"  ({result.note})" if result.note else ""))
    print(f"heuristic  {opts.heuristic if result.algorithm != 'dijkstra' else 'zero'}"
          f" K={opts.weight:g}  diagonal={'on' if opts.diagonal else 'off'}"
          f"  correction={'on' if opts.corner_correction else 'off'}"
          f"  inflation={opts.inflation:g} cells")
    if not result.found:
        print(f"result     no path: {result.reason.value}")
        print(f"expanded   {result.expanded}")
        return 1
    cost_m = f"  ({result.cost * cell_size:.3f} m)" if cell_size else ""
    print(f"cost       {result.cost:.6f} cells{cost_m}")
    print(f"path       {len(result.path)} cells")
    print(f"expanded   {result.expanded}")
    print(f"time       {result.elapsed_s * 1000:.3f} ms")
    print(f"admissible {'yes (cost is optimal)' if result.admissible else 'no'}")
    if args.shortcut:
        wps = shortcut(loaded.grid if opts.inflation <= 0 else _inflated(loaded.grid, opts),
                       result.path, opts.corner_correction)
    else:
        wps = turn_points(result.path)
    print(f"waypoints  {len(wps)}: {' '.join(f'{x},{y}' for x, y in wps)}")
    if args.ascii:
        print(render(loaded.grid, result, start, goal, wps))
    return 0


def _inflated(grid: Grid, opts: PlanOptions) -> Grid:
    from .planning import inflate
    return inflate(grid, opts.inflation)


def cmd_bench(args: argparse.Namespace) -> int:
    from .maps.movingai import load_map, load_scenarios, matches_optimal
    grid = load_map(args.map)
    scens = load_scenarios(args.scen)
    if args.limit:
        scens = scens[:args.limit]
    opts = options_from_args(args)
    results = []
    show = not args.quiet
    for n, s in enumerate(scens, 1):
        r = plan(grid, s.start, s.goal, opts)
        results.append({"index": s.index, "start": list(s.start), "goal": list(s.goal),
                        "expected": s.optimal, "cost": r.cost, "expanded": r.expanded,
                        "ms": r.elapsed_s * 1000.0, "matched": matches_optimal(r.cost, s)})
        if show and (n == len(scens) or n % max(1, len(scens) // 100) == 0):
            done = int(30 * n / len(scens))
            print(f"\r[{'#' * done}{'.' * (30 - done)}] {n}/{len(scens)}", end="",
                  file=sys.stderr, flush=True)
    if show:
        print(file=sys.stderr)
    times = [r["ms"] for r in results]
    summary = {"scenarios": len(results), "matched": sum(r["matched"] for r in results),
               "median_ms": statistics.median(times) if times else 0.0,
               "total_ms": sum(times), "expanded": sum(r["expanded"] for r in results),
               "algorithm": opts.algorithm, "heuristic": opts.heuristic}
    print(f"map        {args.map}")
    print(f"scenarios  {summary['scenarios']}")
    print(f"matched    {summary['matched']} of {summary['scenarios']} optimal lengths")
    print(f"median     {summary['median_ms']:.3f} ms")
    print(f"total      {summary['total_ms']:.1f} ms")
    print(f"expanded   {summary['expanded']}")
    if args.json:
        Path(args.json).write_text(json.dumps({"summary": summary, "results": results}, indent=1))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="pathbot", description=(
        "Plan paths on grid maps, simulate a robot driving them, and send them to the robot."))
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("plan", help="plan one path and print cost, expansions and time",
                       description="Plan one path on a map (.json, .map or ROS .yaml).")
    p.add_argument("map", help="map file")
    p.add_argument("--start", type=_cell, help="start cell X,Y (default: the map's)")
    p.add_argument("--goal", type=_cell, help="goal cell X,Y (default: the map's)")
    p.add_argument("--cell-size", type=float, help="metres per cell, for costs in metres")
    p.add_argument("--shortcut", action="store_true", help="line-of-sight waypoint shortcut")
    p.add_argument("--ascii", action="store_true", help="print the map with path and explored cells")
    add_planner_options(p)
    p.set_defaults(func=cmd_plan)

    b = sub.add_parser("bench", help="run every scenario of a MovingAI .scen file",
                       description="Plan every scenario of a MovingAI scenario file and "
                                   "compare with its optimal lengths.")
    b.add_argument("map", help="MovingAI .map file")
    b.add_argument("scen", help="MovingAI .scen file")
    b.add_argument("--limit", type=int, help="only the first N scenarios")
    b.add_argument("--json", help="write per-scenario results to this JSON file")
    b.add_argument("--quiet", "-q", action="store_true", help="no progress bar on stderr")
    add_planner_options(b)
    b.set_defaults(func=cmd_bench)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``pathbot`` console script."""
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except MapError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
