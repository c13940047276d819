"""D* Lite against A* from scratch: after any random sequence of cell changes and robot
moves, its plan costs what A* finds on the current known map (inflation included)."""

from __future__ import annotations

import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathbot.planning import Grid, PlanOptions, plan
from pathbot.planning.dstar_lite import DStarLite

options = st.builds(
    PlanOptions,
    algorithm=st.sampled_from(["astar", "dijkstra"]),
    heuristic=st.sampled_from(["euclidean", "octile", "chebyshev"]),
    weight=st.sampled_from([0.5, 1.0]),
    diagonal=st.booleans(),
    corner_correction=st.booleans(),
    inflation=st.sampled_from([0.0, 0.0, 0.5, 0.8, 1.2]),
)


@st.composite
def scenarios(draw):
    w, h = draw(st.integers(2, 16)), draw(st.integers(2, 16))
    cells = [(x, y) for y in range(h) for x in range(w)]
    walls = draw(st.sets(st.sampled_from(cells), max_size=w * h // 3))
    start, goal = draw(st.sampled_from(cells)), draw(st.sampled_from(cells))
    steps = draw(st.lists(st.tuples(st.one_of(
        st.tuples(st.just("cells"), st.lists(st.tuples(st.sampled_from(cells), st.booleans()),
                                             min_size=1, max_size=6)),
        st.tuples(st.just("move"), st.sampled_from(cells))), st.booleans()), max_size=10))
    return w, h, walls - {start, goal}, start, goal, steps


def astar_cost(known: Grid, start, goal, opts: PlanOptions):
    r = plan(known, start, goal, opts)
    return r.cost


def check(d: DStarLite, known: Grid, start, goal, opts):
    path, cost, _ = d.plan()
    expected = astar_cost(known, start, goal, opts)
    if expected is None:
        assert cost is None
        return
    assert cost is not None and math.isclose(cost, expected, rel_tol=1e-9, abs_tol=1e-9)
    assert path[0] == start and path[-1] == goal
    walked = sum(math.sqrt(2) if a[0] != b[0] and a[1] != b[1] else 1.0 for a, b in zip(path, path[1:]))
    assert math.isclose(walked, cost, rel_tol=1e-9)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenarios(), options)
def test_dstar_lite_matches_astar_after_every_change(case, opts):
    w, h, walls, start, goal, steps = case
    known = Grid.from_blocked(w, h, walls)
    d = DStarLite(known, start, goal, opts)
    check(d, known, start, goal, opts)
    for (kind, arg), plan_now in steps:
        if kind == "cells":
            changes = [(c, b) for c, b in arg if c != goal]
            for (x, y), b in changes:
                known.set_blocked(x, y, b)
            d.set_cells(changes)
        else:
            if not known.is_free(*arg):
                continue
            start = arg
            d.move_to(start)
        if plan_now and known.is_free(*start):  # else changes pile up before the next plan
            check(d, known, start, goal, opts)
    if known.is_free(*start):
        check(d, known, start, goal, opts)


def test_replanning_reuses_the_search():
    """A wall found beside the robot is a small repair of the previous search."""
    grid = Grid(60, 60)
    for y in range(10, 50):
        grid.set_blocked(30, y)
    d = DStarLite(grid, (2, 30), (57, 30), PlanOptions(heuristic="euclidean"))
    d.plan()
    first = d.expanded
    d.move_to((3, 30))
    d.set_cells([((4, 30), True), ((4, 29), True)])
    _, cost, _ = d.plan()
    fresh = plan(d.raw, (3, 30), (57, 30), PlanOptions(heuristic="euclidean"))
    assert math.isclose(cost, fresh.cost)
    assert d.expanded - first < fresh.expanded / 3
