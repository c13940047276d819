"""The real robot-sim over loopback TCP: every command, concurrency, framing, safety."""

from __future__ import annotations

import math
import os
import socket
import threading
import time

import pytest

from pathbot.link import RobotClient, RobotError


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


def test_sim_stats_checks_its_arguments(robot_sim):
    with RobotClient(robot_sim.host, robot_sim.port) as c:
        assert c.request("simStats").startswith("steps=")
        assert c.request("simStats reset").startswith("steps=")
        for bad in ("simStats now", "simStats reset reset"):
            with pytest.raises(RobotError, match="simStats takes nothing or reset"):
                c.request(bad)


def test_a_frozen_robot_sim_stops_its_motors_as_the_task_watchdog_would(robot_sim):
    """SIGSTOP for 3 s while driving: the ESP32's task watchdog would reset the chip after 1 s;
    robot-sim models it: the motors stop, the robot reports a fault, and it does not drive on."""
    import math
    import os
    import signal
    import time
    with RobotClient(robot_sim.host, robot_sim.port) as c:
        c.set_deadman(0)
        c.set_mode("manual")
        c.drive("forward")
        time.sleep(1.0)
        x0, y0, _ = c.true_pose()
        os.kill(robot_sim.proc.pid, signal.SIGSTOP)
        time.sleep(3.0)
        os.kill(robot_sim.proc.pid, signal.SIGCONT)
        time.sleep(1.0)
        st = c.status()
        x1, y1, _ = c.true_pose()
    assert st["state"] == "fault" and st["reason"] == "watchdog", st
    assert int(st["late_ms"]) >= 2500, st
    assert math.hypot(x1 - x0, y1 - y0) < 0.05  # it stopped (it drove 0.80 m before)


def test_pipelined_scans_do_not_stall_the_control_loop(tmp_path):
    """70 wide scans sent at once on a 100 m map while driving: the io thread is busy for a
    while, and simulated time waits for it (lock-step), so no control step is skipped, the
    watchdog does not trip and the robot drives on as it would have."""
    from conftest import RobotSim
    world = tmp_path / "big.map"
    world.write_text("\n".join(["." * 2000] * 2000) + "\n")
    sim = RobotSim(extra=("--map", str(world), "--cell-size", "0.05"))
    try:
        with RobotClient(sim.host, sim.port, timeout=30) as c:
            c.set_pose(50, 50, 0)
            c.set_deadman(0)
            c.set_mode("manual")
            c.drive("forward")
            c.sock.sendall(b"simScan 360 360 100\n" * 70)
            for _ in range(70):
                assert len(c._read_line().split()) == 360
            status, stats = c.status(), c.request("simStats")
        assert status["state"] == "driving" and status["reason"] == "none", status
        assert status["late_ms"] == "0"
        assert "skipped_steps=0" in stats and "watchdog_trips=0" in stats, stats
    finally:
        sim.stop()


def test_one_map_upload_at_a_time(robot_sim):
    """Two clients' uploads interleaved used to leave the second's walls after the first's
    simMapEnd said ok: the first owns its upload until simMapEnd or its disconnect."""
    a, b = Line(robot_sim.port), Line(robot_sim.port)
    try:
        assert a.ask("simMapBegin 4 1 0.1") == "ok"
        busy = "error busy: another client is uploading a map"
        assert [b.ask(x) for x in ("simMapBegin 4 1 0.1", "simMapRow 0 0 f", "simMapEnd")] == [busy] * 3
        assert a.ask("simMapRow 0 0 1") == "ok" and a.ask("simMapEnd") == "ok"  # a wall at x=3
        assert b.ask("simMapBegin 4 1 0.1") == "ok"  # free again
        b.close()  # and a client that leaves mid-upload frees it too
        b = Line(robot_sim.port)
        assert wait_until(lambda: a.ask("simMapBegin 4 1 0.1") == "ok", 10)
    finally:
        a.close()
        b.close()


def test_a_fifo_as_the_saved_parameters_is_refused_and_robot_sim_still_listens(tmp_path):
    from conftest import RobotSim
    os.mkfifo(tmp_path / "params.txt")
    sim = RobotSim(extra=("--state-dir", str(tmp_path)))  # it used to hang here, before listening
    try:
        with RobotClient(sim.host, sim.port) as c:
            assert c.request("paramsInfo").startswith("schema=1 stored=0")
    finally:
        sim.stop()
    assert "is a FIFO" in sim.proc.stderr.read()


def test_a_save_never_writes_through_a_planted_symlink(tmp_path):
    from conftest import RobotSim
    victim = tmp_path / "victim.txt"
    victim.write_text("mine\n")
    (tmp_path / "params.txt.tmp").symlink_to(victim)
    sim = RobotSim(extra=("--state-dir", str(tmp_path)))
    try:
        with RobotClient(sim.host, sim.port) as c:
            c.request("setParam pid_kp 5")
            assert c.request("saveParams") == "ok"
    finally:
        sim.stop()
    assert victim.read_text() == "mine\n"
    assert (tmp_path / "params.txt").read_text().startswith("pathbot-params 1\n")
    left = [p.name for p in tmp_path.iterdir() if p.name.startswith("params.txt.")]
    assert left == ["params.txt.tmp"]  # the planted link, and no temporary file left behind
