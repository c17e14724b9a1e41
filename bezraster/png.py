"""PNG encoding of a canvas: the one encoder (Canvas.save, batch renders, tiles).

Every PNG carries a ``Software`` chunk naming bezraster and its version, and
the caller's text chunks (tEXt when ASCII, else iTXt, which holds UTF-8: a
file name in any script).

Written with numpy and zlib rather than through Pillow: importing Pillow's
PNG plugin costs 40-80 ms, a tenth of a warm process that draws and saves
(docs/first-use.md).

Rows are stored unfiltered (PNG filter 0) while a row fits deflate's
32 KiB window, so that deflate matches each row against the one above it.
On renders (bench scenes a, b, e, h and the gradient p1, 1024 px wide) that
made files 8-78 % smaller than the adaptive filtering libpng and Pillow use
(a: 469,882 bytes against Pillow's 508,437; p1: 41,664 against 192,912),
in less time, since the filters turn flat colours and the shifted rows of
gradients into residuals that deflate matches worse.  Wider rows are
Up-filtered (filter 2), which keeps that vertical match within reach.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np

#: zlib level for PNGs. Measured on 512-1280 px renders: level 9 is 3 to 9
#: times slower than 6 for 2 to 4 % smaller files; level 6 is Pillow's default.
PNG_COMPRESS_LEVEL = 6

#: Rows wider than deflate's window are Up-filtered (module notes).
DEFLATE_WINDOW = 1 << 15

#: Bytes of rows filtered at once: bounds the encoder's scratch memory.
CHUNK_BYTES = 1 << 22

SIGNATURE = b"\x89PNG\r\n\x1a\n"
BYTES_PER_PIXEL = 4


def encode_png(canvas, text: dict[str, str] | None = None) -> bytes:
    """PNG bytes of a canvas (anything with ``to_array()``: straight RGBA
    uint8, rows top to bottom), with the text chunks."""
    from . import __version__
    rgba = np.ascontiguousarray(canvas.to_array(), dtype=np.uint8)
    height, width = rgba.shape[:2]
    chunks = [_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))]
    for key, value in {"Software": f"bezraster {__version__}", **(text or {})}.items():
        chunks.append(_text_chunk(key, value))
    chunks.append(_chunk(b"IDAT", _deflated_rows(rgba.reshape(height, width * BYTES_PER_PIXEL))))
    chunks.append(_chunk(b"IEND", b""))
    return SIGNATURE + b"".join(chunks)


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + \
        struct.pack(">I", zlib.crc32(data, zlib.crc32(kind)) & 0xFFFFFFFF)


def _text_chunk(key: str, value: str) -> bytes:
    """tEXt for ASCII text (Latin-1 by the PNG standard), else iTXt (UTF-8,
    uncompressed, no language tag)."""
    try:
        keyword = key.encode("latin-1")
    except UnicodeEncodeError:
        keyword = b""
    if not 1 <= len(keyword) <= 79 or b"\0" in keyword:
        raise ValueError(f"PNG text key {key!r}: 1 to 79 Latin-1 characters, no NUL")
    if value.isascii():
        return _chunk(b"tEXt", keyword + b"\0" + value.encode("ascii"))
    return _chunk(b"iTXt", keyword + b"\0\0\0\0\0" + value.encode("utf-8"))


def _deflated_rows(rows: np.ndarray) -> bytes:
    """The zlib stream of the rows, each prefixed by its filter type."""
    deflate = zlib.compressobj(PNG_COMPRESS_LEVEL)
    up = rows.shape[1] > DEFLATE_WINDOW
    out, above = [], np.zeros(rows.shape[1], dtype=np.uint8)
    step = max(1, CHUNK_BYTES // max(1, rows.shape[1]))
    for top in range(0, rows.shape[0], step):
        block = rows[top:top + step]
        lines = np.empty((len(block), rows.shape[1] + 1), dtype=np.uint8)
        lines[:, 0] = 2 if up else 0
        if up:  # residuals mod 256: uint8 arithmetic wraps
            np.subtract(block[:1], above, out=lines[:1, 1:])
            np.subtract(block[1:], block[:-1], out=lines[1:, 1:])
        else:
            lines[:, 1:] = block
        out.append(deflate.compress(lines.tobytes()))
        above = block[-1]
    out.append(deflate.flush())
    return b"".join(out)
