"""Paint kernels: gradients, clips, masks and layers on coverage spans.

The fill and stroke pipelines end in coverage spans (row, x0, x1, coverage);
kernels/composite.py composites them in one flat colour with source-over,
the benchmark path, and stays as it is.  Everything else is drawn here, by
``paint_spans``: for each span, each part of it where the coverage map
(a clip, a layer's mask) is constant becomes a *run*, and each run is

1. shaded into a row buffer: a flat colour, a linear gradient, a
   two-point conical (SVG radial) gradient, or an image (a layer being
   composited), in 8 bits or in float (kernels/blend.py says which);
2. blended onto the destination at the run's coverage (span coverage x
   map coverage), pixel by pixel with the helpers of kernels/blend.py.

Coverage maps are runs too (``runs_*`` below): spans sorted by row and x,
with an index of where each row starts.  A clip is the sorted spans of its
path (times the clip it intersects), so it costs memory and time in its
edges and rows, never in its area, and a fully covered stretch is one run.

Gradient colours follow Skia's default (measured, docs/paint.md): t at the
pixel centre, spread, then the colour interpolated unpremultiplied between
the stops (intervals ts/fs/bs: colour = fs[k] t + bs[k] for t >= ts[k]),
rounded to 8 bits and premultiplied exactly in the 8-bit pipeline, or kept
float in the float one.  Two-point conical gradients (circles that are not
concentric) exist only in Skia's float pipeline, so they always draw in
float.

Per-pixel work calls only helpers over scalars: a helper taking an array
costs reference counting per call, more than the arithmetic.  Pixels are
read as np.int64: numba's int() of a uint32 stays unsigned, and unsigned
mixed with signed arithmetic becomes float.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .blend import BLEND_NORMAL, FIRST_FLOAT_BLEND, blend_8bit, blend_argb32, blend_float, \
    div255, div255_exact, pack, to_8bit
from .composite import _blend_run, scale_pixel
from .fill import draw_polygons, first_bad_point, path_spans, stroke_outline

SHADER_SOLID = 0
SHADER_LINEAR = 1
SHADER_RADIAL = 2   # concentric circles: Skia draws these in 8 bits
SHADER_IMAGE = 3
SHADER_CONICAL = 4  # a radial gradient whose circles are not concentric: float only

SPREAD_PAD = 0
SPREAD_REFLECT = 1
SPREAD_REPEAT = 2

# params layout: [0:6] device -> gradient space (a, b, c, d, e, f) (for a
# linear gradient its first row is t itself); solid colours keep their
# straight RGBA in [0:4]; radial gradients: [6:8] the focal centre, [8] the
# focal radius, [9:11] centre minus focal centre, [11] radius difference,
# [12] the t^2 coefficient (0 when the quadratic is linear).
N_PARAMS = 13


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
def _conical_t(qx, qy, r0, dx, dy, dr, a):
    """(t, defined) of the two-point conical gradient at (qx, qy) from the
    focal centre: the largest t whose circle passes through the point with a
    radius >= 0 (SVG 2 and canvas semantics, as Skia draws them)."""
    b = qx * dx + qy * dy + r0 * dr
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
    hi = max((b + root) / a, (b - root) / a)
    lo = min((b + root) / a, (b - root) / a)
    if r0 + hi * dr >= 0.0:
        return hi, True
    if r0 + lo * dr >= 0.0:
        return lo, True
    return 0.0, False


@kernel
def _gradient_row(out, x0, x1, py, shader, params, ts, fs, bs, spread):
    """Straight RGBA (unclamped floats) of a gradient at the centres of pixels
    x0..x1-1 of row py into out[0:x1-x0]; alpha -1 where it is undefined."""
    y = py + 0.5
    a, b, c, d, e, f = params[0], params[1], params[2], params[3], params[4], params[5]
    fx, fy, r0, dx, dy, dr, qa = (params[6], params[7], params[8], params[9], params[10],
                                  params[11], params[12])
    n = ts.shape[0]
    for i in range(x1 - x0):
        x = x0 + i + 0.5
        t = a * x + c * y + e
        if shader != SHADER_LINEAR:
            t, ok = _conical_t(t - fx, b * x + d * y + f - fy, r0, dx, dy, dr, qa)
            if not ok:
                out[i, 3] = -1.0
                continue
        t = _tile(t, spread)
        k = 0
        for j in range(1, n):
            if t >= ts[j]:
                k = j
            else:
                break
        for ch in range(4):
            out[i, ch] = fs[k, ch] * t + bs[k, ch]


@kernel
def _gradient_row_8bit(buf, x0, x1, py, shader, params, ts, fs, bs, spread, a8):
    """Premultiplied 8-bit colours of a linear or concentric radial gradient at
    pixels x0..x1-1 of row py into buf (Skia's 8-bit pipeline: interpolated
    unpremultiplied in float, rounded to 8 bits, premultiplied exactly)."""
    y = py + 0.5
    a, b, c, d, e, f = params[0], params[1], params[2], params[3], params[4], params[5]
    fx, fy = params[6], params[7]
    n = ts.shape[0]
    k = 0
    f0, f1, f2, f3 = fs[0, 0], fs[0, 1], fs[0, 2], fs[0, 3]
    b0, b1, b2, b3 = bs[0, 0], bs[0, 1], bs[0, 2], bs[0, 3]
    row_t = c * y + e
    row_u = d * y + f
    for i in range(x1 - x0):
        x = x0 + i + 0.5
        t = a * x + row_t
        if shader == SHADER_RADIAL:  # concentric: t is linear in the distance
            qx = t - fx
            qy = b * x + row_u - fy
            t = (math.sqrt(qx * qx + qy * qy) - params[8]) / params[11]
        t = _tile(t, spread)
        moved = False
        while k + 1 < n and t >= ts[k + 1]:  # neighbours share intervals: walk from the last
            k += 1
            moved = True
        while k > 0 and t < ts[k]:
            k -= 1
            moved = True
        if moved:
            f0, f1, f2, f3 = fs[k, 0], fs[k, 1], fs[k, 2], fs[k, 3]
            b0, b1, b2, b3 = bs[k, 0], bs[k, 1], bs[k, 2], bs[k, 3]
        al = to_8bit(f3 * t + b3)
        r = div255_exact(to_8bit(f0 * t + b0) * al)
        g = div255_exact(to_8bit(f1 * t + b1) * al)
        bl = div255_exact(to_8bit(f2 * t + b2) * al)
        if a8 < 255:
            r, g, bl, al = div255(r * a8), div255(g * a8), div255(bl * a8), div255(al * a8)
        buf[i] = r | (g << 8) | (bl << 16) | (al << 24)


@kernel
def _shade_8bit(buf, x0, x1, py, shader, solid, params, ts, fs, bs, spread, image, ix, iy, a8):
    """Premultiplied 8-bit source of pixels x0..x1-1 of row py into buf."""
    if shader != SHADER_SOLID and shader != SHADER_IMAGE:
        _gradient_row_8bit(buf, x0, x1, py, shader, params, ts, fs, bs, spread, a8)
        return
    for i in range(x1 - x0):
        p = solid
        if shader == SHADER_IMAGE:
            r = py - iy
            col = x0 + i - ix
            inside = 0 <= r < image.shape[0] and 0 <= col < image.shape[1]
            p = np.int64(image[r, col]) if inside else 0
        if a8 < 255:
            p = np.int64(pack(div255((p & 255) * a8), div255(((p >> 8) & 255) * a8),
                              div255(((p >> 16) & 255) * a8), div255(((p >> 24) & 255) * a8)))
        buf[i] = p


@kernel
def _shade_float(fbuf, x0, x1, py, shader, solid, params, ts, fs, bs, spread, image, ix, iy,
                 alpha):
    """Premultiplied float source (0..1) of pixels x0..x1-1 of row py into fbuf."""
    n = x1 - x0
    if shader == SHADER_IMAGE:
        k = alpha / 255.0
        for i in range(n):
            r = py - iy
            col = x0 + i - ix
            inside = 0 <= r < image.shape[0] and 0 <= col < image.shape[1]
            p = np.int64(image[r, col]) if inside else 0
            fbuf[i, 0] = (p & 255) * k
            fbuf[i, 1] = ((p >> 8) & 255) * k
            fbuf[i, 2] = ((p >> 16) & 255) * k
            fbuf[i, 3] = ((p >> 24) & 255) * k
        return
    if shader == SHADER_SOLID:
        for i in range(n):
            for ch in range(4):
                fbuf[i, ch] = params[ch]
    else:
        _gradient_row(fbuf, x0, x1, py, shader, params, ts, fs, bs, spread)
    for i in range(n):
        a = fbuf[i, 3]
        if a < 0.0:  # undefined: transparent
            fbuf[i, 0] = fbuf[i, 1] = fbuf[i, 2] = fbuf[i, 3] = 0.0
            continue
        a = min(max(a, 0.0), 1.0) * alpha
        for ch in range(3):
            fbuf[i, ch] = min(max(fbuf[i, ch], 0.0), 1.0) * a
        fbuf[i, 3] = a


# ------------------------------------------------------------------- runs
@kernel
def _paint_run(flat, base, x0, x1, py, c, shader, solid, params, ts, fs, bs, spread, image, ix,
               iy, alpha, a8, blend, buf, fbuf):
    """Paint device pixels x0..x1-1 of row py at coverage c: flat[base + x]
    holds device pixel x of the row.  (A flat colour with source-over is
    painted by paint_spans itself.)"""
    c8 = int(c * 255.0 + 0.5)
    if c8 <= 0:
        return
    c8 = min(c8, 255)
    run = flat[base + x0:base + x1]  # indexed from 0: the loops below compile tight
    n = x1 - x0
    if shader == SHADER_IMAGE and blend == BLEND_NORMAL:  # Skia's sprite blitter
        r = py - iy
        if r < 0 or r >= image.shape[0] or x0 < ix or x1 > ix + image.shape[1]:
            return  # (layers composite their own box only)
        src_row = image[r, x0 - ix:x1 - ix]
        if c8 == 255:
            for i in range(n):
                run[i] = blend_argb32(src_row[i], run[i], a8)
            return
        for i in range(n):
            p = np.int64(src_row[i])  # a mask's destination-in, rounded
            p = np.int64(pack(int((p & 255) * c + 0.5), int(((p >> 8) & 255) * c + 0.5),
                              int(((p >> 16) & 255) * c + 0.5), int(((p >> 24) & 255) * c + 0.5)))
            run[i] = blend_argb32(p, run[i], a8)
        return
    if blend >= FIRST_FLOAT_BLEND or shader == SHADER_CONICAL:
        _shade_float(fbuf, x0, x1, py, shader, solid, params, ts, fs, bs, spread, image, ix,
                     iy, alpha)
        for i in range(n):
            run[i] = blend_float(np.int64(run[i]), c8, fbuf[i, 0], fbuf[i, 1], fbuf[i, 2],
                                 fbuf[i, 3], blend)
        return
    _shade_8bit(buf, x0, x1, py, shader, solid, params, ts, fs, bs, spread, image, ix, iy, a8)
    if blend == BLEND_NORMAL:
        _over_8bit(run, buf, n, c8)
        return
    for i in range(n):
        p = np.int64(buf[i])
        run[i] = blend_8bit(np.int64(run[i]), c8, p & 255, (p >> 8) & 255, (p >> 16) & 255,
                            p >> 24, blend)


_LANES = np.uint64(0x00FF00FF)
_UPPER = np.uint64(0xFF00FF00)


@kernel
def _over_8bit(run, buf, n, c8):
    """Skia's 8-bit source-over of buf[0:n] at coverage c8 onto run[0:n]:
    s * c8 / 255, then s + d * (255 - sa) / 255, each division (v + 255) >> 8,
    two channels at a time (a 16-bit lane holds v + 255 <= 65280)."""
    c = np.uint64(c8)
    for i in range(n):
        s = np.uint64(buf[i])
        if c8 < 255:
            s = ((((s & _LANES) * c + _LANES) >> np.uint64(8)) & _LANES) | \
                ((((s >> np.uint64(8)) & _LANES) * c + _LANES) & _UPPER)
        inv = np.uint64(255) - (s >> np.uint64(24))
        if inv == 0:
            run[i] = np.uint32(s)
        elif inv < 255:
            d = np.uint64(run[i])
            run[i] = np.uint32(s + ((((d & _LANES) * inv + _LANES) >> np.uint64(8)) & _LANES)
                               + ((((d >> np.uint64(8)) & _LANES) * inv + _LANES) & _UPPER))


@kernel
def _first_run(runs, lo, hi, x):
    """The first of runs[lo:hi] (sorted, disjoint) that ends after x."""
    while lo < hi:
        mid = (lo + hi) // 2
        if runs[mid, 2] <= x:
            lo = mid + 1
        else:
            hi = mid
    return lo


@kernel
def paint_spans(target, tx, ty, pos, cov, rx, ry, clip_pos, clip_cov, clip_rows, cy,
                use_clip, shader, solid, params, ts, fs, bs, spread, image, ix, iy, alpha,
                blend):
    """Paint coverage spans into ``target``.

    target: (H, W) uint32 premultiplied RGBA8 whose pixel [0, 0] is device
    pixel (tx, ty) (a layer's buffer, or the canvas with (0, 0)).
    pos, cov: spans (row, x0, x1) and coverage, in raster coordinates:
    device = raster + (rx, ry).  With ``use_clip``, coverage is multiplied by
    the runs (clip_pos device coordinates, clip_cov; clip_rows[r] is the
    first run of device row cy + r), and nothing outside them is touched.
    Source: ``shader`` (SHADER_*): ``solid`` is the premultiplied uint32 of a
    flat colour (straight RGBA in params[0:4]); gradients use params, the
    intervals (ts, fs, bs) and ``spread``; SHADER_IMAGE reads ``image``
    (premultiplied uint32) whose [0, 0] is device pixel (ix, iy).
    ``alpha`` scales gradient and image sources (a layer's opacity, a
    hairline's coverage).  ``blend``: a kernels/blend.py code.
    """
    th, tw = target.shape
    flat = target.reshape(-1)
    a8 = int(alpha * 255.0 + 0.5)
    buf = np.empty(tw, dtype=np.uint32)
    fbuf = np.empty((tw, 4))
    rows = clip_rows.shape[0] - 1
    solid_over = shader == SHADER_SOLID and blend == BLEND_NORMAL
    image_over = shader == SHADER_IMAGE and blend == BLEND_NORMAL and not use_clip
    for k in range(pos.shape[0]):
        py = pos[k, 0] + ry
        row = py - ty
        if row < 0 or row >= th:
            continue
        x0 = max(pos[k, 1] + rx, tx)
        x1 = min(pos[k, 2] + rx, tx + tw)
        if x1 <= x0:
            continue
        base = row * tw - tx  # flat index of device column 0 in this row
        if image_over and cov[k] >= 1.0:  # a layer composited whole: no call per row
            r = py - iy
            if 0 <= r < image.shape[0] and x0 >= ix and x1 <= ix + image.shape[1]:
                src_row = image[r, x0 - ix:x1 - ix]
                dst_row = flat[base + x0:base + x1]
                for i in range(x1 - x0):
                    if src_row[i] != 0:  # (a transparent pixel leaves the destination)
                        dst_row[i] = blend_argb32(src_row[i], dst_row[i], a8)
            continue
        j = end = 0
        if use_clip:
            r = py - cy
            if r < 0 or r >= rows:
                continue
            end = clip_rows[r + 1]
            j = _first_run(clip_pos, clip_rows[r], end, x0)
        while True:  # the span's runs: itself, or its parts under each clip run
            a, b, c = x0, x1, cov[k]
            if use_clip:
                if j >= end or clip_pos[j, 1] >= x1:
                    break
                a = max(x0, clip_pos[j, 1])
                b = min(x1, clip_pos[j, 2])
                c *= clip_cov[j]
                j += 1
            if b > a:
                if solid_over:  # as composite.composite_spans, without a call per run
                    c8 = int(c * 255.0 + 0.5)
                    if c8 > 0:
                        src = np.uint64(solid) if c8 >= 255 else scale_pixel(solid, c8 + 1)
                        sa = int(src >> np.uint64(24))
                        if sa == 255:
                            flat[base + a:base + b] = np.uint32(src)
                        elif sa > 0:
                            _blend_run(flat, base + a, base + b, src, np.uint64(256 - sa))
                else:
                    _paint_run(flat, base, a, b, py, c, shader, solid, params, ts, fs, bs,
                               spread, image, ix, iy, alpha, a8, blend, buf, fbuf)
            if not use_clip:
                break


# ------------------------------------------------------------ coverage runs
@kernel
def point_box(points, limit):
    """(bad, x0, y0, x1, y1): bad is the index of the first point not within
    ±limit (NaN included) or -1; the rest bound the points."""
    lo_x = lo_y = math.inf
    hi_x = hi_y = -math.inf
    for i in range(points.shape[0]):
        x = points[i, 0]
        y = points[i, 1]
        if not (abs(x) <= limit and abs(y) <= limit):
            return i, lo_x, lo_y, hi_x, hi_y
        lo_x = min(lo_x, x)
        hi_x = max(hi_x, x)
        lo_y = min(lo_y, y)
        hi_y = max(hi_y, y)
    return -1, lo_x, lo_y, hi_x, hi_y


@kernel
def points_outside(points, limit, x0, y0, x1, y1):
    """(bad, outside): bad as in point_box; outside is True when every point
    lies on one side of the box (x0, y0, x1, y1), so that nothing of the
    curves they control is inside it."""
    bad, lo_x, lo_y, hi_x, hi_y = point_box(points, limit)
    return bad, bad < 0 and (hi_x <= x0 or hi_y <= y0 or lo_x >= x1 or lo_y >= y1)


@kernel
def runs_miss(clip_pos, clip_rows, cy, x0, y0, x1, y1):
    """True when no run covers any pixel of the box [x0, x1) x [y0, y1)
    (device pixels, the box of a path's control points)."""
    r0 = max(int(math.floor(y0)) - cy, 0)
    r1 = min(int(math.ceil(y1)) - cy, clip_rows.shape[0] - 1)
    left = int(math.floor(x0))
    right = int(math.ceil(x1))
    for r in range(r0, r1):
        j = _first_run(clip_pos, clip_rows[r], clip_rows[r + 1], left)
        if j < clip_rows[r + 1] and clip_pos[j, 1] < right:
            return False
    return True


@kernel
def span_box(pos):
    """(x0, y0, x1, y1) bounding nonempty spans (row, x0, x1)."""
    x0, y0 = pos[0, 1], pos[0, 0]
    x1, y1 = pos[0, 2], pos[0, 0] + 1
    for k in range(1, pos.shape[0]):
        x0 = min(x0, pos[k, 1])
        x1 = max(x1, pos[k, 2])
        y0 = min(y0, pos[k, 0])
        y1 = max(y1, pos[k, 0] + 1)
    return x0, y0, x1, y1


@kernel
def runs_from_spans(pos, cov, rx, ry):
    """Sorted runs (device positions (m, 3), coverage) of spans in raster
    coordinates (device = raster + (rx, ry)), and their row index: rows[r]
    is the first run of device row y0 + r (returned), rows[-1] = m."""
    m = pos.shape[0]
    out = np.empty((m, 3), dtype=np.int64)
    out_cov = np.empty(m)
    if m == 0:
        return out, out_cov, np.zeros(1, dtype=np.int64), 0
    key = np.empty(m, dtype=np.int64)
    span = 0
    for k in range(m):
        span = max(span, pos[k, 2])
    span += 1
    for k in range(m):
        key[k] = pos[k, 0] * span + pos[k, 1]
    order = np.argsort(key)
    for i in range(m):
        k = order[i]
        out[i, 0] = pos[k, 0] + ry
        out[i, 1] = pos[k, 1] + rx
        out[i, 2] = pos[k, 2] + rx
        out_cov[i] = cov[k]
    return out, out_cov, row_index(out), out[0, 0]


@kernel
def row_index(runs):
    """rows[r] = the first run of row runs[0, 0] + r (sorted, nonempty runs);
    rows[-1] = the number of runs."""
    m = runs.shape[0]
    y0 = runs[0, 0]
    n_rows = runs[m - 1, 0] - y0 + 1
    rows = np.empty(n_rows + 1, dtype=np.int64)
    i = 0
    for r in range(n_rows):
        while i < m and runs[i, 0] < y0 + r:
            i += 1
        rows[r] = i
    rows[n_rows] = m
    return rows


@kernel
def intersect_runs(a_pos, a_cov, a_rows, a_y0, b_pos, b_cov, b_rows, b_y0):
    """The product of two sorted run sets: runs where both cover, coverage
    multiplied.  Returns (positions, coverage) sorted."""
    out = np.empty((a_pos.shape[0] + b_pos.shape[0] + 1, 3), dtype=np.int64)
    out_cov = np.empty(out.shape[0])
    m = 0
    y_lo = max(a_y0, b_y0)
    y_hi = min(a_y0 + a_rows.shape[0] - 1, b_y0 + b_rows.shape[0] - 1)
    for y in range(y_lo, y_hi):
        i, i_end = a_rows[y - a_y0], a_rows[y - a_y0 + 1]
        j, j_end = b_rows[y - b_y0], b_rows[y - b_y0 + 1]
        while i < i_end and j < j_end:
            x0 = max(a_pos[i, 1], b_pos[j, 1])
            x1 = min(a_pos[i, 2], b_pos[j, 2])
            if x1 > x0:
                c = a_cov[i] * b_cov[j]
                if c > 0.0:
                    if m == out.shape[0]:  # grow (each pair of runs adds at most one)
                        more = np.empty((2 * m, 3), dtype=np.int64)
                        more_cov = np.empty(2 * m)
                        for k in range(m):  # not slice assignment (docs/first-use.md)
                            more[k, 0] = out[k, 0]
                            more[k, 1] = out[k, 1]
                            more[k, 2] = out[k, 2]
                            more_cov[k] = out_cov[k]
                        out, out_cov = more, more_cov
                    out[m, 0] = y
                    out[m, 1] = x0
                    out[m, 2] = x1
                    out_cov[m] = c
                    m += 1
            if a_pos[i, 2] <= b_pos[j, 2]:
                i += 1
            else:
                j += 1
    return out[:m], out_cov[:m]


@kernel
def runs_from_map(values, x0, y0):
    """Sorted runs of a dense float map (its [0, 0] at device (x0, y0)):
    stretches of equal nonzero value."""
    h, w = values.shape
    out = np.empty((h * w, 3), dtype=np.int64)
    out_cov = np.empty(h * w)
    m = 0
    for r in range(h):
        x = 0
        while x < w:
            v = values[r, x]
            start = x
            while x < w and values[r, x] == v:
                x += 1
            if v > 0.0:
                out[m, 0] = y0 + r
                out[m, 1] = x0 + start
                out[m, 2] = x0 + x
                out_cov[m] = v
                m += 1
    return out[:m].copy(), out_cov[:m].copy()


# ------------------------------------------------------------- fills, fused
#: fill_paint's codes besides a bad point's index (>= 0).
PAINTED = -1
GROW = -2      # the spans reach outside the target: returned, not painted
NOTHING = -3   # nothing to draw


@kernel
def fill_paint(target, tx, ty, verbs, points, width, height, rx, ry, limit, tol, evenodd,
               antialias, scratch, clip_pos, clip_cov, clip_rows, cy, use_clip, shader, solid,
               params, ts, fs, bs, spread, image, ix, iy, alpha, blend):
    """Fill a path (points in raster coordinates: device minus (rx, ry)) on
    a width x height raster and paint it (paint_spans), in one call: the
    checks, the scan conversion and the painting of layers.fill.

    Returns (code, positions, coverage, scratch): code PAINTED, NOTHING (the
    control points' box lies wholly outside the raster or under no clip
    run, so nothing was scan converted; or nothing is covered),
    GROW (the spans, returned, reach outside the target: a layer must grow
    first), or the index of the first point beyond ±limit.
    """
    no_pos = np.empty((0, 3), dtype=np.int64)
    no_cov = np.empty(0)
    bad, x0, y0, x1, y1 = point_box(points, limit)
    if bad >= 0:
        return bad, no_pos, no_cov, scratch
    if x1 <= 0.0 or y1 <= 0.0 or x0 >= width or y0 >= height:
        return NOTHING, no_pos, no_cov, scratch
    if use_clip and runs_miss(clip_pos, clip_rows, cy, x0 + rx, y0 + ry, x1 + rx, y1 + ry):
        return NOTHING, no_pos, no_cov, scratch  # in the clip's box, not under it
    pos, cov, scratch = path_spans(verbs, points, width, height, tol, evenodd, antialias,
                                   scratch)
    if pos.shape[0] == 0:
        return NOTHING, no_pos, no_cov, scratch
    sx0, sy0, sx1, sy1 = span_box(pos)
    th, tw = target.shape
    if sx0 + rx < tx or sy0 + ry < ty or sx1 + rx > tx + tw or sy1 + ry > ty + th:
        return GROW, pos, cov, scratch
    paint_spans(target, tx, ty, pos, cov, rx, ry, clip_pos, clip_cov, clip_rows, cy, use_clip,
                shader, solid, params, ts, fs, bs, spread, image, ix, iy, alpha, blend)
    return PAINTED, no_pos, no_cov, scratch


# ---------------------------------------------------------------- strokes
@kernel
def stroke_spans(verbs, points, limit, tol, clip, r, join, cap, miter_limit, pattern, phase,
                 max_dashes, hairline, extend, matrix, budget, corners, width, height,
                 antialias, scratch):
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
                                                      hairline, extend, matrix, budget,
                                                      corners)
    if refused:
        return -1, refused, amount, no_pos, np.empty(0), scratch
    pos, cov, scratch = draw_polygons(outline, starts, width, height, False, antialias,
                                      np.zeros((1, 1), dtype=np.uint32), 0, True, scratch)
    return -1, 0, 0.0, pos, cov, scratch
