"""The thesis's grid text: one row a line, one digit a cell: 1 free, 2 wall, 3 start, 4 goal
(5, the path, reads as free). Spaces are ignored, as the thesis's loader ignored them."""

from __future__ import annotations

from pathlib import Path

from ..files import quote
from ..planning import Grid
from .errors import MapError
from .reading import check_size

FREE, WALL, START, GOAL, PATH = "1", "2", "3", "4", "5"
DIGITS = frozenset("12345")


def looks_like_digits(text: str) -> bool:
    """True if every character is a cell digit, a space or a line end (and there is a digit)."""
    return any(c in DIGITS for c in text[:4096]) and set(text) <= DIGITS | {" ", "\t", "\r", "\n"}


def parse_digits(text: str, path: str | Path):
    """(grid, start, goal) of a digit grid; start and goal are None when absent."""
    rows = [line.replace(" ", "").replace("\t", "").rstrip("\r") for line in text.split("\n")]
    while rows and not rows[-1]:
        rows.pop()
    if not rows or not rows[0]:
        raise MapError(path, "grid file is empty or starts with an empty row", 1)
    width = len(rows[0])
    check_size(path, width, len(rows), 1)
    for y, row in enumerate(rows):
        if len(row) != width:
            raise MapError(path, f"row has {len(row)} cells, expected {width} like row 1", y + 1)
    grid = Grid(width, len(rows))
    marks: dict[str, tuple[int, int]] = {}
    for y, row in enumerate(rows):
        for x, ch in enumerate(row):
            if ch == WALL:
                grid.set_blocked(x, y)
            elif ch in (START, GOAL):
                if ch in marks:
                    what = "start (3)" if ch == START else "goal (4)"
                    raise MapError(path, f"a second {what} at column {x + 1}; the first is at "
                                         f"{marks[ch][0]},{marks[ch][1]}", y + 1)
                marks[ch] = (x, y)
            elif ch not in DIGITS:
                raise MapError(path, f"unknown cell {quote(ch)} at column {x + 1} "
                                     "(1 free, 2 wall, 3 start, 4 goal)", y + 1)
    return grid, marks.get(START), marks.get(GOAL)


def format_digits(grid: Grid, start=None, goal=None) -> str:
    """Digit-grid text, as the thesis app wrote it (a newline after every row)."""
    lines = []
    for y in range(grid.height):
        row = [FREE if grid.is_free(x, y) else WALL for x in range(grid.width)]
        for cell, mark in ((start, START), (goal, GOAL)):
            if cell is not None and cell[1] == y and 0 <= cell[0] < grid.width:
                row[cell[0]] = mark
        lines.append("".join(row))
    return "\n".join(lines) + "\n"
