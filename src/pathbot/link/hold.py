"""Hold-to-drive: a manual drive command repeats while its key is held and stops on release.

The robot stops by itself when drive commands stop coming (its deadman, 500 ms by
default), so a held key is resent well inside that; releasing it sends the stop.
"""

from __future__ import annotations

REPEAT_S = 0.15
STOP = "noMovment"


class HeldDrive:
    """Which drive command is held and when it is due again; it says what to send, sends nothing."""

    def __init__(self, repeat_s: float = REPEAT_S) -> None:
        self.repeat_s = repeat_s
        self.cmd: str | None = None
        self.last_sent = 0.0

    def press(self, cmd: str) -> str:
        """Hold ``cmd``; returns it, to send now."""
        self.cmd = cmd
        return cmd

    def release(self, cmd: str) -> str | None:
        """The stop command if ``cmd`` was the one held, else None (another key is held)."""
        if self.cmd != cmd:
            return None
        self.cmd = None
        return STOP

    def sent(self, now: float) -> None:
        """Note that a drive command went out at ``now`` (held or not)."""
        self.last_sent = now

    def due(self, now: float) -> str | None:
        """The held command if it is time to send it again, else None."""
        return self.cmd if self.cmd and now - self.last_sent > self.repeat_s else None
