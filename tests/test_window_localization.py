"""The window localizes a robot with a lidar from Connect on: Send path, Start, and the robot
arrives in truth; the particles, the scan and the estimate are drawn; P and a drag set a pose
estimate; a robot carried away while it drives is stopped with the reason in the status line."""

from __future__ import annotations

import math

import pygame
import pytest
from conftest import RobotSim
from gui import Driver, shown
from test_app_link import connect, wait_frames

from pathbot.link import RobotClient

M02 = "maps/m02.json"


@pytest.fixture
def window_sim(window):
    sim = RobotSim(time_scale=4.0)
    app, d = window(M02)
    d.frames(2)
    yield app, d, sim
    app.close()
    sim.stop()


def localized(app) -> bool:
    shot = app.localization.shot
    return shot is not None and shot.estimate.status == "localized"


def state(app) -> str | None:
    return app.robot_panel.telemetry.get("status", {}).get("state")


def drive_localized(d: Driver, app, sim) -> None:
    """Connect, Send path, Start by real clicks; back once it drives, localized."""
    connect(d, app, sim)
    d.click(app.panel.send_path)
    assert wait_frames(d, lambda: "path sent" in app.status, 60), app.status
    d.click(app.panel.robot_start)
    assert wait_frames(d, lambda: localized(app) and state(app) == "driving", 60), app.status


@pytest.mark.timeout(600)
def test_connect_localizes_and_the_robot_arrives_in_truth(window_sim):
    app, d, sim = window_sim
    drive_localized(d, app, sim)
    shot = app.localization.shot
    assert len(shot.particles) > 50 and len(shot.points) > 100
    assert wait_frames(d, lambda: "localized ±" in shown(app.panel.link_state), 10)
    app.draw()
    e, v, size = shot.estimate, app.view, app.document.doc.cell_size
    cx, cy = (int(c) for c in v.to_screen(e.x / size, e.y / size))
    teal = sum(1 for x in range(cx - 30, cx + 30) for y in range(cy - 30, cy + 30)
               if app.screen.get_at((x, y))[:3] == (20, 150, 160))
    assert teal > 10, teal  # the particles, the estimate and its spread are drawn where it is
    assert wait_frames(d, lambda: state(app) in ("arrived", "blocked", "fault", "stopped"), 400), app.status
    assert state(app) == "arrived", app.status
    with RobotClient(sim.host, sim.port) as c:
        x, y, _ = c.true_pose()
        st = c.status()
    doc = app.document.doc
    gx, gy = (doc.goal[0] + 0.5) * doc.cell_size, (doc.goal[1] + 0.5) * doc.cell_size
    assert math.hypot(x - gx, y - gy) <= 0.03, (x, y, gx, gy)
    assert st["collisions"] == "0" and int(st["corrections"]) > 10, st


@pytest.mark.timeout(300)
def test_p_and_a_drag_set_the_pose_estimate(window_sim):
    app, d, sim = window_sim
    connect(d, app, sim)
    assert wait_frames(d, lambda: localized(app), 30), app.status
    d.key(pygame.K_p, char="p")
    assert "drag on the map" in app.status
    a, b = d.cell_pos(20, 20), d.cell_pos(20, 25)  # facing +y
    d.drag(a, b)
    assert app.status.startswith("pose estimate 2.0"), app.status
    assert wait_frames(d, lambda: app.localization.shot is not None
                       and abs(app.localization.shot.estimate.y - 2.05) < 0.3, 30)
    est = app.localization.shot.estimate
    assert est.status != "localized" or math.hypot(est.x - 2.05, est.y - 2.05) > 0.2  # nothing there fits
    grid = app.document.doc.grid
    assert grid.is_free(20, 20) and grid.is_free(20, 21)  # the drag painted no wall


@pytest.mark.timeout(300)
def test_a_robot_carried_away_is_stopped_and_the_window_says_why(window_sim):
    app, d, sim = window_sim
    drive_localized(d, app, sim)
    with RobotClient(sim.host, sim.port) as c:
        c.request("simKidnap 1.7 1.75 1.0")
    assert wait_frames(d, lambda: app.status.startswith("robot lost"), 60), app.status
    assert app.status_error and "rather than drive blind" in app.status
    assert wait_frames(d, lambda: state(app) == "stopped", 30), app.robot_panel.telemetry
    with RobotClient(sim.host, sim.port) as c:
        assert c.status()["collisions"] == "0"


@pytest.mark.timeout(300)
def test_no_lidar_is_said_once_and_the_link_still_works(window):
    sim = RobotSim(time_scale=4.0, extra=("--lidar", "none"))
    app, d = window(M02)
    try:
        d.frames(2)
        connect(d, app, sim)
        assert wait_frames(d, lambda: app.localization.available is False, 20), app.status
        assert app.link.ticker is None  # no more getScan
        assert "no lidar" in shown(app.panel.link_state) or "no lidar" in app.status
    finally:
        app.close()
        sim.stop()
