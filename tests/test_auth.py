"""The authenticated link against the real robot-sim with --key-file: no key, wrong key, a
digest replayed from another connection, the right key, and every client that connects."""

from __future__ import annotations

import hashlib
import hmac
import os
import socket
import subprocess
import sys
import time

import pytest
from conftest import ROOT, RobotSim
from test_robot_sim import Line

from pathbot.link import AuthFailed, RobotClient
from pathbot.link.keys import KeyFileError, read_key_file, resolve_key

KEY = "correct horse battery"


@pytest.fixture
def key_file(tmp_path):
    p = tmp_path / "robot.key"
    p.write_text(KEY + "\n")
    return p


@pytest.fixture
def keyed_sim(key_file):
    sim = RobotSim(time_scale=10.0, extra=("--key-file", str(key_file)))
    yield sim
    sim.stop()


def digest(key: str, nonce: str) -> str:
    return hmac.new(key.encode(), nonce.encode(), hashlib.sha256).hexdigest()


def nonce(conn: Line) -> str:
    word, _, value = conn.ask("hello").partition(" ")
    assert word == "nonce" and len(value) >= 32 and value == value.lower()
    int(value, 16)
    return value


def test_without_a_key_only_greetings_are_served(keyed_sim):
    c = Line(keyed_sim.port)
    assert c.ask("ping") == "pong"
    assert "hello" in c.ask("help")
    for cmd in ("getStatus", "forward", "setMode auto", "simTruePose", "path clear"):
        assert c.ask(cmd) == "error unauthorized"
    assert c.ask("close") == "ok"


def test_the_right_key_unlocks_everything(keyed_sim):
    c = Line(keyed_sim.port)
    n = nonce(c)
    assert c.ask(f"auth {digest(KEY, n)}") == "ok"
    assert "auth=on" in c.ask("getStatus")
    assert c.ask("setMode manual") == "ok"


def test_a_wrong_key_waits_and_three_failures_close(keyed_sim):
    c = Line(keyed_sim.port)
    t0 = time.monotonic()
    assert c.ask(f"auth {digest('wrong', nonce(c))}") == "error auth failed"
    assert time.monotonic() - t0 >= 0.9
    # a request sent during the delay waits behind the failure, in order
    c.send(b"auth 00\nping\n")
    assert c.reply() == "error auth failed"
    assert c.reply() == "pong"
    assert c.ask(f"auth {digest(KEY, 'not the nonce')}") == "error auth failed"
    assert c.sock.recv(100) == b""  # closed after the third failure


def test_a_digest_from_another_connection_is_refused(keyed_sim):
    a, b = Line(keyed_sim.port), Line(keyed_sim.port)
    na, nb = nonce(a), nonce(b)
    assert na != nb
    assert a.ask(f"auth {digest(KEY, na)}") == "ok"
    # b replays a's (valid, observed) digest: its own nonce differs
    assert b.ask(f"auth {digest(KEY, na)}") == "error auth failed"
    assert b.ask("getStatus") == "error unauthorized"
    # and a nonce is good for one attempt: replaying on the same connection fails too
    a2 = Line(keyed_sim.port)
    n2 = nonce(a2)
    assert a2.ask(f"auth {digest('x', n2)}") == "error auth failed"
    assert a2.ask(f"auth {digest(KEY, n2)}") == "error auth failed"


def test_an_open_robot_says_so(robot_sim):
    c = Line(robot_sim.port)
    assert c.ask("hello") == "open"
    assert "auth=off" in c.ask("getStatus")
    with RobotClient(robot_sim.host, robot_sim.port, key=b"any") as rc:  # a key does no harm
        assert rc.ping() > 0


def test_seed_framing_is_off_while_a_key_is_set(key_file):
    for extra, expected in (((), b""), (("--seed-framing",), b"pong")):
        sim = RobotSim(extra=("--key-file", str(key_file), *extra))
        try:
            s = socket.create_connection(("127.0.0.1", sim.port))
            s.settimeout(0.6)
            s.send(b"ping")
            try:
                got = s.recv(100)
            except TimeoutError:
                got = b""
            assert got == expected
            s.close()
        finally:
            sim.stop()


def test_the_client_library_authenticates(keyed_sim, key_file):
    with RobotClient(keyed_sim.host, keyed_sim.port, key=read_key_file(str(key_file))) as c:
        assert c.status()["auth"] == "on"
    with pytest.raises(AuthFailed, match="refused the key"):
        RobotClient(keyed_sim.host, keyed_sim.port, key=b"wrong").connect()
    with RobotClient(keyed_sim.host, keyed_sim.port) as c, pytest.raises(AuthFailed, match="needs a key"):
        c.status()


def test_key_files(tmp_path, monkeypatch):
    p = tmp_path / "k"
    p.write_bytes(b"s3cret \xc5\xbc\r\n")
    assert read_key_file(str(p)) == "s3cret ż".encode()
    monkeypatch.setenv("PATHBOT_KEY_FILE", str(p))
    assert resolve_key(None) == "s3cret ż".encode()
    for bad in (b"", b"\n", b"a\nb\n", b"x" * 5000):
        p.write_bytes(bad)
        with pytest.raises(KeyFileError, match=str(p)):
            read_key_file(str(p))
    with pytest.raises(KeyFileError, match="file not found"):
        read_key_file(str(tmp_path / "missing"))


def run(args, **kw):
    return subprocess.run([sys.executable, *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=60, **kw)


def test_console_drive_and_send_take_the_key(keyed_sim, key_file):
    p = run(["tools/console.py", keyed_sim.address, "--key-file", str(key_file), "-c", "getStatus"])
    assert p.returncode == 0 and "auth=on" in p.stdout, p.stderr
    env = dict(os.environ, PATHBOT_KEY_FILE=str(key_file))
    p = run(["tools/console.py", keyed_sim.address, "-c", "getStatus"], env=env)
    assert "auth=on" in p.stdout, p.stderr
    p = run(["tools/console.py", keyed_sim.address, "-c", "getStatus"],
            env={k: v for k, v in os.environ.items() if k != "PATHBOT_KEY_FILE"})
    assert "error unauthorized" in p.stdout
    p = run(["-m", "pathbot.cli", "send", "maps/m02.json", "--robot", keyed_sim.address,
             "--key-file", str(key_file)])
    assert p.returncode == 0 and "sent" in p.stdout, p.stderr
    p = run(["-m", "pathbot.cli", "send", "maps/m02.json", "--robot", keyed_sim.address,
             "--key-file", str(key_file) + ".missing"])
    assert p.returncode == 2 and len(p.stderr.splitlines()) == 1 and "Traceback" not in p.stderr


def test_robot_sim_refuses_a_bad_key_file(tmp_path):
    p = tmp_path / "empty.key"
    p.write_text("\n")
    exe = os.environ.get("ROBOT_SIM", str(ROOT / "build" / "host" / "robot-sim"))
    r = subprocess.run([exe, "--port", "0", "--key-file", str(p)], capture_output=True, text=True,
                       timeout=10)
    assert r.returncode == 2 and "empty" in r.stderr
