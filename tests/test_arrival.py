"""Plan, send, arrive: with default settings the robot reaches the goal on every bundled map,
against robot-sim with the map's walls, through ``pathbot send --wait`` and through the
window; also on a host whose cores are busy, after an edit, and it says why when it stops."""

from __future__ import annotations

import contextlib
import math
import multiprocessing
import os
import subprocess
import sys

import pytest
from conftest import ROOT, RobotSim
from gui import Driver, shown
from test_app_link import connect, wait_frames

from pathbot.link import RobotClient
from pathbot.link.protocol import parse_status
from pathbot.maps.loader import load_any

MAPS = ["maps/m02.json", "maps/warehouse.json", "maps/campus256.json"]
# the laptop localizes as the robot drives: at 8 times real time it keeps up with most scans
SCALE = {"maps/m02.json": 8.0, "maps/warehouse.json": 8.0, "maps/campus256.json": 8.0}


def world_sim(map_path: str, time_scale: float) -> RobotSim:
    """robot-sim started with the map's walls, as ``pathbot sim --robot-sim`` starts it."""
    from pathbot.link.robot_sim import world_args
    return RobotSim(time_scale=time_scale, extra=tuple(world_args(load_any(map_path))))


@contextlib.contextmanager
def window(map_path: str, sim: RobotSim):
    """The real window on ``map_path``, connected to ``sim`` through its panel."""
    from pathbot.app.app import App
    app = App(map_path, save_on_close=False)
    try:
        d = Driver(app)
        d.frames(2)
        connect(d, app, sim)
        yield app, d
    finally:
        app.close()
        sim.stop()


def send_and_start(d: Driver, app) -> None:
    """Send path, then the robot panel's Start, by real clicks; the robot is driving then."""
    d.click(app.panel.send_path)
    assert wait_frames(d, lambda: "path sent" in app.status, 60), app.status
    d.click(app.panel.robot_start)
    assert wait_frames(d, lambda: app.status == "robot driving the path", 60), app.status


def sim_stats(c: RobotClient) -> dict[str, str]:
    return parse_status(c.request("simStats"))


def check_arrived(sim: RobotSim, map_path: str) -> None:
    """arrived, no collision, robot-sim's true pose within the map's goal tolerance."""
    doc = load_any(map_path)
    with RobotClient(sim.host, sim.port) as c:
        st = c.status()
        x, y, _ = c.true_pose()
        stats = sim_stats(c)
    gx, gy = ((doc.goal[0] + 0.5) * doc.cell_size, (doc.goal[1] + 0.5) * doc.cell_size)
    assert st["state"] == "arrived", st
    assert st["collisions"] == "0", st
    assert math.hypot(x - gx, y - gy) <= doc.robot.tolerance * doc.cell_size, (x, y, gx, gy)
    assert stats["watchdog_trips"] == "0", stats
    # the true pose stayed in the clearance margin around the sent line
    assert float(stats["xtrack_max_m"]) < doc.robot.clearance, stats


def send(map_path: str, sim: RobotSim, timeout: float = 900) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pathbot.cli", "send", map_path, "--robot", sim.address,
                           "--wait", "--timeout", str(timeout)], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout + 60)


@pytest.mark.timeout(1200)
@pytest.mark.parametrize("map_path", MAPS)
def test_pathbot_send_wait_arrives_with_the_defaults(map_path):
    sim = world_sim(map_path, SCALE[map_path])
    try:
        p = send(map_path, sim)
        assert p.returncode == 0, p.stdout + p.stderr
        assert "state arrived" in p.stdout
        check_arrived(sim, map_path)
    finally:
        sim.stop()


@pytest.mark.timeout(1200)
@pytest.mark.parametrize("map_path", MAPS)
def test_the_window_sends_and_the_robot_arrives_with_the_defaults(map_path):
    sim = world_sim(map_path, SCALE[map_path])
    with window(map_path, sim) as (app, d):
        d.click(app.panel.send_path)  # no Find first: Send path plans the robot's path itself
        assert wait_frames(d, lambda: "path sent" in app.status, 60), app.status
        assert shown(app.panel.inflate) == "Robot body" and app.panel.inflate.get_state()
        assert app.plans.result.options.body and app.plans.inflated  # the robot's plan, inflated cells shown
        d.click(app.panel.robot_start)
        state = lambda: app.robot_panel.telemetry.get("status", {}).get("state")  # noqa: E731
        assert wait_frames(d, lambda: state() in ("arrived", "blocked", "fault"), 900), app.status
        assert state() == "arrived", app.robot_panel.telemetry
        check_arrived(sim, map_path)


def _busy(parent: int) -> None:
    """A busy loop that ends with the test's process (killed, it does not leak)."""
    n = 0
    while n % 1_000_000 or os.getppid() == parent:
        n += 1


@pytest.mark.timeout(1200)
def test_arrives_while_every_core_is_busy():
    """Simulated time runs in lock-step: a busy host slows the run, it never trips the
    watchdog or changes where the robot ends (three busy loops a core, as in issue 19)."""
    hogs = [multiprocessing.Process(target=_busy, args=(os.getpid(),), daemon=True)
            for _ in range(3 * (os.cpu_count() or 2))]
    for h in hogs:
        h.start()
    sim = world_sim("maps/warehouse.json", 8.0)
    try:
        p = send("maps/warehouse.json", sim)
        assert p.returncode == 0, p.stdout + p.stderr
        check_arrived(sim, "maps/warehouse.json")
    finally:
        for h in hogs:
            h.terminate()
        sim.stop()


@pytest.mark.timeout(600)
def test_an_edit_after_robot_sim_started_reaches_robot_sim():
    """robot-sim starts with m02's walls; a gap erased in the editor is where the robot drives."""
    sim = world_sim("maps/m02.json", 20.0)
    with window("maps/m02.json", sim) as (app, d):
        d.drag(d.cell_pos(8, 9), d.cell_pos(8, 15), button=3)  # right-drag erases the wall
        assert all(app.document.doc.grid.is_free(8, y) for y in range(9, 16))
        d.click(app.panel.send_path)
        assert wait_frames(d, lambda: "path sent" in app.status, 60), app.status
        assert any(x == 8 and 9 <= y <= 15 for x, y in app.plans.result.path)  # through the gap
        d.click(app.panel.robot_start)
        state = lambda: app.robot_panel.telemetry.get("status", {}).get("state")  # noqa: E731
        assert wait_frames(d, lambda: state() in ("arrived", "blocked", "fault"), 300), app.status
        check_arrived(sim, "maps/m02.json")


def _walls_everywhere(doc) -> list[list[bool]]:
    """A world with no free cell: the robot is blocked at its first move."""
    return [[True] * doc.grid.width for _ in range(doc.grid.height)]


@pytest.mark.timeout(300)
def test_send_wait_stops_waiting_when_the_robot_is_blocked_or_faults():
    doc = load_any("maps/m02.json")
    walls = _walls_everywhere(doc)
    for spoil, words in ((lambda c: c.load_world(walls, doc.cell_size, 0.07), "touched a wall"),
                         (lambda c: c.request("simStall 1000"), "motor watchdog")):
        sim = RobotSim(time_scale=2.0)
        try:
            p = subprocess.Popen([sys.executable, "-m", "pathbot.cli", "send", "maps/m02.json",
                                  "--robot", sim.address, "--wait", "--timeout", "250"], cwd=ROOT,
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            assert p.stdout.readline().startswith("sent ")
            with RobotClient(sim.host, sim.port, timeout=10) as c:
                spoil(c)
            out, err = p.communicate(timeout=200)
            assert p.returncode == 1, out + err  # at once: well before its --timeout of 250 s
            assert words in err, err
        finally:
            sim.stop()


@pytest.mark.timeout(300)
def test_the_window_says_why_the_robot_stopped():
    sim = RobotSim(time_scale=2.0)
    with window("maps/m02.json", sim) as (app, d):
        send_and_start(d, app)
        with RobotClient(sim.host, sim.port, timeout=10) as c:
            c.request("simStall 1000")
        assert wait_frames(d, lambda: app.status.startswith("robot fault"), 60), app.status
        assert "motor watchdog: the control loop ran" in app.status and app.status_error
        assert "(motor watchdog" in shown(app.panel.link_state)
        # a pack run down while it drives
        send_and_start(d, app)
        with RobotClient(sim.host, sim.port, timeout=10) as c:
            c.request("simBattery 12.4")
        assert wait_frames(d, lambda: app.status.startswith("robot stopped"), 60), app.status
        assert app.status == "robot stopped: the battery reached its cutoff" and app.status_error
        with RobotClient(sim.host, sim.port, timeout=10) as c:
            c.request("simBattery 16.5")  # a fresh pack
            # the robot averages its pack over 10 control periods: wait until it reads the new one
            assert wait_frames(d, lambda: c.status()["battery_level"] == "ok", 120)
        # a wall painted across its way while it drives: the window stops it and says why
        send_and_start(d, app)
        d.drag(d.cell_pos(4, 26), d.cell_pos(10, 26))  # across the run down x = 7
        assert wait_frames(d, lambda: "robot_stopped_edit" in app.status_line.log, 30), app.status
        assert wait_frames(d, lambda: app.robot_panel.telemetry["status"].get("state") != "driving", 30)
        # driven into that wall by hand: robot-sim has it, and the window shows where it touched
        with RobotClient(sim.host, sim.port, timeout=10) as c:
            c.request("simKidnap 0.75 2.45 1.5708")  # cell (7, 24), heading down towards the wall
        d.key(__import__("pygame").K_w, up=False)
        assert wait_frames(d, lambda: app.status.startswith("robot blocked"), 60), app.status
        d.key_up(__import__("pygame").K_w)
        assert "touched a wall at" in app.status and app.status_error
        (cx, cy), (wx, wy) = app.robot_panel.contact()
        x, y, _ = app.robot_panel.telemetry["true"]
        assert (cx, cy) == pytest.approx((x / 0.1, y / 0.1))
        assert wy == pytest.approx(26.0) and 4 <= wx <= 11  # on the painted wall's edge
        assert math.hypot(wx - cx, wy - cy) <= 0.7 + 0.3  # the disc (0.7 cells) touches it
