"""Benchmark scenes of paint beyond flat colour (bench.SCENES holds them).

(p1) a canvas-filling linear gradient, (p2) the 200 splines of (a) through an
anti-aliased clip, (p3) the same splines in a translucent group.  Built as
bench_scenes.py builds its scenes: every object made beforehand, the same work on
both sides (Skia: a gradient shader, ``clipPath`` with anti-aliasing,
``saveLayer`` with the group's alpha).

``SCENES`` names them; bench.py runs them beside bench_scenes.SCENES.
"""

from __future__ import annotations

import math

import numpy as np

from .bench_scenes import WHITE, BenchScene, DrawOp, _skia, random_blobs
from ..interop.skia import skia_path
from ..paint import LinearGradient
from ..path import Path

_STOPS = [(0.0, "#1f77b4"), (0.3, "#ff7f0ec0"), (0.7, "#2ca02c"), (1.0, "#d62728")]


def scene_gradient_fill():
    """One 1024 x 1024 rectangle painted with a 4-stop reflected linear gradient."""
    rect = Path.rect(0, 0, 1024, 1024)
    gradient = LinearGradient((100, 50), (700, 500), _STOPS, spread="reflect")

    def draw_bezraster(canvas):
        canvas.fill(rect, gradient)

    draw_skia = None
    skia = _skia()
    if skia is not None:
        sk_rect = skia_path(np.asarray(rect.verbs), np.asarray(rect.points))
        colors = [0xFF1F77B4, 0xC0FF7F0E, 0xFF2CA02C, 0xFFD62728]
        paint = skia.Paint(AntiAlias=True)
        paint.setShader(skia.GradientShader.MakeLinear(
            [skia.Point(100, 50), skia.Point(700, 500)], colors, [s for s, _ in _STOPS],
            skia.TileMode.kMirror))

        def draw_skia(canvas):
            canvas.drawPath(sk_rect, paint)

    return BenchScene("p1", "a canvas-filling 4-stop linear gradient (reflect), 1024²", 1024, 1024,
                      WHITE, [DrawOp(draw_bezraster, draw_skia, 4)])


def _star(cx: float, cy: float, r_out: float, r_in: float, n: int) -> Path:
    path = Path()
    for i in range(2 * n):
        r = r_out if i % 2 == 0 else r_in
        a = -math.pi / 2 + math.pi * i / n
        point = (cx + r * math.cos(a), cy + r * math.sin(a))
        path.move_to(*point) if i == 0 else path.line_to(*point)
    return path.close()


def _group_op(ops: list, draw_bezraster, draw_skia):
    return DrawOp(draw_bezraster, draw_skia, sum(op.segments for op in ops))


def scene_clipped_fill():
    """The splines of (a) drawn through an anti-aliased star-shaped clip."""
    ops = random_blobs("nonzero")
    clip = _star(512, 512, 500, 230, 7)

    def draw_bezraster(canvas):
        with canvas.saved():
            canvas.clip(clip)
            for op in ops:
                op.draw_bezraster(canvas)

    draw_skia = None
    skia = _skia()
    if skia is not None:
        sk_clip = skia_path(np.asarray(clip.verbs), np.asarray(clip.points))

        def draw_skia(canvas):
            canvas.save()
            canvas.clipPath(sk_clip, skia.ClipOp.kIntersect, True)
            for op in ops:
                op.draw_skia(canvas)
            canvas.restore()

    return BenchScene("p2", "the splines of (a) through an anti-aliased 7-point star clip",
                      1024, 1024, WHITE, [_group_op(ops, draw_bezraster, draw_skia)])


def scene_layered_group():
    """The splines of (a) in one group composited at opacity 0.5."""
    ops = random_blobs("nonzero")

    def draw_bezraster(canvas):
        with canvas.layer(opacity=0.5):
            for op in ops:
                op.draw_bezraster(canvas)

    draw_skia = None
    skia = _skia()
    if skia is not None:
        paint = skia.Paint()
        paint.setAlphaf(0.5)

        def draw_skia(canvas):
            canvas.saveLayer(None, paint)
            for op in ops:
                op.draw_skia(canvas)
            canvas.restore()

    return BenchScene("p3", "the splines of (a) as one group at opacity 0.5 (an isolated layer)",
                      1024, 1024, WHITE, [_group_op(ops, draw_bezraster, draw_skia)])


#: name -> builder (bench.SCENES holds these beside bench_scenes.SCENES).
SCENES = {"p1": scene_gradient_fill, "p2": scene_clipped_fill, "p3": scene_layered_group}
