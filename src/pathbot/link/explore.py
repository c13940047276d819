"""``pathbot explore --robot``: the same exploration, with robot-sim as the world. Its
``simScan`` is the range sensor, and every move is a one-waypoint path the robot drives;
collisions are what robot-sim counts. Scans are placed at robot-sim's true pose
(``simTruePose``), which stands in for a localization system, and the odometry is set to it
before each leg: odometry from the thesis's single-channel encoders alone drifted 15 cm (1.5
cells) over m02's one-cell legs, enough to put seen walls into free cells and, under load,
to graze walls (8 contacts seen in one run before the correction)."""

from __future__ import annotations

import time

from ..planning import Cell, Grid, PlanOptions
from ..sim.explore import Explorer
from ..sim.rangefinder import SensorSpec, cast
from .client import LinkError, RobotClient
from .protocol import format_address

STILL_POLLS = 500  # true-pose reads at most while waiting for the robot to stand still
# cells either side of a ray's reported end: simScan and simTruePose give micrometres
HIT_TOLERANCE = 1e-3


class RobotExplorer(Explorer):
    """An Explorer whose sensing and driving go over the link."""

    def __init__(self, client: RobotClient, grid: Grid, start: Cell, goal: Cell,
                 options: PlanOptions, sensor: SensorSpec, cell_size: float) -> None:
        self.client = client
        self.free_grid = Grid(grid.width, grid.height)  # for tracing rays; walls are from scans
        super().__init__(grid, start, goal, options, sensor, cell_size)

    def _still_pose(self) -> tuple[float, float, float]:
        """robot-sim's true pose once the robot stands still: after it arrives its wheels run
        down for a moment, and a scan taken while it still turns puts the walls it sees in
        the wrong cells (more so on a busy host, whose requests lag further behind)."""
        last = self.client.true_pose()
        for _ in range(STILL_POLLS):
            time.sleep(0.002)
            now = self.client.true_pose()
            if now == last:
                return now
            last = now
        return last

    def _scan(self, rays: int, fov: float) -> list[tuple[Cell, bool]]:
        for _ in range(5):  # the pose the rays are traced from is the one they were cast from
            x, y, theta = self._still_pose()
            words = self.client.request(f"simScan {rays} {fov:g} {self.sensor.range_m:g}").split()
            if self.client.true_pose() == (x, y, theta):
                break
        px, py = x / self.cell_size, y / self.cell_size
        spec = SensorSpec(rays, fov, self.sensor.range_m)
        seen, walls = [], []
        for angle, word in zip(spec.angles(theta), words):
            d = float(word) / self.cell_size
            if d < self.sensor.range_m / self.cell_size - 1e-6:
                free, hit = self._stopped(px, py, angle, d)
                seen += free
                if hit is not None:
                    walls.append(hit)
            else:
                seen += cast(self.free_grid, px, py, angle, d).seen
        wall_set = set(walls)
        return self.observe([c for c in seen if c not in wall_set], walls)

    def _stopped(self, px: float, py: float, angle: float, d: float) -> tuple[list[Cell], Cell | None]:
        """A ray that stopped after ``d`` cells: the cells it crossed before (free), and the
        cell it entered there, the wall it met; None where it entered two at once (through a
        corner: which one stopped it is unknown, so neither counts as seen). A point a fixed
        way past the hit is not enough: a ray clipping a wall's corner comes out in the free
        cell beside it (25 false walls on one run of m02)."""
        free = cast(self.free_grid, px, py, angle, d - HIT_TOLERANCE).seen
        before = set(free)
        new = [c for c in cast(self.free_grid, px, py, angle, d + HIT_TOLERANCE).seen if c not in before]
        return free, new[0] if len(new) == 1 else None

    def sense(self) -> list[tuple[Cell, bool]]:
        return self._scan(self.sensor.rays, self.sensor.fov)

    def _look_at(self, cell: Cell) -> list[tuple[Cell, bool]]:
        return self._scan(360, 360.0)  # no turning needed: a full circle covers the cell

    def _learn(self, cells):  # only the scans decide what is a wall here
        return self.observe(list(cells), [])

    def _move(self, nxt: Cell) -> None:
        c, cs = self.client, self.cell_size
        c.set_pose(*c.true_pose())  # the stand-in localization corrects the odometry each leg
        c.path_clear()
        c.path_add((nxt[0] + 0.5) * cs, (nxt[1] + 0.5) * cs)
        c.path_start()
        end = time.monotonic() + 30
        while time.monotonic() < end:
            state = c.status().get("state")
            if state != "driving":
                break
            time.sleep(0.02)
        super()._move(nxt)
        self.report.collisions = int(c.status().get("collisions", "0"))


class ExploreError(Exception):
    """Exploring on the robot failed: the robot's address and why, one line."""


def explore_on_robot(doc, start: Cell, goal: Cell, opts: PlanOptions, sensor: SensorSpec,
                     address: tuple[str, int], key: bytes | None, recorder=None):
    """Run the exploration against robot-sim and return its report (``ExploreReport``);
    ExploreError if the link fails. A session ``recorder`` gets every command and an
    ``explore`` event per step."""
    host, port = address
    c = RobotClient(host, port, timeout=5.0, key=key)
    c.tap = recorder.command if recorder is not None else None
    try:
        with c:
            c.set_mode("auto")
            c.set_pose((start[0] + 0.5) * doc.cell_size, (start[1] + 0.5) * doc.cell_size, 0.0)
            base = int(c.status().get("collisions", "0"))
            e = RobotExplorer(c, doc.grid, start, goal, opts, sensor, doc.cell_size)
            if recorder is not None:
                from ..session.events import ExploreEvents
                ExploreEvents(recorder, doc.cell_size).attach(e)
            report = e.run()
            report.collisions = int(c.status().get("collisions", "0")) - base
    except LinkError as e:
        raise ExploreError(f"{format_address(host, port)}: {e}") from None
    except (ValueError, OverflowError) as e:  # a reply that is not what robot-sim answers
        raise ExploreError(f"{format_address(host, port)}: malformed reply: {e}") from None
    return report
