"""The odometry motion model (Thrun, Burgard and Fox, *Probabilistic Robotics*, 5.4)."""

from __future__ import annotations

import math

import numpy as np


def wrap(a: np.ndarray | float) -> np.ndarray | float:
    """Angles into [-pi, pi)."""
    return (np.asarray(a) + math.pi) % (2 * math.pi) - math.pi


def sample_odometry(particles: np.ndarray, before: tuple[float, float, float],
                    after: tuple[float, float, float], alphas: tuple[float, float, float, float],
                    rng: np.random.Generator, jitter: tuple[float, float] = (0.002, 0.004)) -> None:
    """Move every particle (N x 3, in place) by the odometry's motion from ``before`` to
    ``after``: a turn, a straight move, a turn, each with noise from the four alphas (rot from
    rot, rot from trans, trans from trans, trans from rot) plus a small ``jitter`` (m, rad)."""
    dx, dy = after[0] - before[0], after[1] - before[1]
    trans = math.hypot(dx, dy)
    rot1 = float(wrap(math.atan2(dy, dx) - before[2])) if trans > 1e-4 else 0.0
    if abs(rot1) > math.pi / 2:  # driving backwards: a reverse move, not a half turn
        rot1 = float(wrap(rot1 + math.pi))
        trans = -trans
    rot2 = float(wrap(after[2] - before[2] - rot1))
    a1, a2, a3, a4 = alphas
    n = len(particles)
    sd_rot1 = math.sqrt(a1 * rot1 * rot1 + a2 * trans * trans)
    sd_trans = math.sqrt(a3 * trans * trans + a4 * (rot1 * rot1 + rot2 * rot2))
    sd_rot2 = math.sqrt(a1 * rot2 * rot2 + a2 * trans * trans)
    r1 = rot1 + rng.normal(0.0, sd_rot1 + jitter[1], n)
    t = trans + rng.normal(0.0, sd_trans + jitter[0], n)
    r2 = rot2 + rng.normal(0.0, sd_rot2 + jitter[1], n)
    th = particles[:, 2] + r1
    particles[:, 0] += t * np.cos(th)
    particles[:, 1] += t * np.sin(th)
    particles[:, 2] = wrap(th + r2)
