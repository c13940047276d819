"""``pathbot keygen``: a new random link key in a key file."""

from __future__ import annotations

import argparse
import sys


def add_parser(sub) -> None:
    k = sub.add_parser("keygen", help="write a new random link key (128 bits) to a key file",
                       description="Write 32 random hex digits (128 bits) to FILE with mode 0600, "
                                   "for robot-sim --key-file, the robot's Kconfig and the clients' "
                                   "--key-file (docs/SECURITY.md). Never writes over a file.")
    k.add_argument("file")
    k.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..link.keys import KeyFileError, write_key_file
    try:
        write_key_file(args.file)
    except KeyFileError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"wrote a 128-bit key to {args.file} (mode 0600)")
    return 0
