"""The link key (docs/SECURITY.md): one line of text, read from a key file, and the
handshake's proofs, HMAC-SHA256(key, "pathbot-auth1 ROLE ROBOT_NONCE CLIENT_NONCE")."""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets
import sys

from ..files import SECRET_ENV, InputError, mark_secret, others_can_read, read_input

KEY_ENV = SECRET_ENV  # the key file the tools read when none is given
MAX_KEY_BYTES = 4096


class KeyFileError(ValueError):
    """The key file is missing, unreadable or not one line."""


def read_key_file(path: str) -> bytes:
    """The key in ``path``: its one line's bytes without the line end."""
    mark_secret(path)
    try:
        data = read_input(path, MAX_KEY_BYTES + 2)
    except InputError as e:
        raise KeyFileError(str(e) if "larger" not in e.reason
                           else f"{path}: key longer than {MAX_KEY_BYTES} bytes") from None
    if data.endswith(b"\n"):
        data = data[:-1]
    if data.endswith(b"\r"):
        data = data[:-1]
    if len(data) > MAX_KEY_BYTES:
        raise KeyFileError(f"{path}: key longer than {MAX_KEY_BYTES} bytes")
    if b"\n" in data or b"\r" in data:
        raise KeyFileError(f"{path}: a key file holds one line")
    if not data:
        raise KeyFileError(f"{path}: the key is empty")
    for warning in key_warnings(path, data):
        print(f"warning: {warning}", file=sys.stderr)
    return data


MIN_KEY_BYTES = 16  # 128 bits when random, as pathbot keygen writes


def key_warnings(path: str, key: bytes) -> list[str]:
    """What is weak about a key file: others can read it, or the key is short."""
    out = []
    if others_can_read(path):
        out.append(f"{path} can be read by other users: chmod 600 {path}")
    if len(key) < MIN_KEY_BYTES:
        out.append(f"{path}: a key of {len(key)} bytes can be guessed; make one of 128 bits "
                   f"with: pathbot keygen FILE")
    return out


def write_key_file(path: str) -> str:
    """A new key file: 128 random bits as 32 hex digits, mode 0600; never over another file."""
    key = secrets.token_hex(16)
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:
        raise KeyFileError(f"{path}: exists already; a new key goes in a new file") from None
    except OSError as e:
        raise KeyFileError(f"{path}: {e.strerror or e}") from None
    with os.fdopen(fd, "w") as f:
        f.write(key + "\n")
    os.chmod(path, 0o600)  # whatever the umask
    return key


def resolve_key(key_file: str | None = None) -> bytes | None:
    """The key from ``key_file``, else from $PATHBOT_KEY_FILE, else None (an open link)."""
    path = key_file or os.environ.get(KEY_ENV)
    return read_key_file(path) if path else None


def key_from_text(text: str) -> bytes | None:
    """A key typed into a field: its UTF-8 bytes, or None when blank."""
    if "\n" in text or "\r" in text:
        raise KeyFileError("a key is one line")
    return text.encode("utf-8") or None


def handshake(key: bytes, role: str, robot_nonce: str, client_nonce: str) -> bytes:
    """The handshake's MAC for ``role`` (client, robot or session), as the robot computes it."""
    message = f"pathbot-auth1 {role} {robot_nonce} {client_nonce}".encode("ascii")
    return hmac.new(key, message, hashlib.sha256).digest()
