"""A lidar turn as the robot serves it (getScan, docs/PROTOCOL.md)."""

from __future__ import annotations

import base64
import binascii
import math
from dataclasses import dataclass

import numpy as np

BEAMS = 360


class ScanError(ValueError):
    """A getScan reply that is not one."""


@dataclass(frozen=True)
class Scan:
    """One turn: beam i looks i degrees towards +theta of ahead; range 0 means no return.
    ``raw`` is the robot's uncorrected odometry at ``stamp_us`` (robot time)."""

    seq: int
    stamp_us: int
    raw: tuple[float, float, float]
    ranges: np.ndarray  # metres, BEAMS of them

    def beams(self, count: int, max_range: float = 12.0) -> tuple[np.ndarray, np.ndarray]:
        """About ``count`` returns spread evenly over the turn: (angles in rad, ranges in m)."""
        ok = np.nonzero((self.ranges > 0.02) & (self.ranges < max_range))[0]
        if len(ok) > count:
            ok = ok[np.linspace(0, len(ok) - 1, count).round().astype(int)]
        return np.radians(ok.astype(np.float64)), self.ranges[ok].astype(np.float64)

    def points(self, pose: tuple[float, float, float]) -> np.ndarray:
        """The returns as map points (N x 2) seen from ``pose``."""
        a, r = self.beams(BEAMS)
        x, y, th = pose
        return np.stack([x + r * np.cos(th + a), y + r * np.sin(th + a)], axis=1)


def parse_scan(reply: str) -> Scan:
    """``SEQ T_US X Y THETA RANGES`` (base64 of 360 little-endian uint16 millimetres)."""
    words = reply.split()
    if len(words) != 6:
        raise ScanError(f"a scan has 6 words, not {len(words)}")
    try:
        seq, stamp = int(words[0]), int(words[1])
        raw = tuple(float(w) for w in words[2:5])
        data = base64.b64decode(words[5], validate=True)
    except (ValueError, binascii.Error) as e:
        raise ScanError(f"bad scan: {e}") from None
    if len(data) != 2 * BEAMS or not all(math.isfinite(v) for v in raw) or seq < 0 or stamp < 0:
        raise ScanError("bad scan: wrong size or values")
    ranges = np.frombuffer(data, dtype="<u2").astype(np.float64) / 1000.0
    return Scan(seq, stamp, raw, ranges)  # type: ignore[arg-type]
