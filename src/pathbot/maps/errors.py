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
