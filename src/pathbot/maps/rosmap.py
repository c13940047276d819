"""ROS map_server maps: a YAML file (image, resolution, origin, thresholds, negate, mode) and a PGM.

The YAML reader handles the flat ``key: value`` files that map_server writes; it needs no
YAML library. ``origin`` is the pose of the image's lower-left pixel, so the image's top
row is the grid's row 0 (the grid frame has y down) and the last row in ROS metres.
"""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

from ..files import quote, read_companion, save_with_companions, sha256
from ..planning import Grid
from .errors import MapError
from .reading import check_size, child_path, read_bytes, read_text

KEYS = ("image", "resolution", "origin", "occupied_thresh", "free_thresh", "negate", "mode")


def _value(text: str, nested: bool = False):
    """A YAML scalar, or a flat list of them (``origin: [x, y, yaw]``); ValueError for a list
    inside a list or a number of more than 100 digits."""
    text = text.strip()
    if text.startswith("[") and text.endswith("]"):
        if nested:
            raise ValueError("a list inside a list")
        return [_value(v, True) for v in text[1:-1].split(",") if v.strip()]
    if len(text) > 100 and text.lstrip("+-").replace(".", "", 1).isdigit():
        raise ValueError(f"a number of {len(text)} digits")
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "'\"":
        return text[1:-1]
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


def parse_yaml(text: str, path: str | Path) -> dict[str, tuple[object, int]]:
    """``key: value`` lines to {key: (value, line)}; comments and blank lines are skipped."""
    out: dict[str, tuple[object, int]] = {}
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].rstrip()
        if not line.strip():
            continue
        if ":" not in line:
            raise MapError(path, f"expected 'key: value', got {quote(raw.strip())}", n)
        key, val = line.split(":", 1)
        try:
            out[key.strip()] = (_value(val), n)
        except ValueError as e:
            raise MapError(path, f"{key.strip()}: expected a number, a text or a flat list, got {e}",
                           n) from None
    return out


def read_pgm(path: Path, expected_sha: str | None = None) -> tuple[int, int, int, list[int]]:
    """(width, height, maxval, pixels row by row) of a P5 (binary) or P2 (ASCII) PGM file;
    with the checksum its YAML committed, an interrupted save is finished first."""
    data = read_companion(path, expected_sha, read_bytes) if expected_sha else read_bytes(path)
    tokens: list[bytes] = []
    pos = 0
    while len(tokens) < 4:
        while pos < len(data) and data[pos:pos + 1].isspace():
            pos += 1
        if pos < len(data) and data[pos:pos + 1] == b"#":
            while pos < len(data) and data[pos:pos + 1] not in (b"\n", b"\r"):
                pos += 1
            continue
        start = pos
        while pos < len(data) and not data[pos:pos + 1].isspace():
            pos += 1
        if start == pos:
            raise MapError(path, "truncated PGM header", 1)
        tokens.append(data[start:pos])
    magic = tokens[0]
    if magic not in (b"P5", b"P2"):
        raise MapError(path, f"not a PGM image (magic {quote(magic[:4])}, expected P5 or P2)", 1)
    try:
        w, h, maxval = (int(t) for t in tokens[1:4])
    except ValueError:
        raise MapError(path, "bad PGM header numbers", 1) from None
    if not 0 < maxval < 65536:
        raise MapError(path, f"bad PGM maxval {maxval}", 1)
    check_size(path, w, h, 1)
    if magic == b"P5":
        body = data[pos + 1:]
        size = 2 if maxval > 255 else 1
        if len(body) < w * h * size:
            raise MapError(path, f"PGM has {len(body)} bytes of pixels, expected {w * h * size}")
        if size == 1:
            pixels = list(body[:w * h])
        else:
            pixels = [body[2 * i] << 8 | body[2 * i + 1] for i in range(w * h)]
    else:
        values = data[pos:].split()
        if len(values) < w * h:
            raise MapError(path, f"PGM has {len(values)} pixels, expected {w * h}")
        try:
            pixels = [int(v) for v in values[:w * h]]
        except ValueError:
            raise MapError(path, "PGM pixel that is not a number") from None
    bad = next((i for i, v in enumerate(pixels) if not 0 <= v <= maxval), None)
    if bad is not None:
        raise MapError(path, f"pixel {bad % w},{bad // w} is {pixels[bad]}, not 0..{maxval}")
    return w, h, maxval, pixels


def load_ros_map(path: str | Path) -> tuple[Grid, float]:
    """Read a map_server YAML and its image; returns (grid, resolution in metres per cell)."""
    path = Path(path)
    text = read_text(path)
    fields = parse_yaml(text, path)
    sha = next((line[len(SHA_COMMENT):].strip() for line in text.splitlines()
                if line.startswith(SHA_COMMENT)), None)

    def get(key: str, kind, default=None):
        if key not in fields:
            if default is None:
                raise MapError(path, f"missing key {quote(key)}", None)
            return default
        v, line = fields[key]
        ok = isinstance(v, kind) and not isinstance(v, bool)
        if kind is float and isinstance(v, int):
            v, ok = float(v), True
        if not ok or (isinstance(v, float) and not math.isfinite(v)):
            raise MapError(path, f"{key}: expected {kind.__name__}, got {quote(v)}", line)
        return v

    image = get("image", str)
    res = get("resolution", float)
    if res <= 0:
        raise MapError(path, f"resolution must be positive, got {res}", fields["resolution"][1])
    occ = get("occupied_thresh", float, 0.65)
    if not 0.0 <= occ <= 1.0:
        raise MapError(path, f"occupied_thresh must be 0..1, got {occ}", fields["occupied_thresh"][1])
    free = get("free_thresh", float, 0.196)
    if not 0.0 <= free <= 1.0:
        raise MapError(path, f"free_thresh must be 0..1, got {free}", fields["free_thresh"][1])
    negate = get("negate", int, 0)
    if negate not in (0, 1):
        raise MapError(path, f"negate must be 0 or 1, got {negate}", fields["negate"][1])
    mode = get("mode", str, "trinary")
    if mode not in ("trinary", "scale", "raw"):
        raise MapError(path, f"mode must be trinary, scale or raw, got {quote(mode)}", fields["mode"][1])
    w, h, maxval, pixels = read_pgm(child_path(path, image, "image"), sha)
    grid = Grid(w, h)
    table = {}
    for i, v in enumerate(pixels):
        cost = table.get(v)
        if cost is None:
            cost = table[v] = pixel_cost(v, maxval, negate, mode, free, occ)
        if cost == 0:
            grid.set_blocked(i % w, i // w)
        elif cost > 1:
            grid.set_cost(i % w, i // w, cost)
    return grid, float(res)


MAX_GREY_COST = 99


def pixel_cost(v: int, maxval: int, negate: int, mode: str, free: float, occ: float) -> int:
    """A pixel's cell: 0 a wall, else its traversal cost (docs/MAP_FORMAT.md, *ROS maps*).

    The occupancy p is (maxval - v) / maxval (v / maxval with negate; v / 100 in raw mode,
    where values over 100 are unknown). Below free_thresh a cell is free (cost 1); at or above
    occupied_thresh a wall. Between the two, trinary mode calls it unknown (a wall), while
    scale and raw read it as a cost rising from 2 to MAX_GREY_COST, as Nav2 reads grey levels.
    """
    if mode == "raw":
        if v > 100:
            return 0
        p = v / 100
    else:
        p = v / maxval if negate else (maxval - v) / maxval
    if p < free:
        return 1
    if p >= occ or mode == "trinary":
        return 0
    return min(MAX_GREY_COST, 2 + int((MAX_GREY_COST - 1) * (p - free) / (occ - free)))


SHA_COMMENT = "# pathbot image sha256: "


def grey_round_trips(cost: int) -> bool:
    """Whether a cost written as a grey level reads back as itself."""
    return pixel_cost(_grey_levels()[cost], 255, 0, "scale", 0.196, 0.65) == cost


@cache
def _grey_levels() -> dict[int, int]:
    """For each cost 1..255, the 8-bit grey level that reads back as the nearest cost in scale
    mode with the thresholds pathbot writes (costs over MAX_GREY_COST read back as it)."""
    back: dict[int, int] = {}
    for v in range(255, -1, -1):  # lighter first: the lightest grey of each cost
        c = pixel_cost(v, 255, 0, "scale", 0.196, 0.65)
        if c and c not in back:
            back[c] = v
    return {c: back[min(back, key=lambda k: (abs(k - c), k))] for c in range(1, 256)}


def save_ros_map(grid: Grid, resolution: float, path: str | Path) -> None:
    """Write ``NAME.yaml`` and ``NAME.pgm`` (P5; 0 occupied, 254 free) as one crash-safe
    pair (``pathbot.files``): a kill at any instant leaves the old pair or the new one."""
    path = Path(path)
    pgm = path.with_suffix(".pgm")
    header = f"P5\n# pathbot\n{grid.width} {grid.height}\n255\n".encode("ascii")
    weighted = grid.weighted
    grey = _grey_levels() if weighted else {}
    body = bytes(grey.get(grid.cost(x, y), 254) if grid.is_free(x, y) else 0
                 for y in range(grid.height) for x in range(grid.width))
    image = header + body
    # the image's checksum in a comment (map_server ignores it): the YAML is the commit point
    yaml = (f"image: {pgm.name}\nresolution: {resolution}\norigin: [0.0, 0.0, 0.0]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
            f"mode: {'scale' if weighted else 'trinary'}\n"
            f"{SHA_COMMENT}{sha256(image)}\n")
    save_with_companions(path, yaml.encode("ascii"), [(pgm, image)])
