"""The window's Record and GIF buttons, clicked as a user would, and what they write."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from test_app_link import connect, wait_frames

from pathbot.session import read_log
from pathbot.session.summary import summarize
from pathbot.session.timeline import Timeline

ROOT = Path(__file__).resolve().parent.parent
M02 = str(ROOT / "maps" / "m02.json")


@pytest.fixture
def opened(window, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the buttons name their files in the current folder
    return window(M02, ask_on_close=False)


def test_record_button_logs_the_map_plans_edits_and_the_disc(opened, tmp_path):
    app, d = opened
    d.frames(2)
    d.click(app.session.record_button)
    assert app.status.startswith("recording the session to pathbot-session-"), app.status
    log = next(tmp_path.glob("pathbot-session-*.jsonl"))
    d.click(app.panel.find)
    d.click(app.panel.sim_start)
    assert wait_frames(d, lambda: app.robot.arrived, 60), app.status
    d.drag(d.cell_pos(20, 5), d.cell_pos(24, 5))  # paint a wall: the map changes
    d.click(app.session.record_button)
    assert app.status.startswith("recorded ") and str(log.name) in app.status, app.status
    s = read_log(log)
    maps = s.of("map")
    assert len(maps) == 2 and maps[0]["rows"] != maps[1]["rows"]
    assert "#" in maps[1]["rows"][5][20:25]
    plans = s.of("plan")
    assert plans and plans[0]["found"] and plans[0]["waypoints"]
    discs = s.of("disc")
    assert len(discs) > 10 and discs[-1]["arrived"]
    texts = [e["text"] for e in s.of("status")]
    assert any(t.startswith("path found") for t in texts)
    summary = dict(summarize(Timeline(s)))
    assert summary["arrived"] == "yes" and summary["plans"] == str(len(plans))
    assert s.events[-1]["kind"] == "end"


def test_a_cost_stroke_is_logged_with_the_costs_and_replays_them(opened, tmp_path):
    import pygame

    from pathbot.session.events import map_grid
    app, d = opened
    d.frames(2)
    d.click(app.session.record_button)
    log = next(tmp_path.glob("pathbot-session-*.jsonl"))
    d.key(pygame.K_7, char="7")
    d.drag(d.cell_pos(20, 5), d.cell_pos(24, 5))  # a cost-7 stroke: free cells, dearer
    d.frames(2)
    d.click(app.session.record_button)
    maps = read_log(log).of("map")
    assert len(maps) == 2 and maps[0]["costs"] is None  # a uniform map has no cost layer
    assert maps[0]["rows"] == maps[1]["rows"]  # no wall: only the costs changed
    grid = map_grid(maps[1])
    assert [grid.cost(x, 5) for x in range(19, 26)] == [1, 7, 7, 7, 7, 7, 1]
    assert grid == app.document.doc.grid


def test_record_button_logs_the_robot_link_and_telemetry(opened, tmp_path):
    from conftest import RobotSim
    sim = RobotSim(time_scale=4.0)
    try:
        app, d = opened
        d.frames(2)
        d.click(app.session.record_button)
        connect(d, app, sim)
        d.click(app.panel.send_path)
        assert wait_frames(d, lambda: "path sent" in app.status, 5), app.status
        d.click(app.panel.robot_start)
        rp = app.robot_panel
        assert wait_frames(d, lambda: rp.telemetry.get("status", {}).get("state") == "arrived", 60)
        wait_frames(d, lambda: False, 0.5)  # one more telemetry sample
        d.click(app.session.record_button)
    finally:
        sim.stop()
    s = read_log(next(tmp_path.glob("pathbot-session-*.jsonl")))
    assert s.of("sent") and len(s.of("sent")[-1]["metres"]) > 2
    lines = [e["line"] for e in s.of("command")]
    assert "path start" in lines and "getStatus" in lines and "simTruePose" in lines
    tele = s.of("telemetry")
    assert tele[-1]["state"] == "arrived" and tele[-1]["true"] is not None
    summary = dict(summarize(Timeline(s)))
    assert summary["arrived"] == "yes" and summary["collisions"] == "0"


def test_gif_button_writes_a_gif_of_the_map_view(opened, tmp_path):
    from PIL import Image
    app, d = opened
    d.frames(2)
    d.click(app.session.gif_button)
    assert app.status.startswith("recording a GIF of the map"), app.status
    d.click(app.panel.sim_start)
    end = time.monotonic() + 1.0
    while time.monotonic() < end:
        d.frames(1)
        time.sleep(0.01)
    d.click(app.session.gif_button)
    assert app.status.startswith("wrote pathbot-"), app.status
    gif = next(tmp_path.glob("pathbot-*.gif"))
    with Image.open(gif) as im:
        assert im.size[0] == 480
        view = app.view.area
        assert im.size[1] == round(view.h * 480 / view.w)
        assert im.n_frames >= 5  # 10 frames a second for about a second


def test_sim_record_and_gif_from_the_command_line(tmp_path):
    import subprocess
    import sys

    from PIL import Image
    log, gif = tmp_path / "s.jsonl", tmp_path / "s.gif"
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "sim", M02, "--headless", "--simulate",
                        "--frames", "120", "--no-save", "--record", str(log), "--gif", str(gif),
                        "--gif-width", "200", "--gif-view", "window"], cwd=tmp_path,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "recorded " in p.stdout and f"gif: wrote {gif}" in p.stdout
    with Image.open(gif) as im:
        assert im.size == (200, 125)  # the whole 1280x800 window
    s = read_log(log)
    assert s.of("map") and s.of("plan") and s.of("disc")


def test_a_killed_window_leaves_a_log_that_reads_to_its_last_whole_line(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    log = tmp_path / "killed.jsonl"
    p = subprocess.Popen([sys.executable, "-m", "pathbot.cli", "sim", M02, "--headless",
                          "--simulate", "--frames", "1000000", "--no-save", "--record", str(log)],
                         cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    def discs() -> int:
        return log.read_bytes().count(b'"kind":"disc"') if log.exists() else 0
    try:
        end = time.monotonic() + 60
        while time.monotonic() < end and discs() < 5:
            time.sleep(0.05)
    finally:
        os.kill(p.pid, signal.SIGKILL)
        p.wait(10)
    s = read_log(log)
    assert s.of("map") and s.of("plan") and len(s.of("disc")) >= 5
    assert not s.of("end")  # it never closed; what it wrote is all there
    # and every byte of it is whole lines, or a cut last line the reader dropped
    assert log.read_bytes().endswith(b"\n") or s.truncated


def test_the_replay_window_shows_an_exploration_with_the_walls_it_learned(tmp_path):
    import subprocess
    import sys

    import pygame

    from pathbot.app import colors as C
    from pathbot.app.replay import Replay
    log = tmp_path / "ex.jsonl"
    subprocess.run([sys.executable, "-m", "pathbot.cli", "explore", M02, "--headless", "--record",
                    str(log)], check=True, capture_output=True, timeout=120)
    tl = Timeline(read_log(log))
    r = Replay(tl)
    try:
        r.seek(tl.duration)
        r.draw()
        learned = {tuple(c) for e in tl.kind("explore") for c in e["walls"]}
        assert learned
        w = r.view.index_w
        for x, y in learned:
            assert r.view.index[y * w + x] == C.I_WALL  # the known walls solid
        unseen = [(x, y) for y, row in enumerate(tl.kind("map")[0]["rows"])
                  for x, c in enumerate(row) if c == "#" and (x, y) not in learned]
        assert unseen and all(r.view.index[y * w + x] == C.I_FAINT for x, y in unseen)
    finally:
        pygame.quit()
