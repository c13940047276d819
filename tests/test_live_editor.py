"""Live and clear: re-planning after every stroke and while a marker is dragged, the status
line's states, the legend, marker sizes, the reported pose, and Esc as the emergency stop."""

from __future__ import annotations

import time

import pygame
import pytest
from gui import Driver, shown
from test_app_link import connect, wait_frames
from test_robot_sim import Line, status

from pathbot.app import colors as C
from pathbot.app.app import App


def make(window, path="maps/m02.json") -> tuple[App, Driver]:
    app, d = window(path, ask_on_close=False)
    d.frames(2)
    app.plans.find_path()
    return app, d


def test_a_stroke_replans_when_it_ends_and_the_old_path_never_lingers(window):
    app, d = make(window)
    old = list(app.plans.result.path)
    x, y = old[len(old) // 2]
    d.press(d.cell_pos(x - 1, y - 1))
    d.move(d.cell_pos(x + 1, y + 1), buttons=(1, 0, 0))
    assert app.plans.result is None  # mid-stroke: no stale path on screen
    d.release(d.cell_pos(x + 1, y + 1))
    assert app.plans.result is not None and app.plans.result.found
    assert (x, y) not in app.plans.result.path and "path found" in app.status


def test_dragging_a_marker_replans_live(window):
    app, d = make(window)
    gx, gy = app.document.doc.goal
    target = next((gx - k, gy) for k in range(3, 12) if app.document.doc.grid.is_free(gx - k, gy))
    d.press(d.cell_pos(gx, gy))
    d.move(d.cell_pos(*target), buttons=(1, 0, 0))
    assert app.document.doc.goal == target
    assert app.plans.result.found and app.plans.result.path[-1] == target  # before the release
    d.release(d.cell_pos(*target))


def test_simulating_turns_into_arrived(window):
    app, d = make(window)
    d.click(app.panel.sim_start)
    assert app.status == "simulating"
    end = time.monotonic() + 30
    while not app.robot.arrived and time.monotonic() < end:
        d.frames(1, dt=0.25)
    d.frames(1)
    assert app.status.startswith("arrived")


def test_legend_markers_and_l_toggles_the_legend(window):
    app, d = make(window, "maps/campus256.json")
    d.frames(2)
    area = app.view.area
    assert not app.status_line.show_legend  # it starts closed: nothing of the map is hidden
    corner = app.screen.get_at((area.x + 20, area.bottom - 20))[:3]
    d.click(app.status_line.legend_button)  # the Legend button in the status line opens it
    assert app.status_line.show_legend and shown(app.status_line.legend_button) == "Legend ×"
    d.frames(1)
    assert app.screen.get_at((area.x + 20, area.bottom - 20))[:3] != corner
    d.key(pygame.K_l)  # and L still toggles it
    assert not app.status_line.show_legend
    d.frames(1)
    assert app.screen.get_at((area.x + 20, area.bottom - 20))[:3] == corner
    # campus256 cells are ~3 px here: the start marker stays at least 9 px wide
    assert app.view.scale < 4
    sx, sy = app.view.to_screen(app.document.doc.start[0] + 0.5, app.document.doc.start[1] + 0.5)
    assert app.screen.get_at((round(sx) + 2, round(sy)))[:3] == C.START  # a 3 px cell ends at +1.5


def test_esc_is_the_emergency_stop_and_the_pose_waits_for_a_report(window, robot_sim):
    app, d = make(window)
    connect(d, app, robot_sim)
    # robot-sim's robot starts at the origin, in m02's corner wall: it is put on the start
    assert wait_frames(d, lambda: "robot_placed" in app.status_line.log, 5), app.status
    assert wait_frames(d, app.robot_panel.pose_reported, 5)
    t = app.robot_panel.telemetry
    assert (t["x"], t["y"]) == pytest.approx((0.35, 1.25), abs=0.01)
    d.key(pygame.K_w, up=False)  # hold W: drive
    c = Line(robot_sim.port)
    assert wait_frames(d, lambda: status(c)["state"] == "driving", 3)
    d.key(pygame.K_ESCAPE)
    assert wait_frames(d, lambda: status(c)["state"] == "stopped", 3)
    assert "EMERGENCY STOP" in app.status
    d.key_up(pygame.K_w)


def test_teleop_speed_slider_big_stop_lit_keys_and_link_colour(window, robot_sim):
    app, d = make(window)
    assert app.robot_panel.link_colour() == (120, 120, 120)
    connect(d, app, robot_sim)
    assert app.robot_panel.link_colour() == (80, 200, 90)
    c = Line(robot_sim.port)
    slider = app.panel.speed
    knob = slider.sliding_button.rect.center
    d.drag(knob, (slider.rect.right - 40, knob[1]))  # towards the fast end
    assert wait_frames(d, lambda: float(status(c)["speed"]) > 8, 3), app.status
    d.key(pygame.K_w, up=False)
    d.frames(2)
    assert app.panel.fwd.is_selected and not app.panel.back.is_selected
    assert wait_frames(d, lambda: status(c)["state"] == "driving", 3)
    d.click(app.panel.estop)  # the big red STOP
    assert wait_frames(d, lambda: status(c)["state"] == "stopped", 3)
    d.key_up(pygame.K_w)
    d.frames(2)
    assert not app.panel.fwd.is_selected


def test_the_window_resizes_and_the_panel_scrolls(window):
    app, d = make(window)
    pygame.event.post(pygame.event.Event(pygame.VIDEORESIZE, size=(1000, 620), w=1000, h=620))
    d.frames(3)
    assert app.size == (1000, 620) and app.screen.get_size() == (1000, 620)
    assert app.view.area.w == 1000 - 330 and app.view.area.h == 620 - 26
    assert app.panel.c.vert_scroll_bar is not None  # the panel is taller than the window
    assert app.panel.estop.rect.bottom > 620  # cut off until scrolled
    for _ in range(30):
        pygame.mouse.set_pos((app.panel.rect.centerx, 300))
        pygame.event.post(pygame.event.Event(pygame.MOUSEWHEEL, x=0, y=-3, flipped=False,
                                             precise_x=0.0, precise_y=-3.0))
        d.frames(1)
    assert app.panel.estop.rect.bottom <= 620
    d.click(app.panel.estop)
    assert "stopped" in app.status
    pygame.event.post(pygame.event.Event(pygame.VIDEORESIZE, size=(500, 300), w=500, h=300))
    d.frames(2)
    assert app.size == (960, 600)  # the minimum


def test_octile_costs_time_scale_and_the_line_cost_readout(window):
    app, d = make(window)
    assert app.plans.options().d2 == 2 ** 0.5  # the default, exactly
    base = app.plans.result.expanded
    d.type_into(app.panel.d2, "1.0")  # an under-estimate: more expansions, same cost
    assert app.plans.options().d2 == 1.0 and app.plans.result.expanded > base
    d.click(app.panel.shortcut)
    assert ", line " in shown(app.panel.readout[0])
    d.choose(app.panel.time_scale, "8x")
    assert app.panel.time_scale_value() == 8.0 and "8x" in app.status
    d.click(app.panel.sim_start)
    d.frames(10, dt=0.1)  # 1 s of frames is 8 s of disc time
    assert app.robot.distance > 5


def test_the_search_animates_with_pause_step_and_speed(window):
    from pathbot.app import colors as C
    from pathbot.app.animation import SPEEDS
    app, d = make(window, "maps/campus256.json")
    d.click(app.panel.animate)
    d.click(app.panel.find)
    total = len(app.plans.result.explored)
    assert app.animation.playing and app.animation.index < total / 10  # it has just begun
    d.frames(3, dt=0.05)
    assert 0 < app.animation.index < total
    d.key(pygame.K_p)
    shown = app.animation.index
    d.frames(3, dt=0.05)
    assert app.animation.index == shown and "paused" in app.status
    d.key(pygame.K_n)
    assert app.animation.index == shown + 1
    x, y = app.plans.result.explored[shown]
    assert app.view.index[y * app.view.index_w + x] == C.I_EXPLORED
    before = app.animation.speed
    d.key(pygame.K_RIGHTBRACKET)
    assert app.animation.speed == before + 1
    d.key(pygame.K_p)  # resume
    while app.animation.playing:
        d.frames(1, dt=0.5)
    px, py = app.plans.result.path[len(app.plans.result.path) // 2]
    assert app.view.index[py * app.view.index_w + px] == C.I_PATH  # the path, at the end
    assert "search done" in app.status and SPEEDS[app.animation.speed] > 0


def test_only_the_options_a_search_reads_are_live(window):
    """The heuristic options stayed live for Dijkstra and BFS, which do not read them."""
    app, d = make(window)
    p = app.panel
    live = lambda: {n: getattr(p, n).is_enabled for n in ("heuristic", "gain", "d1", "d2")}  # noqa: E731
    d.choose(p.heuristic, "Octile")
    assert live() == {"heuristic": True, "gain": True, "d1": True, "d2": True}
    d.choose(p.algorithm, "BFS")
    assert live() == {"heuristic": False, "gain": False, "d1": False, "d2": False}
    d.choose(p.algorithm, "Dijkstra")
    assert live() == {"heuristic": False, "gain": False, "d1": False, "d2": False}
    d.choose(p.algorithm, "Theta*")
    assert live() == {"heuristic": False, "gain": True, "d1": False, "d2": False}
    d.choose(p.algorithm, "A*")
    d.choose(p.heuristic, "Euclidean")
    assert live() == {"heuristic": True, "gain": True, "d1": False, "d2": False}


def test_keyboard_only_connect_send_start_and_tab_through_the_fields(window, robot_sim):
    """Tab did nothing, and Connect, Send path and Start had no keys."""
    from test_app_link import wait_frames
    app, d = window()
    d.frames(2)
    p = app.panel
    d.key(pygame.K_TAB)
    assert p.gain.is_focused
    d.key(pygame.K_TAB)
    assert p.d1.is_focused and not p.gain.is_focused
    d.key(pygame.K_TAB, mod=pygame.KMOD_SHIFT)
    assert p.gain.is_focused
    for _ in range(9):  # on to the robot's port
        d.key(pygame.K_TAB)
    assert p.port.is_focused
    p.port.set_text(str(robot_sim.port))
    d.click_at(d.cell_pos(20, 20))  # focus leaves the field
    d.key(pygame.K_k, char="k")
    assert wait_frames(d, lambda: app.robot_panel.telemetry, 5), app.status
    d.key(pygame.K_t, char="t")
    assert wait_frames(d, lambda: "path sent" in app.status, 5), app.status
    d.key(pygame.K_r, char="r")
    assert wait_frames(d, lambda: app.robot_panel.telemetry["status"].get("state") == "driving", 5)
    d.key(pygame.K_ESCAPE)
    d.key(pygame.K_m, char="m")
    assert app.robot.running  # the disc drives
