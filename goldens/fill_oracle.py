"""The exact image of a fill scene: each shape's true coverage, composited in float.

Used to measure how far Skia (the golden reference) and bezraster each are
from the truth, which is what the golden tolerance is derived from (see
goldens/measure.py and docs/measurements.md).

Per shape: its skia.Path (goldens/skia_scene.py, so arcs are Skia's exact
conics), transformed to device space, is handed to the one exact-area oracle,
``bezraster.testing.oracle`` (its docstring has the method: rings flattened
within FLAT_TOL, faces noded by shapely, winding numbers by ray crossings,
area per pixel by strips).  The regions of each winding number give both the
truth (fill rule per point) and the *ideal accumulator* (fill rule applied to
the per-pixel sum of winding x area, what an exact area-accumulating
rasterizer computes); they differ only where regions of different winding
meet inside a pixel, which is how the golden figures separate bezraster's
implementation error from its model's limit.

Compositing is premultiplied source-over in float (no 8-bit rounding between
shapes), so the oracle image is the ideal that 8-bit renderers approximate.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import numpy as np
import shapely

from bezraster.testing import oracle
from goldens.skia_scene import shape_path, skia_color, skia_matrix

#: The oracle's chord tolerance for the golden scenes (px): coarser than the
#: tests' default, as the 300-cubic splines otherwise take many minutes.
FLAT_TOL = 5e-4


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
    rings = oracle.skia_path_rings(path, FLAT_TOL)
    regions = oracle.winding_regions(rings, shapely.box(0, 0, width, height))
    exact = np.zeros((height, width))
    integral = np.zeros((height, width))
    for k, region in regions.items():
        cov = oracle.region_coverage(region, width, height)
        integral += k * cov
        if (k % 2 == 1) if evenodd else True:
            exact += cov
    accumulated = oracle.accumulate(integral, evenodd)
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
