"""Monte Carlo localization on synthetic scans: the field against brute force, the motion
model, tracking with an uncalibrated robot, global localization, a kidnapping noticed and
recovered from, and the scan format's errors."""

from __future__ import annotations

import base64
import math
import struct

import numpy as np
import pytest

from pathbot.localize import LikelihoodField, MclParams, MonteCarlo, Scan, ScanError, parse_scan
from pathbot.localize.motion import sample_odometry
from pathbot.maps.loader import load_any
from pathbot.sim.rangefinder import cast
from pathbot.sim.world import walls_of

M02 = "maps/m02.json"


def square_distance(px: float, py: float, walls: np.ndarray, s: float) -> float:
    """Brute force: the distance from a point to the nearest wall square (off the map is wall)."""
    h, w = walls.shape
    best = math.inf
    for r in range(-1, h + 1):
        for c in range(-1, w + 1):
            if 0 <= r < h and 0 <= c < w and not walls[r, c]:
                continue
            dx = max(c * s - px, 0.0, px - (c + 1) * s)
            dy = max(r * s - py, 0.0, py - (r + 1) * s)
            inside = dx == 0 and dy == 0
            d = 0.0 if inside else math.hypot(dx, dy)
            best = min(best, d)
    return best


def test_field_is_the_distance_to_the_nearest_wall_surface():
    rng = np.random.default_rng(4)
    walls = rng.random((9, 12)) < 0.25
    s = 0.1
    f = LikelihoodField(walls.tolist(), s, max_dist=0.3, resolution=0.01)
    xs, ys = rng.uniform(0, 12 * s, 400), rng.uniform(0, 9 * s, 400)
    got = f.distance(xs, ys)
    for x, y, d in zip(xs, ys, got):
        c, r = int(x / s), int(y / s)
        if walls[r, c]:
            continue  # inside a wall the field gives the depth; robot-sim stops rays at faces
        want = min(square_distance(x, y, walls, s), 0.3)
        assert abs(d - want) <= 0.012, (x, y, d, want)


def test_motion_model_without_noise_moves_every_particle_by_the_odometry():
    parts = np.array([[1.0, 2.0, 0.5], [0.0, 0.0, -2.0]])
    before, after = (0.3, 0.4, 0.2), (0.5, 0.9, 1.0)
    sample_odometry(parts, before, after, (0, 0, 0, 0), np.random.default_rng(0), jitter=(0, 0))
    for p, start in zip(parts, ([1.0, 2.0, 0.5], [0.0, 0.0, -2.0])):
        # the same relative motion, seen from each particle's own pose
        dx, dy, dth = after[0] - before[0], after[1] - before[1], after[2] - before[2]
        c, s = math.cos(start[2] - before[2]), math.sin(start[2] - before[2])
        assert p[0] == pytest.approx(start[0] + c * dx - s * dy)
        assert p[1] == pytest.approx(start[1] + s * dx + c * dy)
        assert math.cos(p[2] - (start[2] + dth)) == pytest.approx(1.0)


class World:
    """A grid with an LD06-like sensor: 360 beams from the true pose, 15 mm noise."""

    def __init__(self, path: str = M02, seed: int = 1) -> None:
        doc = load_any(path)
        self.grid, self.s = doc.grid, doc.cell_size
        self.walls = walls_of(doc.grid)
        self.rng = np.random.default_rng(seed)
        self.seq = 0

    def scan(self, true: tuple[float, float, float], raw: tuple[float, float, float]) -> Scan:
        x, y, th = true
        ranges = np.zeros(360)
        for i in range(360):
            ray = cast(self.grid, x / self.s, y / self.s, th + math.radians(i), 12.0 / self.s)
            if ray.hit is not None or ray.distance * self.s < 12.0:
                ranges[i] = max(0.02, ray.distance * self.s + self.rng.normal(0, 0.015))
        self.seq += 1
        return Scan(self.seq, self.seq * 100_000, raw, ranges)


def drive(world: World, mcl: MonteCarlo, route: list[tuple[float, float, float]],
          odo_scale: float = 1.0, turn_scale: float = 1.0) -> list[float]:
    """Follow the true route; the odometry sees each step with the given systematic errors.
    Returns the position error after each scan."""
    raw = (0.0, 0.0, 0.0)
    errs = []
    prev = route[0]
    for true in route:
        dx, dy = true[0] - prev[0], true[1] - prev[1]
        c, s = math.cos(prev[2]), math.sin(prev[2])
        fwd, side = c * dx + s * dy, -s * dx + c * dy
        dth = math.remainder(true[2] - prev[2], math.tau) * turn_scale
        rc, rs = math.cos(raw[2]), math.sin(raw[2])
        raw = (raw[0] + odo_scale * (rc * fwd - rs * side), raw[1] + odo_scale * (rs * fwd + rc * side),
               raw[2] + dth)
        prev = true
        est = mcl.update(world.scan(true, raw))
        errs.append(math.hypot(est.x - true[0], est.y - true[1]))
    return errs


def route_m02() -> list[tuple[float, float, float]]:
    """Along the bottom corridor of m02 and back up: 0.025 m a scan, turns on the spot."""
    pts = []
    x, y, th = 0.35, 1.25, 0.0
    for _ in range(60):
        pts.append((x, y, th))
        x += 0.025
    for _ in range(8):
        th += math.pi / 16
        pts.append((x, y, th))
    for _ in range(20):
        y += 0.025 * math.sin(th)
        x += 0.025 * math.cos(th)
        pts.append((x, y, th))
    return pts


def test_tracking_an_uncalibrated_robot_stays_within_two_centimetres():
    world = World()
    mcl = MonteCarlo(LikelihoodField(world.walls, world.s), seed=1)
    route = route_m02()
    mcl.start_at(route[0])
    errs = drive(world, mcl, route, odo_scale=1.01, turn_scale=0.985)
    rms = math.sqrt(sum(e * e for e in errs) / len(errs))
    assert rms < 0.02 and max(errs) < 0.05, (rms, max(errs))
    assert mcl.estimate.status == "localized"
    assert mcl.estimate.particles < 1000  # KLD: a tight cloud needs few particles


def test_global_localization_finds_a_robot_standing_still():
    world = World()
    mcl = MonteCarlo(LikelihoodField(world.walls, world.s), seed=2)
    mcl.start_global()
    true = (2.05, 0.45, 1.2)
    settling = []
    for _ in range(40):
        est = mcl.update(world.scan(true, (0.0, 0.0, 0.0)))
        settling.append(est.settling)
        if est.status == "localized":
            break
    assert est.status == "localized" and not est.settling
    assert settling[0]  # the first turns of a global start are not to be driven by
    assert math.hypot(est.x - true[0], est.y - true[1]) < 0.05
    assert abs(math.remainder(est.theta - true[2], math.tau)) < math.radians(3)


def test_a_kidnapped_robot_is_lost_then_found_again():
    world = World()
    mcl = MonteCarlo(LikelihoodField(world.walls, world.s), seed=3)
    here, there = (0.55, 1.25, 0.0), (2.75, 0.45, 2.0)
    mcl.start_at(here)
    for _ in range(10):
        assert mcl.update(world.scan(here, (0.0, 0.0, 0.0))).status == "localized"
    statuses = [mcl.update(world.scan(there, (0.0, 0.0, 0.0))).status for _ in range(3)]
    assert "lost" in statuses
    for _ in range(150):  # augmented MCL scatters random particles until one fits
        est = mcl.update(world.scan(there, (0.0, 0.0, 0.0)))
        if est.status == "localized":
            break
    assert est.status == "localized"
    assert math.hypot(est.x - there[0], est.y - there[1]) < 0.05


def test_few_returns_keep_the_motion_and_report_it():
    world = World()
    mcl = MonteCarlo(LikelihoodField(world.walls, world.s), MclParams(), seed=4)
    mcl.start_at((0.5, 0.5, 0.0))
    est = mcl.update(Scan(1, 100, (0.0, 0.0, 0.0), np.zeros(360)))
    assert est.fit == 0.0 and est.status != "lost"  # nothing seen is not a contradiction
    assert not est.informed  # and send --wait and the window do not stop the robot for it
    assert mcl.update(World().scan((0.5, 0.5, 0.0), (0.0, 0.0, 0.0))).informed


def _reply(words: list[str]) -> str:
    return " ".join(words)


def test_scan_replies_that_are_not_scans_are_refused():
    good = base64.b64encode(struct.pack("<360H", *([1500] * 360))).decode()
    s = parse_scan(f"7 123 0.1 0.2 0.3 {good}")
    assert s.seq == 7 and s.stamp_us == 123 and s.raw == (0.1, 0.2, 0.3)
    assert s.ranges[0] == pytest.approx(1.5)
    for bad in ("", "1 2 3", f"7 123 nan 0 0 {good}", f"7 123 0 0 0 {good[:-4]}", "7 123 0 0 0 !!!!",
                f"-1 123 0 0 0 {good}", f"7 x 0 0 0 {good}"):
        with pytest.raises(ScanError):
            parse_scan(bad)


def _est(status: str, sd_xy: float = 0.005, sd_deg: float = 1.0, returns: int = 300,
         settling: bool = False):
    from pathbot.localize import Estimate
    return Estimate(1.0, 1.0, 0.0, sd_xy, math.radians(sd_deg), 0.77, 500, status, 0, returns,
                    settling)


def test_the_lost_watch_stops_a_robot_adrift_not_one_that_fits_only_partly():
    from pathbot.link.localizer import LOST_SCANS, LostWatch
    w = LostWatch()
    # a tight cloud where 77 % of the returns fit (a person in the way): driven by, uncorrected
    assert not any(w.turn(_est("uncertain")) for _ in range(3 * LOST_SCANS))
    lost = [w.turn(_est("lost")) for _ in range(2 * LOST_SCANS)]
    assert lost.index(True) == LOST_SCANS - 1 and lost.count(True) == 1  # said once, on time
    w.reset()
    wide = [w.turn(_est("uncertain", sd_xy=0.4)) for _ in range(LOST_SCANS)]
    assert wide[-1] and not any(wide[:-1])
    w.reset()
    turned = [w.turn(_est("uncertain", sd_deg=30)) for _ in range(LOST_SCANS)]
    assert turned[-1]
    w.reset()
    # found again by a global search (a kidnapping): tight and fitting, but not yet settled
    assert [w.turn(_est("uncertain", settling=True)) for _ in range(LOST_SCANS)][-1]
    w.reset()
    seq = [_est("lost")] * (LOST_SCANS - 1) + [_est("lost", returns=2)] * 10 + [_est("lost")]
    assert [w.turn(e) for e in seq][-1]  # turns that saw nothing neither count nor reset
    w.reset()
    seq = [_est("lost")] * (LOST_SCANS - 1) + [_est("localized")] + [_est("lost")]
    assert not any(w.turn(e) for e in seq)  # one good turn starts the count again

