"""The simulator app, headless, driven by real pygame and pygame_gui events."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from gui import Driver, shown

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def m02(tmp_path) -> Path:
    shutil.copy(ROOT / "maps" / "m02.json", tmp_path / "m02.json")
    shutil.copy(ROOT / "maps" / "m02.txt", tmp_path / "m02.txt")
    return tmp_path / "m02.json"


def test_find_path_and_every_option_changes_the_result(window, m02):
    app, d = window(str(m02), save_on_close=True)
    d.frames(2)
    d.click(app.panel.find)
    # the robot's plan by default: its body (0.07 m) and clearance (0.04 m) kept off the walls
    assert shown(app.panel.inflate) == "Robot body" and app.panel.inflate.get_state()
    assert app.plans.result.options.body and app.plans.options().inflation == pytest.approx(1.1)
    assert app.plans.result.cost == pytest.approx(56.314, abs=1e-3) and app.plans.inflated
    assert not set(app.plans.inflated) & set(app.plans.result.path)
    d.click(app.panel.inflate)  # the grid plan, as in the thesis's experiments
    assert not app.plans.result.options.body and not app.plans.inflated
    assert app.plans.result is not None and app.plans.result.cost == pytest.approx(50.799, abs=1e-3)
    assert "cost 50.799" in shown(app.panel.readout[0])
    costs = {"base": app.plans.result.cost}
    d.click(app.panel.correction)  # corner cutting allowed
    costs["no correction"] = app.plans.result.cost
    d.click(app.panel.correction)
    d.click(app.panel.diagonal)
    costs["4-connected"] = app.plans.result.cost
    d.click(app.panel.diagonal)
    assert costs == {"base": pytest.approx(50.799, abs=1e-3),
                     "no correction": pytest.approx(41.284, abs=1e-3),
                     "4-connected": pytest.approx(59.0)}
    d.choose(app.panel.heuristic, "Euclidean")
    d.type_into(app.panel.gain, "10")
    assert app.plans.options().weight == 10.0
    assert app.plans.result.cost == pytest.approx(51.627, abs=1e-3)
    assert "not admissible" in shown(app.panel.readout[2])
    d.type_into(app.panel.gain, "1")
    d.choose(app.panel.algorithm, "JPS")
    assert app.plans.result.algorithm == "jps" and app.plans.result.cost == pytest.approx(50.799, abs=1e-3)
    expanded = app.plans.result.expanded
    d.choose(app.panel.algorithm, "Dijkstra")
    assert app.plans.result.expanded > expanded
    cost = app.plans.result.cost
    d.click(app.panel.inflate)  # the robot's plan again: radius 0.7 + clearance 0.4 cells
    assert app.plans.options().inflation == pytest.approx(1.1)
    assert app.plans.inflated and app.plans.result.found and app.plans.result.cost > cost
    assert not set(app.plans.inflated) & set(app.plans.result.path)
    d.click(app.panel.shortcut)
    assert len(app.plans.waypoints) < 10
    d.click(app.panel.show_explored)
    assert app.view.image is not None


def test_paint_erase_and_move_markers_then_reload_the_saved_map(window, m02):
    app, d = window(str(m02), save_on_close=True)
    from pathbot.maps.loader import load_any
    d.frames(2)
    assert app.editor.edit_mode  # the editor starts ready to draw, as PathFinding.js
    g = app.document.doc.grid
    assert g.is_free(12, 3) and g.is_free(20, 3)
    d.drag(d.cell_pos(12, 3), d.cell_pos(20, 3), button=1)
    assert all(not g.is_free(x, 3) for x in range(12, 21))
    d.drag(d.cell_pos(15, 3), d.cell_pos(16, 3), button=3)  # right-drag erases
    assert g.is_free(15, 3) and g.is_free(16, 3) and not g.is_free(17, 3)
    d.click(app.panel.set_start)
    d.click_at(d.cell_pos(2, 30))
    assert app.document.doc.start == (2, 30)
    d.drag(d.cell_pos(31, 17), d.cell_pos(31, 5), button=1)  # drag the goal marker
    assert app.document.doc.goal == (31, 5)
    assert not g.is_free(8, 5)
    d.click_at(d.cell_pos(8, 5))  # a click on a wall erases it, as in PathFinding.js
    assert g.is_free(8, 5)
    d.click_at(d.cell_pos(8, 5))  # and on a free cell paints it
    assert not g.is_free(8, 5)
    d.click(app.panel.set_goal)
    d.click_at(d.cell_pos(8, 5))  # the goal cannot go on a wall
    assert app.document.doc.goal == (31, 5) and "wall" in app.status
    app.running = False
    app.close()
    app.running = None
    doc = load_any(m02)
    assert doc.start == (2, 30) and doc.goal == (31, 5)
    assert not doc.grid.is_free(12, 3) and doc.grid.is_free(15, 3)


def test_simulation_reaches_the_goal_with_frame_time(window, m02):
    app, d = window(str(m02), save_on_close=True)
    d.frames(2)
    d.click(app.panel.sim_start)
    assert app.robot.running and app.plans.result.found
    for _ in range(2000):
        d.frames(1, dt=0.05)
        if app.robot.arrived:
            break
    assert app.robot.arrived
    gx, gy = app.document.doc.goal
    assert abs(app.robot.x - (gx + 0.5)) <= app.document.doc.robot.tolerance + 1e-9
    assert abs(app.robot.y - (gy + 0.5)) <= app.document.doc.robot.tolerance + 1e-9
    assert len(app.robot.trail) > 10
    d.click(app.panel.sim_reset)
    assert not app.robot.arrived and (app.robot.x, app.robot.y) == (3.5, 12.5)


def test_zoom_pan_clear_and_new_map(window, m02):
    app, d = window(str(m02), save_on_close=True)
    d.frames(2)
    scale = app.view.scale
    d.move(d.cell_pos(17, 17))
    import pygame
    pygame.event.post(pygame.event.Event(pygame.MOUSEWHEEL, x=0, y=2, flipped=False))
    d.frames(2)
    assert app.view.scale > scale
    ox = app.view.ox
    walls = app.document.doc.grid.blocked_cells()
    d.drag(d.cell_pos(17, 17), (d.cell_pos(17, 17)[0] + 40, d.cell_pos(17, 17)[1]), button=2)
    assert app.view.ox == pytest.approx(ox + 40, abs=2)  # the middle button pans while editing
    d.click(app.panel.edit)
    assert not app.editor.edit_mode
    d.drag(d.cell_pos(17, 17), (d.cell_pos(17, 17)[0] - 40, d.cell_pos(17, 17)[1]))
    assert app.view.ox == pytest.approx(ox, abs=3)  # in view mode the left button pans
    assert app.document.doc.grid.blocked_cells() == walls
    d.click(app.panel.clear_walls)
    assert app.document.doc.grid.blocked_cells() == []
    d.type_into(app.panel.new_w, "50")
    d.type_into(app.panel.new_h, "20")
    d.click(app.panel.new_map)
    assert (app.document.doc.grid.width, app.document.doc.grid.height) == (50, 20)
    d.click(app.panel.inflate)  # the grid plan: the markers are on the map's edge
    d.click(app.panel.find)
    assert app.plans.result.found and app.plans.result.cost == pytest.approx(19 * 2 ** 0.5 + 30)


def test_no_path_and_bad_input_show_in_the_status_line(window, m02):
    app, d = window(str(m02), save_on_close=True)
    d.frames(2)
    for y in range(1, 34):  # wall off the goal's column
        app.document.doc.grid.set_blocked(26, y)
    d.click(app.panel.find)
    assert not app.plans.result.found and "no path" in app.status and app.status_error
    d.type_into(app.panel.gain, "abc")
    d.click(app.panel.find)
    assert "gain K must be a number" in app.status and app.status_error
    assert app.plans.result.options.weight == 1.0 and app.running


def test_a_broken_map_never_crashes_nor_gets_overwritten(tmp_path):
    from pathbot.app.app import App
    bad = tmp_path / "bad.json"
    bad.write_text('{"map": {"grid": "missing.txt"}}\n')
    a = App(str(bad), save_on_close=True)
    Driver(a).frames(3)
    assert "could not load map" in a.status and "missing.txt" in a.status
    a.close()
    assert bad.read_text() == '{"map": {"grid": "missing.txt"}}\n'


def test_headless_cli_writes_screenshot_and_frame_stats(m02, tmp_path):
    import subprocess
    import sys
    out = tmp_path / "shot.png"
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "sim", str(m02), "--headless",
                        "--plan", "--simulate", "--frames", "30", "--screenshot", str(out),
                        "--frame-stats", "--no-save"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "median" in p.stdout and "p95" in p.stdout and "plan: cost 56.3137" in p.stdout
    assert out.stat().st_size > 10000
    import pygame
    img = pygame.image.load(str(out))
    assert img.get_size() == (1280, 800)


def test_compare_figure(tmp_path):
    from pathbot.app.compare import compare
    out = tmp_path / "cmp.png"
    lines = compare(str(ROOT / "maps" / "m02.json"), str(out))
    assert len(lines) == 8 and out.exists()
    costs = [line.split("cost")[1].split()[0] for line in lines]
    assert len(set(costs)) >= 4  # the settings give visibly different paths


def test_no_display_is_a_clear_error_not_a_traceback(m02):
    import os
    import subprocess
    import sys
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["SDL_VIDEODRIVER"] = "x11"
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "sim", str(m02), "--frames", "1"],
                       env=env, capture_output=True, text=True, timeout=60)
    assert p.returncode == 2
    assert "cannot open a window" in p.stderr and "Traceback" not in p.stderr
