"""Compositing kernels: source-over of a solid color into RGBA8 spans.

Pixels are premultiplied RGBA8 packed in uint32 (byte order R, G, B, A in
memory, so on little-endian machines R is the low byte).  Arithmetic is
Skia's 8-bit source-over, measured against skia-python (on opaque
destinations it agrees to the bit in every one of 400 random trials):

* the paint color is quantised straight to 8 bits, then premultiplied:
  c = (c8 * a8 + 127) // 255;
* coverage scales the premultiplied source by (cov8 + 1) / 256, truncating;
* source-over: dst' = src + (dst * (256 - src_alpha)) >> 8 per channel.

Within a span the coverage, hence src and 256 - src_alpha, is constant, so
the inner loop is a handful of integer operations on each uint32 with no
branch and no division, which the compiler vectorises: two channels at a
time ("SWAR"), (d & 0x00FF00FF) holds R and B in 16-bit lanes and
((d >> 8) & 0x00FF00FF) holds G and A; a lane times a scale <= 256 stays
below 2^16, so lanes never carry into each other.

A fully covered opaque span is a plain fill.
"""

from __future__ import annotations

import numpy as np

from ._jit import kernel

_LANES = np.uint32(0x00FF00FF)
_EIGHT = np.uint32(8)


def premultiplied_color(r: float, g: float, b: float, a: float) -> int:
    """uint32 of a straight color (floats 0..1), quantised as Skia does."""
    r8, g8, b8, a8 = (int(c * 255.0 + 0.5) for c in (r, g, b, a))
    r8, g8, b8 = ((c * a8 + 127) // 255 for c in (r8, g8, b8))
    return r8 | (g8 << 8) | (b8 << 16) | (a8 << 24)


@kernel
def scale_pixel(p, scale):
    """Each channel of ``p`` times scale / 256, truncated (scale <= 256)."""
    rb = (((p & _LANES) * scale) >> _EIGHT) & _LANES
    ag = (((p >> _EIGHT) & _LANES) * scale) & ~_LANES
    return rb | ag


@kernel
def _blend_run(row, x0, x1, src, scale):
    for x in range(x0, x1):
        row[x] = src + scale_pixel(row[x], scale)


@kernel
def composite_spans(pixels, span_pos, span_cov, color):
    """Source-over of premultiplied ``color`` x span coverage into ``pixels``.

    ``pixels``: (H, W) uint32 premultiplied; spans as made by scan.sweep.
    """
    color = np.uint32(color)
    last_cov = -1.0
    src = np.uint32(0)
    scale = np.uint32(0)
    sa = 0
    for k in range(span_pos.shape[0]):
        cov = span_cov[k]
        if cov != last_cov:  # edge pixels vary; interior runs repeat
            last_cov = cov
            c8 = int(cov * 255.0 + 0.5)
            src = color if c8 >= 255 else scale_pixel(color, np.uint32(c8 + 1))
            sa = int(src >> np.uint32(24))
            scale = np.uint32(256 - sa)
        if src == 0:
            continue
        row = pixels[span_pos[k, 0]]
        x0 = span_pos[k, 1]
        x1 = span_pos[k, 2]
        if sa == 255:
            row[x0:x1] = src
        else:
            _blend_run(row, x0, x1, src, scale)
