"""Every file pathbot reads or writes, through one module.

Reading: regular files only, after following symlinks, opened without blocking (a FIFO would
wait for a writer for ever) and read with a bound, for maps, grids, images, key files and
session logs alike. Writing: saves that a kill at any instant cannot break. One file is
written to a temporary file beside it, flushed to disk and renamed over it. A main file with
companions (a map's JSON and its grid): each new companion goes to a *pending* file first,
then the main file (which records their SHA-256) is renamed into place, the commit point,
then the pending files are renamed over the old ones; a load that finds a companion its main
file does not match, and a pending one that does, finishes the save (``read_companion``).
Saves keep the target's permissions and write through symlinks. And the one escaper of text
read from a file, for error messages."""

from __future__ import annotations

import hashlib
import os
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO


# -- reading ---------------------------------------------------------------------------------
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


# -- secrets: key files are never quoted, nor read as something else ---------------------------
_SECRETS: set[str] = set()
SECRET_ENV = "PATHBOT_KEY_FILE"


def mark_secret(path: str | Path) -> None:
    """``path`` holds a secret (a link key): no error ever quotes it."""
    _SECRETS.add(os.path.realpath(path))


def is_key_file(path: str | Path) -> bool:
    """``path`` is (a link to) a key file this process read or $PATHBOT_KEY_FILE names."""
    real = os.path.realpath(path)
    env = os.environ.get(SECRET_ENV)
    return real in _SECRETS or (bool(env) and real == os.path.realpath(env))


def may_be_secret(path: str | Path) -> bool:
    """A key file, or a file like one: private (no one else may read it) and one short line."""
    if is_key_file(path):
        return True
    try:
        st = os.stat(path)
        if not stat.S_ISREG(st.st_mode) or st.st_mode & 0o077 or st.st_size > 4098:
            return False
        with open(path, "rb") as f:
            return f.read(4099).rstrip(b"\r\n").count(b"\n") == 0
    except OSError:
        return False


# -- quoting what was read ---------------------------------------------------------------------
def printable(text: str, limit: int = 200) -> str:
    """``text`` with every non-printable character escaped, cut to ``limit`` characters."""
    out = []
    for c in text[:limit]:
        out.append(c if c.isprintable() else c.encode("unicode_escape").decode("ascii"))
    return "".join(out) + ("…" if len(text) > limit else "")


def quote(value: object, limit: int = 16) -> str:
    """A short, escaped quotation of something read from a file, for error messages (its
    first ``limit`` characters)."""
    text = value if isinstance(value, str) else repr(value)
    return "'" + printable(text, limit) + "'"


# -- writing ---------------------------------------------------------------------------------
def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def target_of(path: Path) -> Path:
    """The file a save really writes: the end of a symlink chain, else the path itself."""
    return Path(os.path.realpath(path)) if path.is_symlink() else path


def pending_path(path: Path) -> Path:
    """Where the next version of a companion file waits for its JSON's commit."""
    t = target_of(path)
    return t.with_name(f".{t.name}.pending")


def _mode_for(target: Path) -> int:
    try:
        return target.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _write_new(final: Path, data: bytes, mode_from: Path) -> None:
    """``data`` into a temporary file beside ``final``, flushed, then renamed to ``final``."""
    folder = final.parent
    clean_stale_temps(final)
    fd, tmp = tempfile.mkstemp(prefix=f".{final.name}.{os.getpid()}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fchmod(f.fileno(), _mode_for(mode_from))
            os.fsync(f.fileno())
        os.replace(tmp, final)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    _fsync_dir(folder)


def clean_stale_temps(final: Path) -> None:
    """Remove the temporary files an interrupted save of ``final`` left behind: those whose
    writer (the pid in their name) is gone."""
    for tmp in final.parent.glob(f".{glob_escape(final.name)}.*.tmp"):
        pid = tmp.name[len(final.name) + 2:].split(".", 1)[0]
        if pid.isdigit() and not _alive(int(pid)):
            try:
                tmp.unlink()
            except OSError:
                pass


def glob_escape(name: str) -> str:
    import glob
    return glob.escape(name)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def atomic_write(path: Path, data: bytes) -> None:
    """Replace one file atomically: after a crash it holds the old bytes or the new."""
    target = target_of(Path(path))
    _write_new(target, data, target)


def save_with_companions(main: Path, main_data: bytes, companions: list[tuple[Path, bytes]]) -> None:
    """Save ``main`` (the JSON, whose bytes name the companions' checksums) and its
    companion files so that a crash leaves the old set or the new one."""
    staged = []
    for path, data in companions:
        target = target_of(Path(path))
        pending = pending_path(target)
        _write_new(pending, data, target)
        staged.append((pending, target))
    atomic_write(main, main_data)  # the commit point
    for pending, target in staged:
        os.replace(pending, target)
        _fsync_dir(target.parent)


def read_companion(path: Path, expected_sha: str | None, read: Callable[[Path], bytes]) -> bytes:
    """A companion file's bytes (``read``, bounded, raising the caller's error); if they are
    not the version its JSON committed and the pending file is, the interrupted save is
    finished first (or, read-only, just used)."""
    data = read(path)
    if not expected_sha or sha256(data) == expected_sha:
        return data
    pending = pending_path(path)
    if not pending.is_file():
        return data  # edited by hand since: take it as it is
    new = read(pending)
    if sha256(new) != expected_sha:
        return data
    try:
        os.replace(pending, target_of(path))
    except OSError:
        pass
    return new
