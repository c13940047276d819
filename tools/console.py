#!/usr/bin/env python3
"""A command shell to the robot, as in the seed: ``->> `` prompt, ``[server] <reply>`` lines.

Usage: console.py [HOST[:PORT]] [-c "CMD"] [--key-file PATH]. Commands piped on stdin run one
per line. Replies are printed with control bytes escaped, so no server can drive the terminal.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

from pathbot.link import LinkError, RobotClient, RobotError  # noqa: E402
from pathbot.link import tuning as T  # noqa: E402
from pathbot.link.keys import KeyFileError, resolve_key  # noqa: E402
from pathbot.link.protocol import format_address, parse_address, safe_text  # noqa: E402

PROMPT = "->> "
LOCAL_HELP = ("local commands: help (also asks the robot), quit, exit; tune (the parameters as a "
              "table), step L|R SPEED MS (stepTest, waits, prints the samples and rise, overshoot, "
              "settling), selftest (waits, prints each wheel's pulses)")


class BadInput(ValueError):
    """A command that cannot be sent as one protocol line."""


def say(text: str, err: bool = False) -> None:
    print(safe_text(text), file=sys.stderr if err else sys.stdout, flush=True)


class Session:
    """One connection; each command prints exactly the robot's reply line."""

    def __init__(self, host: str, port: int, timeout: float, key: bytes | None) -> None:
        self.client = RobotClient(host, port, timeout, key=key).connect()
        self.failed = False

    def run(self, line: str) -> bool:
        """Send one command and print its reply; False once the session should end."""
        line = line.strip(" \t")
        if not line:
            return True
        if line in ("quit", "exit"):
            return False
        if line == "help":
            say(LOCAL_HELP)
        words = line.split()
        if words[0] in LOCAL:
            return self.local(words)
        try:
            reply = self.client.request(line)
        except RobotError as e:
            reply = f"error {e.reason}"
        except LinkError as e:
            say(f"[console] {e}", err=True)
            self.failed = True
            return False
        say(f"[server] {reply}")
        return line != "close"

    def local(self, words: list[str]) -> bool:
        """tune, step, selftest: several requests, printed as a table."""
        try:
            LOCAL[words[0]](self.client, words[1:])
        except RobotError as e:
            say(f"[server] error {e.reason}")
        except (ValueError, TypeError) as e:
            say(f"[console] {words[0]}: {e}", err=True)
        except LinkError as e:
            say(f"[console] {e}", err=True)
            self.failed = True
            return False
        return True


def tune(client: RobotClient, _args: list[str]) -> None:
    for p in T.params(client):
        say(f"{p.name:20} {p.value:>12.6g} {p.unit:10} {p.low:g}..{p.high:g}")
    say("set one with: setParam NAME VALUE; keep them with: saveParams")


def step(client: RobotClient, args: list[str]) -> None:
    if len(args) != 3:
        raise ValueError("takes L|R SPEED MS")
    r = T.step_test(client, args[0], float(args[1]), int(args[2]))
    say(f"{'t s':>6} {'setpoint':>9} {'speed':>9} {'duty':>6}")
    for s in r.samples:
        say(f"{s.t:6.2f} {s.setpoint:9.3f} {s.speed:9.3f} {s.duty:6.3f}")
    m = r.metrics()
    say("  ".join(f"{k}={'-' if v is None else f'{v:.3g}'}" for k, v in m.items()))


def selftest(client: RobotClient, _args: list[str]) -> None:
    r = T.self_test(client)
    for w in ("L", "R"):
        say(f"{w}: pulses forward,back {r[w]['pulses']}  direction {r[w]['dir']}  "
            f"pulses a motor turn {r[w]['ppr']} (configured {r['robot']['configured_ppr']})")


LOCAL = {"tune": tune, "step": step, "selftest": selftest}


def check_line(text: str, where: str) -> str:
    """One command line, or BadInput naming where it came from."""
    if "\n" in text or "\r" in text:
        raise BadInput(f"{where}: a command is one line (it holds a line break or CR)")
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        raise BadInput(f"{where}: not UTF-8 text") from None
    return text


def stdin_lines():
    """Commands from a pipe: UTF-8, one per line (a CRLF line end is fine)."""
    for n, raw in enumerate(sys.stdin.buffer, 1):
        raw = raw.removesuffix(b"\n").removesuffix(b"\r")
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError:
            raise BadInput(f"stdin line {n}: not UTF-8 text") from None
        yield check_line(text, f"stdin line {n}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Command shell to the pathbot robot (docs/PROTOCOL.md).")
    ap.add_argument("address", nargs="?", default="127.0.0.1:3333",
                    help="HOST[:PORT] or [IPV6]:PORT (default 127.0.0.1:3333)")
    ap.add_argument("-c", "--command", action="append", help="run this command and exit (repeatable)")
    ap.add_argument("--timeout", type=float, default=3.0, help="seconds to wait for a reply")
    ap.add_argument("--key-file", help="the robot's link key, one line (default $PATHBOT_KEY_FILE)")
    args = ap.parse_args(argv)
    try:
        host, port = parse_address(args.address)
    except ValueError as e:
        say(f"[console] cannot connect: {e}", err=True)
        return 1
    try:
        commands = [check_line(c, "-c") for c in args.command or []]
        key = resolve_key(args.key_file)
    except (BadInput, KeyFileError) as e:
        say(f"[console] {e}", err=True)
        return 1
    try:
        session = Session(host, port, args.timeout, key)
    except LinkError as e:
        say(f"[console] cannot connect: {e}", err=True)
        return 1
    try:
        return _serve(session, args, commands, format_address(host, port))
    except BadInput as e:
        say(f"[console] {e}", err=True)
        return 1
    finally:
        session.client.close()


def _serve(session: Session, args: argparse.Namespace, commands: list[str], where: str) -> int:
    if args.command:
        for cmd in commands:
            if not session.run(cmd):
                break
    elif not sys.stdin.isatty():
        for line in stdin_lines():
            if not session.run(line):
                break
    else:
        _interactive(session, where)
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
    say(f"Connected to {where}. Type help for the robot's commands, quit to leave.")
    while True:
        try:
            line = input(PROMPT)
        except (EOFError, KeyboardInterrupt):
            print()
            break
        except UnicodeDecodeError:
            say("[console] that line is not UTF-8 text; nothing was sent", err=True)
            continue
        try:
            check_line(line, "input")
        except BadInput as e:
            say(f"[console] {e}; nothing was sent", err=True)
            continue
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
