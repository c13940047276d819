"""The animated search, PathFinding.js's signature: the explored cells appear in the order the
search closed them, at a chosen speed, with pause and single steps; the path appears when
the search ends. Keys: P pause or resume, N one step, [ and ] slower and faster."""

from __future__ import annotations

from . import colors as C
from .lang import ui

SPEEDS = (25, 100, 400, 1600, 6400, 25600)  # cells a second


class AnimationMixin:
    """Animated-search state and actions of :class:`pathbot.app.app.App`."""

    animate = False     # the Animate toggle: every plan is played
    animating = False   # a play is running
    anim_paused = False
    anim_index = 0
    anim_carry = 0.0
    anim_speed = 2  # index into SPEEDS

    def toggle_animation(self) -> None:
        self.animate = not self.animate
        self.panel.animate.set_text(ui("panel.animate_on" if self.animate else "panel.animate_off"))
        if self.animate:  # the keys, where they can be seen
            self.set_status("anim_keys", speed=SPEEDS[self.anim_speed])
        if self.animate and self.result is not None:
            self.start_animation()
        elif not self.animate:
            self.stop_animation()

    def start_animation(self) -> None:
        """Play the last result's explored order from the start; the readout waits for its end."""
        self.animating, self.anim_paused, self.anim_index, self.anim_carry = True, False, 0, 0.0
        self.view.rebuild(self.doc.grid, self.inflated, [], [])
        for label in self.panel.readout:
            label.set_text("")
        self.set_status("anim_start", speed=SPEEDS[self.anim_speed])

    def stop_animation(self) -> None:
        if self.animating:
            self.animating = False
            self._rebuild()

    def update_animation(self, dt: float) -> None:
        if not self.animating or self.anim_paused or self.result is None:
            return
        self.anim_carry += dt * SPEEDS[self.anim_speed]
        n = int(self.anim_carry)
        if n:
            self.anim_carry -= n
            self._advance(n)

    def _advance(self, n: int) -> None:
        explored = self.result.explored
        nxt = min(len(explored), self.anim_index + n)
        if self.panel.show_explored.get_state():
            self.view.paint(explored[self.anim_index:nxt], C.I_EXPLORED)
        self.anim_index = nxt
        if nxt >= len(explored):
            self.animating = False
            self._rebuild()  # the whole result, path included
            self._update_readout()
            self.set_status("anim_done_path" if self.result.found else "anim_done_none",
                            n=len(explored))

    def animation_key(self, key: str) -> bool:
        """P and N while animating, [ and ] (the speed) whenever Animate is on; True if handled."""
        if key in ("[", "]") and (self.animating or self.animate):
            self.anim_speed = max(0, min(len(SPEEDS) - 1, self.anim_speed + (1 if key == "]" else -1)))
            self.set_status("anim_speed", speed=SPEEDS[self.anim_speed])
            return True
        if not self.animating:
            return False
        if key == "p":
            self.anim_paused = not self.anim_paused
            self.set_status("anim_paused" if self.anim_paused else "anim_playing")
        elif key == "n":
            self.anim_paused = True
            self._advance(1)
        else:
            return False
        return True
