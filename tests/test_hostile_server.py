"""The laptop clients against fake, hostile servers: terminal escapes in replies, bad input,
a slow server against ``pathbot send --timeout``, and IPv6 literals."""

from __future__ import annotations

import socket
import subprocess
import sys
import time

import pytest
from conftest import ROOT, RobotSim
from fakeserver import FakeServer, lines

from pathbot.link.protocol import format_address, parse_address


@pytest.fixture
def hostile():
    """Replies to every line with terminal escapes, a bell, an RTL override and bad UTF-8."""
    def handler(conn, stopped):
        for _ in lines(conn):
            conn.sendall(b"\x1b]0;owned\x07\x1b[2J\xe2\x80\xae evil \xff\xfe\n")
    srv = FakeServer(handler)
    yield srv
    srv.close()


def console(*args, **kw):
    return subprocess.run([sys.executable, "tools/console.py", *args], cwd=ROOT,
                          capture_output=True, timeout=30, **kw)


def test_console_escapes_what_a_server_sends(hostile):
    p = console(hostile.address, "-c", "ping")
    assert p.returncode == 0
    out = p.stdout.decode("utf-8")  # valid UTF-8: the \xff bytes were escaped
    assert "\x1b" not in out and "\x07" not in out and "\u202e" not in out
    assert out.strip() == r"[server] \x1b]0;owned\x07\x1b[2J\u202e evil \xff\xfe"


def test_console_rejects_input_it_cannot_send(hostile):
    cases = [
        (("-c", "ping\ngetStatus"), None, "-c: a command is one line"),
        ((), b"ping\rgetStatus\n", "stdin line 1: a command is one line"),
        ((), b"ping\n\xff\xfe\n", "stdin line 2: not UTF-8 text"),
    ]
    for extra, stdin, message in cases:
        p = console(hostile.address, *extra, input=stdin if stdin is not None else b"")
        err = p.stderr.decode()
        assert p.returncode == 1, (extra, stdin, err)
        assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
        assert message in err


def test_console_takes_crlf_line_ends(robot_sim):
    p = console(robot_sim.address, input=b"ping\r\nping\r\n")
    assert p.returncode == 0 and p.stdout.decode().splitlines() == ["[server] pong"] * 2


def send_to(srv: FakeServer, timeout: float):
    """``pathbot send m02 --timeout`` against a fake server; (process, seconds it took)."""
    try:
        t0 = time.monotonic()
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "send", "maps/m02.json",
                            "--robot", srv.address, "--timeout", str(timeout)], cwd=ROOT,
                           capture_output=True, text=True, timeout=60)
        return p, time.monotonic() - t0
    finally:
        srv.close()


def test_pathbot_send_timeout_bounds_everything():
    """A server that answers every line, slowly: 1.5 s each. The old client waited per
    request (about 20 s for m02's upload); --timeout 3 must end it after about 3 s."""
    def handler(conn, stopped):
        for _ in lines(conn):
            if stopped.wait(1.5):
                return
            conn.sendall(b"ok\n")
    p, elapsed = send_to(FakeServer(handler), 3)
    assert p.returncode == 2 and "Traceback" not in p.stderr
    assert elapsed < 6, elapsed  # 3 s plus interpreter start-up, not 20
    assert "time" in p.stderr


def test_pathbot_send_timeout_bounds_a_silent_server():
    p, elapsed = send_to(FakeServer(lambda conn, stopped: stopped.wait(30)), 2)
    assert p.returncode == 2 and elapsed < 5


def test_ipv6_addresses_parse():
    assert parse_address("[::1]:3333") == ("::1", 3333)
    assert parse_address("[::1]") == ("::1", 3333)
    assert parse_address("::1") == ("::1", 3333)
    assert parse_address("[fe80::1%lo]:4000") == ("fe80::1%lo", 4000)
    assert format_address("::1", 5) == "[::1]:5"
    for bad in ("[::1", "[::1]x", "[1.2.3.4]:5", "a:b:c", "[::1]:0", "[::1]:99999", "h:\x1b"):
        with pytest.raises(ValueError):
            parse_address(bad)


def ipv6_loopback() -> bool:
    try:
        with socket.socket(socket.AF_INET6) as s:
            s.bind(("::1", 0))
        return True
    except OSError:
        return False


@pytest.mark.skipif(not ipv6_loopback(), reason="no IPv6 loopback on this machine")
def test_ipv6_literals_reach_robot_sim():
    sim = RobotSim(bind="::1")
    try:
        addr = f"[::1]:{sim.port}"
        p = console(addr, "-c", "ping")
        assert p.stdout.decode().strip() == "[server] pong", p.stderr
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "send", "maps/m02.json",
                            "--robot", addr], cwd=ROOT, capture_output=True, text=True, timeout=60)
        assert p.returncode == 0 and f"to {addr}" in p.stdout, p.stderr
    finally:
        sim.stop()
