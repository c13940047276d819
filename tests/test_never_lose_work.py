"""The editor never loses or overwrites work: the unsaved mark, undo and redo, the close
question, Save as, and a failed save that keeps the window open. Real events throughout."""

from __future__ import annotations

import pygame
from gui import Driver

CTRL, SHIFT = pygame.KMOD_CTRL, pygame.KMOD_SHIFT


def stroke(d: Driver, app, a, b):
    if not app.editor.edit_mode:
        d.click(app.panel.edit)
    d.drag(d.cell_pos(*a), d.cell_pos(*b))


def test_the_title_marks_unsaved_edits_and_ctrl_s_saves(window, m02):
    app, d = window(str(m02))
    d.frames(2)
    assert pygame.display.get_caption()[0] == "pathbot — m02.json"
    before = (m02.parent / "m02.txt").read_text()
    stroke(d, app, (12, 3), (14, 3))
    assert pygame.display.get_caption()[0].endswith("m02.json *")
    assert (m02.parent / "m02.txt").read_text() == before  # nothing saved by itself
    d.key(pygame.K_s, mod=CTRL)
    assert pygame.display.get_caption()[0] == "pathbot — m02.json"
    assert (m02.parent / "m02.txt").read_text() != before and "saved" in app.status


def test_undo_and_redo_cover_strokes_markers_clear_and_new(window, m02):
    app, d = window(str(m02))
    d.frames(2)
    g0 = app.document.doc.grid.copy()
    stroke(d, app, (12, 3), (16, 3))
    assert not app.document.doc.grid.is_free(14, 3)
    d.key(pygame.K_z, mod=CTRL)
    assert app.document.doc.grid == g0
    d.key(pygame.K_y, mod=CTRL)
    assert not app.document.doc.grid.is_free(14, 3)
    d.key(pygame.K_z, mod=CTRL)
    d.key(pygame.K_z, mod=CTRL | SHIFT)  # redo, the other way
    assert not app.document.doc.grid.is_free(14, 3)
    d.click(app.panel.set_start)
    d.click_at(d.cell_pos(2, 30))
    assert app.document.doc.start == (2, 30)
    d.click(app.panel.clear_walls)
    assert not app.document.doc.grid.blocked_cells()
    d.click(app.panel.new_map)
    doc = app.document.doc
    assert (doc.grid.width, doc.grid.height) == (35, 35) and doc.goal == (34, 34)
    d.key(pygame.K_z, mod=CTRL)  # New undone: the cleared map
    assert app.document.doc.grid.width == 35 and not app.document.doc.grid.blocked_cells()
    d.key(pygame.K_z, mod=CTRL)  # Clear walls undone
    assert app.document.doc.start == (2, 30) and not app.document.doc.grid.is_free(14, 3)
    d.key(pygame.K_z, mod=CTRL)
    assert app.document.doc.start != (2, 30)


def test_closing_with_unsaved_edits_asks_and_discard_writes_nothing(window, m02):
    app, d = window(str(m02))
    d.frames(2)
    before = m02.read_text(), (m02.parent / "m02.txt").read_text()
    d.click(app.panel.new_map)  # the one click that used to overwrite the map on close
    d.quit()
    assert app.running and app.files.prompt is not None
    buttons = {v: k for k, v in app.files.prompt_buttons.items()}
    d.click(buttons["Cancel"])
    assert app.running and app.files.prompt is None and "cancelled" in app.status
    d.quit()
    buttons = {v: k for k, v in app.files.prompt_buttons.items()}
    d.click(buttons["Discard"])
    assert not app.running
    app.close()
    app.running = None
    assert (m02.read_text(), (m02.parent / "m02.txt").read_text()) == before


def test_save_in_the_prompt_writes_and_a_failed_save_keeps_the_window(window, m02):
    app, d = window(str(m02))
    d.frames(2)
    stroke(d, app, (12, 3), (14, 3))
    blocker = m02.parent / ".m02.txt.pending" / "x"
    blocker.mkdir(parents=True)  # the grid cannot be written
    d.quit()
    d.click({v: k for k, v in app.files.prompt_buttons.items()}["Save"])
    assert app.running and "save failed" in app.status and app.status_error
    assert not app.document.doc.grid.is_free(13, 3)  # the edits are still there
    blocker.rmdir()
    blocker.parent.rmdir()
    d.quit()
    d.click({v: k for k, v in app.files.prompt_buttons.items()}["Save"])
    assert not app.running
    from pathbot.maps.loader import load_any
    assert not load_any(m02).grid.is_free(13, 3)


def test_save_as_through_the_file_dialog(window, m02):
    app, d = window(str(m02))
    d.frames(2)
    stroke(d, app, (12, 3), (14, 3))
    d.click(app.panel.save_as)
    dialog = app.files.file_dialog
    assert dialog is not None
    target = m02.parent / "copy.json"
    d.type_into(dialog.file_path_text_line, str(target), enter=False)  # then its OK button
    d.click(dialog.ok_button)
    d.frames(3)
    assert target.exists() and (m02.parent / "copy.txt").exists()
    assert pygame.display.get_caption()[0] == "pathbot — copy.json"
    assert app.document.doc.path == target


def test_a_dialogs_keys_are_the_dialogs(window, m02):
    """Typing a file name used to drive a connected robot (w/a/s/d) and switch modes (e, c,
    l, the digits); Esc sent the emergency stop instead of closing the dialog; Enter did
    nothing."""
    app, d = window(str(m02))
    d.frames(2)
    d.click(app.panel.save_as)
    assert app.files.file_dialog is not None
    for key, char in ((pygame.K_w, "w"), (pygame.K_e, "e"), (pygame.K_c, "c"), (pygame.K_l, "l"),
                      (pygame.K_5, "5")):
        d.key(key, char=char)
    assert app.editor.edit_mode and not app.follow.on and not app.status_line.show_legend
    assert app.editor.terrain.level is None and app.robot_panel.held.cmd is None
    d.key(pygame.K_ESCAPE)
    assert app.files.file_dialog is None and "estop" not in app.status_line.log
    d.click(app.panel.save_as)
    target = m02.parent / "typed.json"
    d.type_into(app.files.file_dialog.file_path_text_line, str(target), enter=False)
    d.key(pygame.K_RETURN)
    d.frames(3)
    assert target.exists() and app.document.doc.path == target and app.files.file_dialog is None


def test_no_save_and_autosave_flags(m02, tmp_path):
    import subprocess
    import sys
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "sim", str(m02), "--headless",
                        "--frames", "2", "--autosave"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0
    (m02.parent / ".m02.txt.pending" / "x").mkdir(parents=True)
    from pathbot.app.app import App
    a = App(str(m02), save_on_close=True)
    a.document.doc.grid.set_blocked(12, 3)
    a.document.dirty = True
    assert a.close() is False  # an autosave that fails says so (exit code 1 from run_window)


def test_a_planning_process_that_dies_is_started_again_and_the_map_kept(window, m02):
    """It used to crash the window at the next edit ("Broken pipe"), unsaved edits lost."""
    app, d = window(str(m02))
    d.frames(2)
    stroke(d, app, (12, 3), (14, 3))
    assert app.document.unsaved()
    for y in (5, 7):  # killed while idle, and killed again
        app.plans.worker._proc.kill()
        app.plans.worker._proc.wait(5)
        stroke(d, app, (12, y), (14, y))
        d.settle()
        assert app.running and app.document.unsaved() and not app.document.doc.grid.is_free(13, y)
        assert "planner_restarted" in app.status_line.log and app.plans.result.found
    assert app.plans.worker.restarts == 2
