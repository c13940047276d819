"""Writes a session log: JSON Lines, one event a line, flushed as it goes."""

from __future__ import annotations

import json
import math
import os
import threading
import time
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from .. import __version__

FORMAT = "pathbot-session"
VERSION = 1


def _finite(value: Any) -> Any:
    """JSON has no NaN or infinity: such numbers are written as null."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    return value


class Recorder:
    """One log file; ``event(kind, **fields)`` appends a line stamped with monotonic seconds
    since the recording began. Thread-safe (the link worker records from its thread)."""

    def __init__(self, path: str | Path, tool: str, clock=time.monotonic) -> None:
        self.path = Path(path)
        self._clock = clock
        self._t0 = clock()
        self._lock = threading.Lock()
        self._file = open(self.path, "w", encoding="utf-8", newline="\n")  # noqa: SIM115
        self.lines = 0
        self.event("header", format=FORMAT, version=VERSION, tool=tool, pathbot=__version__,
                   created=datetime.now(UTC).isoformat(timespec="seconds"))

    @property
    def closed(self) -> bool:
        return self._file.closed

    def elapsed(self) -> float:
        return self._clock() - self._t0

    def event(self, kind: str, **fields: Any) -> None:
        """Append one event and flush it to the OS, so that a kill keeps every whole line."""
        with self._lock:
            if self._file.closed:
                return
            record = {"t": round(self.elapsed(), 6), "kind": kind, **_finite(fields)}
            self._file.write(json.dumps(record, separators=(",", ":")) + "\n")
            self._file.flush()
            self.lines += 1

    def command(self, line: str, reply: str | None, error: str | None, seconds: float) -> None:
        """A request to the robot and its reply (or why there was none); the tap of RobotClient."""
        if line.startswith("auth "):  # nothing derived from the key goes into a log
            line = "auth <nonce> <tag>"
            if reply is not None and reply.startswith("ok "):
                reply = "ok <proof>"
        if line == "getScan" and reply is not None:  # the turn itself is its own scan event
            reply = f"<scan {reply.split(' ', 1)[0]}>"
        self.event("command", line=line, reply=reply, error=error, ms=round(seconds * 1000, 3))

    def close(self, **summary: Any) -> None:
        """Write the ``end`` event and close; later events are ignored."""
        if self._file.closed:
            return
        self.event("end", **summary)
        with self._lock:
            self._file.flush()
            try:
                os.fsync(self._file.fileno())
            except OSError:
                pass
            self._file.close()

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
