"""``pathbot plan``: one path on a map, with its cost, expansions, time and waypoints."""

from __future__ import annotations

import argparse

from ..planning import plan, plan_waypoints
from ..planning.searches import heuristic_for
from ..render_ascii import render
from .args import MAP_HELP, add_planner_options, cell, map_query, options_from_args


def add_parser(sub) -> None:
    p = sub.add_parser("plan", help="plan one path and print cost, expansions and time",
                       description="Plan one path on a map (.json, .map or ROS .yaml).")
    p.add_argument("map", nargs="?", help=MAP_HELP)
    p.add_argument("--start", type=cell, help="start cell X,Y (default: the map's)")
    p.add_argument("--goal", type=cell, action="append",
                   help="goal cell X,Y (default: the map's); several: the nearest of them")
    p.add_argument("--cell-size", type=float, help="metres per cell, for costs in metres")
    p.add_argument("--shortcut", action="store_true", help="line-of-sight waypoint shortcut")
    p.add_argument("--body", action="store_true",
                   help="plan for the robot's body, as pathbot send does: the map's robot.radius "
                        "plus robot.clearance kept off the walls and the map's edge")
    p.add_argument("--ascii", action="store_true", help="print the map with path and explored cells")
    add_planner_options(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    query = map_query(args)
    if query is None:
        return 2
    loaded, start, goals = query
    goal, more = goals[0], goals[1:]
    cell_size = args.cell_size or (loaded.cell_size if loaded.source in ("pathbot", "thesis", "ros")
                                   else None)
    opts = options_from_args(args, loaded.options, cell_size)
    if args.body:  # what pathbot send and the simulator send: the robot's body and clearance
        from ..planning import body_options, plan_body
        opts = body_options(opts, loaded.robot.body(loaded.cell_size))
        result = plan_body(loaded.grid, start, goal, opts, opts.inflation, goals=more)
    else:
        result = plan(loaded.grid, start, goal, opts, goals=more)
    print(f"map        {args.map} ({loaded.grid.width}x{loaded.grid.height})"
          + (", weighted" if loaded.grid.weighted else ""))
    print(f"query      {start} -> {' or '.join(str(g) for g in goals)}"
          + (f" (within {opts.tolerance:g} cells)" if opts.tolerance else ""))
    print(f"algorithm  {result.algorithm}" + (f"  ({result.note})" if result.note else ""))
    print(f"objective  {opts.objective}")
    print(f"heuristic  {heuristic_for(result.algorithm, opts.heuristic)}"
          f" K={opts.weight:g}  diagonal={'on' if opts.diagonal else 'off'}"
          f"  correction={'on' if opts.corner_correction else 'off'}"
          f"  inflation={opts.inflation:g} cells")
    if not result.found:
        print(f"result     no path: {result.reason_text(loaded.cell_size)}")
        print(f"expanded   {result.expanded}")
        return 1
    cost_m = f"  ({result.cost * cell_size:.3f} m)" if cell_size else ""
    print(f"cost       {result.cost:.6f} cells{cost_m}")
    print(f"path       {len(result.path)} cells" + (f", ends at {result.reached}" if len(goals) > 1
                                                   or opts.tolerance or opts.nearest else ""))
    print(f"expanded   {result.expanded}")
    print(f"time       {result.elapsed_s * 1000:.3f} ms")
    print(f"admissible {'yes (cost is optimal)' if result.admissible else 'no'}")
    print(f"optimal    {_optimality(result)}")
    print(f"drive      {_drive_times(loaded, start, goal, more, opts, result, args.body)}")
    wps = plan_waypoints(result, args.shortcut)
    print(f"waypoints  {len(wps)}: {' '.join(f'{x},{y}' for x, y in wps)}")
    if args.ascii:
        print(render(loaded.grid, result, start, goal, wps))
    return 0


def _optimality(result) -> str:
    if result.options.objective == "time":
        return "yes (the least drive time of the travel-time model)"
    if result.algorithm in ("theta", "lazy-theta"):
        return "no (any-angle: never longer than the 8-connected optimum)"
    return "yes (cost is optimal for these moves)" if result.admissible else "no"


def _drive_times(doc, start, goal, more, opts, result, body: bool) -> str:
    """The predicted drive time of this path and of the other objective's (travel_time.py)."""
    from dataclasses import replace

    from ..planning import body_options, plan_body
    from ..planning.travel_time import model_for, path_time
    model = model_for(opts)
    other_objective = "length" if opts.objective == "time" else "time"
    o = replace(opts, objective=other_objective, algorithm="astar")
    other = (plan_body(doc.grid, start, goal, body_options(o, opts.inflation), opts.inflation,
                       diagnose=False, goals=more)
             if body else plan(doc.grid, start, goal, o, goals=more))
    theirs = f"{path_time(other.path, model):.2f} s" if other.found else "no path"
    return (f"{path_time(result.path, model):.2f} s this path, {theirs} the {other_objective} "
            f"objective's (predicted at {model.cell_size:g} m a cell; docs/TRAVEL_TIME.md)")
