"""bezraster paths, pens and matrices as skia-python objects, and Skia's pixels back.

Shared by the reference renderer of ``bezraster compare`` and the tests that
hold bezraster to Skia.  skia-python is imported when a function is called,
so that importing this module costs nothing where Skia is not installed.
"""

from __future__ import annotations

import numpy as np

from ..verbs import CLOSE, CUBIC, LINE, MOVE, QUAD



def skia_path(verbs: np.ndarray, points: np.ndarray, fill_rule: str = "nonzero"):
    """A skia.Path with the segments of a bezraster path (lines, quads, cubics)."""
    import skia
    path = skia.Path()
    pts = np.asarray(points, dtype=np.float64).tolist()
    p = 0
    for verb in np.asarray(verbs).tolist():
        if verb == MOVE:
            path.moveTo(*pts[p])
            p += 1
        elif verb == LINE:
            path.lineTo(*pts[p])
            p += 1
        elif verb == QUAD:
            path.quadTo(*pts[p], *pts[p + 1])
            p += 2
        elif verb == CUBIC:
            path.cubicTo(*pts[p], *pts[p + 1], *pts[p + 2])
            p += 3
        elif verb == CLOSE:
            path.close()
        else:
            raise ValueError(f"skia_path: Skia has no Bezier of degree {verb}")
    path.setFillType(skia.PathFillType.kEvenOdd if fill_rule == "evenodd"
                     else skia.PathFillType.kWinding)
    return path


def skia_matrix(transform):
    """An SVG-order (a, b, c, d, e, f) matrix as a skia.Matrix (None stays None)."""
    import skia
    if transform is None:
        return None
    a, b, c, d, e, f = transform
    return skia.Matrix.MakeAll(a, c, e, b, d, f, 0, 0, 1)


def stroke_paint(style, color, antialias: bool = True):
    """A Skia stroke paint for a ``display.StrokeStyle`` in ``color`` (rgba floats)."""
    import skia
    paint = skia.Paint(AntiAlias=antialias, Color4f=skia.Color4f(*color))
    paint.setStyle(skia.Paint.kStroke_Style)
    paint.setStrokeWidth(float(style.width))
    paint.setStrokeJoin({"miter": skia.Paint.kMiter_Join, "round": skia.Paint.kRound_Join,
                         "bevel": skia.Paint.kBevel_Join}[style.join])
    paint.setStrokeCap({"butt": skia.Paint.kButt_Cap, "round": skia.Paint.kRound_Cap,
                        "square": skia.Paint.kSquare_Cap}[style.cap])
    paint.setStrokeMiter(float(style.miter_limit))
    if style.dash_pattern():
        paint.setPathEffect(skia.DashPathEffect.Make(list(style.dash_pattern()),
                                                     float(style.dash_offset)))
    return paint


def straight_pixels(surface) -> np.ndarray:
    """A skia.Surface's pixels as straight (unpremultiplied) RGBA8, (H, W, 4)."""
    import skia
    image = surface.makeImageSnapshot()
    return np.ascontiguousarray(image.toarray(colorType=skia.ColorType.kRGBA_8888_ColorType,
                                              alphaType=skia.AlphaType.kUnpremul_AlphaType))
