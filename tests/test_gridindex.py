"""The per-grid index (neighbourhoods, legal moves, stop rows) against cell-by-cell definitions."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from pathbot.planning import Grid, plan
from pathbot.planning.gridindex import DIRECTIONS, jump_index, legal_moves, neighbourhood, stop_rows


@st.composite
def grids(draw, max_size: int = 11) -> Grid:
    w, h = draw(st.integers(1, max_size)), draw(st.integers(1, max_size))
    walls = draw(st.lists(st.booleans(), min_size=w * h, max_size=w * h))
    return Grid.from_blocked(w, h, [(i % w, i // w) for i, b in enumerate(walls) if b])


def _interior(grid: Grid):
    for y in range(grid.height):
        for x in range(grid.width):
            yield x, y, grid.index(x, y)


@settings(max_examples=150, deadline=None)
@given(grids())
def test_neighbourhood_bits_are_the_free_neighbours(grid):
    code = neighbourhood(grid.cells, grid.stride)
    for x, y, i in _interior(grid):
        want = sum(grid.is_free(x + dx, y + dy) << b for b, (dx, dy) in enumerate(DIRECTIONS))
        assert code[i] == want, (x, y)


@settings(max_examples=150, deadline=None)
@given(grids(), st.booleans(), st.booleans())
def test_legal_moves_follow_the_move_rules(grid, diagonal, corner):
    moves = legal_moves(grid, diagonal, corner)
    for x, y, i in _interior(grid):
        want = 0
        for b, (dx, dy) in enumerate(DIRECTIONS):
            ok = grid.is_free(x + dx, y + dy)
            if dx and dy:
                ok = ok and diagonal and (not corner or (grid.is_free(x + dx, y)
                                                         and grid.is_free(x, y + dy)))
            want |= ok << b
        assert moves[i] == want, (x, y)


def _stops(grid: Grid, x: int, y: int, dx: int) -> bool:
    """Cell-by-cell: a jump along dx stops at (x, y): a wall, or a forced neighbour."""
    if not grid.is_free(x, y):
        return True
    return any(grid.is_free(x, y + s) and not grid.is_free(x - dx, y + s) for s in (-1, 1))


@settings(max_examples=150, deadline=None)
@given(grids())
def test_stop_rows_mark_walls_and_forced_neighbours(grid):
    fwd, back = stop_rows(grid.cells, grid.stride)
    _, tcells, _, _, tfwd, tback = jump_index(grid)
    flip = Grid.from_rows(["".join(col) for col in zip(*grid.to_rows())])  # x and y swapped
    th = grid.height + 2
    for x, y, i in _interior(grid):
        assert fwd[i] == _stops(grid, x, y, 1) and back[i] == _stops(grid, x, y, -1), (x, y)
        t = (x + 1) * th + y + 1
        assert tcells[t] == grid.cells[i]
        assert tfwd[t] == _stops(flip, y, x, 1) and tback[t] == _stops(flip, y, x, -1), (x, y)


def test_index_follows_edits():
    """The index is kept with the grid; an edit rebuilds it before the next plan."""
    grid = Grid.from_rows(["....", "....", "...."])
    assert plan(grid, (0, 1), (3, 1), algorithm="jps").cost == 3
    grid.set_blocked(1, 0)
    grid.set_blocked(1, 1)
    for algorithm in ("jps", "astar"):
        r = plan(grid, (0, 1), (3, 1), algorithm=algorithm)
        assert r.cost == 3 + 2 ** 0.5  # down, along, then up diagonally round the wall
        assert (1, 2) in r.path
    grid.set_blocked(1, 2)
    for algorithm in ("jps", "astar"):
        assert plan(grid, (0, 1), (3, 1), algorithm=algorithm).cost is None


def test_inflated_grid_follows_edits():
    """The inflated copy is kept per radius and rebuilt when the source cells change."""
    grid = Grid.from_rows([".......", ".......", "......."])
    first = plan(grid, (0, 1), (6, 1), inflation=0.8)
    assert first.cost == 6
    assert plan(grid, (0, 1), (6, 1), inflation=0.8).grid is first.grid  # reused
    grid.set_blocked(3, 0)
    detour = plan(grid, (0, 1), (6, 1), inflation=0.8)
    assert detour.cost is not None and detour.cost > 6
    assert not any(detour.grid.is_free(x, 1) for x in (2, 3, 4))
    assert all(detour.grid.is_free(*c) for c in detour.path)
    grid.set_blocked(3, 0, False)
    assert plan(grid, (0, 1), (6, 1), inflation=0.8).cost == 6
