"""The thesis app's map JSON (docs/MAP_FORMAT.md, "Thesis maps"): ``pixelsPerCm``, a ``map``
section naming a digit grid (``txtFile``) or a bitmap (``bmpFile``), a ``robot`` section in
pixels. Read into a MapDoc, and written back with every key the file had."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path
from typing import Any

from ..files import quote, read_companion, save_with_companions, sha256
from ..planning import PlanOptions
from .digits import format_digits, parse_digits
from .doc import MapDoc, RobotParams
from .errors import MapError
from .mapfile import _Fields, _line_of
from .reading import child_path, decode, read_bytes, real_parent

CHECKSUM_KEY = "pathbotGridSha256"  # map section: the grid a pathbot save wrote (pathbot.files)

THESIS_FPS = 60  # the thesis app moved its disc once a frame, at 60 frames a second
MAX_GAIN = 120.0


def is_thesis_json(data: Any) -> bool:
    """A thesis map has ``pixelsPerCm`` or names its grid with txtFile/bmpFile."""
    if not isinstance(data, dict):
        return False
    m = data.get("map")
    return "pixelsPerCm" in data or (isinstance(m, dict) and ("txtFile" in m or "bmpFile" in m))


def grid_candidates(json_path: Path, name: str) -> list[Path]:
    """Where the thesis app found ``txtFile`` (relative to the folder that holds ``maps/``,
    its working folder), then the JSON's own folder."""
    child_path(json_path, name, "map.txtFile")
    p = Path(name)
    if p.is_absolute():
        return [p]
    folder = real_parent(json_path)
    return [folder.parent / p, folder / p, folder / p.name]


def gain_from_thesis(k: float) -> float:
    """The thesis's per-frame step fraction k (pos += k * error, 60 times a second) as a
    P gain in 1/s: 60 * -ln(1 - k); k >= 1 jumps to the waypoint, taken as MAX_GAIN."""
    if k <= 0:
        return 0.0
    if k >= 1:
        return MAX_GAIN
    return min(MAX_GAIN, -THESIS_FPS * math.log1p(-k))


def gain_to_thesis(gain: float) -> float:
    return 1.0 - math.exp(-gain / THESIS_FPS) if gain < MAX_GAIN else 1.0


def load_thesis_map(path: Path, text: str, data: dict) -> MapDoc:
    """A thesis map JSON already parsed from ``text``."""
    top = _Fields(path, text, "top level", data)
    ppcm = top.number("pixelsPerCm", positive=True)
    m = _Fields(path, text, "map", data.get("map"))
    tx, ty = m.number("tileSizeX", positive=True), m.number("tileSizeY", positive=True)
    if tx != ty:
        raise m.err("tileSizeY", f"tiles must be square: tileSizeX is {tx:g} cm, tileSizeY {ty:g} cm")
    r = _Fields(path, text, "robot", data.get("robot", {}))
    grid, start, goal, grid_path, source = _thesis_grid(path, text, m)
    size = (int(m.number("sizeX", grid.width)), int(m.number("sizeY", grid.height)))
    if size != (grid.width, grid.height):
        raise m.err("sizeX", f"says {size[0]}x{size[1]}, but {grid_path.name} is "
                             f"{grid.width}x{grid.height}")
    cell = tx / 100.0
    radius_px = r.number("radius", 0.0)
    # The thesis format has no clearance: its maps are 0.5-1.4 m across, where the odometry
    # drifts millimetres, and its cells (1-10 cm) leave no room for more than the radius.
    robot = RobotParams(speed=gain_from_thesis(r.number("maxSpeedX", 0.2)),
                        radius=radius_px / ppcm / 100.0, clearance=0.0)
    doc = MapDoc(grid=grid, start=start, goal=goal, cell_size=cell,
                 tile_size=max(1, min(400, round(ppcm * tx))), robot=robot, path=path,
                 grid_name=str(grid_path), source="thesis", original=copy.deepcopy(data))
    doc.options = PlanOptions(algorithm="astar", heuristic="euclidean")
    if source == "image":
        doc.grid_name = None
    return doc


def _thesis_grid(path: Path, text: str, m: _Fields):
    if "txtFile" in m.obj:
        name = m.string("txtFile")
        candidates = grid_candidates(path, name)
        grid_path = next((c for c in candidates if c.is_file()), None)
        if grid_path is None:
            raise MapError(path, f"map.txtFile {quote(name, 120)} not found (looked in "
                                 f"{', '.join(str(c.parent) for c in candidates[:2])})",
                           _line_of(text, "txtFile"))
        data = read_companion(grid_path, m.obj.get(CHECKSUM_KEY), read_bytes)
        grid, start, goal = parse_digits(decode(data, grid_path), grid_path)
        return grid, start, goal, grid_path, "digits"
    if "bmpFile" in m.obj:
        from .image import load_image
        name = m.string("bmpFile")
        candidates = grid_candidates(path, name)
        grid_path = next((c for c in candidates if c.is_file()), candidates[0])
        return load_image(grid_path), None, None, grid_path, "image"
    raise MapError(path, "map section names neither txtFile nor bmpFile", _line_of(text, "map"))


def thesis_json(doc: MapDoc, txt_file: str) -> dict:
    """The thesis JSON for ``doc``: its original keys, with the ones pathbot knows updated."""
    data = copy.deepcopy(doc.original) if doc.original else {
        "name": doc.path.stem if doc.path else "map", "pixelsPerCm": 5,
        "map": {}, "robot": {"radius": 0, "maxSpeedX": 0.2, "maxSpeedY": 0.2}}
    ppcm = data.get("pixelsPerCm", 5)
    m = data.setdefault("map", {})
    tile_cm = doc.cell_size * 100.0
    m.update(sizeX=doc.grid.width, sizeY=doc.grid.height, txtFile=txt_file,
             tileSizeX=_plain(tile_cm), tileSizeY=_plain(tile_cm))
    r = data.setdefault("robot", {})
    r["radius"] = _plain(doc.robot.radius * 100.0 * ppcm)
    k = _plain(round(gain_to_thesis(doc.robot.speed), 4))
    if abs(gain_from_thesis(r.get("maxSpeedX", -1)) - doc.robot.speed) > 1e-6:
        r["maxSpeedX"] = r["maxSpeedY"] = k
    return data


def _plain(v: float) -> float | int:
    return int(v) if float(v).is_integer() else round(v, 6)


def save_thesis_map(doc: MapDoc, path: str | Path) -> None:
    """Write a thesis map (its JSON and digit grid), crash-safe."""
    path = Path(path)
    grid_path, txt_file = _thesis_grid_target(doc, path)
    data = thesis_json(doc, txt_file)
    grid = format_digits(doc.grid, doc.start, doc.goal).encode("ascii")
    data["map"][CHECKSUM_KEY] = sha256(grid)
    text = json.dumps(data, indent=4, ensure_ascii=False) + "\n"
    grid_path.parent.mkdir(parents=True, exist_ok=True)
    save_with_companions(path, text.encode("utf-8"), [(grid_path, grid)])
    doc.path, doc.grid_name, doc.source = path, str(grid_path), "thesis"
    doc.original = data


def _thesis_grid_target(doc: MapDoc, path: Path) -> tuple[Path, str]:
    """Where the digit grid goes and the txtFile that names it."""
    same = doc.path is not None and doc.path.resolve() == path.resolve()
    if same and doc.source == "thesis" and doc.grid_name and doc.original:
        name = doc.original.get("map", {}).get("txtFile")
        if isinstance(name, str):
            return Path(doc.grid_name), name
    folder = real_parent(path)
    if folder.name == "maps":  # the thesis layout: maps/NAME.json, maps/data/NAME.map
        return folder / "data" / f"{path.stem}.map", f"maps/data/{path.stem}.map"
    return folder / f"{path.stem}.map", f"{path.stem}.map"
