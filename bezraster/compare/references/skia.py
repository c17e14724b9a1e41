"""Skia as a reference: the display list through skia-python, SVG through skia.SVGDOM."""

from __future__ import annotations

import warnings

import numpy as np

from ...display import Fill, Layer
from ...interop.skia import skia_matrix, skia_path, straight_pixels, stroke_paint
from ..core import Drawing


def skia_svg(data: bytes, width: int | None = None, height: int | None = None,
             scale: float | None = None) -> np.ndarray:
    """An SVG document drawn by skia.SVGDOM, framed as ``render_svg(data,
    width, height, scale=scale)`` frames it: the canvas size and viewport
    come from bezraster.svg's reading of the document's width, height and
    viewBox; Skia gets the document's own size as its container and a scale
    to the viewport, and does everything else itself."""
    import skia
    from ...svg import parse_svg
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        doc = parse_svg(data, width, height, scale=scale, warn=False)
    dom = skia.SVGDOM.MakeFromStream(skia.MemoryStream(data))
    if dom is None:
        raise ValueError("skia.SVGDOM could not read the document")
    (iw, ih), (vw, vh) = doc.intrinsic_size, doc.viewport_size
    surface = skia.Surface(doc.width, doc.height)
    canvas = surface.getCanvas()
    canvas.clear(skia.Color4f(0, 0, 0, 0))
    if iw > 0 and ih > 0:
        dom.setContainerSize(skia.Size(iw, ih))
        canvas.scale(vw / iw, vh / ih)
        dom.render(canvas)
    return straight_pixels(surface)


def skia_drawing(d: Drawing):
    """A function drawing ``d`` with Skia (paths and paints built once)."""
    import skia

    def build(ops):
        out = []
        for op in ops:
            if isinstance(op, Layer):
                out.append(("layer", round(op.opacity * 255), build(op.ops)))
            elif isinstance(op, Fill):
                paint = skia.Paint(AntiAlias=op.antialias, Color4f=skia.Color4f(*op.paint))
                out.append(("draw", None, skia_path(op.path.verbs, op.path.points, op.fill_rule),
                            paint))
            else:
                out.append(("draw", skia_matrix(op.transform),
                            skia_path(op.path.verbs, op.path.points),
                            stroke_paint(op.style, op.paint, op.antialias)))
        return out

    built = build(d.ops)

    def play(canvas, items):
        for kind, a, b, *rest in items:
            if kind == "layer":
                canvas.saveLayerAlpha(None, a)
                play(canvas, b)
                canvas.restore()
            elif a is not None:
                canvas.save()
                canvas.concat(a)
                canvas.drawPath(b, rest[0])
                canvas.restore()
            else:
                canvas.drawPath(b, rest[0])

    def render():
        surface = skia.Surface(d.width, d.height)
        canvas = surface.getCanvas()
        canvas.clear(skia.Color4f(*(d.background or (0, 0, 0, 0))))
        play(canvas, built)
        return straight_pixels(surface)
    return render
