"""The Tuning window: the robot's runtime parameters with their units (Apply, Save to
robot, Reset to defaults) and a step test of one wheel, plotted with its rise, overshoot
and settling time. All robot work runs on the link worker; results come back as events."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pygame
import pygame_gui
from pygame_gui.elements import (
    UIButton,
    UIDropDownMenu,
    UIImage,
    UILabel,
    UIScrollingContainer,
    UITextEntryLine,
    UIWindow,
)

from ..link import LinkWorker
from ..link import tuning as T
from .calibration_guide import CalibrationGuide
from .lang import tr, ui
from .panel import selected
from .plots import LEFT_WHEEL, OTHER, Series, draw_plot, value_range

SIZE = (640, 676)
PLOT = (600, 210)
ROW = 30


class TuningWindow:
    """One window; ``handle`` takes its events, ``on_done`` the worker's replies to its jobs."""

    def __init__(self, manager: pygame_gui.UIManager, link: LinkWorker,
                 say: Callable[..., None], resync_world: Callable[[], None] = lambda: None) -> None:
        self.link, self.say, self.m = link, say, manager
        self.resync_world = resync_world  # robot-sim gets the map's walls again (after calibrating)
        # as tall as the screen allows (the parameter list gives way): 960x600 shows all of it
        self.h = min(SIZE[1], manager.window_resolution[1] - 50)  # with the window's shadow
        top = min(30, manager.window_resolution[1] - self.h - 25)
        self.window = UIWindow(pygame.Rect((10, top), (SIZE[0], self.h)), manager, ui("tuning.title"),
                               object_id="#tuning")
        self.font = pygame.font.Font(None, 18)
        self.params: list[T.Param] = []
        self.entries: dict[str, UITextEntryLine] = {}
        self.response: T.StepResponse | None = None
        self._build()
        self.reload()

    def _build(self) -> None:
        w, m, c = SIZE[0] - 32, self.m, self.window
        x, y, bw = 8, 8, (w - 12) // 4
        self.reload_b, self.apply, self.save, self.reset = (
            UIButton(pygame.Rect(x + i * (bw + 4), y, bw, 28), ui(f"tuning.{k}"), m, container=c)
            for i, k in enumerate(("reload", "apply", "save", "reset")))
        y += ROW + 4
        self.wheel = UIDropDownMenu(["L", "R"], "L", pygame.Rect(x, y, 56, 28), m, container=c)
        self.speed = UITextEntryLine(pygame.Rect(x + 60, y, 70, 28), m, container=c, initial_text="8")
        UILabel(pygame.Rect(x + 132, y, 44, 28), ui("tuning.speed"), m, container=c)
        self.ms = UITextEntryLine(pygame.Rect(x + 178, y, 70, 28), m, container=c, initial_text="1500")
        UILabel(pygame.Rect(x + 250, y, 30, 28), ui("tuning.ms"), m, container=c)
        self.run = UIButton(pygame.Rect(x + 284, y, 150, 28), ui("tuning.run"), m, container=c)
        self.self_test = UIButton(pygame.Rect(x + 438, y, w - 438, 28), ui("tuning.self_test"), m,
                                  container=c)
        y += ROW + 4
        self.calibration = CalibrationGuide(m, c, x, y, w, self.link, self.say, self.resync_world, self._fill)
        y += ROW + 4
        self.plot_surface = pygame.Surface(PLOT)
        self.plot = UIImage(pygame.Rect((x, y), PLOT), self.plot_surface, m, container=c)
        y += PLOT[1] + 2
        self.metrics = UILabel(pygame.Rect(x, y, w, 22), ui("tuning.no_step"), m, container=c)
        y += 26
        self.list = UIScrollingContainer(pygame.Rect(x, y, w, self.h - y - 70), m, container=c,
                                         allow_scroll_x=False)
        self._draw_plot()

    # -- the parameter list -----------------------------------------------------------------
    def reload(self) -> None:
        self.link.call("tuning.params", T.params)

    def _fill(self, params: list[T.Param]) -> None:
        for e in list(self.list.get_container().elements):
            e.kill()
        self.params, self.entries = params, {}
        w = self.list.relative_rect.w - 24
        for i, p in enumerate(params):
            y = i * ROW
            UILabel(pygame.Rect(0, y, w - 130, 28), f"{p.name}  [{p.unit}]  {p.low:g}..{p.high:g}", self.m,
                    container=self.list, object_id="#tuning_name")
            self.entries[p.name] = UITextEntryLine(pygame.Rect(w - 126, y, 120, 28), self.m,
                                                   container=self.list, initial_text=f"{p.value:.6g}")
        self.list.set_scrollable_area_dimensions((w, len(params) * ROW))

    def changes(self) -> tuple[dict[str, float], list[str]]:
        """The values edited (differing from the robot's), and the errors of those that do not fit."""
        out, bad = {}, []
        for p in self.params:
            text = self.entries[p.name].get_text().strip()
            try:
                v = float(text)
            except ValueError:
                bad.append(tr("tuning.bad", name=p.name, why=f"not a number: {text!r}"))
                continue
            if f"{v:.6g}" == f"{p.value:.6g}":
                continue
            why = p.check(v)
            if why:
                bad.append(tr("tuning.bad", name=p.name, why=why))
            else:
                out[p.name] = v
        return out, bad

    def do_apply(self) -> None:
        values, bad = self.changes()
        if bad:
            self.say("robot_error", error=True, message="; ".join(bad))
            return

        def job(c):
            for name, v in values.items():
                T.set_param(c, name, v)
            return len(values), T.params(c)
        self.link.call("tuning.apply", job)

    def do_save(self) -> None:
        self.link.call("tuning.save", save_and_tell)

    def do_reset(self) -> None:
        def job(c):
            T.reset_params(c)
            return T.params(c)
        self.link.call("tuning.reset", job)

    # -- the step test ------------------------------------------------------------------------
    def do_step(self) -> None:
        try:
            speed, ms = float(self.speed.get_text()), int(self.ms.get_text())
        except ValueError:
            self.say("robot_error", error=True, message="step test: speed and ms must be numbers")
            return
        wheel = selected(self.wheel)

        def job(c):
            c.set_mode("manual")
            return T.step_test(c, wheel, speed, ms)
        self.link.call("tuning.step", job)

    def do_self_test(self) -> None:
        def job(c):
            c.set_mode("manual")
            return T.self_test(c)
        self.link.call("tuning.self_test", job)

    def _draw_plot(self) -> None:
        s, r = self.plot_surface, self.response
        rect = s.get_rect()
        if r is None or not r.samples:
            draw_plot(s, rect, self.font, tr("plots.wheels"), [], (0, 1.5), (0, 10))
        else:
            speed = Series([(x.t, x.speed) for x in r.samples], LEFT_WHEEL)
            setp = Series([(x.t, x.setpoint) for x in r.samples], OTHER, dashed=True)
            end = r.samples[-1].t + (r.samples[1].t - r.samples[0].t if len(r.samples) > 1 else 0.1)
            lo, hi = value_range([speed, setp])
            draw_plot(s, rect, self.font, tr("plots.wheels") + f" — {r.wheel}", [setp, speed],
                      (0, end), (min(lo, 0), hi))
        self.plot.set_image(s)

    def show_response(self, r: T.StepResponse) -> str:
        self.response = r
        self._draw_plot()
        k = r.metrics()

        def f(v, fmt):
            return "—" if v is None else format(v, fmt)
        text = tr("tuning.metrics", rise=f(k["rise_s"], ".2f"), over=f(k["overshoot_pct"], ".1f"),
                  settle=f(k["settle_s"], ".1f"), err=f(k["steady_error_pct"], "+.1f"))
        self.metrics.set_text(text)
        return text

    # -- events -----------------------------------------------------------------------------------
    @property
    def alive(self) -> bool:
        return self.window.alive()

    def handle(self, event: pygame.event.Event) -> bool:
        if event.type != pygame_gui.UI_BUTTON_PRESSED:
            return False
        actions = {self.reload_b: self.reload, self.apply: self.do_apply, self.save: self.do_save,
                   self.reset: self.do_reset, self.run: self.do_step, self.self_test: self.do_self_test}
        fn = actions.get(event.ui_element)
        if fn is not None:
            fn()
        return fn is not None or self.calibration.handle(event)

    def on_done(self, name: str, result) -> bool:
        if name == "tuning.params":
            self._fill(result)
        elif name == "tuning.apply":
            n, params = result
            self._fill(params)
            self.say("params_applied", n=n)
        elif name == "tuning.save" and result:  # robot-sim: where they went, and for whom
            from ..link.robot_sim import robot_sim_state_dir
            self.say("params_saved_sim", dir=str(robot_sim_state_dir()).replace(str(Path.home()), "~"))
        elif name == "tuning.save":
            self.say("params_saved")
        elif name == "tuning.reset":
            self._fill(result)
            self.say("params_reset")
        elif name == "tuning.step":
            text = self.show_response(result)
            self.say("step_done", wheel=result.wheel, speed=f"{result.target:g}", metrics=text)
        elif self.calibration.on_done(name, result):
            pass
        elif name == "tuning.self_test":
            self.say("self_test_done", result=describe_self_test(result))
        else:
            return False
        return True

    def close(self) -> None:
        self.window.kill()


def describe_self_test(r: dict[str, dict[str, str]]) -> str:
    parts = [f"{w}: {r[w].get('pulses', '?')} pulses, {r[w].get('dir', '?')}, {r[w].get('ppr', '?')}/turn"
             for w in ("L", "R") if w in r]
    return "; ".join(parts) + f" (configured {r.get('robot', {}).get('configured_ppr', '?')})"


def save_and_tell(client) -> bool:
    """saveParams; True if the robot is robot-sim (its saved set is the user's, not a robot's)."""
    from ..link.calibration import is_robot_sim
    T.save_params(client)
    return is_robot_sim(client)
