"""Command lines and reply parsers of the robot protocol (docs/PROTOCOL.md)."""

from __future__ import annotations

import ipaddress
import math

DEFAULT_PORT = 3333


def parse_address(text: str) -> tuple[str, int]:
    """``HOST[:PORT]``, ``[IPV6]:PORT`` or a bare IPv6 literal to (host, port); the host
    defaults to 127.0.0.1, the port to 3333."""
    text = text.strip()
    if any(not c.isprintable() or c.isspace() for c in text):
        raise ValueError(f"bad address {safe_text(text)!r}")
    if text.startswith("["):
        host, sep, rest = text[1:].partition("]")
        if not sep or not _is_ipv6(host) or (rest and not rest.startswith(":")):
            raise ValueError(f"bad address {text!r}: expected [IPV6]:PORT")
        return host, _port(rest[1:], text) if rest else DEFAULT_PORT
    if text.count(":") > 1:
        if not _is_ipv6(text):
            raise ValueError(f"bad address {text!r}: write an IPv6 address as [IPV6]:PORT")
        return text, DEFAULT_PORT
    host, sep, port = text.rpartition(":")
    if not sep:
        return text or "127.0.0.1", DEFAULT_PORT
    return host or "127.0.0.1", _port(port, text)


def format_address(host: str, port: int) -> str:
    """The inverse of parse_address: IPv6 literals get brackets."""
    return f"[{host}]:{port}" if ":" in host else f"{host}:{port}"


def _is_ipv6(host: str) -> bool:
    try:
        return ipaddress.ip_address(host.split("%", 1)[0]).version == 6
    except ValueError:
        return False


def _port(text: str, whole: str) -> int:
    if not text.isascii() or not text.isdigit() or not 0 < int(text) < 65536:
        raise ValueError(f"bad port in {whole!r}")
    return int(text)


def safe_text(text: str) -> str:
    """``text`` with control characters escaped (\\xNN, \\uNNNN), safe to print to a terminal."""
    out = []
    for c in text:
        o = ord(c)
        if c == "\\" or c.isprintable():
            out.append(c)
        elif o < 0x100:
            out.append(f"\\x{o:02x}")
        else:
            out.append(f"\\u{o:04x}" if o < 0x10000 else f"\\U{o:08x}")
    return "".join(out)


MANUAL_COMMANDS = ("forward", "backwards", "turnLeft", "turnRight", "noMovment")


def number(v: float) -> str:
    """A finite number as the protocol writes it."""
    if not math.isfinite(v):
        raise ValueError(f"not a finite number: {v!r}")
    return f"{v:.6f}"


def parse_floats(reply: str, count: int) -> tuple[float, ...]:
    """``count`` finite numbers; ValueError (with the reply, escaped) for anything else."""
    parts = reply.split()
    if len(parts) != count:
        raise ValueError(f"expected {count} numbers, got {safe_text(reply)[:80]!r}")
    try:
        out = tuple(float(p) for p in parts)
    except ValueError:
        raise ValueError(f"expected {count} numbers, got {safe_text(reply)[:80]!r}") from None
    if not all(math.isfinite(v) for v in out):
        raise ValueError(f"expected {count} finite numbers, got {safe_text(reply)[:80]!r}")
    return out


def parse_status(reply: str) -> dict[str, str]:
    """``key=value key=value`` to a dict."""
    out = {}
    for part in reply.split():
        if "=" not in part:
            raise ValueError(f"bad status field {part!r} in {reply!r}")
        k, v = part.split("=", 1)
        out[k] = v
    return out


def parse_leds(reply: str) -> tuple[list[tuple[int, int, int]], str]:
    """``RRGGBB RRGGBB RRGGBB PATTERN`` to three (r, g, b) and the pattern."""
    parts = reply.split()
    if len(parts) != 4 or not all(len(p) == 6 for p in parts[:3]):
        raise ValueError(f"expected three RRGGBB colours and a pattern, got {reply!r}")
    try:
        colours = [(int(p[0:2], 16), int(p[2:4], 16), int(p[4:6], 16)) for p in parts[:3]]
    except ValueError:
        raise ValueError(f"bad colour in {reply!r}") from None
    return colours, parts[3]


def path_commands(points: list[tuple[float, float]]) -> list[str]:
    """``path clear``, one ``path add X Y`` per waypoint (metres)."""
    return ["path clear"] + [f"path add {number(x)} {number(y)}" for x, y in points]


def start_heading(points: list[tuple[float, float]]) -> float:
    """Heading of the first segment, from +x towards +y (the map frame, y down)."""
    if len(points) < 2:
        return 0.0
    (x0, y0), (x1, y1) = points[0], points[1]
    return math.atan2(y1 - y0, x1 - x0)


WORLD_CHUNK = 200  # hex digits a simMapRow line carries (800 cells; lines are <= 256 bytes)


def world_commands(walls: list[list[bool]], cell_size: float, radius: float) -> list[str]:
    """robot-sim's simMapBegin, simMapRow and simMapEnd lines for a grid of wall flags
    (rows top to bottom): four cells a hex digit, the leftmost in the high bit."""
    height = len(walls)
    width = len(walls[0]) if height else 0
    out = [f"simMapBegin {width} {height} {number(cell_size)} {number(radius)}"]
    for y, row in enumerate(walls):
        digits = []
        for x in range(0, width, 4):
            quad = list(row[x:x + 4]) + [False] * (4 - len(row[x:x + 4]))
            digits.append("0123456789abcdef"[quad[0] << 3 | quad[1] << 2 | quad[2] << 1 | quad[3]])
        text = "".join(digits)
        for i in range(0, len(text), WORLD_CHUNK):
            out.append(f"simMapRow {y} {4 * i} {text[i:i + WORLD_CHUNK]}")
    out.append("simMapEnd")
    return out
