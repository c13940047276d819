"""Runs a RobotClient on its own thread so the GUI's frame loop never waits on the network.

The GUI calls the methods below (they return at once) and drains ``events()`` every frame.
"""

from __future__ import annotations

import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from .client import LinkError, RobotClient, RobotError
from .telemetry import TelemetrySampler, parse_telemetry


@dataclass
class LinkEvent:
    """What the worker reports: kind is connected, disconnected, telemetry, sample (getTelemetry,
    while ``fast_interval`` is set), tick (the ``ticker``'s results), done or error."""

    kind: str
    data: dict[str, Any] = field(default_factory=dict)


class LinkWorker:
    """One thread, one connection, a job queue, and telemetry polling while connected."""

    def __init__(self, poll_interval: float = 0.25, timeout: float = 2.0) -> None:
        self.poll_interval = poll_interval
        # getTelemetry this often (seconds) while a live plot is open; None: not polled
        self.fast_interval: float | None = None
        # (interval, name, fn): fn(client) this often on the worker thread (the localizer);
        # a result that is not None is reported as a ``tick`` event with that name
        self.ticker: tuple[float, str, Callable[[RobotClient], Any]] | None = None
        self.timeout = timeout
        self._sampler: TelemetrySampler | None = None  # asks robot-sim only for its true pose
        self._jobs: queue.Queue = queue.Queue()
        self._events: queue.Queue = queue.Queue()
        self._client: RobotClient | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="pathbot-link", daemon=True)
        self._thread.start()
        self.connected = False
        self._tap = None

    @property
    def tap(self):
        """Called as tap(line, reply, error, seconds) for every request (a session log)."""
        return self._tap

    @tap.setter
    def tap(self, fn) -> None:
        self._tap = fn
        client = self._client
        if client is not None:
            client.tap = fn

    # -- called from the GUI thread ---------------------------------------------------------
    def connect(self, host: str, port: int, key: bytes | None = None) -> None:
        """Connect (authenticating with ``key`` if given) and start polling."""
        self._jobs.put(("connect", (host, port, key)))

    def disconnect(self) -> None:
        self._jobs.put(("disconnect", None))

    def call(self, name: str, fn: Callable[[RobotClient], Any]) -> None:
        """Run fn(client) on the worker; reports done (with its result) or error."""
        self._jobs.put(("call", (name, fn)))

    def events(self) -> list[LinkEvent]:
        out = []
        while True:
            try:
                out.append(self._events.get_nowait())
            except queue.Empty:
                return out

    def close(self) -> None:
        self._stop.set()
        self._jobs.put(("quit", None))
        self._thread.join(3)

    # -- the worker thread --------------------------------------------------------------
    def _emit(self, kind: str, **data: Any) -> None:
        self._events.put(LinkEvent(kind, data))

    def _drop(self, reason: str) -> None:
        if self._client is not None:
            self._client.close()
        self._client = None
        if self.connected:
            self.connected = False
            self._emit("disconnected", reason=reason)

    def _run(self) -> None:
        next_poll = next_fast = next_tick = time.monotonic()
        while not self._stop.is_set():
            fast, ticker = self.fast_interval, self.ticker
            due = min(next_poll, next_fast) if fast else next_poll
            due = min(due, next_tick) if ticker else due
            wait = max(0.0, due - time.monotonic()) if self._client else None
            try:
                job, arg = self._jobs.get(timeout=wait)
            except queue.Empty:
                job, arg = None, None
            if job == "quit":
                break
            if job is not None:
                self._safely(job, arg)
            if self._client is not None and fast and time.monotonic() >= next_fast:
                self._safely("sample", None)  # the compact telemetry a plot draws
                next_fast = time.monotonic() + fast
            if self._client is not None and ticker and time.monotonic() >= next_tick:
                self._safely("tick", ticker)
                next_tick = time.monotonic() + ticker[0]
            if self._client is not None and time.monotonic() >= next_poll:
                self._safely("poll", None)  # telemetry, also between a stream of jobs
                next_poll = time.monotonic() + self.poll_interval
        self._drop("closed")

    @staticmethod
    def _optional(fn: Callable[[], Any]) -> Any:
        """A reading older firmware may not have (``error unknown command``): None then."""
        try:
            return fn()
        except RobotError:
            return None

    def _safely(self, job: str, arg: Any) -> None:
        """Run one job; failures become error events (and a lost link a disconnect)."""
        try:
            self._handle(job, arg)
        except LinkError as e:
            self._emit("error", message=str(e), job=arg[0] if job == "call" else job)
            if self._client is not None and not self._client.connected:
                self._drop(str(e))
        except Exception as e:  # a bug in a job must not kill the link thread
            self._emit("error", message=f"{type(e).__name__}: {e}", job=str(job))

    def _handle(self, job: str, arg: Any) -> None:
        if job == "connect":
            self._drop("reconnecting")
            host, port, key = arg
            client = RobotClient(host, port, self.timeout, key=key)
            client.tap = self._tap
            self._client = client.connect()
            self._sampler = TelemetrySampler(self._client)
            self.connected = True
            self._emit("connected", host=host, port=port, rtt=self._client.ping())
        elif job == "disconnect":
            self._drop("disconnected by the user")
        elif job == "call":
            name, fn = arg
            if self._client is None:
                raise LinkError(f"{name}: not connected")
            self._emit("done", name=name, result=fn(self._client))
        elif job == "tick" and self._client is not None:
            _, name, fn = arg
            result = fn(self._client)
            if result is not None:
                self._emit("tick", name=name, result=result)
        elif job == "sample" and self._client is not None:
            try:
                self._emit("sample", **parse_telemetry(self._client.request("getTelemetry")))
            except RobotError:
                self.fast_interval = None  # firmware without getTelemetry
                self._emit("error", message="this robot has no getTelemetry: no live plots", job="sample")
        elif job == "poll" and self._client is not None:
            c = self._client
            rtt = c.ping()
            left, right = c.wheel_speeds()
            x, y, th = c.pose()
            st = c.status()
            self._emit("telemetry", rtt=rtt, left=left, right=right, x=x, y=y, theta=th, status=st,
                       battery=self._optional(c.battery), leds=self._optional(c.leds),
                       true=self._sampler.true_pose())
