"""A man in the middle between the owner's client (pathbot.link.RobotClient) and robot-sim with
a key: a fake robot that relays the real robot's challenge, then injects, changes, replays or
reorders lines. The owner's client must notice, the robot must stop, and nobody may drive it."""

from __future__ import annotations

import socket
import threading
from collections.abc import Callable

import pytest
from conftest import RobotSim
from test_auth import KEY, Sealed
from test_robot_sim import Line

from pathbot.link import AuthFailed, LinkLost, RobotClient

Hook = Callable[[bytes, int], list[bytes]]


class Relay:
    """A fake robot on 127.0.0.1 that forwards every line to the real one, through hooks that
    see each line (and its number in that direction) and return what to pass on instead."""

    def __init__(self, target_port: int, to_robot: Hook | None = None,
                 to_client: Hook | None = None) -> None:
        self.target_port = target_port
        self.to_robot = to_robot or (lambda line, i: [line])
        self.to_client = to_client or (lambda line, i: [line])
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.port = self.listener.getsockname()[1]
        self.upstream: socket.socket | None = None
        threading.Thread(target=self._serve, daemon=True).start()

    def _serve(self) -> None:
        client, _ = self.listener.accept()
        self.upstream = socket.create_connection(("127.0.0.1", self.target_port))
        threading.Thread(target=self._pump, args=(client, self.upstream, self.to_robot),
                         daemon=True).start()
        self._pump(self.upstream, client, self.to_client)

    @staticmethod
    def _pump(src: socket.socket, dst: socket.socket, hook: Hook) -> None:
        buf, count = b"", 0
        try:
            while chunk := src.recv(4096):
                buf += chunk
                while b"\n" in buf:
                    line, buf = buf.split(b"\n", 1)
                    for out in hook(line, count):
                        dst.sendall(out + b"\n")
                    count += 1
        except OSError:
            pass
        for s in (src, dst):
            try:
                s.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass


@pytest.fixture
def keyed(tmp_path):
    p = tmp_path / "robot.key"
    p.write_text(KEY + "\n")
    sim = RobotSim(time_scale=10.0, extra=("--key-file", str(p)))
    yield sim
    sim.stop()


def owner(port: int) -> RobotClient:
    return RobotClient("127.0.0.1", port, timeout=5.0, key=KEY.encode()).connect()


def watch(sim) -> Sealed:
    return Sealed(Line(sim.port))


# The owner's client sends "\n" first, then hello (line 1), auth (line 2), then sealed lines.
FIRST_SEALED = 3


def test_an_honest_relay_only_forwards(keyed):
    relay = Relay(keyed.port)
    with owner(relay.port) as c:
        assert c.status()["auth"] == "on"
        c.set_mode("manual")


def test_a_relay_cannot_inject_a_command(keyed):
    def inject(line: bytes, i: int) -> list[bytes]:
        if i == FIRST_SEALED + 1:  # after the owner's first sealed request, a command of its own
            return [b"setDeadman 9000", line]
        return [line]

    relay = Relay(keyed.port, to_robot=inject)
    c = owner(relay.port)
    c.request("getStatus")
    with pytest.raises(LinkLost, match="failed its seal|ended the session"):
        c.request("getPose")
    assert "deadman=500" in watch(keyed).ask("getStatus")


def test_a_relay_cannot_change_a_command(keyed):
    def change(line: bytes, i: int) -> list[bytes]:
        return [line.replace(b"setDeadman 400", b"setDeadman 900")] if i >= FIRST_SEALED else [line]

    c = owner(Relay(keyed.port, to_robot=change).port)
    with pytest.raises(LinkLost, match="ended the session"):
        c.set_deadman(400)
    assert "deadman=500" in watch(keyed).ask("getStatus")


def test_a_relay_cannot_change_a_reply(keyed):
    def change(line: bytes, i: int) -> list[bytes]:
        return [line.replace(b"mode=manual", b"mode=auto")]

    c = owner(Relay(keyed.port, to_client=change).port)
    with pytest.raises(LinkLost, match="failed its seal"):
        c.status()


def test_a_relay_cannot_replay_or_reorder_replies(keyed):
    seen: list[bytes] = []

    def replay(line: bytes, i: int) -> list[bytes]:
        seen.append(line)
        return [seen[-2]] if len(seen) == 5 else [line]  # the previous reply instead of this one

    c = owner(Relay(keyed.port, to_client=replay).port)
    c.ping()
    c.ping()  # reply 4: passes
    with pytest.raises(LinkLost, match="failed its seal"):
        c.ping()


def test_a_relay_cannot_replay_the_owners_commands_later(keyed):
    recorded: list[bytes] = []
    relay = Relay(keyed.port, to_robot=lambda line, i: recorded.append(line) or [line])
    with owner(relay.port) as c:
        c.set_mode("manual")
    # a new connection of its own, the recorded handshake and command replayed on it
    conn = Line(keyed.port)
    conn.ask("hello")
    assert conn.ask(recorded[2].decode()) == "error auth failed"
    assert conn.ask(recorded[3].decode()) == "error unauthorized"


def test_a_fake_robot_without_the_key_is_refused():
    """A fake robot that answers the handshake itself: it cannot produce the robot's proof."""
    listener = socket.create_server(("127.0.0.1", 0))

    def fake() -> None:
        s, _ = listener.accept()
        f = s.makefile("rwb", buffering=0)
        for reply in (None, b"nonce " + b"ab" * 16, b"ok " + b"00" * 32):
            line = f.readline()
            if reply is not None and line:
                f.write(reply + b"\n")
        s.close()

    threading.Thread(target=fake, daemon=True).start()
    with pytest.raises(AuthFailed, match="could not prove that it knows the key"):
        owner(listener.getsockname()[1])


def test_a_fake_open_robot_is_refused():
    listener = socket.create_server(("127.0.0.1", 0))

    def fake() -> None:
        s, _ = listener.accept()
        f = s.makefile("rwb", buffering=0)
        f.readline()
        f.readline()
        f.write(b"open\n")
        s.close()

    threading.Thread(target=fake, daemon=True).start()
    with pytest.raises(AuthFailed, match="has no key"):
        owner(listener.getsockname()[1])
