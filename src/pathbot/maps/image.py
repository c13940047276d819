"""Occupancy images (PNG, BMP): a pixel darker than THRESHOLD is a wall, one cell a pixel.
Decoded and encoded by pygame's image module (SDL_image); the header's size is checked first."""

from __future__ import annotations

import io
import struct
from pathlib import Path

from ..planning import Grid
from .errors import MapError
from .reading import check_size, read_bytes

THRESHOLD = 128  # grey level of pygame.transform.grayscale (0 black .. 255 white): darker is a
# wall; a pixel with alpha below 128 is free
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def image_kind(head: bytes) -> str | None:
    """``png``, ``bmp`` or None, from a file's first bytes."""
    if head.startswith(PNG_MAGIC):
        return "png"
    if head.startswith(b"BM") and len(head) >= 26:
        return "bmp"
    return None


def declared_size(path: Path, data: bytes) -> tuple[int, int]:
    """Width and height from the PNG IHDR or the BMP info header, before decoding."""
    kind = image_kind(data)
    try:
        if kind == "png":
            w, h = struct.unpack(">II", data[16:24])
        elif kind == "bmp":
            w, h = struct.unpack("<ii", data[18:26])
        else:
            raise MapError(path, "not a PNG or BMP image")
    except struct.error:
        raise MapError(path, "truncated image header") from None
    return abs(w), abs(h)


def check_png(path: Path, data: bytes) -> None:
    """Every chunk's CRC and the image data's compression, so that a corrupt PNG is one
    MapError and never reaches libpng (which would print a line of its own)."""
    import zlib
    pos, idat = len(PNG_MAGIC), zlib.decompressobj()
    out, most = 0, _png_bytes(data)
    while True:
        if pos + 12 > len(data):
            raise MapError(path, "corrupt PNG: it ends before its IEND chunk")
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if len(body) != length or pos + 12 + length > len(data):
            raise MapError(path, f"corrupt PNG: chunk {kind.decode('latin-1')!r} is cut short")
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(kind + body) != crc:
            raise MapError(path, f"corrupt PNG: chunk {kind.decode('latin-1')!r} fails its CRC")
        if kind == b"IDAT":
            try:
                while body:  # bounded: at most a chunk's worth of output at a time
                    out += len(idat.decompress(body, 1 << 20))
                    body = idat.unconsumed_tail
                    if out > most:
                        raise MapError(path, "corrupt PNG: its image data inflates to more than "
                                             "its size holds")
            except zlib.error:
                raise MapError(path, "corrupt PNG: its image data does not decompress") from None
        if kind == b"IEND":
            return
        pos += 12 + length


def _png_bytes(data: bytes) -> int:
    """The most bytes a PNG's image data may inflate to, from its IHDR: a filter byte and
    the pixels of each row (of each interlace pass: at most 7 more bytes a row)."""
    w, h, depth, colour = struct.unpack(">IIBB", data[16:26])
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}.get(colour, 4)
    row = (w * channels * max(depth, 1) + 7) // 8
    return h * (row + 8) + 64


def load_image(path: str | Path) -> Grid:
    """The grid of an occupancy image."""
    import pygame
    path = Path(path)
    data = read_bytes(path)
    w, h = declared_size(path, data)
    check_size(path, w, h)
    if image_kind(data) == "png":
        check_png(path, data)  # else libpng prints its own line before ours
    try:
        surf = pygame.image.load(io.BytesIO(data), f"map.{image_kind(data)}")
    except (pygame.error, ValueError) as e:
        raise MapError(path, f"cannot decode the image: {str(e)[:80]}") from None
    if surf.get_size() != (w, h):
        raise MapError(path, f"header says {w}x{h}, the image is {surf.get_width()}x{surf.get_height()}")
    rgba = pygame.image.tobytes(_grey(surf), "RGBA")
    cells = rgba[0::4].translate(bytes(0 if v < THRESHOLD else 1 for v in range(256)))
    clear = rgba[3::4].translate(bytes(1 if v < 128 else 0 for v in range(256)))
    if 1 in clear:  # transparent pixels are free
        n = len(cells)
        cells = (int.from_bytes(cells, "big") | int.from_bytes(clear, "big")).to_bytes(n, "big")
    grid = Grid(w, h)
    for y in range(h):
        start = (y + 1) * grid.stride + 1
        grid.cells[start:start + w] = cells[y * w:(y + 1) * w]
    return grid


def _grey(surf):
    """The surface in grey levels (luminance), whatever its pixel format."""
    import pygame
    if surf.get_bitsize() < 24:
        full = pygame.Surface(surf.get_size(), pygame.SRCALPHA, 32)
        full.blit(surf, (0, 0))
        surf = full
    return pygame.transform.grayscale(surf)


def image_bytes(grid: Grid, kind: str) -> bytes:
    """PNG or BMP bytes of a grid: black walls on white."""
    import pygame
    rows = bytearray()
    for y in range(grid.height):
        start = (y + 1) * grid.stride + 1
        rows += grid.cells[start:start + grid.width]
    level = bytes(rows).translate(bytes([0] + [255] * 255))
    rgb = bytearray(3 * len(level))
    rgb[0::3] = rgb[1::3] = rgb[2::3] = level
    surf = pygame.image.frombytes(bytes(rgb), (grid.width, grid.height), "RGB")
    out = io.BytesIO()
    pygame.image.save(surf, out, f"map.{kind}")
    return out.getvalue()
