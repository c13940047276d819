"""The laptop's localizer on a live robot: each new scan through Monte Carlo localization,
and the estimate sent back (``correctPose``, tagged with the scan's robot time)."""

from __future__ import annotations

import math
import time
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field

from ..localize import Estimate, LikelihoodField, MclParams, MonteCarlo, Scan, ScanError, parse_scan
from ..localize.mcl import LOCALIZED, LOST
from .client import RobotError

NO_LIDAR = "the robot has no lidar: driving on odometry alone"


TIMES_KEPT = 10_000


@dataclass
class LocalizerStats:
    """What a run of the localizer did, for the CLI, the window and the benchmarks."""

    updates: int = 0
    skipped: int = 0           # scans the robot made that were never read (the laptop was busy)
    corrections: int = 0
    refused: int = 0           # corrections the robot refused (too old)
    scan_bytes: int = 0        # the getScan replies read, bytes (the scan stream's cost)
    # the newest TIMES_KEPT update times (a window open for hours keeps no more), ms
    update_ms: deque[float] = field(default_factory=lambda: deque(maxlen=TIMES_KEPT))  # tracking
    global_ms: deque[float] = field(default_factory=lambda: deque(maxlen=TIMES_KEPT))  # a global start


class RobotLocalizer:
    """Feeds one robot's scans to a ``MonteCarlo`` on the map ``walls`` and corrects the robot.

    ``request`` is a client's request function (one line in, its reply out). Call ``poll``
    as often as you like: it reads the newest scan only, so it skips scans, never lags."""

    def __init__(self, request: Callable[[str], str], walls: Sequence[Sequence[bool]], cell_size: float,
                 params: MclParams | None = None, seed: int = 0, correct: bool = True,
                 on_scan: Callable[[Scan, Estimate], None] | None = None) -> None:
        self.request = request
        self.mcl = MonteCarlo(LikelihoodField(walls, cell_size), params, seed)
        self.correct = correct
        self.on_scan = on_scan
        self.stats = LocalizerStats()
        self.available: bool | None = None  # unknown until the first getScan
        self.problem = ""                   # why there is no estimate (no lidar, stalled ...)
        self.last_seq: int | None = None
        # after a (re)start, the first turn the robot serves may predate it (a setPose that
        # placed the robot), and so may the one it was making: matched from the one after
        self.fresh_from: int | None = None
        self.scan: Scan | None = None

    @property
    def estimate(self) -> Estimate | None:
        return self.mcl.estimate

    def start_at(self, pose: tuple[float, float, float]) -> None:
        """A cloud at ``pose``, where the robot is now. The newest turn's raw odometry anchors
        it, so the motion until the first turn matched is applied however late that is (a
        placement moves only the robot's offset, never its raw odometry)."""
        self.mcl.start_at(pose)
        self.last_seq, self.fresh_from = None, None
        try:
            reply = self.request("getScan")
            anchor = parse_scan(reply) if " " in reply else None
        except (RobotError, ScanError):
            return
        if anchor is not None:
            self.mcl.last_raw = anchor.raw
            self.fresh_from = anchor.seq + 2  # the turn after it may straddle the placement

    def start_global(self) -> None:
        self.mcl.start_global()
        self.last_seq, self.fresh_from = None, None

    def estimates(self, deadline: float, idle_s: float = 0.01) -> Iterator[Estimate]:
        """Each new estimate until the monotonic ``deadline`` (polling, idle_s between)."""
        while time.monotonic() < deadline:
            est = self.poll()
            if est is None:
                time.sleep(idle_s)
                continue
            yield est

    def poll(self) -> Estimate | None:
        """One getScan; with a new turn, update and (when localized) correct the robot.
        Returns the new estimate, or None when there was no new scan."""
        try:
            reply = self.request("getScan" if self.last_seq is None else f"getScan {self.last_seq}")
            self.stats.scan_bytes += len(reply) + 1
            if " " not in reply:  # the turn already matched: nothing newer yet
                return None
            scan = parse_scan(reply)
        except RobotError as e:
            self.available = e.reason != "no lidar"
            # a stable text (the stalled time is left out): it is said once, not every poll
            self.problem = (NO_LIDAR if not self.available else "" if e.reason == "no scan yet"
                            else f"lidar: {e.reason.split(':')[0]}")
            return None
        except ScanError as e:
            self.problem = f"lidar: {e}"
            return None
        self.available, self.problem = True, ""
        if self.fresh_from is None:
            self.fresh_from = scan.seq + 2
        if scan.seq == self.last_seq or scan.seq < self.fresh_from:
            return None
        if self.last_seq is not None and scan.seq > self.last_seq + 1:
            self.stats.skipped += scan.seq - self.last_seq - 1
        self.last_seq = scan.seq
        t0 = time.perf_counter()
        tracking = len(self.mcl.particles) <= self.mcl.p.max_particles
        est = self.mcl.update(scan)
        (self.stats.update_ms if tracking else self.stats.global_ms).append((time.perf_counter() - t0) * 1000)
        self.stats.updates += 1
        self.scan = scan
        if self.correct and est.status == LOCALIZED:
            try:
                self.request(f"correctPose {est.stamp_us} {est.x:.5f} {est.y:.5f} {est.theta:.5f}")
                self.stats.corrections += 1
            except RobotError:
                self.stats.refused += 1  # the scan is older than the robot's pose history
        if self.on_scan is not None:
            self.on_scan(scan, est)
        return est


LOST_SCANS = 6      # turns in a row adrift (0.6 s of the robot's time): stop it
ADRIFT_XY = 0.15    # m: a cloud wider than this has lost track, whatever the fit ...
ADRIFT_THETA = math.radians(12)  # ... and so has one whose headings disagree this much


def adrift(est: Estimate) -> bool:
    """Whether a robot should not drive by ``est``: the scan does not fit the map there
    (lost), the filter is looking for it all over again (settling), or the cloud is spread
    too wide to say where it is. A tight cloud that fits only partly (people, a moved box)
    is driven by, uncorrected, until it fits again."""
    if est.status == LOST or est.settling:
        return True
    return est.status != LOCALIZED and (est.sd_xy > ADRIFT_XY or est.sd_theta > ADRIFT_THETA)


class LostWatch:
    """Counts the turns a driving robot is adrift; says when to stop it. A turn that saw
    nothing (open floor, a world without walls) says nothing either way."""

    def __init__(self, turns: int = LOST_SCANS) -> None:
        self.turns, self.count = turns, 0

    def reset(self) -> None:
        self.count = 0

    def turn(self, est: Estimate) -> bool:
        """Count ``est``; True exactly once, on the turn the robot has been adrift too long."""
        if est.informed:
            self.count = self.count + 1 if adrift(est) else 0
        return self.count == self.turns


def lost_text(est: Estimate) -> str:
    """Why an estimate is not good enough to drive by, in words."""
    if est.status == LOST:
        return (f"only {est.fit:.0%} of the lidar's returns fit the map around the estimate "
                f"({est.x:.2f}, {est.y:.2f})")
    return (f"the estimate is uncertain: spread {est.sd_xy * 100:.1f} cm and "
            f"{math.degrees(est.sd_theta):.0f}°, {est.fit:.0%} of the returns fit the map")
