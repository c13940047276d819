"""``pathbot replay FILE``: a session log in the window, as a summary, or as a GIF.

Open the window on a session log: a timeline slider, play/pause, speed and step. --headless
prints a summary, one 'key value' a line; --gif renders the log to a GIF.
"""

from __future__ import annotations

import argparse
import sys

from .args import command


def add_parser(sub) -> None:
    r = command(sub, "replay", "replay a session log (pathbot sim/send/explore --record)", __doc__)
    r.add_argument("log", help="session log written with --record")
    r.add_argument("--headless", action="store_true",
                   help="no window: print duration, distance, arrived, collisions, "
                        "xtrack_max and faults")
    r.add_argument("--speed", type=float, default=1.0, help="playback speed, 0.25 to 16 (default 1)")
    add_gif_options(r)
    r.add_argument("--lang", help="the window's language (en or pl)")
    r.set_defaults(func=run)


def add_gif_options(p: argparse.ArgumentParser) -> None:
    """The GIF options of ``sim`` and ``replay``."""
    g = p.add_argument_group("GIF")
    g.add_argument("--gif", metavar="OUT.gif", help="write an animated GIF of the window")
    g.add_argument("--gif-fps", type=float, default=10.0, help="GIF frames a second (default 10)")
    g.add_argument("--gif-width", type=int, default=480,
                   help="GIF width in pixels; the height follows (default 480)")
    g.add_argument("--gif-max-mb", type=float, default=8.0,
                   help="largest GIF file in MB: frames are dropped, then scaled, to fit "
                        "(default 8)")
    g.add_argument("--gif-view", choices=("map", "window"), default="map",
                   help="record the map view only (default) or the whole window")


def gif_settings(args: argparse.Namespace):
    """The GifSettings of the GIF options; ValueError for a bad one."""
    from ..app.gif import GifSettings
    return GifSettings(fps=args.gif_fps, width=args.gif_width, max_mb=args.gif_max_mb,
                       view=args.gif_view)


def run(args: argparse.Namespace) -> int:
    from ..session import read_log
    from ..session.summary import summarize
    from ..session.timeline import Timeline
    if not 0.25 <= args.speed <= 16:
        print("error: --speed takes 0.25 to 16", file=sys.stderr)
        return 2
    timeline = Timeline(read_log(args.log))
    if args.headless and not args.gif:
        for key, value in summarize(timeline):
            print(f"{key} {value}")
        return 0
    from ..app.replay import run_replay
    gif = gif_settings(args) if args.gif else None
    return run_replay(timeline, speed=args.speed, gif_path=args.gif, gif=gif,
                      headless=args.headless, lang=args.lang)
