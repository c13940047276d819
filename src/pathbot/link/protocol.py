"""Command lines and reply parsers of the robot protocol (docs/PROTOCOL.md)."""

from __future__ import annotations

import math

DEFAULT_PORT = 3333


def parse_address(text: str) -> tuple[str, int]:
    """``HOST[:PORT]`` to (host, port); the host defaults to 127.0.0.1, the port to 3333."""
    host, sep, port = text.rpartition(":")
    if not sep:
        return text or "127.0.0.1", DEFAULT_PORT
    if not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f"bad port in {text!r}")
    return host or "127.0.0.1", int(port)


MANUAL_COMMANDS = ("forward", "backwards", "turnLeft", "turnRight", "noMovment")


def number(v: float) -> str:
    """A finite number as the protocol writes it."""
    if not math.isfinite(v):
        raise ValueError(f"not a finite number: {v!r}")
    return f"{v:.6f}"


def parse_floats(reply: str, count: int) -> tuple[float, ...]:
    parts = reply.split()
    if len(parts) != count:
        raise ValueError(f"expected {count} numbers, got {reply!r}")
    return tuple(float(p) for p in parts)


def parse_status(reply: str) -> dict[str, str]:
    """``key=value key=value`` to a dict."""
    out = {}
    for part in reply.split():
        if "=" not in part:
            raise ValueError(f"bad status field {part!r} in {reply!r}")
        k, v = part.split("=", 1)
        out[k] = v
    return out


def path_commands(points: list[tuple[float, float]]) -> list[str]:
    """``path clear``, one ``path add X Y`` per waypoint (metres)."""
    return ["path clear"] + [f"path add {number(x)} {number(y)}" for x, y in points]


def start_heading(points: list[tuple[float, float]]) -> float:
    """Heading of the first segment, from +x towards +y (the map frame, y down)."""
    if len(points) < 2:
        return 0.0
    (x0, y0), (x1, y1) = points[0], points[1]
    return math.atan2(y1 - y0, x1 - x0)
