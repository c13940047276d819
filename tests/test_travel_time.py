"""The travel-time model and the time objective: the model against a step-by-step simulation
of the follower, the firmware's defaults, the search against a brute force over (cell,
heading), and both against robot-sim driving the plan with the map's walls."""

from __future__ import annotations

import math
import re
from dataclasses import replace

import pytest
from conftest import ROOT, RobotSim
from hypothesis import given, settings
from hypothesis import strategies as st

from pathbot.link import RobotClient
from pathbot.link.measure import timed_drive
from pathbot.maps.loader import load_any
from pathbot.planning import Grid, PlanOptions, plan, plan_body, plan_waypoints, to_metres
from pathbot.planning.gridindex import DIRECTIONS
from pathbot.planning.travel_time import DriveModel, corner_angle, path_time, predict
from pathbot.sim.world import walls_of

M = DriveModel()


def simulate(points, m: DriveModel, dt: float = 1e-4) -> float:
    """Step the follower's rules: ramped speed towards min(cruise, k_slow * left + min_speed)
    until within the stop tolerance, a saturated P turn at each sharp corner, the settle."""
    total, i = 0.0, 1
    runs, angles = [], []
    run = 0.0
    for i in range(1, len(points)):
        run += math.dist(points[i - 1], points[i])
        if i + 1 < len(points):
            a = corner_angle(points[i - 1], points[i], points[i + 1])
            if a > m.corner_angle:
                runs.append(run)
                angles.append(a)
                run = 0.0
    runs.append(run)
    for k, length in enumerate(runs):
        s = v = 0.0
        while length - s > m.stop_tolerance:
            target = min(m.cruise, m.k_slow * (length - s) + m.min_speed)
            v = min(target, v + m.accel * dt)
            s += v * dt
            total += dt
        if k < len(angles):
            err = angles[k]
            while err > m.align_tolerance:
                err -= min(m.spot_yaw_rate, m.k_heading * err) * dt
                total += dt
            total += m.settle
    return total + m.arrive


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.floats(0.05, 1.5), st.sampled_from([0, 45, 90, 135, 170, -90, 10])),
                min_size=1, max_size=4))
def test_the_model_matches_a_step_by_step_follower(legs):
    pts, x, y, heading = [(0.0, 0.0)], 0.0, 0.0, 0.0
    for length, turn in legs:
        heading += math.radians(turn)
        x, y = x + length * math.cos(heading), y + length * math.sin(heading)
        pts.append((x, y))
    assert predict(pts, M) == pytest.approx(simulate(pts, M), rel=0.01, abs=0.01)


def _default(header: str, name: str) -> float:
    folder = ROOT / "firmware" / "components" / "robot_core" / "include" / "robot_core"
    text = (folder / header).read_text()
    return float(re.search(rf"\b{name}\s*=\s*([0-9.]+)", text).group(1))


def test_the_model_has_the_firmwares_defaults():
    for field, name in (("cruise", "cruise"), ("spot_yaw_rate", "spot_yaw_rate"), ("k_heading", "k_heading"),
                        ("k_slow", "k_slow"), ("min_speed", "min_speed"), ("corner_angle", "corner_angle"),
                        ("align_tolerance", "align_tolerance"), ("stop_tolerance", "stop_tolerance")):
        assert getattr(M, field) == _default("follower.hpp", name), field
    accel = _default("config.hpp", "max_wheel_accel") * _default("config.hpp", "wheel_radius_left_m")
    assert M.accel == pytest.approx(accel)


def brute_time(grid: Grid, start, goal, m: DriveModel) -> float:
    """Bellman-Ford over (cell, heading) with the search's cost: length over cruise, a stop
    for every change of heading."""
    states = {(start, None): 0.0}
    changed = True
    while changed:
        changed = False
        for (cell, d), t in list(states.items()):
            for b, (dx, dy) in enumerate(DIRECTIONS):
                nb = (cell[0] + dx, cell[1] + dy)
                if not grid.is_free(*nb):
                    continue
                side = grid.is_free(cell[0] + dx, cell[1]) and grid.is_free(cell[0], cell[1] + dy)
                if dx and dy and not side:
                    continue
                nt = t + math.hypot(dx, dy) * m.cell_size / m.cruise
                if d is not None and d != b:
                    a = DIRECTIONS[d]
                    nt += m.stop_cost(abs(math.atan2(a[0] * dy - a[1] * dx, a[0] * dx + a[1] * dy)))
                if nt < states.get((nb, b), math.inf) - 1e-12:
                    states[(nb, b)] = nt
                    changed = True
    return min((t for (c, _), t in states.items() if c == goal), default=math.inf)


@settings(max_examples=60, deadline=None)
@given(st.integers(2, 7), st.integers(2, 7),
       st.lists(st.tuples(st.integers(0, 6), st.integers(0, 6)), max_size=12))
def test_the_time_search_is_optimal_for_its_model(w, h, walls):
    ends = ((0, 0), (w - 1, h - 1))
    grid = Grid.from_blocked(w, h, [(x, y) for x, y in walls if x < w and y < h and (x, y) not in ends])
    r = plan(grid, (0, 0), (w - 1, h - 1), PlanOptions(objective="time", cell_size=0.1))
    best = brute_time(grid, (0, 0), (w - 1, h - 1), DriveModel(cell_size=0.1))
    assert r.found == (best < math.inf)
    if r.found:
        # its path costs, by the same rule, what the brute force found best
        assert search_cost(r.path, DriveModel(cell_size=0.1)) == pytest.approx(best, abs=1e-9)
        assert r.drive_time["time"] <= r.drive_time["length"] + 1e-9


def search_cost(path, m: DriveModel) -> float:
    t, prev = 0.0, None
    for a, b in zip(path, path[1:]):
        d = (b[0] - a[0], b[1] - a[1])
        t += math.hypot(*d) * m.cell_size / m.cruise
        if prev is not None and prev != d:
            cross, dot = prev[0] * d[1] - prev[1] * d[0], prev[0] * d[0] + prev[1] * d[1]
            t += m.stop_cost(abs(math.atan2(cross, dot)))
        prev = d
    return t


def test_the_time_objective_prefers_fewer_turns():
    doc = load_any(ROOT / "maps" / "m02.json")
    g, s, e = doc.grid, doc.start, doc.goal
    length = plan(g, s, e, PlanOptions(cell_size=0.1))
    fast = plan(g, s, e, PlanOptions(cell_size=0.1, objective="time"))
    assert fast.drive_time["time"] < fast.drive_time["length"]
    assert fast.drive_time["length"] == pytest.approx(path_time(length.path, DriveModel(cell_size=0.1)))
    assert fast.cost >= length.cost - 1e-9  # never shorter than the shortest


@pytest.mark.parametrize("objective", ["length", "time"])
def test_robot_sim_drives_the_plan_in_the_predicted_time(objective):
    """m02 with its walls, the robot's body plan as `pathbot send` makes it: the measured
    drive time is within 10 % of the prediction, and the time path drives faster."""
    doc = load_any(ROOT / "maps" / "m02.json")
    opts = replace(doc.options, objective=objective)
    r = plan_body(doc.grid, doc.start, doc.goal, opts, doc.robot.body(doc.cell_size))
    points = to_metres(plan_waypoints(r), doc.cell_size)
    predicted = predict(points, DriveModel(cell_size=doc.cell_size))
    sim = RobotSim(time_scale=4.0)
    try:
        with RobotClient(sim.host, sim.port, timeout=10) as c:
            assert c.load_world(walls_of(doc.grid), doc.cell_size, doc.robot.radius)
            measured, status = timed_drive(c, points, walls=walls_of(doc.grid), cell_size=doc.cell_size)
    finally:
        sim.stop()
    assert status["state"] == "arrived" and status["collisions"] == "0", status
    assert measured == pytest.approx(predicted, rel=0.10), (measured, predicted)
    if objective == "time":
        assert r.drive_time["time"] < 0.8 * r.drive_time["length"]
