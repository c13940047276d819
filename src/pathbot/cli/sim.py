"""``pathbot sim``: the editor and simulator window, with a local robot-sim to Connect to."""

from __future__ import annotations

import argparse

from ..app.lang import LANGUAGES
from ..link.robot_sim import advertise_robot_sim, place_robot, start_robot_sim, world_doc
from . import replay
from .args import KEY_HELP, LANG_HELP, address, link_key
from .record import add_record_option


def add_parser(sub) -> None:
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
    s.add_argument("--robot", type=address, help="robot address for the Connect button, HOST:PORT")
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
    s.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import signal

    from ..app.app import run_app

    def on_term(signum, frame):
        raise SystemExit(128 + signum)  # unwind, so the map is saved and robot-sim stopped
    signal.signal(signal.SIGTERM, on_term)
    sim = None
    robot_address = args.robot
    map_path, untitled = args.map, False
    if map_path is None:  # the bundled default: opened from the package, never saved over
        from ..maps.bundled import bundled_map
        map_path, untitled = str(bundled_map()), True
    advert = None
    if args.robot_sim:
        world = world_doc(map_path)
        sim, port = start_robot_sim(args.robot_sim, world=world, state_dir=args.robot_sim_state)
        robot_address = ("127.0.0.1", port)
        advert = advertise_robot_sim(port)
        if world is not None:
            place_robot(port, world)
    try:
        return run_app(map_path, headless=args.headless, do_plan=args.plan, simulate=args.simulate,
                       frames=args.frames, screenshot=args.screenshot,
                       frame_stats=args.frame_stats, autosave=args.autosave and not args.no_save,
                       ask=not args.no_save, untitled=untitled, robot_address=robot_address,
                       connect=args.connect, key=link_key(args), lang=args.lang,
                       record=args.record, gif=args.gif,
                       gif_settings=replay.gif_settings(args) if args.gif else None)
    finally:
        if advert is not None:
            advert.close()
        if sim is not None:
            sim.terminate()
            sim.wait(5)
