"""A blocking TCP client for the robot: one request, one reply line, clear exceptions."""

from __future__ import annotations

import hmac
import re
import secrets
import socket
import time
from collections.abc import Callable

from . import protocol as P
from .keys import handshake
from .sealed import SealedChannel

NONCE = re.compile(r"[0-9a-f]{16,128}")  # the robot's nonce, as robot_core's auth writes it


class LinkError(Exception):
    """Any failure of the link."""


class LinkRefused(LinkError):
    """Nothing listens at that address, or it cannot be reached."""


class LinkTimeout(LinkError):
    """The robot did not answer in time."""


class LinkLost(LinkError):
    """The connection closed or broke."""


class AuthFailed(LinkError):
    """The robot refused the key, or wants one that was not given."""


class RobotError(LinkError):
    """The robot replied ``error <reason>``."""

    def __init__(self, command: str, reason: str) -> None:
        super().__init__(f"{command!r}: {reason}")
        self.command, self.reason = command, reason


class Unauthorized(RobotError, AuthFailed):
    """``error unauthorized``: the robot wants a key and none was given."""

    def __init__(self, command: str) -> None:
        super().__init__(command, "unauthorized")
        self.args = (f"{command!r}: the robot needs a key (--key-file or $PATHBOT_KEY_FILE)",)

    def __str__(self) -> str:
        return self.args[0]


MAX_REPLY = 64 * 1024
MAX_LINE = 256  # the robot's request line limit in bytes (RobotConfig::max_line)


class RobotClient:
    """Talks to robot-sim or the robot; not thread-safe (the worker owns one).

    ``timeout`` bounds each reply; ``deadline`` (time.monotonic()) bounds everything, the
    connection included. With ``key``, connect() authenticates (docs/SECURITY.md)."""

    def __init__(self, host: str = "127.0.0.1", port: int = 3333, timeout: float = 3.0,
                 key: bytes | None = None, deadline: float | None = None) -> None:
        self.host, self.port, self.timeout = host, port, timeout
        self.key, self.deadline = key, deadline
        self.sock: socket.socket | None = None
        self.buf = b""
        self.channel: SealedChannel | None = None  # the sealed session, once authenticated
        # Called as tap(line, reply, error, seconds) after every request (a session Recorder).
        self.tap: Callable[[str, str | None, str | None, float], None] | None = None

    @property
    def where(self) -> str:
        return P.format_address(self.host, self.port)

    def _budget(self, what: str) -> float:
        """Seconds the next wait may take: the reply timeout, cut to the deadline."""
        if self.deadline is None:
            return self.timeout
        left = self.deadline - time.monotonic()
        if left <= 0:
            self.close()
            raise LinkTimeout(f"{what}: out of time")
        return min(self.timeout, left)

    # -- connection ---------------------------------------------------------------------
    def connect(self) -> RobotClient:
        try:
            self.sock = socket.create_connection((self.host, self.port),
                                                 timeout=self._budget(f"connecting to {self.where}"))
        except TimeoutError:
            raise LinkTimeout(f"connecting to {self.where} timed out") from None
        except ConnectionRefusedError:
            raise LinkRefused(f"{self.where} refused the connection") from None
        except OSError as e:
            raise LinkRefused(f"cannot reach {self.where}: {e.strerror or e}") from None
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.buf, self.channel = b"", None
        try:  # a newline first: the robot frames this connection by lines from its first byte
            self.sock.sendall(b"\n")
        except OSError as e:
            self.close()
            raise LinkLost(f"connection lost: {e.strerror or e}") from None
        if self.key is not None:
            self.authenticate(self.key)
        return self

    def authenticate(self, key: bytes) -> None:
        """Mutual authentication: both sides prove the key, then every line is sealed."""
        reply = self.request("hello")
        if reply == "open":
            self.close()  # a robot without a key, or someone posing as one to get past it
            raise AuthFailed(f"{self.where} has no key (its link is open) but a key was given: "
                             "refusing (drop --key-file / PATHBOT_KEY_FILE for an open robot)")
        word, _, robot_nonce = reply.partition(" ")
        if word != "nonce" or not NONCE.fullmatch(robot_nonce):
            self.close()
            raise LinkError(f"hello: expected a nonce of hex digits, got {P.safe_text(reply)[:80]!r}")
        client_nonce = secrets.token_hex(16)
        tag = handshake(key, "client", robot_nonce, client_nonce).hex()
        try:
            reply = self.request(f"auth {client_nonce} {tag}")
        except RobotError as e:
            self.close()
            raise AuthFailed(f"{self.where} refused the key ({e.reason})") from None
        expected = "ok " + handshake(key, "robot", robot_nonce, client_nonce).hex()
        if not hmac.compare_digest(reply.encode(), expected.encode()):
            self.close()
            raise AuthFailed(f"{self.where} could not prove that it knows the key: not your robot, "
                             "or its key differs (or its firmware predates protocol 4)")
        self.channel = SealedChannel(handshake(key, "session", robot_nonce, client_nonce))

    @property
    def connected(self) -> bool:
        return self.sock is not None

    def close(self) -> None:
        if self.sock is not None:
            try:
                self.sock.close()
            finally:
                self.sock, self.channel = None, None

    def __enter__(self) -> RobotClient:
        return self if self.connected else self.connect()

    def __exit__(self, *exc) -> None:
        self.close()

    # -- requests -----------------------------------------------------------------------
    def request(self, line: str) -> str:
        """Send one line, return its reply; ``error`` replies raise RobotError."""
        if self.tap is None:
            return self._request(line)
        t0 = time.monotonic()
        try:
            reply = self._request(line)
        except RobotError as e:
            self.tap(line, f"error {e.reason}", None, time.monotonic() - t0)
            raise
        except LinkError as e:
            self.tap(line, None, str(e), time.monotonic() - t0)
            raise
        self.tap(line, reply, None, time.monotonic() - t0)
        return reply

    def _request(self, line: str) -> str:
        if self.sock is None:
            raise LinkLost("not connected")
        if "\n" in line or "\r" in line:
            raise ValueError("a request is one line")
        data = line.encode("utf-8")
        if self.channel is not None:
            if len(data) > MAX_LINE:
                raise ValueError(f"a request is at most {MAX_LINE} bytes")
            data = self.channel.seal(data)
        try:
            self.sock.settimeout(self._budget(line))
            self.sock.sendall(data + b"\n")
            reply = self._read_line(line)
        except TimeoutError:
            self.close()
            raise LinkTimeout(f"no reply to {line!r} in time") from None
        except OSError as e:
            self.close()
            raise LinkLost(f"connection lost: {e.strerror or e}") from None
        if reply == "error unauthorized":
            raise Unauthorized(line)
        if reply.startswith("error"):
            raise RobotError(line, reply[6:].strip() or reply)
        return reply

    def _read_line(self, what: str = "a reply") -> str:
        deadline = time.monotonic() + self._budget(what)
        while b"\n" not in self.buf:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError
            self.sock.settimeout(remaining)
            chunk = self.sock.recv(4096)
            if not chunk:
                self.close()
                raise LinkLost("the robot closed the connection")
            self.buf += chunk
            if len(self.buf) > MAX_REPLY:
                self.close()
                raise LinkLost("reply line too long: not a pathbot robot?")
        line, self.buf = self.buf.split(b"\n", 1)
        line = line.rstrip(b"\r")
        if self.channel is not None:
            body = self.channel.open(line)
            if body is None:
                self.close()
                if line.startswith(b"error session broken"):
                    why = P.safe_text(line[6:].decode("utf-8", "replace"))
                    raise LinkLost(f"the robot ended the session ({why}): a line was changed on "
                                   "the way; the robot stopped")
                raise LinkLost("a reply failed its seal: something between this computer and the "
                               "robot changed, injected or replayed it; disconnected")
            line = body
        return line.decode("utf-8", "backslashreplace")

    def _ok(self, line: str) -> None:
        reply = self.request(line)
        if reply != "ok":
            raise LinkError(f"{line!r}: expected ok, got {reply!r}")

    # -- helpers for every command -------------------------------------------------------
    def ping(self) -> float:
        """Round-trip time in seconds."""
        t0 = time.perf_counter()
        reply = self.request("ping")
        if reply != "pong":
            raise LinkError(f"ping: expected pong, got {reply!r}")
        return time.perf_counter() - t0

    def wheel_speeds(self) -> tuple[float, float]:
        """Measured wheel speeds in rad/s, left and right."""
        return P.parse_floats(self.request("getWheelSpeed"), 2)

    def motor_speeds(self) -> tuple[float, float]:
        """Motor-shaft speeds in rad/s, left and right (the thesis's getRadialEngineSpeed,
        which answers in its order: the GPIO 22/21 motor, the right wheel, first)."""
        right, left = P.parse_floats(self.request("getRadialEngineSpeed"), 2)
        return left, right

    def set_mode(self, mode: str) -> None:
        self._ok(f"setMode {mode}")

    def set_wheel_speed(self, rad_s: float) -> None:
        self._ok(f"setWheelRadialSpeed {P.number(rad_s)}")

    def drive(self, command: str) -> None:
        """One of forward, backwards, turnLeft, turnRight, noMovment."""
        if command not in P.MANUAL_COMMANDS:
            raise ValueError(f"unknown drive command {command!r}")
        self._ok(command)

    def drive_manual(self, command: str, turn_speed: float | None = None) -> None:
        """Switch to manual mode if needed, then drive (what the W/A/S/D keys send). With
        ``turn_speed`` (rad/s) a turn spins the wheels at that speed (``setSpeed``) instead."""
        if self.status().get("mode") != "manual":
            self.set_mode("manual")
        if turn_speed is not None and command in ("turnLeft", "turnRight"):
            t = turn_speed if command == "turnRight" else -turn_speed
            self.set_speed(t, -t)  # turnLeft: left -t, right +t, as the protocol's turnLeft
        else:
            self.drive(command)

    def set_speed(self, left: float, right: float) -> None:
        self._ok(f"setSpeed {P.number(left)} {P.number(right)}")

    def stop(self) -> None:
        self._ok("stop")

    def set_pose(self, x: float, y: float, theta: float) -> None:
        self._ok(f"setPose {P.number(x)} {P.number(y)} {P.number(theta)}")

    def pose(self) -> tuple[float, float, float]:
        return P.parse_floats(self.request("getPose"), 3)

    def true_pose(self) -> tuple[float, float, float]:
        """robot-sim only: the simulated true pose."""
        return P.parse_floats(self.request("simTruePose"), 3)

    def status(self) -> dict[str, str]:
        return P.parse_status(self.request("getStatus"))

    def battery(self) -> tuple[float, float]:
        """The pack's smoothed voltage and its charge estimate in percent."""
        return P.parse_floats(self.request("getBattery"), 2)

    def leds(self) -> tuple[list[tuple[int, int, int]], str]:
        """The three status LEDs' colours as (r, g, b), and the pattern's name."""
        return P.parse_leds(self.request("getLeds"))

    def version(self) -> tuple[str, str]:
        """(firmware version, protocol version)."""
        words = self.request("getVersion").split()
        if len(words) != 3 or words[0] != "pathbot":
            raise LinkError(f"getVersion: unexpected reply {P.safe_text(' '.join(words))[:60]!r}")
        return words[1], words[2]

    def set_deadman(self, ms: int) -> None:
        self._ok(f"setDeadman {int(ms)}")

    def path_clear(self) -> None:
        self._ok("path clear")

    def path_add(self, x: float, y: float) -> None:
        self._ok(f"path add {P.number(x)} {P.number(y)}")

    def path_start(self) -> None:
        self._ok("path start")

    def load_world(self, walls: list[list[bool]], cell_size: float, radius: float) -> bool:
        """Give robot-sim the map to drive in (its simMap commands); False if the robot is not
        robot-sim (a real robot answers that it does not know them)."""
        lines = P.world_commands(walls, cell_size, radius)
        try:
            self._ok(lines[0])
        except RobotError as e:
            if e.reason.startswith("unknown command"):
                return False
            raise
        for line in lines[1:]:
            self._ok(line)
        return True

    def send_path(self, points: list[tuple[float, float]], start: bool = True,
                  set_start: bool = True) -> None:
        """Pose at the first point facing the first segment, upload the rest, auto mode, start.
        Without ``set_start`` the robot keeps its pose and drives every point from there."""
        if not points:
            raise ValueError("empty path")
        self.set_mode("auto")
        if set_start:
            x0, y0 = points[0]
            self.set_pose(x0, y0, P.start_heading(points))
        rest = points[1:] if len(points) > 1 and set_start else points
        for line in P.path_commands(rest):
            self._ok(line)
        if start:
            self.path_start()
