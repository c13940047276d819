"""The simulated disc robot: P control, tolerance, and motion independent of the frame rate."""

from __future__ import annotations

import math

import pytest

from pathbot.sim import DiscRobot


def drive(dt: float, seconds: float) -> DiscRobot:
    r = DiscRobot(gain=2.0, max_speed=3.0, tolerance=0.2)
    r.load([(0, 0), (10, 0), (10, 10)])
    r.running = True
    t = 0.0
    while t < seconds - 1e-9:
        r.step(dt)
        t += dt
    return r


def test_reaches_the_goal_within_tolerance():
    r = drive(1 / 60, 30)
    assert r.arrived and not r.running
    assert math.hypot(r.x - 10.5, r.y - 10.5) <= 0.2 + 1e-9


def test_speed_does_not_depend_on_the_frame_rate():
    a, b = drive(1 / 30, 4.0), drive(1 / 144, 4.0)
    assert not a.arrived and not b.arrived
    assert (a.x, a.y) == pytest.approx((b.x, b.y), abs=0.05)
    assert a.distance == pytest.approx(b.distance, abs=0.05)


def test_speed_is_capped_and_slows_at_the_end():
    r = DiscRobot(gain=5.0, max_speed=2.0, tolerance=0.01)
    r.load([(0, 0), (100, 0)])
    r.running = True
    r.step(1.0)
    assert r.x - 0.5 == pytest.approx(2.0, abs=0.011)  # capped at max_speed
    r2 = DiscRobot(gain=1.0, max_speed=10.0, tolerance=0.001)
    r2.load([(0, 0), (1, 0)])
    r2.running = True
    r2.step(0.5)  # P control: the error shrinks exponentially, it does not jump there
    assert 0.3 < r2.x - 0.5 < 0.7
