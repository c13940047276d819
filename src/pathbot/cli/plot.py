"""``pathbot plot FILE -o OUT.png``: a session log's wheels, trail, cross-track and battery.

Draw a session log with matplotlib: the wheel speeds against their setpoints, the trail
against the path on the map, the cross-track error and the battery over time.
"""

from __future__ import annotations

import argparse

from .args import command


def add_parser(sub) -> None:
    p = command(sub, "plot", "plot a session log to a PNG (needs the plot extra)", __doc__)
    p.add_argument("log", help="session log written with --record")
    p.add_argument("-o", "--out", required=True, help="PNG to write")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..session import read_log
    from ..session.timeline import Timeline
    try:
        from ..session.plot import plot_session
    except ImportError as e:
        raise OSError(f"pathbot plot needs matplotlib ({e.name}): "
                      "pip install 'pathbot[plot]'") from None
    fig = plot_session(Timeline(read_log(args.log)))
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out} ({len(fig.axes)} panels)")
    return 0
