"""Where one small fill's time goes: a stage profile of Canvas.fill.

Run ``python tests/percall.py`` (docs/measurements.md, "Per-call cost").
The 2000 glyphs of bench scene i (13 px, one path each) are filled one by
one, and each stage is timed over all of them, per glyph:

- the whole ``Canvas.fill`` call (the paths' checks cached, as when a page
  is drawn again);
- its Python part (argument checks, the cached check of the path, the
  scratch buffer), without the kernel call;
- numba's dispatch: an empty kernel with fill_checked's signature;
- the kernel work by stage, timed inside one compiled loop (no dispatch):
  flattening, cells, the sweep to spans (resolved_spans), compositing;
- ``Canvas.fill_many`` of all of them (one kernel call), when it exists;
- skia-python's ``drawPath`` of the same glyphs, and Blend2D's fill_path.
"""

from __future__ import annotations

import os
import time

import numba
import numpy as np

from bezraster import bench
from bezraster.canvas import Canvas, _premultiplied
from bezraster.flatten import check_tolerance
from bezraster.kernels import composite as C
from bezraster.kernels import fill as F
from bezraster.kernels import scan as S
from bezraster.path import Path
from bezraster.raster import check_fill_rule, checked_arrays, outside_box
from bezraster.scratch import scratch

BLACK = (0.0, 0.0, 0.0, 1.0)


def best(fn, repeats: int = 7) -> float:
    """Best of ``repeats`` timed runs of fn() after one untimed, seconds."""
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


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
    rows = []

    def fill_all():
        for g in glyphs:
            canvas.fill(g, BLACK)
    rows.append(("Canvas.fill, whole call", best(fill_all) * per))

    def python_part():
        for g in glyphs:
            _premultiplied(BLACK)
            check_fill_rule("nonzero")
            check_tolerance(None)
            verbs, points, bad, box = checked_arrays(g, "Canvas.fill")
            outside_box(box, 1024, 1024)
            scratch()
    rows.append(("  Python part (checks, cached path check, scratch)", best(python_part) * per))

    args = [(canvas._pixels, *checked_arrays(g, "")[:2], 0.01, False, True,
             _premultiplied(BLACK), scratch()) for g in glyphs]

    def dispatch():
        for a in args:
            _empty(*a)
    rows.append(("  numba dispatch (empty kernel, same 8 arguments)", best(dispatch) * per))

    verbs = np.concatenate([g.verbs for g in glyphs])
    points = np.concatenate([g.points for g in glyphs])
    verbs.flags.writeable = points.flags.writeable = False
    vs = np.cumsum([0] + [g.verbs.size for g in glyphs])
    ps = np.cumsum([0] + [len(g.points) for g in glyphs])
    buf = np.zeros(1 << 16)
    prev = 0.0
    for stage, name in ((1, "flatten"), (2, "cells"), (3, "sweep to spans"), (4, "composite")):
        t = best(lambda: _stages(canvas._pixels, verbs, points, vs, ps, _premultiplied(BLACK),
                                 buf, stage)) * per
        rows.append((f"  kernel: {name}", t - prev))
        prev = t
    rows.append(("  kernel work, all stages", prev))
    if hasattr(canvas, "fill_many"):
        colors = [BLACK] * n
        rows.append(("Canvas.fill_many of all (one kernel call)",
                     best(lambda: canvas.fill_many(glyphs, colors)) * per))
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
        rows.append(("skia-python drawPath", best(skia_all) * per))
    blend2d = bench._blend2d()
    if blend2d is not None:
        bl = [bench.blend2d_path(g.verbs, g.points) for g in glyphs]
        image = blend2d.Image(1024, 1024)
        context = blend2d.Context(image)
        context.set_fill_style_rgba(0, 0, 0, 255)

        def blend2d_all():
            for b in bl:
                context.fill_path(b)
        rows.append(("Blend2D fill_path (0.2 px polylines)", best(blend2d_all) * per))
    print(f"{n} glyphs at 13 px (bench scene i), per glyph; load average "
          f"{[round(v, 2) for v in os.getloadavg()]}")
    for name, us in rows:
        print(f"{name:55}{us:8.2f} us")


if __name__ == "__main__":
    main()
