"""A fake robot on loopback for client tests: each connection is served by a handler."""

from __future__ import annotations

import socket
import threading

from pathbot.link.protocol import format_address


class FakeServer:
    """Serves each connection with ``handler(conn, stopped)`` on its own thread, on loopback."""

    def __init__(self, handler, family=socket.AF_INET, host="127.0.0.1") -> None:
        self.sock = socket.socket(family, socket.SOCK_STREAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.sock.bind((host, 0))
        self.sock.listen(8)
        self.host, self.port = host, self.sock.getsockname()[1]
        self.handler = handler
        self.stopped = threading.Event()
        threading.Thread(target=self._accept, daemon=True).start()

    @property
    def address(self) -> str:
        return format_address(self.host, self.port)

    def _accept(self) -> None:
        while not self.stopped.is_set():
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            threading.Thread(target=self._serve, args=(conn,), daemon=True).start()

    def _serve(self, conn: socket.socket) -> None:
        try:
            self.handler(conn, self.stopped)
        except OSError:
            pass
        finally:
            conn.close()

    def close(self) -> None:
        self.stopped.set()
        self.sock.close()


def lines(conn: socket.socket):
    """Request lines; newlines before the first one are skipped, as the robot skips them."""
    buf, started = b"", False
    while True:
        chunk = conn.recv(4096)
        if not chunk:
            return
        buf += chunk
        if not started:
            buf = buf.lstrip(b"\r\n")
            started = bool(buf)
        while b"\n" in buf:
            line, buf = buf.split(b"\n", 1)
            yield line


def line_server(behaviour) -> FakeServer:
    """A FakeServer calling ``behaviour(conn, line)`` per request line; False ends it."""
    def handler(conn, stopped):
        for line in lines(conn):
            if behaviour(conn, line.decode()) is False:
                return
    return FakeServer(handler)
