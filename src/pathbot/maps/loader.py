"""One loader for every map format, chosen by the file's content, and one saver."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

from ..files import atomic_write
from ..planning import PlanOptions
from .digits import format_digits, looks_like_digits, parse_digits
from .doc import MapDoc
from .errors import MapError
from .image import image_bytes, image_kind, load_image
from .mapfile import load_json_map, parse_grid_text, save_json_map
from .movingai import format_map, parse_map
from .reading import decode, parse_json, read_bytes

SNIFF = 4096


def detect(path: Path, head: bytes) -> str:
    """The format of a map file from its first bytes; the extension only breaks ties."""
    if image_kind(head):
        return "image"
    text = head.lstrip(b"\xef\xbb\xbf \t\r\n")
    if text.startswith((b"{", b"[")) or path.suffix.lower() == ".json":
        return "json"  # a .json file holding only "1" is broken JSON, not a 1x1 digit grid
    first = text.split(b"\n", 1)[0].strip().lower()
    if first.split(b" ", 1)[0] in (b"type", b"height", b"width"):
        return "movingai"
    if first.startswith((b"image:", b"resolution:")) or b"\nimage:" in text:
        return "ros"
    if first[:2] in (b"p2", b"p5"):
        return "pgm"
    sample = text.decode("ascii", "replace")
    if looks_like_digits(sample):
        return "digits"
    if sample and set(sample) <= set(".#\r\n"):
        return "grid"
    if path.suffix.lower() == ".map":
        return "movingai"  # let the MovingAI reader say what is wrong
    raise MapError(path, "not a map format pathbot reads (pathbot or thesis JSON, MovingAI "
                         ".map, thesis digit grid, ROS .yaml, PNG or BMP)")


def load_any(path: str | Path) -> MapDoc:
    """Read any map pathbot knows; every problem is a one-line MapError naming the file. Its
    planner options carry its cell size (for the time objective's drive model)."""
    doc = _load(Path(path))
    doc.options = replace(doc.options, cell_size=doc.cell_size)
    return doc


def _load(path: Path) -> MapDoc:
    data = read_bytes(path)
    kind = detect(path, data[:SNIFF])
    if kind == "json":
        return _load_json(path, data)
    if kind == "image":
        return MapDoc(grid=load_image(path), path=path, source="image")
    if kind in ("ros", "pgm"):
        return _load_ros(path, kind)
    text = decode(data, path)
    if kind == "movingai":
        return MapDoc(grid=parse_map(text.splitlines(), path, terrain=True), path=path, source="movingai")
    if kind == "digits":
        grid, start, goal = parse_digits(text, path)
        # a thesis digit grid plans as the thesis's JSON maps do: A* with the Euclidean heuristic
        return MapDoc(grid=grid, start=start, goal=goal, path=path, source="digits",
                      options=PlanOptions(algorithm="astar", heuristic="euclidean"))
    return MapDoc(grid=parse_grid_text(text, path), path=path, source="grid")


def _load_json(path: Path, data: bytes) -> MapDoc:
    from .thesis import is_thesis_json, load_thesis_map
    text = decode(data, path)
    parsed = parse_json(path, text)  # once: both JSON readers take it
    if is_thesis_json(parsed):
        return load_thesis_map(path, text, parsed)
    return load_json_map(path, text, parsed)


def _load_ros(path: Path, kind: str) -> MapDoc:
    from .rosmap import load_ros_map, read_pgm
    if kind == "pgm":
        from ..planning import Grid
        w, h, maxval, pixels = read_pgm(path)
        grid = Grid(w, h)
        for i, v in enumerate(pixels):
            if v * 2 < maxval:
                grid.set_blocked(i % w, i // w)
        return MapDoc(grid=grid, path=path, source="ros")
    grid, resolution = load_ros_map(path)
    return MapDoc(grid=grid, cell_size=resolution, path=path, source="ros")


@dataclass(frozen=True)
class Format:
    """A format pathbot writes: its name (``convert --to``), the file endings that choose
    it, how a map is saved in it, and whether it keeps a map's cell costs."""

    name: str
    extensions: tuple[str, ...]
    save: Callable[[MapDoc, Path], None]
    keeps_costs: Callable[[set[int]], bool] = lambda used: False


def _save_text(text: Callable[[MapDoc], str]) -> Callable[[MapDoc, Path], None]:
    return lambda doc, path: atomic_write(path, text(doc).encode("ascii"))


def _save_thesis(doc: MapDoc, path: Path) -> None:
    from .thesis import save_thesis_map
    save_thesis_map(doc, path)


def _save_image(doc: MapDoc, path: Path) -> None:
    ext = path.suffix.lower().lstrip(".")
    atomic_write(path, image_bytes(doc.grid, ext if ext in ("png", "bmp") else "png"))


def _save_ros(doc: MapDoc, path: Path) -> None:
    from .rosmap import save_ros_map
    save_ros_map(doc.grid, doc.cell_size, path)


def _movingai_costs(used: set[int]) -> bool:
    from .costs import SWAMP_COST, WATER_COST
    return used <= {1, SWAMP_COST, WATER_COST}


def _ros_costs(used: set[int]) -> bool:
    from .rosmap import grey_round_trips
    return all(grey_round_trips(c) for c in used)


# every format pathbot writes, one record each: save_any, the extensions and the CLI read it
FORMATS = {f.name: f for f in (
    Format("pathbot", (".json",), save_json_map, lambda used: True),
    Format("thesis", (), _save_thesis),
    Format("movingai", (".map",), _save_text(lambda d: format_map(d.grid)), _movingai_costs),
    Format("digits", (".txt",), _save_text(lambda d: format_digits(d.grid, d.start, d.goal))),
    Format("grid", (), _save_text(lambda d: "\n".join(d.grid.to_rows()) + "\n")),
    Format("ros", (".yaml", ".yml"), _save_ros, _ros_costs),
    Format("image", (".png", ".bmp"), _save_image),
)}
BY_EXTENSION = {ext: f.name for f in FORMATS.values() for ext in f.extensions}


def output_format(doc: MapDoc, path: Path, fmt: str | None) -> str:
    """The format a save writes: ``fmt``, else the map's own when saved over itself, else
    the one the extension names."""
    if fmt:
        if fmt not in FORMATS:
            raise MapError(path, f"unknown format {fmt!r}; use one of {', '.join(FORMATS)}")
        return fmt
    same = doc.path is not None and Path(doc.path).resolve() == path.resolve()
    if same and doc.source in FORMATS:
        return doc.source
    ext = path.suffix.lower()
    if ext not in BY_EXTENSION:
        raise MapError(path, f"unknown map format {ext or '(no extension)'!r}; use one of "
                             f"{', '.join(sorted(BY_EXTENSION))} or --to FORMAT")
    return BY_EXTENSION[ext]


def keeps_costs(grid, kind: str) -> bool:
    """Whether a map of ``kind`` written and read again has the same cell costs."""
    used = {grid.cost(x, y) for y in range(grid.height) for x in range(grid.width)
            if grid.is_free(x, y)}
    return FORMATS[kind].keeps_costs(used)


def save_any(doc: MapDoc, path: str | Path, fmt: str | None = None) -> None:
    """Write ``doc`` to ``path`` (see output_format), crash-safe."""
    path = Path(path)
    folder = path.parent
    if not folder.is_dir():
        raise MapError(path, f"no folder {folder}: create it first" if not folder.exists()
                       else f"{folder} is not a folder")
    kind = output_format(doc, path, fmt)
    if doc.grid.weighted and not keeps_costs(doc.grid, kind):
        raise MapError(path, f"the {kind} format cannot hold this map's cell costs: save it as .json "
                             "(or .yaml for costs up to 99) to keep them")
    FORMATS[kind].save(doc, path)
