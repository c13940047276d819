"""``--record FILE`` of ``pathbot sim``, ``send`` and ``explore``: a session log."""

from __future__ import annotations

import argparse

RECORD_HELP = ("write a session log to FILE as it goes (JSON Lines: the map, plans, commands, "
               "telemetry; docs/SESSION_LOG.md); replay it with pathbot replay FILE")


def add_record_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--record", metavar="FILE", help=RECORD_HELP)


def open_recorder(args: argparse.Namespace, tool: str):
    """The Recorder of --record, or None; a file that cannot be written raises OSError."""
    path = getattr(args, "record", None)
    if not path:
        return None
    from ..session import Recorder
    try:
        return Recorder(path, tool)
    except OSError as e:
        raise OSError(f"--record {path}: {e.strerror or e}") from None
