"""Reading map files: bounded (through ``pathbot.files``), decoded, parsed, and their
declared sizes and named files checked before anything is allocated or opened. Every
failure is a MapError naming the file."""

from __future__ import annotations

from pathlib import Path

from ..files import InputError, is_key_file, read_input
from .errors import MapError

# Limits that keep a hostile file from eating memory: no map file is read past
# MAX_FILE_BYTES, and no grid larger than MAX_CELLS is allocated.
MAX_FILE_BYTES = 64 * 1024 * 1024
MAX_CELLS = 25_000_000  # 5000 x 5000


def read_bytes(path: str | Path, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of a map file, at most ``limit``; any failure is a MapError (a FIFO, a
    device or a folder too, at once: ``pathbot.files``)."""
    if is_key_file(path):
        raise MapError(path, "is the link key file, not a map")
    try:
        return read_input(path, limit)
    except InputError as e:
        reason = e.reason
        if reason == "is a directory":
            reason = "is a directory, not a map file"
        elif reason.startswith("larger than"):
            reason += ": not a map this tool reads"
        raise MapError(path, reason) from None


def read_text(path: str | Path, encoding: str = "utf-8") -> str:
    """The text of a map file; any failure (missing, a folder, undecodable) is a MapError."""
    return decode(read_bytes(path), path, encoding)


def decode(data: bytes, path: str | Path, encoding: str = "utf-8") -> str:
    """Bytes read from ``path`` as text, or a MapError saying where decoding failed."""
    try:
        return data.decode(encoding)
    except UnicodeDecodeError as e:
        raise MapError(path, f"not {encoding.upper()} text (byte {e.start})") from None


def parse_json(path: str | Path, text: str):
    """JSON from a map file's text; bad or too deeply nested JSON is a MapError."""
    import json
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise MapError(path, f"bad JSON: {e.msg}", e.lineno) from None
    except RecursionError:
        raise MapError(path, "bad JSON: nested too deeply") from None
    except ValueError:  # a number of more digits than Python converts (4300)
        raise MapError(path, "bad JSON: a number with too many digits") from None


def check_size(path: str | Path, width: int, height: int, line: int | None = None) -> None:
    """Refuse a declared size before anything of that size is allocated."""
    if width < 1 or height < 1:
        raise MapError(path, f"bad size {width}x{height}", line)
    if width * height > MAX_CELLS:
        raise MapError(path, f"{width}x{height} is more than {MAX_CELLS:,} cells", line)


def child_path(path: Path, name: str, key: str) -> Path:
    """A file named inside a map file (its grid or image), checked before it is opened."""
    if "\0" in name:
        raise MapError(path, f"{key}: the file name holds a NUL byte")
    if not name.strip():
        raise MapError(path, f"{key}: empty file name")
    return real_parent(path) / name


def real_parent(path: Path) -> Path:
    """The folder a map file's relative names start from: a symlink's target's folder."""
    import os
    # absolute, so that a name relative to the map's parent folder (the thesis's txtFile,
    # "maps/data/map02.map") resolves from a map opened as "m02.json" in its own folder
    return Path(os.path.realpath(path) if path.is_symlink() else os.path.abspath(path)).parent
