"""Paint kernels: gradients, blend modes, clip and mask coverage, on spans.

The fill and stroke pipelines end in coverage spans (row, x0, x1, coverage);
kernels/composite.py composites them in one flat colour with source-over,
the benchmark path, and stays as it is.  Everything else is drawn here, by
one kernel (``paint_spans``) that takes, per pixel of each span:

1. the source colour: a flat colour, a linear gradient, a two-point conical
   (SVG radial) gradient, or an image (a layer being composited);
2. the coverage: the span's, times a coverage map (the clip, and a layer's
   mask) where there is one;
3. the blend of source and destination: source-over or one of the W3C
   Compositing Level 1 modes, with coverage applied as Skia applies it.

Arithmetic follows Skia's raster pipeline (measured against skia-python,
docs/paint.md), which runs in one of two precisions:

* "lowp" (8-bit integer lanes) for source-over and the modes whose Skia
  formula exists in 8 bits (multiply, overlay, darken, lighten, hard-light,
  difference, exclusion, and screen, whose product Skia divides exactly),
  with a flat colour, a linear or a concentric
  radial gradient, or an image.  A gradient colour is interpolated
  in float, unpremultiplied, rounded to 8 bits, then premultiplied with an
  exact division by 255; division elsewhere is Skia's (v + 255) >> 8.
  Coverage scales the source for source-over and interpolates between the
  destination and the blended colour for the other modes.
* "highp" (float) for the rest: the other modes (color-dodge,
  color-burn, soft-light and the non-separable hue, saturation, color,
  luminosity), and any mode with a radial gradient whose circles are not
  concentric (Skia's two-point conical stages exist in float only).
  Colours stay float until the result is rounded to 8 bits, and coverage
  interpolates between the destination and the blended colour.

A flat colour drawn with source-over keeps the arithmetic of
composite.py (Skia's solid-colour blitter), so a clipped or layered flat
fill matches an unclipped one wherever the clip is fully open; a layer
composited with source-over uses Skia's sprite blitter (SkBlendARGB32).
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .composite import scale_pixel
from .fill import draw_polygons, first_bad_point, stroke_outline

SHADER_SOLID = 0
SHADER_LINEAR = 1
SHADER_RADIAL = 2
SHADER_IMAGE = 3
SHADER_CONICAL = 4  # a radial gradient whose circles are not concentric: float only

SPREAD_PAD = 0
SPREAD_REFLECT = 1
SPREAD_REPEAT = 2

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

# params layout: [0:6] device -> gradient space (a, b, c, d, e, f) (for a
# linear gradient its first row is t itself); solid colours keep their
# straight RGBA in [0:4]; conical gradients: [6:8] start centre, [8] start
# radius, [9:11] centre difference, [11] radius difference, [12] the t^2
# coefficient (0 when the quadratic is linear).
N_PARAMS = 13


# ------------------------------------------------------------- 8-bit helpers
@kernel(inline=True)
def _div255(v):
    """Skia's fast division by 255: (v + 255) >> 8, never more than 1 off."""
    return (v + 255) >> 8


@kernel(inline=True)
def _div255_exact(v):
    """round(v / 255) for 0 <= v <= 255 * 255."""
    v += 128
    return (v + (v >> 8)) >> 8


@kernel(inline=True)
def _pack(r, g, b, a):
    r = min(max(r, 0), 255)
    g = min(max(g, 0), 255)
    b = min(max(b, 0), 255)
    a = min(max(a, 0), 255)
    return np.uint32(r | (g << 8) | (b << 16) | (a << 24))


@kernel(inline=True)
def _to_8bit(v):
    """A float in [0, 1] to 8 bits as Skia stores it: v * 255 + 0.5, truncated."""
    return int(min(max(v, 0.0), 1.0) * 255.0 + 0.5)


# -------------------------------------------------------------- gradients
@kernel(inline=True)
def _tile(t, spread):
    """t mapped into [0, 1] by the spread method (Skia's clamp / repeat / mirror)."""
    if spread == SPREAD_REPEAT:
        t = t - math.floor(t)
    elif spread == SPREAD_REFLECT:
        u = t - 1.0
        t = abs(u - 2.0 * math.floor(u * 0.5) - 1.0)
    return min(max(t, 0.0), 1.0)


@kernel(inline=True)
def _conical_t(gx, gy, params):
    """(t, defined) of the two-point conical gradient at gradient-space point
    (gx, gy): the largest t whose circle passes through the point with a
    radius >= 0 (SVG 2 and canvas semantics, as Skia draws them)."""
    qx = gx - params[6]
    qy = gy - params[7]
    r0 = params[8]
    dr = params[11]
    a = params[12]
    b = qx * params[9] + qy * params[10] + r0 * dr
    c = qx * qx + qy * qy - r0 * r0
    if a == 0.0:
        if b == 0.0:
            return 0.0, False
        t = 0.5 * c / b
        return t, r0 + t * dr >= 0.0
    disc = b * b - a * c
    if disc < 0.0:
        return 0.0, False
    root = math.sqrt(disc)
    t1 = (b + root) / a
    t2 = (b - root) / a
    hi = max(t1, t2)
    lo = min(t1, t2)
    if r0 + hi * dr >= 0.0:
        return hi, True
    if r0 + lo * dr >= 0.0:
        return lo, True
    return 0.0, False


@kernel(inline=True)
def _gradient_color(shader, params, ts, fs, bs, spread, x, y):
    """Straight (r, g, b, a, defined) of a gradient at device point (x, y).

    Interval k covers t >= ts[k] (ts increasing); its colour is
    fs[k] * t + bs[k], interpolated unpremultiplied as Skia's default.
    """
    gx = params[0] * x + params[2] * y + params[4]
    if shader == SHADER_LINEAR:
        t = gx
    else:
        gy = params[1] * x + params[3] * y + params[5]
        t, ok = _conical_t(gx, gy, params)
        if not ok:
            return 0.0, 0.0, 0.0, 0.0, False
    t = _tile(t, spread)
    k = 0
    for i in range(1, ts.shape[0]):
        if t >= ts[i]:
            k = i
        else:
            break
    return (fs[k, 0] * t + bs[k, 0], fs[k, 1] * t + bs[k, 1], fs[k, 2] * t + bs[k, 2],
            fs[k, 3] * t + bs[k, 3], True)


@kernel(inline=True)
def _source_8bit(px, py, shader, solid, params, ts, fs, bs, spread, image, ix, iy, a8):
    """Premultiplied 8-bit source (r, g, b, a) at device pixel (px, py)."""
    if shader == SHADER_SOLID:
        p = solid
    elif shader == SHADER_IMAGE:
        r = py - iy
        c = px - ix
        if r < 0 or r >= image.shape[0] or c < 0 or c >= image.shape[1]:
            return 0, 0, 0, 0
        p = int(image[r, c])
    else:
        fr, fg, fb, fa, ok = _gradient_color(shader, params, ts, fs, bs, spread,
                                             px + 0.5, py + 0.5)
        if not ok:
            return 0, 0, 0, 0
        a = _to_8bit(fa)
        r = _div255_exact(_to_8bit(fr) * a)
        g = _div255_exact(_to_8bit(fg) * a)
        b = _div255_exact(_to_8bit(fb) * a)
        if a8 < 255:
            return _div255(r * a8), _div255(g * a8), _div255(b * a8), _div255(a * a8)
        return r, g, b, a
    r = p & 255
    g = (p >> 8) & 255
    b = (p >> 16) & 255
    a = (p >> 24) & 255
    if a8 < 255:
        return _div255(r * a8), _div255(g * a8), _div255(b * a8), _div255(a * a8)
    return r, g, b, a


@kernel(inline=True)
def _source_float(px, py, shader, solid, params, ts, fs, bs, spread, image, ix, iy, alpha):
    """Premultiplied float source (r, g, b, a) in [0, 1] at device pixel (px, py)."""
    if shader == SHADER_SOLID:
        fr, fg, fb, fa = params[0], params[1], params[2], params[3]
    elif shader == SHADER_IMAGE:
        r = py - iy
        c = px - ix
        if r < 0 or r >= image.shape[0] or c < 0 or c >= image.shape[1]:
            return 0.0, 0.0, 0.0, 0.0
        p = int(image[r, c])
        k = alpha / 255.0
        return ((p & 255) * k, ((p >> 8) & 255) * k, ((p >> 16) & 255) * k,
                ((p >> 24) & 255) * k)
    else:
        fr, fg, fb, fa, ok = _gradient_color(shader, params, ts, fs, bs, spread,
                                             px + 0.5, py + 0.5)
        if not ok:
            return 0.0, 0.0, 0.0, 0.0
    fa = min(max(fa, 0.0), 1.0)
    k = fa * alpha
    return (min(max(fr, 0.0), 1.0) * k, min(max(fg, 0.0), 1.0) * k,
            min(max(fb, 0.0), 1.0) * k, k)


# ------------------------------------------------------------ blend modes
@kernel(inline=True)
def _blend_channel_8bit(mode, s, d, sa, da):
    """One colour channel of an 8-bit blend (Skia's lowp formulas)."""
    if mode == BLEND_MULTIPLY:
        return _div255(s * (255 - da) + d * (255 - sa) + s * d)
    if mode == BLEND_SCREEN:
        return s + d - _div255_exact(s * d)
    if mode == BLEND_OVERLAY or mode == BLEND_HARD_LIGHT:
        dark = 2 * d <= da if mode == BLEND_OVERLAY else 2 * s <= sa
        both = 2 * s * d if dark else sa * da - 2 * (sa - s) * (da - d)
        return _div255(s * (255 - da) + d * (255 - sa) + both)
    if mode == BLEND_DARKEN:
        return s + d - _div255(max(s * da, d * sa))
    if mode == BLEND_LIGHTEN:
        return s + d - _div255(min(s * da, d * sa))
    if mode == BLEND_DIFFERENCE:
        return s + d - 2 * _div255(min(s * da, d * sa))
    if mode == BLEND_EXCLUSION:
        return s + d - 2 * _div255(s * d)
    return s + _div255(d * (255 - sa))


@kernel(inline=True)
def _blend_8bit(d, c8, sr, sg, sb, sa, mode):
    """The new pixel for 8-bit source (sr, sg, sb, sa) over pixel ``d`` at
    coverage c8 (1..255)."""
    dr = d & 255
    dg = (d >> 8) & 255
    db = (d >> 16) & 255
    da = (d >> 24) & 255
    if mode == BLEND_NORMAL:
        if c8 < 255:  # coverage as alpha
            sr = _div255(sr * c8)
            sg = _div255(sg * c8)
            sb = _div255(sb * c8)
            sa = _div255(sa * c8)
        inv = 255 - sa
        return _pack(sr + _div255(dr * inv), sg + _div255(dg * inv), sb + _div255(db * inv),
                     sa + _div255(da * inv))
    r = _blend_channel_8bit(mode, sr, dr, sa, da)
    g = _blend_channel_8bit(mode, sg, dg, sa, da)
    b = _blend_channel_8bit(mode, sb, db, sa, da)
    if mode == BLEND_MULTIPLY or mode == BLEND_SCREEN:
        a = _blend_channel_8bit(mode, sa, da, sa, da)
    else:
        a = sa + _div255(da * (255 - sa))
    if c8 < 255:  # coverage interpolates between the destination and the blend
        k = 255 - c8
        r = _div255(dr * k + max(r, 0) * c8)
        g = _div255(dg * k + max(g, 0) * c8)
        b = _div255(db * k + max(b, 0) * c8)
        a = _div255(da * k + max(a, 0) * c8)
    return _pack(r, g, b, a)


@kernel(inline=True)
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


@kernel(inline=True)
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


@kernel(inline=True)
def _blend_float(d, c8, sr, sg, sb, sa, mode):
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
    return _pack(_to_8bit(r), _to_8bit(g), _to_8bit(b), _to_8bit(a))


@kernel(inline=True)
def _blend_argb32(src, dst, aa):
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


# --------------------------------------------------------------- the kernel
@kernel
def paint_spans(target, tx, ty, pos, cov, rx, ry, cmap, cx, cy, use_map, shader, solid,
                params, ts, fs, bs, spread, image, ix, iy, alpha, blend):
    """Paint coverage spans into ``target``.

    target: (H, W) uint32 premultiplied RGBA8 whose pixel [0, 0] is device
    pixel (tx, ty) (a layer's buffer, or the canvas with (0, 0)).
    pos, cov: spans (row, x0, x1) and coverage, in raster coordinates:
    device = raster + (rx, ry).  cmap: float32 coverage multipliers whose
    [0, 0] is device pixel (cx, cy), used when ``use_map``; pixels outside
    it are not covered.  Source: ``shader`` (SHADER_*): ``solid`` is the
    premultiplied uint32 of a flat colour (straight RGBA in params[0:4]);
    gradients use params, the intervals (ts, fs, bs) and ``spread``;
    SHADER_IMAGE reads ``image`` (premultiplied uint32) whose [0, 0] is
    device pixel (ix, iy).  ``alpha`` scales gradient and image sources
    (a layer's opacity, a hairline's coverage).  ``blend``: BLEND_*.
    Pixels outside target or cmap are never touched.
    """
    th, tw = target.shape
    mh, mw = cmap.shape
    a8 = int(alpha * 255.0 + 0.5)
    float_blend = blend >= FIRST_FLOAT_BLEND or shader == SHADER_CONICAL
    solid_over = shader == SHADER_SOLID and blend == BLEND_NORMAL
    for k in range(pos.shape[0]):
        py = pos[k, 0] + ry
        row = py - ty
        if row < 0 or row >= th:
            continue
        x0 = max(pos[k, 1] + rx, tx)
        x1 = min(pos[k, 2] + rx, tx + tw)
        mrow = py - cy
        if use_map:
            if mrow < 0 or mrow >= mh:
                continue
            x0 = max(x0, cx)
            x1 = min(x1, cx + mw)
        span_cov = cov[k]
        for px in range(x0, x1):
            c = span_cov * cmap[mrow, px - cx] if use_map else span_cov
            c8 = int(c * 255.0 + 0.5)
            if c8 <= 0:
                continue
            c8 = min(c8, 255)
            d = int(target[row, px - tx])
            if solid_over:  # Skia's solid-colour blitter, as composite.py
                src = np.uint64(solid) if c8 >= 255 else scale_pixel(solid, c8 + 1)
                target[row, px - tx] = np.uint32(
                    src + scale_pixel(d, 256 - int(src >> np.uint64(24))))
            elif shader == SHADER_IMAGE and blend == BLEND_NORMAL:
                r = py - iy
                col = px - ix
                if 0 <= r < image.shape[0] and 0 <= col < image.shape[1]:
                    p = int(image[r, col])
                    if c8 < 255:  # a mask's destination-in, rounded
                        p = int(_pack(int((p & 255) * c + 0.5), int(((p >> 8) & 255) * c + 0.5),
                                      int(((p >> 16) & 255) * c + 0.5),
                                      int(((p >> 24) & 255) * c + 0.5)))
                    target[row, px - tx] = _blend_argb32(p, d, a8)
            elif float_blend:
                sr, sg, sb, sa = _source_float(px, py, shader, solid, params, ts, fs, bs,
                                               spread, image, ix, iy, alpha)
                target[row, px - tx] = _blend_float(d, c8, sr, sg, sb, sa, blend)
            else:
                sr, sg, sb, sa = _source_8bit(px, py, shader, solid, params, ts, fs, bs,
                                              spread, image, ix, iy, a8)
                if sa == 0 and blend == BLEND_NORMAL:
                    continue
                target[row, px - tx] = _blend_8bit(d, c8, sr, sg, sb, sa, blend)


@kernel
def spans_to_map(cmap, ox, oy, pos, cov, rx, ry):
    """Write span coverage into float32 ``cmap`` (its [0, 0] is device pixel
    (ox, oy); spans in raster coordinates, device = raster + (rx, ry)),
    clipped to the map."""
    h, w = cmap.shape
    for k in range(pos.shape[0]):
        r = pos[k, 0] + ry - oy
        if r < 0 or r >= h:
            continue
        x0 = max(pos[k, 1] + rx - ox, 0)
        x1 = min(pos[k, 2] + rx - ox, w)
        c = np.float32(cov[k])
        for x in range(x0, x1):
            cmap[r, x] = c


@kernel
def stroke_spans(verbs, points, limit, tol, clip, r, join, cap, miter_limit, pattern, phase,
                 max_dashes, hairline, extend, matrix, budget, width, height, antialias,
                 scratch):
    """Coverage spans of a stroked path on a width x height raster (the
    outline as fill.stroke_path makes it; nothing composited).

    Returns (bad, refused, amount, positions, coverage, scratch) with bad,
    refused and amount as in fill.stroke_path.
    """
    no_pos = np.empty((0, 3), dtype=np.int64)
    bad = first_bad_point(points, limit)
    if bad >= 0:
        return bad, 0, 0.0, no_pos, np.empty(0), scratch
    outline, starts, refused, amount = stroke_outline(verbs, points, tol, clip, r, join, cap,
                                                      miter_limit, pattern, phase, max_dashes,
                                                      hairline, extend, matrix, budget)
    if refused:
        return -1, refused, amount, no_pos, np.empty(0), scratch
    pos, cov, scratch = draw_polygons(outline, starts, width, height, False, antialias,
                                      np.zeros((1, 1), dtype=np.uint32), 0, True, scratch)
    return -1, 0, 0.0, pos, cov, scratch
