"""MovingAI grid benchmark files: ``.map`` grids and ``.scen`` scenario lists."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..files import atomic_write, quote
from ..planning.grid import Grid
from .costs import SWAMP_COST, WATER_COST
from .errors import MapError
from .reading import check_size, read_text

FREE = set(".GS")
BLOCKED = set("@OTW")


@dataclass(frozen=True)
class Scenario:
    """One line of a ``.scen`` file."""

    index: int
    bucket: int
    map_name: str
    width: int
    height: int
    start: tuple[int, int]
    goal: tuple[int, int]
    optimal: float
    optimal_text: str


def _read_lines(path: Path) -> list[str]:
    return read_text(path, "ascii").splitlines()


def parse_map(text_lines: list[str], path: str | Path = "<map>", terrain: bool = False) -> Grid:
    """Parse the lines of a MovingAI ``.map`` file into a Grid. By the benchmark's rules
    (what its scenarios' optimal lengths assume) swamp ``S`` is free and water ``W`` a wall;
    with ``terrain`` they are costs instead: S costs SWAMP_COST, W WATER_COST (maps/costs.py)."""
    header: dict[str, str] = {}
    i = 0
    while i < len(text_lines):
        line = text_lines[i].strip()
        i += 1
        if line == "map":
            break
        parts = line.split()
        if len(parts) != 2 or i > 16:
            raise MapError(path, f"expected a 'key value' header line, got {quote(line)}", i)
        header[parts[0]] = parts[1]
    else:
        raise MapError(path, "no 'map' line: not a MovingAI map", len(text_lines) or None)
    try:
        width, height = int(header["width"]), int(header["height"])
    except KeyError as e:
        raise MapError(path, f"header lacks {quote(e.args[0])}", 1) from None
    except ValueError:
        raise MapError(path, "width and height must be whole numbers", 1) from None
    check_size(path, width, height, 1)
    rows = text_lines[i:i + height]
    if len(rows) < height:
        raise MapError(path, f"expected {height} rows, found {len(rows)}", len(text_lines))
    for y, row in enumerate(rows):  # every row checked before the grid is allocated
        if len(row.rstrip("\r\n")) != width:
            raise MapError(path, f"row has {len(row.rstrip())} cells, expected {width}", i + y + 1)
    grid = Grid(width, height)
    slow = {"S": SWAMP_COST, "W": WATER_COST} if terrain else {}
    for y, row in enumerate(rows):
        for x, ch in enumerate(row.rstrip("\r\n")):
            if ch in slow:
                grid.set_cost(x, y, slow[ch])
            elif ch in BLOCKED:
                grid.set_blocked(x, y)
            elif ch not in FREE:
                raise MapError(path, f"unknown cell character {quote(ch)} at column {x + 1}", i + y + 1)
    return grid


def load_map(path: str | Path) -> Grid:
    """Read a MovingAI ``.map`` file."""
    path = Path(path)
    return parse_map(_read_lines(path), path)


def format_map(grid: Grid) -> str:
    """MovingAI ``.map`` text for a grid (``.`` free, ``@`` blocked; on a weighted grid a
    cost of WATER_COST or more is ``W``, of SWAMP_COST or more ``S``)."""
    rows = grid.to_rows(wall="@", free=".")
    if grid.weighted:
        rows = ["".join(_terrain(ch, grid.cost(x, y)) for x, ch in enumerate(row))
                for y, row in enumerate(rows)]
    body = "\n".join(rows)
    return f"type octile\nheight {grid.height}\nwidth {grid.width}\nmap\n{body}\n"


def _terrain(ch: str, cost: int) -> str:
    if ch != ".":
        return ch
    return "W" if cost >= WATER_COST else "S" if cost >= SWAMP_COST else "."


def save_map(grid: Grid, path: str | Path) -> None:
    """Write a MovingAI ``.map`` file atomically."""
    atomic_write(Path(path), format_map(grid).encode("ascii"))


def load_scenarios(path: str | Path) -> list[Scenario]:
    """Read a MovingAI ``.scen`` file (version 1 header, tab-separated lines)."""
    path = Path(path)
    out = []
    for n, line in enumerate(_read_lines(path), 1):
        line = line.strip()
        if not line or line.lower().startswith("version"):
            continue
        parts = line.split()
        if len(parts) != 9:
            raise MapError(path, f"expected 9 fields, got {len(parts)}", n)
        try:
            b, w, h, sx, sy, gx, gy = (int(p) for p in (parts[0], *parts[2:8]))
            opt = float(parts[8])
        except ValueError:
            raise MapError(path, "fields must be numbers", n) from None
        out.append(Scenario(len(out), b, parts[1], w, h, (sx, sy), (gx, gy), opt, parts[8]))
    return out


def matches_optimal(cost: float | None, scen: Scenario) -> bool:
    """Within 1e-6 relative, or half a unit of the file's last printed digit."""
    if cost is None:
        return False
    text = scen.optimal_text
    decimals = len(text.split(".", 1)[1]) if "." in text else 0
    tol = max(1e-6 * abs(scen.optimal), 0.5 * 10.0 ** -decimals)
    return abs(cost - scen.optimal) <= tol
