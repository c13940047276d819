"""Framing that cannot misread a line client: pathbot's clients' first lines, split at
every byte by the network with 50 ms and 300 ms gaps, each run as one command; the
thesis's clients still get seed framing."""

from __future__ import annotations

import socket
import time

import pytest

from pathbot.link import RobotClient

FIRST_LINES = {  # what pathbot's clients send first, and the reply each must get
    "ping": "pong", "hello": "open", "getVersion": "pathbot", "setMode auto": "ok",
    "setDeadman 5000": "ok", "simMapBegin 4 4 0.1 0.07": "ok",
}


def one_reply(sock: socket.socket, timeout: float = 3.0) -> list[str]:
    """Every reply line that arrives within ``timeout`` after the first (a second would be
    a line read as two commands)."""
    sock.settimeout(timeout)
    buf = b""
    while b"\n" not in buf:
        chunk = sock.recv(4096)
        if not chunk:
            break
        buf += chunk
    sock.settimeout(0.6)  # longer than the first seed pause: a second command would answer
    try:
        while True:
            chunk = sock.recv(4096)
            if not chunk:
                break
            buf += chunk
    except TimeoutError:
        pass
    return buf.decode().splitlines()


def split_send(port: int, data: bytes, at: int, gap: float, marker: bool) -> list[str]:
    with socket.create_connection(("127.0.0.1", port), timeout=5) as s:
        s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        if marker:
            s.sendall(b"\n")  # what pathbot.link sends on connect
        s.sendall(data[:at])
        time.sleep(gap)
        s.sendall(data[at:])
        return one_reply(s)


@pytest.mark.timeout(600)
def test_pathbot_first_lines_split_at_every_byte_run_as_one_command(robot_sim):
    for line, reply in FIRST_LINES.items():
        data = line.encode() + b"\n"
        for at in range(1, len(data)):
            got = split_send(robot_sim.port, data, at, 0.05, marker=True)
            assert len(got) == 1 and got[0].startswith(reply), (line, at, got)
    data = b"setDeadman 5000\n"
    for at in range(1, len(data)):
        got = split_send(robot_sim.port, data, at, 0.3, marker=True)
        assert got == ["ok"], (at, got)


def test_a_newline_client_without_the_marker_is_safe_up_to_the_first_pause(robot_sim):
    with socket.create_connection(("127.0.0.1", robot_sim.port), timeout=5) as s:
        s.sendall(b"setDeadman 5")
        time.sleep(0.3)
        s.sendall(b"000\ngetStatus\n")
        got = one_reply(s)
    assert got[0] == "ok" and "deadman=5000" in got[1], got


def test_the_thesis_console_still_gets_seed_framing(robot_sim):
    with socket.create_connection(("127.0.0.1", robot_sim.port), timeout=5) as s:
        s.settimeout(1.5)  # the thesis's console.py waits 1 s; its reply comes after 0.5 s
        s.send(b"ping")
        assert s.recv(1024) == b"pong"
        s.send(b"setMode manual")
        assert s.recv(1024) == b"ok"


def test_the_thesis_simulators_connect_puts_robot_sim_into_auto_mode(robot_sim):
    """Its Connect sends `ping` and `setMode auto` a few milliseconds apart, each one send, and
    reads the replies later: they were merged into one command (`Unknow command`, manual)."""
    with socket.create_connection(("127.0.0.1", robot_sim.port), timeout=5) as s:
        s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)  # a send, a segment, as a GUI's
        s.send(b"ping")
        time.sleep(0.01)
        s.send(b"setMode auto")
        s.settimeout(3)
        got = b""
        while len(got) < len(b"pongok"):
            got += s.recv(1024)
        assert got == b"pongok", got
    with RobotClient(robot_sim.host, robot_sim.port) as c:
        assert c.status()["mode"] == "auto"
