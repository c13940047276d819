"""The animated search, PathFinding.js's signature: the explored cells appear in the order the
search closed them, at a chosen speed, with pause and single steps; the path appears when
the search ends. Keys: P pause or resume, N one step, [ and ] slower and faster."""

from __future__ import annotations

from collections.abc import Callable

from . import colors as C
from .lang import ui

SPEEDS = (25, 100, 400, 1600, 6400, 25600)  # cells a second


class SearchAnimation:
    """The Animate toggle and the play of one result: a component of the window, built with
    what it draws on and four callbacks (the window's status line, the map drawn without the
    result, the whole result drawn, the readout shown)."""

    def __init__(self, panel, view, say: Callable[..., None], blank: Callable[[], None],
                 show_result: Callable[[], None], show_readout: Callable[[], None]) -> None:
        self.panel, self.view, self.say = panel, view, say
        self.blank, self.show_result, self.show_readout = blank, show_result, show_readout
        self.on = False        # the Animate toggle: every plan is played
        self.playing = False   # a play is running
        self.paused = False
        self.index = 0         # explored cells shown so far
        self.carry = 0.0
        self.speed = 2         # index into SPEEDS
        self.result = None

    def toggle(self, result) -> None:
        self.on = not self.on
        self.panel.animate.set_text(ui("panel.animate_on" if self.on else "panel.animate_off"))
        if self.on:  # the keys, where they can be seen
            self.say("anim_keys", speed=SPEEDS[self.speed])
        if self.on and result is not None:
            self.start(result)
        elif not self.on:
            self.stop()

    def start(self, result) -> None:
        """Play ``result``'s explored order from the start; the readout waits for its end."""
        self.result = result
        self.playing, self.paused, self.index, self.carry = True, False, 0, 0.0
        self.blank()
        for label in self.panel.readout:
            label.set_text("")
        self.say("anim_start", speed=SPEEDS[self.speed])

    def stop(self) -> None:
        """End a play now (the whole result is drawn)."""
        if self.playing:
            self.playing = False
            self.show_result()

    def drop(self) -> None:
        """Forget a play without drawing (a new result or panel replaces it)."""
        self.playing = False

    def update(self, dt: float) -> None:
        if not self.playing or self.paused or self.result is None:
            return
        self.carry += dt * SPEEDS[self.speed]
        n = int(self.carry)
        if n:
            self.carry -= n
            self._advance(n)

    def _advance(self, n: int) -> None:
        explored = self.result.explored
        nxt = min(len(explored), self.index + n)
        if self.panel.show_explored.get_state():
            self.view.paint(explored[self.index:nxt], C.I_EXPLORED)
        self.index = nxt
        if nxt >= len(explored):
            self.playing = False
            self.show_result()  # the whole result, path included
            self.show_readout()
            self.say("anim_done_path" if self.result.found else "anim_done_none", n=len(explored))

    def key(self, key: str) -> bool:
        """P and N while playing, [ and ] (the speed) whenever Animate is on; True if handled."""
        if key in ("[", "]") and (self.playing or self.on):
            self.speed = max(0, min(len(SPEEDS) - 1, self.speed + (1 if key == "]" else -1)))
            self.say("anim_speed", speed=SPEEDS[self.speed])
            return True
        if not self.playing:
            return False
        if key == "p":
            self.paused = not self.paused
            self.say("anim_paused" if self.paused else "anim_playing")
        elif key == "n":
            self.paused = True
            self._advance(1)
        else:
            return False
        return True
