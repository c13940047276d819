"""The planner panel's work in the window: the options it shows, plans asked of the planning
process and shown when they are ready, the readout, and the map image's layers."""

from __future__ import annotations

import math
from collections.abc import Callable

import pygame

from ..planning import NoPath, PlanOptions, PlanResult, body_options
from ..planning.searches import SEARCHES
from ..planning.travel_time import model_for, path_time
from . import colors as C
from .lang import tr, ui
from .plan_worker import PlanJob, PlanWorker

INLINE_WAIT_S = 0.004  # a re-plan done this fast is shown in the frame that asked for it


class PlannerPanel:
    """The planner, a component of the window: it owns the plan shown (result, waypoints,
    inflated cells) and the planning process. Built with the panel, the document, the view,
    the disc, the search animation and Explore mode it works with, and the window's
    callbacks: the status line, a finished plan's recording, the Shift+click goals and
    whether a marker is being dragged."""

    def __init__(self, panel, document, view, robot, animation, explore, say: Callable[..., None],
                 on_plan: Callable, extra_goals: Callable[[], list], dragging: Callable[[], bool]) -> None:
        self.panel, self.document, self.view, self.robot = panel, document, view, robot
        self.animation, self.explore = animation, explore
        self.say, self.on_plan, self.extra_goals, self.dragging = say, on_plan, extra_goals, dragging
        self.worker = PlanWorker()  # plans off the frame loop
        self._restarts = 0
        self._after: tuple[str, dict] | None = None  # say_after_plan's, until the plan is shown
        self.result: PlanResult | None = None
        self.waypoints: list[tuple[int, int]] = []
        self.inflated: list[tuple[int, int]] = []
        self.option_warning: tuple[str, dict] | None = None
        self.body_off = ""  # why the robot's plan is off on this (thesis) map, said with each plan

    @property
    def doc(self):
        return self.document.doc

    def options(self) -> PlanOptions:
        p = self.panel
        self.option_warning = None
        k = non_negative(p.gain.get_text())
        if k is None:
            self.option_warning = ("bad_gain", {"text": repr(p.gain.get_text())})
            k = 1.0
        d1, d2 = self._octile_costs()
        tolerance, max_exp, limit = self._goal_limits()
        opts = PlanOptions(algorithm=p.algorithm_name(), heuristic=p.heuristic_name(), weight=k,
                           diagonal=p.diagonal.get_state(),
                           corner_correction=p.correction.get_state(), d1=d1, d2=d2,
                           objective=p.objective_name(), tolerance=tolerance,
                           nearest=p.nearest.get_state(), max_expansions=max_exp,
                           time_limit=limit, cell_size=self.doc.cell_size)
        if p.inflate.get_state():  # the robot's plan: its body and clearance off the walls
            opts = body_options(opts, self.doc.robot.body(self.doc.cell_size))
        return opts

    def robot_plan(self) -> bool:
        """Make sure the plan shown is the robot's (Send path and Start drive only that one):
        tick Robot's body and re-plan if the grid plan was shown; False if there is no path."""
        if not self.panel.inflate.get_state():
            self.panel.inflate.set_state(True)
            self.find_path()
        elif not self.waypoints:
            self.find_path()
        return bool(self.waypoints)

    def _goal_limits(self) -> tuple[float, int, float]:
        """The panel's goal tolerance (cells), expansion limit and time limit (s); blank is 0."""
        p, out = self.panel, []
        for entry, whole in ((p.tolerance, False), (p.max_expansions, True), (p.time_limit, False)):
            text = entry.get_text().strip()
            v = non_negative(text) if text else 0.0
            if v is None or (whole and v != int(v)):
                self.option_warning = ("bad_limit", {"text": repr(entry.get_text())})
                v = 0.0
            out.append(int(v) if whole else v)
        return out[0], out[1], out[2]

    def _octile_costs(self) -> tuple[float, float]:
        """The panel's D1 and D2 (the octile heuristic's straight and diagonal costs)."""
        out = []
        for entry, default in ((self.panel.d1, self.doc.options.d1), (self.panel.d2, self.doc.options.d2)):
            text = entry.get_text().strip()
            if text == f"{default:.6g}":  # as shown: the exact value (D2 = sqrt 2 by default)
                out.append(default)
                continue
            v = non_negative(text)
            if v is None:
                self.option_warning = ("bad_octile", {"text": repr(entry.get_text())})
                v = default
            out.append(v)
        return out[0], out[1]

    def find_path(self, preview: bool = False) -> PlanResult | None:
        """Plan with the panel's options and wait for it (start-up, Send path, scripts); the
        window's own re-plans use ``request_plan``, which never waits."""
        if not self.request_plan(preview, wait=False):
            return None
        done = self.worker.wait(600)
        if done is not None:
            self.install(done)
        return self.result

    def open_plan(self) -> None:
        """The plan a map opens with. A thesis map whose robot does not fit its ways with the
        body's margin (one cell wide, as the thesis robot is) opens with the thesis's own plan,
        the grid's, and says why the robot's plan is off, with every grid plan after it."""
        self.body_off = ""
        r = self.find_path()
        thesis = self.doc.source in ("thesis", "digits")
        if not thesis or r is None or r.reason != NoPath.TOO_NARROW or not self.panel.inflate.get_state():
            return
        why = ""
        if r.narrow:
            (x, y), width = r.narrow
            size = self.doc.cell_size
            why = tr("status.why_narrow", x=x, y=y, width=f"{width * size:.3f}",
                     need=f"{2 * r.options.inflation * size:.3f}")
        self.body_off = tr("status.thesis_grid_plan", why=why)
        self.panel.inflate.set_state(False)
        self.find_path()

    def request_plan(self, preview: bool = False, wait: bool = True) -> bool:
        """Plan off the frame loop: the plan shown stays until the new one is ready (a newer
        request drops an older one), and the status line says ``planning…`` meanwhile.
        ``preview`` (a marker being dragged) plans with JPS, as short and faster. With ``wait``,
        a plan that is done within a few milliseconds is shown in this same frame."""
        d = self.doc
        if d.start is None or d.goal is None:
            self.say("need_markers", error=True)
            return False
        opts = self.options()
        if preview and opts.diagonal and opts.corner_correction:
            opts = PlanOptions(**{**opts.__dict__, "algorithm": "jps"})
        p = self.panel
        self.worker.submit(PlanJob(bytes(d.grid.cells), d.grid.width, d.grid.height, d.start,
                                    d.goal, opts, p.shortcut.get_state(), p.show_path.get_state(),
                                    p.show_explored.get_state(), preview,
                                    costs=bytes(d.grid.costs) if d.grid.weighted else None,
                                    goals=tuple(g for g in self.extra_goals() if d.grid.is_free(*g))))
        if not preview:
            self.say("planning")
        if wait:
            done = self.worker.wait(INLINE_WAIT_S)
            if done is not None:
                self.install(done)
        return True

    def say_after_plan(self, name: str, /, **values: object) -> None:
        """An error status that must not be hidden by the plan just asked for: said now if that
        plan is shown already, else once it is."""
        if self.worker.pending:
            self._after = (name, values)
        else:
            self.say(name, error=True, **values)

    def update(self) -> None:
        """Each frame: show a plan the worker finished since the last one, and say it if the
        planning process had to be started again."""
        done = self.worker.take()
        if done is not None:
            self.install(done)
        if self.worker.restarts != self._restarts:
            self._restarts = self.worker.restarts
            self.say("planner_restarted", error=True)

    def install(self, done) -> None:
        """Show a finished plan: result, waypoints, inflated cells, status, readout, image."""
        d, r, preview = self.doc, done.result, done.job.preview
        opts = r.options
        if (d.grid.width, d.grid.height) != (done.job.width, done.job.height):
            return  # planned for a map that has since been replaced
        self.result, self.inflated = r, done.inflated
        self.waypoints = done.waypoints
        if r.found:
            if not preview:
                self.on_plan(r, self.waypoints, d.cell_size)
                notes = [r.note] if r.note else []
                if opts.body:  # say which plan is shown: the robot's, or the grid's
                    notes.insert(0, tr("readout.body", m=f"{opts.inflation * d.cell_size:.2f}"))
                elif self.body_off:  # a thesis map its robot's body does not fit
                    notes.insert(0, self.body_off)
                self.say("path_found", n=len(self.waypoints),
                         note=f" ({'; '.join(notes)})" if notes else "")
        elif r.narrow:
            (x, y), width = r.narrow
            size = d.cell_size
            self.say("no_path_narrow", error=True, x=x, y=y, width=f"{width * size:.3f}",
                     need=f"{2 * opts.inflation * size:.3f}")
        else:
            self.say("no_path", error=True, reason=reason_text(r.reason))
        if self.option_warning:
            self.say(self.option_warning[0], error=True, **self.option_warning[1])
        if self._after is not None and not preview:  # a warning that belongs after this plan
            name, values = self._after
            self._after = None
            self.say(name, error=True, **values)
        self.robot.load(self.waypoints or ([d.start] if d.start else []))
        self.update_readout()
        if self.animation.on and not self.dragging() and not preview:
            # a drag re-plans live: no replay until it ends
            self.animation.start(self.result)
        else:
            self.animation.drop()
            if not self.explore.on:
                self.view.show_index(done.index, d.grid.width)

    def clear_plan(self) -> None:
        """No plan: the disc back on the start."""
        self.forget()
        self.robot.load([self.doc.start] if self.doc.start else [])

    def forget(self) -> None:
        """The plan shown is gone (the map under it changed)."""
        self.result = None
        self.waypoints = []
        self.inflated = []
        self.update_readout()
        self.rebuild()

    def show_options(self) -> None:
        """The options the chosen search reads are live, the others greyed out: no heuristic
        for BFS, no choice of it for Dijkstra or Theta*, D1 and D2 only for octile."""
        p = self.panel
        search = SEARCHES[p.algorithm_name()]
        octile = search.user_heuristic and p.heuristic_name() == "octile"
        for element, live in ((p.heuristic, search.user_heuristic), (p.gain, search.weighted),
                              (p.d1, octile), (p.d2, octile)):
            if live != element.is_enabled:
                element.enable() if live else element.disable()

    def on_option_changed(self, element) -> None:
        """A planner option changed in the panel: re-plan so the change shows at once."""
        p = self.panel
        if element in (p.algorithm, p.heuristic):
            self.show_options()
        if element is p.inflate and p.inflate.get_state():
            self.body_off = ""  # the user asks for the robot's plan: it is no longer off
        if element is p.time_scale:
            self.say("time_scale", scale=f"{p.time_scale_value():g}")
        elif element in (p.show_path, p.show_explored):
            self.rebuild()
        elif self.result is not None:
            self.request_plan()

    def update_readout(self) -> None:
        r = self.result
        lines: list[tuple[str, dict]] = [("", {})] * 3
        if r is not None and r.found:
            line = ""
            if self.panel.shortcut.get_state() and len(self.waypoints) > 1:
                drive = sum(math.dist(a, b) for a, b in zip(self.waypoints, self.waypoints[1:]))
                line = tr("readout.line", length=f"{drive:.2f}")
            lines = [("readout.cost", {"cells": f"{r.cost:.3f}", "line": line,
                                       "metres": f"{r.cost * self.doc.cell_size:.3f}"}),
                     ("readout.work", {"n": r.expanded, "ms": f"{r.elapsed_s * 1000:.2f}",
                                       "algorithm": r.algorithm}),
                     ("readout.optimal" if r.admissible else "readout.not_optimal",
                      {"drive": f"{path_time(r.path, model_for(r.options)):.1f}"})]
        elif r is not None:
            lines = [("readout.no_path", {}), ("reason." + r.reason.name.lower(), {}),
                     ("readout.expanded", {"n": r.expanded})]
        for lab, (name, values) in zip(self.panel.readout, lines):
            lab.set_text(ui(name) if name else "",
                         text_kwargs={k: str(v) for k, v in values.items()})

    def rebuild(self) -> None:
        """The map image again, with the plan's layers the panel asks for."""
        if self.explore.on:
            self.explore.rebuild()
            return
        r = self.result
        explored = r.explored if r is not None and self.panel.show_explored.get_state() else []
        path = r.path if r is not None and self.panel.show_path.get_state() else []
        self.view.rebuild(self.doc.grid, self.inflated, explored, path)

    def draw(self, screen: pygame.Surface) -> None:
        """The waypoints and the line between them (Show path; not while exploring)."""
        if len(self.waypoints) < 2 or not self.panel.show_path.get_state() or self.explore.on:
            return
        s = self.view.scale
        pts = [self.view.to_screen(x + 0.5, y + 0.5) for x, y in self.waypoints]
        pygame.draw.lines(screen, C.WAYPOINT, False, pts, max(1, int(s / 6)))
        for p in pts:
            pygame.draw.circle(screen, C.WAYPOINT, p, max(2, s / 5))


def non_negative(text: str) -> float | None:
    """``text`` as a finite number >= 0 (what Gain K, D1 and D2 take), else None."""
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) and v >= 0 else None


def reason_text(reason) -> str:
    """Why there is no path, in the window's language."""
    return tr("reason." + reason.name.lower())
