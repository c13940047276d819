"""The editor's second pass (issue 21), each finding driven with real events: errors you
can see, autosave that never asks, undo that keeps the plan, New without the old name."""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys

import pygame
import pytest
from conftest import ROOT
from gui import Driver

CTRL = pygame.KMOD_CTRL


@pytest.fixture
def m02(tmp_path):
    shutil.copy(ROOT / "maps" / "m02.json", tmp_path / "m02.json")
    shutil.copy(ROOT / "maps" / "m02.txt", tmp_path / "m02.txt")
    return tmp_path / "m02.json"


def md5(*paths) -> list[str]:
    return [hashlib.md5(p.read_bytes()).hexdigest() for p in paths]


def make_app(path, **kw):
    from pathbot.app.app import App
    return App(str(path), **kw)


def stroke(d: Driver, a, b):
    d.drag(d.cell_pos(*a), d.cell_pos(*b))


# 1 -------------------------------------------------------------------------------------
@pytest.mark.parametrize("name, why", [("nope.json", "file not found"), ("broken.json", "bad JSON")])
def test_a_map_that_cannot_be_read_says_so_in_the_window_and_the_terminal(tmp_path, name, why):
    path = tmp_path / name
    if name == "broken.json":
        path.write_text('{"map": {"grid": "x.txt",,}}')
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "sim", str(path), "--headless",
                        "--frames", "5", "--no-save"], capture_output=True, text=True, timeout=60)
    assert why in p.stderr and str(path) in p.stderr, p.stderr
    assert "path found" not in p.stdout
    assert f"status: could not load map: {path}" in p.stdout
    from pathbot.app.app import run_app  # noqa: F401  (the same through the real window)
    app = make_app(path)
    try:
        Driver(app).frames(10)
        assert app.status_error and why in app.status and app.result is None
    finally:
        app.close()


# 2 -------------------------------------------------------------------------------------
def test_autosave_saves_on_close_without_asking(m02):
    app = make_app(m02, save_on_close=True)
    d = Driver(app)
    d.frames(2)
    before = md5(m02, m02.with_suffix(".txt"))
    stroke(d, (12, 3), (14, 3))
    d.quit()
    assert app.prompt is None and not app.running  # no question: it closes
    assert app.close()
    assert md5(m02, m02.with_suffix(".txt")) != before


def test_discard_never_saves_even_with_autosave(m02):
    app = make_app(m02, save_on_close=False)
    d = Driver(app)
    d.frames(2)
    before = md5(m02, m02.with_suffix(".txt"))
    stroke(d, (12, 3), (14, 3))
    d.quit()
    assert app.prompt is not None
    app.save_on_close = True  # had --autosave been on as well, Discard must still win
    discard = next(b for b, c in app.prompt_buttons.items() if c == "Discard")
    d.click(discard)
    assert not app.running
    app.close()
    assert md5(m02, m02.with_suffix(".txt")) == before


# 3 -------------------------------------------------------------------------------------
def test_undo_and_redo_keep_the_plan_and_clear_the_mark(m02):
    app = make_app(m02)
    d = Driver(app)
    try:
        d.frames(2)
        d.key(pygame.K_SPACE)
        assert app.result.found
        stroke(d, (12, 3), (14, 3))
        assert pygame.display.get_caption()[0].endswith(" *")
        d.key(pygame.K_z, mod=CTRL)
        assert app.result is not None and app.result.found and app.waypoints and app.inflated
        assert pygame.display.get_caption()[0] == "pathbot — m02.json"  # back as saved
        assert not app.unsaved()
        d.key(pygame.K_y, mod=CTRL)
        assert app.result.found and pygame.display.get_caption()[0].endswith(" *")
        d.key(pygame.K_z, mod=CTRL)
        app.open_map(str(m02))  # nothing to lose: Open goes ahead
        assert app.status.startswith("opened")
    finally:
        app.close()


# 4 -------------------------------------------------------------------------------------
def test_new_drops_the_file_name_and_undo_brings_it_back(m02):
    app = make_app(m02)
    d = Driver(app)
    try:
        d.frames(2)
        d.click(app.panel.new_map)
        assert app.doc.path is None
        assert pygame.display.get_caption()[0] == "pathbot — new map *"
        before = md5(m02, m02.with_suffix(".txt"))
        d.key(pygame.K_s, mod=CTRL)  # Save: no file yet, so nothing is written over m02
        assert md5(m02, m02.with_suffix(".txt")) == before
        d.key(pygame.K_z, mod=CTRL)
        assert app.doc.path == m02 and not app.unsaved()
    finally:
        app.close()


def test_save_in_the_close_prompt_of_an_untitled_map_asks_where(tmp_path):
    app = make_app(ROOT / "maps" / "m02.json")
    app.doc.path = None  # as `pathbot sim` opens the bundled map
    d = Driver(app)
    d.frames(2)
    stroke(d, (12, 3), (14, 3))
    d.quit()
    save = next(b for b, c in app.prompt_buttons.items() if c == "Save")
    d.click(save)
    assert app.file_dialog is not None and app.running  # a Save as dialog, the window open
    target = tmp_path / "mine.json"
    d.type_into(app.file_dialog.file_path_text_line, str(target))
    d.click(app.file_dialog.ok_button)
    d.frames(3)
    assert target.exists() and not app.running
    app.close()
