"""The simulator window: map view on the left, panel on the right, status line at the bottom.
``App`` holds the components, wires them together and runs the frame loop."""

from __future__ import annotations

import gc
import sys
import time
from pathlib import Path

import pygame
import pygame_gui

from ..link import LinkWorker
from ..sim import DiscRobot
from .animation import SearchAnimation
from .document import Document
from .editing import Editor
from .exploring import ExploreMode
from .finder import RobotFinder
from .follow import Follow
from .input import Input
from .lang import choose, translation_paths
from .localization import Localization
from .pacing import FramePacer, use_native_framebuffer
from .panel import PANEL_W, Panel
from .recording import SessionControls
from .replanning import PlannerPanel
from .robot_link import RobotPanel
from .robot_tools import RobotTools
from .saving import FileDialogs
from .scene import Scene
from .simulation import DiscDrive
from .status_line import STATUS_H, StatusLine, cursor_text, status_rect
from .view import MapView

SIZE = (1280, 800)
MIN_SIZE = (960, 600)  # fits a 1366x768 laptop screen with room for the title bar
THEME = {  # the emergency stop is big and red
    "#estop": {"colours": {"normal_bg": "#b3261e", "hovered_bg": "#d93025", "active_bg": "#7f1d1d",
                           "normal_text": "#ffffff", "hovered_text": "#ffffff"}},
    "#faults": {"misc": {"expand_direction": "up"}},  # the panel's last row: its list opens upwards
}


class App:
    """The whole program; ``frame()`` runs one iteration of the loop (tests call it directly).
    Each part of the window is a component that owns its state; App builds them with the
    collaborators they need and runs the loop."""

    def __init__(self, map_path: str | None, save_on_close: bool = False, fps: int = 60,
                 robot_address: tuple[str, int] | None = None, key: bytes | None = None,
                 ask_on_close: bool = True, lang: str | None = None, record: str | None = None,
                 gif: str | None = None, gif_settings=None) -> None:
        use_native_framebuffer()
        pygame.display.init()
        pygame.font.init()
        pygame.display.set_caption("pathbot")
        self.size = SIZE
        self.screen = pygame.display.set_mode(SIZE, pygame.RESIZABLE)
        self.pacer = FramePacer(fps)
        self.lang = choose(lang)
        self.manager = pygame_gui.UIManager(SIZE, starting_language=self.lang,
                                            translation_directory_paths=translation_paths())
        self.manager.get_theme().load_theme(THEME)
        self.view = MapView(pygame.Rect(0, 0, SIZE[0] - PANEL_W, SIZE[1] - STATUS_H))
        self.font = pygame.font.Font(None, 22)
        self.small_font = pygame.font.Font(None, 18)
        say = self.set_status
        self.status_line = StatusLine(lambda text, error: self.session.recording.on_status(text, error))
        self.session = SessionControls(record, gif, gif_settings, say)
        self.save_on_close = save_on_close  # --autosave: save on close without asking
        self.ask_on_close = ask_on_close    # ask Save / Discard / Cancel when edits are unsaved
        self._title = ""
        self.running = True
        self.closed = False
        self.link = LinkWorker()
        self.robot = DiscRobot()
        self.finder = RobotFinder(self.manager)
        self.document = Document(map_path, say, self._opened)
        self.panel = Panel(self.manager, pygame.Rect(SIZE[0] - PANEL_W, 0, PANEL_W, SIZE[1]),
                           self.document.doc.options)
        self.files = FileDialogs(  # Save as, Open, and the question on close
            self.manager, lambda: self.screen, say, self.save, self.document.open,
            self.quit, lambda: setattr(self, "save_on_close", False))
        self.tools = RobotTools(self.manager, self.link, self.panel, say,  # Tuning, Plots, Faults
                                resync_world=lambda: self.robot_panel.resync())
        self.explore = ExploreMode(self.panel, self.view, say,  # Explore
                                   lambda: self.plans.rebuild(), self._explore_started)
        self.animation = SearchAnimation(  # Animate
            self.panel, self.view, say,
            lambda: self.view.rebuild(self.document.doc.grid, self.plans.inflated, [], []),
            lambda: self.plans.rebuild(), lambda: self.plans.update_readout())
        self.localization = Localization(  # the lidar and its localizer
            self.link, say, lambda scan, est: self.session.recording.on_localized(scan, est))
        self.plans = PlannerPanel(  # options, plans, readout
            self.panel, self.document, self.view, self.robot, self.animation, self.explore, say,
            lambda *plan: self.session.recording.on_plan(*plan), lambda: self.editor.extra_goals,
            lambda: self.editor.dragging is not None)
        self.editor = Editor(self.document, self.view, self.plans, self.explore, self.robot,
                             self.panel, say, self.forget_map)
        self.robot_panel = RobotPanel(self.link, self.panel, self.document, self.plans,
                                      self.localization, self.tools, self.robot, self.finder, say, key)
        self.drive = DiscDrive(self.robot, self.plans, self.panel, self.document, say)
        self.follow = Follow(self.view, self.document, self.robot_panel, self.explore, self.robot, say)
        self.input = Input(self)
        self.scene = Scene(self)
        if robot_address:
            self.panel.host.set_text(robot_address[0])
            self.panel.port.set_text(str(robot_address[1]))
        self.session.build(self.manager, status_rect(self.size))
        self.status_line.build(self.manager, self.size)
        self._apply_doc()
        self.plans.show_options()
        if record:
            self.session.toggle_record(self.link, self.document.doc)
        if gif:
            self.session.toggle_gif()

    # -- the map document -------------------------------------------------------------------
    def _apply_doc(self) -> None:
        """The document's map is shown: the disc's gains, no plan, the view fitted."""
        d = self.document.doc
        self.robot.gain = d.robot.speed
        self.robot.max_speed = d.robot.max_speed / d.cell_size
        self.robot.tolerance = d.robot.tolerance
        self.plans.clear_plan()
        self.view.fit(d.grid)
        self.document.history.mark_saved(d)
        self._title = ""
        settle_memory()

    def _opened(self) -> None:
        """Open put another map in place: shown, with its planner options, and planned."""
        self._apply_doc()
        self.forget_map()
        self.panel.rebuild(self.document.doc.options)
        self.plans.show_options()
        self.animation.on = False
        self.plans.open_plan()  # the new map's plan, at once

    def forget_map(self) -> None:
        """Another map (Open, New): the last one's robot trail, sent path and goals go."""
        self.robot_panel.forget()
        self.editor.extra_goals = []

    def save(self, path: Path | None = None) -> bool:
        """Save the map (to ``path`` for Save as), with the panel's planner options."""
        return self.document.save(self.plans.options(), path)

    def quit(self) -> None:
        self.running = False

    def update_title(self) -> None:
        title = self.document.title()
        if title != self._title:
            self._title = title
            pygame.display.set_caption(title)

    def request_close(self) -> None:
        """The window's close button: ask first if there are unsaved edits (with --autosave
        they are saved on close without asking)."""
        if not self.document.unsaved() or not self.ask_on_close or self.save_on_close:
            self.running = False
            return
        self.files.ask_before_close(self.document.doc.path)

    def resize(self, w: int, h: int) -> None:
        """The window was resized: map view, panel and status line follow (not below MIN_SIZE)."""
        w, h = max(MIN_SIZE[0], w), max(MIN_SIZE[1], h)
        if (w, h) == self.size:
            return
        self.size = (w, h)
        self.screen = pygame.display.set_mode(self.size, pygame.RESIZABLE)
        self.manager.set_window_resolution(self.size)
        self.view.area = pygame.Rect(0, 0, w - PANEL_W, h - STATUS_H)
        self.view.fit(self.document.doc.grid)
        self.panel.resize(pygame.Rect(w - PANEL_W, 0, PANEL_W, h))
        self.session.place(status_rect(self.size))
        self.status_line.place(self.size)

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
        return cursor_text(self.view, self.document.doc)

    @property
    def explorer(self):
        """The exploring robot while Explore mode is on (ExploreMode's), else None."""
        return self.explore.explorer

    def _explore_started(self, explorer) -> None:
        self.robot.running = False  # the disc's own run ends: the explorer drives
        self.session.recording.on_explore_start(explorer, self.document.doc.cell_size)

    # -- the loop -----------------------------------------------------------------------------
    def run(self, frames: int | None = None) -> None:
        n = 0
        while self.running and (frames is None or n < frames):
            self.frame()
            n += 1

    def frame(self, dt: float | None = None) -> None:
        """One frame: events, update, draw. dt defaults to the real frame time. With nothing
        changing, nothing is drawn (a redraw twice a second) and the loop slows (FramePacer)."""
        real = self.pacer.tick()
        dt = real if dt is None else dt
        events = pygame.event.get()
        for event in events:
            self.input.handle(event)
        self.pacer.update_widgets(self.manager, dt, quiet=not events)
        self.panel.settle()
        self.update(dt)
        self.update_title()
        if self.pacer.due(bool(events) or self.moving(), self.scene.key()):
            self.draw()
            self.session.after_draw(self.screen, self.view.area, self.pacer.drawn(dt))
            pygame.display.flip()
        self.pacer.done()

    def moving(self) -> bool:
        """Something changes by itself from frame to frame: draw every frame."""
        e = self.explorer
        return (self.robot.running or self.animation.playing or (e is not None and not e.done)
                or self.editor.dragging is not None or self.robot_panel.held.cmd is not None
                or self.session.gif is not None or self.plans.worker.pending or self.input.typing()
                or self.files.open)

    def update(self, dt: float) -> None:
        self.plans.update()
        self.drive.update(dt)
        self.follow.update()
        self.animation.update(dt)
        self.explore.update(dt)
        rec, doc = self.session.recording, self.document.doc
        for ev in self.link.events():
            if self.localization.on_link_event(ev):
                continue
            if ev.kind == "telemetry":
                rec.on_telemetry(ev.data)
            elif ev.kind == "done" and ev.data["name"] == "send path":
                rec.on_sent(ev.data["result"])
            self.robot_panel.on_link_event(ev)
        still = self.editor.dragging is None
        self.robot_panel.update(sync=still)
        if still:
            rec.on_map(doc)
        rec.on_disc(self.robot, doc.cell_size)
        self.tools.update()
        self.localization.update(doc, self.robot_panel.telemetry)

    def close(self) -> bool:
        """Save if --autosave (never otherwise), stop the robot link and leave pygame; False
        if an autosave failed (the status and stderr say why)."""
        if self.closed:
            return True
        self.closed = True
        ok = True
        d = self.document
        edited = d.dirty or self.plans.options() != d.doc.options
        if self.save_on_close and d.doc.path is not None and edited:
            ok = self.save()
            if not ok:
                print(f"error: {self.status}", file=sys.stderr)
        if self.link.connected:
            self.link.call("stop", lambda c: c.stop())
            time.sleep(0.05)
        self.link.close()
        self.plans.worker.close()
        self.session.close(self.link)
        pygame.quit()
        return ok

    def draw(self) -> None:
        self.scene.draw(self.screen)

    def screenshot(self, path: str) -> None:
        pygame.image.save(self.screen, path)


def settle_memory() -> None:
    """After the window is built or a map is loaded: collect once, then keep what lives on
    (widgets, fonts, the map) out of later collections, which then never pause a frame for
    it (a full collection of the window took 7 ms on the largest bundled map; frozen, none)."""
    gc.unfreeze()
    gc.collect()
    gc.freeze()
