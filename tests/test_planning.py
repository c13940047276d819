"""Planner tests: brute-force equality on random grids, legality, heuristics, reasons."""

from __future__ import annotations

import math

import pytest
from brute import brute_cost, inflate_walls, legal_step, segment_hits_wall
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathbot.planning import Grid, NoPath, PlanOptions, plan, shortcut, turn_points
from pathbot.planning import heuristics as H
from pathbot.planning.inflate import inflated_cells


@st.composite
def grids(draw, max_size: int = 9):
    w = draw(st.integers(1, max_size))
    h = draw(st.integers(1, max_size))
    density = draw(st.sampled_from([0.0, 0.15, 0.3, 0.45]))
    walls = [[draw(st.floats(0, 1)) < density for _ in range(w)] for _ in range(h)]
    start = (draw(st.integers(0, w - 1)), draw(st.integers(0, h - 1)))
    goal = (draw(st.integers(0, w - 1)), draw(st.integers(0, h - 1)))
    walls[start[1]][start[0]] = False
    walls[goal[1]][goal[0]] = False
    return walls, start, goal


options = st.builds(
    PlanOptions,
    algorithm=st.sampled_from(["astar", "dijkstra", "jps"]),
    heuristic=st.sampled_from(list(H.NAMES)),
    weight=st.sampled_from([0.0, 0.5, 1.0, 1.41, 2.0, 10.0]),
    diagonal=st.booleans(),
    corner_correction=st.booleans(),
    inflation=st.sampled_from([0.0, 0.0, 0.3, 0.5, 0.8, 1.2]),
)


def path_cost(path):
    return sum(math.sqrt(2) if a[0] != b[0] and a[1] != b[1] else 1.0 for a, b in zip(path, path[1:]))


@settings(max_examples=600, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(grids(), options)
def test_planner_matches_brute_force(case, opts):
    walls, start, goal = case
    grid = Grid.from_rows(walls)
    effective = inflate_walls(walls, opts.inflation)
    result = plan(grid, start, goal, opts)
    best = None
    if not effective[start[1]][start[0]] and not effective[goal[1]][goal[0]]:
        best = brute_cost(effective, start, goal, opts.diagonal, opts.corner_correction)
    assert result.found == (best is not None), result.reason
    if best is None:
        return
    if result.admissible:
        assert result.cost == pytest.approx(best, abs=1e-9)
    else:
        assert result.cost >= best - 1e-9
    path = result.path
    assert path[0] == start and path[-1] == goal
    assert result.cost == pytest.approx(path_cost(path), abs=1e-9)
    for a, b in zip(path, path[1:]):
        assert legal_step(effective, a, b, opts.diagonal, opts.corner_correction), (a, b)
    wps = shortcut(grid if opts.inflation <= 0 else _inflated(grid, opts), path, opts.corner_correction)
    assert wps[0] == start and wps[-1] == goal
    for a, b in zip(wps, wps[1:]):
        assert not segment_hits_wall(effective, a, b, opts.corner_correction), (a, b, wps)


def _inflated(grid, opts):
    from pathbot.planning import inflate
    return inflate(grid, opts.inflation)


@settings(max_examples=200, deadline=None)
@given(grids(max_size=12))
def test_jps_cost_equals_astar(case):
    walls, start, goal = case
    grid = Grid.from_rows(walls)
    a = plan(grid, start, goal, algorithm="astar")
    j = plan(grid, start, goal, algorithm="jps")
    assert j.algorithm == "jps"
    assert (a.cost is None) == (j.cost is None)
    if a.cost is not None:
        assert j.cost == pytest.approx(a.cost, abs=1e-9)


@settings(max_examples=200, deadline=None)
@given(st.integers(-50, 50), st.integers(-50, 50), st.floats(0, 3), st.floats(0, 3))
def test_heuristic_formulas(dx, dy, d1, d2):
    ax, ay = abs(dx), abs(dy)
    assert H.euclidean(dx, dy) == pytest.approx(math.sqrt(dx * dx + dy * dy))
    assert H.manhattan(dx, dy) == ax + ay
    assert H.chebyshev(dx, dy) == max(ax, ay)
    assert H.zero(dx, dy) == 0
    assert H.octile(dx, dy, d1, d2) == pytest.approx(d1 * (ax + ay) + (d2 - 2 * d1) * min(ax, ay))


@pytest.mark.parametrize("name", ["euclidean", "manhattan", "octile", "chebyshev", "zero"])
@pytest.mark.parametrize("k", [0.5, 1.0, 2.5])
def test_inline_heuristic_applies_gain(name, k):
    """The heuristic code generated into the A* and JPS loops matches its formula times K."""
    from pathbot.planning.searchcode import HEURISTIC, HEURISTIC_SETUP, indent
    d1, d2 = 1.0, H.SQRT2
    base = H.distance_function(name, d1, d2)
    stride, rows, gx, gy = 40, 30, 20, 9
    scope = {"size": stride * rows, "stride": stride, "gx": gx, "gy": gy, "k": k,
             "a": k * d1, "b": k * (d2 - 2 * d1)}
    exec(indent(HEURISTIC_SETUP[name], 0), scope)
    for x, y in [(20, 9), (4, 29), (23, 13), (39, 7), (0, 0)]:
        scope["nb"] = y * stride + x
        exec(indent(HEURISTIC[name], 0), scope)
        assert scope["hv"] == pytest.approx(k * base(x - gx, y - gy))


def test_admissibility_rules():
    assert H.is_admissible("euclidean", 1.0, True)
    assert not H.is_admissible("euclidean", 1.41, True)
    assert not H.is_admissible("manhattan", 1.0, True)
    assert H.is_admissible("manhattan", 1.0, False)
    assert H.is_admissible("octile", 1.0, True)
    assert not H.is_admissible("octile", 1.0, True, d1=1.0, d2=2.0)
    assert H.is_admissible("octile", 1.0, False, d1=1.0, d2=2.0)
    assert H.is_admissible("zero", 10.0, True)
    assert not H.is_admissible("chebyshev", 10.0, False)


def test_no_path_reasons():
    grid = Grid.from_rows(["..#..", "..#..", "..#.."])
    assert plan(grid, (-1, 0), (4, 0)).reason == NoPath.START_OFF_GRID
    assert plan(grid, (0, 0), (5, 0)).reason == NoPath.GOAL_OFF_GRID
    assert plan(grid, (2, 0), (4, 0)).reason == NoPath.START_BLOCKED
    assert plan(grid, (0, 0), (2, 1)).reason == NoPath.GOAL_BLOCKED
    r = plan(grid, (0, 0), (4, 0))
    assert r.reason == NoPath.UNREACHABLE and not r.found and r.expanded == 6
    assert plan(grid, (1, 1), (0, 0), inflation=0.6).reason == NoPath.START_INFLATED
    assert plan(grid, (0, 0), (1, 1), inflation=0.6).reason == NoPath.GOAL_INFLATED


def test_corner_correction_changes_the_path():
    # Two walls touching at a corner: only a corner-cutting diagonal crosses.
    grid = Grid.from_rows(["....", ".#..", "..#.", "...."])
    cut = plan(grid, (1, 2), (2, 1), corner_correction=False)
    safe = plan(grid, (1, 2), (2, 1), corner_correction=True)
    assert cut.cost == pytest.approx(math.sqrt(2))
    assert safe.cost > cut.cost
    blocked = Grid.from_rows([".#", "#."])
    assert plan(blocked, (0, 0), (1, 1), corner_correction=False).found
    assert plan(blocked, (0, 0), (1, 1)).reason == NoPath.UNREACHABLE


def test_result_fields_and_metres():
    grid = Grid(10, 10)
    r = plan(grid, (0, 0), (3, 4), heuristic="euclidean")
    assert r.cost == pytest.approx(3 * math.sqrt(2) + 1)
    assert r.cost_m(0.05) == pytest.approx(r.cost * 0.05)
    assert r.explored[0] == (0, 0) and r.explored[-1] == (3, 4)
    assert r.expanded == len(r.explored)
    assert r.elapsed_s >= 0 and r.admissible
    assert "cost" in r.summary(0.05) and "m)" in r.summary(0.05)


def test_jps_falls_back_and_says_so():
    grid = Grid(6, 6)
    r = plan(grid, (0, 0), (5, 5), algorithm="jps", diagonal=False)
    assert r.algorithm == "astar" and "4-connected" in r.note and r.cost == 10
    r = plan(grid, (0, 0), (5, 5), algorithm="jps", corner_correction=False)
    assert r.algorithm == "astar" and r.note


def test_weighted_astar_expands_less_but_may_cost_more():
    rows = ["." * 30 for _ in range(30)]
    rows = [r if not (5 <= i <= 24) else r[:15] + "#" + r[16:] for i, r in enumerate(rows)]
    grid = Grid.from_rows(rows)
    opt = plan(grid, (2, 15), (28, 15), heuristic="euclidean", weight=1.0)
    greedy = plan(grid, (2, 15), (28, 15), heuristic="euclidean", weight=10.0)
    assert greedy.expanded < opt.expanded
    assert greedy.cost >= opt.cost and not greedy.admissible


def test_inflation_uses_distance_to_the_wall_square():
    grid = Grid.from_blocked(5, 5, [(2, 2)])
    assert sorted(inflated_cells(grid, 0.5)) == []  # side centres are exactly 0.5 away
    assert sorted(inflated_cells(grid, 0.51)) == [(1, 2), (2, 1), (2, 3), (3, 2)]
    assert len(inflated_cells(grid, 0.75)) == 8  # diagonal centres are sqrt(0.5) away


def test_turn_points_and_shortcut():
    path = [(0, 0), (1, 0), (2, 0), (3, 1), (4, 2), (4, 3)]
    assert turn_points(path) == [(0, 0), (2, 0), (4, 2), (4, 3)]
    grid = Grid(5, 5)
    assert shortcut(grid, path) == [(0, 0), (4, 3)]
    walled = Grid.from_blocked(5, 5, [(2, 1)])
    wps = shortcut(walled, path)
    assert len(wps) > 2


def test_grid_round_trip_and_errors():
    g = Grid.from_rows([".#.", "..#"])
    assert g.to_rows() == [".#.", "..#"]
    assert g.blocked_cells() == [(1, 0), (2, 1)]
    assert g.coords(g.index(2, 1)) == (2, 1)
    with pytest.raises(ValueError):
        Grid.from_rows(["..", "..."])
    with pytest.raises(IndexError):
        g.set_blocked(3, 0)
    with pytest.raises(ValueError):
        PlanOptions(weight=float("nan"))
    with pytest.raises(ValueError):
        PlanOptions(algorithm="bfs-plus")


@settings(max_examples=300, deadline=None)
@given(grids(max_size=14), st.sampled_from([0.3, 1.7, 2.3, 5.9, 6.6, 7.2, 9.9, 15.3, 1e3, 1e9]))
def test_inflation_matches_brute_force_at_every_radius(case, radius):
    """Small radii use the offset list, large ones the separable pass, huge ones the
    shortcut; all must block the cells the definition blocks."""
    from pathbot.planning import inflate
    walls, _, _ = case
    expected = inflate_walls(walls, radius)
    got = inflate(Grid.from_rows(walls), radius)
    assert [[not got.is_free(x, y) for x in range(len(walls[0]))] for y in range(len(walls))] == expected


def test_a_huge_inflation_radius_is_fast_and_blocks_everything():
    grid = Grid(400, 300)
    grid.set_blocked(10, 10)
    for r in (3000.0, 1e9):
        out = _inflated(grid, PlanOptions(inflation=r))
        assert not any(out.is_free(x, y) for x, y in ((0, 0), (399, 299), (200, 150)))
    assert _inflated(Grid(50, 50), PlanOptions(inflation=1e9)).is_free(25, 25)  # no wall at all
