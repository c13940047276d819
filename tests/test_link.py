"""The robot link against the real robot-sim and against a misbehaving fake server."""

from __future__ import annotations

import math
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from fakeserver import line_server as FakeServer

from pathbot.link import LinkError, LinkLost, LinkRefused, LinkTimeout, LinkWorker, RobotClient, RobotError
from pathbot.link import protocol as P

ROOT = Path(__file__).resolve().parent.parent


def test_client_helpers_against_robot_sim(robot_sim):
    with RobotClient(robot_sim.host, robot_sim.port) as c:
        assert 0 < c.ping() < 1
        assert c.wheel_speeds() == (0.0, 0.0)
        c.set_mode("manual")
        c.set_wheel_speed(5)
        for cmd in P.MANUAL_COMMANDS:
            c.drive(cmd)
        c.set_speed(1.5, -1.5)
        c.stop()
        c.set_pose(1.0, 2.0, 0.5)
        assert c.pose() == pytest.approx((1.0, 2.0, 0.5), abs=0.02)
        assert c.true_pose()[:2] == pytest.approx((1.0, 2.0), abs=0.02)
        c.set_deadman(250)
        st = c.status()
        assert st["deadman"] == "250" and st["mode"] == "manual"
        c.send_path([(1.0, 2.0), (1.3, 2.0), (1.3, 2.3)], start=False)
        st = c.status()
        assert st["mode"] == "auto" and st["wps"] == "2" and st["state"] == "idle"
        x, y, th = c.pose()
        assert th == pytest.approx(0.0, abs=1e-6)
        c.path_start()
        assert c.status()["state"] == "driving"
        with pytest.raises(RobotError) as e:
            c.drive("forward")  # manual drive in auto mode
        assert "wrong mode" in e.value.reason
        with pytest.raises(ValueError):
            c.set_speed(float("nan"), 0)
        c.path_clear()


def test_refused_connection():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    with pytest.raises(LinkRefused):
        RobotClient("127.0.0.1", port, timeout=1).connect()


def _client(server, timeout=0.5) -> RobotClient:
    return RobotClient("127.0.0.1", server.port, timeout=timeout).connect()


def test_partial_lines_and_delays_are_fine():
    def slow(conn, line):
        for ch in b"po":
            conn.sendall(bytes([ch]))
            time.sleep(0.05)
        conn.sendall(b"ng\r\n")
    s = FakeServer(slow)
    c = _client(s, timeout=2)
    assert c.ping() > 0.05
    s.close()


def test_two_replies_in_one_packet_keep_their_order():
    def double(conn, line):
        if line == "getPose":
            conn.sendall(b"1 2 3\npong\n")
    s = FakeServer(double)
    c = _client(s)
    assert c.pose() == (1, 2, 3)
    c.sock.sendall(b"ping\n")  # the queued pong answers the next request
    assert c._read_line() == "pong"
    s.close()


def test_silence_is_a_timeout_not_a_hang():
    s = FakeServer(lambda conn, line: None)
    c = _client(s, timeout=0.3)
    t0 = time.monotonic()
    with pytest.raises(LinkTimeout):
        c.ping()
    assert time.monotonic() - t0 < 2
    assert not c.connected
    s.close()


def test_closed_connection_is_lost():
    s = FakeServer(lambda conn, line: False)
    c = _client(s)
    with pytest.raises(LinkLost):
        c.ping()
    s.close()


def test_garbage_replies_surface_as_errors():
    def garbage(conn, line):
        if line == "ping":
            conn.sendall(b"\x00\xffgarbage\n")
        elif line == "getPose":
            conn.sendall(b"one two\n")
        elif line == "stop":
            conn.sendall(b"error nope\n")
        else:
            conn.sendall(b"x" * 100000)
    s = FakeServer(garbage)
    c = _client(s)
    with pytest.raises(LinkError):
        c.ping()
    with pytest.raises(ValueError):
        c.pose()
    with pytest.raises(RobotError) as e:
        c.stop()
    assert e.value.reason == "nope"
    with pytest.raises(LinkLost):
        c.request("status")
    s.close()


def test_worker_reports_events_and_never_blocks(robot_sim):
    w = LinkWorker(poll_interval=0.05)
    try:
        t0 = time.monotonic()
        w.connect(robot_sim.host, robot_sim.port)
        assert time.monotonic() - t0 < 0.05  # returns at once
        kinds = set()
        end = time.monotonic() + 5
        while time.monotonic() < end and not {"connected", "telemetry"} <= kinds:
            kinds |= {e.kind for e in w.events()}
            time.sleep(0.01)
        assert {"connected", "telemetry"} <= kinds
        w.call("bad", lambda c: c.request("nonsense"))
        end = time.monotonic() + 2
        errors = []
        while time.monotonic() < end and not errors:
            errors = [e for e in w.events() if e.kind == "error"]
        assert errors and "unknown command" in errors[0].data["message"]
        assert w.connected
        robot_sim.stop()
        end = time.monotonic() + 5
        lost = []
        while time.monotonic() < end and not lost:
            lost = [e for e in w.events() if e.kind == "disconnected"]
            time.sleep(0.01)
        assert lost and not w.connected
    finally:
        w.close()


def test_pathbot_send_arrives_within_a_cell(fast_sim):
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "send", "maps/m02.json", "--robot",
                        fast_sim.address, "--wait", "--timeout", "60"], cwd=ROOT,
                       capture_output=True, text=True, timeout=90)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "from the goal" in p.stdout
    with RobotClient(fast_sim.host, fast_sim.port) as c:
        x, y, _ = c.true_pose()
        assert c.status()["state"] == "arrived"
    goal = (31 + 0.5) * 0.1, (17 + 0.5) * 0.1
    # the true pose: odometry from the thesis robot's single-channel encoders (direction taken
    # from the driven sign) drifts over m02's turns: 5-7 cm on an idle machine, 11 cm seen
    # under a parallel build (at 10x time the sign errors depend on scheduling)
    assert math.hypot(x - goal[0], y - goal[1]) < 0.15


def test_pathbot_send_without_a_robot_fails_clearly():
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "send", "maps/m02.json", "--robot",
                        "127.0.0.1:1"], cwd=ROOT, capture_output=True, text=True, timeout=30)
    assert p.returncode == 2 and "refused" in p.stderr and "Traceback" not in p.stderr


def test_console_piped_and_one_shot(robot_sim):
    p = subprocess.run([sys.executable, "tools/console.py", robot_sim.address], cwd=ROOT,
                       input="ping\ngetRadialEngineSpeed\nfoo\n", capture_output=True, text=True,
                       timeout=30)
    assert p.returncode == 0
    assert p.stdout.splitlines() == ["[server] pong", "[server] 0.000000 0.000000",
                                     "[server] error unknown command: foo"]
    p = subprocess.run([sys.executable, "tools/console.py", robot_sim.address, "-c", "ping"],
                       cwd=ROOT, capture_output=True, text=True, timeout=30)
    assert p.stdout.strip() == "[server] pong"


def test_console_bad_address_is_one_clear_line():
    for addr in ("127.0.0.1:1", "127.0.0.1:notaport"):
        p = subprocess.run([sys.executable, "tools/console.py", addr, "-c", "ping"], cwd=ROOT,
                           capture_output=True, text=True, timeout=30)
        assert p.returncode == 1
        assert len(p.stderr.strip().splitlines()) == 1 and "cannot connect" in p.stderr
