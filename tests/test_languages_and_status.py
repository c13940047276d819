"""The window in English and Polish, the status line's states, and the teleop turn speed."""

from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pygame
import pytest
from gui import Driver, shown
from test_app_link import connect, wait_frames

from pathbot.app.app import App
from pathbot.app.lang import DIRECTORY, choose
from pathbot.link import RobotClient

ROOT = Path(__file__).resolve().parent.parent
WINDOWS = [*(ROOT / "src" / "pathbot" / "app").glob("*.py"), ROOT / "tools" / "drive.py"]
PLACEHOLDER = re.compile(r"%\{(\w+)\}")


def flat(d: dict, prefix: str = "") -> dict[str, str]:
    out = {}
    for k, v in d.items():
        out.update(flat(v, f"{prefix}{k}.") if isinstance(v, dict) else {prefix + k: v})
    return out


def strings(lang: str) -> dict[str, str]:
    return flat(json.loads((DIRECTORY / f"pathbot.{lang}.json").read_text(encoding="utf-8"))[lang])


def test_english_and_polish_have_the_same_keys_and_placeholders():
    en, pl = strings("en"), strings("pl")
    assert set(en) == set(pl)
    for k in en:
        assert set(PLACEHOLDER.findall(en[k])) == set(PLACEHOLDER.findall(pl[k])), k
    assert sum(en[k] != pl[k] for k in en) > 0.8 * len(en)  # translated, not copied


def used_keys() -> set[str]:
    """Every literal key the window's code passes to set_status, tr, ui and word."""
    keys = set()
    for path in WINDOWS:
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if not (isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant)):
                continue
            name = getattr(node.func, "attr", getattr(node.func, "id", ""))
            arg = node.args[0].value
            if name == "set_status" and isinstance(arg, str):
                keys.add("status." + arg)
            elif name in ("tr", "ui") and isinstance(arg, str) and arg:
                keys.add(arg)
    return keys


def test_every_key_the_code_uses_is_translated():
    keys = used_keys()
    assert len(keys) > 60
    missing = keys - set(strings("en"))
    assert not missing


def test_the_language_comes_from_lang_or_the_locale():
    assert choose("pl", {"LANG": "en_GB.UTF-8"}) == "pl"
    assert choose(None, {"LANG": "pl_PL.UTF-8"}) == "pl"
    assert choose(None, {"LC_ALL": "C.UTF-8", "LANG": "pl_PL.UTF-8"}) == "en"  # LC_ALL wins
    assert choose(None, {"LC_MESSAGES": "pl_PL", "LANG": "de_DE"}) == "pl"
    assert choose(None, {"LANG": "de_DE.UTF-8"}) == "en"  # not shipped: English
    assert choose(None, {}) == "en"
    with pytest.raises(ValueError):
        choose("xx")


def widgets(app):
    return [s for s in app.manager.get_sprite_group().sprites() if isinstance(getattr(s, "text", None), str)]


def test_the_polish_window_through_real_events(window, tmp_path):
    for name in ("m02.json", "m02.txt"):
        (tmp_path / name).write_bytes((Path("maps") / name).read_bytes())
    m = tmp_path / "m02.json"
    app, d = window(m, lang="pl")
    try:
        d.frames(2)
        texts = [shown(w) for w in widgets(app)]
        assert not [t for t in texts if t.startswith("pathbot.")]  # every key has its text
        assert "Znajdź trasę" not in texts  # the thesis's own words for its buttons:
        for word in ("Wyznacz ścieżkę", "Połącz robota", "Ustaw koniec", "Skok po przekątnych",
                     "Korekcja przekątnych", "Wyślij dane do robota", "Robot start", "— Planer —"):
            assert word in texts, word
        d.click(app.panel.find)
        assert app.status.startswith("znaleziono ścieżkę")
        assert shown(app.panel.readout[0]) == "koszt 56.314 pól = 5.631 m"  # the robot's plan
        assert shown(app.panel.edit) == "Edytuj: wł."
        d.click(app.panel.edit)
        assert shown(app.panel.edit) == "Edytuj: wył." and app.status.startswith("podgląd:")
        d.key(pygame.K_e)
        assert shown(app.panel.edit) == "Edytuj: wł." and app.status.startswith("edycja:")
        d.drag(d.cell_pos(20, 3), d.cell_pos(24, 3))  # a wall stroke, re-planned at once
        assert app.status.startswith("znaleziono ścieżkę")
        assert pygame.display.get_caption()[0] == "pathbot — m02.json *"
        pygame.event.post(pygame.event.Event(pygame.QUIT))
        d.frames(2)
        assert app.files.prompt is not None and shown(app.files.prompt.title_bar) == "Niezapisane zmiany"
        assert sorted(shown(b) for b in app.files.prompt_buttons) == ["Anuluj", "Odrzuć", "Zapisz"]
        cancel = next(b for b in app.files.prompt_buttons if shown(b) == "Anuluj")
        d.click(cancel)
        assert app.running and app.status == "zamykanie anulowane"
        d.key(pygame.K_o, mod=pygame.KMOD_CTRL)  # pygame_gui's own dialog speaks Polish too
        assert shown(app.files.file_dialog.title_bar) == "Otwórz mapę"
        assert shown(app.files.file_dialog.cancel_button) == "Anuluj"
    finally:
        app.running = False
        app.close()


def test_the_drive_tool_speaks_polish(robot_sim):
    sys.path.insert(0, str(ROOT / "tools"))
    import drive
    w = drive.DriveWindow("127.0.0.1", robot_sim.port, lang="pl")
    try:
        assert shown(w.connect_button) == "Połącz" and shown(w.buttons["forward"]) == "W naprzód"
        assert wait_frames(Driver(w), lambda: shown(w.state).startswith("połączono, rtt"), 5)
        assert pygame.display.get_caption()[0] == f"pathbot jazda — 127.0.0.1:{robot_sim.port}"
    finally:
        w.close()


def run_sim(env_extra: dict[str, str], *args: str) -> str:
    env = {k: v for k, v in os.environ.items() if k not in ("LC_ALL", "LC_MESSAGES", "LANG")}
    env.update(env_extra, SDL_VIDEODRIVER="dummy")
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "sim", "maps/m02.json", "--headless",
                        "--plan", "--no-save", *args], capture_output=True, text=True, timeout=120,
                       env=env)
    assert p.returncode == 0, p.stderr
    return next(line for line in p.stdout.splitlines() if line.startswith("status: "))


def test_lang_flag_and_the_locale_choose_the_cli_window_language():
    assert run_sim({}, "--lang", "pl").startswith("status: znaleziono ścieżkę")
    assert run_sim({"LANG": "pl_PL.UTF-8"}).startswith("status: znaleziono ścieżkę")
    assert run_sim({"LANG": "pl_PL.UTF-8"}, "--lang", "en").startswith("status: path found")
    assert run_sim({"LC_ALL": "C"}).startswith("status: path found")


def make(window, path: str = "maps/m02.json") -> tuple[App, Driver]:
    app, d = window(path, ask_on_close=False)
    d.frames(2)
    return app, d


def test_planning_shows_before_the_result_and_no_path_says_why(window):
    app, d = make(window)
    app.status_line.log.clear()
    d.click(app.panel.find)
    assert list(app.status_line.log)[-2:] == ["planning", "path_found"]
    gx, gy = app.document.doc.goal
    ring = [(gx + dx, gy + dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if (dx, dy) != (0, 0)]
    for x, y in ring:  # wall the goal in, one stroke a cell (a click on a wall erases it)
        if app.document.doc.grid.is_free(x, y):
            d.click_at(d.cell_pos(x, y))
    assert app.status == "no path: goal is in another connected region" and app.status_error
    d.click_at(d.cell_pos(gx - 1, gy), button=3)  # open it again: the message goes at once
    assert app.status.startswith("path found") and not app.status_error


def test_markers_drag_in_view_mode_and_a_drop_on_a_wall_is_refused_visibly(window):
    app, d = make(window)
    app.plans.find_path()
    d.key(pygame.K_e)  # view mode: the markers still drag
    assert not app.editor.edit_mode
    sx, sy = app.document.doc.start
    g = app.document.doc.grid
    wall = next((x, sy) for x in range(sx + 1, g.width) if not g.is_free(x, sy))
    d.drag(d.cell_pos(sx, sy), d.cell_pos(*wall), steps=3 * (wall[0] - sx))
    assert app.document.doc.start == (wall[0] - 1, sy)  # the last free cell it passed
    assert app.status_error
    assert app.status == f"the start cannot be on a wall: it stays at {wall[0] - 1},{sy}"
    assert app.plans.result is not None and app.plans.result.found  # and it re-planned from there
    assert app.document.dirty and app.document.history.undos


def test_a_and_d_turn_at_the_turn_speed_not_the_drive_speed(window, robot_sim):
    app, d = make(window)
    watcher = RobotClient(robot_sim.host, robot_sim.port).connect()
    try:
        connect(d, app, robot_sim)
        d.click_at(d.cell_pos(20, 20))  # focus leaves the text entries
        d.key(pygame.K_d, up=False)
        assert wait_frames(d, lambda: watcher.wheel_speeds()[0] > 1.2, 3)
        wait_frames(d, lambda: False, 0.6)  # past the deadman: the repeats keep it turning
        left, right = watcher.wheel_speeds()
        assert left == pytest.approx(1.5, abs=0.3) and right == pytest.approx(-1.5, abs=0.3)
        assert watcher.status()["state"] == "driving"
        d.key_up(pygame.K_d)
        assert wait_frames(d, lambda: max(map(abs, watcher.wheel_speeds())) < 0.1, 3)
        slider = app.panel.turn
        knob = slider.sliding_button.rect.center
        d.drag(knob, (slider.rect.left + 25, knob[1]))  # towards the slow end
        turn = app.robot_panel.turn_speed
        assert turn < 0.8 and shown(app.panel.captions[slider]) == f"Turn {turn:.1f}"
        d.click_at(d.cell_pos(20, 20))
        d.key(pygame.K_a, up=False)
        assert wait_frames(d, lambda: watcher.wheel_speeds()[1] > app.robot_panel.turn_speed * 0.7, 3)
        left, right = watcher.wheel_speeds()
        assert right == pytest.approx(app.robot_panel.turn_speed, abs=0.3) and left < 0
        d.key_up(pygame.K_a)
        d.key(pygame.K_w, up=False)  # W still drives at the drive speed (0.8 x 6 rad/s)
        assert wait_frames(d, lambda: min(watcher.wheel_speeds()) > 4.0, 3)
        d.key_up(pygame.K_w)
    finally:
        watcher.close()
        app.close()


def test_a_long_status_ends_with_an_ellipsis_after_a_word():
    """At 1280x800 the status line was cut mid-word without an ellipsis."""
    pygame.font.init()
    from pathbot.app.status_line import fit_text
    font = pygame.font.Font(None, 22)
    text = "no path for the robot: the way between the walls is narrower than its body " * 3
    cut = fit_text(font, text, 400)
    assert cut.endswith("…") and font.size(cut)[0] <= 400 and text.startswith(cut[:-1])
    assert text[len(cut) - 1] == " "  # after a whole word
    assert fit_text(font, "short", 400) == "short"


@pytest.mark.parametrize("lang", ["en", "pl"])
def test_every_panel_button_s_label_fits_it_in_both_languages(window, lang):
    """No label is clipped (Polish 'Rozpocznij', 'Pauza', 'Eksploruj' and 'Robot start' were),
    also after the buttons that change their label are pressed."""
    from pygame_gui.elements import UIButton

    from pathbot.app.panel import label_width
    app, d = window("maps/m02.json", lang=lang, save_on_close=False)
    d.frames(2)

    def clipped() -> list[str]:
        return [shown(b) for b in vars(app.panel).values()
                if isinstance(b, UIButton) and label_width(b) > b.rect.w]
    assert clipped() == []
    for b in (app.panel.explore, app.panel.animate, app.panel.edit):
        d.click(b)  # Explore -> End, Animate: on, Edit: off
    d.frames(2)
    assert clipped() == []
    assert shown(app.panel.explore) != ("Explore" if lang == "en" else "Eksploruj")
