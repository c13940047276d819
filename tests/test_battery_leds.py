"""The battery, the status LEDs and discovery: robot-sim over loopback, the GUI's robot panel
with real events, and mDNS browsing for real inside a network namespace."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
import time

import pytest
from conftest import ROOT, RobotSim
from test_robot_sim import Line, status, wait_until

from pathbot.link import RobotClient


def pattern(c: Line) -> str:
    return c.ask("simLeds").split()[-1]


def test_battery_readings_sag_and_discharge(fast_sim):
    c = Line(fast_sim.port)
    v, pct = (float(x) for x in c.ask("getBattery").split())
    assert 16.5 < v <= 16.8 and pct > 95
    assert status(c)["battery_level"] == "ok" and float(status(c)["battery"]) == pytest.approx(v, abs=0.05)
    charge0 = float(dict(kv.split("=") for kv in c.ask("simStats").split())["battery_charge"])
    assert c.ask("setDeadman 0") == "ok" and c.ask("setSpeed 10 10") == "ok"
    lowest = v
    for _ in range(20):
        time.sleep(0.05)
        lowest = min(lowest, float(c.ask("getBattery").split()[0]))
    stats = dict(kv.split("=") for kv in c.ask("simStats").split())
    assert float(stats["battery_a"]) > 0.3  # the motors draw current...
    assert lowest < v - 0.02                # ...so the pack sags...
    assert float(stats["battery_charge"]) < charge0  # ...and discharges
    assert c.ask("stop") == "ok"
    assert c.ask("simBattery 20").startswith("error out of range")


def test_low_battery_refuses_auto_and_cutoff_stops(fast_sim):
    c = Line(fast_sim.port)
    assert c.ask("simBattery 13.4") == "ok"
    assert wait_until(lambda: status(c)["battery_level"] == "low", 5)
    assert pattern(c) == "low-battery"
    assert c.ask("setMode auto") == "ok" and c.ask("path add 1 0") == "ok"
    assert c.ask("path start") == "error low battery"
    assert c.ask("start") == "error low battery"  # the thesis's alias too
    assert c.ask("setMode manual") == "ok" and c.ask("setDeadman 0") == "ok"
    assert c.ask("forward") == "ok"
    assert c.ask("simBattery 12.5") == "ok"
    assert wait_until(lambda: status(c)["battery_level"] == "cutoff", 5)
    assert status(c)["state"] != "driving"
    assert c.ask("forward").startswith("error battery cutoff")
    assert pattern(c) == "cutoff" and c.ask("simLeds").split()[:3] == ["6e0000"] * 3
    assert c.ask("getLeds") == c.ask("simLeds")


def test_every_state_shows_its_own_leds(fast_sim):
    c = Line(fast_sim.port)
    seen = {pattern(c)}
    assert seen == {"connected"}
    assert c.ask("setDeadman 0") == "ok" and c.ask("forward") == "ok"
    assert wait_until(lambda: pattern(c) == "manual", 2)
    assert c.ask("stop") == "ok" and pattern(c) == "stopped"
    assert c.ask("setMode auto") == "ok" and c.ask("setPose 0 0 0") == "ok"
    assert c.ask("path clear") == "ok" and c.ask("path add 0.3 0") == "ok"
    assert c.ask("path start") == "ok" and pattern(c) == "auto"
    assert wait_until(lambda: pattern(c) == "arrived", 10)
    assert c.ask("simWifi down") == "ok" and pattern(c) == "no-wifi"
    assert c.ask("simWifi up") == "ok"
    assert c.ask("path clear") == "ok" and c.ask("path add 2 0") == "ok" and c.ask("path start") == "ok"
    assert c.ask("simStall 500") == "ok"  # the motor watchdog trips: fault
    assert wait_until(lambda: pattern(c) == "fault", 3)
    frames = {c.ask("getLeds").rsplit(" ", 1)[0] for _ in range(12) if not time.sleep(0.01)}
    assert "000000 000000 000000" in frames and "6e0000 6e0000 6e0000" in frames  # it blinks


def test_the_client_reads_battery_leds_and_version(robot_sim):
    with RobotClient(robot_sim.host, robot_sim.port) as c:
        v, pct = c.battery()
        colours, name = c.leds()
        assert v > 16 and len(colours) == 3 and name == "connected"
        assert c.version()[1].isdigit()


def test_the_robot_panel_shows_leds_and_a_red_battery(window):
    from test_app_link import connect, wait_frames
    sim = RobotSim(time_scale=4.0)
    app, d = window()
    try:
        d.frames(2)
        connect(d, app, sim)
        assert wait_frames(d, lambda: app.robot_panel.telemetry.get("leds"), 3)
        rect = app.panel.leds_rect
        assert app.screen.get_at((rect.x + 10, rect.centery))[:3] == (0, 0, 255)  # blue, scaled
        with RobotClient(sim.host, sim.port) as c:
            c.request("simBattery 13.3")
        assert wait_frames(d, lambda: app.robot_panel.telemetry["status"].get("battery_level") == "low", 5)
        d.frames(2)
        reds = [app.screen.get_at((x, rect.centery)) for x in range(rect.x + 80, rect.right)]
        assert any(p.r > 200 and p.g < 110 for p in reds)  # the battery text turned red
    finally:
        app.close()
        sim.stop()


def test_find_lists_robots_and_picking_fills_the_address(window):
    from test_app_link import wait_frames

    from pathbot.link.discovery import FoundRobot
    app, d = window("maps/m02.json", save_on_close=False)
    app.finder.browse_fn = lambda timeout: [FoundRobot("pathbot", "10.1.2.3", 4444, "0.4.0", "3"),
                                            FoundRobot("other", "::1", 3333, "0.4.0", "3")]
    d.frames(2)
    d.click(app.panel.find_robots)
    assert "searching" in app.status_line.log  # (this browse answers at once)
    assert wait_frames(d, lambda: app.finder.list is not None, 5), app.status
    assert app.status == "found 2 robot(s): pick one" and not app.status_error
    item = app.finder.list.item_list[0]["button_element"]
    d.click(item)
    d.frames(3)
    assert app.panel.host.get_text() == "10.1.2.3" and app.panel.port.get_text() == "4444"
    assert "picked pathbot" in app.status and app.finder.window is None
    app.finder.browse_fn = lambda timeout: []
    d.click(app.panel.find_robots)
    assert wait_frames(d, lambda: "no robots found" in app.status, 5)
    assert app.status_error


NETNS_SCRIPT = textwrap.dedent("""
    set -e
    ip link set lo up
    ip link set lo multicast on
    ip route add 224.0.0.0/4 dev lo
    "$PY" -m pathbot.cli sim maps/m02.json --headless --frames 900 --no-save --robot-sim "$SIM" &
    APP=$!
    sleep 3
    "$PY" -m pathbot.cli robots --timeout 3
    kill $APP; wait $APP || true
""")


def test_make_runs_robot_sim_is_found_over_mdns_for_real(tmp_path):
    """In a network namespace of its own (loopback only, multicast switched on there), the
    simulator started as `make run` starts it advertises its robot-sim, and `pathbot robots`
    finds it."""
    if os.geteuid() != 0 or shutil.which("unshare") is None or shutil.which("ip") is None:
        pytest.skip("needs root, unshare and ip to make a network namespace with multicast")
    probe = subprocess.run(["unshare", "-n", "true"], capture_output=True)
    if probe.returncode != 0:
        pytest.skip(f"cannot create a network namespace here: {probe.stderr.decode().strip()}")
    exe = os.environ.get("ROBOT_SIM", str(ROOT / "build" / "host" / "robot-sim"))
    env = dict(os.environ, PY=sys.executable, SIM=exe, SDL_VIDEODRIVER="dummy")
    p = subprocess.run(["unshare", "-n", "sh", "-c", NETNS_SCRIPT], cwd=ROOT, env=env,
                       capture_output=True, text=True, timeout=90)
    assert p.returncode == 0, p.stdout + p.stderr
    lines = [ln for ln in p.stdout.splitlines() if ln.startswith("robot-sim on")]
    assert lines, p.stdout + p.stderr
    assert "127.0.0.1:3333" in lines[0] and "proto 4" in lines[0]
