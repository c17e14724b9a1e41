"""The benchmark's scenes: the same geometry for bezraster, skia-python and Blend2D.

Every scene's ``bezraster.Path`` and ``skia.Path`` objects (and Skia's
paints) are built when the scene is, before anything is timed.  Scenes are
registered by name in ``SCENES`` (name -> builder).  A builder returns a
``BenchScene``: size, background and a list of ``DrawOp``s, each holding one
draw function per renderer.  To add a scene, write a builder that makes its
paths with ``fill_op`` (or a new ``*_op`` helper that builds both renderers'
objects up front and returns a ``DrawOp``) and decorate it with
``@scene("e")``.  The paint scenes (p1-p3) are in bench_paint.py; bench.py
runs both sets.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..interop.skia import skia_path
from ..path import Path
from ..verbs import CLOSE, CUBIC, MOVE


WHITE = (1.0, 1.0, 1.0, 1.0)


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
    from ..flatten import flatten_path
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


def random_blobs(fill_rule: str | None, count: int = 200, seed: int = 1,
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
                      1024, 1024, WHITE, random_blobs("nonzero"))


@scene("d")
def scene_blobs_evenodd() -> BenchScene:
    return BenchScene("d", "the splines of (a), evenodd", 1024, 1024, WHITE,
                      random_blobs("evenodd"))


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
    from ..text import text_width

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
    from ..text import text_path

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
                      WHITE, random_blobs(None, width=6.0, join="round"))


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
                      random_blobs(None, width=6.0, join="round", dash=(12.0, 6.0)))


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
    from ..text import _layout, load_font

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
