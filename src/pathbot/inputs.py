"""Opening the files pathbot reads as input (maps, grids, images, key files, session logs):
regular files only, after following symlinks, opened without blocking (a FIFO would wait
for a writer for ever) and read with a bound. Every reader goes through here, so that the
next rule of this kind is written once."""

from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import BinaryIO


class InputError(Exception):
    """An input file that cannot be read: its path and why, one line."""

    def __init__(self, path: str | Path, reason: str) -> None:
        super().__init__(f"{path}: {reason}")
        self.path, self.reason = str(path), reason


def open_input(path: str | Path) -> BinaryIO:
    """``path`` opened for reading; InputError unless it is a regular file (symlinks followed)."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise InputError(path, "file not found") from None
    except IsADirectoryError:
        raise InputError(path, "is a directory") from None
    except ValueError:  # an embedded NUL byte
        raise InputError(path, "the file name holds a NUL byte") from None
    except OSError as e:
        raise InputError(path, e.strerror or str(e)) from None
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise InputError(path, "is a directory")
        if not stat.S_ISREG(mode):
            kind = "a FIFO" if stat.S_ISFIFO(mode) else "a device" if (
                stat.S_ISCHR(mode) or stat.S_ISBLK(mode)) else "a socket" if stat.S_ISSOCK(mode) \
                else "not a regular file"
            raise InputError(path, f"is {kind}, not a regular file" if kind.startswith("a ")
                             else kind)
        os.set_blocking(fd, True)
        return os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise


def read_input(path: str | Path, limit: int) -> bytes:
    """The bytes of ``path``, at most ``limit``; InputError if it holds more."""
    with open_input(path) as f:
        data = f.read(limit + 1)
    if len(data) > limit:
        raise InputError(path, f"larger than {_size(limit)}")
    return data


def _size(n: int) -> str:
    return f"{n // (1024 * 1024)} MiB" if n >= 1024 * 1024 else f"{n} bytes"


def others_can_read(path: str | Path) -> bool:
    """True if the file's mode lets its group or others read it (a key file should not)."""
    try:
        return bool(os.stat(path).st_mode & (stat.S_IRGRP | stat.S_IROTH))
    except OSError:
        return False
