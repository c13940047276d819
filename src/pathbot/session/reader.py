"""Reads a session log back, with one clear error (file and line) for anything malformed.

It reads line by line, each line and the whole log with a bound, and checks every event
against the schema (``schema.py``) as it goes. A log cut mid-line (a crash, a kill) reads up
to its last whole line."""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..maps.errors import MapError
from .events import map_grid
from .recorder import FORMAT, VERSION
from .schema import problem

MAX_LOG_BYTES = 1024 * 1024 * 1024  # past this a log is refused
MAX_LINE_BYTES = 64 * 1024 * 1024   # one event (a 5000x5000 map is 25 MB)
MAX_T = 1e9                         # seconds: 31 years of recording


class LogError(Exception):
    """A session log that cannot be read: one line naming the file, the line and the reason."""

    def __init__(self, path: str | Path, message: str, line: int | None = None) -> None:
        where = f"{path}:{line}" if line is not None else str(path)
        super().__init__(f"{where}: {message}")


@dataclass
class Session:
    """The events of one log, in order, and whether its last line was cut."""

    path: Path
    header: dict[str, Any]
    events: list[dict[str, Any]] = field(default_factory=list)
    truncated: bool = False

    @property
    def duration(self) -> float:
        return self.events[-1]["t"] if self.events else 0.0

    def of(self, kind: str) -> list[dict[str, Any]]:
        return [e for e in self.events if e["kind"] == kind]


def _open_regular(path: Path):
    """Open without blocking on a FIFO; refuse anything but a regular file (pathbot.files)."""
    from ..files import InputError, open_input
    try:
        f = open_input(path)
    except InputError as e:
        raise LogError(path, e.reason) from None
    if os.fstat(f.fileno()).st_size > MAX_LOG_BYTES:
        f.close()
        raise LogError(path, f"larger than {MAX_LOG_BYTES >> 20} MiB")
    return f


def _parse(path: Path, number: int, raw: bytes) -> dict[str, Any]:
    try:
        event = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise LogError(path, "not UTF-8 text", number) from None
    except (json.JSONDecodeError, RecursionError) as e:
        raise LogError(path, f"bad JSON: {getattr(e, 'msg', 'nested too deeply')}", number) from None
    except ValueError:  # a number of more digits than Python converts
        raise LogError(path, "bad JSON: a number too long", number) from None
    if not isinstance(event, dict):
        raise LogError(path, "an event is a JSON object", number)
    t, kind = event.get("t"), event.get("kind")
    if not isinstance(t, (int, float)) or isinstance(t, bool) or not math.isfinite(t) or not 0 <= t <= MAX_T:
        raise LogError(path, f"'t' must be seconds 0..{MAX_T:g}", number)
    if not isinstance(kind, str):
        raise LogError(path, "'kind' must be a string", number)
    return event


def _check_fields(path: Path, number: int, event: dict[str, Any]) -> None:
    why = problem(event)
    if why is not None:
        raise LogError(path, why, number)


def _check_header(path: Path, event: dict[str, Any]) -> None:
    if event["kind"] != "header" or event.get("format") != FORMAT:
        raise LogError(path, "not a pathbot session log (no header line)", 1)
    version = event.get("version")
    if not isinstance(version, int) or version < 1:
        raise LogError(path, "header: bad version", 1)
    if version > VERSION:
        raise LogError(path, f"written by a newer pathbot (log version {version}, this reads "
                             f"{VERSION})", 1)


def _check_map(path: Path, number: int, e: dict[str, Any]) -> None:
    w, h, rows = e["width"], e["height"], e["rows"]
    if not (0 < w <= 5000 and 0 < h <= 5000) or len(rows) != h:
        raise LogError(path, f"map event: {len(rows)} rows for a {w}x{h} map", number)
    if not all(isinstance(r, str) and len(r) == w and set(r) <= {".", "#"} for r in rows):
        raise LogError(path, f"map event: every row is {w} of '.' and '#'", number)
    if not (math.isfinite(e["cell_size"]) and e["cell_size"] > 0):
        raise LogError(path, "map event: cell_size must be > 0", number)
    costs = e.get("costs")
    if costs is not None:
        if not (isinstance(costs, list) and all(isinstance(r, str) for r in costs)):
            raise LogError(path, "map event: costs must be rows of numbers", number)
        try:
            map_grid(e, str(path))
        except MapError as err:
            raise LogError(path, f"map event: costs row {err.line}: {err.message}", number) from None


def read_log(path: str | Path) -> Session:
    """Every event of a session log; LogError for a malformed one (its line number)."""
    path = Path(path)
    session: Session | None = None
    last_t, total, number = 0.0, 0, 0
    with _open_regular(path) as f:
        while raw := f.readline(MAX_LINE_BYTES + 1):
            number += 1
            total += len(raw)
            if total > MAX_LOG_BYTES:
                raise LogError(path, f"larger than {MAX_LOG_BYTES >> 20} MiB")
            whole = raw.endswith(b"\n")
            if not whole and len(raw) > MAX_LINE_BYTES:
                raise LogError(path, f"line longer than {MAX_LINE_BYTES >> 20} MiB", number)
            if not raw.strip():
                continue
            try:
                session, last_t = _take(path, number, _parse(path, number, raw), session, last_t)
            except LogError:
                if whole or session is None:
                    raise
                session.truncated = True  # the line being written when it was cut: dropped
    if session is None:
        raise LogError(path, "empty: not a pathbot session log")
    return session


def _take(path: Path, number: int, event: dict[str, Any], session: Session | None,
          last_t: float) -> tuple[Session, float]:
    """Add one parsed event to the session (the header starts it)."""
    if session is None:
        _check_header(path, event)
        return Session(path, event), event["t"]
    if event["t"] < last_t:
        raise LogError(path, f"time goes back ({event['t']} after {last_t})", number)
    _check_fields(path, number, event)
    if event["kind"] == "map":
        _check_map(path, number, event)
    session.events.append(event)
    return session, event["t"]
