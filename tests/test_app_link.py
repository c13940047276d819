"""The simulator window and the real robot-sim: connect, send, drive, telemetry, lost link."""

from __future__ import annotations

import math
import time

import pygame
import pytest
from gui import Driver, shown

from pathbot.link import RobotClient


def wait_frames(d: Driver, pred, seconds: float) -> bool:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        d.frames(1)
        if pred():
            return True
        time.sleep(0.005)
    return False


def connect(d: Driver, app, sim) -> None:
    d.type_into(app.panel.port, str(sim.port))
    d.click(app.panel.connect)
    assert wait_frames(d, lambda: app.robot_panel.telemetry, 5), app.status
    assert "connected" in shown(app.panel.link_state) and "rtt" in shown(app.panel.link_state)


@pytest.fixture
def sim4():
    from conftest import RobotSim
    sim = RobotSim(time_scale=4.0)  # slow enough for 4 Hz telemetry to draw a trail
    yield sim
    sim.stop()


def driving(window, sim):
    """The window connected to ``sim``, its path planned, sent and started by real clicks."""
    app, d = window("maps/m02.json", save_on_close=False)
    d.frames(2)
    connect(d, app, sim)
    d.click(app.panel.find)
    d.click(app.panel.send_path)
    assert wait_frames(d, lambda: "path sent" in app.status, 5), app.status
    d.click(app.panel.robot_start)
    return app, d


def test_send_path_and_the_telemetry_marker_reaches_the_goal(window, sim4):
    app, d = driving(window, sim4)
    gx, gy = (31.5 * 0.1, 17.5 * 0.1)
    assert wait_frames(d, lambda: app.status == "robot driving the path", 5), app.status
    assert wait_frames(d, lambda: app.robot_panel.telemetry.get("status", {}).get("state") == "arrived", 30)
    wait_frames(d, lambda: False, 0.3)
    assert app.status == "robot arrived" and not app.status_error  # the old news is gone
    t = app.robot_panel.telemetry
    assert math.hypot(t["x"] - gx, t["y"] - gy) < 0.05
    assert len(app.robot_panel.reported_trail) > 15
    err = app.robot_panel.cross_track_error()
    # within 3 cm of the planned path: the follower stops at each corner and turns on the
    # spot (it turned 4 cm before a corner once, 5.03 cm off seen then)
    assert err is not None and err * 0.1 < 0.03
    assert "xte" in shown(app.panel.telemetry[1])
    # driven by hand, the robot is on no path: no cross-track error is shown
    d.click_at(d.cell_pos(20, 20))  # focus leaves the text entries
    d.key(pygame.K_w)
    assert wait_frames(d, lambda: app.robot_panel.telemetry["status"].get("mode") == "manual", 10)
    wait_frames(d, lambda: False, 0.3)
    assert "xte" not in shown(app.panel.telemetry[1])


def test_w_key_drives_and_release_stops(window, robot_sim):
    app, d = window("maps/m02.json", save_on_close=False)
    d.frames(2)
    connect(d, app, robot_sim)
    d.click_at(d.cell_pos(20, 20))  # focus leaves the text entries
    watcher = RobotClient(robot_sim.host, robot_sim.port).connect()
    x0 = watcher.pose()[0]
    d.key(pygame.K_w, up=False)
    # held for 1.2 s: well past the 500 ms deadman, so the repeats keep it going
    assert wait_frames(d, lambda: False, 1.2) is False
    left, right = watcher.wheel_speeds()
    assert left > 3 and right > 3
    assert watcher.status()["state"] == "driving"
    assert app.status == "robot driving by hand"
    d.key_up(pygame.K_w)
    wait_frames(d, lambda: False, 0.3)
    assert watcher.status()["state"] in ("idle", "stopped")
    assert wait_frames(d, lambda: max(map(abs, watcher.wheel_speeds())) < 0.1, 3)
    assert watcher.pose()[0] > x0 + 0.05
    watcher.close()


def test_killing_robot_sim_mid_drive_leaves_the_app_running(window, fast_sim):
    app, d = window("maps/m02.json", save_on_close=False)
    d.frames(2)
    connect(d, app, fast_sim)
    d.click(app.panel.send_path)
    assert wait_frames(d, lambda: "path sent" in app.status, 5)
    d.click(app.panel.robot_start)
    wait_frames(d, lambda: False, 0.5)
    fast_sim.stop()
    # the worker drops the link on its thread; its events reach the window on a later frame
    assert wait_frames(d, lambda: not app.link.connected and app.status_error, 5), app.status
    assert app.running
    assert app.status.startswith("lost link to the robot")
    assert shown(app.panel.link_state) == "link lost" and app.robot_panel.link_colour() == (220, 70, 60)
    assert shown(app.panel.connect) == "Connect"
    d.click(app.panel.connect)  # reconnecting to a dead robot is an error line, not a crash
    assert wait_frames(d, lambda: "refused" in app.status, 5), app.status


def test_refused_connect_shows_in_the_status_line(window):
    app, d = window("maps/m02.json", save_on_close=False)
    d.frames(2)
    d.type_into(app.panel.port, "1")
    d.click(app.panel.connect)
    assert wait_frames(d, lambda: "refused" in app.status, 5), app.status
    assert app.status_error and app.running


def test_drive_tool_headless(robot_sim):
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
    import drive
    w = drive.DriveWindow(robot_sim.host, robot_sim.port)
    try:
        end = time.monotonic() + 5
        while time.monotonic() < end and "rtt" not in shown(w.state):
            w.frame()
        pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_w, mod=0, unicode="w",
                                             scancode=0))
        with RobotClient(robot_sim.host, robot_sim.port) as c:
            end = time.monotonic() + 3
            while time.monotonic() < end and c.wheel_speeds()[0] < 2:
                w.frame()
            assert c.wheel_speeds()[0] > 2
            end = time.monotonic() + 2
            while time.monotonic() < end and "+" not in shown(w.wheels):
                w.frame()
            assert "wheels" in shown(w.wheels) and "L +" in shown(w.wheels)
    finally:
        w.close()


def test_the_key_field_unlocks_a_keyed_robot(window, tmp_path):
    app, d = window("maps/m02.json", save_on_close=False)
    from conftest import RobotSim
    key = tmp_path / "robot.key"
    key.write_text("gui key\n")
    sim = RobotSim(time_scale=4.0, extra=("--key-file", str(key)))
    try:
        d.frames(2)
        d.type_into(app.panel.port, str(sim.port))
        d.type_into(app.panel.key, "not it")
        d.click(app.panel.connect)
        assert wait_frames(d, lambda: "refused the key" in app.status, 5), app.status
        d.type_into(app.panel.key, "gui key")
        d.click(app.panel.connect)
        assert wait_frames(d, lambda: app.robot_panel.telemetry, 5), app.status
        assert app.robot_panel.telemetry["status"]["auth"] == "on"
        assert app.panel.key.is_text_hidden  # typed as dots
    finally:
        sim.stop()


def test_drive_tool_connects_from_its_fields(robot_sim):
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
    import drive
    from gui import Driver
    w = drive.DriveWindow("127.0.0.1", 1)  # nothing listens there
    try:
        end = time.monotonic() + 5
        while time.monotonic() < end and "refused" not in shown(w.state):
            w.frame()
        assert "refused" in shown(w.state) or "error" in shown(w.state)

        class Shim:  # the gui Driver drives any object with frame(dt)
            def __init__(self, win):
                self.win = win

            def frame(self, dt=None):
                self.win.frame()
        d = Driver(Shim(w))
        d.type_into(w.port, str(robot_sim.port))
        d.click(w.connect_button)
        end = time.monotonic() + 5
        while time.monotonic() < end and "rtt" not in shown(w.state):
            w.frame()
        assert "connected" in shown(w.state)
    finally:
        w.close()


def test_a_wall_painted_on_the_path_ahead_stops_the_driving_robot(window, sim4):
    """The robot used to keep its old path and hit the wall painted across it (collisions=1)."""
    app, d = driving(window, sim4)
    assert wait_frames(d, lambda: app.robot_panel.telemetry["status"].get("state") == "driving", 10)
    far = app.robot_panel.sent_path[-2]  # a turn point near the goal: still ahead of the robot
    d.drag(d.cell_pos(far[0], far[1] - 2), d.cell_pos(far[0], far[1] + 2))  # a wall across it
    assert wait_frames(d, lambda: "robot_stopped_edit" in app.status_line.log, 5), app.status_line.log
    assert wait_frames(d, lambda: app.robot_panel.telemetry["status"].get("state") != "driving", 5)
    with RobotClient(sim4.host, sim4.port) as c:
        assert c.status()["collisions"] == "0"


def test_a_still_robot_s_telemetry_redraws_nothing(window, robot_sim):
    """Polls of a robot that stands still change nothing drawn but its corrected pose (the
    window redrew on every poll, whatever changed, before)."""
    app, d = window("maps/m02.json", save_on_close=False)
    d.frames(2)
    connect(d, app, robot_sim)

    def picture():
        k = list(app.scene.key())
        # the robot panel's part without the pose, which the localizer corrects by a
        # millimetre or so every scan, and the rtt line, which may change on a loaded host
        rp = list(k[3])
        rp[0] = rp[1] = rp[2] = rp[7] = rp[-2] = rp[-1] = None
        k[3], k[4], k[10] = tuple(rp), None, None  # and the trail and the localizer's shots
        return tuple(k)
    seen, polls, last = set(), 0, id(app.robot_panel.telemetry)
    while polls < 15:
        d.frames(1)
        if id(app.robot_panel.telemetry) != last:
            polls, last = polls + 1, id(app.robot_panel.telemetry)
            if polls > 3:  # after the connection's news (robot placed, localized)
                seen.add(repr(picture()))
    assert len(seen) <= 2, seen  # the battery's shown hundredth of a volt may tick once
