"""Animated GIFs of the window through Pillow: frames at a chosen rate and width, and a file
that stays under a chosen size (frames dropped, then scaled down, and the result says so)."""

from __future__ import annotations

import io
import math
from dataclasses import dataclass
from pathlib import Path

import pygame

from ..files import atomic_write

MAX_FRAMES = 600  # frames kept in memory; past it every other one goes and the rate halves
MAX_FRAME_MS = 10_000  # a frame is shown at most this long (the format holds 65.5 s)


@dataclass(frozen=True)
class GifSettings:
    """Frames a second, width in pixels (the height follows), the largest file in MB, and
    what is recorded: the map view or the whole window."""

    fps: float = 10.0
    width: int = 480
    max_mb: float = 8.0
    view: str = "map"

    def __post_init__(self) -> None:
        if not (math.isfinite(self.fps) and 0.5 <= self.fps <= 50):
            raise ValueError("--gif-fps takes 0.5 to 50 frames a second")
        if not 32 <= self.width <= 4096:
            raise ValueError("--gif-width takes 32 to 4096 pixels")
        if not (math.isfinite(self.max_mb) and 0.05 <= self.max_mb <= 1024):
            raise ValueError("--gif-max-mb takes 0.05 to 1024")
        if self.view not in ("map", "window"):
            raise ValueError("--gif-view is map or window")


@dataclass
class GifResult:
    path: Path
    frames: int
    size: tuple[int, int]
    bytes: int
    notes: list[str]

    def line(self) -> str:
        note = f" ({'; '.join(self.notes)})" if self.notes else ""
        return (f"wrote {self.path}: {self.frames} frames, {self.size[0]}x{self.size[1]}, "
                f"{self.bytes / 1e6:.2f} MB{note}")


class GifRecorder:
    """Collects frames from pygame surfaces; ``write`` encodes them."""

    def __init__(self, settings: GifSettings) -> None:
        from PIL import Image  # noqa: F401  (fail at once, not at the end, without Pillow)
        self.settings = settings
        self.interval = 1.0 / settings.fps
        self.frames: list = []
        self.notes: list[str] = []
        self._next: float | None = None

    def plan(self, duration: float) -> None:
        """A play of ``duration`` seconds is coming: a frame rate at which it fits MAX_FRAMES,
        so that a long log is not drawn frame by frame only to be thinned."""
        if duration / self.interval > MAX_FRAMES:
            self.interval = duration / (MAX_FRAMES - 1)
            self.notes.append(f"{duration:g} s played in {MAX_FRAMES} frames, "
                              f"{1 / self.interval:.3g} frames/s")
        if self.interval * 1000 > MAX_FRAME_MS:
            self.notes.append(f"each frame shown {MAX_FRAME_MS / 1000:g} s, faster than it was")

    def capture(self, surface: pygame.Surface, t: float) -> bool:
        """Keep a frame of ``surface`` if one is due at time ``t`` (seconds); True if kept."""
        if self._next is not None and t < self._next - 1e-9:
            return False
        self._next = (t if self._next is None else self._next) + self.interval
        if self._next < t:  # a slow frame: do not catch up with a burst
            self._next = t + self.interval
        self.frames.append(self._image(surface))
        if len(self.frames) > MAX_FRAMES:
            self.frames = self.frames[::2]
            self.interval *= 2
            self._next = t + self.interval
            self.notes.append(f"over {MAX_FRAMES} frames: every other dropped, "
                              f"{1 / self.interval:.3g} frames/s")
        return True

    def _image(self, surface: pygame.Surface):
        from PIL import Image
        w, h = surface.get_size()
        img = Image.frombytes("RGB", (w, h), pygame.image.tobytes(surface, "RGB"))
        width = self.settings.width
        height = max(1, round(h * width / w))
        return img.resize((width, height), Image.Resampling.BILINEAR)

    def write(self, path: str | Path) -> GifResult:
        """Encode and write (atomically); frames are dropped, then scaled, to fit max_mb."""
        if not self.frames:
            raise ValueError("no frames were recorded")
        path = Path(path)
        frames, interval, notes = list(self.frames), self.interval, list(self.notes)
        limit = int(self.settings.max_mb * 1e6)
        while True:
            data = _encode(frames, interval)
            if len(data) <= limit:
                break
            if len(frames) > 20:
                frames, interval = frames[::2], interval * 2
                notes.append(f"over {self.settings.max_mb:g} MB: every other frame dropped")
            elif frames[0].width > 64:
                size = (frames[0].width * 3 // 4, max(1, frames[0].height * 3 // 4))
                frames = [f.resize(size) for f in frames]
                notes.append(f"over {self.settings.max_mb:g} MB: scaled to {size[0]}x{size[1]}")
            else:
                raise ValueError(f"cannot fit {self.settings.max_mb:g} MB")
        atomic_write(path, data)
        written = _frame_count(data)
        if written < len(frames):  # Pillow merges a frame identical to the one before it
            notes.append(f"{len(frames) - written} unchanged frames merged into the one before")
        return GifResult(path, written, frames[0].size, len(data), notes)


def _encode(frames: list, interval: float) -> bytes:
    """One shared palette without dithering: a frame then differs from the one before only
    where the picture changed, and the GIF stores only that part."""
    from PIL import Image
    picks = frames[::max(1, len(frames) // 8)][:8] + [frames[-1]]  # colours from the whole run
    w, h = picks[0].size
    sheet = Image.new("RGB", (w, h * len(picks)))
    for i, f in enumerate(picks):
        sheet.paste(f, (0, i * h))
    palette = sheet.quantize(colors=255, dither=Image.Dither.NONE)
    frames = [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
    buf = io.BytesIO()
    frames[0].save(buf, format="GIF", save_all=True, append_images=frames[1:],
                   duration=min(MAX_FRAME_MS, max(20, round(interval * 1000))), loop=0, optimize=False)
    return buf.getvalue()


def _frame_count(data: bytes) -> int:
    from PIL import Image
    with Image.open(io.BytesIO(data)) as im:
        return im.n_frames
