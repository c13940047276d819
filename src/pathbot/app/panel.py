"""The control panel on the right: planner options, simulation, editing, and the robot link."""

from __future__ import annotations

import pygame
import pygame_gui
from pygame_gui.core.utility import translate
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
from ..planning.searches import SEARCHES
from .lang import ui

ALGORITHMS = {s.label: s.name for s in SEARCHES.values()}
OBJECTIVES = {ui("objective.length"): "length", ui("objective.time"): "time"}
GENERATORS = {ui("generate.maze"): "maze", ui("generate.rooms"): "rooms", ui("generate.random"): "random"}
TIME_SCALES = {"1x": 1.0, "2x": 2.0, "4x": 4.0, "8x": 8.0}  # the simulated disc's clock
HEURISTICS = {ui("heuristic." + h): h for h in ("euclidean", "manhattan", "octile", "chebyshev")}
MANUAL_SPEED = (6.0, 0.5, 15.0)  # setWheelRadialSpeed, rad/s: the thesis's default, min, max
TURN_SPEED = (1.5, 0.2, 6.0)     # wheel speed of A/D turns, rad/s: small corrections
# robot-sim's simFault arguments (the first entry is the menu's caption)
FAULTS = {ui("faults.caption"): "", ui("faults.clear"): "clear", ui("faults.dead_L"): "encoder-dead L",
          ui("faults.dead_R"): "encoder-dead R", ui("faults.rev_L"): "encoder-reversed L",
          ui("faults.rev_R"): "encoder-reversed R", ui("faults.slip"): "slip 0.3",
          ui("faults.radius_L"): "radius L 1.03"}
PANEL_W = 330                    # the panel's width in the window
ROW = 30                         # the pitch of a row of 28-pixel widgets


TEXT_PAD = 10  # a button's border, shadow and a little air on both sides of its label


def label_width(button: UIButton, texts: tuple[str, ...] = ()) -> int:
    """The width ``button``'s label needs (or the widest of ``texts``, the labels it can
    show), in the window's language, with its padding."""
    texts = texts or (button.text,)
    kwargs = button.text_kwargs or {}
    return max(button.font.size(translate(t, **kwargs))[0] for t in texts) + TEXT_PAD


def fit_row(row: list[UIButton], labels: list[tuple[str, ...]], x0: int, width: float) -> None:
    """Widen the buttons whose labels would be clipped, taking from the others: each gets what
    its widest label needs and an equal share of what is left. A row that cannot hold every
    label keeps its weights."""
    need = [label_width(b, t) for b, t in zip(row, labels)]
    slack = width - 4 * len(row) - sum(need)
    if all(n <= b.rect.w for n, b in zip(need, row)) or slack < 0:
        return
    x = float(x0)
    for b, n in zip(row, need):
        w = n + slack / len(row)
        b.set_relative_position((round(x), b.relative_rect.y))
        b.set_dimensions((round(w), b.rect.h))
        x += w + 4


class Panel:
    """Builds every widget in one column and keeps references to them by name."""

    def __init__(self, manager: pygame_gui.UIManager, rect: pygame.Rect, opts: PlanOptions) -> None:
        self.m = manager
        self.rect = rect
        self.build(opts)

    def build(self, opts: PlanOptions) -> None:
        """Every widget, showing the planner options ``opts``."""
        rect = self.rect
        # one scrolling column: when the window is shorter than the panel, it scrolls
        self.c = UIScrollingContainer(rect, self.m, allow_scroll_x=False)
        self.x = 10
        self.w = rect.w - 34  # room for the scroll bar
        self.y = 8
        self.section("planner")
        self.algorithm = self.dropdown(list(ALGORITHMS), _name(ALGORITHMS, opts.algorithm), "algorithm")
        self.heuristic, self.objective = self.dropdown_pair(
            (list(HEURISTICS), _name(HEURISTICS, opts.heuristic)),
            (list(OBJECTIVES), _name(OBJECTIVES, opts.objective)), "heuristic")
        self.gain, self.d1, self.d2 = self.entries((ui("panel.gain"), f"{opts.weight:g}"),
                                                   ("D1", f"{opts.d1:.6g}"), ("D2", f"{opts.d2:.6g}"))
        # the long labels (the thesis's own words in Polish) in the wider left column
        self.diagonal, self.shortcut = self.checks(("diagonal", opts.diagonal), ("shortcut", False),
                                                   split=172)
        # on: the robot's plan (its body plus clearance off the walls); off: the grid plan
        self.correction, self.inflate = self.checks(("correction", opts.corner_correction),
                                                    ("inflation", True), split=172)
        self.show_path, self.show_explored = self.checks(("show_path", True),
                                                         ("show_explored", True))
        # goals and limits: a tolerance (cells), the nearest reachable cell, search limits
        self.tolerance, self.max_expansions, self.time_limit, self.nearest = self.goal_row(opts)
        # the number entries that re-plan as they are typed
        self.numbers = (self.gain, self.d1, self.d2, self.tolerance, self.max_expansions, self.time_limit)
        self.find, self.clear_path, self.animate = self.buttons("find_path", "clear_path",
                                                                "animate_off|animate_on", weights=(8, 5, 6))
        self.readout = [self.label("") for _ in range(3)]
        self.section("simulation")
        self.sim_start, self.sim_pause, self.sim_reset, self.explore = self.buttons(
            "start", "pause|resume", "reset", "explore|end_explore", reserve=62, weights=(7, 4, 4, 6))
        self.time_scale = UIDropDownMenu(list(TIME_SCALES), "1x",
                                         pygame.Rect(self.x + self.w - 58, self.y - 32, 58, 28),
                                         self.m, container=self.c)  # the disc's time scale
        self.section("edit")
        self.edit, self.set_start, self.set_goal = self.buttons("edit_on|edit_off", "set_start", "set_goal",
                                                                weights=(10, 10, 12))
        self.clear_walls, self.save, self.save_as, self.open = self.buttons(
            "clear_walls", "save", "save_as", "open", weights=(6, 4, 5, 4))
        self.new_w, self.new_h, self.new_map, self.generator, self.generate = self.new_map_row()
        self.section("robot")
        self.host, self.port, self.connect = self.address_row()
        self.key, self.find_robots = self.key_row()
        self.send_path, self.robot_start, self.robot_stop = self.buttons(
            "send_path", "robot_start", "stop", weights=(9, 5, 3))
        self.fwd, self.back, self.left, self.right, self.halt = self.buttons(
            "W", "S", "A", "D", "halt")
        self.speed, self.turn, self.estop = self.teleop_rows()
        # the Tuning and Plots windows, and robot-sim's injected faults
        self.tuning_open, self.plots_open = self.buttons("tuning_open", "plots_open", reserve=150)
        self.faults_rect = pygame.Rect(self.x + self.w - 150, self.y - ROW, 150, 28)
        self.faults = UIDropDownMenu(list(FAULTS), next(iter(FAULTS)), self.faults_rect, self.m,
                                     container=self.c, object_id="#faults")
        self.link_state = UILabel(pygame.Rect(self.x + 18, self.y - 1, self.w - 18, 20),
                                  ui("link.not_connected"), self.m, container=self.c)
        self.y += 17  # the link's coloured dot is drawn left of the label, never under it
        self.telemetry = [self.label("") for _ in range(2)]
        self.leds_anchor = UILabel(pygame.Rect(self.x, self.y + 2, self.w, 22), "", self.m,
                                   container=self.c)  # the LEDs and battery are drawn over it
        self.y += 22
        self.content_h = self.y
        self.c.set_scrollable_area_dimensions((rect.w - 24, self.y))

    def rebuild(self, opts: PlanOptions) -> None:
        """The panel again, for other planner options; the robot and size fields keep their text."""
        keep = [(name, getattr(self, name).get_text()) for name in ("host", "port", "key", "new_w", "new_h")]
        self.c.kill()
        self.build(opts)
        for name, text in keep:
            getattr(self, name).set_text(text)

    def reset_faults(self) -> None:
        """The Faults menu back at its caption, so that the same fault can be picked again."""
        self.faults.kill()
        self.faults = UIDropDownMenu(list(FAULTS), next(iter(FAULTS)), self.faults_rect, self.m,
                                     container=self.c, object_id="#faults")

    @property
    def leds_rect(self) -> pygame.Rect:
        return self.leds_anchor.rect

    def resize(self, rect: pygame.Rect) -> None:
        """The window changed size: the column moves and keeps its content, scrolling."""
        self.rect = rect
        self.c.set_relative_position(rect.topleft)
        self.c.set_dimensions(rect.size)
        self.settle()

    def settle(self) -> None:
        """Keep the column's scroll in range (each frame): pygame_gui's scrolling container
        can be left scrolled past its top after a shrink (the panel half empty), or scrolled
        when the window has grown tall enough for all of it (the Planner rows hidden)."""
        inner, bar = self.c.scrollable_container, self.c.vert_scroll_bar
        y, lowest = inner.relative_rect.y, min(0, self.rect.h - self.content_h)
        if lowest <= y <= 0:
            return
        if bar is None:
            inner.set_relative_position((inner.relative_rect.x, min(0, max(lowest, y))))
        elif y > 0 or lowest == 0:
            bar.set_scroll_from_start_percentage(0.0)  # the container follows on its update
        else:
            bar.set_scroll_from_start_percentage(1.0)

    # -- layout helpers -------------------------------------------------------------------
    def section(self, title: str) -> None:
        self.y += 2
        UILabel(pygame.Rect(self.x, self.y - 1, self.w, 20), ui("panel." + title), self.m, container=self.c)
        self.y += 18

    def label(self, text: str) -> UILabel:
        lab = UILabel(pygame.Rect(self.x, self.y - 1, self.w, 20), text, self.m, container=self.c)
        self.y += 17
        return lab

    def dropdown(self, options: list[str], start: str, caption: str) -> UIDropDownMenu:
        UILabel(pygame.Rect(self.x, self.y, 90, 28), ui("panel." + caption), self.m, container=self.c)
        d = UIDropDownMenu(options, start, pygame.Rect(self.x + 92, self.y, self.w - 92, 28), self.m,
                           container=self.c)
        self.y += ROW
        return d

    def entries(self, *items: tuple[str, str], caps: tuple[int, ...] = ()) -> list[UITextEntryLine]:
        """Captioned entries side by side on one row (Gain K, D1, D2); ``caps``: caption widths."""
        col = self.w // len(items)
        out = []
        for i, (caption, text) in enumerate(items):
            cap = caps[i] if caps else 52 if i == 0 else 24
            UILabel(pygame.Rect(self.x + i * col, self.y, cap, 28), caption, self.m, container=self.c)
            e = UITextEntryLine(pygame.Rect(self.x + i * col + cap + 2, self.y, col - cap - 6, 28),
                                self.m, container=self.c)
            e.set_text(text)
            out.append(e)
        self.y += ROW
        return out

    def time_scale_value(self) -> float:
        return TIME_SCALES[selected(self.time_scale)]

    def checks(self, *items: tuple[str, bool], split: int | None = None) -> list[UICheckBox]:
        """Checkboxes side by side; ``split``: where the second column starts (px)."""
        out = []
        col = self.w // len(items)
        for i, (text, on) in enumerate(items):
            x = self.x + (i * col if split is None else i * split)
            out.append(UICheckBox(pygame.Rect(x, self.y + 3, 18, 18),
                                  ui("panel." + text), self.m, container=self.c, initial_state=on))
        self.y += 26
        return out

    def buttons(self, *texts: str, reserve: int = 0, weights: tuple[int, ...] = ()) -> list[UIButton]:
        """A row of buttons; ``texts`` are panel.* keys ("explore|end_explore": the labels a
        button can show, the first at start), or one letter (W, A, S, D) shown as is;
        ``weights`` share the width out unevenly, widened where a label needs it (fit_row)."""
        weights = weights or (1,) * len(texts)
        unit = (self.w - reserve) / sum(weights)
        labels = [tuple(ui("panel." + k) for k in t.split("|")) if len(t) > 1 else (t,) for t in texts]
        out, x = [], 0.0
        for shown, wt in zip(labels, weights):
            out.append(UIButton(pygame.Rect(self.x + round(x), self.y, round(unit * wt) - 4, 28),
                                shown[0], self.m, container=self.c))
            x += unit * wt
        self.y += ROW
        fit_row(out, labels, self.x, self.w - reserve)
        return out

    def new_map_row(self):
        """W and H, New (an empty map), and Generate with its kind (maze, rooms, random)."""
        x, y = self.x, self.y
        w = UITextEntryLine(pygame.Rect(x, y, 42, 28), self.m, container=self.c)
        h = UITextEntryLine(pygame.Rect(x + 44, y, 42, 28), self.m, container=self.c)
        w.set_text("35")
        h.set_text("35")
        b = UIButton(pygame.Rect(x + 88, y, 52, 28), ui("panel.new"), self.m, container=self.c)
        kind = UIDropDownMenu(list(GENERATORS), next(iter(GENERATORS)),
                              pygame.Rect(x + 142, y, 78, 28), self.m, container=self.c)
        gen = UIButton(pygame.Rect(x + 222, y, self.w - 222, 28), ui("panel.generate"), self.m,
                       container=self.c)
        self.y += ROW
        return w, h, b, kind, gen

    def dropdown_pair(self, left: tuple[list[str], str], right: tuple[list[str], str],
                      caption: str) -> tuple[UIDropDownMenu, UIDropDownMenu]:
        """A caption and two dropdowns on one row (Heuristic, then Objective)."""
        UILabel(pygame.Rect(self.x, self.y, 90, 28), ui("panel." + caption), self.m, container=self.c)
        half = (self.w - 92) // 2
        out = [UIDropDownMenu(opts, start, pygame.Rect(self.x + 92 + i * half, self.y, half - 2, 28),
                              self.m, container=self.c)
               for i, (opts, start) in enumerate((left, right))]
        self.y += ROW
        return out[0], out[1]

    def goal_row(self, opts: PlanOptions):
        """Goal tolerance (cells), expansion and time limits, and Nearest, on one row."""
        x, y = self.x, self.y
        out = []
        for caption, text, cx, cw, ew in ((ui("panel.tolerance"), f"{opts.tolerance:g}", 0, 46, 28),
                                          (ui("panel.max_exp"), "", 78, 30, 56),
                                          (ui("panel.limit_s"), "", 166, 12, 36)):
            UILabel(pygame.Rect(x + cx, y, cw, 28), caption, self.m, container=self.c)
            e = UITextEntryLine(pygame.Rect(x + cx + cw + 2, y, ew, 28), self.m, container=self.c)
            e.set_text(text)
            out.append(e)
        out.append(UICheckBox(pygame.Rect(x + 222, y + 5, 18, 18), ui("panel.nearest"), self.m,
                              container=self.c, initial_state=opts.nearest))
        self.y += ROW
        return out

    def key_row(self) -> tuple[UITextEntryLine, UIButton]:
        """The link key (hidden, never saved with the map) and the mDNS Find button."""
        UILabel(pygame.Rect(self.x, self.y, 50, 28), ui("panel.key"), self.m, container=self.c)
        key = UITextEntryLine(pygame.Rect(self.x + 52, self.y, self.w - 226, 28), self.m, container=self.c)
        key.set_text_hidden(True)
        find = UIButton(pygame.Rect(self.x + self.w - 170, self.y, 170, 28), ui("panel.find_robots"),
                        self.m, container=self.c)
        self.y += ROW
        return key, find

    def teleop_rows(self) -> tuple[UIHorizontalSlider, UIHorizontalSlider, UIButton]:
        """Drive speed (setWheelRadialSpeed) and turn speed sliders, rad/s, each with its value,
        under the big red STOP (also Esc) across the panel."""
        stop = UIButton(pygame.Rect(self.x, self.y, self.w, 32), ui("panel.estop"), self.m,
                        container=self.c, object_id="#estop")
        sliders = []
        self.captions: dict[UIHorizontalSlider, UILabel] = {}  # each slider's "Speed 6.0" label
        for row, (name, (start, low, high)) in enumerate((("drive_speed", MANUAL_SPEED),
                                                          ("turn_speed", TURN_SPEED))):
            y = self.y + 34 + 28 * row
            label = UILabel(pygame.Rect(self.x, y, 92, 28), ui("panel." + name), self.m,
                            container=self.c, text_kwargs={"v": f"{start:.1f}"})
            s = UIHorizontalSlider(pygame.Rect(self.x + 94, y + 1, self.w - 94, 26), start,
                                   (low, high), self.m, container=self.c, click_increment=0.1)
            self.captions[s] = label
            sliders.append(s)
        self.y += 90
        return sliders[0], sliders[1], stop

    def show_value(self, slider: UIHorizontalSlider) -> float:
        """A slider's value to one decimal, also shown in its caption (which keeps its key)."""
        v = round(float(slider.get_current_value()), 1)
        caption = self.captions[slider]
        caption.set_text(caption.text, text_kwargs={"v": f"{v:.1f}"})
        return v

    def address_row(self) -> tuple[UITextEntryLine, UITextEntryLine, UIButton]:
        host = UITextEntryLine(pygame.Rect(self.x, self.y, self.w - 194, 28), self.m, container=self.c)
        port = UITextEntryLine(pygame.Rect(self.x + self.w - 190, self.y, 70, 28), self.m, container=self.c)
        button = UIButton(pygame.Rect(self.x + self.w - 116, self.y, 116, 28), ui("panel.connect"),
                          self.m, container=self.c)
        host.set_text("127.0.0.1")
        port.set_text("3333")
        self.y += ROW
        return host, port, button

    # -- reading the options ------------------------------------------------------------
    def algorithm_name(self) -> str:
        return ALGORITHMS[selected(self.algorithm)]

    def heuristic_name(self) -> str:
        return HEURISTICS[selected(self.heuristic)]

    def objective_name(self) -> str:
        return OBJECTIVES[selected(self.objective)]

    def generator_name(self) -> str:
        return GENERATORS[selected(self.generator)]


def _name(table: dict[str, str], value: str) -> str:
    return next((k for k, v in table.items() if v == value), next(iter(table)))


def selected(d: UIDropDownMenu) -> str:
    opt = d.selected_option
    return opt[0] if isinstance(opt, tuple) else opt
