"""Stage profile of the fill pipeline (kernels/fill.py fill_pooled) on bench scenes.

Run ``python tests/fill_stages.py a,i,b,k`` (docs/measurements.md).  Every
fill of a scene (its Path and colour, taken from the bench's draw
closures) goes through fill_pooled's stage kernels inside one compiled
loop (no dispatch, buffers made once), stopping after a stage:

1. flatten (flatten.fill_flatten_into, compensated);
2. + drop contours left of the canvas, bound and make the cells;
3. + the exact overlap pass (exact.resolve_overlaps);
4. + the sweep to spans, stored (dense: scan._sweep_dense; else the radix
   sort and scan.sweep);
5. the same with the spans composited instead (dense: scan.sweep_composite,
   which stores none; else composite_spans), so "composite" is 5 - 4.

Each stage's figure is the difference from the row above, best of 15
interleaved rounds, in wall time (the machine is shared:
compare ratios), with the vertex, cell and span counts.
"""

from __future__ import annotations

import gc
import math
import os
import sys
import time

import numba
import numpy as np

from bezraster.canvas import _premultiplied
from bezraster.kernels import composite as C
from bezraster.kernels import exact as E
from bezraster.kernels import fill as F
from bezraster.kernels import flatten as FL
from bezraster.kernels import scan as S
from bezraster.raster import path_arrays
from bezraster.tools import bench


@numba.njit(nogil=True)
def _stages(pixels, verbs, points, vs, ps, colors, out, starts, flags, work, stack, cells,
            scratch, stage, counts):
    width = float(pixels.shape[1])
    height = float(pixels.shape[0])
    clip = (-F.CULL_MARGIN, -F.CULL_MARGIN, width + F.CULL_MARGIN, height + F.CULL_MARGIN)
    counts[:] = 0
    for k in range(vs.shape[0] - 1):
        v = verbs[vs[k]:vs[k + 1]]
        p = points[ps[k]:ps[k + 1]]
        n, nc = FL.fill_flatten_into(v, p, 0.01, clip, out, starts, flags, work,
                                     stack)
        counts[0] += n
        if stage < 2:
            continue
        verts, vstarts = S.without_left_polylines(out[:n], starts[:nc + 1])
        bound = S.cell_bound(verts, vstarts, width, height)
        m, _, _ = S.cells_from(verts, vstarts, 0, 0, width, height, True, cells, 0, bound,
                               0.0, height)
        counts[1] += m
        if stage < 3:
            continue
        made = E.resolve_overlaps(verts, vstarts, cells[:m], width, height, False)
        if stage < 4:
            continue
        dense, extent = S.dense_extent(made)
        if dense:
            if stage == 4:
                pos, cov, scratch, _ = S._sweep_dense(made, extent, width, False, scratch)
                counts[2] += pos.shape[0]
            else:
                scratch = S.sweep_composite(made, extent, width, False, scratch, pixels,
                                            colors[k])
            counts[3] += 1
        else:
            order, row_start, first_row = S.cells_by_row(made)
            pos, cov, _ = S.sweep(made, order, row_start, first_row, width, False)
            counts[2] += pos.shape[0]
            if stage == 5:
                C.composite_spans(pixels, pos, cov, colors[k])


def scene_fills(name):
    """(verbs, points, colours) of a bench scene's fills, and its canvas size."""
    sc = bench.SCENES[name]()
    vl, pl, colors = [], [], []
    for op in sc.ops:
        fn = op.draw_bezraster
        cell = dict(zip(fn.__code__.co_freevars, (c.cell_contents for c in fn.__closure__)))
        if "path" in cell:
            paths, cols = [cell["path"]], [cell["color"]]
        else:  # fill_many's op
            paths = list(cell["paths"])
            cols = [(0.0, 0.0, 0.0, 1.0)] * len(paths)  # scene j's literal colour
        for path, col in zip(paths, cols):
            v, p = path_arrays(path, "fill_stages")
            vl.append(np.asarray(v))
            pl.append(np.asarray(p))
            colors.append(_premultiplied(col))
    return vl, pl, np.array(colors, dtype=np.int64), sc


def main() -> None:
    names = (sys.argv[1] if len(sys.argv) > 1 else "a,i").split(",")
    for name in names:
        vl, pl, colors, sc = scene_fills(name)
        verbs = np.concatenate(vl)
        points = np.concatenate(pl)
        vs = np.cumsum([0] + [len(v) for v in vl])
        ps = np.cumsum([0] + [len(p) for p in pl])
        pixels = np.full((sc.height, sc.width), 0xFFFFFFFF, dtype=np.uint32)
        out = np.empty((1 << 20, 2))
        starts = np.empty(1 << 16, dtype=np.int64)
        flags = np.empty((1 << 20) + (1 << 16), dtype=np.uint8)
        work = np.empty((3, 4))
        stack = np.empty((FL._STACK, 10))
        cells = np.empty((1 << 21, 4))
        scratch = np.zeros(sc.width * sc.height + 4 * sc.width)
        counts = np.zeros(4, dtype=np.int64)

        def run(stage):
            return lambda: _stages(pixels, verbs, points, vs, ps, colors, out, starts, flags,
                                   work, stack, cells, scratch, stage, counts)
        fns = {s: run(s) for s in range(1, 6)}
        for fn in fns.values():
            fn()
        best = {s: math.inf for s in fns}
        gc.disable()
        for _ in range(15):
            for s, fn in fns.items():
                t0 = time.perf_counter()
                fn()
                best[s] = min(best[s], time.perf_counter() - t0)
        gc.enable()
        fns[4]()
        nv, nc, nsp, ndense = counts
        k = len(vl)
        print(f"scene {name}: {k} fills, {nv} vertices, {nc} cells, {nsp} spans "
              f"({ndense} dense sweeps); load {[round(x, 2) for x in os.getloadavg()]}")
        labels = ("flatten", "cells", "exact pass", "sweep to spans", "composite")
        prev = 0.0
        for s, label in zip(range(1, 6), labels):
            t = best[s] if s < 5 else best[5]
            base = prev if s < 5 else best[3]
            d = (t - base) if s < 5 else (best[5] - best[4])
            print(f"  {label:16} {d * 1e3:8.3f} ms  {d * 1e6 / k:7.3f} us a fill")
            prev = t if s < 5 else prev
        print(f"  {'total':16} {best[5] * 1e3:8.3f} ms  {best[5] * 1e6 / k:7.3f} us a fill")


if __name__ == "__main__":
    main()
