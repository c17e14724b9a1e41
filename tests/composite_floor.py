"""The composite stage of bench scene a against the memory floor.

Run ``python tests/composite_floor.py`` (docs/measurements.md, "Compositing
against the memory floor").  The spans of scene a's 200 fills are made once
(kernels/fill.py path_spans); then, in one compiled loop each:

- the composite stage: kernels/composite.py composite_spans of every fill's
  spans onto the canvas, in order (what Canvas.fill does after the sweep);
- the floor: every covered pixel read and written once, the same spans in
  the same order, with the cheapest change that cannot be optimised away
  (an add of zero through a volatile-free loop the compiler vectorises);
- a streaming pass over one contiguous buffer of as many pixels (what the
  memory system gives without span boundaries).

Best of ``ROUNDS`` runs each, interleaved (the machine is shared: more
rounds find its quiet moments).
"""

from __future__ import annotations

import os
import time

import numba
import numpy as np

from bezraster.tools import bench
from bezraster.canvas import _premultiplied
from bezraster.kernels import composite as C
from bezraster.kernels import fill as F
from bezraster.raster import path_arrays

ROUNDS = 60


@numba.njit(nogil=True)
def _composite_all(pixels, pos, cov, starts, colors):
    for k in range(colors.shape[0]):
        C.composite_spans(pixels, pos[starts[k]:starts[k + 1]], cov[starts[k]:starts[k + 1]],
                          colors[k])


@numba.njit(nogil=True)
def _touch_all(pixels, pos, bump):
    """Every span's pixels read and written once (bump is 0 at run time)."""
    flat = pixels.reshape(-1)
    width = pixels.shape[1]
    for k in range(pos.shape[0]):
        run = flat[pos[k, 0] * width + pos[k, 1]:pos[k, 0] * width + pos[k, 2]]
        for i in range(run.size):
            run[i] = run[i] + bump


@numba.njit(nogil=True)
def _stream(buffer, bump):
    for i in range(buffer.size):
        buffer[i] = buffer[i] + bump


def main() -> None:
    sc = bench.SCENES["a"]()
    pos_parts, cov_parts, colors = [], [], []
    for op in sc.ops:  # fill_op's closure holds the Path and the colour
        cell = dict(zip(op.draw_bezraster.__code__.co_freevars,
                        (c.cell_contents for c in op.draw_bezraster.__closure__)))
        verbs, points = path_arrays(cell["path"], "composite_floor")
        pos, cov, _ = F.path_spans(verbs, points, 1024.0, 1024.0, 0.01, False, True,
                                   np.zeros(0))
        pos_parts.append(pos)
        cov_parts.append(cov)
        colors.append(_premultiplied(cell["color"]))
    starts = np.cumsum([0] + [len(c) for c in cov_parts])
    pos = np.concatenate(pos_parts)
    cov = np.concatenate(cov_parts)
    colors = np.array(colors, dtype=np.int64)
    pixels = np.full((1024, 1024), 0xFFFFFFFF, dtype=np.uint32)
    covered = int((pos[:, 2] - pos[:, 1]).sum())
    stream = np.zeros(covered, dtype=np.uint32)
    bump = np.uint32(0)
    runs = {"composite": lambda: _composite_all(pixels, pos, cov, starts, colors),
            "floor": lambda: _touch_all(pixels, pos, bump),
            "stream": lambda: _stream(stream, bump)}
    best = {name: 1e9 for name in runs}
    for fn in runs.values():
        fn()
    for _ in range(ROUNDS):
        for name, fn in runs.items():
            t0 = time.perf_counter()
            fn()
            best[name] = min(best[name], time.perf_counter() - t0)
    spans = len(cov)
    print(f"scene a: {spans} spans, {covered} covered pixels ({covered * 8 / 1e6:.1f} MB read "
          f"and written); load average {[round(v, 2) for v in os.getloadavg()]}")
    for name in runs:
        print(f"{name:10} {best[name] * 1e3:7.2f} ms  "
              f"({covered * 8 / best[name] / 1e9:5.1f} GB/s)")
    print(f"composite / floor = {best['composite'] / best['floor']:.2f}, "
          f"composite / stream = {best['composite'] / best['stream']:.2f}")


if __name__ == "__main__":
    main()
