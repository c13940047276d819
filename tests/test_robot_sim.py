"""The real robot-sim over loopback TCP: every command, concurrency, framing, safety."""

from __future__ import annotations

import math
import socket
import threading
import time

import pytest


class Line:
    """A raw line-based connection, independent of pathbot.link."""

    def __init__(self, port: int, timeout: float = 5.0) -> None:
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        self.buf = b""

    def send(self, data: bytes) -> None:
        self.sock.sendall(data)

    def reply(self) -> str:
        while b"\n" not in self.buf:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("closed")
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return line.decode()

    def ask(self, text: str) -> str:
        self.send(text.encode() + b"\n")
        return self.reply()

    def close(self) -> None:
        self.sock.close()


def nums(text: str) -> list[float]:
    return [float(v) for v in text.split()]


def status(c: Line) -> dict[str, str]:
    return dict(kv.split("=", 1) for kv in c.ask("getStatus").split())


def wait_until(pred, timeout: float, step: float = 0.02) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if pred():
            return True
        time.sleep(step)
    return False


def test_every_command_and_reply(robot_sim):
    c = Line(robot_sim.port)
    assert c.ask("ping") == "pong"
    assert nums(c.ask("getRadialEngineSpeed")) == [0.0, 0.0]
    assert c.ask("setMode manual") == "ok"
    assert c.ask("setWheelRadialSpeed 4") == "ok"
    for cmd in ("forward", "backwards", "turnLeft", "turnRight", "noMovment", "stop"):
        assert c.ask(cmd) == "ok", cmd
    assert c.ask("setSpeed 1 1") == "ok"
    assert c.ask("setPose 0.5 0.25 1.0") == "ok"
    x, y, th = nums(c.ask("getPose"))
    assert (x, y, th) == pytest.approx((0.5, 0.25, 1.0), abs=0.05)
    assert nums(c.ask("simTruePose"))[:2] == pytest.approx([0.5, 0.25], abs=0.05)
    assert c.ask("path clear") == "ok"
    assert c.ask("path add 1 1") == "ok"
    assert c.ask("setDeadman 250") == "ok"
    st = status(c)
    assert st["mode"] == "manual" and st["deadman"] == "250" and st["wps"] == "1"
    assert st["state"] in ("idle", "driving", "stopped", "arrived")
    assert "getPose" in c.ask("help")
    assert c.ask("setMode auto") == "ok"
    assert c.ask("path start") == "ok"
    assert status(c)["state"] == "driving"
    assert c.ask("stop") == "ok"
    assert c.ask("close") == "ok"
    with pytest.raises((ConnectionError, OSError)):
        c.reply()


@pytest.mark.parametrize("line, reply", [
    ("jump", "error unknown command: jump"),
    ("ping 1", "error wrong number of arguments: ping takes 0"),
    ("setSpeed 1 nan", "error bad number: nan"),
    ("setSpeed inf 1", "error bad number: inf"),
    ("setSpeed 1 1.5.5", "error bad number: 1.5.5"),
    ("setMode turbo", "error out of range: setMode takes manual or auto"),
    ("path start", "error wrong mode: path start needs setMode auto"),
    ("", "error empty line"),
])
def test_error_replies(robot_sim, line, reply):
    c = Line(robot_sim.port)
    assert c.ask("ping") == "pong"  # (newlines before a connection's first command are skipped)
    assert c.ask(line) == reply
    assert c.ask("ping") == "pong"


def test_four_clients_then_busy(robot_sim):
    clients = [Line(robot_sim.port) for _ in range(4)]
    for i, c in enumerate(clients):
        assert c.ask(f"setDeadman {i}") == "ok"
    fifth = Line(robot_sim.port)
    assert fifth.reply() == "error busy"
    with pytest.raises((ConnectionError, OSError)):
        fifth.reply()
    for c in clients:
        assert c.ask("ping") == "pong"
    clients[0].close()
    assert wait_until(lambda: status(clients[1])["clients"] == "3", 2)
    again = Line(robot_sim.port)
    assert again.ask("ping") == "pong"


def test_byte_at_a_time_and_pipelined(robot_sim):
    c = Line(robot_sim.port)
    for b in b"ping\r\ngetPose\n":
        c.send(bytes([b]))
        time.sleep(0.001)
    assert c.reply() == "pong"
    assert len(nums(c.reply())) == 3
    c.send(b"ping\n" * 500 + b"setDeadman 7\n" + b"getStatus\n")
    replies = [c.reply() for _ in range(502)]
    assert replies[:500] == ["pong"] * 500
    assert replies[500] == "ok" and "deadman=7" in replies[501]


def test_garbage_and_huge_lines_do_not_disturb_others(robot_sim):
    good = Line(robot_sim.port)
    bad = Line(robot_sim.port)
    errors: list[str] = []
    count = [0]
    started = threading.Event()
    stop = threading.Event()

    def keep_pinging():
        while not stop.is_set():
            r = good.ask("ping")
            if r != "pong":
                errors.append(r)
            count[0] += 1
            started.set()

    t = threading.Thread(target=keep_pinging)
    t.start()
    try:
        assert started.wait(5)  # the good client is talking before the garbage starts
        bad.send(b"x" * 1_000_000 + b"\n")
        assert bad.reply() == "error line too long"
        bad.send(bytes(b for b in range(256) if b != 10) + b"\n")
        assert bad.reply() == "error invalid character"
        bad.send(b"\x00\x01\x02\xff\xfe\n")
        assert bad.reply() == "error invalid character"
        bad.send("zażółć\n".encode())
        assert bad.reply().startswith("error unknown command")
        assert bad.ask("ping") == "pong"
        end = time.monotonic() + 5  # and keeps being served after it
        while count[0] <= 10 and time.monotonic() < end:
            time.sleep(0.01)
    finally:
        stop.set()
        t.join(10)
    assert errors == [] and count[0] > 10


def test_deadman_in_simulated_time(fast_sim):
    c = Line(fast_sim.port)
    assert c.ask("forward") == "ok"
    assert status(c)["state"] == "driving"
    # 500 ms of simulated time are 50 ms of real time at time scale 10
    assert wait_until(lambda: status(c)["state"] == "stopped", 2)
    assert wait_until(lambda: max(abs(v) for v in nums(c.ask("getWheelSpeed"))) < 0.05, 2)


def test_disconnect_mid_drive_stops_motors(robot_sim):
    a = Line(robot_sim.port)
    watcher = Line(robot_sim.port)
    assert a.ask("setDeadman 0") == "ok"
    assert a.ask("setSpeed 8 8") == "ok"
    assert wait_until(lambda: nums(watcher.ask("getWheelSpeed"))[0] > 4, 3)
    a.close()
    assert wait_until(lambda: status(watcher)["state"] == "stopped", 2)
    assert wait_until(lambda: max(abs(v) for v in nums(watcher.ask("getWheelSpeed"))) < 0.05, 3)


def test_square_path_in_auto_mode(fast_sim):
    c = Line(fast_sim.port)
    assert c.ask("setPose 1 1 0") == "ok"
    assert c.ask("setMode auto") == "ok"
    for x, y in ((1.6, 1), (1.6, 1.6), (1, 1.6), (1, 1)):
        assert c.ask(f"path add {x} {y}") == "ok"
    assert c.ask("path start") == "ok"
    assert wait_until(lambda: status(c)["state"] == "arrived", 30, 0.05), status(c)
    x, y, _ = nums(c.ask("simTruePose"))
    assert math.hypot(x - 1, y - 1) < 0.05
    st = status(c)
    assert st["wp"] == "4" and st["wps"] == "4"


def test_client_that_stops_reading_is_dropped(robot_sim):
    hog = socket.create_connection(("127.0.0.1", robot_sim.port))
    hog.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    other = Line(robot_sim.port)
    payload = b"help\n" * 2000
    dropped = False
    try:
        for _ in range(400):
            hog.sendall(payload)
    except OSError:
        dropped = True
    assert other.ask("ping") == "pong"
    if not dropped:
        assert wait_until(lambda: status(other)["clients"] == "1", 10)
    hog.close()

