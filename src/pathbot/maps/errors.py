"""The one error type of every map reader."""

from __future__ import annotations

from pathlib import Path


class MapError(Exception):
    """A map file that cannot be read: names the file, the line (when known) and what is wrong."""

    def __init__(self, path: str | Path, message: str, line: int | None = None) -> None:
        self.path = str(path)
        self.line = line
        self.message = message
        where = f"{self.path}:{line}" if line is not None else self.path
        super().__init__(f"{where}: {message}")


def read_text(path: str | Path, encoding: str = "utf-8") -> str:
    """The text of a map file; any failure (missing, a folder, undecodable) is a MapError."""
    path = Path(path)
    try:
        return path.read_bytes().decode(encoding)
    except FileNotFoundError:
        raise MapError(path, "file not found") from None
    except IsADirectoryError:
        raise MapError(path, "is a directory, not a map file") from None
    except UnicodeDecodeError as e:
        raise MapError(path, f"not {encoding.upper()} text (byte {e.start})") from None
    except OSError as e:
        raise MapError(path, e.strerror or str(e)) from None
