"""Saves that a kill at any instant cannot break.

One file: written to a temporary file beside it, flushed to disk, renamed over it. A map
that is a JSON file plus a grid file: the new grid goes to a *pending* file first, then the
JSON (which records the new grid's SHA-256) is renamed into place, the commit point, then
the pending grid is renamed over the old one. A load that finds a JSON whose checksum the
grid does not match, and a pending grid that does, finishes the save (``read_companion``).
Saves keep the target's permissions and write through symlinks.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

from .errors import read_bytes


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


def read_companion(path: Path, expected_sha: str | None) -> bytes:
    """A companion file's bytes; if they are not the version its JSON committed and the
    pending file is, the interrupted save is finished first (or, read-only, just used)."""
    data = read_bytes(path)
    if not expected_sha or sha256(data) == expected_sha:
        return data
    pending = pending_path(path)
    if not pending.is_file():
        return data  # edited by hand since: take it as it is
    new = read_bytes(pending)
    if sha256(new) != expected_sha:
        return data
    try:
        os.replace(pending, target_of(path))
    except OSError:
        pass
    return new
