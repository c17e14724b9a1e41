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
outline is then filled, nonzero, by goldens/oracle.py's exact machinery
(flattened to FLAT_TOL = 5e-4 px, noded by shapely, area per pixel square).

Why Skia's geometry: the issue asks for strokes drawn as Skia draws them, and
Skia decides questions that have more than one defensible answer: a dot for a
zero-length subpath with round or square caps (and its orientation), a circle
at a cubic's cusp, a collinear cubic that doubles back stroked as lines with a
180-degree join, how dashes wrap around a closed contour. Skia's drawPath
renders exactly this outline, only at resScale 1 (offsets within 1/4 px) and
with its own anti-aliasing; the golden metric (tests/golden_support.py) then
measures Skia's render against this reference, i.e. Skia's anti-aliasing and
low-resolution stroking error with Skia's geometry as the truth.

The choice is checked against geometry built without Skia's stroker
(`independent_region`, ``python goldens/stroke_oracle.py --check``): closed
forms (capsule, annulus, rectangles, square caps, a dashed line) and, for every
golden case without dashes, an SVG-definition stroke built in shapely
(rectangles per line segment, the swept normals of each curve, miter / bevel /
round join polygons at the vertices, caps at the open ends). Results are in
goldens/README.md.

Hairlines
---------
Skia draws a stroke whose device width is <= 1 px (both axis vectors of the
pen mapped by the transform, with its `fast_len` = max + min / 2) as a 1-px
anti-aliased hairline with alpha scaled by the width, and width 0 as a 1-px
hairline. The reference for those is defined to be what that rule means with
exact area: the dash applied in user space, the path mapped to device space,
stroked there with a 1-px pen of the shape's own cap and join, its
exact coverage multiplied by the device width (the mean length of the pen's
mapped axis vectors; 1 for width 0). For a 1-px-wide line this equals the
true area coverage of the thin line wherever the line is centred on a pixel
or on a pixel boundary, and is blurred over two pixels like Skia's hairline
elsewhere. Cases are kept out of the zone where Skia's fast_len and the true
mapped length disagree about being <= 1 (`hairline_factor` refuses them).

Accumulator
-----------
Fills keep oracle.py's ideal accumulator (the fill rasterizer's model). A
stroke has none: its outline is bezraster's own construction, not Skia's, so
stroke pixels are held to the true coverage (accumulated = exact).
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import shapely
import shapely.affinity
import skia

import oracle
import svg_stroke
from generate import shape_path, skia_color, skia_matrix, stroke_paint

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
    """Alpha factor if Skia draws this pen as a hairline (None: a real stroke).

    Raises ValueError when Skia's rule (fast_len of the mapped pen axes <= 1)
    and the true mapped lengths disagree: no honest reference exists there.
    """
    if width == 0:
        return 1.0
    a, b, c, d, _, _ = (float(v) for v in transform)
    axes = [(a * width, b * width), (c * width, d * width)]
    skia_hair = all(_fast_len(x, y) <= 1.0 for x, y in axes)
    lengths = [math.hypot(x, y) for x, y in axes]
    true_hair = all(v <= 1.0 for v in lengths)
    if skia_hair != true_hair:
        raise ValueError(f"pen width {width} under {tuple(transform)}: Skia's hairline test "
                         f"(fast_len) and the device width ({lengths}) disagree")
    return sum(lengths) / 2 if skia_hair else None


# --- the outline -------------------------------------------------------------------------

def _fill_path(paint: skia.Paint, path: skia.Path, scale: float) -> skia.Path:
    out = skia.Path()
    paint.getFillPath(path, out, None, scale)
    return out


def stroke_outline(shape: dict) -> tuple[skia.Path, float]:
    """(device-space outline to fill nonzero, alpha factor) of a shape's stroke."""
    transform = shape.get("transform", IDENTITY)
    matrix = skia_matrix(transform)
    paint = stroke_paint(shape)
    factor = hairline_factor(paint.getStrokeWidth(), transform)
    path = shape_path(shape)
    scale = RES_SCALE * res_scale(matrix)
    if factor is None:
        outline = _fill_path(paint, path, scale)
        outline.transform(matrix)
        return outline, 1.0
    if paint.getPathEffect() is not None:  # dash in user space, as Skia does
        dasher = skia.Paint(paint)
        dasher.setStrokeWidth(0)
        path = _fill_path(dasher, path, scale)
    path.transform(matrix)
    pen = stroke_paint({**shape, "stroke_width": 1.0, "dash": None})
    return _fill_path(pen, path, RES_SCALE), factor


def nonzero_region(outline: skia.Path, width: int, height: int):
    """The region (within the canvas) where the outline's winding is not 0."""
    regions = oracle.winding_regions(oracle.path_rings(outline), shapely.box(0, 0, width, height))
    return shapely.union_all(list(regions.values())) if regions else shapely.Polygon()


def svg_region(shape: dict, width: int, height: int):
    """The shape's stroke by the SVG definition (svg_stroke.py), in device space
    within the canvas; None for a dashed stroke (not rebuilt)."""
    if shape.get("dash"):
        return None
    transform = shape.get("transform", IDENTITY)
    matrix = skia_matrix(transform)
    w = float(shape.get("stroke_width", 1.0))
    keys = (shape.get("line_join", "miter"), shape.get("line_cap", "butt"),
            float(shape.get("miter_limit", 4.0)))
    path = shape_path(shape)
    if hairline_factor(w, transform) is None:
        a, b, c, d, e, f = (float(v) for v in transform)
        region = svg_stroke.svg_stroke_region(path, w / 2, *keys, scale=res_scale(matrix))
        region = shapely.affinity.affine_transform(region, [a, c, b, d, e, f])
    else:  # a hairline: the 1-px pen is in device space
        path.transform(matrix)
        region = svg_stroke.svg_stroke_region(path, 0.5, *keys, scale=1.0)
    return shapely.intersection(region, shapely.box(0, 0, width, height))


def stroke_region(shape: dict, width: int, height: int, which: str = "reference"):
    """(device-space region within the canvas, hairline alpha factor) of a shape's stroke.

    which: "skia" Skia's outline, "svg" the SVG definition, "reference" (the
    golden reference) their union: Skia's geometry, where it adds to the SVG
    definition (a circle at a cusp, a join where a collinear curve doubles
    back), and the definition's area where Skia's outline leaves it out (the
    hole Skia leaves in a circle stroked wider than its diameter).
    """
    outline, factor = stroke_outline(shape)
    if which == "svg":
        return svg_region(shape, width, height), factor
    region = nonzero_region(outline, width, height)
    rebuilt = svg_region(shape, width, height) if which == "reference" else None
    return (region if rebuilt is None else shapely.union(region, rebuilt)), factor


def stroke_coverage(shape: dict, width: int, height: int, which: str = "reference") -> np.ndarray:
    """Exact coverage (0..1) of the shape's stroke (see stroke_region), times the hairline factor."""
    region, factor = stroke_region(shape, width, height, which)
    return oracle.coverage(region, width, height) * factor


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
            layers.append((shape["fill"], *oracle.shape_coverage(shape, w, h)))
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
VERSION = 2


def render_exact_cached(name: str, sc: dict) -> tuple[np.ndarray, np.ndarray]:
    """render_exact, memoised on disk (oracle.CACHE) by scene, FLAT_TOL and RES_SCALE."""
    f = oracle.CACHE / f"{name}-{_key(sc)}-{oracle.FLAT_TOL}-stroke{RES_SCALE:g}v{VERSION}.npz"
    if f.exists():
        z = np.load(f)
        return z["exact"], z["accumulated"]
    exact, accumulated = render_exact(sc)
    oracle.CACHE.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(f, exact=exact, accumulated=accumulated)
    return exact, accumulated
