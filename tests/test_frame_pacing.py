"""The frame loop's pace: quiet frames update the widgets at 5 Hz with the time passed, a
frame with an event at once; the window asks SDL for the native framebuffer."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from conftest import ROOT

from pathbot.app.pacing import IDLE_UI_EVERY, FramePacer


@pytest.fixture
def pacer():
    import pygame
    pygame.init()
    p = FramePacer(60)
    p.busy = False
    return p


def test_quiet_frames_update_the_widgets_every_fourth_frame_with_the_time_passed(pacer):
    got = [pacer.ui_dt(0.05, quiet=True) for _ in range(2 * IDLE_UI_EVERY)]
    assert got[:IDLE_UI_EVERY - 1] == [None] * (IDLE_UI_EVERY - 1)
    assert got[IDLE_UI_EVERY - 1] == pytest.approx(0.05 * IDLE_UI_EVERY)  # no time lost
    assert got[-1] == pytest.approx(0.05 * IDLE_UI_EVERY)
    assert pacer.ui_dt(0.05, quiet=True) is None
    assert pacer.ui_dt(0.02, quiet=False) == pytest.approx(0.07)  # an event: at once
    pacer.busy = True  # the last frame changed something: every frame
    assert pacer.ui_dt(0.016, quiet=True) == pytest.approx(0.016)


@pytest.mark.parametrize("given, want", [(None, "0"), ("1", "1")])
def test_the_window_asks_for_the_native_framebuffer_unless_told_otherwise(given, want):
    env = {k: v for k, v in os.environ.items() if k != "SDL_FRAMEBUFFER_ACCELERATION"}
    env.update(SDL_VIDEODRIVER="dummy", SDL_AUDIODRIVER="dummy")
    if given is not None:
        env["SDL_FRAMEBUFFER_ACCELERATION"] = given
    code = ("import os; from pathbot.app.app import App; a = App('maps/m02.json'); "
            "print(os.environ['SDL_FRAMEBUFFER_ACCELERATION']); a.close()")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[-1] == want
