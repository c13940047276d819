"""The robot's runtime parameters and wheel tests (docs/PROTOCOL.md, *Parameters*, *Tests*):
listing and setting parameters, and running stepTest / selfTest until they report."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from .client import RobotClient, RobotError
from .protocol import number, safe_text


@dataclass(frozen=True)
class Param:
    """One tunable as ``params`` lists it."""

    name: str
    value: float
    unit: str
    low: float
    high: float

    def check(self, value: float) -> str | None:
        """Why value does not fit (as the robot would say it), or None."""
        if not math.isfinite(value) or not self.low <= value <= self.high:
            return f"{self.name} takes {self.low:g}..{self.high:g} {self.unit}"
        return None


def parse_params(reply: str) -> list[Param]:
    """``NAME=VALUE:UNIT:MIN:MAX ...`` to Params; ValueError for anything else."""
    out = []
    for item in reply.split():
        name, sep, rest = item.partition("=")
        fields = rest.split(":")
        if not sep or len(fields) != 4:
            raise ValueError(f"bad params entry {safe_text(item)[:60]!r}")
        value, unit, low, high = fields
        out.append(Param(name, float(value), unit, float(low), float(high)))
    return out


def params(client: RobotClient) -> list[Param]:
    return parse_params(client.request("params"))


def param_values(client: RobotClient) -> dict[str, float]:
    """Every parameter's value by name."""
    return {p.name: p.value for p in params(client)}


def set_param(client: RobotClient, name: str, value: float, confirm: bool = False) -> None:
    """setParam; with ``confirm``, confirmParam: a wheel radius or track width far from the
    robot's built-in one, which setParam refuses as unconfirmed."""
    client._ok(f"{'confirmParam' if confirm else 'setParam'} {name} {number(value)}")


def save_params(client: RobotClient) -> None:
    client._ok("saveParams")


def reset_params(client: RobotClient) -> None:
    client._ok("resetParams")


@dataclass(frozen=True)
class StepSample:
    t: float          # seconds from the step
    setpoint: float   # wheel rad/s, ramped
    speed: float      # wheel rad/s, measured over the period before t
    duty: float       # -1..1


@dataclass(frozen=True)
class StepResponse:
    wheel: str
    target: float
    samples: list[StepSample]

    def metrics(self) -> dict[str, float | None]:
        """rise_s (10-90 % of the target), overshoot_pct, settle_s (last time outside
        +-5 % of the target; a 14-pulse encoder's speed steps by about 1 % at 100 ms),
        steady_error_pct (the mean of the last third against the target)."""
        return step_metrics(self.samples, self.target)


def step_metrics(samples: list[StepSample], target: float, band: float = 0.05) -> dict[str, float | None]:
    sign = 1.0 if target >= 0 else -1.0
    goal = abs(target)
    speeds = [(s.t, sign * s.speed) for s in samples]
    t10 = next((t for t, v in speeds if v >= 0.1 * goal), None)
    t90 = next((t for t, v in speeds if v >= 0.9 * goal), None)
    peak = max((v for _, v in speeds), default=0.0)
    outside = [i for i, (_, v) in enumerate(speeds) if abs(v - goal) > band * goal]
    last_out = outside[-1] if outside else -1
    tail = [v for _, v in speeds[len(speeds) * 2 // 3:]] or [0.0]
    return {
        "rise_s": t90 - t10 if t10 is not None and t90 is not None else None,
        "overshoot_pct": max(0.0, (peak - goal) / goal * 100) if goal else 0.0,
        # the first sample after the last one outside the band (None: it never settled)
        "settle_s": None if last_out == len(speeds) - 1 else speeds[last_out + 1][0],
        "steady_error_pct": (sum(tail) / len(tail) - goal) / goal * 100 if goal else 0.0,
    }


def parse_step_result(reply: str) -> StepResponse:
    """``stepTest W SPEED MS samples=T,SET,SPEED,DUTY;...``"""
    parts = reply.split()
    if len(parts) != 5 or parts[0] != "stepTest" or not parts[4].startswith("samples="):
        raise ValueError(f"not a step test result: {safe_text(reply)[:80]!r}")
    rows = [r for r in parts[4][len("samples="):].split(";") if r]
    samples = [StepSample(*(float(v) for v in r.split(","))) for r in rows]
    return StepResponse(parts[1], float(parts[2]), samples)


def parse_self_test(reply: str) -> dict[str, dict[str, str]]:
    """``selfTest L pulses=F,B dir=D ppr=N R ... configured_ppr=N`` to {"L": {...}, "R": {...}}."""
    parts = reply.split()
    if not parts or parts[0] != "selfTest":
        raise ValueError(f"not a self-test result: {safe_text(reply)[:80]!r}")
    out: dict[str, dict[str, str]] = {}
    wheel = None
    for p in parts[1:]:
        if p in ("L", "R"):
            wheel = p
            out[wheel] = {}
        elif "=" in p:
            k, v = p.split("=", 1)
            (out[wheel] if wheel and k != "configured_ppr" else out.setdefault("robot", {}))[k] = v
    return out


def wait_result(client: RobotClient, timeout: float = 120.0, poll: float = 0.05) -> str:
    """Polls testResult until the running test reports (or was aborted: RobotError)."""
    deadline = time.monotonic() + timeout
    while True:
        reply = client.request("testResult")
        if reply.startswith("aborted"):
            raise RobotError("testResult", reply)
        if reply != "running":
            return reply
        if time.monotonic() > deadline:
            raise RobotError("testResult", f"still running after {timeout:g} s")
        time.sleep(poll)


def step_test(client: RobotClient, wheel: str, speed: float, ms: int) -> StepResponse:
    """Runs stepTest and waits for its samples (the robot must be in manual mode, idle)."""
    client._ok(f"stepTest {wheel} {number(speed)} {int(ms)}")
    return parse_step_result(wait_result(client))


def self_test(client: RobotClient) -> dict[str, dict[str, str]]:
    client._ok("selfTest")
    return parse_self_test(wait_result(client))
