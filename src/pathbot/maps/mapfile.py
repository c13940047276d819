"""The project's map format: a JSON file (``map`` and ``robot`` sections) beside a text grid."""

from __future__ import annotations

import json
import math
from dataclasses import asdict
from pathlib import Path
from typing import Any

from ..files import quote, read_companion, save_with_companions, sha256
from ..planning import Grid, PlanOptions
from .costs import format_costs, parse_costs
from .doc import DEFAULT_CLEARANCE, MapDoc, RobotParams
from .errors import MapError
from .reading import check_size, child_path, decode, parse_json, read_bytes, read_text, real_parent

WALL, FREE = "#", "."


def _finite(v: float) -> bool:
    """A finite number that a float holds (a 400-digit integer does not)."""
    try:
        return math.isfinite(v) and abs(v) < 1e300
    except OverflowError:
        return False


def _line_of(text: str, key: str) -> int | None:
    """First line (1-based) on which ``"key"`` appears, for error messages."""
    needle = f'"{key}"'
    for n, line in enumerate(text.splitlines(), 1):
        if needle in line:
            return n
    return None


class _Fields:
    """Typed access to a JSON object, with errors that name the file and line."""

    def __init__(self, path: Path, text: str, section: str, obj: Any) -> None:
        self.path, self.text, self.section = path, text, section
        if not isinstance(obj, dict):
            raise MapError(path, f"section {quote(section)} must be an object", _line_of(text, section))
        self.obj = obj

    def err(self, key: str, msg: str) -> MapError:
        return MapError(self.path, f"{self.section}.{key}: {msg}", _line_of(self.text, key))

    def number(self, key: str, default: float | None = None, positive: bool = False) -> float:
        if key not in self.obj:
            if default is None:
                raise MapError(self.path, f"{self.section}.{key} is missing",
                               _line_of(self.text, self.section))
            return default
        v = self.obj[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not _finite(v):
            raise self.err(key, f"expected a number, got {quote(json.dumps(v))}")
        if v < 0 or (positive and v == 0):
            raise self.err(key, f"must be {'positive' if positive else '>= 0'}, got {v}")
        return float(v)

    def cell(self, key: str) -> tuple[int, int] | None:
        v = self.obj.get(key)
        if v is None:
            return None
        if (not isinstance(v, list) or len(v) != 2
                or not all(isinstance(c, int) and not isinstance(c, bool) for c in v)):
            raise self.err(key, f"expected [x, y] whole numbers, got {quote(json.dumps(v))}")
        return v[0], v[1]

    def string(self, key: str, default: str | None = None) -> str:
        v = self.obj.get(key, default)
        if not isinstance(v, str):
            raise self.err(key, f"expected a string, got {quote(json.dumps(v))}")
        return v

    def flag(self, key: str, default: bool) -> bool:
        v = self.obj.get(key, default)
        if not isinstance(v, bool):
            raise self.err(key, f"expected true or false, got {quote(json.dumps(v))}")
        return v


def parse_grid_text(text: str, path: str | Path) -> Grid:
    """A text grid: one line a row, ``.`` free and ``#`` wall; every row the same length."""
    rows = text.splitlines()
    while rows and not rows[-1].strip():
        rows.pop()
    if not rows:
        raise MapError(path, "grid file is empty", 1)
    width = len(rows[0])
    if width == 0:
        raise MapError(path, "first row is empty", 1)
    check_size(path, width, len(rows), 1)
    grid = Grid(width, len(rows))
    for y, row in enumerate(rows):
        if len(row) != width:
            raise MapError(path, f"row has {len(row)} cells, expected {width} like row 1", y + 1)
        for x, ch in enumerate(row):
            if ch == WALL:
                grid.set_blocked(x, y)
            elif ch != FREE:
                raise MapError(path, f"unknown cell character {quote(ch)} at column {x + 1} "
                                     f"(use '{FREE}' free, '{WALL}' wall)", y + 1)
    return grid


def load_json_map(path: str | Path, text: str | None = None, data: object = None) -> MapDoc:
    """Read a project map (JSON + grid text); every problem is a MapError. ``text`` and
    ``data``: the file's text and JSON when the caller has already read them."""
    path = Path(path)
    if text is None:
        text = read_text(path)
        data = parse_json(path, text)
    if not isinstance(data, dict):
        raise MapError(path, "top level must be an object with 'map' and 'robot'", 1)
    if "map" not in data:
        raise MapError(path, "no 'map' section", 1)
    m = _Fields(path, text, "map", data["map"])
    r = _Fields(path, text, "robot", data.get("robot", {}))
    grid_name = m.string("grid")
    grid_path = child_path(path, grid_name, "map.grid")
    grid = parse_grid_text(decode(read_companion(grid_path, m.obj.get("grid_sha256"), read_bytes), grid_path),
                           grid_path)
    cost_name = m.obj.get("costs")
    if cost_name is not None:
        cost_name = m.string("costs")
        cost_path = child_path(path, cost_name, "map.costs")
        parse_costs(decode(read_companion(cost_path, m.obj.get("costs_sha256"), read_bytes), cost_path), grid,
                    cost_path)
    doc = MapDoc(grid=grid, cell_size=m.number("cell_size", 0.1, positive=True),
                 tile_size=_tile_size(m),
                 start=m.cell("start"), goal=m.cell("goal"), path=path, grid_name=grid_name)
    for key in ("start", "goal"):
        cell = getattr(doc, key)
        if cell is not None and not grid.in_bounds(*cell):
            raise m.err(key, f"{list(cell)} is off the {grid.width}x{grid.height} grid")
        if cell is not None and not grid.is_free(*cell):
            raise m.err(key, f"{list(cell)} is on a wall")
    doc.robot = RobotParams(speed=r.number("speed", 2.0), radius=r.number("radius", 0.0),
                            tolerance=r.number("tolerance", 0.3),
                            max_speed=r.number("max_speed", 0.5, positive=True),
                            clearance=_clearance(r),
                            **_sensor(r))
    doc.options = _planner_options(path, text, data.get("planner", {}), doc)
    return doc


def _clearance(r: _Fields) -> float:
    v = r.number("clearance", DEFAULT_CLEARANCE)
    if v > 100:
        raise r.err("clearance", f"must be at most 100 m, got {v:g}")
    return v


def _sensor(r: _Fields) -> dict:
    rays = r.number("sensor_rays", 31, positive=True)
    fov = r.number("sensor_fov", 180.0, positive=True)
    reach = r.number("sensor_range", 1.0, positive=True)
    if rays != int(rays) or rays > 3600:
        raise r.err("sensor_rays", f"must be a whole number 1..3600, got {rays:g}")
    if fov > 360:
        raise r.err("sensor_fov", f"must be at most 360 degrees, got {fov:g}")
    if reach > 1e5:
        raise r.err("sensor_range", f"must be at most 100000 m, got {reach:g}")
    return {"sensor_rays": int(rays), "sensor_fov": fov, "sensor_range": reach}


def _tile_size(m: _Fields) -> int:
    v = m.number("tile_size", 20, positive=True)
    if v > 400:
        raise m.err("tile_size", f"must be at most 400 pixels, got {v:g}")
    return max(1, int(v))


def _planner_options(path: Path, text: str, obj: Any, doc: MapDoc) -> PlanOptions:
    p = _Fields(path, text, "planner", obj)
    inflate = p.flag("inflate", False)
    try:
        return PlanOptions(algorithm=p.string("algorithm", "astar"),
                           objective=p.string("objective", "length"),
                           heuristic=p.string("heuristic", "octile"),
                           weight=p.number("weight", 1.0), diagonal=p.flag("diagonal", True),
                           corner_correction=p.flag("corner_correction", True),
                           inflation=doc.robot.radius / doc.cell_size if inflate else 0.0)
    except ValueError as e:
        raise MapError(path, f"planner: {e}", _line_of(text, "planner")) from None


def map_json(doc: MapDoc, grid_name: str, grid_sha: str | None = None,
             costs: tuple[str, str] | None = None) -> str:
    """The JSON text of a map document (``grid_sha256``: the grid file it was saved with;
    ``costs``: the cost layer's file name and checksum)."""
    o = doc.options
    data = {
        "map": {"grid": grid_name, "cell_size": doc.cell_size, "tile_size": doc.tile_size,
                "start": list(doc.start) if doc.start else None,
                "goal": list(doc.goal) if doc.goal else None},
        "robot": asdict(doc.robot),
        "planner": {"algorithm": o.algorithm, "objective": o.objective, "heuristic": o.heuristic,
                    "weight": o.weight,
                    "diagonal": o.diagonal, "corner_correction": o.corner_correction,
                    "inflate": o.inflation > 0},
    }
    if grid_sha:
        data["map"]["grid_sha256"] = grid_sha
    if costs:
        data["map"]["costs"], data["map"]["costs_sha256"] = costs
    return json.dumps(data, indent=2) + "\n"


def save_json_map(doc: MapDoc, path: str | Path) -> None:
    """Write the JSON and its grid text so that a kill at any instant leaves the old map or
    the new one (pathbot.files)."""
    path = Path(path)
    same = doc.path is not None and doc.source == "pathbot" and doc.path.resolve() == path.resolve()
    grid_name = doc.grid_name if same and doc.grid_name else path.with_suffix(".txt").name
    grid = ("\n".join(doc.grid.to_rows(WALL, FREE)) + "\n").encode("ascii")
    companions = [(real_parent(path) / grid_name, grid)]
    costs = None
    if doc.grid.weighted:  # the cost layer is committed with the grid, in one crash-safe save
        cost_name = Path(grid_name).with_suffix(".costs.txt").name
        layer = format_costs(doc.grid).encode("ascii")
        companions.append((real_parent(path) / cost_name, layer))
        costs = (cost_name, sha256(layer))
    text = map_json(doc, grid_name, sha256(grid), costs).encode("utf-8")
    save_with_companions(path, text, companions)
    doc.path, doc.grid_name, doc.source, doc.original = path, grid_name, "pathbot", None
