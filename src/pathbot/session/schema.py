"""What each event of a session log may hold (docs/SESSION_LOG.md), with types and ranges.

The reader checks every event against it as it reads, so the commands that use a log
(replay, plot, the GIF) never meet a field of the wrong type or a number out of range: a
field that is missing is None, and anything else is refused with ``FILE:LINE: reason``."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

MAX_COORD = 1e6        # metres (or cells) from the map's origin: a pose or a point
MAX_COUNT = 10 ** 12   # counts and ids
MAX_TEXT = 100_000     # characters of one text field
MAX_ITEMS = 5_000_000  # items of one list (points, cells, rows)
MAX_MAP_SIDE = 5000    # cells; the map loader's MAX_CELLS is 5000 x 5000

Check = Callable[[Any], str | None]  # None if the value is good, else what it must be


def number(low: float = -MAX_COORD, high: float = MAX_COORD) -> Check:
    """A finite number in [low, high] (not a bool)."""
    def check(v: Any) -> str | None:
        ok = isinstance(v, (int, float)) and not isinstance(v, bool)
        if ok and (not math.isfinite(v) or not low <= v <= high):
            ok = False
        return None if ok else f"a number in {low:g}..{high:g}"
    return check


def whole(low: int = 0, high: int = MAX_COUNT) -> Check:
    """A whole number in [low, high] (not a bool)."""
    def check(v: Any) -> str | None:
        ok = isinstance(v, int) and not isinstance(v, bool) and low <= v <= high
        return None if ok else f"a whole number in {low}..{high}"
    return check


def text(v: Any) -> str | None:
    return None if isinstance(v, str) and len(v) <= MAX_TEXT else f"text of at most {MAX_TEXT} characters"


def flag(v: Any) -> str | None:
    return None if isinstance(v, bool) else "true or false"


def anything(v: Any) -> str | None:
    return None


def mapping(v: Any) -> str | None:
    return None if isinstance(v, dict) else "an object"


def list_of(item: Check, what: str, length: int | None = None) -> Check:
    """A list of items that each pass ``item`` (of exactly ``length`` items, if given)."""
    desc = f"a list of {length} {what}" if length is not None else f"a list of {what}"

    def check(v: Any) -> str | None:
        if not isinstance(v, list) or len(v) > MAX_ITEMS or (length is not None and len(v) != length):
            return desc
        return desc if any(item(x) is not None for x in v) else None
    return check


def nullable(check: Check) -> Check:
    """``check``, or null."""
    return lambda v: None if v is None else check(v)


COORD = number()
POINT = list_of(number(), "numbers", 2)
POSE = list_of(number(), "numbers", 3)
CELL = list_of(whole(0, MAX_MAP_SIDE), "cell coordinates", 2)
POINTS = list_of(POINT, "[x, y] points")
CELLS = list_of(CELL, "[x, y] cells")
ROWS = list_of(text, "rows of text")

# kind -> field -> (check, required). Fields not named are kept as they are and used by no one.
SCHEMA: dict[str, dict[str, tuple[Check, bool]]] = {
    "map": {"width": (whole(1, MAX_MAP_SIDE), True), "height": (whole(1, MAX_MAP_SIDE), True),
            "cell_size": (number(1e-6, 1000), True), "rows": (ROWS, True),
            "costs": (nullable(ROWS), False), "start": (nullable(CELL), False),
            "goal": (nullable(CELL), False), "robot": (nullable(mapping), False),
            "name": (nullable(text), False)},
    "plan": {"found": (flag, True), "waypoints": (CELLS, True), "metres": (POINTS, True),
             "path": (nullable(CELLS), False), "explored": (nullable(CELLS), False),
             "cost": (nullable(number(0, 1e15)), False), "cost_m": (nullable(number(0, 1e15)), False),
             "expanded": (nullable(whole()), False), "ms": (nullable(number(0, 1e12)), False),
             "algorithm": (nullable(text), False), "admissible": (nullable(flag), False),
             "reason": (nullable(text), False), "note": (nullable(text), False),
             "options": (nullable(mapping), False)},
    "sent": {"metres": (POINTS, True)},
    "command": {"line": (text, True), "reply": (nullable(text), False),
                "error": (nullable(text), False), "ms": (nullable(number(0, 1e12)), False)},
    "telemetry": {**{k: (nullable(COORD), False) for k in (
                      "x", "y", "theta", "left", "right", "set_left", "set_right", "battery",
                      "battery_percent")},
                  "state": (nullable(text), False), "mode": (nullable(text), False),
                  "reason": (nullable(text), False), "battery_level": (nullable(text), False),
                  "collisions": (nullable(whole()), False), "wp": (nullable(whole()), False),
                  "wps": (nullable(whole()), False), "true": (nullable(POSE), False),
                  "leds": (nullable(list_of(text, "colours", 3)), False),
                  "pattern": (nullable(text), False)},
    "disc": {"x": (COORD, True), "y": (COORD, True), "theta": (nullable(COORD), False),
             "arrived": (nullable(flag), False)},
    "explore": {"x": (COORD, True), "y": (COORD, True), "cell": (nullable(CELL), False),
                "walls": (nullable(CELLS), False), "path": (nullable(CELLS), False),
                "replans": (nullable(whole()), False), "collisions": (nullable(whole()), False),
                "reached": (nullable(flag), False), "done": (nullable(flag), False),
                "reason": (nullable(text), False)},
    "scan": {"stamp_us": (whole(0, 2 ** 63), True),
             "ranges_mm": (list_of(whole(0, 100_000), "millimetres", 360), True),
             "seq": (nullable(whole(0, 2 ** 63)), False), "raw": (nullable(POSE), False)},
    "estimate": {"x": (COORD, True), "y": (COORD, True), "theta": (COORD, True), "status": (text, True),
                 "sd_xy": (nullable(number(0, MAX_COORD)), False),
                 "sd_theta": (nullable(number(0, MAX_COORD)), False),
                 "fit": (nullable(number(0, 1)), False), "particles": (nullable(whole()), False),
                 "stamp_us": (nullable(whole(0, 2 ** 63)), False),
                 "returns": (nullable(whole()), False)},
    "status": {"text": (nullable(text), False), "error": (nullable(flag), False)},
    "end": {"events": (nullable(whole()), False)},
}


def problem(event: dict[str, Any]) -> str | None:
    """What is wrong with an event of a known kind (None if nothing); its missing optional
    fields are set to None, so that every reader may index them."""
    fields = SCHEMA.get(event["kind"])
    if fields is None:
        return None  # a kind this version does not know: kept, and ignored
    for name, (check, required) in fields.items():
        if name not in event:
            if required:
                return f"{event['kind']} event: '{name}' missing"
            event[name] = None
            continue
        why = check(event[name])
        if why is not None:
            return f"{event['kind']} event: '{name}' must be {why}"
    return None
