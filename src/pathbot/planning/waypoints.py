"""Turn a cell path into straight segments, with an optional line-of-sight shortcut."""

from __future__ import annotations

from typing import TYPE_CHECKING

from .grid import Cell, Grid

if TYPE_CHECKING:
    from .result import PlanResult


def turn_points(path: list[Cell]) -> list[Cell]:
    """Keep the start, the goal and every cell where the direction changes."""
    if len(path) <= 2:
        return list(path)
    out = [path[0]]
    for prev, cur, nxt in zip(path, path[1:], path[2:]):
        if (cur[0] - prev[0], cur[1] - prev[1]) != (nxt[0] - cur[0], nxt[1] - cur[1]):
            out.append(cur)
    out.append(path[-1])
    return out


def segment_cells(a: Cell, b: Cell) -> tuple[list[Cell], list[tuple[Cell, Cell]]]:
    """Cells the segment between the centres of ``a`` and ``b`` passes through.

    Returns (cells, corners): ``cells`` are entered through an edge or contain
    the segment; ``corners`` lists, for each grid corner the segment crosses
    exactly, the two side cells it squeezes between (it touches neither's inside).
    """
    x0, y0 = a
    x1, y1 = b
    dx, dy = abs(x1 - x0), abs(y1 - y0)
    sx = 1 if x1 > x0 else -1
    sy = 1 if y1 > y0 else -1
    x, y = x0, y0
    cells = [(x, y)]
    corners: list[tuple[Cell, Cell]] = []
    # Parametrise by t in [0, 2*dx*dy]; next vertical line at tx, horizontal at ty.
    tx = dy if dx else None  # crossing x = x0 + 0.5*sx at t = dy (in units of 1/(2 dx dy))
    ty = dx if dy else None
    step_x, step_y = 2 * dy, 2 * dx
    for _ in range(dx + dy):
        if ty is None or (tx is not None and tx < ty):
            x += sx
            tx += step_x
        elif tx is None or ty < tx:
            y += sy
            ty += step_y
        else:  # exactly through a corner
            corners.append(((x + sx, y), (x, y + sy)))
            x += sx
            y += sy
            tx += step_x
            ty += step_y
        cells.append((x, y))
        if (x, y) == (x1, y1):
            break
    return cells, corners


def line_of_sight(grid: Grid, a: Cell, b: Cell, corner_correction: bool) -> bool:
    """True if a point robot can drive straight from the centre of ``a`` to that of ``b``."""
    cells, corners = segment_cells(a, b)
    if not all(grid.is_free(x, y) for x, y in cells):
        return False
    if corner_correction:
        return all(grid.is_free(*p) and grid.is_free(*q) for p, q in corners)
    return True


def clear_line(grid: Grid, a: Cell, b: Cell) -> bool:
    """True if every point of the segment between the centres of ``a`` and ``b`` lies in a box
    of four (or two, or one) free cell centres around it.

    On a grid inflated by R that keeps the whole segment at least R from every wall: the
    distance from a point to a grid-aligned wall square is smallest, over such a box, at one
    of its corners. Cell-centre paths with the diagonal correction pass this test too.
    """
    (x0, y0), (x1, y1) = a, b
    dx, dy = x1 - x0, y1 - y0
    if not (dx and dy):  # along a row or a column: the centres on it
        n = max(abs(dx), abs(dy))
        sx, sy = (dx > 0) - (dx < 0), (dy > 0) - (dy < 0)
        return all(grid.is_free(x0 + sx * k, y0 + sy * k) for k in range(n + 1))
    # t in [0, T]: x = x0 + dx t / T is whole at multiples of 2|dy|, y at multiples of 2|dx|;
    # between two such events (and at them) the box is constant, checked at every even t.
    ax, ay = abs(dx), abs(dy)
    T = 2 * ax * ay
    events = sorted(set(range(0, T + 1, 2 * ay)) | set(range(0, T + 1, 2 * ax)))
    checks = events + [(p + q) // 2 for p, q in zip(events, events[1:])]
    seen = set()
    for t in checks:
        nx, ny = x0 * T + dx * t, y0 * T + dy * t  # T times the point
        for cx in {nx // T, -(-nx // T)}:
            for cy in {ny // T, -(-ny // T)}:
                if (cx, cy) not in seen:
                    if not grid.is_free(cx, cy):
                        return False
                    seen.add((cx, cy))
    return True


def shortcut(grid: Grid, path: list[Cell], corner_correction: bool = True,
             body: bool = False) -> list[Cell]:
    """Line-of-sight waypoints: from each waypoint, go on along the path while it stays visible
    (with ``body``, while the whole line keeps the inflated grid's clearance: clear_line)."""
    if len(path) <= 2:
        return list(path)
    out = [path[0]]
    i = 0
    last = len(path) - 1
    while i < last:
        j = i + 1
        while j < last and (clear_line(grid, path[i], path[j + 1]) if body else
                            line_of_sight(grid, path[i], path[j + 1], corner_correction)):
            j += 1
        out.append(path[j])
        i = j
    return out


def plan_waypoints(result: PlanResult, use_shortcut: bool = False) -> list[Cell]:
    """The waypoints the robot drives for a result: turn points, or the line-of-sight
    shortcut on the grid that was searched (so it respects the inflation too)."""
    if not result.path:
        return []
    if use_shortcut and result.grid is not None:
        o = result.options
        return shortcut(result.grid, result.path, o.corner_correction, o.body)
    return turn_points(result.path)


def to_metres(points: list[Cell], cell_size: float) -> list[tuple[float, float]]:
    """Cell centres in metres in the map frame: x = (col + 0.5) * size, y = (row + 0.5) * size."""
    return [((x + 0.5) * cell_size, (y + 0.5) * cell_size) for x, y in points]
