"""Where one small fill's time goes: a stage profile of Canvas.fill.

Run ``python tests/percall.py`` (docs/measurements.md, "Per-call cost").
The 2000 glyphs of bench scene i (13 px, one path each) are filled one by
one, and each stage is timed over all of them, per glyph:

- the whole ``Canvas.fill`` call (the paths' checks cached, as when a page
  is drawn again);
- its Python part (argument checks, the cached check of the path, the
  scratch buffer), without the kernel call;
- numba's dispatch: an empty kernel with fill_checked's signature;
- the kernel work, timed inside one compiled loop (no dispatch) up to
  each stage: flattening, cells, the sweep to spans (resolved_spans),
  compositing (so each stage is the difference from the row above);
- ``Canvas.fill_many`` of all of them (one kernel call), when it exists;
- skia-python's ``drawPath`` of the same glyphs, and Blend2D's fill_path.
"""

from __future__ import annotations

import gc
import math
import os
import time

import numba
import numpy as np

from bezraster.tools import bench_scenes as bench
from bezraster.canvas import Canvas, _premultiplied
from bezraster.flatten import check_tolerance
from bezraster.kernels import composite as C
from bezraster.kernels import fill as F
from bezraster.kernels import scan as S
from bezraster.path import Path
from bezraster.raster import check_fill_rule, checked_arrays, outside_box
from bezraster.scratch import scratch

BLACK = (0.0, 0.0, 0.0, 1.0)


def best_of(fns: dict, rounds: int = 15) -> dict:
    """Best time of each fn() (seconds) over ``rounds`` rounds that run each
    once in turn, after one untimed run each: the machine is shared, and
    interleaving gives every figure the same share of its load."""
    for fn in fns.values():
        fn()
    best = {name: math.inf for name in fns}
    gc.disable()
    try:
        for _ in range(rounds):
            for name, fn in fns.items():
                t0 = time.perf_counter()
                fn()
                best[name] = min(best[name], time.perf_counter() - t0)
    finally:
        gc.enable()
    return best


@numba.njit(nogil=True)
def _empty(pixels, verbs, points, tol, evenodd, antialias, color, scratch):
    return 0


@numba.njit(nogil=True)
def _stages(pixels, verbs, points, vs, ps, color, scratch, stage):
    """Run the pipeline up to ``stage`` (1 flatten, 2 cells, 3 spans, 4 composite)
    on every path; returns a count so nothing is optimised away."""
    width = float(pixels.shape[1])
    height = float(pixels.shape[0])
    total = 0
    for k in range(vs.shape[0] - 1):
        v = verbs[vs[k]:vs[k + 1]]
        p = points[ps[k]:ps[k + 1]]
        verts, starts = F.fill_polylines(v, p, width, height, 0.01)
        total += verts.shape[0]
        if stage < 2:
            continue
        cells = S.cells_of(verts, starts, width, height, True,
                           S.cell_bound(verts, starts, width, height))
        total += cells.shape[0]
        if stage < 3:
            continue
        pos, cov, scratch = F.resolved_spans(verts, starts, cells, width, height, False, True,
                                             scratch)
        total += pos.shape[0]
        if stage < 4:
            continue
        C.composite_spans(pixels, pos, cov, color)
    return total


def main() -> None:
    glyphs = [Path.from_arrays(v, p) for v, p in bench.page_glyphs()]
    n = len(glyphs)
    canvas = Canvas(1024, 1024, "white")
    for g in glyphs:
        checked_arrays(g, "percall")
    per = 1e6 / n
    black = _premultiplied(BLACK)
    fns = {}

    def fill_all():
        for g in glyphs:
            canvas.fill(g, BLACK)
    fns["Canvas.fill, whole call"] = fill_all

    def python_part():
        for g in glyphs:
            _premultiplied(BLACK)
            check_fill_rule("nonzero")
            check_tolerance(None)
            verbs, points, bad, box = checked_arrays(g, "Canvas.fill")
            outside_box(box, 1024, 1024)
            scratch()
    fns["  Python part (checks, cached path check, scratch)"] = python_part

    args = [(canvas._pixels, *checked_arrays(g, "")[:2], 0.01, False, True, black, scratch())
            for g in glyphs]

    def dispatch():
        for a in args:
            _empty(*a)
    fns["  numba dispatch (empty kernel, same 8 arguments)"] = dispatch

    verbs = np.concatenate([g.verbs for g in glyphs])
    points = np.concatenate([g.points for g in glyphs])
    verbs.flags.writeable = points.flags.writeable = False
    vs = np.cumsum([0] + [g.verbs.size for g in glyphs])
    ps = np.cumsum([0] + [len(g.points) for g in glyphs])
    buf = np.zeros(1 << 16)
    stages = ("flatten", "cells", "sweep to spans", "composite")
    for stage, name in enumerate(stages, 1):
        fns[f"  kernel: up to {name}"] = (
            lambda stage=stage: _stages(canvas._pixels, verbs, points, vs, ps, black, buf, stage))
    if hasattr(canvas, "fill_many"):
        fns["Canvas.fill_many of all (one kernel call)"] = lambda: canvas.fill_many(glyphs, BLACK)
    skia = bench._skia()
    if skia is not None:
        from bezraster.interop.skia import skia_path
        sk = [skia_path(np.asarray(g.verbs), np.asarray(g.points)) for g in glyphs]
        surface = skia.Surface(1024, 1024)
        sk_canvas = surface.getCanvas()
        paint = skia.Paint(Color4f=skia.Color4f(*BLACK), AntiAlias=True)

        def skia_all():
            for s in sk:
                sk_canvas.drawPath(s, paint)
        fns["skia-python drawPath"] = skia_all
    blend2d = bench._blend2d()
    if blend2d is not None:
        bl = [bench.blend2d_path(g.verbs, g.points) for g in glyphs]
        image = blend2d.Image(1024, 1024)
        context = blend2d.Context(image)
        context.set_fill_style_rgba(0, 0, 0, 255)

        def blend2d_all():
            for b in bl:
                context.fill_path(b)
        fns["Blend2D fill_path (0.2 px polylines)"] = blend2d_all
    best = best_of(fns)
    rows = [(name, t * per) for name, t in best.items()]
    print(f"{n} glyphs at 13 px (bench scene i), per glyph; load average "
          f"{[round(v, 2) for v in os.getloadavg()]}")
    for name, us in rows:
        print(f"{name:55}{us:8.2f} us")


if __name__ == "__main__":
    main()
