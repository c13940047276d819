#!/usr/bin/env python3
"""A command shell to the robot, as in the seed: ``->> `` prompt, ``[server] <reply>`` lines.

Usage: console.py [HOST[:PORT]] [-c "CMD"]. Commands piped on stdin run one per line.
"""

from __future__ import annotations

import argparse
import socket
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

PROMPT = "->> "
LOCAL_HELP = "local commands: help (also asks the robot), quit, exit"


class Session:
    """One connection; each command prints exactly the robot's reply line."""

    def __init__(self, host: str, port: int, timeout: float) -> None:
        from pathbot.link import RobotClient
        self.client = RobotClient(host, port, timeout).connect()
        self.failed = False

    def run(self, line: str) -> bool:
        """Send one command and print its reply; False once the session should end."""
        from pathbot.link import LinkError, RobotError
        line = line.strip()
        if not line:
            return True
        if line in ("quit", "exit"):
            return False
        if line == "help":
            print(LOCAL_HELP)
        try:
            reply = self.client.request(line)
        except RobotError as e:
            reply = f"error {e.reason}"
        except LinkError as e:
            print(f"[console] {e}", file=sys.stderr)
            self.failed = True
            return False
        print(f"[server] {reply}", flush=True)
        return line != "close"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Command shell to the pathbot robot (docs/PROTOCOL.md).")
    ap.add_argument("address", nargs="?", default="127.0.0.1:3333",
                    help="HOST[:PORT] (default 127.0.0.1:3333)")
    ap.add_argument("-c", "--command", action="append", help="run this command and exit (repeatable)")
    ap.add_argument("--timeout", type=float, default=3.0, help="seconds to wait for a reply")
    args = ap.parse_args(argv)
    from pathbot.link import LinkError
    from pathbot.link.protocol import parse_address
    try:
        host, port = parse_address(args.address)
        session = Session(host, port, args.timeout)
    except (ValueError, LinkError, socket.gaierror) as e:
        print(f"[console] cannot connect: {e}", file=sys.stderr)
        return 1
    if args.command:
        for cmd in args.command:
            if not session.run(cmd):
                break
    elif not sys.stdin.isatty():
        for line in sys.stdin:
            if not session.run(line):
                break
    else:
        _interactive(session, f"{host}:{port}")
    session.client.close()
    return 1 if session.failed else 0


def _interactive(session: Session, where: str) -> None:
    try:
        import readline  # line editing and history
        hist = Path.home() / ".pathbot_console_history"
        try:
            readline.read_history_file(hist)
        except OSError:
            pass
        import atexit
        atexit.register(lambda: _save_history(readline, hist))
    except ImportError:
        pass
    print(f"Connected to {where}. Type help for the robot's commands, quit to leave.")
    while True:
        try:
            line = input(PROMPT)
        except (EOFError, KeyboardInterrupt):
            print()
            break
        if not session.run(line):
            break


def _save_history(readline, path: Path) -> None:
    try:
        readline.set_history_length(1000)
        readline.write_history_file(path)
    except OSError:
        pass


if __name__ == "__main__":
    sys.exit(main())
