"""The Tuning window, the live plots and the Faults menu, driven with real events against
robot-sim: tune a gain, see the step response change, save it, restart robot-sim, find it kept."""

from __future__ import annotations

import pytest
from conftest import RobotSim
from gui import Driver, shown
from test_app_link import connect, wait_frames

from pathbot.app.app import App


def open_tuning(d: Driver, app):
    d.click(app.panel.tuning_open)
    assert wait_frames(d, lambda: app.tools.tuning is not None and app.tools.tuning.entries, 60)
    return app.tools.tuning


def step(d: Driver, app, tuning) -> dict:
    before = tuning.response
    d.click(tuning.run)
    assert wait_frames(d, lambda: tuning.response is not before and tuning.response is not None, 60), \
        app.status
    return tuning.response.metrics()


def test_tune_see_the_step_change_save_restart_and_find_it_kept(window, tmp_path):
    app, d = window("maps/m02.json", save_on_close=False)
    sim = RobotSim(time_scale=10.0, extra=("--state-dir", str(tmp_path)))
    try:
        connect(d, app, sim)
        tuning = open_tuning(d, app)
        soft = step(d, app, tuning)
        assert "overshoot" in shown(tuning.metrics)
        blank = tuning.plot_surface.copy()
        d.type_into(tuning.entries["pid_kp"], "10")
        d.click(tuning.apply)
        assert wait_frames(d, lambda: "parameters set" in app.status, 60), app.status
        stiff = step(d, app, tuning)
        assert stiff["overshoot_pct"] < soft["overshoot_pct"]  # the change shows at once
        assert tuning.plot_surface.get_at((300, 100)) is not None and blank.get_size() == (600, 210)
        d.click(tuning.save)
        assert wait_frames(d, lambda: "saved" in app.status, 60), app.status
        # robot-sim's saved set is the user's, for every clone's make run: the window says where
        assert "params_saved_sim" in app.status_line.log and "Reset to defaults" in app.status
    finally:
        sim.stop()
    sim = RobotSim(time_scale=10.0, extra=("--state-dir", str(tmp_path)))
    try:
        d.click(app.panel.connect)  # the link was lost: Connect again, to the new robot-sim
        d.type_into(app.panel.port, str(sim.port))
        d.click(app.panel.connect)
        assert wait_frames(d, lambda: app.link.connected and app.robot_panel.telemetry, 10), app.status
        d.click(tuning.reload_b)
        assert wait_frames(d, lambda: tuning.entries and tuning.entries["pid_kp"].get_text() == "10", 60), \
            tuning.entries["pid_kp"].get_text()
        d.click(tuning.reset)
        assert wait_frames(d, lambda: "defaults" in app.status, 60), app.status
        assert tuning.entries["pid_kp"].get_text() == "0.610352"
    finally:
        sim.stop()


def test_a_value_out_of_range_is_refused_in_the_window(window, fast_sim):
    app, d = window("maps/m02.json", save_on_close=False)
    connect(d, app, fast_sim)
    tuning = open_tuning(d, app)
    d.type_into(tuning.entries["top_speed"], "99")
    d.click(tuning.apply)
    assert app.status_error and "top_speed takes 0.5..50" in app.status


def test_live_plots_fill_with_telemetry_and_stop_polling_when_closed(window, fast_sim):
    app, d = window("maps/m02.json", save_on_close=False)
    connect(d, app, fast_sim)
    d.click(app.panel.plots_open)
    plots = app.tools.plots
    assert app.link.fast_interval == pytest.approx(0.05)  # 20 samples a second asked for
    for button in (app.panel.send_path, app.panel.robot_start):  # the window leaves them in view
        assert not plots.window.rect.colliderect(button.rect)
    d.key(__import__("pygame").K_w, up=False)
    assert wait_frames(d, lambda: len(plots.samples) >= 20 and any(s["left"] > 1 for s in plots.samples), 60)
    d.key_up(__import__("pygame").K_w)
    assert plots.samples[-1]["t_ms"] - plots.samples[0]["t_ms"] <= 30_000
    d.click(app.panel.plots_open)
    assert app.tools.plots is None and app.link.fast_interval is None


def test_the_faults_menu_injects_a_dead_encoder_and_the_window_says_it(window, robot_sim):
    app, d = window("maps/m02.json", save_on_close=False)
    connect(d, app, robot_sim)  # real time: the held W key outpaces the deadman
    assert wait_frames(d, lambda: "robot_placed" in app.status_line.log
                       or app.robot_panel.world_sent is False, 10)
    d.choose(app.panel.faults, "left encoder dead")
    assert wait_frames(d, lambda: "fault_injected" in app.status_line.log, 60), app.status
    assert "robot-sim: encoder-dead L" in app.status
    d.key(__import__("pygame").K_w, up=False)
    assert wait_frames(d, lambda: "fault" in shown(app.panel.link_state), 30), list(app.status_line.log)
    d.key_up(__import__("pygame").K_w)
    assert "robot_fault_why" in app.status_line.log
    # the panel's line shows as much as fits, cut after a word (the status line said it all,
    # until a held key's last repeat was answered with the fault)
    assert shown(app.panel.link_state).startswith("manual fault (left encoder")
    # the window can restart it: clear faults clears robot-sim's and the robot's latched one
    d.choose(app.panel.faults, "clear faults (and the robot's)")
    assert wait_frames(d, lambda: "fault_cleared" in app.status_line.log, 60), app.status
    assert wait_frames(d, lambda: "fault" not in shown(app.panel.link_state), 30)
    d.key(__import__("pygame").K_w, up=False)
    assert wait_frames(d, lambda: app.robot_panel.telemetry["status"].get("state") == "driving", 30)
    d.key_up(__import__("pygame").K_w)
    d.choose(app.panel.faults, "clear faults (and the robot's)")
    assert wait_frames(d, lambda: "no_fault" in app.status_line.log, 60), app.status


def test_calibrate_in_the_window_fixes_a_mis_set_radius_on_robot_sim(window):
    app, d = window("maps/m02.json", save_on_close=False)
    sim = RobotSim(time_scale=20.0)
    try:
        connect(d, app, sim)
        assert wait_frames(d, lambda: "robot_placed" in app.status_line.log
                       or app.robot_panel.world_sent is False, 10)
        d.choose(app.panel.faults, "left radius +3 %")
        assert wait_frames(d, lambda: "fault_injected" in app.status_line.log, 60), app.status
        tuning = open_tuning(d, app)
        d.click(tuning.calibration.button)
        assert wait_frames(d, lambda: "calibrated" in app.status_line.log, 300), app.status
        left = float(tuning.entries["wheel_radius_left"].get_text())
        right = float(tuning.entries["wheel_radius_right"].get_text())
        assert left / right == pytest.approx(1.03, rel=0.01)
        assert "->" in shown(tuning.calibration.label)
    finally:
        sim.stop()


def test_calibrate_on_a_real_robot_asks_where_it_stopped(monkeypatch):
    """Without robot-sim's true pose (a real robot) the window drives one square, asks where
    the robot stopped, drives the other, asks again and sets the correction. Here robot-sim
    plays the real robot, and the test measures its true pose as a person would, with a tape."""
    import math

    from pathbot.link import RobotClient, RobotError

    def no_true_pose(self):
        raise RobotError("simTruePose", "unknown command: simTruePose")
    monkeypatch.setattr(RobotClient, "true_pose", no_true_pose)
    app = App(None, save_on_close=False, ask_on_close=False)  # a blank 3.5 m floor
    sim = RobotSim(time_scale=20.0)
    try:
        d = Driver(app)
        connect(d, app, sim)
        tape = RobotClient(sim.host, sim.port).connect()
        tape._ok("simFault radius L 1.03")
        tape._ok("setPose 1.75 1.75 0")
        tape._ok("setParam fix_gain 0")  # a real robot has no pose fix
        tuning = open_tuning(d, app)
        for direction in ("cw", "ccw"):
            if direction == "cw":
                d.click(tuning.calibration.button)
            assert wait_frames(d, lambda want=direction: tuning.calibration.asking == want, 120), app.status
            assert "calibrate_measure" in app.status_line.log
            x, y, _ = (float(v) for v in tape.request("simTruePose").split())
            d.type_into(tuning.calibration.forward, f"{(x - 1.75) * 100:.1f}")  # the start faced +x
            d.type_into(tuning.calibration.right, f"{(y - 1.75) * 100:.1f}")
            d.click(tuning.calibration.ok)
            if direction == "cw":
                tape._ok("setPose 1.75 1.75 0")  # back on the start mark, as a person would put it
        assert wait_frames(d, lambda: "calibrated" in app.status_line.log, 60), app.status
        left = float(tuning.entries["wheel_radius_left"].get_text())
        right = float(tuning.entries["wheel_radius_right"].get_text())
        assert left / right == pytest.approx(1.03, rel=0.01)
        assert math.isfinite(float(tuning.entries["track_width"].get_text()))
        tape.close()
    finally:
        sim.stop()
        app.close()


def test_the_tuning_window_fits_the_smallest_window(window, fast_sim):
    """It was 676 pixels tall: at the 960x600 minimum its bottom rows were off the screen."""
    app, d = window("maps/m02.json", save_on_close=False)
    app.resize(960, 600)
    d.frames(2)
    connect(d, app, fast_sim)
    app.tools.open_tuning()  # (its button is scrolled out of the short panel's view)
    assert wait_frames(d, lambda: app.tools.tuning is not None and app.tools.tuning.entries, 60)
    tuning = app.tools.tuning
    assert tuning.window.rect.top >= 0 and tuning.window.rect.bottom <= 600
    assert tuning.list.rect.bottom <= tuning.window.rect.bottom and tuning.list.rect.h > 100
