"""Exploring the unknown: the range sensor, `pathbot explore` on the bundled maps, the
Explore mode with a painted obstacle, and robot-sim's walls, scans and an end-to-end run."""

from __future__ import annotations

import math
import random
import subprocess
import sys
import time

import pytest
from conftest import ROOT, RobotSim
from test_robot_sim import Line, status, wait_until

from pathbot.maps.loader import load_any
from pathbot.planning import Grid
from pathbot.session import read_log
from pathbot.sim.rangefinder import SensorSpec, cast


def run_cli(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "pathbot.cli", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)


def report(text: str) -> dict[str, str]:
    return dict(line.split(" ", 1) for line in text.splitlines() if " " in line)


def test_rays_stop_at_the_first_wall_exactly():
    rng = random.Random(3)
    for _ in range(300):
        g = Grid(12, 12)
        for _ in range(30):
            g.set_blocked(rng.randrange(12), rng.randrange(12))
        x, y = rng.uniform(0.1, 11.9), rng.uniform(0.1, 11.9)
        if not g.is_free(math.floor(x), math.floor(y)):
            continue
        a = rng.uniform(-math.pi, math.pi)
        ray = cast(g, x, y, a, 30.0)
        # brute force: walk the ray in tiny steps
        t, hit = 0.0, None
        while t < 30.0:
            cx, cy = math.floor(x + math.cos(a) * t), math.floor(y + math.sin(a) * t)
            if not g.in_bounds(cx, cy):
                break
            if not g.is_free(cx, cy):
                hit = (cx, cy)
                break
            t += 1e-4
        assert ray.hit == hit
        if hit:
            assert abs(ray.distance - t) < 2e-4
    with pytest.raises(ValueError):
        SensorSpec(rays=0)


@pytest.mark.parametrize("name", ["m02", "warehouse", "campus256"])
def test_explore_reaches_the_goal_on_the_bundled_maps(name):
    p = run_cli("explore", f"maps/{name}.json", "--headless")
    r = report(p.stdout)
    assert p.returncode == 0, p.stdout + p.stderr
    assert r["reached"] == "yes" and r["collisions"] == "0" and int(r["replans"]) > 0
    assert "optimal" in r["distance"] and float(r["median_replan_ms"]) > 0


def test_explore_with_inflation_and_a_narrow_sensor():
    p = run_cli("explore", "maps/m02.json", "--headless", "--inflate", "0.7", "--rays", "9",
                "--fov", "60", "--range", "0.5")
    r = report(p.stdout)
    assert r["reached"] == "yes" and r["collisions"] == "0", p.stdout


def test_explore_says_unreachable_with_the_reason(tmp_path):
    (tmp_path / "g.txt").write_text("........\n........\n.....###\n.....#..\n.....#..\n")
    (tmp_path / "m.json").write_text('{"map": {"grid": "g.txt", "start": [0, 0], "goal": [7, 4]}}')
    p = run_cli("explore", tmp_path / "m.json", "--headless")
    r = report(p.stdout)
    assert p.returncode == 1 and r["reached"] == "no" and "unreachable" in r["reason"]
    assert r["collisions"] == "0"
    p = run_cli("explore", "maps/m02.json", "--headless", "--goal", "0,0")
    assert p.returncode == 2 and "not a free cell" in p.stderr


def test_explore_mode_goes_around_a_wall_painted_in_front_of_it(window):

    app, d = window("maps/m02.json", save_on_close=False)
    d.frames(2)
    d.click(app.panel.explore)
    e = app.explorer
    assert e is not None and "exploring" in app.status
    end = time.monotonic() + 20
    while len(e.trail) < 8 and time.monotonic() < end:
        d.frames(1, dt=1 / 30)
    ahead = e.path[4] if len(e.path) > 4 else e.path[-1]
    replans = e.report.replans
    x, y = ahead
    d.drag(d.cell_pos(x - 1, y), d.cell_pos(x + 1, y))  # a wall across its way
    assert not app.document.doc.grid.is_free(x, y)
    while not e.done and time.monotonic() < end + 30:
        d.frames(1, dt=1 / 30)
    assert e.report.reached and e.report.collisions == 0
    assert e.report.replans > replans and (x, y) in e.known_walls()
    assert "reached the goal" in app.status


@pytest.fixture
def walled_sim(tmp_path):
    world = tmp_path / "w.map"
    world.write_text("type octile\nheight 5\nwidth 10\nmap\n" + "..........\n" * 2 +
                     ".......@..\n" + "..........\n" * 2)
    sim = RobotSim(time_scale=10.0, extra=("--map", str(world), "--cell-size", "0.1",
                                           "--radius", "0.07"))
    yield sim
    sim.stop()


def test_robot_sim_stops_at_a_wall_and_counts_it(walled_sim):
    c = Line(walled_sim.port)
    assert c.ask("setPose 0.25 0.25 0") == "ok"
    assert status(c)["collisions"] == "0"
    assert c.ask("setDeadman 0") == "ok" and c.ask("setSpeed 6 6") == "ok"
    assert wait_until(lambda: status(c)["state"] == "blocked", 10)
    x, y, _ = (float(v) for v in c.ask("simTruePose").split())
    assert x < 0.7 - 0.07 + 0.01 and status(c)["collisions"] == "1"  # it stopped at the wall
    dist = [float(v) for v in c.ask("simScan 3 90 2").split()]
    assert len(dist) == 3 and abs(dist[1] - (0.7 - x)) < 0.01  # straight ahead: the wall
    assert c.ask("simScan 0 90 2").startswith("error out of range")


def test_robot_sim_without_a_map_has_no_walls(robot_sim):
    c = Line(robot_sim.port)
    assert c.ask("simScan 3 90 2").startswith("error no map")
    assert status(c)["collisions"] == "0"


def test_explore_end_to_end_against_robot_sim(tmp_path):
    world = tmp_path / "m02.map"
    assert run_cli("convert", "maps/m02.json", world).returncode == 0
    sim = RobotSim(time_scale=10.0, extra=("--map", str(world), "--cell-size", "0.1",
                                           "--radius", "0.07"))
    try:
        log = tmp_path / "explore.jsonl"
        p = run_cli("explore", "maps/m02.json", "--robot", sim.address, "--record", log, timeout=240)
        r = report(p.stdout)
        assert p.returncode == 0, p.stdout + p.stderr
        assert r["reached"] == "yes" and r["collisions"] == "0"
        # every wall learned from simScan is a wall of the true map (a ray clipping a corner
        # once put false walls in the free cells beside them)
        truth = load_any("maps/m02.json").grid
        learned = [tuple(c) for e in read_log(log).of("explore") for c in e["walls"]]
        assert len(learned) > 100
        assert [c for c in learned if truth.is_free(*c)] == []
        c = Line(sim.port)
        assert status(c)["collisions"] == "0"
        x, y, _ = (float(v) for v in c.ask("simTruePose").split())
        assert math.hypot(x - 3.15, y - 1.75) < 0.1  # at the goal cell (31, 17)
    finally:
        sim.stop()


class _ScanOnly:
    """robot-sim's true pose and one simScan reply, as fixed answers."""

    def __init__(self, pose, reply):
        self.pose, self.reply = pose, reply

    def true_pose(self):
        return self.pose

    def request(self, line):
        assert line.startswith("simScan")
        return self.reply


@pytest.mark.parametrize("angle, reply, wall", [
    (0.0, "0.050000", (1, 0)),                    # straight at the face of (1, 0)
    (math.pi / 4, "0.070711", None),              # through the corner (1, 1): three cells at once
])
def test_a_scan_marks_the_cell_a_ray_stopped_in_and_nothing_at_a_corner(angle, reply, wall):
    from pathbot.link.explore import RobotExplorer
    from pathbot.planning import PlanOptions
    e = RobotExplorer(_ScanOnly((0.05, 0.05, angle), reply), Grid(4, 4), (0, 0), (3, 3),
                      PlanOptions(), SensorSpec(1, 10.0, 1.0), 0.1)
    learned = e._scan(1, 10.0)
    assert learned == ([] if wall is None else [(wall, True)])
    observed = {(i % 4, i // 4) for i, v in enumerate(e.observed) if v}
    assert observed == {(0, 0)} | ({wall} if wall else set())  # a corner's cells stay unseen


@pytest.mark.parametrize("pose", ["garbage", "1 2", "1 inf 0", "nan 0 0", "1e999 0 0"])
def test_explore_on_a_robot_with_a_malformed_pose_is_one_line(pose):
    from fakeserver import line_server

    def robot(conn, line):
        if line == "simTruePose":
            conn.sendall(pose.encode() + b"\n")
        elif line == "getStatus":
            conn.sendall(b"mode=auto state=idle collisions=0\n")
        elif line.startswith("simScan"):
            conn.sendall(b" ".join([b"1.0"] * 31) + b"\n")
        else:
            conn.sendall(b"ok\n")
    s = line_server(robot)
    try:
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "explore", "maps/m02.json",
                            "--robot", s.address], cwd=ROOT, capture_output=True, text=True,
                           timeout=60)
    finally:
        s.close()
    assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr
    assert "malformed reply" in p.stderr and "Traceback" not in p.stderr
