"""``pathbot figures``: the thesis's chapter 6 planner figures, reproduced."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def add_parser(sub) -> None:
    f = sub.add_parser("figures", help="reproduce the thesis's chapter 6 planner figures",
                       description="Plan Figs 6.17-6.24 on the thesis's map05 and map06 with its "
                                   "settings; write one PNG panel each, figures.png and table.md.")
    f.add_argument("folder", nargs="?", default="../shared/seed/maps",
                   help="the thesis's maps folder (default ../shared/seed/maps)")
    f.add_argument("--out", default="out/figures", help="folder to write (default out/figures)")
    f.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..app.figures import FIGURES, reproduce
    folder = Path(args.folder)
    missing = [n for n in ("m05.json", "m06.json") if not (folder / n).is_file()]
    if missing:
        print(f"error: {folder}: no {' or '.join(missing)}. The thesis's maps are its own, not "
              "bundled: clone github.com/damianbie/projektInzynierskiMechatronika and give its "
              "maps folder (pathbot figures CLONE/algorytm/maps)", file=sys.stderr)
        return 2
    for line in reproduce(folder, args.out):
        print(line)
    print(f"wrote {len(FIGURES)} panels, figures.png and table.md to {args.out}")
    return 0
