"""``pathbot sim``: the editor and simulator window, with a local robot-sim to Connect to."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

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
        return run_window(map_path, headless=args.headless, do_plan=args.plan, simulate=args.simulate,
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


def run_window(map_path: str | None, headless: bool = False, do_plan: bool = False,
            simulate: bool = False, frames: int | None = None, screenshot: str | None = None,
            frame_stats: bool = False, autosave: bool = False, ask: bool = True,
            robot_address: tuple[str, int] | None = None, connect: bool = False,
            key: bytes | None = None, explore=None, untitled: bool = False,
            lang: str | None = None, record: str | None = None, gif: str | None = None,
            gif_settings=None) -> int:
    """Open the window on ``map_path`` and run it (``pathbot sim``, and ``pathbot explore``
without a robot); the exit code: 0, 1 if an autosave failed, 2 without a window."""
    import pygame

    from ..app.app import App
    if headless:
        os.environ["SDL_VIDEODRIVER"] = "dummy"
        os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    try:
        app = App(map_path, save_on_close=autosave, robot_address=robot_address, key=key,
                  ask_on_close=ask, lang=lang, record=record, gif=gif, gif_settings=gif_settings)
        if untitled:  # the bundled map: a copy to edit, saved only with Save as
            app.document.doc.path = None
    except pygame.error as e:
        print(f"error: cannot open a window ({e}); without a display use --headless "
              "or run under xvfb-run", file=sys.stderr)
        return 2
    if not headless and pygame.display.get_driver() in ("offscreen", "dummy"):
        print("note: no display: the window runs but cannot be seen (SDL chose its "
              f"'{pygame.display.get_driver()}' driver). Run it on a desktop, or under Xvfb "
              "(xvfb-run -s '-screen 0 1400x900x24' make run) and look with a VNC viewer or "
              "`import -window root shot.png`", file=sys.stderr)
    doc = app.document.doc
    try:
        if connect:
            app.robot_panel.toggle_connect()
        if explore is not None:
            app.explore.start(app.document.doc, *explore)
        if app.document.load_error is not None:
            print(f"error: {app.status}", file=sys.stderr)  # and the window says it too
        elif doc.start is not None and doc.goal is not None and explore is None:
            app.plans.open_plan()
        elif explore is None:  # a MovingAI map: the status says how to set them
            app.set_status("no_markers", path=Path(map_path).name if map_path else "")  # plan at start-up
        if simulate:
            app.drive.start()
        if headless and frames is None:
            frames = 1
        app.run(frames)
        if screenshot:
            Path(screenshot).parent.mkdir(parents=True, exist_ok=True)
            app.screenshot(screenshot)
        if frame_stats:
            med, p95 = app.pacer.stats()
            print(f"frames {len(app.pacer.frame_times)}  median {med:.2f} ms  p95 {p95:.2f} ms")
        result = app.plans.result
        if result is not None and result.found:
            print(f"plan: {result.summary(app.document.doc.cell_size)}")
        if simulate:
            print(f"robot: {'arrived' if app.robot.arrived else 'driving'} at "
                  f"{app.robot.x:.2f},{app.robot.y:.2f} cells")
        print(f"status: {app.status}")
    finally:
        recording = app.session.recording.rec
        saved = app.close()
        if recording is not None:
            print(f"recorded {recording.lines} events to {recording.path}")
        if "gif_written" in app.status_line.log or "gif_failed" in app.status_line.log:
            print(f"gif: {app.status}")
    return 0 if saved else 1
