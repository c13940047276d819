"""Plans for the robot's body (planning/body.py): the whole waypoint line keeps radius +
clearance from every wall and the map's edge, checked by an exact, independent distance."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_planning import grids

from pathbot.maps.doc import DEFAULT_CLEARANCE, RobotParams
from pathbot.planning import (
    Grid,
    NoPath,
    PlanOptions,
    clear_line,
    inflate,
    plan_body,
    plan_waypoints,
    turn_points,
)


def point_box(px: float, py: float, x0: float, y0: float, x1: float, y1: float) -> float:
    return math.hypot(max(x0 - px, 0.0, px - x1), max(y0 - py, 0.0, py - y1))


def segment_box(a, b, box) -> float:
    """Exact smallest distance from a segment to a box: distance to a convex set is convex
    along a segment, so a ternary search finds its minimum."""
    lo, hi = 0.0, 1.0
    for _ in range(100):
        m1, m2 = lo + (hi - lo) / 3, hi - (hi - lo) / 3
        p1 = (a[0] + (b[0] - a[0]) * m1, a[1] + (b[1] - a[1]) * m1)
        p2 = (a[0] + (b[0] - a[0]) * m2, a[1] + (b[1] - a[1]) * m2)
        if point_box(*p1, *box) <= point_box(*p2, *box):
            hi = m2
        else:
            lo = m1
    t = (lo + hi) / 2
    return point_box(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, *box)


def line_clearance(walls: list[list[bool]], a, b) -> float:
    """Distance from the segment between the centres of cells a and b to the nearest wall
    square or the area off the grid."""
    h, w = len(walls), len(walls[0])
    pa, pb = (a[0] + 0.5, a[1] + 0.5), (b[0] + 0.5, b[1] + 0.5)
    boxes = [(x, y, x + 1, y + 1) for y in range(h) for x in range(w) if walls[y][x]]
    big = 1e6
    boxes += [(-big, -big, 0, big), (w, -big, big, big), (-big, -big, big, 0), (-big, h, big, big)]
    return min(segment_box(pa, pb, box) for box in boxes)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(grids(max_size=10), st.sampled_from([0.3, 0.5, 0.7, 1.0, 1.2, 1.6]), st.booleans(),
       st.sampled_from(["astar", "jps"]))
def test_the_whole_waypoint_line_keeps_the_body_off_the_walls(case, radius, use_shortcut, algorithm):
    walls, start, goal = case
    grid = Grid.from_rows(walls)
    r = plan_body(grid, start, goal, PlanOptions(algorithm=algorithm, corner_correction=False), radius)
    if not r.found:
        return
    assert r.options.corner_correction and r.options.body  # a body never cuts a corner
    body = inflate(grid, radius, edge=True)
    if not (body.is_free(*start) and body.is_free(*goal)):
        # put down inside the margin: it is left, and entered, once, by the shortest way
        inside = [not body.is_free(*c) for c in r.path]
        first = inside.index(False)
        last = len(inside) - inside[::-1].index(False)
        assert not any(inside[first:last]) and "inside the clearance margin" in r.note
        return
    wps = plan_waypoints(r, use_shortcut)
    assert wps[0] == start and wps[-1] == goal
    for a, b in zip(wps, wps[1:]):
        assert line_clearance(walls, a, b) >= radius - 1e-9, (a, b, wps)


@settings(max_examples=300, deadline=None)
@given(grids(max_size=8), st.sampled_from([0.4, 0.8, 1.1, 1.5]), st.data())
def test_clear_line_means_clearance_on_the_inflated_grid(case, radius, data):
    walls, _, _ = case
    grid = Grid.from_rows(walls)
    body = inflate(grid, radius, edge=True)
    h, w = len(walls), len(walls[0])
    a = (data.draw(st.integers(0, w - 1)), data.draw(st.integers(0, h - 1)))
    b = (data.draw(st.integers(0, w - 1)), data.draw(st.integers(0, h - 1)))
    if clear_line(body, a, b):
        assert line_clearance(walls, a, b) >= radius - 1e-9


def test_edge_counts_as_a_wall_for_the_body_only():
    grid = Grid(6, 4)  # no walls at all
    assert inflate(grid, 1.2).is_free(0, 0)
    body = inflate(grid, 1.2, edge=True)
    free = {(x, y) for y in range(4) for x in range(6) if body.is_free(x, y)}
    assert free == {(x, y) for x in range(1, 5) for y in range(1, 3)}


def test_a_diagonal_staircase_is_clear_with_the_corner_rule():
    """Cell-centre paths on the inflated grid with the corner rule keep the clearance, so the
    straight segments need no check of their own."""
    walls = [[False] * 9 for _ in range(9)]
    walls[0][8] = walls[8][0] = True
    grid = Grid.from_rows(walls)
    r = plan_body(grid, (1, 1), (7, 7), PlanOptions(), 0.9)
    for a, b in zip(turn_points(r.path), turn_points(r.path)[1:]):
        assert line_clearance(walls, a, b) >= 0.9 - 1e-9


def test_a_start_put_down_inside_the_margin_leaves_it_first():
    grid = Grid.from_rows(["#######", "#.....#", "#.....#", "#.....#", "#######"])
    r = plan_body(grid, (1, 1), (5, 3), PlanOptions(), 1.2)
    assert r.found and r.path[0] == (1, 1) and r.path[-1] == (5, 3)
    assert r.note == ("the start and the goal are inside the clearance margin: "
                      "the path leaves it by the shortest way")
    assert (3, 2) in r.path  # the only cell the body fits
    walled = Grid.from_rows(["#####", "#...#", "#####"])
    assert plan_body(walled, (1, 1), (3, 1), PlanOptions(), 1.2).reason == NoPath.TOO_NARROW


def test_a_gap_closed_by_the_margin_says_where_and_how_wide():
    rows = ["#########", "#.......#", "#.......#", "#.......#", "####.####",
            "#.......#", "#.......#", "#.......#", "#########"]
    grid = Grid.from_rows(rows)
    r = plan_body(grid, (4, 2), (4, 6), PlanOptions(), 1.2)
    assert r.reason == NoPath.TOO_NARROW
    assert r.narrow == ((4, 4), 1.0)  # the one-cell gap in the middle wall
    assert "narrows to 1 cells at 4,4" in r.summary()
    wide = plan_body(grid, (4, 2), (4, 6), PlanOptions(), 0.5)
    assert wide.found and (4, 4) in wide.path
    walled = plan_body(Grid.from_rows(["#######", "#..#..#", "#######"]), (1, 1), (4, 1), PlanOptions(), 0.2)
    assert walled.reason == NoPath.UNREACHABLE  # no way at all is not a narrow way


def test_the_map_clearance_sets_the_body():
    r = RobotParams(radius=0.07)
    assert r.clearance == DEFAULT_CLEARANCE
    assert r.body(0.1) == pytest.approx((0.07 + DEFAULT_CLEARANCE) / 0.1)


def test_clearance_is_read_saved_and_checked(tmp_path):
    import json

    from pathbot.maps import MapError
    from pathbot.maps.loader import load_any, save_any
    doc = load_any("maps/m02.json")
    doc.robot.clearance = 0.05
    save_any(doc, tmp_path / "m.json")
    assert json.loads((tmp_path / "m.json").read_text())["robot"]["clearance"] == 0.05
    assert load_any(tmp_path / "m.json").robot.clearance == 0.05
    data = json.loads((tmp_path / "m.json").read_text())
    data["robot"]["clearance"] = -1
    (tmp_path / "m.json").write_text(json.dumps(data))
    with pytest.raises(MapError, match="clearance"):
        load_any(tmp_path / "m.json")


def test_the_narrow_way_is_always_narrower_than_the_body():
    """m01 said "the way is 0.050 m wide, the robot needs 0.014 m": its row was wide where a
    diagonal squeeze closed it. The width reported is the widest disc there: under the need."""
    import random
    rng = random.Random(7)
    seen = 0
    for _ in range(300):
        w, h = rng.randint(6, 14), rng.randint(6, 14)
        g = Grid(w, h)
        for _ in range(w * h // 4):
            g.set_blocked(rng.randrange(w), rng.randrange(h))
        free = [(x, y) for y in range(h) for x in range(w) if g.is_free(x, y)]
        if len(free) < 2:
            continue
        body = rng.choice((0.6, 0.8, 1.0, 1.3))
        r = plan_body(g, free[0], free[-1], PlanOptions(), body)
        if r.reason == NoPath.TOO_NARROW and r.narrow:
            seen += 1
            assert r.narrow[1] < 2 * body, (g.to_rows(), free[0], free[-1], body, r.narrow)
    assert seen > 20
