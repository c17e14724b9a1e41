"""aggdraw as a reference: the display list through aggdraw, with notes on what it
cannot draw as asked (no even-odd rule, fixed joins and caps, no dashes)."""

from __future__ import annotations

import math

import numpy as np

from ...display import Fill, Layer
from ..core import Drawing
from .cairo import replay


def aggdraw_drawing(d: Drawing, notes: list):
    """A function drawing ``d`` with aggdraw; what aggdraw cannot draw as asked
    is appended to ``notes`` (it is drawn the nearest way aggdraw can)."""
    import aggdraw
    from PIL import Image

    def note(text):
        if text not in notes:
            notes.append(text)

    def agg_path(path):
        p = aggdraw.Path()
        replay(path, p.moveto, p.lineto, p.curveto, p.close)
        return p

    def rgba8(color):
        return tuple(int(round(c * 255)) for c in color)

    def play(image, ops):
        draw = aggdraw.Draw(image)
        for op in ops:
            if isinstance(op, Layer):
                draw.flush()
                layer = Image.new("RGBA", image.size, (0, 0, 0, 0))
                play(layer, op.ops)
                alpha = layer.getchannel("A").point(lambda v: round(v * op.opacity))
                layer.putalpha(alpha)
                image.alpha_composite(layer)
                draw = aggdraw.Draw(image)
                continue
            r, g, b, a = rgba8(op.paint)
            if not op.antialias:
                note("aliased shapes drawn anti-aliased")
            if isinstance(op, Fill):
                if op.fill_rule == "evenodd":
                    note("even-odd fills drawn nonzero (aggdraw has no fill rule)")
                draw.path(agg_path(op.path), None, aggdraw.Brush((r, g, b), a))
                continue
            s, m = op.style, op.transform or (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
            stretch = math.sqrt(abs(m[0] * m[3] - m[1] * m[2]))
            if not (math.isclose(abs(m[0]), abs(m[3])) and math.isclose(m[1], -m[2])
                    or math.isclose(m[1], m[2]) and math.isclose(m[0], -m[3])):
                note("non-uniformly transformed pens drawn round (aggdraw pens are circular)")
            if s.join != "miter" or s.cap != "butt":
                note("joins and caps drawn with aggdraw's fixed ones")
            if s.dash:
                note("dashed strokes drawn solid (aggdraw has no dashes)")
            pen = aggdraw.Pen((r, g, b), float(s.width) * stretch, a)
            draw.path(agg_path(op.path.transformed(m)), pen, None)
        draw.flush()

    def render():
        image = Image.new("RGBA", (d.width, d.height),
                          rgba8(d.background) if d.background else (0, 0, 0, 0))
        if d.background is None or d.background[3] < 1:
            note("blending on transparency is aggdraw's own (not premultiplied source-over)")
        play(image, d.ops)
        return np.asarray(image).copy()
    return render
