"""Odometry calibration by UMBmark (Borenstein & Feng, 1996): the robot drives a square on
its own odometry clockwise and counter-clockwise; where it really stopped, against where it
started, gives the two systematic errors of a differential drive: the ratio of the wheel
diameters (type B) and the track width (type A). docs/CALIBRATION.md derives the formulas
in pathbot's frame (x right, y down, a clockwise square turns right)."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass

from .client import RobotClient, RobotError
from .tuning import param_values, set_param

Pose = tuple[float, float, float]
# (client, "cw" | "ccw", start pose) -> where the robot really stopped, from its start, in the
# start's frame: forward along the first leg, and to the right of it (metres)
Measure = Callable[[RobotClient, str, Pose], tuple[float, float]]


@dataclass(frozen=True)
class Geometry:
    left_radius: float
    right_radius: float
    track: float


@dataclass(frozen=True)
class Correction:
    ratio: float       # E_d: the right wheel's diameter over the left's, as it really is
    track_scale: float  # E_b: the real track width over the configured one
    before: Geometry
    after: Geometry


def square(side: float, clockwise: bool) -> list[tuple[float, float]]:
    """The square's corners from (0, 0) heading +x: clockwise seen from above turns right,
    towards +y in pathbot's y-down frame."""
    s = side if clockwise else -side
    return [(0.0, 0.0), (side, 0.0), (side, s), (0.0, s), (0.0, 0.0)]


def umbmark(cw: tuple[float, float], ccw: tuple[float, float], side: float, g: Geometry) -> Correction:
    """The corrected geometry from the mean return errors (x, y: end minus start, metres) of
    the clockwise and counter-clockwise squares."""
    alpha = (cw[0] + ccw[0]) / (-4.0 * side)  # type A: the turns' error, radians
    beta = (cw[0] - ccw[0]) / (-4.0 * side)   # type B: the legs' curvature, radians
    b = g.track
    if abs(beta) > 1e-12:
        r = (side / 2.0) / math.sin(beta / 2.0)
        ratio = (r + b / 2.0) / (r - b / 2.0)
    else:
        ratio = 1.0
    track_scale = (math.pi / 2.0) / (math.pi / 2.0 - alpha)
    # the mean diameter stays (UMBmark cannot see a common scale error); the ratio moves
    left = g.left_radius * 2.0 / (ratio + 1.0)
    right = g.right_radius * 2.0 / (1.0 / ratio + 1.0)
    return Correction(ratio, track_scale, g, Geometry(left, right, b * track_scale))


def geometry(client: RobotClient) -> Geometry:
    p = param_values(client)
    return Geometry(p["wheel_radius_left"], p["wheel_radius_right"], p["track_width"])


def set_geometry(client: RobotClient, g: Geometry) -> None:
    set_param(client, "wheel_radius_left", g.left_radius)
    set_param(client, "wheel_radius_right", g.right_radius)
    set_param(client, "track_width", g.track)


@contextmanager
def odometry_alone(client: RobotClient):
    """Any pose fix and the localizer's corrections switched off meanwhile (``fix_gain`` and
    ``correction_gain`` 0: UMBmark measures the odometry itself), and back on after."""
    values = param_values(client)
    gains = {name: values[name] for name in ("fix_gain", "correction_gain") if values.get(name)}
    for name in gains:
        set_param(client, name, 0.0)
    try:
        yield
    finally:
        for name, value in gains.items():
            set_param(client, name, value)


def wait_arrived(client: RobotClient, timeout: float = 600.0) -> None:
    """Until the robot has arrived and its wheels stand still (a wheel still turning down
    moves it on: where it stops must not depend on when it is asked)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        st = client.status()
        if st["state"] == "arrived" and float(st.get("left", 0)) == 0 and float(st.get("right", 0)) == 0:
            return
        if st["state"] in ("fault", "blocked", "stopped"):
            raise RuntimeError(f"the square stopped: state {st['state']}, reason {st.get('reason')}")
        time.sleep(0.05)
    raise RuntimeError("the square did not finish")


def to_frame(start: Pose, x: float, y: float) -> tuple[float, float]:
    """A map point in the start pose's frame (forward, right)."""
    dx, dy, c, s = x - start[0], y - start[1], math.cos(start[2]), math.sin(start[2])
    return dx * c + dy * s, -dx * s + dy * c


def from_frame(start: Pose, u: float, v: float) -> tuple[float, float]:
    c, s = math.cos(start[2]), math.sin(start[2])
    return start[0] + u * c - v * s, start[1] + u * s + v * c


def is_robot_sim(client: RobotClient) -> bool:
    """Whether the robot is robot-sim: it alone knows its true pose (simTruePose)."""
    try:
        client.true_pose()
        return True
    except RobotError:
        return False


def true_pose_measure(client: RobotClient, _direction: str, start: Pose) -> tuple[float, float]:
    """robot-sim: where the robot really is."""
    x, y, _ = client.true_pose()
    return to_frame(start, x, y)


def drive_square(client: RobotClient, side: float, clockwise: bool, measure: Measure) -> tuple[float, float]:
    """One square from where the robot stands, on odometry alone; the return error in the
    start's frame (forward, right)."""
    client.stop()
    client.set_mode("auto")
    start = client.pose()
    client.set_pose(*start)  # robot-sim: the true pose starts where the odometry does
    client.path_clear()
    for u, v in square(side, clockwise)[1:]:
        client.path_add(*from_frame(start, u, v))
    client.path_start()
    wait_arrived(client)
    return measure(client, "cw" if clockwise else "ccw", start)


def mean(points: list[tuple[float, float]]) -> tuple[float, float]:
    return (sum(p[0] for p in points) / len(points), sum(p[1] for p in points) / len(points))


@dataclass
class Round:
    """One round of the guided run: the geometry driven, its return errors, the correction."""

    geometry: Geometry
    cw: tuple[float, float]
    ccw: tuple[float, float]
    correction: Correction

    @property
    def error(self) -> float:
        return return_error(self.cw, self.ccw)


def return_error(cw: tuple[float, float], ccw: tuple[float, float]) -> float:
    """The larger of the two squares' return errors, metres."""
    return max(math.hypot(*cw), math.hypot(*ccw))


def run_umbmark(client: RobotClient, side: float = 1.0, runs: int = 1, rounds: int = 3,
                measure: Measure = true_pose_measure, good_enough: float = 0.005,
                on_round: Callable[[Round], None] | None = None) -> list[Round]:
    """Squares both ways ``runs`` times each, with any pose fix switched off (odometry alone),
    then the corrected geometry set on the robot; again, up to ``rounds`` times, while the
    return error is above ``good_enough`` metres. The closed form is first order in the
    errors: a second round removes what the first one left of a large error."""
    done: list[Round] = []
    with odometry_alone(client):
        for _ in range(rounds):
            g = geometry(client)
            cw = mean([drive_square(client, side, True, measure) for _ in range(runs)])
            ccw = mean([drive_square(client, side, False, measure) for _ in range(runs)])
            r = Round(g, cw, ccw, umbmark(cw, ccw, side, g))
            done.append(r)
            if on_round:
                on_round(r)
            if r.error <= good_enough:
                break
            set_geometry(client, r.correction.after)
    return done


def square_error(client: RobotClient, side: float = 1.0, measure: Measure = true_pose_measure) -> float:
    """The larger of the clockwise and counter-clockwise return errors, metres (odometry alone)."""
    with odometry_alone(client):
        return return_error(*(drive_square(client, side, cw, measure) for cw in (True, False)))
