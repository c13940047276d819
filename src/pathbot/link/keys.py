"""The link key (docs/SECURITY.md): one line of text, read from a key file, and the answer to
the robot's challenge, HMAC-SHA256(key, nonce hex)."""

from __future__ import annotations

import hashlib
import hmac
import os

from ..inputs import InputError, read_input

KEY_ENV = "PATHBOT_KEY_FILE"
MAX_KEY_BYTES = 4096


class KeyFileError(ValueError):
    """The key file is missing, unreadable or not one line."""


def read_key_file(path: str) -> bytes:
    """The key in ``path``: its one line's bytes without the line end."""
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
    return data


def resolve_key(key_file: str | None = None) -> bytes | None:
    """The key from ``key_file``, else from $PATHBOT_KEY_FILE, else None (an open link)."""
    path = key_file or os.environ.get(KEY_ENV)
    return read_key_file(path) if path else None


def key_from_text(text: str) -> bytes | None:
    """A key typed into a field: its UTF-8 bytes, or None when blank."""
    if "\n" in text or "\r" in text:
        raise KeyFileError("a key is one line")
    return text.encode("utf-8") or None


def respond(key: bytes, nonce_hex: str) -> str:
    """The ``auth`` argument for a ``nonce`` reply."""
    return hmac.new(key, nonce_hex.encode("ascii"), hashlib.sha256).hexdigest()
