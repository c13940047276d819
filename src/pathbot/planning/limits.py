"""Limits on one search: at most so many expansions, at most so many seconds."""

from __future__ import annotations

import time
from dataclasses import dataclass


class SearchLimit(Exception):
    """The search was ended by a limit before it found a path or proved there is none."""


@dataclass
class Budget:
    """Counts a search's expansions and ends it (SearchLimit) past a limit; 0 is no limit."""

    max_expansions: int = 0
    time_limit: float = 0.0

    def __post_init__(self) -> None:
        self.count = 0
        self._deadline = time.perf_counter() + self.time_limit if self.time_limit > 0 else 0.0

    def spend(self) -> None:
        """One expansion; raises SearchLimit once over a limit (the clock read every 256)."""
        self.count += 1
        if self.max_expansions and self.count > self.max_expansions:
            raise SearchLimit(f"{self.max_expansions} expansions")
        if self._deadline and not self.count & 255 and time.perf_counter() > self._deadline:
            raise SearchLimit(f"{self.time_limit:g} s")
