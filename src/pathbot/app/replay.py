"""``pathbot replay``: a session log in a window. A timeline slider, play/pause, speed and
step; the map, the plan, the trails and the reported and true poses as they were."""

from __future__ import annotations

import math
import os
import sys

import pygame
import pygame_gui
from pygame_gui.elements import UIButton, UIDropDownMenu, UIHorizontalSlider, UILabel

from ..planning import Grid
from ..session.events import map_grid
from ..session.timeline import Moment, Timeline
from . import colors as C
from .lang import choose, tr, translation_paths, ui
from .pacing import use_native_framebuffer
from .view import MapView

SIZE = (1100, 720)
INFO_W = 300
BAR_H = 44
THEME = {"#replay_speed": {"misc": {"expand_direction": "up"}},  # it sits at the bottom
         "#replay_info": {"misc": {"text_horiz_alignment": "left"}}}
SPEEDS = {"0.25x": 0.25, "0.5x": 0.5, "1x": 1.0, "2x": 2.0, "4x": 4.0, "8x": 8.0, "16x": 16.0}


class Replay:
    """The replay window; ``frame(dt)`` runs one iteration (tests and GIFs call it)."""

    def __init__(self, timeline: Timeline, speed: float = 1.0, lang: str | None = None) -> None:
        use_native_framebuffer()
        pygame.display.init()
        pygame.font.init()
        self.tl = timeline
        self.t, self.speed, self.playing, self.running = 0.0, speed, True, True
        self.screen = pygame.display.set_mode(SIZE)
        self.lang = choose(lang)
        self.manager = pygame_gui.UIManager(SIZE, starting_language=self.lang,
                                            translation_directory_paths=translation_paths())
        # after the manager: it loads the translations the title is read from
        pygame.display.set_caption(tr("replay.caption", name=timeline.session.path.name))
        self.manager.get_theme().load_theme(THEME)
        self.view = MapView(pygame.Rect(0, 0, SIZE[0] - INFO_W, SIZE[1] - BAR_H))
        self.font = pygame.font.Font(None, 20)
        self.clock = pygame.time.Clock()
        self._shown: tuple = (None, None, None)  # the map, plan and explore events drawn
        self._grid: Grid | None = None
        self._build_controls()
        self._slider_t = 0.0  # the value the slider was last given

    def _build_controls(self) -> None:
        y, m = SIZE[1] - BAR_H + 8, self.manager
        self.back = UIButton(pygame.Rect(8, y, 70, 28), ui("replay.back"), m)
        self.play = UIButton(pygame.Rect(82, y, 80, 28), ui("replay.pause"), m)
        self.step = UIButton(pygame.Rect(166, y, 70, 28), ui("replay.step"), m)
        end = max(self.tl.duration, 1e-3)
        self.slider = UIHorizontalSlider(pygame.Rect(244, y, SIZE[0] - INFO_W - 420, 28), 0.0,
                                         (0.0, end), m, click_increment=end / 100)
        self.clock_label = UILabel(pygame.Rect(SIZE[0] - INFO_W - 170, y, 100, 28), "", m)
        start = next((k for k, v in SPEEDS.items() if v == self.speed), "1x")
        self.speed_menu = UIDropDownMenu(list(SPEEDS), start,
                                         pygame.Rect(SIZE[0] - INFO_W - 66, y, 60, 28), m,
                                         object_id="#replay_speed")
        self.info = [UILabel(pygame.Rect(SIZE[0] - INFO_W + 8, 8 + 20 * i, INFO_W - 16, 20), "", m,
                             object_id="#replay_info") for i in range(30)]

    # -- control ------------------------------------------------------------------------
    def seek(self, t: float) -> None:
        self.t = min(max(t, 0.0), self.tl.duration)

    def step_event(self, direction: int) -> None:
        """To the next (or previous) event's time; playing stops."""
        self.playing = False
        times = self.tl.events_times()
        if direction > 0:
            self.seek(next((x for x in times if x > self.t + 1e-9), self.tl.duration))
        else:
            self.seek(next((x for x in reversed(times) if x < self.t - 1e-9), 0.0))

    def toggle_play(self) -> None:
        if not self.playing and self.t >= self.tl.duration:
            self.t = 0.0  # play again from the start
        self.playing = not self.playing

    def handle(self, event: pygame.event.Event) -> None:
        if event.type == pygame.QUIT:
            self.running = False
        self.manager.process_events(event)
        if event.type == pygame_gui.UI_BUTTON_PRESSED:
            actions = {self.play: self.toggle_play, self.step: lambda: self.step_event(1),
                       self.back: lambda: self.step_event(-1)}
            if event.ui_element in actions:
                actions[event.ui_element]()
        elif event.type == pygame_gui.UI_HORIZONTAL_SLIDER_MOVED and event.ui_element is self.slider:
            self.playing = False
            self.seek(float(self.slider.get_current_value()))
        elif event.type == pygame_gui.UI_DROP_DOWN_MENU_CHANGED and event.ui_element is self.speed_menu:
            self.speed = SPEEDS[event.text]
        elif event.type == pygame.KEYDOWN:
            keys = {pygame.K_SPACE: self.toggle_play, pygame.K_RIGHT: lambda: self.step_event(1),
                    pygame.K_LEFT: lambda: self.step_event(-1), pygame.K_ESCAPE: self._quit}
            if event.key in keys:
                keys[event.key]()

    def _quit(self) -> None:
        self.running = False

    def update(self, dt: float) -> None:
        if self.playing:
            self.seek(self.t + dt * self.speed)
            if self.t >= self.tl.duration:
                self.playing = False
        self.play.set_text(ui("replay.pause" if self.playing else "replay.play"))
        value = float(self.slider.get_current_value())
        if abs(value - self._slider_t) > 1e-9:  # the user moved it (dragged, or its arrows)
            self.playing = False
            self.seek(value)
        elif abs(value - self.t) > 1e-9:
            self.slider.set_current_value(self.t)
        self._slider_t = float(self.slider.get_current_value())

    def frame(self, dt: float | None = None) -> None:
        real = self.clock.tick(60) / 1000.0
        dt = real if dt is None else dt
        for event in pygame.event.get():
            self.handle(event)
        self.manager.update(dt)
        self.update(dt)
        self.draw()
        pygame.display.flip()

    def run(self) -> None:
        while self.running:
            self.frame()

    # -- drawing ------------------------------------------------------------------------
    def _layers(self, m: Moment) -> None:
        """Rebuild the map image when the map, the plan or the explored walls changed."""
        key = (id(m.map), id(m.plan), id(m.explore))
        if key == self._shown or m.map is None:
            return
        if id(m.map) != self._shown[0]:
            self._grid = map_grid(m.map)
            self.view.fit(self._grid)
        self._shown = key
        if m.explore is not None:
            known = [tuple(c) for e in self.tl.kind("explore") if e["t"] <= m.t for c in e["walls"] or []]
            path = [tuple(c) for c in m.explore.get("path") or []]
            self.view.rebuild_layers(self._grid, known, [], path)
            return
        plan = m.plan or {}
        self.view.rebuild(self._grid, [], [tuple(c) for c in plan.get("explored") or []],
                          [tuple(c) for c in plan.get("path") or []])

    def draw(self) -> None:
        m = self.tl.at(self.t)
        self.screen.fill(C.BACKGROUND)
        self._layers(m)
        self.view.draw(self.screen)
        if m.map is not None:
            self._draw_robot(m)
        else:
            self._text(ui("replay.no_map"), (12, 12))
        self._draw_info(m)
        self.clock_label.set_text(tr("replay.time", t=f"{self.t:.1f}", total=f"{self.tl.duration:.1f}"))
        self._text(f"t = {self.t:.2f} s", (self.view.area.x + 8, self.view.area.bottom - 22))
        self.manager.draw_ui(self.screen)

    def _line(self, m: Moment, pts, colour, width: int = 2) -> None:
        size = m.map["cell_size"]
        if len(pts) > 1:
            pygame.draw.lines(self.screen, colour, False,
                              [self.view.to_screen(x / size, y / size) for x, y in pts], width)

    def _disc(self, m: Moment, x: float, y: float, theta: float | None, colour,
              ring: bool = False) -> None:
        size, s = m.map["cell_size"], self.view.scale
        radius = max(4.0, (((m.map["robot"] or {}).get("radius") or 0.04) / size) * s)
        c = self.view.to_screen(x / size, y / size)
        pygame.draw.circle(self.screen, colour, c, radius, 2 if ring else 0)
        if not ring:
            pygame.draw.circle(self.screen, C.ROBOT_EDGE, c, radius, 1)
        if theta is not None:
            pygame.draw.line(self.screen, C.ROBOT_EDGE if not ring else colour, c,
                             (c[0] + radius * math.cos(theta), c[1] + radius * math.sin(theta)), 2)

    def _draw_robot(self, m: Moment) -> None:
        """The path sent (else the plan), markers, trails and poses; only with a map."""
        clip = self.screen.get_clip()
        self.screen.set_clip(self.view.area)
        line = m.sent["metres"] if m.sent else (m.plan or {}).get("metres") or []
        self._line(m, [tuple(p) for p in line], C.WAYPOINT, 2)
        for which, colour in (("start", C.START), ("goal", C.GOAL)):
            if m.map.get(which):
                self.view.mark(self.screen, tuple(m.map[which]), colour)
        self._line(m, m.disc, C.TRAIL)
        self._line(m, m.true, C.TRAIL)
        self._line(m, m.reported, C.REPORTED_TRAIL)
        if m.disc:
            d = self.tl.kind("disc")[len(m.disc) - 1]
            self._disc(m, d["x"], d["y"], d.get("theta"), C.ROBOT)
        if m.explore is not None:
            self._disc(m, m.explore["x"], m.explore["y"], None, C.ROBOT)
        tele = m.telemetry
        if tele and tele.get("true"):
            x, y, th = tele["true"][:3]
            self._disc(m, x, y, th, C.ROBOT)
        if tele and tele.get("x") is not None and tele.get("y") is not None:
            self._disc(m, tele["x"], tele["y"], tele.get("theta"), C.REPORTED, ring=True)
        self._draw_estimate(m)
        self.screen.set_clip(clip)

    def _draw_estimate(self, m: Moment) -> None:
        """The localizer's estimate (teal ring, its spread) and the last turn's returns from it."""
        e = m.estimate
        if e is None:
            return
        size = m.map["cell_size"]
        x, y, th = e["x"], e["y"], e["theta"]
        ranges = (m.scan or {}).get("ranges_mm") or []
        for i, mm in enumerate(ranges[:360]):
            if isinstance(mm, (int, float)) and 0 < mm < 20000:
                r, a = mm / 1000.0, th + math.radians(i)
                pygame.draw.circle(self.screen, C.SCAN, self.view.to_screen(
                    (x + r * math.cos(a)) / size, (y + r * math.sin(a)) / size), 2)
        c = self.view.to_screen(x / size, y / size)
        spread = float(e.get("sd_xy") or 0.0) * 2 / size * self.view.scale
        pygame.draw.circle(self.screen, C.PARTICLE, c, max(4.0, spread), 1)
        self._disc(m, x, y, th, C.PARTICLE, ring=True)

    def _draw_info(self, m: Moment) -> None:
        lines = [f"{self.tl.session.path.name}", f"tool {self.tl.session.header.get('tool', '?')}"]
        if m.plan:
            p = m.plan
            lines.append(f"plan {p.get('algorithm', '?')}: " + (
                f"{p.get('cost_m') or 0:.3f} m, {len(p['waypoints'])} waypoints" if p["found"]
                else f"no path ({p.get('reason')})"))
        t = m.telemetry
        if t:
            lines += [f"state {t.get('state')}  mode {t.get('mode')}",
                      f"pose {_f(t.get('x'))} {_f(t.get('y'))} {_f(t.get('theta'))}",
                      f"wheels L {_f(t.get('left'))} R {_f(t.get('right'))} rad/s",
                      f"setpoints L {_f(t.get('set_left'))} R {_f(t.get('set_right'))}",
                      f"battery {_f(t.get('battery'))} V  collisions {t.get('collisions')}"]
            if t.get("true"):
                lines.append("true pose " + " ".join(_f(v) for v in t["true"][:3]))
            if t.get("reason") not in (None, "none"):
                lines.append(f"reason {t.get('reason')}")
        if m.estimate:
            e = m.estimate
            lines.append(f"estimate {e.get('status')} ±{100 * float(e.get('sd_xy') or 0):.1f} cm, "
                         f"fit {100 * float(e.get('fit') or 0):.0f} %")
        if m.explore:
            e = m.explore
            lines.append(f"explore replans {e.get('replans')} collisions {e.get('collisions')}")
        if m.status:
            lines.append(m.status[:44])
        lines.append("")
        lines += [f"> {c['line'][:20]}: {str(c.get('reply') or c.get('error'))[:22]}"
                  for c in m.commands]
        for label, text in zip(self.info, lines + [""] * len(self.info)):
            if label.text != text:
                label.set_text(text)

    def _text(self, text: str, pos: tuple[float, float]) -> None:
        self.screen.blit(self.font.render(text, True, (230, 230, 230)), pos)


def _f(v) -> str:
    return f"{v:.3f}" if isinstance(v, (int, float)) else "?"


def render_gif(replay: Replay, path: str, settings) -> str:
    """Play the whole log at the replay's speed into a GIF, headless; its result line."""
    from .gif import GifRecorder
    gif = GifRecorder(settings)
    end = replay.tl.duration / replay.speed
    gif.plan(end)
    replay.seek(0.0)
    replay.playing = True
    t = 0.0
    while t <= end + 1e-9:  # a frame each GIF interval, which grows as a long log's frames halve
        replay.draw()
        area = replay.screen if settings.view == "window" else replay.screen.subsurface(replay.view.area)
        gif.capture(area, t)
        t += gif.interval
        replay.seek(t * replay.speed)
    return gif.write(path).line()


def run_replay(timeline: Timeline, speed: float = 1.0, gif_path: str | None = None, gif=None,
               headless: bool = False, lang: str | None = None) -> int:
    """Entry point of ``pathbot replay`` with a window, or with --gif."""
    if headless or gif_path:
        os.environ["SDL_VIDEODRIVER"] = "dummy"  # a GIF is rendered, not shown
    try:
        replay = Replay(timeline, speed, lang)
    except pygame.error as e:
        print(f"error: cannot open a window ({e}); use --headless or --gif, or run under "
              "xvfb-run", file=sys.stderr)
        return 2
    try:
        if gif_path:
            print(render_gif(replay, gif_path, gif))
        else:
            replay.run()
    finally:
        pygame.quit()
    return 0
