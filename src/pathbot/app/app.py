"""The simulator window: map view on the left, panel on the right, status line at the bottom."""

from __future__ import annotations

import gc
import math
import os
import statistics
import sys
import time
from pathlib import Path

import pygame
import pygame_gui

from ..link import HeldDrive, LinkWorker
from ..maps import MapError
from ..maps.loader import load_any, save_any
from ..maps.mapfile import MapDoc
from ..planning import (
    Grid,
    PlanOptions,
    PlanResult,
)
from ..sim import DiscRobot
from . import colors as C
from .animation import SearchAnimation
from .editing import EditMixin
from .exploring import ExploreMode
from .finder import RobotFinder
from .history import History
from .input import InputMixin
from .lang import choose, tr, translation_paths, ui
from .legend import draw_legend
from .localization import Localization
from .panel import PANEL_W, TURN_SPEED, Panel
from .plan_worker import PlanWorker
from .recording import SessionControls
from .replanning import PlanningMixin
from .robot_link import RobotLinkMixin
from .robot_tools import RobotTools
from .saving import FileDialogs
from .status_line import STATUS_H, StatusLine, cursor_text, status_rect
from .terrain import TerrainBrush
from .view import MapView

SIZE = (1280, 800)
MIN_SIZE = (960, 600)  # fits a 1366x768 laptop screen with room for the title bar
THEME = {  # the emergency stop is big and red
    "#estop": {"colours": {"normal_bg": "#b3261e", "hovered_bg": "#d93025", "active_bg": "#7f1d1d",
                           "normal_text": "#ffffff", "hovered_text": "#ffffff"}},
    "#faults": {"misc": {"expand_direction": "up"}},  # the panel's last row: its list opens upwards
}
IDLE_FPS = 20          # the loop's rate while nothing changes (events still answered at once)
IDLE_REDRAW_S = 0.5    # and a redraw this often all the same


class App(InputMixin, PlanningMixin, EditMixin, RobotLinkMixin):
    """The whole program; ``frame()`` runs one iteration of the loop (tests call it directly)."""

    def __init__(self, map_path: str | None, save_on_close: bool = False, fps: int = 60,
                 robot_address: tuple[str, int] | None = None, key: bytes | None = None,
                 ask_on_close: bool = True, lang: str | None = None, record: str | None = None,
                 gif: str | None = None, gif_settings=None) -> None:
        pygame.display.init()
        pygame.font.init()
        pygame.display.set_caption("pathbot")
        self.size = SIZE
        self.screen = pygame.display.set_mode(SIZE, pygame.RESIZABLE)
        self.clock = pygame.time.Clock()
        self.fps = fps
        self.lang = choose(lang)
        self.manager = pygame_gui.UIManager(SIZE, starting_language=self.lang,
                                            translation_directory_paths=translation_paths())
        self.manager.get_theme().load_theme(THEME)
        self.view = MapView(pygame.Rect(0, 0, SIZE[0] - PANEL_W, SIZE[1] - STATUS_H))
        self.font = pygame.font.Font(None, 22)
        self.small_font = pygame.font.Font(None, 18)
        self.status_line = StatusLine(lambda text, error: self.session.recording.on_status(text, error))
        self.session = SessionControls(record, gif, gif_settings, self.set_status)
        self.robot_seen: tuple[str, str] | None = None  # the robot's last mode and state
        self.save_on_close = save_on_close  # --autosave: save on close without asking
        self.ask_on_close = ask_on_close    # ask Save / Discard / Cancel when edits are unsaved
        self.history = History()
        self.files = FileDialogs(  # Save as, Open, and the question on close
            self.manager, lambda: self.screen, self.set_status, self.save, self.open_map,
            self.quit, lambda: setattr(self, "save_on_close", False))
        self._title = ""
        self.follow = False       # C: the view keeps the robot in its centre
        self.was_simulating = False
        self.running = True
        self.frame_times: list[float] = []
        self.clock_s = 0.0  # the sum of the frames' dt: a GIF's clock
        self.busy = True    # the last frame changed something: the next one runs at full rate
        self._scene: tuple = ()
        self._drawn_at = 0.0
        self.result: PlanResult | None = None
        self.waypoints: list[tuple[int, int]] = []
        self.inflated: list[tuple[int, int]] = []
        self.edit_mode = True   # drag draws walls at once, as in PathFinding.js; E toggles view
        self.placing: str | None = None     # "start" or "goal" after a Set button
        self.dragging: str | None = None    # "start", "goal", "paint", "erase" or "pan"
        self.last_cell: tuple[int, int] | None = None
        self.dirty_map = False
        self.option_warning: tuple[str, dict] | None = None
        self.link = LinkWorker()
        self.planner = PlanWorker()  # plans off the frame loop
        self.link_state = "not connected"  # or connecting, connected, lost
        self.telemetry: dict = {}
        self.reported_trail: list[tuple[float, float]] = []
        self.sent_path: list[tuple[int, int]] = []  # the waypoints the robot was given
        self.held = HeldDrive()
        self.turn_speed = TURN_SPEED[0]  # rad/s of the wheels in an A/D turn
        self.finder = RobotFinder(self.manager)
        self.doc = self._load(map_path)
        self.panel = Panel(self.manager, pygame.Rect(SIZE[0] - PANEL_W, 0, PANEL_W, SIZE[1]),
                           self.doc.options)
        self.tools = RobotTools(self.manager, self.link, self.panel, self.set_status,  # Tuning, Plots, Faults
                                resync_world=lambda: setattr(self, "world_sent", None))
        self.explore = ExploreMode(self.panel, self.view, self.set_status,  # Explore
                                   lambda: self._rebuild(), self._explore_started)
        self.animation = SearchAnimation(  # Animate
            self.panel, self.view, self.set_status,
            lambda: self.view.rebuild(self.doc.grid, self.inflated, [], []),
            lambda: self._rebuild(), lambda: self._update_readout())
        self.localization = Localization(  # the lidar and its localizer
            self.link, self.set_status, lambda scan, est: self.session.recording.on_localized(scan, est))
        self.terrain = TerrainBrush()  # walls, or a cost level (keys 0-9)
        self.generated = 0  # Generate's seed: a new map each press
        self.extra_goals: list[tuple[int, int]] = []  # Shift+click adds goals beside the map's
        self.link_key = key  # from --key-file or $PATHBOT_KEY_FILE; the Key field overrides it
        if robot_address:
            self.panel.host.set_text(robot_address[0])
            self.panel.port.set_text(str(robot_address[1]))
        self.robot = DiscRobot()
        self.session.build(self.manager, status_rect(self.size))
        self.status_line.build(self.manager, self.size)
        self._apply_doc()
        if record:
            self.toggle_record()
        if gif:
            self.toggle_gif()

    # -- map documents ----------------------------------------------------------------------
    def _load(self, path: str | None) -> MapDoc:
        """The map at ``path``; a file that cannot be read gives a blank map (never saved over
        it) and ``load_error``, which the status line keeps until the user acts."""
        self.load_error: MapError | None = None
        if path:
            try:
                return load_any(path)
            except MapError as e:
                self.load_error = e
                self.set_status("load_failed", error=True, why=e)
        return MapDoc(grid=Grid(35, 35), start=(1, 1), goal=(33, 33))

    def _apply_doc(self) -> None:
        d = self.doc
        self.robot.gain = d.robot.speed
        self.robot.max_speed = d.robot.max_speed / d.cell_size
        self.robot.tolerance = d.robot.tolerance
        self.clear_plan()
        self.view.fit(d.grid)
        self.history.mark_saved(d)
        self._title = ""
        settle_memory()

    def reset_for_new_map(self, options: PlanOptions | None = None) -> None:
        """Another map (Open, New): the last one's robot trail and sent path go; Open also
        shows the opened map's planner options in the panel."""
        self.reported_trail = []
        self.sent_path = []
        self.extra_goals = []
        if options is not None:
            self.rebuild_panel(options)

    def rebuild_panel(self, options: PlanOptions) -> None:
        """The panel again, for other planner options; the robot fields keep what they hold."""
        old = self.panel
        keep = [(name, getattr(old, name).get_text()) for name in ("host", "port", "key", "new_w", "new_h")]
        old.c.kill()
        self.panel = Panel(self.manager, old.rect, options)
        self.tools.panel = self.animation.panel = self.explore.panel = self.panel
        for name, text in keep:
            getattr(self.panel, name).set_text(text)
        self.animation.on = False

    def save(self, path: Path | None = None) -> bool:
        """Save the map where it came from, or to ``path`` (Save as); False on failure,
        with the reason in the status line (the edits stay)."""
        target = path or self.doc.path
        if target is None:
            self.set_status("no_file", error=True)
            return False
        self.doc.options = self.options()
        try:
            save_any(self.doc, target)
        except (OSError, MapError) as e:
            self.set_status("save_failed", error=True, why=e)
            return False
        self.doc.path = Path(target)
        self.dirty_map = False
        self.history.mark_saved(self.doc)
        self.set_status("saved", path=target)
        return True

    def quit(self) -> None:
        self.running = False

    def unsaved(self) -> bool:
        return self.dirty_map

    def update_title(self) -> None:
        d = self.doc
        name = d.path.name if d.path else tr("title.new_map")
        title = tr("title.window", name=name, mark=" *" if self.unsaved() else "")
        if title != self._title:
            self._title = title
            pygame.display.set_caption(title)

    def open_map(self, path: str) -> None:
        """Open ``path`` in place of this map (not over unsaved edits)."""
        if self.unsaved():
            self.set_status("open_unsaved", error=True)
            return
        try:
            doc = load_any(path)
        except MapError as e:
            self.set_status("open_failed", error=True, why=e)
            return
        self.doc = doc
        self.history.clear()
        self.dirty_map = False
        self.load_error = None
        self._apply_doc()
        self.reset_for_new_map(doc.options)
        self.find_path()  # the new map's plan, at once
        self.set_status("opened", path=path)

    def request_close(self) -> None:
        """The window's close button: ask first if there are unsaved edits (with --autosave
        they are saved on close without asking)."""
        if not self.unsaved() or not self.ask_on_close or self.save_on_close:
            self.running = False
            return
        self.files.ask_before_close(self.doc.path)

    def resize(self, w: int, h: int) -> None:
        """The window was resized: map view, panel and status line follow (not below MIN_SIZE)."""
        w, h = max(MIN_SIZE[0], w), max(MIN_SIZE[1], h)
        if (w, h) == self.size:
            return
        self.size = (w, h)
        self.screen = pygame.display.set_mode(self.size, pygame.RESIZABLE)
        self.manager.set_window_resolution(self.size)
        self.view.area = pygame.Rect(0, 0, w - PANEL_W, h - STATUS_H)
        self.view.fit(self.doc.grid)
        self.panel.resize(pygame.Rect(w - PANEL_W, 0, PANEL_W, h))
        self.session.place(status_rect(self.size))
        self.status_line.place(self.size)

    def undo(self) -> None:
        if self.history.undo(self.doc):
            self._after_history("undone")
        else:
            self.set_status("nothing_to_undo")

    def redo(self) -> None:
        if self.history.redo(self.doc):
            self._after_history("redone")
        else:
            self.set_status("nothing_to_redo")

    def _after_history(self, what: str) -> None:
        """After undo or redo: unsaved only if the map differs from the one last saved (or
        opened), and re-planned at once, so the path never goes missing."""
        self.dirty_map = self.history.differs_from_saved(self.doc)
        if self.doc.grid.width * self.doc.grid.height != self.view_cells():
            self.view.fit(self.doc.grid)
        if self.doc.start and self.doc.goal and self.result is not None:
            self.request_plan()
        else:
            self.clear_plan()
        self.set_status(what)

    def view_cells(self) -> int:
        img = self.view.image
        return img.get_width() * img.get_height() if img is not None else 0

    # -- status -----------------------------------------------------------------------------
    def set_status(self, name: str, /, error: bool = False, **values: object) -> None:
        """The status line's message ``status.<name>`` (StatusLine.set)."""
        self.status_line.set(name, error, **values)

    @property
    def status(self) -> str:
        """The status line's message in the window's language."""
        return self.status_line.text

    @property
    def status_error(self) -> bool:
        return self.status_line.error

    def cursor_text(self) -> str:
        return cursor_text(self.view, self.doc)

    @property
    def explorer(self):
        """The exploring robot while Explore mode is on (ExploreMode's), else None."""
        return self.explore.explorer

    def _explore_started(self, explorer) -> None:
        self.robot.running = False  # the disc's own run ends: the explorer drives
        self.session.recording.on_explore_start(explorer, self.doc.cell_size)

    # -- the loop -----------------------------------------------------------------------------
    def run(self, frames: int | None = None) -> None:
        n = 0
        while self.running and (frames is None or n < frames):
            self.frame()
            n += 1

    def frame(self, dt: float | None = None) -> None:
        """One frame: events, update, draw. dt defaults to the real frame time. With nothing
        changing, nothing is drawn (a redraw twice a second) and the loop slows to IDLE_FPS."""
        real = self.clock.tick(self.fps if self.busy else IDLE_FPS) / 1000.0
        t0 = time.perf_counter()
        dt = real if dt is None else dt
        events = pygame.event.get()
        for event in events:
            self.handle(event)
        self.manager.update(dt)
        self.panel.settle()
        self.update(dt)
        self.update_title()
        scene = self.scene()
        now = time.monotonic()
        self.busy = bool(events) or scene != self._scene or self.moving()
        if self.busy or now - self._drawn_at >= IDLE_REDRAW_S:
            self.draw()
            self.clock_s += dt
            self.session.after_draw(self.screen, self.view.area, self.clock_s)
            pygame.display.flip()
            self._drawn_at, self._scene = now, scene
        self.frame_times.append(time.perf_counter() - t0)

    def moving(self) -> bool:
        """Something changes by itself from frame to frame: draw every frame."""
        e = self.explorer
        return (self.robot.running or self.animation.playing or (e is not None and not e.done)
                or self.dragging is not None or self.held.cmd is not None
                or self.session.gif is not None or self.planner.pending or self.typing()
                or self.files.open)

    def scene(self) -> tuple:
        """What the picture depends on that can change without an event: a new status,
        plan, telemetry, view, legend or cursor cell means a redraw."""
        v = self.view
        return (self.status_line.key, self.status_line.error, id(self.result), id(self.telemetry),
                len(self.reported_trail), v.ox, v.oy, v.scale, id(v.image), v.dirty,
                self.localization.version, self.localization.drag,
                self.status_line.show_legend, self.cursor_text(), self.link_state, self.size)

    def frame_stats(self) -> tuple[float, float]:
        """Median and 95th percentile of the frame work time, in ms (first frames skipped)."""
        ts = sorted(self.frame_times[5:] or self.frame_times)
        if not ts:
            return 0.0, 0.0
        return statistics.median(ts) * 1000, ts[min(len(ts) - 1, int(0.95 * len(ts)))] * 1000

    def update(self, dt: float) -> None:
        done = self.planner.take()  # a plan the worker finished since the last frame
        if done is not None:
            self._install(done)
        self.robot.step(dt * self.panel.time_scale_value())
        if self.follow:
            self.follow_robot()
        self.animation.update(dt)
        if self.was_simulating and self.robot.arrived:
            self.set_status("arrived", cells=f"{self.robot.distance:.1f}")
        self.was_simulating = self.robot.running
        self.explore.update(dt)
        rec = self.session.recording
        for ev in self.link.events():
            if self.localization.on_link_event(ev):
                continue
            if ev.kind == "telemetry":
                rec.on_telemetry(ev.data)
            elif ev.kind == "done" and ev.data["name"] == "send path":
                rec.on_sent(ev.data["result"])
            self.on_link_event(ev)
        if self.dragging is None:
            self.sync_world()
            rec.on_map(self.doc)
        rec.on_disc(self.robot, self.doc.cell_size)
        found = self.finder.update()
        if found:
            name, values = found
            self.set_status(name, error=name in ("none_found", "search_failed"), **values)
        again = self.held.due(time.monotonic())
        if again:
            self.send_drive(again)
        self.light_drive_buttons()
        self.tools.update()
        self.localization.update(self.doc, self.telemetry)

    def follow_robot(self) -> None:
        """Centre the view on the robot: its reported pose when connected, else the disc."""
        t = self.telemetry
        if t and self.pose_reported():
            x, y = t["x"] / self.doc.cell_size, t["y"] / self.doc.cell_size
        elif self.explorer is not None:
            x, y = self.explorer.pos[0] + 0.5, self.explorer.pos[1] + 0.5
        elif self.robot.waypoints:
            x, y = self.robot.x, self.robot.y
        else:
            return
        v = self.view
        ox, oy = v.area.centerx - x * v.scale, v.area.centery - y * v.scale
        if abs(ox - v.ox) > 0.5 or abs(oy - v.oy) > 0.5:
            v.pan(ox - v.ox, oy - v.oy)

    def close(self) -> bool:
        """Save if --autosave (never otherwise), stop the robot link and leave pygame; False
        if an autosave failed (the status and stderr say why)."""
        ok = True
        edited = self.dirty_map or self.options() != self.doc.options
        if self.save_on_close and self.doc.path is not None and edited:
            ok = self.save()
            if not ok:
                print(f"error: {self.status}", file=sys.stderr)
        if self.link.connected:
            self.link.call("stop", lambda c: c.stop())
            time.sleep(0.05)
        self.link.close()
        self.planner.close()
        self.session.close(self.link)
        pygame.quit()
        return ok

    # -- session log and GIF ------------------------------------------------------------------
    def toggle_record(self) -> None:
        self.session.toggle_record(self.link, self.doc)
        self.session.show_state()

    def toggle_gif(self) -> None:
        self.session.toggle_gif()
        self.session.show_state()

    # -- simulation -------------------------------------------------------------------------
    def start_simulation(self) -> None:
        if not self.robot_plan():
            return
        if self.robot.arrived or not self.robot.trail:
            self.robot.load(self.waypoints)
        self.robot.running = True
        self.set_status("simulating")
        self.show_pause()

    def pause_simulation(self) -> None:
        """Pause, or resume a paused drive (the button says which it will do)."""
        self.robot.running = not self.robot.running and not self.robot.arrived
        self.set_status("simulating" if self.robot.running else "paused")
        self.show_pause()

    def show_pause(self) -> None:
        paused = not self.robot.running and not self.robot.arrived and len(self.robot.trail) > 1
        self.panel.sim_pause.set_text(ui("panel.resume" if paused else "panel.pause"))

    def reset_simulation(self) -> None:
        self.robot.load(self.waypoints or ([self.doc.start] if self.doc.start else []))
        self.set_status("sim_reset")
        self.show_pause()

    # -- drawing ------------------------------------------------------------------------------
    def draw(self) -> None:
        self.screen.fill(C.BACKGROUND, self.panel.rect)  # labels draw on a transparent background
        self.view.draw(self.screen)
        clip = self.screen.get_clip()
        self.screen.set_clip(self.view.area)
        s = self.view.scale
        if len(self.waypoints) > 1 and self.panel.show_path.get_state() and self.explorer is None:
            pts = [self.view.to_screen(x + 0.5, y + 0.5) for x, y in self.waypoints]
            pygame.draw.lines(self.screen, C.WAYPOINT, False, pts, max(1, int(s / 6)))
            for p in pts:
                pygame.draw.circle(self.screen, C.WAYPOINT, p, max(2, s / 5))
        if self.explorer is not None:
            self.explore.draw(self.screen)
        elif len(self.robot.trail) > 1:
            pts = [self.view.to_screen(x, y) for x, y in self.robot.trail]
            pygame.draw.lines(self.screen, C.TRAIL, False, pts, max(1, int(s / 8)))
        if self.robot.waypoints and self.explorer is None:
            centre = self.view.to_screen(self.robot.x, self.robot.y)
            radius = max(3.0, (self.doc.robot.radius / self.doc.cell_size or 0.4) * s)
            pygame.draw.circle(self.screen, C.ROBOT, centre, radius)
            pygame.draw.circle(self.screen, C.ROBOT_EDGE, centre, radius, 1)
            heading = self.robot.heading()
            tip = (centre[0] + radius * math.cos(heading), centre[1] + radius * math.sin(heading))
            pygame.draw.line(self.screen, C.ROBOT_EDGE, centre, tip, 2)
        for which, color in (("start", C.START), ("goal", C.GOAL)):  # above the disc
            cell = getattr(self.doc, which)
            if cell:
                self.view.mark(self.screen, cell, color)
        for cell in self.extra_goals:  # Shift+click: more goals, the nearest is planned to
            self.view.mark(self.screen, cell, C.GOAL)
        if self.telemetry and self.pose_reported():
            if len(self.reported_trail) > 1:
                pts = [self.view.to_screen(x, y) for x, y in self.reported_trail]
                pygame.draw.lines(self.screen, C.REPORTED_TRAIL, False, pts, max(1, int(s / 8)))
            t = self.telemetry
            cx, cy = self.view.to_screen(t["x"] / self.doc.cell_size, t["y"] / self.doc.cell_size)
            r = max(4.0, 0.4 * s)
            pygame.draw.circle(self.screen, C.REPORTED, (cx, cy), r, 2)
            pygame.draw.line(self.screen, C.REPORTED, (cx, cy),
                             (cx + r * math.cos(t["theta"]), cy + r * math.sin(t["theta"])), 2)
        self.localization.draw(self.screen, self.view, self.doc.cell_size,
                               self.telemetry.get("true") if self.telemetry else None)
        self.draw_contact()
        if self.status_line.show_legend:
            draw_legend(self.screen, self.small_font, self.view.area)
        self.screen.set_clip(clip)
        self.draw_robot_lights()
        mode = "explore" if self.explorer is not None else "edit" if self.edit_mode else "view"
        self.status_line.draw(self.screen, self.size, self.font, self.small_font, mode, self.cursor_text())
        self.manager.draw_ui(self.screen)

    def screenshot(self, path: str) -> None:
        pygame.image.save(self.screen, path)


def settle_memory() -> None:
    """After the window is built or a map is loaded: collect once, then keep what lives on
    (widgets, fonts, the map) out of later collections, which then never pause a frame for
    it (a full collection of the window took 7 ms on the largest bundled map; frozen, none)."""
    gc.unfreeze()
    gc.collect()
    gc.freeze()


def run_app(map_path: str | None, headless: bool = False, do_plan: bool = False,
            simulate: bool = False, frames: int | None = None, screenshot: str | None = None,
            frame_stats: bool = False, autosave: bool = False, ask: bool = True,
            robot_address: tuple[str, int] | None = None, connect: bool = False,
            key: bytes | None = None, explore=None, untitled: bool = False,
            lang: str | None = None, record: str | None = None, gif: str | None = None,
            gif_settings=None) -> int:
    """Entry point of ``pathbot sim``."""
    if headless:
        os.environ["SDL_VIDEODRIVER"] = "dummy"
        os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    try:
        app = App(map_path, save_on_close=autosave, robot_address=robot_address, key=key,
                  ask_on_close=ask, lang=lang, record=record, gif=gif, gif_settings=gif_settings)
        if untitled:  # the bundled map: a copy to edit, saved only with Save as
            app.doc.path = None
    except pygame.error as e:
        print(f"error: cannot open a window ({e}); without a display use --headless "
              "or run under xvfb-run", file=sys.stderr)
        return 2
    if not headless and pygame.display.get_driver() in ("offscreen", "dummy"):
        print("note: no display: the window runs but cannot be seen (SDL chose its "
              f"'{pygame.display.get_driver()}' driver). Run it on a desktop, or under Xvfb "
              "(xvfb-run -s '-screen 0 1400x900x24' make run) and look with a VNC viewer or "
              "`import -window root shot.png`", file=sys.stderr)
    try:
        if connect:
            app.toggle_connect()
        if explore is not None:
            app.explore.start(app.doc, *explore)
        if app.load_error is not None:
            print(f"error: {app.status}", file=sys.stderr)  # and the window says it too
        elif app.doc.start is not None and app.doc.goal is not None and explore is None:
            app.find_path()  # plan at start-up
        if simulate:
            app.start_simulation()
        if headless and frames is None:
            frames = 1
        app.run(frames)
        if screenshot:
            Path(screenshot).parent.mkdir(parents=True, exist_ok=True)
            app.screenshot(screenshot)
        if frame_stats:
            med, p95 = app.frame_stats()
            print(f"frames {len(app.frame_times)}  median {med:.2f} ms  p95 {p95:.2f} ms")
        if app.result is not None and app.result.found:
            print(f"plan: {app.result.summary(app.doc.cell_size)}")
        if simulate:
            print(f"robot: {'arrived' if app.robot.arrived else 'driving'} at "
                  f"{app.robot.x:.2f},{app.robot.y:.2f} cells")
        print(f"status: {app.status}")
    finally:
        recording = app.session.recording.rec
        saved = app.close()
        if recording is not None:
            print(f"recorded {recording.lines} events to {recording.path}")
        if "gif_written" in app.status_line.log or "gif_failed" in app.status_line.log:
            print(f"gif: {app.status}")
    return 0 if saved else 1
