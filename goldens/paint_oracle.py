"""Exact references of the paint goldens: each scene drawn in float from closed forms.

What the paint goldens need to tell Skia's own errors from bezraster's is
the ideal picture (goldens/fill_oracle.py for why): here, per pixel,

- coverage: the exact area of every fill (oracle.shape_coverage), stroke
  (stroke_oracle.stroke_coverage) and anti-aliased clip inside the pixel;
  an aliased clip covers the pixels whose centre it contains (winding
  numbers at the centres);
- shading at the pixel centre, from the definitions: a linear gradient's
  t is the projection onto start -> end; a radial gradient's t is the
  largest t whose circle (centre focal + t (center - focal), radius
  focal_radius + t (radius - focal_radius) >= 0) passes through the point,
  as SVG 2 and the HTML canvas define it, transparent where there is none;
  pad clamps t, repeat takes t mod 1, reflect folds t mod 2; colours are
  interpolated unpremultiplied between 8-bit stop colours (Skia's
  default), stops at 0 and 1 implied, the later of two stops at one offset
  winning at that offset;
- compositing in premultiplied float: W3C Compositing and Blending Level 1
  (result = (1 - ab) cs + (1 - as) cb + as ab B(Cb, Cs), alpha as + ab -
  as ab), each mode's B from the specification, coverage interpolating
  between the destination and that result;
- clips multiply coverage; a group that is a layer (opacity < 1, a blend
  mode, a mask, isolate) is drawn into a transparent float buffer and
  composited with opacity x mask through the clip outside it; a mask is
  its items drawn on a transparent buffer, its value luminance (0.2126,
  0.7152, 0.0722 of the premultiplied colour) or alpha.

No bezraster, and no Skia drawing: Skia only supplies paths (generate.py's
shape_path, Skia's exact arcs) for the shapely geometry. Results are cached
like oracle.py's.
"""

from __future__ import annotations

import numpy as np

from bezraster.testing import oracle
from goldens import fill_oracle, stroke_oracle
from goldens.generate_paint import is_layer, sk_color8
from goldens.skia_scene import shape_path, skia_matrix

IDENTITY = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
#: Bump when the construction changes (invalidates the cache).
VERSION = 1


def compose(m, n) -> tuple:
    """SVG matrix m after n."""
    a, b, c, d, e, f = m
    p, q, r, s, t, u = (float(v) for v in n)
    return (a * p + c * q, b * p + d * q, a * r + c * s, b * r + d * s,
            a * t + c * u + e, b * t + d * u + f)


def invert(m) -> tuple:
    a, b, c, d, e, f = m
    det = a * d - b * c
    ia, ib, ic, id_ = d / det, -b / det, -c / det, a / det
    return ia, ib, ic, id_, -(ia * e + ic * f), -(ib * e + id_ * f)


def straight(value) -> np.ndarray:
    """A scene colour as straight RGBA floats, quantised to 8 bits."""
    argb = sk_color8(value)
    return np.array([(argb >> 16) & 255, (argb >> 8) & 255, argb & 255, (argb >> 24) & 255]) / 255.0


# --- shading -----------------------------------------------------------------------------

def gradient_t(grad: dict, matrix, w: int, h: int) -> tuple[np.ndarray, np.ndarray]:
    """(t before spreading, defined) at every pixel centre."""
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    a, b, c, d, e, f = invert(compose(matrix, grad.get("transform", IDENTITY)))
    gx, gy = a * xs + c * ys + e, b * xs + d * ys + f
    if grad["type"] == "linear":
        (sx, sy), (ex, ey) = grad["start"], grad["end"]
        vx, vy = ex - sx, ey - sy
        return ((gx - sx) * vx + (gy - sy) * vy) / (vx * vx + vy * vy), np.ones((h, w), bool)
    fx, fy = grad.get("focal", grad["center"])
    r0 = float(grad.get("focal_radius", 0.0))
    dx, dy = grad["center"][0] - fx, grad["center"][1] - fy
    dr = float(grad["radius"]) - r0
    # |g - focal - t (dx, dy)| = r0 + t dr:  A t^2 - 2 B t + C = 0
    qx, qy = gx - fx, gy - fy
    A = dx * dx + dy * dy - dr * dr
    B = qx * dx + qy * dy + r0 * dr
    C = qx * qx + qy * qy - r0 * r0
    with np.errstate(divide="ignore", invalid="ignore"):
        if abs(A) < 1e-9 * (dx * dx + dy * dy + dr * dr):
            roots = [C / (2 * B)]
        else:
            root = np.sqrt(B * B - A * C)
            roots = [(B + root) / A, (B - root) / A]
        best = np.full((h, w), -np.inf)  # the largest root with a radius >= 0
        for cand in roots:
            ok = np.isfinite(cand) & (r0 + cand * dr >= 0)
            best = np.where(ok & (cand > best), cand, best)
        t = np.where(np.isfinite(best), best, 0.0)
    return t, np.isfinite(best)


def spread(t: np.ndarray, how: str) -> np.ndarray:
    if how == "repeat":
        return t - np.floor(t)
    if how == "reflect":
        u = np.mod(t, 2.0)
        return np.where(u > 1.0, 2.0 - u, u)
    return np.clip(t, 0.0, 1.0)


def stop_colors(stops, t: np.ndarray) -> np.ndarray:
    """Straight RGBA at t in [0, 1]: piecewise linear between stops (implied at
    0 and 1); at an offset held by two stops, the later one's colour."""
    offsets = np.array([0.0] + [float(o) for o, _ in stops] + [1.0])
    colors = np.array([straight(stops[0][1])] + [straight(c) for _, c in stops]
                      + [straight(stops[-1][1])])
    i = np.clip(np.searchsorted(offsets, t, side="right") - 1, 0, len(offsets) - 2)
    o0, o1 = offsets[i], offsets[i + 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(o1 > o0, (t - o0) / (o1 - o0), 1.0)
    return colors[i] + f[..., None] * (colors[i + 1] - colors[i])


def paint_rgba(value, matrix, w: int, h: int) -> np.ndarray:
    """Premultiplied RGBA floats (h, w, 4) of a colour or gradient."""
    if not isinstance(value, dict):
        rgba = np.broadcast_to(straight(value), (h, w, 4))
    else:
        t, defined = gradient_t(value, matrix, w, h)
        rgba = stop_colors(value["stops"], spread(t, value.get("spread", "pad")))
        rgba = rgba * defined[..., None]
    return np.concatenate([rgba[..., :3] * rgba[..., 3:], rgba[..., 3:]], axis=-1)


# --- blending (W3C Compositing and Blending Level 1) ---------------------------------------

def _lum(c):
    return 0.3 * c[..., 0:1] + 0.59 * c[..., 1:2] + 0.11 * c[..., 2:3]


def _clip_color(c):
    l = _lum(c)
    n = c.min(axis=-1, keepdims=True)
    x = c.max(axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = np.where(n < 0, l + (c - l) * l / (l - n), c)
        c = np.where(x > 1, l + (c - l) * (1 - l) / (x - l), c)
    return c


def _set_lum(c, l):
    return _clip_color(c + (l - _lum(c)))


def _sat(c):
    return c.max(axis=-1, keepdims=True) - c.min(axis=-1, keepdims=True)


def _set_sat(c, s):
    lo = c.min(axis=-1, keepdims=True)
    span = _sat(c)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(span > 0, (c - lo) * s / span, 0.0)


def blend_function(mode: str, cb, cs):
    """B(Cb, Cs) on unpremultiplied colours (..., 3)."""
    if mode == "normal":
        return cs
    if mode == "multiply":
        return cb * cs
    if mode == "screen":
        return cb + cs - cb * cs
    if mode in ("overlay", "hard-light"):
        a, b = (cs, cb) if mode == "hard-light" else (cb, cs)  # overlay = hard-light swapped
        return np.where(a <= 0.5, b * 2 * a, b + (2 * a - 1) - b * (2 * a - 1))
    if mode == "darken":
        return np.minimum(cb, cs)
    if mode == "lighten":
        return np.maximum(cb, cs)
    with np.errstate(divide="ignore", invalid="ignore"):
        if mode == "color-dodge":
            return np.where(cb == 0, 0.0, np.where(cs >= 1, 1.0, np.minimum(1.0, cb / (1 - cs))))
        if mode == "color-burn":
            return np.where(cb == 1, 1.0,
                            np.where(cs <= 0, 0.0, 1 - np.minimum(1.0, (1 - cb) / cs)))
    if mode == "soft-light":
        d = np.where(cb <= 0.25, ((16 * cb - 12) * cb + 4) * cb, np.sqrt(cb))
        return np.where(cs <= 0.5, cb - (1 - 2 * cs) * cb * (1 - cb), cb + (2 * cs - 1) * (d - cb))
    if mode == "difference":
        return np.abs(cb - cs)
    if mode == "exclusion":
        return cb + cs - 2 * cb * cs
    if mode == "hue":
        return _set_lum(_set_sat(cs, _sat(cb)), _lum(cb))
    if mode == "saturation":
        return _set_lum(_set_sat(cb, _sat(cs)), _lum(cb))
    if mode == "color":
        return _set_lum(cs, _lum(cb))
    return _set_lum(cb, _lum(cs))  # luminosity


def composite(dst, src, cov, mode: str):
    """dst with premultiplied src blended in at coverage cov (h, w)."""
    sa, da = src[..., 3:], dst[..., 3:]
    with np.errstate(divide="ignore", invalid="ignore"):
        cs = np.where(sa > 0, src[..., :3] / sa, 0.0)
        cb = np.where(da > 0, dst[..., :3] / da, 0.0)
    color = (1 - da) * src[..., :3] + (1 - sa) * dst[..., :3] \
        + sa * da * blend_function(mode, cb, cs)
    result = np.concatenate([color, sa + da - sa * da], axis=-1)
    return dst + cov[..., None] * (result - dst)


# --- coverage ------------------------------------------------------------------------------

def fill_coverage(item: dict, matrix, w: int, h: int) -> np.ndarray:
    return fill_oracle.shape_coverage({**item, "transform": list(matrix)}, w, h)[0]


def clip_coverage(clip: dict, matrix, w: int, h: int) -> np.ndarray:
    m = compose(matrix, clip.get("transform", IDENTITY))
    if clip.get("antialias", True):
        return fill_coverage(clip, m, w, h)
    path = shape_path(clip)
    path.transform(skia_matrix(m))
    rings = oracle.skia_path_rings(path, fill_oracle.FLAT_TOL)
    xs = np.arange(w) + 0.5
    winding = np.array([oracle.winding_numbers(rings, np.column_stack([xs, np.full(w, y + 0.5)]))
                        for y in range(h)])  # a row at a time: bounded memory
    inside = winding % 2 == 1 if clip.get("fill_rule") == "evenodd" else winding != 0
    return inside.astype(float)


# --- the scene -----------------------------------------------------------------------------

def draw_items(buf, items, matrix, clip, w: int, h: int):
    for item in items:
        m = compose(matrix, item.get("transform", IDENTITY))
        own = clip_coverage(item["clip"], m, w, h) if "clip" in item else None
        if "group" in item and is_layer(item):
            layer = draw_items(np.zeros((h, w, 4)), item["group"], m,
                               np.ones((h, w)) if own is None else own, w, h)
            factor = float(item.get("opacity", 1.0))
            if "mask" in item:
                shown = draw_items(np.zeros((h, w, 4)), item["mask"]["shapes"], m,
                                   np.ones((h, w)), w, h)
                if item["mask"].get("mode", "luminance") == "alpha":
                    value = shown[..., 3]
                else:
                    value = shown[..., :3] @ np.array([0.2126, 0.7152, 0.0722])
                factor = factor * value[..., None]
            buf = composite(buf, layer * factor, clip, item.get("blend", "normal"))
            continue
        inner = clip if own is None else clip * own
        if "group" in item:
            buf = draw_items(buf, item["group"], m, inner, w, h)
            continue
        mode = item.get("blend", "normal")
        if item.get("fill") is not None:
            buf = composite(buf, paint_rgba(item["fill"], m, w, h),
                            fill_coverage(item, m, w, h) * inner, mode)
        if item.get("stroke") is not None:
            cov = stroke_oracle.stroke_coverage({**item, "stroke": "#000", "transform": list(m)},
                                                w, h)
            buf = composite(buf, paint_rgba(item["stroke"], m, w, h), cov * inner, mode)
    return buf


def render_exact(sc: dict) -> np.ndarray:
    """The ideal image, premultiplied RGBA floats in 0..255, (h, w, 4)."""
    w, h = int(sc["width"]), int(sc["height"])
    buf = np.zeros((h, w, 4))
    if sc.get("background") is not None:
        buf[:] = paint_rgba(sc["background"], IDENTITY, 1, 1)[0, 0]
    return draw_items(buf, sc["shapes"], IDENTITY, np.ones((h, w)), w, h) * 255.0


def render_exact_cached(name: str, sc: dict) -> np.ndarray:
    key = f"{fill_oracle.scene_key(sc)}-{fill_oracle.FLAT_TOL}-v{VERSION}"
    f = fill_oracle.CACHE / f"paint-{name}-{key}.npz"
    if f.exists():
        return np.load(f)["exact"]
    exact = render_exact(sc)
    fill_oracle.CACHE.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(f, exact=exact)
    return exact
