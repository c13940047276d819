"""The one error type of every map reader."""

from __future__ import annotations

import re
from pathlib import Path

from ..files import may_be_secret, printable


class MapError(Exception):
    """A map file that cannot be read: names the file, the line (when known) and what is wrong.

    The message is one line: the path and reason have their control characters escaped."""

    def __init__(self, path: str | Path, message: str, line: int | None = None) -> None:
        self.path = str(path)
        self.line = line
        if may_be_secret(path):  # what a key file holds is never shown
            message = re.sub(r"'[^']*'", "'…'", message)
        self.message = printable(message, 400)
        shown = printable(self.path, 300)
        where = f"{shown}:{line}" if line is not None else shown
        super().__init__(f"{where}: {self.message}")
