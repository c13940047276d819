"""robot-sim as the thesis robot: its clients' framing, its units and commands, and the
safety behaviours (eviction, busy, watchdog, stalls, accept back-off), over real loopback."""

from __future__ import annotations

import math
import resource
import socket
import threading
import time

from conftest import RobotSim
from test_robot_sim import Line, nums


class ThesisConsole:
    """Talks exactly as the thesis's console.py: one send() per command, no newline, then
    whatever one recv(1024) returns, with a 1 s timeout."""

    def __init__(self, port: int) -> None:
        self.s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.s.connect(("127.0.0.1", port))
        self.s.settimeout(1)

    def command(self, text: str) -> str:
        self.s.send(str.encode(text))
        try:
            return self.s.recv(1024).decode("utf-8")
        except TimeoutError:
            return ""

    def close(self) -> None:
        self.s.close()


def test_the_thesis_console_gets_bare_replies(robot_sim):
    c = ThesisConsole(robot_sim.port)
    try:
        assert c.command("ping") == "pong"
        left, right = (float(v) for v in c.command("getRadialEngineSpeed").split())
        assert left == right == 0.0
        assert c.command("setMode manual") == "ok"
        assert c.command("forward") == "ok"
        assert c.command("noMovment") == "ok"
        assert c.command("bogus") == "Unknow command"  # the thesis's words, typo included
        assert c.command("setMode auto") == "ok"
        assert c.command("addForwardPath 10") == "ok"
        assert c.command("start") == "ok"
        assert c.command("close") == "ok"
    finally:
        c.close()


def test_seed_connections_get_the_thesis_firmwares_leniency(robot_sim):
    """What pathbot refuses on a line connection, the thesis firmware answered ok; so does
    robot-sim on a seed-framed one (its System.cpp, firmware/README.md *Thesis parity*)."""
    c = ThesisConsole(robot_sim.port)
    watcher = Line(robot_sim.port)
    try:
        assert c.command("setMode fast") == "ok"           # the mode stays
        assert "mode=manual" in watcher.ask("getStatus")
        assert c.command("setMode") == "Unknow command"    # no argument: it fell through
        assert c.command("ping now") == "pong"             # extra words were never read
        assert c.command("setWheelRadialSpeed -3") == "ok"
        assert c.command("forward 5") == "ok"              # ... and drives backwards, as atof(-3) did
        time.sleep(0.5)
        wheels = nums(watcher.ask("getWheelSpeed"))
        assert wheels[0] < -1 and wheels[1] < -1
        assert c.command("noMovment") == "ok"
        assert c.command("setWheelRadialSpeed abc") == "ok"  # atof("abc") is 0
        assert c.command("getTelemetry x").split()[-1] in ("idle", "stopped", "driving")
    finally:
        c.close()
        watcher.close()
    line = Line(robot_sim.port)  # a line connection keeps pathbot's errors
    try:
        assert line.ask("setMode fast").startswith("error out of range")
        assert line.ask("setWheelRadialSpeed -3").startswith("error out of range")
        assert line.ask("forward 5") == "error wrong number of arguments: forward takes 0"
        assert line.ask("bogus") == "error unknown command: bogus"
    finally:
        line.close()


def test_the_thesis_manual_window_drives_without_reading(robot_sim):
    # robot.py sends on key down and key up and never reads its socket
    s = socket.create_connection(("127.0.0.1", robot_sim.port))
    watcher = Line(robot_sim.port)
    try:
        s.send(b"setMode manual")  # on Connect; a key is pressed later, as a person presses it
        time.sleep(0.6)  # (a connection's first seed command ends after 500 ms of silence)
        s.send(b"forward")
        time.sleep(0.3)
        assert float(watcher.ask("getStatus").split("left=")[1].split()[0]) > 0
        s.send(b"noMovment")
        time.sleep(0.3)
        assert "state=idle" in watcher.ask("getStatus")
    finally:
        s.close()
        watcher.close()


def test_newline_clients_are_unchanged_and_a_split_line_stays_one_line(robot_sim):
    c = Line(robot_sim.port)
    try:
        c.send(b"pi")
        time.sleep(0.005)  # well under the 30 ms pause
        c.send(b"ng\nping\n")
        assert c.reply() == "pong" and c.reply() == "pong"
        time.sleep(0.1)
        c.send(b"pi")
        time.sleep(0.1)  # a pause mid-line after newline framing was chosen changes nothing
        c.send(b"ng\n")
        assert c.reply() == "pong"
    finally:
        c.close()


def test_wheel_and_motor_speeds(robot_sim):
    c = Line(robot_sim.port)
    try:
        c.ask("setDeadman 0")
        c.ask("setSpeed 4 -2")
        time.sleep(1.5)
        motor = nums(c.ask("getRadialEngineSpeed"))
        wheel = nums(c.ask("getWheelSpeed"))
        assert abs(wheel[0] - 4) < 0.4 and abs(wheel[1] + 2) < 0.4
        # the thesis's order: the GPIO 22/21 motor (the right wheel) first
        assert abs(motor[1] / 50 - wheel[0]) < 0.3 and abs(motor[0] / 50 - wheel[1]) < 0.3
    finally:
        c.close()


def test_relative_moves_run_on_start(fast_sim):
    c = Line(fast_sim.port)
    try:
        for cmd in ("setPose 0 0 0", "setMode auto", "addForwardPath 40", "addTurnRightPath 90",
                    "addForwardPath 20", "start"):
            assert c.ask(cmd) == "ok", cmd
        end = time.monotonic() + 20
        while "state=arrived" not in c.ask("getStatus") and time.monotonic() < end:
            time.sleep(0.05)
        x, y, _ = nums(c.ask("simTruePose"))
        # right turn: heading towards +y in the map frame
        assert abs(x - 0.4) < 0.04 and abs(y - 0.2) < 0.04
    finally:
        c.close()


def test_a_full_server_evicts_the_longest_idle_client_only():
    sim = RobotSim(extra=("--max-clients", "2", "--idle-evict-ms", "600"))
    try:
        a, b = Line(sim.port), Line(sim.port)
        assert a.ask("ping") == "pong"
        time.sleep(0.2)
        assert b.ask("ping") == "pong"
        time.sleep(0.5)  # b idle 0.5 s, a idle 0.7 s
        # both under 600 ms is not enough for b, but a is past it
        c = Line(sim.port)
        assert a.reply() == "error evicted: idle"
        assert c.ask("ping") == "pong"
        assert b.ask("ping") == "pong"
        # b and c keep talking: a newcomer is turned away, nobody is evicted
        stop = threading.Event()

        def chatter(line: Line) -> None:
            while not stop.is_set():
                line.ask("ping")
                time.sleep(0.05)

        threads = [threading.Thread(target=chatter, args=(x,)) for x in (b, c)]
        for t in threads:
            t.start()
        time.sleep(0.8)
        d = Line(sim.port)
        assert d.reply() == "error busy"
        stop.set()
        for t in threads:
            t.join()
        assert b.ask("ping") == "pong" and c.ask("ping") == "pong"
    finally:
        sim.stop()


def test_the_watchdog_stops_the_motors_when_the_control_thread_stalls(robot_sim):
    c, watcher = Line(robot_sim.port, timeout=10), Line(robot_sim.port, timeout=10)
    try:
        c.ask("setDeadman 0")
        c.ask("forward")
        time.sleep(1.5)  # up to speed
        x0, y0, _ = nums(watcher.ask("simTruePose"))
        speed = float(watcher.ask("getStatus").split("left=")[1].split()[0]) * 0.032
        assert speed > 0.1
        assert c.ask("simStall 2000") == "ok"  # the io/control thread sleeps 2 s
        x1, y1, _ = nums(watcher.ask("simTruePose"))
        assert math.hypot(x1 - x0, y1 - y0) <= 0.4 * speed * 1.05
        status = watcher.ask("getStatus")
        assert "state=fault" in status
        assert "watchdog_trips=1" in watcher.ask("simStats")
        time.sleep(0.5)
        x2, y2, _ = nums(watcher.ask("simTruePose"))
        assert math.hypot(x2 - x1, y2 - y1) < 0.002  # and it stays stopped
    finally:
        c.close()
        watcher.close()


def test_a_server_stall_does_not_close_a_client_that_is_reading(robot_sim):
    a, b = Line(robot_sim.port, timeout=15), Line(robot_sim.port, timeout=15)
    try:
        n = 4000
        a.send(b"help\n" * n)  # about 1.3 MB of replies; a does not read yet
        time.sleep(0.5)        # the server's write to a is now blocked mid-way
        b.send(b"simStall 3500\n")
        got = 0
        while got < n:         # a reads all the time from now on
            a.reply()
            got += 1
        assert b.reply() == "ok"
        assert a.ask("ping") == "pong"
    finally:
        a.close()
        b.close()


def _cpu_seconds(pid: int) -> float:
    fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / 100.0


def test_accept_failures_back_off_instead_of_spinning():
    def few_fds() -> None:
        resource.setrlimit(resource.RLIMIT_NOFILE, (16, 16))

    sim = RobotSim(extra=("--max-clients", "64"), preexec_fn=few_fds)
    conns = []
    try:
        for _ in range(20):  # past the descriptor limit: accept() fails with EMFILE
            conns.append(socket.create_connection(("127.0.0.1", sim.port), timeout=2))
        time.sleep(0.3)
        before = _cpu_seconds(sim.proc.pid)
        time.sleep(2.0)
        assert _cpu_seconds(sim.proc.pid) - before < 0.5  # a spinning accept loop takes ~2 s
        for s in conns:
            s.close()
        conns = []
        c = Line(sim.port)  # descriptors are free again: it is served
        assert c.ask("ping") == "pong"
        c.close()
    finally:
        for s in conns:
            s.close()
        sim.stop()


def test_a_thesis_client_drives_until_nomovment_as_the_thesis_firmware_did(robot_sim):
    """Seed framing: no deadman (holding W in robot.py drives on), noMovment stops, and a lost
    connection still stops the robot."""
    s = socket.create_connection(("127.0.0.1", robot_sim.port))
    watcher = Line(robot_sim.port)
    try:
        s.send(b"setMode manual")
        time.sleep(0.6)
        s.send(b"forward")
        time.sleep(2.0)  # four times the 500 ms deadman
        st = watcher.ask("getStatus")
        assert "state=driving" in st and float(st.split("left=")[1].split()[0]) > 0, st
        s.send(b"noMovment")
        time.sleep(0.3)
        assert "state=idle" in watcher.ask("getStatus")
        s.send(b"forward")
        time.sleep(0.3)
        s.close()  # the laptop goes away: the disconnect stop
        time.sleep(0.3)
        st = watcher.ask("getStatus")
        assert "state=stopped" in st and "reason=disconnect" in st, st
    finally:
        watcher.close()


def test_a_line_client_still_has_the_deadman(robot_sim):
    c = Line(robot_sim.port)
    try:
        assert c.ask("setMode manual") == "ok"
        assert c.ask("forward") == "ok"
        time.sleep(1.2)
        st = c.ask("getStatus")
        assert "state=stopped" in st and "reason=deadman" in st, st
    finally:
        c.close()
