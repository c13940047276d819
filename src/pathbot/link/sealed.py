"""The protected session after authentication (docs/SECURITY.md): every line, both ways, is
``SEQ TAG BODY`` with TAG the first 16 bytes of HMAC-SHA256(session key, DIR SEQ BODY)."""

from __future__ import annotations

import hashlib
import hmac
import re

TAG_BYTES = 16
_HEX = re.compile(rb"[0-9a-f]{%d}" % (2 * TAG_BYTES))


class SealedChannel:
    """One end of a sealed session; ``inbound``/``outbound`` are the direction letters
    (the client reads ``r`` and writes ``c``)."""

    def __init__(self, session_key: bytes, inbound: str = "r", outbound: str = "c") -> None:
        self._key = session_key
        self._in, self._out = inbound.encode(), outbound.encode()
        self.next_in = self.next_out = 0

    def _tag(self, direction: bytes, seq: int, body: bytes) -> bytes:
        msg = direction + b" " + str(seq).encode() + b" " + body
        return hmac.new(self._key, msg, hashlib.sha256).digest()[:TAG_BYTES]

    def seal(self, body: bytes) -> bytes:
        """The line to send for ``body`` (without its line end)."""
        seq = self.next_out
        self.next_out += 1
        return b"%d %s %s" % (seq, self._tag(self._out, seq, body).hex().encode(), body)

    def open(self, line: bytes) -> bytes | None:
        """The body of the next inbound line, or None if it is not exactly that."""
        head = b"%d " % self.next_in
        tag_end = len(head) + 2 * TAG_BYTES
        hex_tag = line[len(head):tag_end]
        if not line.startswith(head) or line[tag_end:tag_end + 1] != b" " or not _HEX.fullmatch(hex_tag):
            return None
        body = line[tag_end + 1:]
        if not hmac.compare_digest(bytes.fromhex(hex_tag.decode()), self._tag(self._in, self.next_in, body)):
            return None
        self.next_in += 1
        return body
