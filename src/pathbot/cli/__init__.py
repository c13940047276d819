"""The ``pathbot`` command line: plan, bench and the tools built on them."""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
from pathlib import Path

from ..app.lang import LANGUAGES
from ..maps import MapError
from ..planning import ALGORITHMS, HEURISTICS, PlanOptions, plan, plan_waypoints
from ..planning.result import OBJECTIVES
from ..planning.searches import heuristic_for
from ..render_ascii import render
from ..session import LogError
from . import calibrate, generate, localize, plot, replay
from .record import add_record_option, open_recorder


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
    g.add_argument("--objective", choices=OBJECTIVES, default=None,
                   help="length: the shortest path; time: the fastest to drive (default length)")
    g.add_argument("--tolerance", type=_distance, default=None, metavar="R",
                   help="accept any cell within R of the goal: cells, or metres as 0.3m")
    g.add_argument("--nearest", action="store_true", default=None,
                   help="when the goal cannot be reached, plan to the reachable cell nearest it")
    g.add_argument("--max-expansions", type=int, default=None, metavar="N",
                   help="end the search after N expansions (reason: search limit)")
    g.add_argument("--time-limit", type=float, default=None, metavar="S",
                   help="end the search after S seconds (reason: search limit; IDA* 10 s)")


def _distance(text: str) -> tuple[float, bool]:
    """A tolerance: (value, in metres)."""
    metres = text.endswith("m")
    try:
        v = float(text[:-1] if metres else text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected a distance in cells or metres (0.3m), got {text!r}") from None
    if not (v >= 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"a tolerance is >= 0, got {text!r}")
    return v, metres


def options_from_args(args: argparse.Namespace, base: PlanOptions | None = None,
                      cell_size: float | None = None) -> PlanOptions:
    """PlanOptions from parsed arguments, over ``base`` for the ones not given."""
    fields = dict((base or PlanOptions()).__dict__)
    for name in ("algorithm", "heuristic", "weight", "d1", "d2", "diagonal",
                 "corner_correction", "inflation", "objective", "nearest", "max_expansions",
                 "time_limit"):
        v = getattr(args, name, None)
        if v is not None:
            fields[name] = v
    tolerance = getattr(args, "tolerance", None)
    if tolerance is not None:
        value, metres = tolerance
        if metres and not cell_size:
            raise ValueError("a tolerance in metres needs a cell size: use a .json map or --cell-size")
        fields["tolerance"] = value / cell_size if metres else value
    if cell_size:
        fields["cell_size"] = cell_size
    radius_m = getattr(args, "inflate_m", None)
    if radius_m is not None:
        if not cell_size:
            raise ValueError("--inflate-m needs a cell size: use a .json map or --cell-size")
        fields["inflation"] = radius_m / cell_size
    return PlanOptions(**fields)


def _map_query(args: argparse.Namespace):
    """The map of args.map and its query: --start and --goal, else the map's; None (the error
    printed) when either is missing."""
    from ..maps.loader import load_any
    doc = load_any(args.map)
    goals = args.goal if isinstance(args.goal, list) else [args.goal] if args.goal else []
    start, goals = args.start or doc.start, goals or ([doc.goal] if doc.goal else [])
    if start is None or not goals:
        print("error: give --start X,Y and --goal X,Y (this map has none)", file=sys.stderr)
        return None
    return doc, start, goals


def _timeout_ok(args: argparse.Namespace) -> bool:
    """--timeout is a finite number of seconds > 0; else the error is printed."""
    if args.timeout > 0 and math.isfinite(args.timeout):
        return True
    print("error: --timeout takes seconds > 0", file=sys.stderr)
    return False


def cmd_plan(args: argparse.Namespace) -> int:
    query = _map_query(args)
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
        from ..link.send import no_path_text
        print(f"result     no path: {no_path_text(result, loaded.cell_size)}")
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


def cmd_bench(args: argparse.Namespace) -> int:
    from ..maps.movingai import load_map, load_scenarios, matches_optimal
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


def _address(text: str) -> tuple[str, int]:
    from ..link.protocol import parse_address
    try:
        return parse_address(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected HOST[:PORT], got {text!r}") from None


def cmd_sim(args: argparse.Namespace) -> int:
    import signal

    from ..app.app import run_app

    def on_term(signum, frame):
        raise SystemExit(128 + signum)  # unwind, so the map is saved and robot-sim stopped
    signal.signal(signal.SIGTERM, on_term)
    sim = None
    address = args.robot
    map_path, untitled = args.map, False
    if map_path is None:  # the bundled default: opened from the package, never saved over
        from ..maps.bundled import bundled_map
        map_path, untitled = str(bundled_map()), True
    advert = None
    if args.robot_sim:
        world = _world_doc(map_path)
        sim, port = _start_robot_sim(args.robot_sim, world=world, state_dir=args.robot_sim_state)
        address = ("127.0.0.1", port)
        advert = _advertise_robot_sim(port)
        if world is not None:
            _place_robot(port, world)
    try:
        return run_app(map_path, headless=args.headless, do_plan=args.plan, simulate=args.simulate,
                       frames=args.frames, screenshot=args.screenshot,
                       frame_stats=args.frame_stats, autosave=args.autosave and not args.no_save,
                       ask=not args.no_save, untitled=untitled, robot_address=address,
                       connect=args.connect, key=_link_key(args), lang=args.lang,
                       record=args.record, gif=args.gif,
                       gif_settings=replay.gif_settings(args) if args.gif else None)
    finally:
        if advert is not None:
            advert.close()
        if sim is not None:
            sim.terminate()
            sim.wait(5)


def _world_doc(map_path: str):
    """The map robot-sim is to know, read once for the launcher; None (and a note) if not."""
    from ..maps.loader import load_any
    try:
        return load_any(map_path)
    except MapError as e:
        print(f"robot-sim runs without walls: {e}", file=sys.stderr)
        return None


def _world_args(doc) -> list[str]:
    """robot-sim's --map for a map of any format: its grid converted to a MovingAI file."""
    import atexit
    import tempfile

    from ..maps.loader import save_any
    fd, tmp = tempfile.mkstemp(prefix="pathbot-world-", suffix=".map")
    os.close(fd)
    atexit.register(lambda: os.path.exists(tmp) and os.unlink(tmp))
    save_any(doc, tmp, "movingai")
    return ["--map", tmp, "--cell-size", repr(doc.cell_size), "--radius", repr(doc.robot.radius)]


def robot_sim_state_dir() -> Path:
    """Where the started robot-sim keeps its saved parameters, as a robot keeps them in flash:
    $XDG_STATE_HOME/pathbot/robot-sim (~/.local/state/pathbot/robot-sim)."""
    base = os.environ.get("XDG_STATE_HOME") or str(Path.home() / ".local" / "state")
    return Path(base) / "pathbot" / "robot-sim"


def _start_robot_sim(exe: str, port: int = 3333, world=None, state_dir: str | None = None):
    """Start robot-sim on 127.0.0.1 (port 3333, or any free one if taken), knowing the walls
    of the map ``world`` when one is given, keeping saveParams in ``state_dir`` (default
    robot_sim_state_dir(); "none": not kept); (process, port)."""
    import subprocess
    extra = []
    state = None if state_dir == "none" else Path(state_dir) if state_dir else robot_sim_state_dir()
    if state is not None:
        try:
            state.mkdir(parents=True, exist_ok=True)
            extra += ["--state-dir", str(state)]
        except OSError as e:
            print(f"robot-sim keeps no parameters: {state}: {e.strerror}", file=sys.stderr)
    if world is not None:
        try:
            extra += _world_args(world)
        except (MapError, OSError) as e:
            print(f"robot-sim runs without walls: {e}", file=sys.stderr)
    for p in (port, 0):
        proc = subprocess.Popen([exe, "--port", str(p), "--quiet", *extra], stdout=subprocess.PIPE,
                                text=True)
        words = proc.stdout.readline().split()
        if len(words) == 2 and words[0] == "LISTENING":
            print(f"robot-sim listening on 127.0.0.1:{words[1]}")
            return proc, int(words[1])
        proc.wait(5)
    raise OSError(f"could not start {exe}")


def _advertise_robot_sim(port: int):
    """Announce the started robot-sim over mDNS as the robot announces itself, so that the
    Find button and ``pathbot robots`` list it; None (and a note) if that cannot be done."""
    import socket

    from ..link import RobotClient
    from ..link.discovery import Advertiser
    try:
        with RobotClient("127.0.0.1", port, timeout=2.0) as c:
            fw, proto = c.version()
        return Advertiser(f"robot-sim on {socket.gethostname()}", "127.0.0.1", port, fw, proto)
    except Exception as e:  # no network, no multicast, a zeroconf error: the sim still runs
        print(f"robot-sim is not advertised over mDNS: {type(e).__name__}: {e}", file=sys.stderr)
        return None


def cmd_explore(args: argparse.Namespace) -> int:
    from ..sim.explore import Explorer
    from ..sim.rangefinder import SensorSpec
    query = _map_query(args)
    if query is None:
        return 2
    doc, start, goals = query
    goal = goals[0]
    for name, cell in (("start", start), ("goal", goal)):
        if not doc.grid.is_free(*cell):
            print(f"error: the {name} {cell[0]},{cell[1]} is not a free cell of the map", file=sys.stderr)
            return 2
    r = doc.robot
    sensor = SensorSpec(args.rays or r.sensor_rays, args.fov or r.sensor_fov,
                        args.range or r.sensor_range)
    opts = options_from_args(args, doc.options, doc.cell_size)
    if args.inflation is None and args.inflate_m is None:  # the robot's body and its clearance
        opts = PlanOptions(**{**opts.__dict__, "inflation": doc.robot.body(doc.cell_size)})
    if not args.headless and not args.robot:
        from ..app.app import run_app
        # walls painted while exploring are edits: closing asks before they are lost
        return run_app(args.map, explore=(start, goal, sensor, opts), lang=args.lang,
                       record=args.record, untitled=getattr(args, "untitled", False))
    key = _link_key(args) if args.robot else None
    rec = open_recorder(args, "explore")
    try:
        if rec is not None:
            from ..session import map_event
            rec.event("map", **map_event(doc))
        if args.robot:
            from ..link.explore import explore_on_robot
            return explore_on_robot(doc, start, goal, opts, sensor, args.robot, key, rec)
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


def _place_robot(port: int, doc) -> None:
    """Put robot-sim's robot on the map's start cell, facing +x (it starts at 0, 0)."""
    from ..link import LinkError, RobotClient
    if doc.start is None:
        return
    try:
        with RobotClient("127.0.0.1", port, timeout=2.0) as c:
            c.set_pose((doc.start[0] + 0.5) * doc.cell_size, (doc.start[1] + 0.5) * doc.cell_size, 0.0)
    except (LinkError, OSError):
        pass


def cmd_robots(args: argparse.Namespace) -> int:
    from ..link.discovery import browse
    if not _timeout_ok(args):
        return 2
    found = browse(args.timeout)
    for robot in found:
        print(robot.line())
    if not found:
        print(f"no robots found in {args.timeout:g} s", file=sys.stderr)
    return 0


def cmd_compare(args: argparse.Namespace) -> int:
    from ..app.compare import compare
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)  # out/compare.png: out/ is made
    for line in compare(args.map, args.out):
        print(line)
    print(f"wrote {args.out}")
    return 0


def cmd_figures(args: argparse.Namespace) -> int:
    from ..app.figures import FIGURES, reproduce
    folder = Path(args.folder)
    missing = [n for n in ("m05.json", "m06.json") if not (folder / n).is_file()]
    if missing:
        print(f"error: {folder}: no {' or '.join(missing)} (the thesis's maps folder, e.g. "
              "../shared/seed/maps)", file=sys.stderr)
        return 2
    for line in reproduce(folder, args.out):
        print(line)
    print(f"wrote {len(FIGURES)} panels, figures.png and table.md to {args.out}")
    return 0


def cmd_convert(args: argparse.Namespace) -> int:
    from ..maps.loader import load_any, save_any
    doc = load_any(args.input)
    if args.cell_size:
        doc.cell_size = args.cell_size
    doc.path = None
    save_any(doc, args.output, args.to)
    print(f"wrote {args.output} ({doc.grid.width}x{doc.grid.height}, "
          f"{len(doc.grid.blocked_cells())} blocked cells)")
    return 0


def _link_key(args: argparse.Namespace) -> bytes | None:
    """The key of --key-file or $PATHBOT_KEY_FILE; a bad key file exits 2 with one line."""
    from ..link.keys import KeyFileError, resolve_key
    try:
        return resolve_key(args.key_file)
    except KeyFileError as e:
        print(f"error: key file {e}", file=sys.stderr)
        raise SystemExit(2) from None


def cmd_keygen(args: argparse.Namespace) -> int:
    from ..link.keys import KeyFileError, write_key_file
    try:
        write_key_file(args.file)
    except KeyFileError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"wrote a 128-bit key to {args.file} (mode 0600)")
    return 0


def cmd_send(args: argparse.Namespace) -> int:
    from ..link.send import send_map
    if not _timeout_ok(args):
        return 2
    key = _link_key(args)
    rec = open_recorder(args, "send")
    try:
        code = send_map(args.map, args.robot, wait=args.wait, timeout=args.timeout,
                        shortcut_on=args.shortcut, key=key, recorder=rec,
                        localize=not args.no_localize)
    finally:
        if rec is not None:
            rec.close()
    if rec is not None:
        print(f"recorded {rec.lines} events to {rec.path}")
    return code


MAP_HELP = "map file, any format pathbot reads (default: the bundled m02.json)"


def _default_maps(args: argparse.Namespace) -> None:
    """Commands run without a MAP use the bundled m02.json, found from any folder."""
    if getattr(args, "map", "") is None and args.func is not cmd_sim:
        from ..maps.bundled import bundled_map
        args.map = str(bundled_map())
        args.untitled = True  # the bundled map: never saved over


FORMATS_CHOICES = ("pathbot", "thesis", "movingai", "digits", "grid", "ros", "image")
LANG_HELP = ("the window's language: en (English) or pl (Polish); default: from the locale "
             "(LC_ALL, LC_MESSAGES, LANG), else English")
KEY_HELP = ("file whose one line is the robot's link key (default: $PATHBOT_KEY_FILE; "
            "docs/SECURITY.md)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="pathbot", description=(
        "Plan paths on grid maps, simulate a robot driving them, and send them to the robot."))
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("plan", help="plan one path and print cost, expansions and time",
                       description="Plan one path on a map (.json, .map or ROS .yaml).")
    p.add_argument("map", nargs="?", help=MAP_HELP)
    p.add_argument("--start", type=_cell, help="start cell X,Y (default: the map's)")
    p.add_argument("--goal", type=_cell, action="append",
                   help="goal cell X,Y (default: the map's); several: the nearest of them")
    p.add_argument("--cell-size", type=float, help="metres per cell, for costs in metres")
    p.add_argument("--shortcut", action="store_true", help="line-of-sight waypoint shortcut")
    p.add_argument("--body", action="store_true",
                   help="plan for the robot's body, as pathbot send does: the map's robot.radius "
                        "plus robot.clearance kept off the walls and the map's edge")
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

    s = sub.add_parser("sim", help="open the editor and simulator window",
                       description="The desktop editor and simulator. Headless flags run the real "
                                   "app without a display (tests, screenshots).")
    s.add_argument("map", nargs="?", help="map file (default: the bundled m02.json, which is "
                                          "never saved over)")
    s.add_argument("--headless", action="store_true", help="no window (SDL dummy video driver)")
    s.add_argument("--plan", action="store_true", help="find the path at start")
    s.add_argument("--simulate", action="store_true", help="plan and start the robot simulation")
    s.add_argument("--frames", type=int, help="run this many frames, then quit")
    s.add_argument("--screenshot", help="save the last frame to this PNG")
    s.add_argument("--frame-stats", action="store_true", help="print frame-time median and p95")
    s.add_argument("--no-save", action="store_true",
                   help="never save on close, and do not ask (edits are discarded)")
    s.add_argument("--autosave", action="store_true",
                   help="save the edited map on close without asking (the old behaviour)")
    s.add_argument("--robot", type=_address, help="robot address for the Connect button, HOST:PORT")
    s.add_argument("--robot-sim", help="start this robot-sim binary first (its address fills the "
                                      "robot panel)")
    s.add_argument("--robot-sim-state", metavar="DIR",
                   help="where that robot-sim keeps its saved parameters (saveParams), as the robot "
                        "keeps them in flash (default ~/.local/state/pathbot/robot-sim; none: not kept)")
    s.add_argument("--connect", action="store_true", help="connect to the robot at start")
    s.add_argument("--key-file", help=KEY_HELP)
    s.add_argument("--lang", choices=tuple(LANGUAGES), help=LANG_HELP)
    add_record_option(s)
    replay.add_gif_options(s)
    s.set_defaults(func=cmd_sim)

    c = sub.add_parser("compare", help="the seed thesis's experiments in one figure",
                       description="Plan the map's query with every setting of the seed's tests "
                                   "and draw the panels side by side.")
    c.add_argument("map", nargs="?", help=MAP_HELP)
    c.add_argument("--out", required=True, help="PNG to write")
    c.set_defaults(func=cmd_compare)

    x = sub.add_parser("explore", help="drive into a map the robot does not know (D* Lite)",
                       description="The robot knows only its start and goal, treats unknown "
                                   "cells as free, senses with its range sensor as it drives and "
                                   "re-plans with D* Lite. Prints reached, distance, replans, "
                                   "median_replan_ms and collisions, one per line.")
    x.add_argument("map", nargs="?", help=MAP_HELP)
    x.add_argument("--start", type=_cell, help="start cell X,Y (default: the map's)")
    x.add_argument("--goal", type=_cell, help="goal cell X,Y (default: the map's)")
    x.add_argument("--headless", action="store_true", help="no window: run, print, exit")
    x.add_argument("--rays", type=int, help="sensor rays (default: the map's robot.sensor_rays, 31)")
    x.add_argument("--fov", type=float, help="sensor field of view, degrees (default 180)")
    x.add_argument("--range", type=float, help="sensor reach, metres (default 1.0)")
    x.add_argument("--robot", type=_address, help="explore with robot-sim at HOST:PORT "
                                                 "(started with --map): its simScan senses")
    x.add_argument("--key-file", help=KEY_HELP)
    x.add_argument("--lang", choices=tuple(LANGUAGES), help=LANG_HELP)
    add_record_option(x)
    add_planner_options(x)
    x.set_defaults(func=cmd_explore)

    r = sub.add_parser("robots", help="list the robots on the network (mDNS)",
                       description="Browse _pathbot._tcp over mDNS and print each robot's name, "
                                   "address, port and versions; exit 0 even when none answer.")
    r.add_argument("--timeout", type=float, default=3.0, help="seconds to listen (default 3)")
    r.set_defaults(func=cmd_robots)

    f = sub.add_parser("figures", help="reproduce the thesis's chapter 6 planner figures",
                       description="Plan Figs 6.17-6.24 on the thesis's map05 and map06 with its "
                                   "settings; write one PNG panel each, figures.png and table.md.")
    f.add_argument("folder", nargs="?", default="../shared/seed/maps",
                   help="the thesis's maps folder (default ../shared/seed/maps)")
    f.add_argument("--out", default="out/figures", help="folder to write (default out/figures)")
    f.set_defaults(func=cmd_figures)

    v = sub.add_parser("convert", help="convert maps between every format pathbot reads",
                       description="The input's format is read from its content. The output's "
                                   "comes from --to, else its extension: .json (pathbot), "
                                   ".map (MovingAI), .txt (thesis digit grid), .yaml (ROS "
                                   "map_server, with a .pgm beside it), .png/.bmp (image).")
    v.add_argument("input")
    v.add_argument("output")
    v.add_argument("--to", choices=FORMATS_CHOICES,
                   help="output format; 'thesis' writes the thesis app's JSON and digit grid")
    v.add_argument("--cell-size", type=float, help="metres per cell for the output")
    v.set_defaults(func=cmd_convert)

    d = sub.add_parser("send", help="plan a map and send the path to the robot",
                       description="Plan with the map's settings, send the path, start; with "
                                   "--wait, poll until the robot arrives.")
    d.add_argument("map", nargs="?", help=MAP_HELP)
    d.add_argument("--robot", type=_address, default=("127.0.0.1", 3333), help="HOST:PORT")
    d.add_argument("--wait", action="store_true", help="wait for arrival; exit 0 only on arrival")
    d.add_argument("--timeout", type=float, default=120.0,
                   help="seconds for all of it: connecting, upload and --wait (default 120)")
    d.add_argument("--key-file", help=KEY_HELP)
    d.add_argument("--shortcut", action="store_true", help="line-of-sight shortcut waypoints")
    d.add_argument("--no-localize", action="store_true",
                   help="with --wait, do not match the lidar's scans to the map (odometry alone)")
    add_record_option(d)
    d.set_defaults(func=cmd_send)
    k = sub.add_parser("keygen", help="write a new random link key (128 bits) to a key file",
                       description="Write 32 random hex digits (128 bits) to FILE with mode 0600, "
                                   "for robot-sim --key-file, the robot's Kconfig and the clients' "
                                   "--key-file (docs/SECURITY.md). Never writes over a file.")
    k.add_argument("file")
    k.set_defaults(func=cmd_keygen)
    replay.add_parser(sub)
    plot.add_parser(sub)
    generate.add_parsers(sub)
    calibrate.add_parser(sub)
    localize.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``pathbot`` console script."""
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    args = build_parser().parse_args(argv)
    _default_maps(args)
    try:
        return args.func(args)
    except (MapError, LogError) as e:
        print(e, file=sys.stderr)  # one line: "file: reason"
        return 2
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2

