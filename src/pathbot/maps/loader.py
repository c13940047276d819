"""One loader for every map format, chosen by file extension."""

from __future__ import annotations

from pathlib import Path

from .errors import MapError
from .mapfile import MapDoc, load_json_map, save_json_map
from .movingai import load_map, save_map

FORMATS = (".json", ".map", ".yaml", ".yml")


def load_any(path: str | Path) -> MapDoc:
    """Read a ``.json`` project map, a MovingAI ``.map`` or a ROS ``.yaml`` map."""
    path = Path(path)
    ext = path.suffix.lower()
    if ext == ".json":
        return load_json_map(path)
    if ext == ".map":
        return MapDoc(grid=load_map(path), path=path)
    if ext in (".yaml", ".yml"):
        from .rosmap import load_ros_map
        grid, resolution = load_ros_map(path)
        return MapDoc(grid=grid, cell_size=resolution, path=path)
    raise MapError(path, f"unknown map format {ext or '(no extension)'!r}; "
                         f"use one of {', '.join(FORMATS)}")


def save_any(doc: MapDoc, path: str | Path) -> None:
    """Write ``doc`` in the format named by the extension of ``path``."""
    path = Path(path)
    ext = path.suffix.lower()
    if ext == ".json":
        save_json_map(doc, path)
    elif ext == ".map":
        save_map(doc.grid, path)
    elif ext in (".yaml", ".yml"):
        from .rosmap import save_ros_map
        save_ros_map(doc.grid, doc.cell_size, path)
    else:
        raise MapError(path, f"unknown map format {ext or '(no extension)'!r}; "
                             f"use one of {', '.join(FORMATS)}")
