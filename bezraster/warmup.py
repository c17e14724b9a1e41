"""``bezraster warm-up``: compile every kernel ahead, with visible progress.

numba compiles a kernel the first time it runs and keeps the machine code
in a cache on disk (see kernels/_jit.py).  With an empty cache, the first
fill and the first stroke of a process wait for that compile (tens of
seconds).  This module does it when the user chooses to wait: it draws a
few tiny shapes through the public API, one feature at a time, so that the
kernels are compiled for exactly the argument types real calls use.

Entry point: ``warm_up(out=sys.stderr) -> list[Step]``.
"""

from __future__ import annotations

import sys
import time
from typing import Callable, NamedTuple


class Step(NamedTuple):
    name: str
    seconds: float
    compiled: int  # kernel compiles it took (0: everything came from the cache)


def _fills() -> None:
    from .canvas import Canvas
    from .path import Path
    canvas = Canvas(16, 16)
    canvas.fill(Path.circle(8, 8, 5), "black")


def _strokes() -> None:
    from .canvas import Canvas
    from .path import Path
    canvas = Canvas(16, 16)
    wave = Path().move_to(2, 8).cubic_to(5, 0, 11, 16, 14, 8)
    canvas.stroke(wave, "black", width=2, join="round", cap="round")
    canvas.stroke(wave, "black", width=1, dash=[3, 2])
    canvas.stroke(wave, "black", width=0)


def _geometry() -> None:
    from .bezier import Bezier
    from .flatten import DEFAULT_TOLERANCE, flatten_path
    from .path import Path
    from .raster import coverage_mask
    circle = Path.circle(8, 8, 5)
    coverage_mask(circle, 16, 16)
    circle.stroked(2)
    flatten_path(circle.verbs, circle.points, DEFAULT_TOLERANCE)
    Bezier([(0, 0), (5, 9), (10, 0)]).flatten()


#: What is compiled, in the order users meet it.
STEPS: list[tuple[str, Callable[[], None]]] = [
    ("fills", _fills),
    ("strokes (joins, caps, dashes, hairlines)", _strokes),
    ("masks, outlines and curves", _geometry),
]


def warm_up(out=sys.stderr) -> list[Step]:
    """Compile (or load) every kernel; report each step on ``out`` (None: silent)."""
    from .kernels import _jit

    def say(text: str, end: str = "\n") -> None:
        if out is not None:
            print(text, end=end, file=out, flush=True)

    where = _jit.cache_dir() or "nowhere: no writable cache directory, so every process compiles"
    say(f"bezraster warm-up: kernels are cached in {where}")
    shown, _jit.notice.shown = _jit.notice.shown, True  # we say what happens ourselves
    steps = []
    start = time.perf_counter()
    try:
        for i, (name, run) in enumerate(STEPS, 1):
            say(f"  [{i}/{len(STEPS)}] {name} ... ", end="")
            before = _jit.notice.compiles
            t0 = time.perf_counter()
            run()
            step = Step(name, time.perf_counter() - t0, _jit.notice.compiles - before)
            steps.append(step)
            say(f"{step.seconds:.1f} s" + ("" if step.compiled else " (cached already)"))
    finally:
        _jit.notice.shown = shown
    say(f"bezraster warm-up: done in {time.perf_counter() - start:.1f} s")
    return steps
