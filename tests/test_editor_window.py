"""The editor window driven with real events: a map that cannot be read, autosave that never
asks, undo that keeps the plan, New without the old name, the close prompt, Explore while
walls are painted, Pause and Resume, the cursor's cell and Follow, Open, the panel resized."""

from __future__ import annotations

import hashlib
import subprocess
import sys

import pygame
import pytest
from conftest import ROOT
from gui import Driver

CTRL = pygame.KMOD_CTRL


def md5(*paths) -> list[str]:
    return [hashlib.md5(p.read_bytes()).hexdigest() for p in paths]


def stroke(d: Driver, a, b):
    d.drag(d.cell_pos(*a), d.cell_pos(*b))


# 1 -------------------------------------------------------------------------------------
@pytest.mark.parametrize("name, why", [("nope.json", "file not found"), ("broken.json", "bad JSON")])
def test_a_map_that_cannot_be_read_says_so_in_the_window_and_the_terminal(window, tmp_path, name, why):
    path = tmp_path / name
    if name == "broken.json":
        path.write_text('{"map": {"grid": "x.txt",,}}')
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "sim", str(path), "--headless",
                        "--frames", "5", "--no-save"], capture_output=True, text=True, timeout=60)
    assert why in p.stderr and str(path) in p.stderr, p.stderr
    assert "path found" not in p.stdout
    assert f"status: could not load map: {path}" in p.stdout
    app, d = window(path)
    d.frames(10)
    assert app.status_error and why in app.status and app.plans.result is None


# 2 -------------------------------------------------------------------------------------
def edited_and_closed(window, m02, save_on_close: bool):
    """The window on ``m02``, one wall stroke painted, then its close button: the app, its
    driver, and the map's checksums as they were before the stroke."""
    app, d = window(m02, save_on_close=save_on_close)
    d.frames(2)
    before = md5(m02, m02.with_suffix(".txt"))
    stroke(d, (12, 3), (14, 3))
    d.quit()
    return app, d, before


def test_autosave_saves_on_close_without_asking(window, m02):
    app, d, before = edited_and_closed(window, m02, save_on_close=True)
    assert app.files.prompt is None and not app.running  # no question: it closes
    assert app.close()
    assert md5(m02, m02.with_suffix(".txt")) != before


def test_discard_never_saves_even_with_autosave(window, m02):
    app, d, before = edited_and_closed(window, m02, save_on_close=False)
    assert app.files.prompt is not None
    app.save_on_close = True  # had --autosave been on as well, Discard must still win
    discard = next(b for b, c in app.files.prompt_buttons.items() if c == "Discard")
    d.click(discard)
    assert not app.running
    app.close()
    assert md5(m02, m02.with_suffix(".txt")) == before


# 3 -------------------------------------------------------------------------------------
def test_undo_and_redo_keep_the_plan_and_clear_the_mark(window, m02):
    app, d = window(m02)
    d.frames(2)
    d.key(pygame.K_SPACE)
    assert app.plans.result.found
    stroke(d, (12, 3), (14, 3))
    assert pygame.display.get_caption()[0].endswith(" *")
    d.key(pygame.K_z, mod=CTRL)
    plans = app.plans
    assert plans.result is not None and plans.result.found and plans.waypoints and plans.inflated
    assert pygame.display.get_caption()[0] == "pathbot — m02.json"  # back as saved
    assert not app.document.unsaved()
    d.key(pygame.K_y, mod=CTRL)
    assert app.plans.result.found and pygame.display.get_caption()[0].endswith(" *")
    d.key(pygame.K_z, mod=CTRL)
    app.document.open(str(m02))  # nothing to lose: Open goes ahead
    assert app.status.startswith("opened")


# 4 -------------------------------------------------------------------------------------
def test_new_drops_the_file_name_and_undo_brings_it_back(window, m02):
    app, d = window(m02)
    d.frames(2)
    d.click(app.panel.new_map)
    assert app.document.doc.path is None
    assert pygame.display.get_caption()[0] == "pathbot — new map *"
    before = md5(m02, m02.with_suffix(".txt"))
    d.key(pygame.K_s, mod=CTRL)  # Save: no file yet, so nothing is written over m02
    assert md5(m02, m02.with_suffix(".txt")) == before
    d.key(pygame.K_z, mod=CTRL)
    assert app.document.doc.path == m02 and not app.document.unsaved()


def test_save_in_the_close_prompt_of_an_untitled_map_asks_where(window, tmp_path):
    app, d = window()
    app.document.doc.path = None  # as `pathbot sim` opens the bundled map
    d.frames(2)
    stroke(d, (12, 3), (14, 3))
    d.quit()
    save = next(b for b, c in app.files.prompt_buttons.items() if c == "Save")
    d.click(save)
    assert app.files.file_dialog is not None and app.running  # a Save as dialog, the window open
    target = tmp_path / "mine.json"
    d.type_into(app.files.file_dialog.file_path_text_line, str(target), enter=False)  # then its OK button
    d.click(app.files.file_dialog.ok_button)
    d.frames(3)
    assert target.exists() and not app.running
    app.close()


# 7 -------------------------------------------------------------------------------------
def test_explore_keeps_its_plan_and_status_while_walls_are_painted(window, m02):
    app, d = window(m02)
    try:
        d.frames(2)
        d.click(app.panel.explore)
        assert app.explorer is not None
        d.frames(5, dt=0.1)
        status = app.status
        assert app.plans.result is None
        stroke(d, (25, 20), (28, 20))  # walls in front of it: edits it must discover
        assert app.plans.result is None and app.plans.waypoints == []  # no grid plan drawn over its own
        assert app.status == status  # the planner did not take over the status line
        assert app.document.unsaved()
        d.quit()
        assert app.files.prompt is not None  # painted walls are edits: closing asks
        cancel = next(b for b, c in app.files.prompt_buttons.items() if c == "Cancel")
        d.click(cancel)
        for _ in range(600):
            if app.explorer.done:
                break
            d.frames(1, dt=0.2)
        assert app.explorer.done and app.status.startswith("explore:")
        from gui import shown
        assert shown(app.panel.explore) == "End exp."  # the mode is still explore: they agree
        d.click(app.panel.explore)
        assert app.explorer is None and shown(app.panel.explore) == "Explore"
    finally:
        app.save_on_close = False
        app.close()


def test_explore_window_asks_before_losing_painted_walls(monkeypatch, m02):
    import pathbot.cli.sim as simmod
    from pathbot import cli
    seen = {}
    monkeypatch.setattr(simmod, "run_window", lambda *a, **kw: seen.update(kw) or 0)
    assert cli.main(["explore", str(m02)]) == 0
    assert seen.get("ask", True) is True and not seen.get("untitled")
    assert cli.main(["explore"]) == 0
    assert seen["untitled"] is True  # the bundled map: never saved over


# 9 -------------------------------------------------------------------------------------
def test_set_start_on_a_wall_waits_for_the_next_click(window, m02):
    app, d = window(m02)
    d.frames(2)
    wall = next(c for c in app.document.doc.grid.blocked_cells() if 0 < c[0] < 30 and 0 < c[1] < 30)
    d.click(app.panel.set_start)
    d.click_at(d.cell_pos(*wall))
    assert "wall" in app.status and app.editor.placing == "start"
    d.click_at(d.cell_pos(20, 5))
    assert app.document.doc.start == (20, 5) and app.document.doc.grid.is_free(20, 5)
    assert app.editor.placing is None


def test_pause_becomes_resume(window, m02):
    from gui import shown
    app, d = window(m02)
    d.frames(2)
    d.click(app.panel.sim_start)
    d.frames(10, dt=0.05)
    d.click(app.panel.sim_pause)
    assert not app.robot.running and shown(app.panel.sim_pause) == "Resume"
    d.click(app.panel.sim_pause)
    assert app.robot.running and shown(app.panel.sim_pause) == "Pause"


def test_gain_k_replans_as_it_is_typed(window, m02):
    app, d = window(m02)
    d.frames(2)
    d.key(pygame.K_SPACE)
    assert app.plans.result.options.weight == 1
    d.click(app.panel.gain)
    d.key(pygame.K_END)
    for _ in range(4):
        d.key(pygame.K_BACKSPACE)
    pygame.event.post(pygame.event.Event(pygame.TEXTINPUT, text="3"))
    d.frames(3)  # no Enter
    assert app.plans.result.options.weight == 3 and not app.plans.result.admissible


def test_the_reported_trail_is_not_the_waypoints_colour():
    from pathbot.app import colors as C
    for reported in (C.REPORTED, C.REPORTED_TRAIL):
        assert sum(abs(a - b) for a, b in zip(reported, C.WAYPOINT)) > 150


def test_the_cell_under_the_cursor_and_follow_the_robot(window, m02):
    app, d = window(m02)
    d.frames(2)
    d.move(d.cell_pos(7, 9))
    assert app.cursor_text() == "cell 7,9 = 0.75, 0.95 m"
    d.move((app.view.area.right + 20, 10))
    assert app.cursor_text() == ""
    app.view.zoom(3.0, app.view.area.center)
    d.key(pygame.K_c)
    assert app.follow.on and "follows the robot" in app.status
    d.click(app.panel.sim_start)
    for _ in range(20):
        d.frames(1, dt=0.1)
        cx, cy = app.view.to_screen(app.robot.x, app.robot.y)
        assert abs(cx - app.view.area.centerx) < 1 and abs(cy - app.view.area.centery) < 1
    d.key(pygame.K_c)
    assert not app.follow.on


def test_open_takes_the_maps_planner_options_and_drops_the_old_trail(window, m02, tmp_path):
    import json
    data = json.loads(m02.read_text())
    data["planner"]["heuristic"] = "manhattan"
    data["planner"]["diagonal"] = False
    other = tmp_path / "other.json"
    other.write_text(json.dumps(data))
    app, d = window(m02)
    d.frames(2)
    app.robot_panel.reported_trail = [(1.0, 1.0), (2.0, 2.0)]
    app.document.open(str(other))
    assert app.panel.heuristic_name() == "manhattan" and not app.panel.diagonal.get_state()
    assert app.plans.result.options.heuristic == "manhattan" and app.robot_panel.reported_trail == []


def test_the_link_dot_sits_left_of_the_link_text(window):
    app, d = window(ROOT / "maps" / "m02.json", lang="pl")
    d.frames(2)
    app.robot_panel.show_link("connecting", where="[fd00:1234:5678:9abc::17]:3333")  # a long line
    d.frames(1)
    lab = app.panel.link_state.rect
    text = app.screen.subsurface(lab).copy()  # where the label drew its letters
    bg = text.get_at((0, 0))
    xs = [x for x in range(lab.w) for y in range(lab.h) if text.get_at((x, y)) != bg]
    dot_right = max(x for x in range(lab.x - 30, lab.x + 30)
                    if app.screen.get_at((x, lab.centery)) == app.robot_panel.link_colour())
    assert xs and dot_right < lab.x + min(xs)  # the dot ends before the first letter


def test_animation_speed_keys_work_before_it_plays_and_the_readout_waits(window, m02):
    from pathbot.app.animation import SPEEDS
    app, d = window(m02)
    d.frames(2)
    d.click(app.panel.animate)
    assert "[ ]" in app.status  # the keys are shown
    speed = app.animation.speed
    pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_RIGHTBRACKET, mod=0,
                                         unicode="]", scancode=0))
    d.frames(2)
    assert app.animation.speed == speed + 1 and str(SPEEDS[speed + 1]) in app.status
    d.key(pygame.K_SPACE)
    d.frames(2)
    assert app.animation.playing and all(lab.text == "" for lab in app.panel.readout)
    while app.animation.playing:
        d.frames(1, dt=0.1)
    assert app.panel.readout[0].text != ""


def test_drive_tool_turns_at_the_turn_speed_and_esc_stops(robot_sim):
    import time
    sys.path.insert(0, str(ROOT / "tools"))
    import drive
    w = drive.DriveWindow(robot_sim.host, robot_sim.port)
    sent: list[str] = []
    w.link.tap = lambda line, reply, error, s: sent.append(line)
    try:
        end = time.monotonic() + 5
        while time.monotonic() < end and not w.link.connected:
            w.frame()
        pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_d, mod=0, unicode="d",
                                             scancode=0))
        end = time.monotonic() + 3
        while time.monotonic() < end and not any(x.startswith("setSpeed") for x in sent):
            w.frame()
        assert "setSpeed 1.500000 -1.500000" in sent and "turnRight" not in sent
        pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_ESCAPE, mod=0,
                                             unicode="", scancode=0))
        end = time.monotonic() + 3
        while time.monotonic() < end and "stop" not in sent:
            w.frame()
        assert "stop" in sent and w.held.cmd is None
    finally:
        w.close()


# 10 ------------------------------------------------------------------------------------
def test_without_a_display_the_window_says_so(tmp_path):
    import os
    env = {**os.environ, "SDL_VIDEODRIVER": "offscreen"}
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "sim", "--frames", "2", "--no-save"],
                       capture_output=True, text=True, timeout=60, env=env, cwd=tmp_path)
    assert p.returncode == 0 and "no display" in p.stderr and "Xvfb" in p.stderr


def test_convert_and_compare_into_folders(tmp_path):
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "convert", str(ROOT / "maps" / "m02.json"),
                        str(tmp_path / "no" / "such" / "x.json")], capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 2 and p.stderr.count("\n") == 1
    assert "no folder" in p.stderr and "Errno" not in p.stderr
    out = tmp_path / "new" / "compare.png"
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "compare", str(ROOT / "maps" / "m02.json"),
                        "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and out.exists(), p.stderr


def test_a_thesis_digit_grid_plans_as_its_json_does(tmp_path):
    from pathbot.maps.digits import format_digits
    from pathbot.maps.loader import load_any
    from pathbot.planning import Grid
    grid = tmp_path / "map.txt"
    grid.write_text(format_digits(Grid.from_rows(["....", ".##.", "...."]), (0, 0), (3, 2)))
    doc = load_any(grid)
    assert doc.options.heuristic == "euclidean" and doc.options.algorithm == "astar"


# 8 -------------------------------------------------------------------------------------
def test_the_panel_survives_shrinking_and_growing(window, m02):
    app, d = window(m02)

    def resize(w, h):
        pygame.event.post(pygame.event.Event(pygame.VIDEORESIZE, w=w, h=h, size=(w, h)))
        d.frames(3)

    try:
        d.frames(3)
        top = app.panel.find.rect.y - app.panel.rect.y  # the Find path row, unscrolled
        for size in [(960, 600), (1280, 800), (1000, 650), (960, 600), (1400, 900), (960, 600),
                     (1100, 700)]:
            resize(*size)
            assert app.panel.find.rect.y - app.panel.rect.y == top, size  # not half empty
        resize(960, 600)
        over = app.panel.rect.center
        d.move(over)
        for _ in range(10):  # scroll the panel down, as a user reaching the robot rows
            pygame.event.post(pygame.event.Event(pygame.MOUSEWHEEL, x=0, y=-1, flipped=False))
            d.frames(2)
        d.frames(30, dt=0.05)
        assert app.panel.find.rect.y - app.panel.rect.y < top  # it scrolled
        resize(1400, 900)  # tall enough for the whole column: no scroll bar, nothing hidden
        d.frames(3)
        assert app.panel.find.rect.y - app.panel.rect.y == top
    finally:
        app.close()


def test_a_map_without_start_and_goal_says_how_to_set_them(window, tmp_path):
    """A MovingAI map has its queries in a .scen: the window used to open it silently."""
    path = tmp_path / "room.map"
    path.write_text("type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n")
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "sim", str(path), "--headless",
                        "--frames", "3", "--no-save"], capture_output=True, text=True, timeout=60)
    assert "status: room.map has no start and goal" in p.stdout, p.stdout + p.stderr
    app, d = window()
    d.frames(2)
    app.document.open(str(path))
    assert "room.map has no start and goal" in app.status and "Set start" in app.status
