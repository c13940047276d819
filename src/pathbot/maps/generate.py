"""Maps to test on: mazes by recursive division, rooms joined by doors, random obstacles.

Recursive division (docs/MAP_FORMAT.md, *Generated maps*): start from an empty field; split
each chamber by a wall across it, at an odd row or column, with one gap at an even place; go
on in the two halves until they are one cell wide. Passages are then the even rows and
columns, one cell wide, and every free cell reaches every other by exactly one way. Rooms are
the same division stopped at chambers of ``room`` cells, with doors two cells wide. A
maze is perfect when its width and height are odd; an even side leaves a passage two cells
wide along that edge. Random
maps block each cell with the given density. Every map gets a start (the free cell nearest
the top left) and a goal (the reachable cell farthest from it).
"""

from __future__ import annotations

import random
from collections import deque

from ..planning.grid import Grid
from .doc import MapDoc

KINDS = ("maze", "rooms", "random")
MAX_SIDE = 4096


def generate(kind: str, width: int, height: int, density: float = 0.25, seed: int = 0,
             room: int = 8, scale: int = 1) -> MapDoc:
    """A generated map with its start and goal. With ``scale`` K, the map is generated K times
    smaller and each cell becomes K x K (passages and walls K cells wide: room for a body);
    cells left over at the right and the bottom are walls."""
    if scale > 1:
        small = generate(kind, max(2, width // scale), max(2, height // scale), density,
                         seed, max(2, room // scale))
        grid = _upscale(small.grid, scale, width, height)
        mid = scale // 2  # the middle of the block: as far from the walls as the block allows
        start, goal = ((c[0] * scale + mid, c[1] * scale + mid) if c else None
                       for c in (small.start, small.goal))
        return MapDoc(grid=grid, start=start, goal=goal)
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r}; choose one of {', '.join(KINDS)}")
    if not (2 <= width <= MAX_SIDE and 2 <= height <= MAX_SIDE):
        raise ValueError(f"width and height must be 2..{MAX_SIDE}, got {width}x{height}")
    if not 0.0 <= density < 1.0:
        raise ValueError(f"density must be 0 <= D < 1, got {density}")
    rng = random.Random(seed)
    grid = Grid(width, height)
    if kind == "random":
        for y in range(height):
            for x in range(width):
                if rng.random() < density:
                    grid.set_blocked(x, y)
    else:
        smallest, door = (1, 1) if kind == "maze" else (max(2, room), 2)
        _divide(grid, rng, 0, 0, width - 1, height - 1, smallest, door)
    start, goal = _ends(grid)
    return MapDoc(grid=grid, start=start, goal=goal)


def _divide(grid: Grid, rng: random.Random, x0: int, y0: int, x1: int, y1: int, smallest: int,
            door: int) -> None:
    """Recursive division of the chamber [x0, x1] x [y0, y1] (an explicit stack, no recursion)."""
    stack = [(x0, y0, x1, y1)]
    while stack:
        x0, y0, x1, y1 = stack.pop()
        w, h = x1 - x0 + 1, y1 - y0 + 1
        can_h, can_v = h >= 2 * smallest + 1, w >= 2 * smallest + 1
        if not (can_h or can_v):
            continue
        horizontal = can_h and (not can_v or h > w or (h == w and rng.random() < 0.5))
        lo, hi, a0, a1 = (y0, y1, x0, x1) if horizontal else (x0, x1, y0, y1)
        walls = [k for k in range(lo + smallest, hi - smallest + 1) if (k - lo) % 2 == 1]
        if not walls:
            continue
        wall = rng.choice(walls)
        gap = rng.choice([k for k in range(a0, a1 + 1) if (k - a0) % 2 == 0])
        for k in range(a0, a1 + 1):
            if not gap <= k < gap + door:
                grid.set_blocked(*((k, wall) if horizontal else (wall, k)))
        if horizontal:
            stack += [(x0, y0, x1, wall - 1), (x0, wall + 1, x1, y1)]
        else:
            stack += [(x0, y0, wall - 1, y1), (wall + 1, y0, x1, y1)]


def _upscale(grid: Grid, k: int, width: int, height: int) -> Grid:
    """Each cell of ``grid`` as a k x k block in a width x height map; what is left over at
    the right and the bottom is wall (a passage is never cut narrower)."""
    out = Grid(width, height)
    for y in range(height):
        for x in range(width):
            if not grid.is_free(x // k, y // k):  # off the small grid: not free
                out.set_blocked(x, y)
    return out


def _ends(grid: Grid) -> tuple[tuple[int, int] | None, tuple[int, int] | None]:
    """The free cell nearest the top left, and the reachable cell farthest from it (4-moves;
    flat indices and a bytearray, so a 2048² map costs a few megabytes, not a set of tuples)."""
    start = next(((x, y) for d in range(grid.width + grid.height)
                  for x in range(max(0, d - grid.height + 1), min(d, grid.width - 1) + 1)
                  for y in [d - x] if grid.is_free(x, y)), None)
    if start is None:
        return None, None
    cells, stride = grid.cells, grid.stride
    seen = bytearray(len(cells))
    s = grid.index(*start)
    seen[s] = 1
    queue, last = deque([s]), s
    while queue:
        last = cur = queue.popleft()
        for nb in (cur + 1, cur - 1, cur + stride, cur - stride):
            if cells[nb] and not seen[nb]:  # the padding is blocked: no bounds checks
                seen[nb] = 1
                queue.append(nb)
    return start, grid.coords(last)
