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

A fully covered opaque span is a plain fill; a translucent one is blended
in 32-bit lanes (_scale32), which the compiler vectorises eight pixels at a
time.
"""

from __future__ import annotations

import numpy as np

from ._jit import kernel

_LANES = np.uint64(0x00FF00FF)
_UPPER = np.uint64(0xFF00FF00)


def premultiplied_color(r: float, g: float, b: float, a: float) -> int:
    """uint32 of a straight color (floats 0..1), quantised as Skia does."""
    # Written out, without generators: this runs once per fill of a colour
    # not cached (random colours), and generators cost 2 us of it.
    a8 = int(a * 255.0 + 0.5)
    r8 = (int(r * 255.0 + 0.5) * a8 + 127) // 255
    g8 = (int(g * 255.0 + 0.5) * a8 + 127) // 255
    b8 = (int(b * 255.0 + 0.5) * a8 + 127) // 255
    return r8 | (g8 << 8) | (b8 << 16) | (a8 << 24)


@kernel
def scale_pixel(p, scale):
    """Each channel of pixel ``p`` times scale / 256, truncated (scale <= 256).

    Works in uint64 so that numba keeps one integer type throughout (mixed
    uint32 arithmetic is promoted to int64 and then not vectorised).
    """
    p = np.uint64(p)
    s = np.uint64(scale)
    rb = (((p & _LANES) * s) >> np.uint64(8)) & _LANES
    ag = (((p >> np.uint64(8)) & _LANES) * s) & _UPPER
    return rb | ag


_LANES32 = np.uint32(0x00FF00FF)
_UPPER32 = np.uint32(0xFF00FF00)


@kernel(inline=True)
def _scale32(p, s):
    """scale_pixel in 32-bit lanes (p uint32, s uint32 <= 256): a lane times
    s is at most 0xFF00FF00, so uint32 holds every product, and the compiler
    packs twice as many pixels in a vector as in uint64 (scene a's composite
    stage 3.1 -> 2.5 ms, tests/composite_floor.py; the same values,
    tests/test_composite.py)."""
    rb = (((p & _LANES32) * s) >> np.uint32(8)) & _LANES32
    ag = (((p >> np.uint32(8)) & _LANES32) * s) & _UPPER32
    return np.uint32(rb | ag)


@kernel
def _blend_run(flat, i0, i1, src, scale):
    """Source-over of one source pixel value over flat[i0:i1] (src and
    scale = 256 - its alpha as any integers)."""
    s = np.uint32(src)
    k = np.uint32(scale)
    run = flat[i0:i1]  # a slice indexed from 0: the loop vectorises
    for i in range(run.size):
        run[i] = np.uint32(s + _scale32(run[i], k))


@kernel(inline=True)
def _source(cov, color):
    """The source pixel of premultiplied ``color`` at coverage ``cov``, as
    uint32, and its alpha (0..255)."""
    c8 = int(cov * 255.0 + 0.5)
    src = np.uint32(color) if c8 >= 255 else np.uint32(scale_pixel(color, c8 + 1))
    return src, int(src >> np.uint32(24))


@kernel(inline=True)
def _put_source(flat, i0, i1, src, sa):
    """Source-over of source pixel ``src`` (alpha ``sa``, nonzero) over
    flat[i0:i1]: an opaque source is a fill, an edge pixel one blend with
    no slice or call, a run _blend_run's vectorised loop.  Scalars beside
    the one array (an inlined helper taking more arrays would count their
    references)."""
    if sa == 255:
        flat[i0:i1] = src
    elif i1 - i0 == 1:
        flat[i0] = np.uint32(src + _scale32(flat[i0], np.uint32(256 - sa)))
    else:
        _blend_run(flat, i0, i1, src, np.uint32(256 - sa))


@kernel
def composite_spans(pixels, span_pos, span_cov, color):
    """Source-over of premultiplied ``color`` x span coverage into ``pixels``.

    ``pixels``: (H, W) uint32 premultiplied, C-contiguous; spans as made by
    scan.sweep.
    """
    flat = pixels.reshape(-1)
    width = pixels.shape[1]
    last_cov = -1.0
    src = np.uint32(0)
    sa = 0
    for k in range(span_pos.shape[0]):
        cov = span_cov[k]
        if cov != last_cov:  # edge pixels vary; interior runs repeat
            last_cov = cov
            src, sa = _source(cov, color)
        if src == 0:
            continue
        base = span_pos[k, 0] * width
        _put_source(flat, base + span_pos[k, 1], base + span_pos[k, 2], src, sa)


@kernel(inline=True)
def blend_span(flat, i0, i1, cov, color):
    """composite_spans for one span, flat[i0:i1] at coverage ``cov`` (the
    sweep's own value, before _put_span's MIN_COVERAGE test): the same
    pixels, for a sweep that composites as it goes (scan.sweep_spans)."""
    src, sa = _source(cov, color)
    if src != 0:
        _put_source(flat, i0, i1, src, sa)
