"""Record, replay, plot, GIF: a send on robot-sim recorded and replayed to the same end; the
replay window driven with real events; the plot's panels; the GIF's frames and size."""

from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

import pygame
import pytest
from gui import Driver, shown

from pathbot.session import read_log
from pathbot.session.summary import summarize
from pathbot.session.timeline import Timeline

ROOT = Path(__file__).resolve().parent.parent


def cli(*args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pathbot.cli", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def sent_log(tmp_path_factory) -> tuple[Path, str]:
    """A recorded ``pathbot send --wait`` on robot-sim with m02's walls; (log, send's stdout)."""
    from test_arrival import world_sim
    sim = world_sim("maps/m02.json", 4.0)
    log = tmp_path_factory.mktemp("rec") / "send.jsonl"
    try:
        p = cli("send", "maps/m02.json", "--robot", sim.address, "--wait", "--record", str(log))
    finally:
        sim.stop()
    assert p.returncode == 0, p.stdout + p.stderr
    return log, p.stdout


def test_a_recorded_send_replays_to_the_same_final_pose_and_summary(sent_log):
    log, out = sent_log
    final = re.search(r"state (\w+); final pose (\S+) (\S+) (\S+);", out)
    assert final, out
    p = cli("replay", str(log), "--headless")
    assert p.returncode == 0, p.stderr
    summary = dict(line.split(" ", 1) for line in p.stdout.splitlines())
    assert summary["state"] == final[1] == "arrived" and summary["arrived"] == "yes"
    assert summary["final_pose"] == " ".join(final.groups()[1:])
    assert summary["collisions"] == "0" and summary["faults"] == "none"
    assert float(summary["xtrack_max"].split()[0]) < 0.04  # inside the map's clearance
    assert float(summary["distance"].split()[0]) == pytest.approx(5.63, abs=0.15)
    s = read_log(log)
    kinds = {e["kind"] for e in s.events}
    assert {"map", "plan", "sent", "command", "telemetry", "end"} <= kinds
    lines = [e["line"] for e in s.of("command")]
    assert "path start" in lines and any(x.startswith("path add") for x in lines)
    assert any(x.startswith("simMapBegin") for x in lines)  # the walls went first
    tele = s.of("telemetry")
    assert all(e["true"] is not None and e["set_left"] is not None for e in tele)
    assert any(abs(e["set_left"]) > 1 for e in tele)  # the wheel setpoints, not zeros


def test_pathbot_plot_draws_the_four_panels_with_axes_and_units(sent_log, tmp_path):
    from pathbot.session.plot import plot_session
    log, _ = sent_log
    fig = plot_session(Timeline(read_log(log)))
    by_title = {ax.get_title(): ax for ax in fig.axes}
    assert set(by_title) == {"Wheel speeds", "Trail and path", "Cross-track error", "Battery"}
    wheels = by_title["Wheel speeds"]
    assert wheels.get_ylabel() == "wheel speed (rad/s)" and wheels.get_xlabel() == "time (s)"
    assert [ln.get_label() for ln in wheels.get_lines()] == [
        "left", "left setpoint", "right", "right setpoint"]
    trail = by_title["Trail and path"]
    assert (trail.get_xlabel(), trail.get_ylabel()) == ("x (m)", "y (m)")
    labels = {ln.get_label(): ln for ln in trail.get_lines()}
    assert {"path", "reported pose", "true pose"} <= set(labels)
    end = labels["true pose"].get_xydata()[-1]
    goal = labels["path"].get_xydata()[-1]
    assert math.dist(end, goal) < 0.03  # the trail ends at the path's end
    assert len(trail.get_images()) == 1  # the map under them
    assert by_title["Cross-track error"].get_ylabel() == "distance from the path (cm)"
    assert by_title["Battery"].get_ylabel() == "voltage (V)"
    assert len(by_title["Battery"].get_lines()[0].get_xdata()) > 10
    out = tmp_path / "plot.png"
    p = cli("plot", str(log), "-o", str(out))
    assert p.returncode == 0 and "4 panels" in p.stdout, p.stderr
    from PIL import Image
    with Image.open(out) as im:
        assert im.format == "PNG" and im.size == (1200, 800)


def test_replay_renders_a_gif_with_the_requested_frames_and_size(sent_log, tmp_path):
    from PIL import Image
    log, _ = sent_log
    duration = read_log(log).duration
    out = tmp_path / "r.gif"
    p = cli("replay", str(log), "--gif", str(out), "--speed", "4", "--gif-fps", "5",
            "--gif-width", "320")
    assert p.returncode == 0, p.stderr
    expected = math.floor(duration / 4 * 5 + 1e-9) + 1
    with Image.open(out) as im:
        assert im.n_frames == expected
        assert im.size[0] == 320 and 250 < im.size[1] < 300  # the map view's proportions
        assert im.info["duration"] == 200
    assert f"{expected} frames, 320x" in p.stdout


def test_a_gif_stays_under_its_size_limit_and_says_how(sent_log, tmp_path):
    from PIL import Image
    log, _ = sent_log
    out = tmp_path / "small.gif"
    p = cli("replay", str(log), "--gif", str(out), "--speed", "2", "--gif-fps", "10",
            "--gif-max-mb", "0.2")
    assert p.returncode == 0, p.stderr
    assert out.stat().st_size <= 200_000
    assert "every other frame dropped" in p.stdout or "scaled to" in p.stdout
    with Image.open(out) as im:
        assert im.n_frames >= 2


def test_the_replay_window_plays_pauses_steps_and_seeks(sent_log):
    from pathbot.app.replay import Replay
    log, _ = sent_log
    tl = Timeline(read_log(log))
    r = Replay(tl, speed=4.0)
    d = Driver(r)
    try:
        d.frames(2, dt=0.1)
        assert pygame.display.get_caption()[0] == f"pathbot replay — {log.name}"  # not its raw key
        assert r.playing and r.t == pytest.approx(0.8)
        d.click(r.play)  # Pause
        assert not r.playing and shown(r.play) == "Play"
        t = r.t
        d.frames(10, dt=0.1)
        assert r.t == t
        times = tl.events_times()
        d.click(r.step)
        assert r.t == next(x for x in times if x > t + 1e-9)
        d.key(pygame.K_LEFT)
        assert r.t < t + 1e-9 or r.t == pytest.approx(t)
        d.choose(r.speed_menu, "16x")
        assert r.speed == 16.0
        knob = r.slider.sliding_button.rect.center
        d.drag(knob, (r.slider.rect.right - 30, knob[1]))  # seek near the end
        assert r.t > 0.8 * tl.duration and not r.playing
        d.key(pygame.K_SPACE)
        d.frames(60, dt=0.1)
        assert r.t == tl.duration and not r.playing and shown(r.play) == "Play"
        m = tl.at(r.t)  # what is drawn at the end: the true pose at the path's end
        end = m.plan["metres"][-1]
        assert math.dist(m.true[-1], end) < 0.03
        state = [lab.text for lab in r.info]
        assert any(line.startswith("state arrived") for line in state), state
    finally:
        pygame.quit()


def test_replay_headless_rejects_a_malformed_log_in_one_line(tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"t":0,"kind":"header","format":"pathbot-session","version":1}\n{oops}\n'
                   '{"t":1,"kind":"status","text":"x"}\n')
    p = cli("replay", str(bad), "--headless")
    assert p.returncode == 2
    assert p.stderr.strip() == f"{bad}:2: bad JSON: Expecting property name enclosed in double quotes"
    p = cli("plot", str(bad), "-o", str(tmp_path / "x.png"))
    assert p.returncode == 2 and p.stderr.count("\n") == 1


def test_explore_record_replays_its_run(tmp_path):
    log = tmp_path / "ex.jsonl"
    p = cli("explore", "maps/m02.json", "--headless", "--record", str(log))
    assert p.returncode == 0, p.stderr
    distance = re.search(r"\((\S+) m\) driven", p.stdout)[1]
    s = dict(summarize(Timeline(read_log(log))))
    assert s["arrived"] == "yes"
    assert float(s["distance"].split()[0]) == pytest.approx(float(distance), abs=0.006)
    replans = re.search(r"replans (\d+)", p.stdout)[1]
    assert read_log(log).of("explore")[-1]["replans"] == int(replans)


def test_the_replay_window_draws_a_weighted_maps_costs(tmp_path):
    from pathbot.app import colors as C
    from pathbot.app.replay import Replay
    from pathbot.maps.loader import load_any
    from pathbot.session import Recorder, map_event
    doc = load_any("maps/m02.json")
    for x in range(5, 12):
        doc.grid.set_cost(x, 3, 7)
    log = tmp_path / "w.jsonl"
    rec = Recorder(log, "test")
    rec.event("map", **map_event(doc))
    rec.event("status", text="painted", error=False)
    rec.close()
    r = Replay(Timeline(read_log(log)), speed=1.0)
    d = Driver(r)
    try:
        d.frames(2, dt=0.1)
        w = doc.grid.width
        row = [r.view.index[3 * w + x] for x in (4, 5, 11, 12)]
        assert row == [C.I_FREE, C.I_COST[7], C.I_COST[7], C.I_FREE]
    finally:
        pygame.quit()


def test_the_plots_trail_panel_shades_costlier_cells_greyer():
    from pathbot.session.plot import _shades
    m = {"rows": ["..#.", "...."], "costs": ["1 2 1 9", "5 9 200 1"]}
    shades, k = _shades(m)
    (a, b, wall, c), (d, e, f, g) = shades.tolist()
    assert k == 1 and a == g == 0.0 and wall == 1.0
    assert 0 < b < d < e == f == c < wall
    assert _shades({"rows": [".#"]})[0].tolist() == [[0.0, 1.0]]
    # a map wider than the image: a pixel for a block of cells, its darkest (a wall stays seen)
    big, k = _shades({"rows": ["." * 2500, "." * 1234 + "#" + "." * 1265]})
    assert k == 3 and big.shape == (1, 834) and big[0, 1234 // 3] == 1.0 and big.sum() == 1.0


def test_a_recorded_send_keeps_its_scans_and_estimates_and_replay_draws_them(sent_log):
    """send --wait localizes: each turn and its estimate are in the log; the replay draws
    the estimate (teal) and the turn's returns (magenta) from it, and says its status."""
    from pathbot.app import colors as C
    from pathbot.app.replay import Replay
    log, _ = sent_log
    session = read_log(log)
    scans = [e for e in session.events if e["kind"] == "scan"]
    estimates = [e for e in session.events if e["kind"] == "estimate"]
    assert len(scans) > 10 and len(estimates) == len(scans)
    assert len(scans[-1]["ranges_mm"]) == 360 and estimates[-1]["status"] == "localized"
    tl = Timeline(session)
    m = tl.at(tl.duration)
    assert m.estimate is not None and m.scan is not None
    r = Replay(tl, speed=1.0)
    try:
        r.seek(tl.duration)
        r.draw()
        area = r.view.area
        colours = {r.screen.get_at((x, y))[:3] for x in range(area.left, area.right, 2)
                   for y in range(area.top, area.bottom, 2)}
        assert C.SCAN in colours and C.PARTICLE in colours
        assert any(label.text.startswith("estimate localized") for label in r.info)
    finally:
        r._quit()
