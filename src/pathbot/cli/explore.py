"""``pathbot explore``: drive into a map the robot does not know (D* Lite): in the window,
headless, or on robot-sim.

The robot knows only its start and goal, treats unknown cells as free, senses with its range
sensor as it drives and re-plans with D* Lite. Prints reached, distance, replans,
median_replan_ms and collisions, one per line.
"""

from __future__ import annotations

import argparse
import sys

from ..app.lang import LANGUAGES
from ..planning import PlanOptions
from .args import (
    KEY_HELP,
    LANG_HELP,
    MAP_HELP,
    add_planner_options,
    address,
    cell,
    command,
    link_key,
    map_query,
    options_from_args,
)
from .record import add_record_option, open_recorder


def add_parser(sub) -> None:
    x = command(sub, "explore", "drive into a map the robot does not know (D* Lite)", __doc__)
    x.add_argument("map", nargs="?", help=MAP_HELP)
    x.add_argument("--start", type=cell, help="start cell X,Y (default: the map's)")
    x.add_argument("--goal", type=cell, help="goal cell X,Y (default: the map's)")
    x.add_argument("--headless", action="store_true", help="no window: run, print, exit")
    x.add_argument("--rays", type=int, help="sensor rays (default: the map's robot.sensor_rays, 31)")
    x.add_argument("--fov", type=float, help="sensor field of view, degrees (default 180)")
    x.add_argument("--range", type=float, help="sensor reach, metres (default 1.0)")
    x.add_argument("--robot", type=address, help="explore with robot-sim at HOST:PORT "
                                                 "(started with --map): its simScan senses")
    x.add_argument("--key-file", help=KEY_HELP)
    x.add_argument("--lang", choices=tuple(LANGUAGES), help=LANG_HELP)
    add_record_option(x)
    add_planner_options(x)
    x.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..sim.explore import Explorer
    from ..sim.rangefinder import SensorSpec
    query = map_query(args)
    if query is None:
        return 2
    doc, start, goals = query
    goal = goals[0]
    for name, (x, y) in (("start", start), ("goal", goal)):
        if not doc.grid.is_free(x, y):
            print(f"error: the {name} {x},{y} is not a free cell of the map", file=sys.stderr)
            return 2
    r = doc.robot
    sensor = SensorSpec(args.rays or r.sensor_rays, args.fov or r.sensor_fov,
                        args.range or r.sensor_range)
    opts = options_from_args(args, doc.options, doc.cell_size)
    if args.inflation is None and args.inflate_m is None:  # the robot's body and its clearance
        opts = PlanOptions(**{**opts.__dict__, "inflation": doc.robot.body(doc.cell_size)})
    if not args.headless and not args.robot:
        from .sim import run_window
        # walls painted while exploring are edits: closing asks before they are lost
        return run_window(args.map, explore=(start, goal, sensor, opts), lang=args.lang,
                          record=args.record, untitled=getattr(args, "untitled", False))
    key = link_key(args) if args.robot else None
    rec = open_recorder(args, "explore")
    try:
        if rec is not None:
            from ..session import map_event
            rec.event("map", **map_event(doc))
        if args.robot:
            from ..link.explore import ExploreError, explore_on_robot
            try:
                report = explore_on_robot(doc, start, goal, opts, sensor, args.robot, key, rec)
            except ExploreError as e:
                print(f"error: {e}", file=sys.stderr)
                return 2
        else:
            explorer = Explorer(doc.grid, start, goal, opts, sensor, doc.cell_size)
            if rec is not None:
                from ..session.events import ExploreEvents
                ExploreEvents(rec, doc.cell_size).attach(explorer)
            report = explorer.run()
        for line in report.lines(doc.cell_size):
            print(line)
        return 0 if report.reached else 1
    finally:
        if rec is not None:
            rec.close()
            print(f"recorded {rec.lines} events to {rec.path}")
