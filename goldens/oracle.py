"""Exact-area oracle: the true coverage of a scene's shapes in each pixel, via shapely.

Used to measure how far Skia (the golden reference) and bezraster each are
from the truth, which is what the golden tolerance is derived from (see
goldens/measure.py and goldens/README.md).

Method, per shape:

1. Geometry: the shape's skia.Path (built by generate.py from the scene, so
   arcs are Skia's exact conics), transformed to device space, then flattened
   far finer than any renderer does: every segment is sampled uniformly with
   enough pieces that the chord error is below FLAT_TOL px (bound from the
   second differences of the control polygon: error <= max|B''| / (8 n^2)).
   Each contour becomes a closed ring.
2. Fill rule: the rings are noded (shapely.union_all of their segments) and
   polygonized into faces; each face is kept if the winding number of the
   rings at an interior point of the face passes the rule (nonzero: != 0,
   evenodd: odd). The union of kept faces is the filled region, exact for
   the polygon.
3. Coverage: the region is cut into one-pixel-high row strips, and each strip
   intersected with the pixel squares of its row; coverage = area (a pixel
   square has area 1).

Compositing is premultiplied source-over in float (no 8-bit rounding between
shapes), so the oracle image is the ideal that 8-bit renderers approximate.

The same faces also give the *ideal accumulator*: per pixel the sum of
winding x area, with the fill rule applied to the sum. That is what an exact
area-accumulating rasterizer (bezraster's design) computes; it equals the
truth except in pixels where regions of different winding meet (crossing or
coincident edges), which is how the golden figures separate bezraster's
implementation error from its model's limit.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from pathlib import Path

import numpy as np
import shapely
import skia

from generate import shape_path, skia_color, skia_matrix

FLAT_TOL = 5e-4


def _pieces(ctrl: np.ndarray, weight: float = 1.0) -> int:
    """Uniform pieces so that chord error < FLAT_TOL (conics get a 4x margin)."""
    if len(ctrl) < 3:
        return 1
    second = np.abs(ctrl[2:] - 2 * ctrl[1:-1] + ctrl[:-2]).max()
    degree = len(ctrl) - 1
    bound = degree * (degree - 1) * second * (4.0 if weight != 1.0 else 1.0)
    return max(1, min(200000, math.ceil(math.sqrt(bound / (8 * FLAT_TOL)))))


def _bezier(ctrl: np.ndarray, t: np.ndarray) -> np.ndarray:
    degree = len(ctrl) - 1
    t = t[:, None]
    return sum(math.comb(degree, i) * t**i * (1 - t) ** (degree - i) * p for i, p in enumerate(ctrl))


def _conic(ctrl: np.ndarray, w: float, t: np.ndarray) -> np.ndarray:
    t = t[:, None]
    b0, b1, b2 = (1 - t) ** 2, 2 * w * t * (1 - t), t**2
    return (b0 * ctrl[0] + b1 * ctrl[1] + b2 * ctrl[2]) / (b0 + b1 + b2)


def path_rings(path: skia.Path) -> list[np.ndarray]:
    """Closed rings (float64 (n, 2), first point not repeated) of a device-space path."""
    rings, current = [], []
    it = skia.Path.Iter(path, True)  # forceClose: fills close every contour
    while True:
        verb, points = it.next()
        if verb == skia.Path.kDone_Verb:
            break
        ctrl = np.array([(p.x(), p.y()) for p in points], dtype=np.float64)
        if verb == skia.Path.kMove_Verb:
            if len(current) > 2:
                rings.append(np.array(current))
            current = [tuple(ctrl[0])]
        elif verb == skia.Path.kClose_Verb:
            if len(current) > 2:
                rings.append(np.array(current))
            current = []
        else:
            if verb == skia.Path.kConic_Verb:
                w = it.conicWeight()
                t = np.linspace(0, 1, _pieces(ctrl, w) + 1)[1:]
                current.extend(map(tuple, _conic(ctrl, w, t)))
            else:
                t = np.linspace(0, 1, _pieces(ctrl) + 1)[1:]
                current.extend(map(tuple, _bezier(ctrl, t)))
    if len(current) > 2:
        rings.append(np.array(current))
    return rings


def winding_numbers(rings: list[np.ndarray], points: np.ndarray) -> np.ndarray:
    """Winding number of the rings around each point (y down; sign irrelevant here)."""
    total = np.zeros(len(points), dtype=np.int64)
    px, py = points[:, 0][:, None], points[:, 1][:, None]
    for ring in rings:
        a, b = ring, np.roll(ring, -1, axis=0)
        for lo in range(0, len(a), 4096):
            ax, ay = a[lo:lo + 4096, 0], a[lo:lo + 4096, 1]
            bx, by = b[lo:lo + 4096, 0], b[lo:lo + 4096, 1]
            cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
            up = (ay <= py) & (by > py) & (cross > 0)
            down = (ay > py) & (by <= py) & (cross < 0)
            total += up.sum(axis=1) - down.sum(axis=1)
    return total


def winding_regions(rings: list[np.ndarray], clip: shapely.Geometry) -> dict:
    """{winding number: region of the plane (within `clip`) with that winding}, 0 left out."""
    if not rings:
        return {}
    lines = shapely.MultiLineString([np.vstack([r, r[:1]]) for r in rings])
    lines = shapely.intersection(lines, clip.buffer(2.0, join_style="mitre"))
    boundary = shapely.union_all([lines, clip.boundary])  # nodes everything
    faces = list(shapely.get_parts(shapely.polygonize(shapely.get_parts(boundary))))
    faces = [f for f in faces if f.area > 0 and f.intersects(clip)]
    if not faces:
        return {}
    probes = np.array([f.point_on_surface().coords[0] for f in faces])
    w = winding_numbers(rings, probes)
    regions = {}
    for k in sorted(set(w.tolist()) - {0}):
        region = shapely.union_all([f for f, wi in zip(faces, w) if wi == k])
        regions[k] = shapely.intersection(region, clip)
    return regions


def coverage(region, width: int, height: int) -> np.ndarray:
    """Area of the region inside each pixel square, (height, width) floats in 0..1."""
    cov = np.zeros((height, width))
    if region.is_empty:
        return cov
    x0, y0, x1, y1 = region.bounds
    for y in range(max(0, int(math.floor(y0))), min(height, int(math.ceil(y1)))):
        strip = shapely.intersection(region, shapely.box(0, y, width, y + 1))
        if strip.is_empty:
            continue
        sx0, _, sx1, _ = strip.bounds
        xs = np.arange(max(0, int(math.floor(sx0))), min(width, int(math.ceil(sx1))))
        boxes = shapely.box(xs, y, xs + 1, y + 1)
        cov[y, xs] = shapely.area(shapely.intersection(strip, boxes))
    return np.clip(cov, 0.0, 1.0)


def shape_coverage(shape: dict, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """(exact, accumulated) coverage of one shape, (height, width) floats in 0..1.

    exact: area of the filled region in each pixel (the truth).
    accumulated: what an ideal area-accumulating rasterizer (bezraster's model:
    sum of winding x area per pixel, then the fill rule applied to that sum)
    gives. They differ only in pixels where regions of different winding meet
    inside the pixel (edge crossings, coincident edges): the model's limit.
    """
    path = shape_path(shape)
    if "transform" in shape:
        path.transform(skia_matrix(shape["transform"]))
    evenodd = shape.get("fill_rule") == "evenodd"
    regions = winding_regions(path_rings(path), shapely.box(0, 0, width, height))
    exact = np.zeros((height, width))
    integral = np.zeros((height, width))
    for k, region in regions.items():
        cov = coverage(region, width, height)
        integral += k * cov
        if (k % 2 == 1) if evenodd else True:
            exact += cov
    if evenodd:
        folded = np.abs(integral) % 2.0
        accumulated = np.where(folded > 1.0, 2.0 - folded, folded)
    else:
        accumulated = np.minimum(np.abs(integral), 1.0)
    return np.clip(exact, 0.0, 1.0), np.clip(accumulated, 0.0, 1.0)


def composite(sc: dict, coverages: list) -> np.ndarray:
    """Premultiplied RGBA in 0..255 floats, (height, width, 4), source-over in float."""
    w, h = sc["width"], sc["height"]
    out = np.zeros((h, w, 4))
    if sc.get("background") is not None:
        c = skia_color(sc["background"])
        out[:] = np.array([c.fR * c.fA, c.fG * c.fA, c.fB * c.fA, c.fA])
    for shape, cov in zip(sc["shapes"], coverages):
        if shape.get("fill") is None:
            continue
        c = skia_color(shape["fill"])
        src = np.array([c.fR * c.fA, c.fG * c.fA, c.fB * c.fA, c.fA])
        out = src * cov[..., None] + out * (1 - c.fA * cov[..., None])
    return out * 255.0


def render_exact(sc: dict) -> tuple[np.ndarray, np.ndarray]:
    """(exact image, ideal-accumulator image), premultiplied RGBA floats in 0..255."""
    covs = [shape_coverage(s, sc["width"], sc["height"]) if s.get("fill") is not None else None
            for s in sc["shapes"]]
    exact = composite(sc, [c[0] if c else None for c in covs])
    accumulated = composite(sc, [c[1] if c else None for c in covs])
    return exact, accumulated


#: Where render_exact_cached keeps results (the two 300-cubic splines take minutes).
CACHE = Path(os.environ.get("BEZRASTER_ORACLE_CACHE", "/tmp/bezraster-oracle-cache"))


def scene_key(sc: dict) -> str:
    return hashlib.sha1(json.dumps(sc, sort_keys=True).encode()).hexdigest()[:16]


def render_exact_cached(name: str, sc: dict) -> tuple[np.ndarray, np.ndarray]:
    """render_exact, memoised on disk by scene content and FLAT_TOL."""
    f = CACHE / f"{name}-{scene_key(sc)}-{FLAT_TOL}.npz"
    if f.exists():
        z = np.load(f)
        return z["exact"], z["accumulated"]
    exact, accumulated = render_exact(sc)
    CACHE.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(f, exact=exact, accumulated=accumulated)
    return exact, accumulated
