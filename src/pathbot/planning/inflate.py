"""Robot-radius inflation: block every cell whose centre is closer than a radius to a wall."""

from __future__ import annotations

import math

from .grid import Grid, changed_indices


def disk_offsets(radius: float) -> list[tuple[int, int]]:
    """Cell offsets whose centre lies closer than ``radius`` (cells) to the square of cell (0, 0).

    The distance is from the cell centre to the nearest point of the wall
    cell, so radius 0.5 closes the four side neighbours' gaps exactly when the
    robot's disc would touch the wall.
    """
    reach = math.ceil(radius + 0.5)
    out = []
    for oy in range(-reach, reach + 1):
        for ox in range(-reach, reach + 1):
            if (ox, oy) == (0, 0):
                continue
            ex = max(0.0, abs(ox) - 0.5)
            ey = max(0.0, abs(oy) - 0.5)
            if ex * ex + ey * ey < radius * radius:
                out.append((ox, oy))
    return out


# Past this reach the offset list (quadratic in the radius) costs more than the
# separable pass, whose cost does not depend on the radius.
SEPARABLE_REACH = 6


def inflate(grid: Grid, radius: float, edge: bool = False) -> Grid:
    """A copy of ``grid`` with every free cell within ``radius`` cells of a wall blocked;
    with ``edge``, everything off the grid counts as a wall too."""
    out = grid.copy()
    if not radius > 0:  # also NaN
        return out
    if edge:
        _inflate_edge(out, radius)
    w, h = grid.width, grid.height
    if radius > math.hypot(w, h):  # every cell is that close to any wall
        if grid.has_walls():
            for y in range(h):
                start = (y + 1) * grid.stride + 1
                out.cells[start:start + w] = bytes(w)
        return out
    if math.ceil(radius + 0.5) > SEPARABLE_REACH:
        return _inflate_separable(grid, out, radius)
    offsets = disk_offsets(radius)
    src = grid.cells
    stride = grid.stride
    dst = out.cells
    for y in range(h):
        row = (y + 1) * stride + 1
        for x in range(w):
            i = row + x
            if src[i]:
                continue
            # Only walls that touch free space can inflate anything new.
            if not (src[i - 1] or src[i + 1] or src[i - stride] or src[i + stride]
                    or src[i - stride - 1] or src[i - stride + 1]
                    or src[i + stride - 1] or src[i + stride + 1]):
                continue
            for ox, oy in offsets:
                nx, ny = x + ox, y + oy
                if 0 <= nx < w and 0 <= ny < h:
                    dst[(ny + 1) * stride + nx + 1] = 0
    return out


def _inflate_edge(out: Grid, radius: float) -> None:
    """Block the cells whose centre is closer than ``radius`` to the grid's edge."""
    w, h, stride = out.width, out.height, out.stride
    band = max(0, math.ceil(radius - 0.5))  # x + 0.5 < radius  <=>  x < radius - 0.5
    bx, by = min(band, w), min(band, h)
    for y in range(h):
        row = (y + 1) * stride + 1
        if y < by or y >= h - by:
            out.cells[row:row + w] = bytes(w)
        elif bx:
            out.cells[row:row + bx] = bytes(bx)
            out.cells[row + w - bx:row + w] = bytes(bx)


def _inflate_separable(grid: Grid, out: Grid, radius: float) -> Grid:
    """The same cells, for large radii, in two passes: the distance to the nearest wall
    along each row, then, per column, the rows each such distance reaches."""
    w, h, stride = grid.width, grid.height, grid.stride
    src, dst = grid.cells, out.cells
    r2 = radius * radius
    inf = w + h + 2
    # pass 1: along[y][x] = |x - x'| to the nearest wall x' in row y (inf if none)
    along = []
    for y in range(h):
        row = src[(y + 1) * stride + 1:(y + 1) * stride + 1 + w]
        d = [inf] * w
        last = -inf
        for x in range(w):
            if row[x] == 0:
                last = x
            d[x] = x - last
        last = inf + w
        for x in range(w - 1, -1, -1):
            if row[x] == 0:
                last = x
            if last - x < d[x]:
                d[x] = last - x
        along.append(d)
    # pass 2: the wall nearest along row y' blocks rows y with f(x part) + f(y part) < r^2
    for x in range(w):
        cover = [0] * (h + 1)
        for y2 in range(h):
            g = along[y2][x]
            if g >= inf:
                continue
            ex = max(0.0, g - 0.5)
            a = ex * ex
            if a >= r2:
                continue
            k = _half_span(a, r2)
            cover[max(0, y2 - k)] += 1
            cover[min(h, y2 + k + 1)] -= 1
        run = 0
        for y in range(h):
            run += cover[y]
            if run > 0:
                dst[(y + 1) * stride + x + 1] = 0
    return out


def _half_span(a: float, r2: float) -> int:
    """Largest k with max(0, k - 0.5)^2 + a < r2, computed as disk_offsets compares."""
    k = max(0, math.ceil(math.sqrt(r2 - a) + 0.5) - 1)
    while _inside(k + 1, a, r2):
        k += 1
    while k > 0 and not _inside(k, a, r2):
        k -= 1
    return k


def _inside(k: int, a: float, r2: float) -> bool:
    ey = max(0.0, k - 0.5)
    return a + ey * ey < r2


def nearest_wall_point(grid: Grid, x: float, y: float, reach: int = 3) -> tuple[float, float]:
    """The point of a wall cell (or of the map's edge) nearest to (x, y), in cells."""
    best, out = math.inf, (x, y)
    edges = ((0.0, y), (float(grid.width), y), (x, 0.0), (x, float(grid.height)))
    for p in edges:
        d = math.dist(p, (x, y))
        if d < best:
            best, out = d, p
    cx, cy = int(math.floor(x)), int(math.floor(y))
    for wy in range(cy - reach, cy + reach + 1):
        for wx in range(cx - reach, cx + reach + 1):
            if grid.in_bounds(wx, wy) and not grid.is_free(wx, wy):
                p = (min(max(x, wx), wx + 1.0), min(max(y, wy), wy + 1.0))
                d = math.dist(p, (x, y))
                if d < best:
                    best, out = d, p
    return out


def inflated_cells(grid: Grid, radius: float | Grid) -> list[tuple[int, int]]:
    """Cells that are free in ``grid`` but blocked by the inflation (the GUI draws them).

    ``radius`` may also be the already inflated grid (a PlanResult's ``grid``).
    """
    inflated = radius if isinstance(radius, Grid) else inflate(grid, radius)
    s = grid.stride  # inflation only blocks: the cells that differ are the inflated ones
    return [(i % s - 1, i // s - 1) for i in changed_indices(grid.cells, inflated.cells)]
