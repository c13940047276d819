"""With a key set, strangers can neither lock the owner out nor guess fast (issue 20):
robot-sim over loopback, strangers as raw sockets, the owner as pathbot's client."""

from __future__ import annotations

import socket
import threading
import time

import pytest
from conftest import RobotSim

from pathbot.link import RobotClient

KEY = "correct horse battery staple 4711"


@pytest.fixture
def keyed(tmp_path):
    path = tmp_path / "k"
    path.write_text(KEY + "\n")
    path.chmod(0o600)
    sim = RobotSim(extra=("--key-file", str(path)))
    yield sim
    sim.stop()


class Stranger(threading.Thread):
    """Connects and pings every ``every`` seconds, reconnecting whenever it is dropped."""

    def __init__(self, port: int, every: float = 1.0) -> None:
        super().__init__(daemon=True)
        self.port, self.every, self.stop = port, every, threading.Event()
        self.replies: list[str] = []

    def run(self) -> None:
        while not self.stop.is_set():
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=2) as s:
                    f = s.makefile("rwb", buffering=0)
                    while not self.stop.is_set():
                        f.write(b"ping\n")
                        line = f.readline().decode().strip()
                        if not line:
                            break
                        self.replies.append(line)
                        if line.startswith("error"):
                            break
                        self.stop.wait(self.every)
            except OSError:
                self.stop.wait(0.1)


def test_pinging_strangers_cannot_lock_the_owner_out(keyed):
    strangers = [Stranger(keyed.port) for _ in range(6)]
    for s in strangers:
        s.start()
    try:
        time.sleep(2)  # every slot they can get, they hold
        t0 = time.monotonic()
        with RobotClient(keyed.host, keyed.port, key=KEY.encode(), timeout=3) as owner:
            joined = time.monotonic() - t0
            assert owner.status()["auth"] == "on"
            time.sleep(11)  # idle longer than the idle eviction, while strangers keep at it
            assert owner.ping() > 0  # never evicted for a stranger
        assert joined < 10
        got = [r for s in strangers for r in s.replies]
        assert any(r in ("error evicted: not authenticated", "error auth timeout", "error busy")
                   for r in got)
    finally:
        for s in strangers:
            s.stop.set()


def test_an_unauthenticated_connection_is_closed_after_five_seconds(keyed):
    with socket.create_connection(("127.0.0.1", keyed.port), timeout=10) as s:
        f = s.makefile("rwb", buffering=0)
        f.write(b"ping\n")
        assert f.readline() == b"pong\n"
        t0 = time.monotonic()
        assert f.readline() == b"error auth timeout\n"
        assert 4.0 < time.monotonic() - t0 < 7.0
        assert f.readline() == b""


def test_parallel_guessing_is_slow_and_the_owner_still_gets_in(keyed):
    failures: list[float] = []
    stop = threading.Event()
    t0 = time.monotonic()

    def guess():
        while not stop.is_set():
            try:
                with socket.create_connection(("127.0.0.1", keyed.port), timeout=20) as s:
                    f = s.makefile("rwb", buffering=0)
                    f.write(b"hello\n")
                    f.readline()
                    while not stop.is_set():
                        f.write(b"auth " + b"0" * 32 + b" " + b"0" * 64 + b"\n")
                        line = f.readline()
                        if line == b"error auth failed\n":
                            failures.append(time.monotonic() - t0)
                        else:
                            break
            except OSError:
                time.sleep(0.05)
    threads = [threading.Thread(target=guess, daemon=True) for _ in range(8)]
    for t in threads:
        t.start()
    time.sleep(4)
    t1 = time.monotonic()
    with RobotClient(keyed.host, keyed.port, key=KEY.encode(), timeout=3) as owner:
        assert owner.status()["auth"] == "on"
    owner_s = time.monotonic() - t1
    time.sleep(4)
    stop.set()
    in_8s = [t for t in failures if t <= 8.0]
    assert len(in_8s) <= 6, failures  # 1 s, 1 s, 2 s, 4 s apart: not 8 connections' worth
    assert owner_s < 2.0  # a right key is answered at once, guessing or not
    keyed.stop()
    log = keyed.proc.stderr.read()
    assert "authentication failed from 127.0.0.1" in log
