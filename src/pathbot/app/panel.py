"""The control panel on the right: planner options, simulation, editing, and the robot link."""

from __future__ import annotations

import pygame
import pygame_gui
from pygame_gui.elements import (
    UIButton,
    UICheckBox,
    UIDropDownMenu,
    UIHorizontalSlider,
    UILabel,
    UIScrollingContainer,
    UITextEntryLine,
)

from ..planning import PlanOptions

ALGORITHMS = {"A*": "astar", "Dijkstra": "dijkstra", "JPS": "jps"}
TIME_SCALES = {"1x": 1.0, "2x": 2.0, "4x": 4.0, "8x": 8.0}  # the simulated disc's clock
HEURISTICS = {"Euclidean": "euclidean", "Manhattan": "manhattan", "Octile": "octile",
              "Chebyshev": "chebyshev"}


class Panel:
    """Builds every widget in one column and keeps references to them by name."""

    def __init__(self, manager: pygame_gui.UIManager, rect: pygame.Rect, opts: PlanOptions) -> None:
        self.m = manager
        self.rect = rect
        # one scrolling column: when the window is shorter than the panel, it scrolls
        self.c = UIScrollingContainer(rect, manager, allow_scroll_x=False)
        self.x = 10
        self.w = rect.w - 34  # room for the scroll bar
        self.y = 8
        self.section("Planner")
        self.algorithm = self.dropdown(list(ALGORITHMS), _name(ALGORITHMS, opts.algorithm), "Algorithm")
        self.heuristic = self.dropdown(list(HEURISTICS), _name(HEURISTICS, opts.heuristic), "Heuristic")
        self.gain, self.d1, self.d2 = self.entries(("Gain K", f"{opts.weight:g}"),
                                                   ("D1", f"{opts.d1:.6g}"), ("D2", f"{opts.d2:.6g}"))
        self.diagonal, self.correction = self.checks(("Diagonal moves", opts.diagonal),
                                                     ("Corner correction", opts.corner_correction))
        self.inflate, self.shortcut = self.checks(("Robot inflation", opts.inflation > 0),
                                                  ("Shortcut", False))
        self.show_path, self.show_explored = self.checks(("Show path", True),
                                                         ("Show explored", True))
        self.find, self.clear_path, self.animate = self.buttons("Find path", "Clear path",
                                                                "Animate: off")
        self.readout = [self.label("") for _ in range(3)]
        self.section("Simulation")
        self.sim_start, self.sim_pause, self.sim_reset, self.explore = self.buttons(
            "Start", "Pause", "Reset", "Explore", reserve=62)
        self.time_scale = UIDropDownMenu(list(TIME_SCALES), "1x",
                                         pygame.Rect(self.x + self.w - 58, self.y - 32, 58, 28),
                                         self.m, container=self.c)  # the disc's time scale
        self.section("Edit")
        self.edit, self.set_start, self.set_goal = self.buttons("Edit: off", "Set start", "Set goal")
        self.clear_walls, self.save, self.save_as, self.open = self.buttons(
            "Clear walls", "Save", "Save as", "Open")
        self.new_w, self.new_h, self.new_map = self.new_map_row()
        self.section("Robot")
        self.host, self.port, self.connect = self.address_row()
        self.key = self.entry("", "Key")
        self.key.set_text_hidden(True)  # the link key; never saved with the map
        self.find_robots, = self.buttons("Find robots (mDNS)")
        self.send_path, self.robot_start, self.robot_stop = self.buttons(
            "Send path", "Start", "Stop")
        self.fwd, self.back, self.left, self.right, self.halt = self.buttons(
            "W", "S", "A", "D", "Halt")
        self.link_state = self.label("not connected")
        self.telemetry = [self.label("") for _ in range(2)]
        self.leds_anchor = UILabel(pygame.Rect(self.x, self.y + 2, self.w, 22), "", self.m,
                                   container=self.c)  # the LEDs and battery are drawn over it
        self.y += 26
        self.speed, self.estop = self.teleop_row()
        self.c.set_scrollable_area_dimensions((rect.w - 24, self.y + 8))

    @property
    def leds_rect(self) -> pygame.Rect:
        return self.leds_anchor.rect

    def resize(self, rect: pygame.Rect) -> None:
        """The window changed size: the column moves and keeps its content, scrolling."""
        self.rect = rect
        self.c.set_relative_position(rect.topleft)
        self.c.set_dimensions(rect.size)

    # -- layout helpers -------------------------------------------------------------------
    def section(self, title: str) -> None:
        self.y += 4
        UILabel(pygame.Rect(self.x, self.y, self.w, 22), f"— {title} —", self.m, container=self.c)
        self.y += 24

    def label(self, text: str) -> UILabel:
        lab = UILabel(pygame.Rect(self.x, self.y, self.w, 20), text, self.m, container=self.c)
        self.y += 20
        return lab

    def dropdown(self, options: list[str], start: str, caption: str) -> UIDropDownMenu:
        UILabel(pygame.Rect(self.x, self.y, 90, 28), caption, self.m, container=self.c)
        d = UIDropDownMenu(options, start, pygame.Rect(self.x + 92, self.y, self.w - 92, 28), self.m,
                           container=self.c)
        self.y += 32
        return d

    def entry(self, text: str, caption: str) -> UITextEntryLine:
        UILabel(pygame.Rect(self.x, self.y, 90, 28), caption, self.m, container=self.c)
        e = UITextEntryLine(pygame.Rect(self.x + 92, self.y, self.w - 92, 28), self.m, container=self.c)
        e.set_text(text)
        self.y += 32
        return e

    def entries(self, *items: tuple[str, str]) -> list[UITextEntryLine]:
        """Captioned entries side by side on one row (Gain K, D1, D2)."""
        col = self.w // len(items)
        out = []
        for i, (caption, text) in enumerate(items):
            cap = 52 if i == 0 else 24
            UILabel(pygame.Rect(self.x + i * col, self.y, cap, 28), caption, self.m, container=self.c)
            e = UITextEntryLine(pygame.Rect(self.x + i * col + cap + 2, self.y, col - cap - 6, 28),
                                self.m, container=self.c)
            e.set_text(text)
            out.append(e)
        self.y += 32
        return out

    def time_scale_value(self) -> float:
        return TIME_SCALES[_selected(self.time_scale)]

    def checks(self, *items: tuple[str, bool]) -> list[UICheckBox]:
        out = []
        col = self.w // len(items)
        for i, (text, on) in enumerate(items):
            out.append(UICheckBox(pygame.Rect(self.x + i * col, self.y + 3, 18, 18), text, self.m,
                                  container=self.c, initial_state=on))
        self.y += 26
        return out

    def buttons(self, *texts: str, reserve: int = 0) -> list[UIButton]:
        col = (self.w - reserve) // len(texts)
        out = [UIButton(pygame.Rect(self.x + i * col, self.y, col - 4, 28), t, self.m, container=self.c)
               for i, t in enumerate(texts)]
        self.y += 32
        return out

    def new_map_row(self) -> tuple[UITextEntryLine, UITextEntryLine, UIButton]:
        q = (self.w - 8) // 4
        UILabel(pygame.Rect(self.x, self.y, q, 28), "New W×H", self.m, container=self.c)
        w = UITextEntryLine(pygame.Rect(self.x + q, self.y, q - 4, 28), self.m, container=self.c)
        h = UITextEntryLine(pygame.Rect(self.x + 2 * q, self.y, q - 4, 28), self.m, container=self.c)
        w.set_text("35")
        h.set_text("35")
        b = UIButton(pygame.Rect(self.x + 3 * q, self.y, q + 4, 28), "New", self.m, container=self.c)
        self.y += 32
        return w, h, b

    def teleop_row(self) -> tuple[UIHorizontalSlider, UIButton]:
        """Manual speed (setWheelRadialSpeed, rad/s) and the big red STOP (also Esc)."""
        slider = UIHorizontalSlider(pygame.Rect(self.x, self.y + 2, self.w - 128, 26), 6.0,
                                    (0.5, 15.0), self.m, container=self.c)
        stop = UIButton(pygame.Rect(self.x + self.w - 122, self.y, 122, 30), "STOP", self.m, container=self.c,
                        object_id="#estop")
        self.y += 32
        return slider, stop

    def address_row(self) -> tuple[UITextEntryLine, UITextEntryLine, UIButton]:
        host = UITextEntryLine(pygame.Rect(self.x, self.y, self.w - 194, 28), self.m, container=self.c)
        port = UITextEntryLine(pygame.Rect(self.x + self.w - 190, self.y, 70, 28), self.m, container=self.c)
        button = UIButton(pygame.Rect(self.x + self.w - 116, self.y, 116, 28), "Connect", self.m,
                          container=self.c)
        host.set_text("127.0.0.1")
        port.set_text("3333")
        self.y += 32
        return host, port, button

    # -- reading the options ------------------------------------------------------------
    def algorithm_name(self) -> str:
        return ALGORITHMS[_selected(self.algorithm)]

    def heuristic_name(self) -> str:
        return HEURISTICS[_selected(self.heuristic)]


def _name(table: dict[str, str], value: str) -> str:
    return next((k for k, v in table.items() if v == value), next(iter(table)))


def _selected(d: UIDropDownMenu) -> str:
    opt = d.selected_option
    return opt[0] if isinstance(opt, tuple) else opt
