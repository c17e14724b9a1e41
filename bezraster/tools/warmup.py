"""``bezraster warm-up``: compile every kernel ahead, with visible progress.

numba compiles a kernel the first time it runs and keeps the machine code
in a cache on disk (see kernels/_jit.py).  With an empty cache, the first
fill and the first stroke of a process wait for that compile (tens of
seconds).  This module does it when the user chooses to wait: it draws a
few tiny shapes through the public API, one feature at a time, so that the
kernels are compiled for exactly the argument types real calls use.

Entry point: ``warm_up(out=sys.stderr, profile=0) -> list[Step]``;
``profile=N`` also prints the N kernels that took longest to compile (CPU
seconds of this thread, so that other load on the machine does not count;
run it with an empty cache, e.g. ``NUMBA_CACHE_DIR=$(mktemp -d)``).
"""

from __future__ import annotations

import sys
import time
from collections import Counter
from typing import Callable, NamedTuple

import numba.core.event as events


class Step(NamedTuple):
    name: str
    seconds: float
    compiled: int  # kernel compiles it took (0: everything came from the cache)


def _fills() -> None:
    from ..canvas import Canvas
    from ..path import Path
    canvas = Canvas(16, 16)
    canvas.fill(Path.circle(8, 8, 5), "black")
    canvas.fill_many([Path.circle(8, 8, 5), Path.rect(2, 2, 4, 4)], "black")  # scenes, SVG


def _strokes() -> None:
    from ..canvas import Canvas
    from ..path import Path
    canvas = Canvas(16, 16)
    wave = Path().move_to(2, 8).cubic_to(5, 0, 11, 16, 14, 8)
    canvas.stroke(wave, "black", width=2, join="round", cap="round")
    canvas.stroke(wave, "black", width=1, dash=[3, 2])
    canvas.stroke(wave, "black", width=0)


def _geometry() -> None:
    from ..bezier import Bezier
    from ..flatten import DEFAULT_TOLERANCE, flatten_path
    from ..path import Path
    from ..raster import coverage_mask
    circle = Path.circle(8, 8, 5)
    coverage_mask(circle, 16, 16)
    circle.stroked(2)
    flatten_path(circle.verbs, circle.points, DEFAULT_TOLERANCE)
    Bezier([(0, 0), (5, 9), (10, 0)]).flatten()


def _paint() -> None:
    from ..canvas import Canvas
    from ..paint import LinearGradient, RadialGradient
    from ..path import Path
    canvas = Canvas(16, 16, "white")
    circle, square = Path.circle(8, 8, 5), Path.rect(2, 2, 8, 8)
    canvas.fill(circle, LinearGradient((0, 0), (16, 16), [(0, "red"), (1, "blue")]))
    canvas.fill(square, RadialGradient((8, 8), 6, [(0, "white"), (1, "black")]))
    canvas.fill(square, "red", blend="multiply")
    canvas.stroke(circle, "black", width=2, blend="screen")
    with canvas.saved():
        canvas.clip(circle)
        canvas.fill(square, "green")
    with canvas.layer(opacity=0.5, mask=square):
        canvas.fill(circle, "navy")


#: What is compiled, in the order users meet it.
STEPS: list[tuple[str, Callable[[], None]]] = [
    ("fills", _fills),
    ("strokes (joins, caps, dashes, hairlines)", _strokes),
    ("masks, outlines and curves", _geometry),
    ("paint: gradients, blend modes, clips, layers", _paint),
]


class CompileProfile(events.Listener):
    """Compile CPU time per kernel, own time only (what it took beyond the
    kernels it calls), split into numba's front end and LLVM; from numba's
    compile events."""

    def __init__(self):
        super().__init__()
        self.front: Counter[str] = Counter()
        self.llvm: Counter[str] = Counter()
        self._stack: list[list] = []  # [kind, kernel name, start, time in children]

    def on_start(self, event) -> None:
        if event.kind == "numba:compile":
            fn = event.data["dispatcher"].py_func
            name = f"{fn.__module__.removeprefix('bezraster.')}.{fn.__qualname__}"
        else:  # LLVM work, charged to the kernel being compiled (None: a cache load)
            name = next((s[1] for s in reversed(self._stack) if s[0] == "numba:compile"), None)
        self._stack.append([event.kind, name, time.thread_time(), 0.0])

    def on_end(self, event) -> None:
        kind, name, start, children = self._stack.pop()
        spent = time.thread_time() - start
        if self._stack:
            self._stack[-1][3] += spent
        if name is not None:
            (self.front if kind == "numba:compile" else self.llvm)[name] += spent - children

    def report(self, top: int, out) -> None:
        total = self.front + self.llvm
        if not total:
            print("compile CPU: nothing compiled (every kernel came from the cache)", file=out)
            return
        print(f"compile CPU: {sum(total.values()):.1f} s (numba front end "
              f"{sum(self.front.values()):.1f} s, LLVM {sum(self.llvm.values()):.1f} s); "
              f"the {top} longest, own time:", file=out)
        for name, seconds in total.most_common(top):
            print(f"  {name:42} {seconds:6.2f} s  (front end {self.front[name]:5.2f}, "
                  f"LLVM {self.llvm[name]:5.2f})", file=out)


def warm_up(out=sys.stderr, profile: int = 0) -> list[Step]:
    """Compile (or load) every kernel; report each step on ``out`` (None:
    silent), and with ``profile`` the kernels that took longest."""
    from ..kernels import _jit

    def say(text: str, end: str = "\n") -> None:
        if out is not None:
            print(text, end=end, file=out, flush=True)

    where = _jit.cache_dir() or "nowhere: no writable cache directory, so every process compiles"
    if _jit._COMPILED is not None and not _jit._MATERIALIZED:  # kernels/_aot.py
        say("bezraster warm-up: the kernel module compiled at install serves the common "
            f"calls; numba's cache for the others is {where}")
    else:
        say(f"bezraster warm-up: kernels are cached in {where}")
    shown, _jit.notice.shown = _jit.notice.shown, True  # we say what happens ourselves
    recorder = CompileProfile()
    if profile:
        for kind in ("numba:compile", "numba:llvm_lock"):
            events.register(kind, recorder)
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
        if profile:
            for kind in ("numba:compile", "numba:llvm_lock"):
                events.unregister(kind, recorder)
    say(f"bezraster warm-up: done in {time.perf_counter() - start:.1f} s")
    if profile and out is not None:
        recorder.report(profile, out)
    return steps


def build_compiled_module(out_dir=None):
    """setup.py's second step: the warm-up's kernel calls compiled into an
    extension module (kernels/_aot.py) in ``out_dir`` (default: the kernels
    package).  Run it in a process started with BEZRASTER_AOT=record."""
    from ..kernels import _aot, _jit
    return _aot.build(out_dir or _aot.FOLDER, lambda: warm_up(out=None), _jit._COMPILED,
                      _aot.source_digest())
