"""Speed benchmark: bezraster against skia-python on standard scenes.

Both renderers draw the same geometry in the same process, warm: every
scene's ``bezraster.Path`` and ``skia.Path`` objects (and Skia's paints) are
built beforehand, each renderer draws the scene once untimed (numba compiles
or loads its kernels, caches fill), then ``repeats`` timed runs give the
median.  A timed run is the same work on both sides: create the canvas,
clear it to the background, fill every path.  Nothing is encoded or copied
out afterwards.  The garbage collector is paused during a timed run.

The cold start is measured apart, in fresh ``python -c`` processes: the
user's first command (``bezraster render --example``, fills only) and a
small drawing that also strokes, dashes, draws a hairline and saves, each
with numba's kernel cache empty (every kernel it uses compiles) and warm
(the cache the empty run filled): wall time, CPU time and peak memory; and
skia-python importing and drawing three fills, for reference.

Scenes are registered by name in ``SCENES`` (name -> builder).  A builder
returns a ``BenchScene``: size, background and a list of ``DrawOp``s, each
holding one draw function per renderer.  To add a scene, write a builder
that makes its paths with ``fill_op`` (or a new ``*_op`` helper that builds
both renderers' objects up front and returns a ``DrawOp``) and decorate it
with ``@scene("e")``.

Entry points: ``run_bench(scenes=None, repeats=7, out=sys.stdout)``,
``run_cold(repeats=3, out=sys.stdout, compile_repeats=1)``, ``main(argv)``
for ``python -m bezraster.bench [--repeats N] [--scenes a,b] [--no-cold | --cold]
[--cold-repeats N] [--compile-repeats N] [--json]``.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .interop.skia import skia_path
from .path import CLOSE, CUBIC, MOVE, Path


WHITE = (1.0, 1.0, 1.0, 1.0)


# ------------------------------------------------------------------ scenes

@dataclass
class DrawOp:
    """One drawing call, ready for both renderers (objects built beforehand)."""
    draw_bezraster: Callable  # (bezraster.Canvas) -> None
    draw_skia: Callable | None  # (skia.Canvas) -> None; None without skia-python
    segments: int = 0  # curve and line segments drawn (for the table)
    draw_blend2d: Callable | None = None  # (blend2d.Context) -> None; see blend2d_path


@dataclass
class BenchScene:
    name: str
    description: str
    width: int
    height: int
    background: tuple[float, float, float, float]
    ops: list[DrawOp]
    notes: str = ""
    segments: int = field(init=False)

    def __post_init__(self):
        self.segments = sum(op.segments for op in self.ops)


#: name -> builder; builders take no argument and are deterministic.
SCENES: dict[str, Callable[[], BenchScene]] = {}


def scene(name: str):
    """Register a scene builder under ``name``."""
    def register(builder):
        SCENES[name] = builder
        return builder
    return register


def _skia():
    try:
        import skia
    except ImportError:
        return None
    return skia


def _blend2d():
    try:
        import blend2d
    except ImportError:
        return None
    return blend2d


#: Blend2D's own default flattening tolerance (BLContext's approximation
#: options), used to hand it curves as polylines.
BLEND2D_TOLERANCE = 0.2


def blend2d_path(verbs: np.ndarray, points: np.ndarray):
    """A blend2d.Path of a bezraster path's contours, closed.  The blend2d-py
    binding (2025.2) has lines only (no curves, strokes or fill rules: it fills
    nonzero), so curves are flattened here, beforehand, to BLEND2D_TOLERANCE."""
    from .flatten import flatten_path
    verts, starts = flatten_path(verbs, np.asarray(points, dtype=np.float64), BLEND2D_TOLERANCE)
    path = _blend2d().Path()
    for a, b in zip(starts[:-1].tolist(), starts[1:].tolist()):
        if b - a < 2:
            continue
        path.move_to(*verts[a])
        for v in verts[a + 1:b]:
            path.line_to(*v)
        path.close()
    return path


def fill_op(verbs: np.ndarray, points: np.ndarray, color, fill_rule: str = "nonzero") -> DrawOp:
    """A fill of one path in ``color`` (r, g, b, a floats), anti-aliased."""
    path = Path.from_arrays(verbs, points)

    def draw_bezraster(canvas):
        canvas.fill(path, color, fill_rule=fill_rule)

    draw_skia = None
    skia = _skia()
    if skia is not None:
        sk_path = skia_path(verbs, points, fill_rule)
        paint = skia.Paint(Color4f=skia.Color4f(*color), AntiAlias=True)

        def draw_skia(canvas):
            canvas.drawPath(sk_path, paint)

    draw_blend2d = None
    if _blend2d() is not None and fill_rule == "nonzero":
        bl_path = blend2d_path(verbs, points)
        rgba = tuple(int(round(255 * c)) for c in color)

        def draw_blend2d(context):
            context.set_fill_style_rgba(*rgba)
            context.fill_path(bl_path)

    segments = int(np.count_nonzero((np.asarray(verbs) != MOVE) & (np.asarray(verbs) != CLOSE)))
    return DrawOp(draw_bezraster, draw_skia, segments, draw_blend2d)


_SKIA_JOINS = {"miter": "kMiter_Join", "round": "kRound_Join", "bevel": "kBevel_Join"}
_SKIA_CAPS = {"butt": "kButt_Cap", "round": "kRound_Cap", "square": "kSquare_Cap"}


def stroke_op(verbs: np.ndarray, points: np.ndarray, color, width: float,
              join: str = "miter", cap: str = "butt", dash=None) -> DrawOp:
    """A stroke of one path in ``color``, anti-aliased, Skia's defaults
    otherwise (miter limit 4)."""
    path = Path.from_arrays(verbs, points)

    def draw_bezraster(canvas):
        canvas.stroke(path, color, width=width, join=join, cap=cap, dash=dash)

    draw_skia = None
    skia = _skia()
    if skia is not None:
        sk_path = skia_path(verbs, points)
        paint = skia.Paint(Color4f=skia.Color4f(*color), AntiAlias=True,
                           Style=skia.Paint.kStroke_Style, StrokeWidth=width,
                           StrokeJoin=getattr(skia.Paint, _SKIA_JOINS[join]),
                           StrokeCap=getattr(skia.Paint, _SKIA_CAPS[cap]))
        if dash:
            paint.setPathEffect(skia.DashPathEffect.Make(list(dash), 0.0))

        def draw_skia(canvas):
            canvas.drawPath(sk_path, paint)

    segments = int(np.count_nonzero((np.asarray(verbs) != MOVE) & (np.asarray(verbs) != CLOSE)))
    return DrawOp(draw_bezraster, draw_skia, segments)


def closed_spline(knots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Closed Catmull-Rom spline through ``knots`` (k, 2) as cubic path arrays.

    Segment i runs from knot i to knot i+1 with inner control points
    k_i + (k_{i+1} - k_{i-1}) / 6 and k_{i+1} - (k_{i+2} - k_i) / 6
    (the Catmull-Rom tangents, (k_{i+1} - k_{i-1}) / 2, over 3).
    """
    prev, nxt, nxt2 = (np.roll(knots, s, axis=0) for s in (1, -1, -2))
    c1 = knots + (nxt - prev) / 6.0
    c2 = nxt - (nxt2 - knots) / 6.0
    segs = np.stack([c1, c2, nxt], axis=1).reshape(-1, 2)
    verbs = np.array([MOVE] + [CUBIC] * len(knots) + [CLOSE], dtype=np.uint8)
    return verbs, np.vstack([knots[:1], segs])


def _random_blobs(fill_rule: str | None, count: int = 200, seed: int = 1,
                  **stroke) -> list[DrawOp]:
    """``count`` closed 8-segment splines, radius 20-200 px, random colors at
    alpha 0.6, filled with ``fill_rule`` or, when it is None, stroked with
    the ``stroke`` keywords of stroke_op."""
    rng = np.random.default_rng(seed)
    ops = []
    for _ in range(count):
        center = rng.uniform(0, 1024, 2)
        radius = rng.uniform(20, 200)
        angles = np.sort(rng.uniform(0, 2 * np.pi, 8))
        radii = radius * rng.uniform(0.3, 1.0, 8)
        knots = center + np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])
        color = (*rng.uniform(0, 1, 3).tolist(), 0.6)
        if fill_rule is None:
            ops.append(stroke_op(*closed_spline(knots), color, **stroke))
        else:
            ops.append(fill_op(*closed_spline(knots), color, fill_rule))
    return ops


@scene("a")
def scene_blobs_nonzero() -> BenchScene:
    return BenchScene("a", "200 closed cubic splines (8 segments), alpha 0.6, nonzero",
                      1024, 1024, WHITE, _random_blobs("nonzero"))


@scene("d")
def scene_blobs_evenodd() -> BenchScene:
    return BenchScene("d", "the splines of (a), evenodd", 1024, 1024, WHITE,
                      _random_blobs("evenodd"))


LOREM = ("Lorem ipsum dolor sit amet, consectetur adipiscing elit, sed do eiusmod tempor "
         "incididunt ut labore et dolore magna aliqua. Ut enim ad minim veniam, quis nostrud "
         "exercitation ullamco laboris nisi ut aliquip ex ea commodo consequat. Duis aute irure "
         "dolor in reprehenderit in voluptate velit esse cillum dolore eu fugiat nulla pariatur. "
         "Excepteur sint occaecat cupidatat non proident, sunt in culpa qui officia deserunt "
         "mollit anim id est laborum. 0123456789 @&%$?")


def text_page_text(glyphs: int = 2000, size: float = 14.0, width: int = 1024,
                   margin: float = 32.0) -> str:
    """Lines of lorem ipsum holding exactly ``glyphs`` non-space characters,
    wrapped at words to fit ``width - 2 margin`` px at ``size`` px."""
    from .text import text_width

    words, lines, line, left, i = LOREM.split(), [], "", glyphs, 0
    while left > 0:
        word = words[i % len(words)][:left]
        i += 1
        left -= len(word)
        candidate = f"{line} {word}" if line else word
        if line and text_width(candidate, size) > width - 2 * margin:
            lines.append(line)
            candidate = word
        line = candidate
    lines.append(line)
    return "\n".join(lines)


def text_page_arrays(glyphs: int = 2000, size: float = 14.0, width: int = 1024,
                     margin: float = 32.0) -> tuple[np.ndarray, np.ndarray]:
    """A page of text as one path's (verbs, points), laid out by bezraster.text
    (bundled DejaVu Sans subset, kerning, unhinted fractional positions)."""
    from .text import text_path

    text = text_page_text(glyphs, size, width, margin)
    path = text_path(text, size, margin, margin + size, line_height=1.25)
    return np.array(path.verbs), np.array(path.points)


@scene("b")
def scene_text_page() -> BenchScene:
    verbs, points = text_page_arrays()
    return BenchScene("b", "a page of text: 2000 glyphs at 14 px (bezraster.text_path), black",
                      1024, 1024, WHITE, [fill_op(verbs, points, (0.0, 0.0, 0.0, 1.0))],
                      notes="one path holding all 2000 glyphs, filled once, on both sides")


@scene("c")
def scene_long_spline() -> BenchScene:
    """A closed spline of 10000 cubics whose knots random-walk over the canvas."""
    rng = np.random.default_rng(3)
    steps = rng.normal(0.0, 14.0, (10000, 2))
    walk = np.cumsum(steps, axis=0) + 512.0
    # Fold the walk back into [8, 1016] (reflection keeps it continuous).
    lo, span = 8.0, 1008.0
    folded = np.abs((walk - lo) % (2 * span) - span)
    knots = lo + span - folded
    return BenchScene("c", "one closed spline of 10000 cubics wandering over the canvas, "
                      "alpha 0.6, nonzero", 1024, 1024, WHITE,
                      [fill_op(*closed_spline(knots), (0.12, 0.47, 0.71, 0.6))])


@scene("e")
def scene_blobs_stroked() -> BenchScene:
    return BenchScene("e", "the splines of (a) stroked at width 6, round joins", 1024, 1024,
                      WHITE, _random_blobs(None, width=6.0, join="round"))


@scene("f")
def scene_short_strokes() -> BenchScene:
    """5000 short open cubics (10-40 px across), width 1.5, butt caps."""
    rng = np.random.default_rng(5)
    ops = []
    verbs = np.array([MOVE, CUBIC], dtype=np.uint8)
    for _ in range(5000):
        start = rng.uniform(16, 1008, 2)
        size = rng.uniform(10, 40)
        points = start + np.cumsum(rng.normal(0.0, size / 3, (4, 2)), axis=0)
        color = (*rng.uniform(0, 0.8, 3).tolist(), 1.0)
        ops.append(stroke_op(verbs, points, color, 1.5, cap="butt"))
    return BenchScene("f", "5000 short open cubics, width 1.5, butt caps, one path each",
                      1024, 1024, WHITE, ops)


@scene("g")
def scene_blobs_dashed() -> BenchScene:
    return BenchScene("g", "the strokes of (e) dashed [12, 6]", 1024, 1024, WHITE,
                      _random_blobs(None, width=6.0, join="round", dash=(12.0, 6.0)))


@scene("h")
def scene_tangled_splines() -> BenchScene:
    """300 closed splines whose 8 knots scatter normally around their centre,
    so that each crosses itself many times (+1, -1 and 2 regions)."""
    rng = np.random.default_rng(8)
    ops = []
    for _ in range(300):
        center = rng.uniform((0, 0), (1280, 960))
        knots = center + rng.normal(0.0, rng.uniform(20, 120), (8, 2))
        color = (*rng.uniform(0, 1, 3).tolist(), 0.6)
        ops.append(fill_op(*closed_spline(knots), color, "nonzero"))
    return BenchScene("h", "300 self-overlapping closed splines (8 knots scattered normally "
                      "around a centre), alpha 0.6, nonzero", 1280, 960, WHITE, ops)


# ----------------------------------- per-call scenes (issue 13): i, j, k
def page_glyphs(glyphs: int = 2000, size: float = 13.0, width: int = 1024,
                margin: float = 32.0) -> list[tuple[np.ndarray, np.ndarray]]:
    """The glyphs of text_page_text as one (verbs, points) each, placed as
    text_path places them (blank glyphs left out)."""
    from .text import _layout, load_font

    font = load_font()
    lay = _layout(text_page_text(glyphs, size, width, margin), size, margin, margin + size,
                  None, "start", "alphabetic", 1.25, True)
    out = []
    for name, px, py in lay.glyphs:
        verbs, points = font.outline(name)
        if len(verbs):
            out.append((np.array(verbs), points * lay.scale + (px, py)))
    return out


@scene("i")
def scene_glyphs_one_by_one() -> BenchScene:
    ops = [fill_op(v, p, (0.0, 0.0, 0.0, 1.0)) for v, p in page_glyphs()]
    return BenchScene("i", "2000 glyphs at 13 px, one fill each, black", 1024, 1024, WHITE, ops,
                      notes="the per-call cost: one Canvas.fill / drawPath per glyph")


@scene("j")
def scene_glyphs_fill_many() -> BenchScene:
    ops = [fill_op(v, p, (0.0, 0.0, 0.0, 1.0)) for v, p in page_glyphs()]
    paths = [Path.from_arrays(v, p) for v, p in page_glyphs()]

    def draw_bezraster(canvas):
        canvas.fill_many(paths, (0.0, 0.0, 0.0, 1.0))

    def each(renderer):
        return lambda target: [getattr(op, renderer)(target) for op in ops]
    draw_skia = each("draw_skia") if _skia() is not None else None
    draw_blend2d = each("draw_blend2d") if _blend2d() is not None else None
    return BenchScene("j", "the glyphs of (i) in one Canvas.fill_many", 1024, 1024, WHITE,
                      [DrawOp(draw_bezraster, draw_skia, sum(op.segments for op in ops),
                              draw_blend2d)],
                      notes="Skia and Blend2D draw them one by one, as in (i)")


def star_subpaths(count: int = 800, arms: int = 5, seed: int = 11):
    """One path of ``count`` curved stars (2 * arms cubics each) on a grid,
    apart from each other: (verbs, points)."""
    rng = np.random.default_rng(seed)
    cols = 32
    verbs, points = [], []
    for k in range(count):
        cx, cy = 16.0 + 32.0 * (k % cols), 16.0 + 40.0 * (k // cols)
        r_out, turn = rng.uniform(9.0, 15.0), rng.uniform(0.0, 2 * np.pi)
        angles = turn + np.pi * np.arange(2 * arms) / arms
        radii = np.where(np.arange(2 * arms) % 2 == 0, r_out, 0.45 * r_out)
        knots = np.column_stack([cx + radii * np.cos(angles), cy + radii * np.sin(angles)])
        v, p = closed_spline(knots)
        verbs.append(v)
        points.append(p)
    return np.concatenate(verbs), np.concatenate(points)


@scene("k")
def scene_star_subpaths() -> BenchScene:
    return BenchScene("k", "one path of 800 curved stars (10 cubics each), alpha 0.6, nonzero",
                      1024, 1024, WHITE,
                      [fill_op(*star_subpaths(), (0.8, 0.2, 0.1, 0.6))])


# ----------------------------------------------------------------- timing

def _timed(fn, repeats: int) -> list[float]:
    """``fn`` once untimed, then ``repeats`` timed runs (seconds), gc paused."""
    fn()
    times = []
    for _ in range(repeats):
        was_enabled = gc.isenabled()
        gc.disable()
        try:
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
        finally:
            if was_enabled:
                gc.enable()
    return times


def _bezraster_runner(sc: BenchScene):
    from .canvas import Canvas

    def run():
        canvas = Canvas(sc.width, sc.height, sc.background)
        for op in sc.ops:
            op.draw_bezraster(canvas)
        return canvas
    return run


def _skia_runner(sc: BenchScene):
    skia = _skia()
    background = skia.Color4f(*sc.background)

    def run():
        surface = skia.Surface(sc.width, sc.height)  # N32 premultiplied, as bezraster's
        canvas = surface.getCanvas()
        canvas.clear(background)
        for op in sc.ops:
            op.draw_skia(canvas)
        return surface
    return run


def _blend2d_runner(sc: BenchScene):
    """Blend2D drawing the scene, or None when it cannot draw every op."""
    blend2d = _blend2d()
    if blend2d is None or any(op.draw_blend2d is None for op in sc.ops):
        return None
    rgba = tuple(int(round(255 * c)) for c in sc.background)

    def run():
        image = blend2d.Image(sc.width, sc.height)
        context = blend2d.Context(image)
        context.set_fill_style_rgba(*rgba)
        context.fill_all()
        for op in sc.ops:
            op.draw_blend2d(context)
        context.end()
        return image
    return run


def machine_info() -> dict:
    """Where the figures come from: load, cores, versions."""
    import numba
    info = {"python": platform.python_version(), "numba": numba.__version__,
            "numpy": np.__version__, "cpus": os.cpu_count(), "platform": platform.platform()}
    skia = _skia()
    info["skia"] = getattr(skia, "__version__", None) if skia else None
    blend2d = _blend2d()
    info["blend2d"] = blend2d.version() if blend2d else None
    try:
        info["load_average"] = [round(v, 2) for v in os.getloadavg()]
    except OSError:
        info["load_average"] = None
    return info


def run_bench(scenes=None, repeats: int = 7, out=sys.stdout) -> list[dict]:
    """Time the named scenes (default: all, in name order); print a table to ``out``.

    ``scenes``: iterable of names from SCENES, or a comma-separated string.
    ``out=None`` prints nothing.  Returns one dict per scene: name,
    description, notes, width, height, paths, segments, bezraster_ms and
    skia_ms (medians; skia_ms None without skia-python), ratio
    (bezraster / skia), and the individual runs (bezraster_runs_ms,
    skia_runs_ms); blend2d_ms and blend2d_ratio (Blend2D / skia) where
    blend2d-py is importable and can draw the scene (see blend2d_path), else
    None.
    """
    names = select_scenes(scenes)
    if repeats < 1:
        raise ValueError(f"run_bench: repeats must be >= 1, got {repeats}")
    have_skia = _skia() is not None
    if out is not None:
        info = machine_info()
        print(f"bezraster bench: median of {repeats} warm runs after one untimed run; load "
              f"average {info['load_average']} on {info['cpus']} CPUs; skia-python "
              f"{info['skia']}, numba {info['numba']}; ratio = bezraster ms / skia ms", file=out)
        if info["blend2d"]:
            print(f"Blend2D {info['blend2d']} (blend2d-py: lines and nonzero fills only, curves "
                  f"flattened to {BLEND2D_TOLERANCE} px beforehand; '-' where it cannot draw "
                  f"the scene); b2d ratio = Blend2D ms / skia ms", file=out)
        print(f"{'scene':6}{'bezraster ms':>13}{'skia ms':>10}{'ratio':>8}"
              f"{'blend2d ms':>12}{'b2d ratio':>10}  description", file=out)
    results = []
    for name in names:
        sc = SCENES[name]()
        br_runs = _timed(_bezraster_runner(sc), repeats)
        sk_runs = _timed(_skia_runner(sc), repeats) if have_skia else None
        br_ms = statistics.median(br_runs) * 1e3
        sk_ms = statistics.median(sk_runs) * 1e3 if sk_runs else None
        bl_run = _blend2d_runner(sc)
        bl_ms = statistics.median(_timed(bl_run, repeats)) * 1e3 if bl_run else None
        row = {"scene": name, "description": sc.description, "notes": sc.notes,
               "width": sc.width, "height": sc.height, "paths": len(sc.ops),
               "segments": sc.segments, "bezraster_ms": br_ms, "skia_ms": sk_ms,
               "ratio": br_ms / sk_ms if sk_ms else None,
               "bezraster_runs_ms": [t * 1e3 for t in br_runs],
               "skia_runs_ms": [t * 1e3 for t in sk_runs] if sk_runs else None,
               "blend2d_ms": bl_ms,
               "blend2d_ratio": bl_ms / sk_ms if bl_ms and sk_ms else None}
        results.append(row)
        if out is not None:
            sk = f"{sk_ms:10.2f}{row['ratio']:8.2f}" if sk_ms else f"{'-':>10}{'-':>8}"
            bl = (f"{bl_ms:12.2f}{row['blend2d_ratio']:10.2f}" if row["blend2d_ratio"]
                  else f"{'-':>12}{'-':>10}")
            print(f"{name:6}{br_ms:13.2f}{sk}{bl}  {sc.description}", file=out)
            if sc.notes:
                print(f"{'':37}  note: {sc.notes}", file=out)
            out.flush()
    return results


def select_scenes(scenes=None) -> list[str]:
    """Scene names to run, checked against SCENES (ValueError names the unknown one)."""
    if scenes is None:
        return sorted(SCENES)
    if isinstance(scenes, str):
        scenes = [s.strip() for s in scenes.split(",") if s.strip()]
    names = list(scenes)
    for name in names:
        if name not in SCENES:
            raise ValueError(f"unknown bench scene {name!r}; known: {', '.join(sorted(SCENES))}")
    if not names:
        raise ValueError("no bench scene selected")
    return names


# ------------------------------------------------------------- cold start

#: Appended to every cold-start child: its own figures, as one JSON line.
_REPORT = """
import resource as _r
_u = _r.getrusage(_r.RUSAGE_SELF)
_peak = _u.ru_maxrss / (2 ** 20 if sys.platform == "darwin" else 2 ** 10)  # bytes on macOS
print(json.dumps({"import_s": t1 - t0, "render_s": t2 - t1,
                  "cpu_s": _u.ru_utime + _u.ru_stime, "peak_mb": _peak}))
"""

#: What a user's first command does: ``bezraster render --example`` (fills
#: only: blobs, a star, lettering), run in the child as the CLI runs it.
COLD_EXAMPLE = """
import json, runpy, sys, time
t0 = time.perf_counter()
import bezraster.cli
t1 = time.perf_counter()
sys.argv = ["bezraster", "render", "--example", "-o", OUTPUT]
try:
    runpy.run_module("bezraster", run_name="__main__")
except SystemExit as exc:
    if exc.code:
        raise
t2 = time.perf_counter()
""" + _REPORT

#: A small drawing that also strokes: fills (both rules), a round-joined
#: stroke, a dashed one and a hairline, then a PNG.
COLD_BEZRASTER = """
import json, sys, time
t0 = time.perf_counter()
import bezraster as br
br.Canvas  # the drawing pipeline, numba with it, loads on first use
t1 = time.perf_counter()
c = br.Canvas(256, 256, (1.0, 1.0, 1.0, 1.0))
c.fill(br.Path.circle(128, 128, 90), (0.2, 0.4, 0.8, 0.7))
c.fill(br.Path().move_to(20, 200).cubic_to(80, 10, 180, 10, 236, 200).close(),
       (0.8, 0.2, 0.2, 0.6), fill_rule="evenodd")
wave = br.Path().move_to(30, 30).quad_to(128, 250, 226, 30).line_to(128, 90)
c.stroke(wave, "black", width=4, join="round", cap="round")
c.stroke(wave, "navy", width=2, dash=[8, 4])
c.stroke(wave, "red", width=0)
c.save(OUTPUT)
t2 = time.perf_counter()
""" + _REPORT

#: name -> (what it does, child code)
COLD_JOBS = {
    "example": ("render --example (fills)", COLD_EXAMPLE),
    "strokes": ("fill, stroke, dash, hairline, save", COLD_BEZRASTER),
}

COLD_SKIA = """
import json, sys, time
t0 = time.perf_counter()
import skia
t1 = time.perf_counter()
s = skia.Surface(256, 256)
c = s.getCanvas()
c.clear(skia.Color4f(1, 1, 1, 1))
def paint(r, g, b, a):
    return skia.Paint(Color4f=skia.Color4f(r, g, b, a), AntiAlias=True)
p = skia.Path(); p.addCircle(128, 128, 90)
c.drawPath(p, paint(0.2, 0.4, 0.8, 0.7))
p = skia.Path(); p.moveTo(20, 200); p.cubicTo(80, 10, 180, 10, 236, 200); p.close()
p.setFillType(skia.PathFillType.kEvenOdd)
c.drawPath(p, paint(0.8, 0.2, 0.2, 0.6))
p = skia.Path(); p.moveTo(30, 30); p.quadTo(128, 250, 226, 30); p.lineTo(128, 90); p.close()
c.drawPath(p, paint(0.1, 0.6, 0.3, 0.5))
t2 = time.perf_counter()
""" + _REPORT


def _child(code: str, cache_dir: str | None, output: str | None = None) -> dict:
    """Run ``code`` in a fresh interpreter (OUTPUT bound to ``output``, else
    to a file in a temporary folder): wall time of the whole process, and
    the child's own figures."""
    env = dict(os.environ)
    package_root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_root, env.get("PYTHONPATH")) if p)
    if cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = cache_dir
    # Never os.devnull: PNGs are written atomically, a temporary file renamed
    # over the target, and that would replace the device itself.
    with tempfile.TemporaryDirectory(prefix="bezraster-bench-") as tmp:
        target = output or os.path.join(tmp, "out.png")
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-c", f"OUTPUT = {target!r}\n{code}"], env=env,
                              capture_output=True, text=True)
        wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"cold-start child failed ({proc.returncode}): {proc.stderr[-2000:]}")
    inner = json.loads(proc.stdout.strip().splitlines()[-1])
    return {"wall_s": wall, **inner}


def _median_runs(runs: list[dict]) -> dict:
    return {k: statistics.median(r[k] for r in runs) for k in runs[0]}


def run_cold(repeats: int = 3, out=sys.stdout, compile_repeats: int = 1) -> list[dict]:
    """Start-up figures of fresh processes (medians), for each of COLD_JOBS.

    Rows per job: numba's kernel cache empty (a new directory per run, so
    every kernel the job needs compiles; ``compile_repeats`` runs), then
    warm (the directory the first empty run filled; ``repeats`` runs); and
    skia-python drawing three fills (``repeats`` runs) for reference.
    wall_s is the whole process, interpreter start included; import_s and
    render_s are timed inside it; cpu_s is its CPU time (steadier than
    wall time on a loaded machine); peak_mb its peak resident memory.
    """
    if repeats < 1 or compile_repeats < 1:
        raise ValueError(f"run_cold: repeats and compile_repeats must be >= 1, "
                         f"got {repeats} and {compile_repeats}")
    rows = []
    with tempfile.TemporaryDirectory(prefix="bezraster-bench-") as tmp:
        png = os.path.join(tmp, "out.png")
        for name, (what, code) in COLD_JOBS.items():
            dirs = [os.path.join(tmp, f"{name}-cache{i}") for i in range(compile_repeats)]
            runs = [_child(code, d, png) for d in dirs]
            rows.append({"job": name, "case": f"{what}, cache empty", "cache": "empty",
                         "runs": compile_repeats, **_median_runs(runs)})
            runs = [_child(code, dirs[0], png) for _ in range(repeats)]
            rows.append({"job": name, "case": f"{what}, cache warm", "cache": "warm",
                         "runs": repeats, **_median_runs(runs)})
    if _skia() is not None:
        runs = [_child(COLD_SKIA, None) for _ in range(repeats)]
        rows.append({"job": "skia", "case": "skia-python, 3 fills", "cache": "-",
                     "runs": repeats, **_median_runs(runs)})
    if out is not None:
        print("\ncold start: fresh processes (medians); process s includes the interpreter; "
              "empty = every kernel the job uses compiles", file=out)
        print(f"{'':46}{'runs':>5}{'process s':>10}{'cpu s':>8}{'import s':>9}{'render s':>9}"
              f"{'peak MB':>8}", file=out)
        for r in rows:
            print(f"{r['case']:46}{r['runs']:5d}{r['wall_s']:10.2f}{r['cpu_s']:8.2f}"
                  f"{r['import_s']:9.2f}{r['render_s']:9.2f}{r['peak_mb']:8.0f}", file=out)
    return rows


# -------------------------------------------------------------------- CLI

def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bezraster.bench",
                                     description="bezraster against skia-python, warm and cold")
    parser.add_argument("--repeats", type=int, default=7, help="timed runs per scene (median)")
    parser.add_argument("--scenes", default=None,
                        help=f"comma-separated scene names (default all: {','.join(sorted(SCENES))})")
    parser.add_argument("--no-cold", action="store_true", help="skip the cold-start processes")
    parser.add_argument("--cold", action="store_true",
                        help="only the cold-start processes (empty and warm kernel cache)")
    parser.add_argument("--cold-repeats", type=int, default=3,
                        help="runs of the warm-cache and skia cold-start cases")
    parser.add_argument("--compile-repeats", type=int, default=1,
                        help="runs of the empty-cache (compiling) cold-start case")
    parser.add_argument("--json", action="store_true", help="print JSON instead of tables")
    args = parser.parse_args(argv)
    try:
        names = select_scenes(args.scenes)
        if min(args.repeats, args.cold_repeats, args.compile_repeats) < 1:
            raise ValueError("--repeats, --cold-repeats and --compile-repeats must be >= 1")
    except ValueError as exc:
        parser.error(str(exc))  # exit status 2
    if args.cold and args.no_cold:
        parser.error("--cold and --no-cold exclude each other")
    out = None if args.json else sys.stdout
    scenes = None if args.cold else run_bench(names, args.repeats, out)
    cold = None if args.no_cold else run_cold(args.cold_repeats, out, args.compile_repeats)
    if args.json:
        json.dump({"machine": machine_info(), "repeats": args.repeats, "scenes": scenes,
                   "cold": cold}, sys.stdout, indent=2)
        print()
    return 0


# The paint scenes: p1, p2, p3 (a gradient, a clip, a layer).
from .bench_paint import register as _register_paint_scenes  # noqa: E402

_register_paint_scenes(SCENES)

if __name__ == "__main__":
    sys.exit(main())
