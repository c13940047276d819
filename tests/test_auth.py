"""The authenticated link against the real robot-sim with --key-file: no key, wrong key, a
tag replayed from another connection, the right key, the sealed session, and every client that
connects. The handshake here is written from docs/SECURITY.md, independent of pathbot.link."""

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


def mac(key: str | bytes, message: str) -> bytes:
    key = key.encode() if isinstance(key, str) else key
    return hmac.new(key, message.encode(), hashlib.sha256).digest()


def role(key: str, name: str, rn: str, cn: str) -> bytes:
    return mac(key, f"pathbot-auth1 {name} {rn} {cn}")


CN = "0123456789abcdef" * 2


def auth_line(key: str, rn: str, cn: str = CN) -> str:
    return f"auth {cn} {role(key, 'client', rn, cn).hex()}"


def nonce(conn: Line) -> str:
    word, _, value = conn.ask("hello").partition(" ")
    assert word == "nonce" and len(value) >= 32 and value == value.lower()
    int(value, 16)
    return value


class Sealed:
    """A sealed session over a raw Line, from the documented format."""

    def __init__(self, conn: Line, key: str = KEY) -> None:
        self.conn = conn
        rn = nonce(conn)
        assert conn.ask(auth_line(key, rn)) == "ok " + role(key, "robot", rn, CN).hex()
        self.sk = role(key, "session", rn, CN)
        self.out = self.inn = 0

    def tag(self, d: str, seq: int, body: str) -> str:
        return mac(self.sk, f"{d} {seq} {body}")[:16].hex()

    def line(self, body: str) -> str:
        text = f"{self.out} {self.tag('c', self.out, body)} {body}"
        self.out += 1
        return text

    def ask(self, body: str) -> str:
        raw = self.conn.ask(self.line(body))
        seq, tag, reply = raw.split(" ", 2)
        assert int(seq) == self.inn and tag == self.tag("r", self.inn, reply), raw
        self.inn += 1
        return reply


def test_without_a_key_only_greetings_are_served(keyed_sim):
    c = Line(keyed_sim.port)
    assert c.ask("ping") == "pong"
    assert "hello" in c.ask("help")
    for cmd in ("getStatus", "forward", "setMode auto", "simTruePose", "path clear"):
        assert c.ask(cmd) == "error unauthorized"
    assert c.ask("close") == "ok"


def test_the_right_key_unlocks_everything_sealed(keyed_sim):
    c = Sealed(Line(keyed_sim.port))
    assert "auth=on" in c.ask("getStatus")
    assert c.ask("setMode manual") == "ok"
    assert c.ask("hello") == "error already authenticated"
    assert c.ask("x" * 256).startswith("error unknown command")
    assert c.ask("x" * 257) == "error line too long"


def test_a_wrong_key_waits_and_three_failures_close(keyed_sim):
    c = Line(keyed_sim.port)
    t0 = time.monotonic()
    assert c.ask(auth_line("wrong", nonce(c))) == "error auth failed"
    assert time.monotonic() - t0 >= 0.9
    # a request sent during the delay waits behind the failure, in order
    c.send(f"auth {CN} 00\nping\n".encode())
    assert c.reply() == "error auth failed"
    assert c.reply() == "pong"
    assert c.ask(auth_line(KEY, "not the nonce")) == "error auth failed"
    assert c.sock.recv(100) == b""  # closed after the third failure


def test_the_one_way_auth_of_protocol_3_is_refused(keyed_sim):
    c = Line(keyed_sim.port)
    n = nonce(c)
    old = hmac.new(KEY.encode(), n.encode(), hashlib.sha256).hexdigest()
    assert c.ask(f"auth {old}") == "error auth needs mutual authentication: update the client"
    assert c.ask("getStatus") == "error unauthorized"


def test_a_tag_from_another_connection_is_refused(keyed_sim):
    a, b = Line(keyed_sim.port), Line(keyed_sim.port)
    na, nb = nonce(a), nonce(b)
    assert na != nb
    assert a.ask(auth_line(KEY, na)).startswith("ok ")
    # b replays a's (valid, observed) tag: its own nonce differs
    assert b.ask(auth_line(KEY, na)) == "error auth failed"
    assert b.ask("getStatus") == "error unauthorized"
    # and a nonce is good for one attempt: replaying on the same connection fails too
    a2 = Line(keyed_sim.port)
    n2 = nonce(a2)
    assert a2.ask(auth_line("x", n2)) == "error auth failed"
    assert a2.ask(auth_line(KEY, n2)) == "error auth failed"


def test_an_unsealed_or_replayed_line_ends_the_session_and_stops(keyed_sim):
    owner = Sealed(Line(keyed_sim.port))
    for cmd in ("setDeadman 10000", "setMode auto", "setPose 0 0 0", "path add 5 0", "path start"):
        assert owner.ask(cmd) == "ok", cmd
    watcher = Sealed(Line(keyed_sim.port))
    assert "state=driving" in watcher.ask("getStatus")
    replayed = owner.line("getPose")
    owner.conn.send((replayed + "\n").encode())
    owner.conn.reply()
    owner.conn.send((replayed + "\n").encode())  # the same line again
    assert owner.conn.reply() == "error session broken: a line failed its seal"
    assert owner.conn.sock.recv(100) == b""
    status = watcher.ask("getStatus")
    assert "state=stopped" in status and "reason=stop" in status  # stopped for the broken seal
    injected = Line(keyed_sim.port)
    Sealed(injected)
    assert injected.ask("forward") == "error session broken: a line failed its seal"


def test_an_open_robot_says_so(robot_sim):
    c = Line(robot_sim.port)
    assert c.ask("hello") == "open"
    assert "auth=off" in c.ask("getStatus")
    with RobotClient(robot_sim.host, robot_sim.port) as rc:
        assert rc.ping() > 0
    # a client with a key refuses an open robot: it may be someone posing as yours
    with pytest.raises(AuthFailed, match="has no key .* but a key was given"):
        RobotClient(robot_sim.host, robot_sim.port, key=b"any").connect()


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


def test_the_documented_example_holds():
    """docs/PROTOCOL.md's example, recomputed from the documented formulas."""
    text = (ROOT / "docs" / "PROTOCOL.md").read_text()
    block = text[text.index("->> hello"):text.index("```", text.index("->> hello"))].splitlines()
    rn = block[1].split()[-1]
    _, cn, tag = block[2].split()[1:]
    key = "correct horse battery"
    assert tag == role(key, "client", rn, cn).hex()
    assert block[3].split()[-1] == role(key, "robot", rn, cn).hex()
    sk = role(key, "session", rn, cn)
    for i, line in enumerate(block[4:8]):
        seq, t, body = line.split(" ", 1)[1].split(" ", 2)
        d = "c" if line.startswith("->>") else "r"
        assert t == mac(sk, f"{d} {seq} {body}")[:16].hex() and int(seq) == i // 2


def test_keygen_writes_a_private_random_key(tmp_path):
    import os
    import stat
    a, b = tmp_path / "a.key", tmp_path / "b.key"
    for path in (a, b):
        p = subprocess.run([sys.executable, "-m", "pathbot.cli", "keygen", str(path)],
                           capture_output=True, text=True, timeout=60)
        assert p.returncode == 0 and "128-bit" in p.stdout, p.stderr
        assert stat.S_IMODE(os.stat(path).st_mode) == 0o600
        key = path.read_text()
        assert len(key) == 33 and key.endswith("\n") and int(key, 16) >= 0
    assert a.read_text() != b.read_text()
    p = subprocess.run([sys.executable, "-m", "pathbot.cli", "keygen", str(a)], capture_output=True,
                       text=True, timeout=60)
    assert p.returncode == 2 and "exists already" in p.stderr  # never over a file


def test_weak_key_files_are_warned_about(tmp_path, capsys):
    import os

    from pathbot.link.keys import read_key_file
    key = tmp_path / "k"
    key.write_text("short\n")
    os.chmod(key, 0o644)
    assert read_key_file(str(key)) == b"short"
    err = capsys.readouterr().err
    assert "can be read by other users: chmod 600" in err and "a key of 5 bytes can be guessed" in err
    key.write_text("0123456789abcdef0123\n")
    os.chmod(key, 0o600)
    read_key_file(str(key))
    assert capsys.readouterr().err == ""
    exe = os.environ.get("ROBOT_SIM", str(ROOT / "build" / "host" / "robot-sim"))
    os.chmod(key, 0o640)
    sim = subprocess.Popen([exe, "--port", "0", "--quiet", "--key-file", str(key)],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert sim.stdout.readline().startswith("LISTENING")
    finally:
        sim.terminate()
        _, err = sim.communicate(timeout=10)
    assert "can be read by other users" in err and "can be guessed" not in err


@pytest.mark.parametrize("nonce", ["ąę€", "zz", "0123", "ab" * 100])
def test_a_fake_robots_malformed_nonce_is_one_line_in_every_client(key_file, nonce):
    """A non-hex nonce used to crash tools/console.py with a traceback (UnicodeEncodeError)."""
    from fakeserver import line_server

    from pathbot.link import LinkError

    def robot(conn, line):
        conn.sendall(f"nonce {nonce}\n".encode() if line == "hello" else b"error no\n")
    fake = line_server(robot)
    try:
        with pytest.raises(LinkError, match="hello: expected a nonce of hex digits"):
            RobotClient(fake.host, fake.port, timeout=2.0, key=read_key_file(str(key_file))).connect()
        for cmd in (["tools/console.py", fake.address, "--key-file", str(key_file), "-c", "ping"],
                    ["-m", "pathbot.cli", "send", "maps/m02.json", "--robot", fake.address,
                     "--key-file", str(key_file)]):
            p = run(cmd)
            assert p.returncode != 0 and "Traceback" not in p.stderr, p.stderr
            said = [line for line in p.stderr.splitlines() if not line.startswith("warning:")]
            assert len(said) == 1 and "expected a nonce of hex digits" in said[0], p.stderr
    finally:
        fake.close()
