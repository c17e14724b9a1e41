"""Blend-mode kernels: one pixel of source blended onto a destination pixel.

Per-pixel helpers of kernels/paint.py, each over scalars only (a call that
takes an array costs reference counting, more than the arithmetic here).
The mode dispatchers are ordinary calls rather than inlined: inlining them
into every caller multiplies the code numba compiles (the first use of a
blend mode compiles them once), for a few nanoseconds a pixel.
Pixels are premultiplied RGBA8 packed in uint32 (R lowest), as in
composite.py.

The formulas are Skia's raster pipeline's (SkRasterPipeline_opts.h), in
its two precisions, measured against skia-python (docs/paint.md):

* 8 bits ("lowp") for normal, multiply, overlay, darken, lighten,
  hard-light, difference, exclusion and screen: integer channels, division
  by 255 as Skia's (v + 255) >> 8 (screen's product divided exactly);
  coverage scales the source for normal, and interpolates between the
  destination and the blended colour for the others;
* float ("highp") for color-dodge, color-burn, soft-light and the
  non-separable hue, saturation, color and luminosity (and for every mode
  when the source is float, see paint.py): the W3C formulas on
  premultiplied floats, the result rounded to 8 bits once;
* a layer composited with normal blending goes through Skia's sprite
  blitter (SkBlendARGB32), its mask as a rounded destination-in.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel

# Blend mode codes: the 8-bit ("lowp") ones first, then the float ones.
BLEND_NORMAL = 0
BLEND_MULTIPLY = 1
BLEND_OVERLAY = 2
BLEND_DARKEN = 3
BLEND_LIGHTEN = 4
BLEND_HARD_LIGHT = 5
BLEND_DIFFERENCE = 6
BLEND_EXCLUSION = 7
BLEND_SCREEN = 8
BLEND_COLOR_DODGE = 9  # the first float mode
BLEND_COLOR_BURN = 10
BLEND_SOFT_LIGHT = 11
BLEND_HUE = 12
BLEND_SATURATION = 13
BLEND_COLOR = 14
BLEND_LUMINOSITY = 15
FIRST_FLOAT_BLEND = BLEND_COLOR_DODGE


# ------------------------------------------------------------- 8-bit helpers
@kernel(inline=True)
def div255(v):
    """Skia's fast division by 255: (v + 255) >> 8, never more than 1 off."""
    return (v + 255) >> 8


@kernel(inline=True)
def div255_exact(v):
    """round(v / 255) for 0 <= v <= 255 * 255."""
    v += 128
    return (v + (v >> 8)) >> 8


@kernel(inline=True)
def pack(r, g, b, a):
    r = min(max(r, 0), 255)
    g = min(max(g, 0), 255)
    b = min(max(b, 0), 255)
    a = min(max(a, 0), 255)
    return np.uint32(r | (g << 8) | (b << 16) | (a << 24))


@kernel(inline=True)
def to_8bit(v):
    """A float in [0, 1] to 8 bits as Skia stores it: v * 255 + 0.5, truncated."""
    return int(min(max(v, 0.0), 1.0) * 255.0 + 0.5)


# ------------------------------------------------------------ blend modes
@kernel
def _blend_channel_8bit(mode, s, d, sa, da):
    """One colour channel of an 8-bit blend (Skia's lowp formulas)."""
    if mode == BLEND_MULTIPLY:
        return div255(s * (255 - da) + d * (255 - sa) + s * d)
    if mode == BLEND_SCREEN:
        return s + d - div255_exact(s * d)
    if mode == BLEND_OVERLAY or mode == BLEND_HARD_LIGHT:
        dark = 2 * d <= da if mode == BLEND_OVERLAY else 2 * s <= sa
        both = 2 * s * d if dark else sa * da - 2 * (sa - s) * (da - d)
        return div255(s * (255 - da) + d * (255 - sa) + both)
    if mode == BLEND_DARKEN:
        return s + d - div255(max(s * da, d * sa))
    if mode == BLEND_LIGHTEN:
        return s + d - div255(min(s * da, d * sa))
    if mode == BLEND_DIFFERENCE:
        return s + d - 2 * div255(min(s * da, d * sa))
    if mode == BLEND_EXCLUSION:
        return s + d - 2 * div255(s * d)
    return s + div255(d * (255 - sa))


@kernel
def blend_8bit(d, c8, sr, sg, sb, sa, mode):
    """The new pixel for 8-bit source (sr, sg, sb, sa) over pixel ``d`` at
    coverage c8 (1..255)."""
    dr = d & 255
    dg = (d >> 8) & 255
    db = (d >> 16) & 255
    da = (d >> 24) & 255
    if mode == BLEND_NORMAL:
        if c8 < 255:  # coverage as alpha
            sr = div255(sr * c8)
            sg = div255(sg * c8)
            sb = div255(sb * c8)
            sa = div255(sa * c8)
        inv = 255 - sa
        return pack(sr + div255(dr * inv), sg + div255(dg * inv), sb + div255(db * inv),
                     sa + div255(da * inv))
    r = _blend_channel_8bit(mode, sr, dr, sa, da)
    g = _blend_channel_8bit(mode, sg, dg, sa, da)
    b = _blend_channel_8bit(mode, sb, db, sa, da)
    if mode == BLEND_MULTIPLY or mode == BLEND_SCREEN:
        a = _blend_channel_8bit(mode, sa, da, sa, da)
    else:
        a = sa + div255(da * (255 - sa))
    if c8 < 255:  # coverage interpolates between the destination and the blend
        k = 255 - c8
        r = div255(dr * k + max(r, 0) * c8)
        g = div255(dg * k + max(g, 0) * c8)
        b = div255(db * k + max(b, 0) * c8)
        a = div255(da * k + max(a, 0) * c8)
    return pack(r, g, b, a)


@kernel
def _blend_channel_float(mode, s, d, sa, da):
    """One colour channel of a separable float blend (Skia's highp formulas)."""
    if mode == BLEND_NORMAL:
        return s + d * (1.0 - sa)
    if mode == BLEND_MULTIPLY:
        return s * (1.0 - da) + d * (1.0 - sa) + s * d
    if mode == BLEND_SCREEN:
        return s + d - s * d
    if mode == BLEND_OVERLAY or mode == BLEND_HARD_LIGHT:
        dark = d + d <= da if mode == BLEND_OVERLAY else s + s <= sa
        both = 2.0 * s * d if dark else sa * da - 2.0 * (da - d) * (sa - s)
        return s * (1.0 - da) + d * (1.0 - sa) + both
    if mode == BLEND_DARKEN:
        return s + d - max(s * da, d * sa)
    if mode == BLEND_LIGHTEN:
        return s + d - min(s * da, d * sa)
    if mode == BLEND_DIFFERENCE:
        return s + d - 2.0 * min(s * da, d * sa)
    if mode == BLEND_EXCLUSION:
        return s + d - 2.0 * s * d
    if mode == BLEND_COLOR_DODGE:
        if d == 0.0:
            return s * (1.0 - da)
        if s == sa:
            return s + d * (1.0 - sa)
        return sa * min(da, (d * sa) / (sa - s)) + s * (1.0 - da) + d * (1.0 - sa)
    if mode == BLEND_COLOR_BURN:
        if d == da:
            return d + s * (1.0 - da)
        if s == 0.0:
            return d * (1.0 - sa)
        return sa * (da - min(da, (da - d) * sa / s)) + s * (1.0 - da) + d * (1.0 - sa)
    # soft-light
    m = d / da if da > 0.0 else 0.0
    s2 = s + s
    m4 = 4.0 * m
    dark_src = d * (sa + (s2 - sa) * (1.0 - m))
    dark_dst = (m4 * m4 + m4) * (m - 1.0) + 7.0 * m
    lite_dst = math.sqrt(m) - m
    lite_src = d * sa + da * (s2 - sa) * (dark_dst if 4.0 * d <= da else lite_dst)
    return s * (1.0 - da) + d * (1.0 - sa) + (dark_src if s2 <= sa else lite_src)


@kernel(inline=True)
def _lum(r, g, b):
    return r * 0.30 + g * 0.59 + b * 0.11


@kernel(inline=True)
def _set_sat(r, g, b, s):
    mn = min(r, min(g, b))
    mx = max(r, max(g, b))
    sat = mx - mn
    if sat == 0.0:
        return 0.0, 0.0, 0.0
    return (r - mn) * s / sat, (g - mn) * s / sat, (b - mn) * s / sat


@kernel(inline=True)
def _set_lum(r, g, b, l):
    diff = l - _lum(r, g, b)
    return r + diff, g + diff, b + diff


@kernel(inline=True)
def _clip_channel(c, l, mn, mx, a):
    if mn < 0.0 and l != mn:
        c = l + (c - l) * l / (l - mn)
    if mx > a and l != mx:
        c = l + (c - l) * (a - l) / (mx - l)
    return max(c, 0.0)


@kernel(inline=True)
def _clip_color(r, g, b, a):
    mn = min(r, min(g, b))
    mx = max(r, max(g, b))
    l = _lum(r, g, b)
    return (_clip_channel(r, l, mn, mx, a), _clip_channel(g, l, mn, mx, a),
            _clip_channel(b, l, mn, mx, a))


@kernel
def _non_separable(mode, r, g, b, a, dr, dg, db, da):
    """The premultiplied B(Cb, Cs) term of hue, saturation, color and
    luminosity, scaled by a * da (Skia's stages, after W3C / GLES)."""
    if mode == BLEND_HUE:
        R, G, B = _set_sat(r * a, g * a, b * a,
                           (max(dr, max(dg, db)) - min(dr, min(dg, db))) * a)
        R, G, B = _set_lum(R, G, B, _lum(dr, dg, db) * a)
    elif mode == BLEND_SATURATION:
        R, G, B = _set_sat(dr * a, dg * a, db * a,
                           (max(r, max(g, b)) - min(r, min(g, b))) * da)
        R, G, B = _set_lum(R, G, B, _lum(dr, dg, db) * a)
    elif mode == BLEND_COLOR:
        R, G, B = _set_lum(r * da, g * da, b * da, _lum(dr, dg, db) * a)
    else:
        R, G, B = _set_lum(dr * a, dg * a, db * a, _lum(r, g, b) * da)
    return _clip_color(R, G, B, a * da)


@kernel
def blend_float(d, c8, sr, sg, sb, sa, mode):
    """The new pixel for float source (premultiplied, 0..1) over pixel ``d``
    at coverage c8 (any mode)."""
    dr = (d & 255) / 255.0
    dg = ((d >> 8) & 255) / 255.0
    db = ((d >> 16) & 255) / 255.0
    da = ((d >> 24) & 255) / 255.0
    if mode >= BLEND_HUE:
        R, G, B = _non_separable(mode, sr, sg, sb, sa, dr, dg, db, da)
        r = sr * (1.0 - da) + dr * (1.0 - sa) + R
        g = sg * (1.0 - da) + dg * (1.0 - sa) + G
        b = sb * (1.0 - da) + db * (1.0 - sa) + B
    else:
        r = _blend_channel_float(mode, sr, dr, sa, da)
        g = _blend_channel_float(mode, sg, dg, sa, da)
        b = _blend_channel_float(mode, sb, db, sa, da)
    a = sa + da - sa * da
    if c8 < 255:
        c = c8 / 255.0
        r = dr + (r - dr) * c
        g = dg + (g - dg) * c
        b = db + (b - db) * c
        a = da + (a - da) * c
    return pack(to_8bit(r), to_8bit(g), to_8bit(b), to_8bit(a))


@kernel(inline=True)
def blend_argb32(src, dst, aa):
    """Skia's SkBlendARGB32: premultiplied ``src`` at alpha aa (0..255) over
    ``dst``, the sprite blitter that composites a layer with source-over."""
    src = np.uint64(src)
    dst = np.uint64(dst)
    src_scale = np.uint64(aa + 1)
    prod = np.uint64(0xFFFF) - (src >> np.uint64(24)) * src_scale
    dst_scale = (prod + (prod >> np.uint64(8))) >> np.uint64(8)
    mask = np.uint64(0xFF00FF)
    rb = ((src & mask) * src_scale + (dst & mask) * dst_scale) >> np.uint64(8)
    ag = ((src >> np.uint64(8)) & mask) * src_scale + ((dst >> np.uint64(8)) & mask) * dst_scale
    return np.uint32((rb & mask) | (ag & np.uint64(0xFF00FF00)))
