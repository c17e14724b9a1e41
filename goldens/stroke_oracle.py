"""Exact-area references for stroked shapes: the true coverage of the stroke region.

Used by generate.py (``--exact``) for every scene that has a ``stroke``, and by
tests/test_goldens.py through the .exact.png files it writes. Like generate.py
it does not use bezraster.

What "the stroke region" is
---------------------------
Skia's own geometry, computed to high precision. A stroke outline is Skia's
``Paint.getFillPath`` (its stroker, SkStroke, with the dash path effect
applied first) at ``resScale = RES_SCALE x`` the transform's scale, in user
space, then mapped to device space by the shape's transform (so the pen is
transformed too, as Skia and SVG do). SkStroke fits each offset curve with
quadratics to within 1 / (4 resScale) user units; at RES_SCALE = 1024 that is
below 2.5e-4 device px, and the round joins and caps are exact conics. The
outline is then filled, nonzero, by the exact-area oracle (bezraster.testing.oracle)
(flattened to FLAT_TOL = 5e-4 px, noded by shapely, area per pixel square).

Why Skia's geometry: the issue asks for strokes drawn as Skia draws them, and
Skia decides questions that have more than one defensible answer: a dot for a
zero-length subpath with round or square caps (and its orientation), a circle
at a cubic's cusp, a collinear cubic that doubles back stroked as lines with a
180-degree join, how dashes wrap around a closed contour. Skia's drawPath
renders exactly this outline, only at resScale 1 (offsets within 1/4 px) and
with its own anti-aliasing; the golden metric (goldens/support.py) then
measures Skia's render against this reference, i.e. Skia's anti-aliasing and
low-resolution stroking error with Skia's geometry as the truth.

The choice is checked against geometry built without Skia's stroker
(`independent_region`, ``python -m goldens.stroke_check``): closed
forms (capsule, annulus, rectangles, square caps, a dashed line) and, for every
golden case without dashes, an SVG-definition stroke built in shapely
(rectangles per line segment, the swept normals of each curve, miter / bevel /
round join polygons at the vertices, caps at the open ends). Results are in
goldens/README.md.

Hairlines
---------
Skia draws a stroke whose pen maps to at most 1 device px (both axis vectors
of the pen, measured with Skia's `fast_len` = max + min / 2) as an
anti-aliased hairline with alpha scaled by that width (the mean fast_len of
the two), and width 0 as a hairline of alpha 1. A Skia hairline is not a
1-px-wide stroke: in every column it crosses (row, for a steep line) it
covers one pixel's height centred on the line, so a 45-degree hairline
carries 1/sqrt(2) of a 1-px stroke's ink; round caps lengthen an open end by
pi/8 px (the area of the half disk), square caps by 1/2 px, and a zero-length
subpath with caps is a horizontal run of twice that length. bezraster
implements the same model (kernels/stroke.py). The reference is that model
computed exactly (`hairline_region`): the dash applied in user space, the
path mapped to device space and flattened to FLAT_TOL, each piece's
parallelogram of unit height along its minor axis, the end pieces of open
subpaths lengthened by the cap, all united and intersected with the pixel
squares, times the alpha factor. (The alternative, a 1-px-wide true stroke
times the width, has up to sqrt(2) times the ink of what both renderers draw
on diagonals: measured on stroke_thin_below_1px, 45.3 px^2 against Skia's
34.0 and bezraster's 34.0 on the same 1-px diagonal, so it would judge both
by a look neither draws.)

Accumulator
-----------
Fills keep fill_oracle.py's ideal accumulator (the fill rasterizer's model). A
stroke has none: its outline is bezraster's own construction, not Skia's, so
stroke pixels are held to the true coverage (accumulated = exact).
"""

from __future__ import annotations

import hashlib
import json
import math

import numpy as np
import shapely
import shapely.affinity
import skia

from bezraster.testing import oracle
from goldens import fill_oracle, svg_stroke
from goldens.fill_oracle import FLAT_TOL
from goldens.skia_scene import shape_path, skia_color, skia_matrix, stroke_paint

#: Stroke outline precision: Skia's stroker tolerance is 1 / (4 resScale) user units.
RES_SCALE = 1024.0

IDENTITY = (1, 0, 0, 1, 0, 0)


def has_strokes(sc: dict) -> bool:
    return any(shape.get("stroke") is not None for shape in sc["shapes"])


# --- which regime: hairline or stroke --------------------------------------------------

def res_scale(matrix: skia.Matrix) -> float:
    """Skia's ComputeResScaleForStroking: the larger length of the mapped axes."""
    sx = math.hypot(matrix.getScaleX(), matrix.getSkewY())
    sy = math.hypot(matrix.getSkewX(), matrix.getScaleY())
    return max(sx, sy)


def _fast_len(x: float, y: float) -> float:
    """Skia's fast_len (SkDraw.cpp): max + min / 2, an overestimate of the length."""
    a, b = sorted((abs(x), abs(y)))
    return b + a / 2


def hairline_factor(width: float, transform) -> float | None:
    """Alpha factor if Skia draws this pen as a hairline, None for a real stroke
    (SkDrawTreatAsHairline: the pen's mapped axes both have fast_len <= 1)."""
    if width == 0:
        return 1.0
    a, b, c, d, _, _ = (float(v) for v in transform)
    lengths = [_fast_len(a * width, b * width), _fast_len(c * width, d * width)]
    return sum(lengths) / 2 if all(v <= 1.0 for v in lengths) else None


# --- the outline -------------------------------------------------------------------------

def _fill_path(paint: skia.Paint, path: skia.Path, scale: float) -> skia.Path:
    out = skia.Path()
    paint.getFillPath(path, out, None, scale)
    return out


def stroke_outline(shape: dict) -> skia.Path:
    """Skia's device-space outline (to fill nonzero) of a shape's true stroke."""
    matrix = skia_matrix(shape.get("transform", IDENTITY))
    outline = _fill_path(stroke_paint(shape), shape_path(shape), RES_SCALE * res_scale(matrix))
    outline.transform(matrix)
    return outline


# --- hairlines ---------------------------------------------------------------------------

#: How far Skia's hairline caps lengthen an open end (device px): a square cap
#: by half a pixel, a round one by the area of a half disk of diameter 1.
HAIRLINE_CAP_EXTENSION = {"butt": 0.0, "square": 0.5, "round": math.pi / 8}


def hairline_polylines(shape: dict) -> list[tuple[np.ndarray, bool]]:
    """[(device-space polyline (n, 2), closed)] of a hairline shape: dashed in user
    space (Skia's dash path effect), mapped to device space, flattened to FLAT_TOL."""
    path = shape_path(shape)
    matrix = skia_matrix(shape.get("transform", IDENTITY))
    if shape.get("dash"):
        dasher = stroke_paint({**shape, "stroke_width": 0})
        path = _fill_path(dasher, path, RES_SCALE * res_scale(matrix))
    path.transform(matrix)
    out = []
    for segs, closed, start in svg_stroke.subpaths(path):
        pts = [np.array([start])]
        for ctrl, w in segs:
            n = oracle.pieces_for(ctrl, FLAT_TOL, w)
            pts.append(svg_stroke.evaluate(ctrl, w, np.arange(1, n + 1) / n)[0])
        out.append((np.vstack(pts), closed))
    return out


def _parallelograms(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per piece a -> b, the parallelogram of unit height along its minor axis, (k, 4, 2)."""
    d = b - a
    x_major = (np.abs(d[:, 0]) >= np.abs(d[:, 1]))[:, None, None]
    up = np.array([0.0, 0.5])
    side = np.array([0.5, 0.0])
    across = np.where(x_major, up, side)[:, 0, :]
    return np.stack([a - across, b - across, b + across, a + across], axis=1)


def hairline_region(shape: dict, width: int, height: int):
    """The exact region of Skia's hairline model (module docstring), in the canvas."""
    extend = HAIRLINE_CAP_EXTENSION[shape.get("line_cap", "butt")]
    parts = []
    for poly, closed in hairline_polylines(shape):
        if np.all(poly == poly[0]):            # zero length: a dot when capped
            if extend > 0 and (len(poly) > 1 or closed):  # not a lone moveTo
                x, y = poly[0]
                parts.append(shapely.box(x - extend, y - 0.5, x + extend, y + 0.5))
            continue
        keep = np.concatenate([[True], np.any(poly[1:] != poly[:-1], axis=1)])
        poly = poly[keep]                       # drop zero-length pieces
        if closed and not np.array_equal(poly[0], poly[-1]):
            poly = np.vstack([poly, poly[:1]])
        a, b = poly[:-1].copy(), poly[1:].copy()
        if not closed and extend > 0:
            u0 = (a[0] - b[0]) / np.hypot(*(a[0] - b[0]))
            u1 = (b[-1] - a[-1]) / np.hypot(*(b[-1] - a[-1]))
            a[0], b[-1] = a[0] + extend * u0, b[-1] + extend * u1
        parts.extend(shapely.polygons(_parallelograms(a, b)))
    region = shapely.union_all(parts) if parts else shapely.Polygon()
    return shapely.intersection(region, shapely.box(0, 0, width, height))


def nonzero_region(outline: skia.Path, width: int, height: int):
    """The region (within the canvas) where the outline's winding is not 0."""
    regions = oracle.winding_regions(oracle.skia_path_rings(outline, FLAT_TOL),
                                     shapely.box(0, 0, width, height))
    return shapely.union_all(list(regions.values())) if regions else shapely.Polygon()


def svg_region(shape: dict, width: int, height: int):
    """The shape's stroke by the SVG definition (svg_stroke.py), in device space
    within the canvas; None for a dashed stroke (not rebuilt) or a hairline
    (whose region is hairline_region)."""
    transform = shape.get("transform", IDENTITY)
    matrix = skia_matrix(transform)
    w = float(shape.get("stroke_width", 1.0))
    if shape.get("dash") or hairline_factor(w, transform) is not None:
        return None
    keys = (shape.get("line_join", "miter"), shape.get("line_cap", "butt"),
            float(shape.get("miter_limit", 4.0)))
    a, b, c, d, e, f = (float(v) for v in transform)
    region = svg_stroke.svg_stroke_region(shape_path(shape), w / 2, *keys, scale=res_scale(matrix))
    region = shapely.affinity.affine_transform(region, [a, c, b, d, e, f])
    return shapely.intersection(region, shapely.box(0, 0, width, height))


def stroke_region(shape: dict, width: int, height: int, which: str = "reference"):
    """(device-space region within the canvas, hairline alpha factor) of a shape's stroke.

    A hairline's region is hairline_region (whatever `which`). For a true
    stroke, which: "skia" Skia's outline, "svg" the SVG definition,
    "reference" (the golden reference) their union: Skia's geometry, where it
    adds to the SVG definition (a circle at a cusp, a join where a collinear
    curve doubles back), and the definition's area where Skia's outline
    leaves it out (the hole Skia leaves in a circle stroked wider than its
    diameter).
    """
    factor = hairline_factor(float(shape.get("stroke_width", 1.0)),
                             shape.get("transform", IDENTITY))
    if factor is not None:
        return hairline_region(shape, width, height), factor
    if which == "svg":
        return svg_region(shape, width, height), 1.0
    region = nonzero_region(stroke_outline(shape), width, height)
    rebuilt = svg_region(shape, width, height) if which == "reference" else None
    return (region if rebuilt is None else shapely.union(region, rebuilt)), 1.0


def stroke_coverage(shape: dict, width: int, height: int, which: str = "reference") -> np.ndarray:
    """Exact coverage (0..1) of the shape's stroke (see stroke_region), times the hairline factor."""
    region, factor = stroke_region(shape, width, height, which)
    return oracle.region_coverage(region, width, height) * factor


# --- the scene -----------------------------------------------------------------------------

def render_exact(sc: dict) -> tuple[np.ndarray, np.ndarray]:
    """(exact image, ideal-accumulator image), premultiplied RGBA floats in 0..255.

    Per shape its fill (oracle.py), then its stroke, composited source-over in float.
    """
    w, h = sc["width"], sc["height"]
    exact, accumulated = np.zeros((h, w, 4)), np.zeros((h, w, 4))
    if sc.get("background") is not None:
        c = skia_color(sc["background"])
        exact[:] = accumulated[:] = [c.fR * c.fA, c.fG * c.fA, c.fB * c.fA, c.fA]
    for shape in sc["shapes"]:
        layers = []
        if shape.get("fill") is not None:
            layers.append((shape["fill"], *fill_oracle.shape_coverage(shape, w, h)))
        if shape.get("stroke") is not None:
            cov = stroke_coverage(shape, w, h)
            layers.append((shape["stroke"], cov, cov))
        for color, cov_exact, cov_acc in layers:
            c = skia_color(color)
            src = np.array([c.fR * c.fA, c.fG * c.fA, c.fB * c.fA, c.fA])
            exact = src * cov_exact[..., None] + exact * (1 - c.fA * cov_exact[..., None])
            accumulated = src * cov_acc[..., None] + accumulated * (1 - c.fA * cov_acc[..., None])
    return exact * 255.0, accumulated * 255.0


def _key(sc: dict) -> str:
    return hashlib.sha1(json.dumps(sc, sort_keys=True).encode()).hexdigest()[:16]


#: Bump when the construction of the reference changes (invalidates the cache).
VERSION = 4


def render_exact_cached(name: str, sc: dict) -> tuple[np.ndarray, np.ndarray]:
    """render_exact, memoised on disk (fill_oracle.CACHE) by scene, FLAT_TOL and RES_SCALE."""
    f = fill_oracle.CACHE / f"{name}-{_key(sc)}-{FLAT_TOL}-stroke{RES_SCALE:g}v{VERSION}.npz"
    if f.exists():
        z = np.load(f)
        return z["exact"], z["accumulated"]
    exact, accumulated = render_exact(sc)
    fill_oracle.CACHE.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(f, exact=exact, accumulated=accumulated)
    return exact, accumulated
