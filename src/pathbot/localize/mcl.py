"""Monte Carlo localization as Nav2's AMCL does it: the odometry motion model, a likelihood
field, low-variance resampling, KLD-sampling for the particle count, and augmented MCL's
random particles when the fit drops (recovery from a kidnapping, global localization)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .field import LikelihoodField
from .motion import sample_odometry, wrap
from .scan import Scan

LOCALIZED, UNCERTAIN, LOST = "localized", "uncertain", "lost"
MIN_RETURNS = 5  # fewer returns in a turn say nothing: the motion alone is kept


@dataclass
class MclParams:
    """The filter's settings; the defaults fit robot-sim's LD06 and uncalibrated wheels."""

    min_particles: int = 500         # AMCL's default: enough to follow a turn matched late
    max_particles: int = 3000
    global_particles: int = 10000    # the first cloud of a global localization
    search_spacing: float = 0.25     # m: a global start scores poses this far apart ...
    search_headings: int = 72        # ... in this many headings ...
    search_poses: int = 600_000      # ... at most this many (a larger map: fewer places) ...
    search_refine: int = 2000        # ... refines the best this many at a quarter of the spacing ...
    search_keep: int = 300           # ... and seeds the cloud around the best ones
    beams: int = 60                  # returns used per scan
    sigma_hit: float = 0.03          # m, the spread of a return around its wall
    z_hit: float = 0.9
    z_rand: float = 0.1              # a return that fits nothing (people, glass), over 12 m
    max_range: float = 12.0
    alphas: tuple[float, float, float, float] = (0.02, 0.01, 0.01, 0.005)
    kld_err: float = 0.02            # KLD-sampling: the bound on the error of the sample set ...
    kld_z: float = 2.33              # ... with this quantile (99 %)
    bin_xy: float = 0.1              # m, the KLD histogram's cells
    bin_theta: float = math.radians(10)
    alpha_slow: float = 0.001        # augmented MCL's long- and short-term fit averages
    alpha_fast: float = 0.1
    inlier: float = 0.1              # m: a return this close to a wall fits the map
    lost_fit: float = 0.5            # below this share of fitting returns the robot is lost
    good_fit: float = 0.8            # localized needs at least this share, and a tight cloud
    anneal: float = 8.0              # a global start weighs scans this much softer at first ...
    anneal_decay: float = 0.85       # ... and sharper by this factor each scan, down to 1
    lost_scans: int = 3              # lost this many scans in a row: start again globally
    localized_xy: float = 0.05       # m and rad: the spread that counts as localized
    localized_theta: float = math.radians(4)


@dataclass(frozen=True)
class Estimate:
    """The filter's answer after a scan: the pose, its spread, how well the scan fits."""

    x: float
    y: float
    theta: float
    sd_xy: float       # m, the larger axis of the position's spread
    sd_theta: float    # rad
    fit: float         # share of the scan's returns within `inlier` of a wall, from the pose
    particles: int
    status: str        # localized, uncertain or lost
    stamp_us: int      # robot time of the scan it comes from
    returns: int = 0   # the turn's returns it was weighed by (few: nothing to say either way)
    settling: bool = False  # a global start's cloud, still annealed: not to be driven by

    @property
    def informed(self) -> bool:
        """Whether the turn had returns enough to judge by (a robot in the open, or in a world
        without walls, is neither localized nor lost: it drives on its odometry)."""
        return self.returns >= MIN_RETURNS

    @property
    def pose(self) -> tuple[float, float, float]:
        return self.x, self.y, self.theta


class MonteCarlo:
    """A particle filter on one map; feed it scans in order with ``update``."""

    def __init__(self, field: LikelihoodField, params: MclParams | None = None, seed: int = 0) -> None:
        self.field = field
        self.p = params or MclParams()
        self.rng = np.random.default_rng(seed)
        self.particles = np.zeros((0, 3))
        self.weights = np.zeros(0)
        self.last_raw: tuple[float, float, float] | None = None
        self.w_slow = self.w_fast = 0.0
        self.estimate: Estimate | None = None
        self.temper = 1.0   # the scan's log-likelihood is divided by this (annealing)
        self.searching = False  # a global start's first scan is searched for over the map
        self.lost = 0       # lost scans in a row
        self.restarts = 0   # global restarts after being lost

    # -- starts ---------------------------------------------------------------------------
    def start_at(self, pose: tuple[float, float, float], sd_xy: float = 0.05,
                 sd_theta: float = math.radians(5)) -> None:
        """A cloud around a known start (setPose, RViz's pose estimate)."""
        n = self.p.max_particles
        self.particles = np.column_stack([
            self.rng.normal(pose[0], sd_xy, n), self.rng.normal(pose[1], sd_xy, n),
            wrap(self.rng.normal(pose[2], sd_theta, n))])
        self._reset_weights()

    def start_global(self) -> None:
        """An unknown start: the first scan is scored at poses all over the free space
        (``_search``), the cloud seeded around the best, weighed softly at first so that the
        hypotheses near the truth survive until they stand out."""
        self.particles = self._random(self.p.global_particles)
        self._reset_weights()
        self.temper = self.p.anneal
        self.searching = True

    def _reset_weights(self) -> None:
        self.weights = np.full(len(self.particles), 1.0 / len(self.particles))
        self.w_slow = self.w_fast = 0.0
        self.last_raw = None
        self.estimate = None
        self.temper = 1.0
        self.lost = 0

    def _random(self, n: int) -> np.ndarray:
        cells = self.field.free_cells()
        pick = cells[self.rng.integers(0, len(cells), n)]
        s = self.field.cell_size
        return np.column_stack([(pick[:, 0] + self.rng.random(n)) * s, (pick[:, 1] + self.rng.random(n)) * s,
                                self.rng.uniform(-math.pi, math.pi, n)])

    # -- the update -----------------------------------------------------------------------
    def update(self, scan: Scan) -> Estimate:
        """Move by the odometry since the last scan, weigh by this one, resample."""
        if len(self.particles) == 0:
            raise RuntimeError("start the filter first (start_at or start_global)")
        if self.last_raw is not None:
            sample_odometry(self.particles, self.last_raw, scan.raw, self.p.alphas, self.rng)
        self.last_raw = scan.raw
        angles, ranges = scan.beams(self.p.beams, self.p.max_range)
        if self.searching and len(ranges) >= MIN_RETURNS:
            self._search(angles, ranges)
        if len(ranges) < MIN_RETURNS:  # nothing to weigh by: keep the motion, report what is known
            self.estimate = self._estimate(scan, angles, ranges)
            return self.estimate
        loglik = self._loglik(self.particles, angles, ranges)
        per_beam = np.exp(loglik / len(ranges))  # comparable whatever the beam count
        w_avg = float(np.dot(self.weights, per_beam))
        w = self.weights * np.exp((loglik - loglik.max()) / self.temper)
        self.weights = w / w.sum()
        self._track_fit(w_avg)
        est = self._estimate(scan, angles, ranges)
        self.estimate = est
        self.temper = max(1.0, self.temper * self.p.anneal_decay)
        # a global start's cloud is let converge before its fit counts (it is spread then)
        self.lost = self.lost + 1 if est.status == LOST and self.temper <= 1.0 else 0
        if self.lost >= self.p.lost_scans:  # the cloud is nowhere near: look everywhere again
            raw = self.last_raw
            self.start_global()
            self.last_raw = raw
            self.restarts += 1
        else:
            self._resample()
        return est

    def _search(self, angles: np.ndarray, ranges: np.ndarray) -> None:
        """Score the scan at poses on a grid over the free space (a correlative search with a
        blurred sensor model), refine the best on a finer grid with a sharper model, and put
        the cloud around the best ``search_keep`` of those."""
        self.searching = False
        p, s = self.p, self.field.cell_size
        cells = self.field.free_cells().astype(np.float64)
        sub = max(1, round(s / p.search_spacing))  # places a cell side
        while sub > 1 and len(cells) * sub * sub * 24 > p.search_poses:
            sub -= 1  # a large map: places further apart (campus256: its 0.5 m cells)
        offs = (np.arange(sub) + 0.5) / sub
        places = (cells[:, None, None, :] + np.stack(np.meshgrid(offs, offs), -1)[None]).reshape(-1, 2) * s
        n_head = int(np.clip(p.search_poses // len(places), 24, p.search_headings))
        spacing, step = s / sub, 2 * math.pi / n_head
        heads = np.linspace(-math.pi, math.pi, n_head, endpoint=False)
        pick = np.linspace(0, len(ranges) - 1, min(24, len(ranges))).round().astype(int)
        a, r = angles[pick], ranges[pick]
        blur = self.field.kernel(max(0.1, spacing / 2))
        ex = r[None, :] * np.cos(heads[:, None] + a[None, :])  # (headings, beams), shifted to each place
        ey = r[None, :] * np.sin(heads[:, None] + a[None, :])
        chunk = max(1, 400_000 // (n_head * len(r)))
        scores = np.concatenate([
            self.field.nearest(blur, pl[:, 0, None, None] + ex[None],
                               pl[:, 1, None, None] + ey[None]).sum(axis=2)
            for pl in (places[i:i + chunk] for i in range(0, len(places), chunk))]).ravel()
        keep = min(p.search_refine, len(scores))
        best = np.argpartition(scores, -keep)[-keep:]
        coarse = np.column_stack([places[best // n_head], heads[best % n_head]])
        k = np.array([-1.5, -0.5, 0.5, 1.5])
        dx, dy, dth = (g.ravel() for g in np.meshgrid(k * spacing / 4, k * spacing / 4, k * step / 4))
        fine = (coarse[:, None, :] + np.stack([dx, dy, dth], 1)[None]).reshape(-1, 3)
        pick = np.linspace(0, len(ranges) - 1, min(36, len(ranges))).round().astype(int)
        top = self._best(fine, angles[pick], ranges[pick], self.field.kernel(max(0.04, spacing / 8)),
                         p.search_keep)
        each = max(1, p.global_particles // len(top))
        n = each * len(top)
        self.particles = np.column_stack([
            np.repeat(top[:, 0], each) + self.rng.normal(0, spacing / 8, n),
            np.repeat(top[:, 1], each) + self.rng.normal(0, spacing / 8, n),
            wrap(np.repeat(top[:, 2], each) + self.rng.normal(0, step / 8, n))])
        self.weights = np.full(n, 1.0 / n)

    def _best(self, poses: np.ndarray, a: np.ndarray, r: np.ndarray, kernel: np.ndarray,
              keep: int) -> np.ndarray:
        """The ``keep`` poses (N x 3) where the beams (angles a, ranges r) score best on
        ``kernel`` (LikelihoodField.kernel)."""
        scores = np.empty(len(poses))
        for i in range(0, len(poses), 20_000):
            q = poses[i:i + 20_000]
            th = q[:, 2:3] + a[None, :]
            scores[i:i + len(q)] = self.field.nearest(kernel, q[:, 0:1] + r * np.cos(th),
                                                      q[:, 1:2] + r * np.sin(th)).sum(axis=1)
        keep = min(keep, len(poses))
        return poses[np.argpartition(scores, -keep)[-keep:]]

    def _loglik(self, particles: np.ndarray, angles: np.ndarray, ranges: np.ndarray) -> np.ndarray:
        th = particles[:, 2:3] + angles[None, :]
        x = particles[:, 0:1] + ranges[None, :] * np.cos(th)
        y = particles[:, 1:2] + ranges[None, :] * np.sin(th)
        d = self.field.distance(x, y)
        p = self.p.z_hit * np.exp(-0.5 * (d / self.p.sigma_hit) ** 2) + self.p.z_rand / self.p.max_range
        logp = np.log(p).sum(axis=1)
        return np.where(self.field.blocked(particles[:, 0], particles[:, 1]), logp - 50.0, logp)

    def _track_fit(self, w_avg: float) -> None:
        if self.w_slow == 0.0:
            self.w_slow = self.w_fast = w_avg
        else:
            self.w_slow += self.p.alpha_slow * (w_avg - self.w_slow)
            self.w_fast += self.p.alpha_fast * (w_avg - self.w_fast)

    def _resample(self) -> None:
        """Low-variance resampling to the KLD count, with random particles when the short-term
        fit falls below the long-term one (augmented MCL)."""
        n_max = self.p.max_particles
        step = 1.0 / n_max
        u = self.rng.random() * step + step * np.arange(n_max)
        picks = np.minimum(np.searchsorted(np.cumsum(self.weights), u), len(self.weights) - 1)
        picks = self.rng.permutation(picks)  # so that any prefix is a fair sample
        candidates = self.particles[picks]
        n = self._kld_count(candidates)
        new = candidates[:n].copy()
        inject = max(0.0, 1.0 - self.w_fast / self.w_slow) if self.w_slow > 0 else 0.0
        if inject > 0.0:
            mask = self.rng.random(n) < inject
            if mask.any():
                new[mask] = self._random(int(mask.sum()))
        self.particles = new
        self.weights = np.full(n, 1.0 / n)

    def _kld_count(self, candidates: np.ndarray) -> int:
        """The smallest prefix whose size meets the KLD bound for the bins it fills."""
        keys = np.floor(candidates / [self.p.bin_xy, self.p.bin_xy, self.p.bin_theta]).astype(np.int64)
        _, first = np.unique(keys, axis=0, return_index=True)
        occupied = np.zeros(len(candidates), dtype=np.int64)
        occupied[first] = 1
        k = np.cumsum(occupied)  # bins filled by the first m + 1 candidates
        z, eps = self.p.kld_z, self.p.kld_err
        km1 = np.maximum(k - 1, 1).astype(np.float64)
        a = 2.0 / (9.0 * km1)
        need = km1 / (2 * eps) * (1.0 - a + np.sqrt(a) * z) ** 3
        need = np.clip(need, self.p.min_particles, self.p.max_particles)
        ok = np.nonzero(np.arange(1, len(candidates) + 1) >= need)[0]
        return int(ok[0]) + 1 if len(ok) else len(candidates)

    # -- the answer -----------------------------------------------------------------------
    def _mean(self) -> tuple[float, float, float]:
        """The weighted mean of the strongest hypothesis: the particles within 0.5 m and 30°
        of the heaviest one (the mean of a cloud with two modes lies in neither)."""
        w, pts = self.weights, self.particles
        top = pts[int(np.argmax(w))]
        near = ((np.hypot(pts[:, 0] - top[0], pts[:, 1] - top[1]) < 0.5)
                & (np.abs(wrap(pts[:, 2] - top[2])) < 0.5))
        w, pts = w[near], pts[near]
        th = math.atan2(float(np.dot(w, np.sin(pts[:, 2]))), float(np.dot(w, np.cos(pts[:, 2]))))
        return float(np.dot(w, pts[:, 0]) / w.sum()), float(np.dot(w, pts[:, 1]) / w.sum()), th

    def _fit(self, pose: tuple[float, float, float], angles: np.ndarray, ranges: np.ndarray) -> float:
        x, y, th = pose
        d = self.field.distance(x + ranges * np.cos(th + angles), y + ranges * np.sin(th + angles))
        return float(np.mean(d < self.p.inlier)) if len(d) else 0.0

    def _estimate(self, scan: Scan, angles: np.ndarray, ranges: np.ndarray) -> Estimate:
        """The strongest hypothesis, with the spread of the whole cloud around it and the
        share of the turn's returns that fit there (0 for a turn too thin to judge by)."""
        x, y, th = self._mean()
        fit = self._fit((x, y, th), angles, ranges) if len(ranges) >= MIN_RETURNS else 0.0
        w, pts = self.weights, self.particles
        dx, dy = pts[:, 0] - x, pts[:, 1] - y
        cov = np.array([[np.dot(w, dx * dx), np.dot(w, dx * dy)], [np.dot(w, dx * dy), np.dot(w, dy * dy)]])
        sd_xy = math.sqrt(max(float(np.linalg.eigvalsh(cov)[-1]), 0.0))
        r = math.hypot(float(np.dot(w, np.cos(pts[:, 2]))), float(np.dot(w, np.sin(pts[:, 2]))))
        sd_th = math.sqrt(max(-2.0 * math.log(max(r, 1e-12)), 0.0))
        if fit < self.p.lost_fit and len(ranges) >= MIN_RETURNS:
            status = LOST
        elif (sd_xy <= self.p.localized_xy and sd_th <= self.p.localized_theta and self.temper <= 1.0
              and fit >= self.p.good_fit):
            status = LOCALIZED
        else:
            status = UNCERTAIN
        return Estimate(x, y, th, sd_xy, sd_th, fit, len(pts), status, scan.stamp_us, len(ranges),
                        self.temper > 1.0)
