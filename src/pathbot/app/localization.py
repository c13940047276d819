"""The window's localizer: on Connect, when the robot has a lidar, its scans are matched to
the map on the link's thread (link.localizer) and the estimates sent back; the window draws
the particles, the scan, the estimate with its spread, and robot-sim's true pose apart from
what the robot believes. P then a drag on the map sets a pose estimate (as RViz's tool);
G starts a global localization (the robot's place unknown).
A robot that is not localized for a few scans while it drives is stopped, saying why.
The App creates one and calls handle, on_link_event, update and draw."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pygame

from ..link import LinkWorker, RobotClient
from ..link.localizer import NO_LIDAR, LostWatch, RobotLocalizer, lost_text
from ..localize import Estimate, Scan
from ..sim.world import walls_of
from . import colors as C

TICK_S = 0.02        # the worker asks for a new scan this often
SHOWN_PARTICLES = 400


@dataclass(frozen=True)
class Snapshot:
    """What the link thread hands the window after a scan: copies, never the filter itself."""

    estimate: Estimate
    particles: np.ndarray  # (n, 2) metres
    points: np.ndarray     # (m, 2) metres: the scan's returns seen from the estimate
    scan: Scan             # the turn itself (a session log keeps it)


class Localization:
    def __init__(self, link: LinkWorker, say: Callable[..., None],
                 on_shot: Callable[[Scan, Estimate], None] = lambda scan, est: None) -> None:
        self.link, self.say, self.on_shot = link, say, on_shot
        self.loc: RobotLocalizer | None = None  # lives on the link thread once started
        self.shot: Snapshot | None = None
        self.available: bool | None = None
        self.problem = ""
        self.watch = LostWatch()                 # a driving robot adrift is stopped
        self.driving = False
        self.arming = False                      # P pressed: the next drag sets the pose
        self.drag: tuple[tuple[int, int], tuple[int, int]] | None = None
        self.version = 0                         # bumps with each new picture
        self._grid_token: object = None

    # -- starting and stopping ---------------------------------------------------------------
    def start(self, doc) -> None:
        """On Connect: build the localizer for ``doc`` on the link thread and start ticking."""
        walls, size = walls_of(doc.grid), doc.cell_size
        self._grid_token = (doc.grid.content_token(), size)

        def begin(c: RobotClient) -> str:
            loc = RobotLocalizer(c.request, walls, size)
            loc.start_at(c.pose())
            self.loc = loc
            self.watch.reset()
            self.link.ticker = (TICK_S, "localize", self._tick)
            return "started"
        self.link.call("localize.start", begin)

    def stop(self) -> None:
        self.link.ticker = None
        self.loc, self.shot, self.available = None, None, None
        self.watch.reset()
        self.version += 1

    def refresh(self, doc) -> None:
        """The map changed (an edit, Open): localize on the new one."""
        token = (doc.grid.content_token(), doc.cell_size)
        if self.loc is not None and token != self._grid_token:
            self.link.ticker = None
            self.start(doc)

    def _tick(self, c: RobotClient) -> Snapshot | str | None:
        """On the link thread: one getScan; a snapshot after a new turn, a word on trouble."""
        loc = self.loc
        if loc is None:
            return None
        was = loc.available
        est = loc.poll()
        if loc.available is False:
            self.link.ticker = None
            return "no_lidar"
        if est is None:
            return "problem:" + loc.problem if loc.problem and was is not None else None
        pts = loc.mcl.particles
        if len(pts) > SHOWN_PARTICLES:
            pts = pts[np.linspace(0, len(pts) - 1, SHOWN_PARTICLES).astype(int)]
        return Snapshot(est, pts[:, :2].copy(), loc.scan.points(est.pose), loc.scan)

    def place_at_robot(self, c: RobotClient) -> None:
        """On the link thread, right after the robot was placed (Send path's setPose): the
        cloud starts again where the robot now believes it is."""
        if self.loc is not None:
            self.loc.start_at(c.pose())
            self.watch.reset()

    def start_global(self) -> None:
        """G: the robot's place is unknown: look for it everywhere on the map."""
        def search(_c: RobotClient) -> str:
            if self.loc is not None:
                self.loc.start_global()
                self.watch.reset()
            return "global"
        self.link.call("localize.global", search)
        self.say("global_localization")

    def set_pose(self, x: float, y: float, theta: float) -> None:
        """A pose estimate from the user (metres, radians): the cloud starts again there."""
        def place(_c: RobotClient) -> str:
            if self.loc is not None:
                self.loc.start_at((x, y, theta))
                self.watch.reset()
            return "placed"
        self.link.call("localize.pose", place)
        self.say("pose_estimate", x=f"{x:.2f}", y=f"{y:.2f}", deg=f"{math.degrees(theta):.0f}")

    # -- events ---------------------------------------------------------------------------
    def on_link_event(self, ev) -> bool:
        """True when the event was the localizer's."""
        name = ev.data.get("name", "") if ev.kind in ("tick", "done") else ev.data.get("job", "")
        if ev.kind == "tick" and name == "localize":
            self._on_tick(ev.data["result"])
            return True
        if ev.kind == "done" and name.startswith("localize."):
            return True
        if ev.kind == "error" and name == "localize.start":
            self.say("robot_error", error=True, message=ev.data["message"])
            return True
        return False

    def _on_tick(self, result) -> None:
        if result == "no_lidar":
            self.available, self.problem = False, NO_LIDAR
            self.say("no_lidar")
        elif isinstance(result, str):
            self.problem = result.split(":", 1)[1]
        else:
            self.available, self.problem, self.shot = True, "", result
            self.version += 1
            self.on_shot(result.scan, result.estimate)
            est = result.estimate
            if not self.driving:  # only a robot that drives is stopped
                self.watch.reset()
            elif self.watch.turn(est):
                self.link.call("stop", lambda c: c.stop())
                self.say("robot_lost", error=True, why=lost_text(est))

    def update(self, doc, telemetry: dict) -> None:
        state = telemetry.get("status", {}).get("state") if telemetry else None
        self.driving = state == "driving"
        self.refresh(doc)

    def handle(self, event: pygame.event.Event, view, cell_size: float) -> bool:
        """P arms the pose estimate; the drag that follows gives its place and heading."""
        if event.type == pygame.KEYDOWN and event.key == pygame.K_p and self.loc is not None:
            self.arming = True
            self.say("pose_estimate_armed")
            return True
        if event.type == pygame.KEYDOWN and event.key == pygame.K_g and self.loc is not None:
            self.start_global()
            return True
        if not self.arming:
            return False
        if event.type == pygame.MOUSEBUTTONDOWN and event.button == 1 and view.area.collidepoint(event.pos):
            self.drag = (event.pos, event.pos)
            return True
        if event.type == pygame.MOUSEMOTION and self.drag is not None:
            self.drag = (self.drag[0], event.pos)
            return True
        if event.type == pygame.MOUSEBUTTONUP and event.button == 1 and self.drag is not None:
            (x0, y0), (x1, y1) = self.drag
            self.drag, self.arming = None, False
            theta = math.atan2(y1 - y0, x1 - x0) if (x1, y1) != (x0, y0) else 0.0
            mx, my = (x0 - view.ox) / view.scale * cell_size, (y0 - view.oy) / view.scale * cell_size
            self.set_pose(mx, my, theta)
            return True
        return False

    # -- drawing --------------------------------------------------------------------------
    def status_words(self) -> str:
        """localized / uncertain / lost with the spread, for the robot panel."""
        if self.available is False:
            return "no lidar"
        if self.shot is None:
            return self.problem or ""
        e = self.shot.estimate
        return f"{e.status} ±{e.sd_xy * 100:.1f} cm"

    def draw(self, surface: pygame.Surface, view, cell_size: float, true_pose=None) -> None:
        s = view.scale / cell_size  # pixels a metre
        at = lambda x, y: (view.ox + x * s, view.oy + y * s)  # noqa: E731
        if self.shot is not None:
            for x, y in self.shot.particles:
                surface.fill(C.PARTICLE, (*at(x, y), 3, 3))
            for x, y in self.shot.points:
                pygame.draw.circle(surface, C.SCAN, at(x, y), 2)
            e = self.shot.estimate
            cx, cy = at(e.x, e.y)
            pygame.draw.circle(surface, C.PARTICLE, (cx, cy), max(3.0, 2 * e.sd_xy * s), 1)
            r = max(6.0, 0.1 * s)
            tip = (cx + r * math.cos(e.theta), cy + r * math.sin(e.theta))
            pygame.draw.line(surface, C.PARTICLE, (cx, cy), tip, 2)
        if true_pose is not None:
            cx, cy = at(true_pose[0], true_pose[1])
            r = max(4.0, 0.05 * s)
            pygame.draw.circle(surface, C.TRUE_POSE, (cx, cy), r, 1)
            pygame.draw.line(surface, C.TRUE_POSE, (cx, cy),
                             (cx + r * math.cos(true_pose[2]), cy + r * math.sin(true_pose[2])), 1)
        if self.drag is not None:
            pygame.draw.line(surface, C.PARTICLE, self.drag[0], self.drag[1], 3)
            pygame.draw.circle(surface, C.PARTICLE, self.drag[0], 6, 2)
