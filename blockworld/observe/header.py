"""A frame's size, checked before it is decoded: at most `MAX_PIXELS`, at least `MIN_SIDE`
pixels a side.

A file's header says how large the image is; a decoder believes it and allocates that much
(a 948 KB PNG can declare 30,000 x 30,000 pixels: 2.7 GB of BGR), and a frame of 200,000 x 1
pixels breaks the reader's resizing. So a frame file's size is read from its header first (a
few bytes: PNG's IHDR, JPEG's SOF marker, BMP's and WebP's headers, TIFF's first IFD), and a
file whose header is not one of these, or declares a size out of bounds, is never decoded.
A stream's frames come decoded (OpenCV's VideoCapture): the size its header declares is
checked before a frame is read, and each decoded frame's size again. 40 megapixels is a
7,700 x 5,200 photo, ten times a 4K frame; 32 pixels is less than a marker needs.
"""

from __future__ import annotations

import struct
from typing import BinaryIO

MAX_PIXELS = 40_000_000
MIN_SIDE = 32
MAX_SEGMENTS = 1000  # JPEG segments read before the frame's SOF marker at most


def size_problem(width: int, height: int) -> str | None:
    """Why a frame of width x height pixels is not read, or None."""
    if width < MIN_SIDE or height < MIN_SIDE:
        return f"{width} x {height} pixels: less than {MIN_SIDE} pixels a side"
    if width * height > MAX_PIXELS:
        return (
            f"{width} x {height} pixels: more than {MAX_PIXELS // 1_000_000} megapixels "
            "(not decoded)"
        )
    return None


def file_problem(path: str) -> str | None:
    """Why the image file at `path` is not decoded (its header, or its size out of bounds),
    or None when it may be."""
    try:
        with open(path, "rb") as handle:
            size = image_size(handle)
    except OSError as err:
        return f"cannot read the file: {err.strerror or err}"
    if size is None:
        return "not a PNG, JPEG, BMP, TIFF or WebP image (its header says no size)"
    return size_problem(*size)


def image_size(handle: BinaryIO) -> tuple[int, int] | None:
    """(width, height) from an image file's header; None for a header this does not know."""
    head = handle.read(32)
    if head.startswith(b"\x89PNG\r\n\x1a\n") and head[12:16] == b"IHDR":
        width, height = struct.unpack(">II", head[16:24])
        return width, height
    if head.startswith(b"\xff\xd8"):
        handle.seek(2)
        return _jpeg(handle)
    if head.startswith(b"BM") and len(head) >= 26:
        header = struct.unpack("<I", head[14:18])[0]
        if header == 12:  # BITMAPCOREHEADER: 16-bit sides
            width, height = struct.unpack("<HH", head[18:22])
        else:
            width, height = struct.unpack("<ii", head[18:26])
        return abs(width), abs(height)  # a negative height: rows top-down
    if head.startswith(b"RIFF") and head[8:12] == b"WEBP":
        return _webp(head + handle.read(8))
    if head[:4] in (b"II*\x00", b"MM\x00*"):
        handle.seek(0)
        return _tiff(handle)
    return None


# JPEG markers that start a frame (SOF0..SOF15 but DHT C4, JPG C8, DAC CC)
_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}


def _jpeg(handle: BinaryIO) -> tuple[int, int] | None:
    for _ in range(MAX_SEGMENTS):
        byte = handle.read(1)
        while byte == b"\xff":  # fill bytes before a marker
            byte = handle.read(1)
        if not byte:
            return None
        marker = byte[0]
        if marker == 0x01 or 0xD0 <= marker <= 0xD8:  # no length: TEM, RSTn, SOI
            continue
        if marker in (0xD9, 0xDA):  # the end, or the scan, before any frame header
            return None
        length_bytes = handle.read(2)
        if len(length_bytes) < 2:
            return None
        length = struct.unpack(">H", length_bytes)[0]
        if marker in _SOF:
            body = handle.read(5)
            if len(body) < 5:
                return None
            height, width = struct.unpack(">HH", body[1:5])
            return width, height
        handle.seek(length - 2, 1)
    return None


def _webp(head: bytes) -> tuple[int, int] | None:
    chunk = head[12:16]
    if chunk == b"VP8 " and head[23:26] == b"\x9d\x01\x2a":
        width, height = struct.unpack("<HH", head[26:30])
        return width & 0x3FFF, height & 0x3FFF
    if chunk == b"VP8L" and head[20:21] == b"\x2f":
        bits = int.from_bytes(head[21:25], "little")
        return (bits & 0x3FFF) + 1, ((bits >> 14) & 0x3FFF) + 1
    if chunk == b"VP8X":
        return int.from_bytes(head[24:27], "little") + 1, int.from_bytes(head[27:30], "little") + 1
    return None


def _tiff(handle: BinaryIO) -> tuple[int, int] | None:
    order = "<" if handle.read(2) == b"II" else ">"
    handle.seek(4)
    offset = struct.unpack(order + "I", handle.read(4))[0]
    handle.seek(offset)
    count_bytes = handle.read(2)
    if len(count_bytes) < 2:
        return None
    found: dict[int, int] = {}
    for _ in range(struct.unpack(order + "H", count_bytes)[0]):
        entry = handle.read(12)
        if len(entry) < 12:
            return None
        tag, kind = struct.unpack(order + "HH", entry[:4])
        if tag in (256, 257):  # ImageWidth, ImageLength: SHORT or LONG
            value = (
                struct.unpack(order + "H", entry[8:10])[0]
                if kind == 3
                else struct.unpack(order + "I", entry[8:12])[0]
            )
            found[tag] = value
    if 256 in found and 257 in found:
        return found[256], found[257]
    return None
