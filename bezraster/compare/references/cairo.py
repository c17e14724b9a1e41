"""cairo (cairocffi, else pycairo) as a reference: the display list through a cairo.Context."""

from __future__ import annotations

import importlib
import importlib.util

import numpy as np

from ...display import Fill, Layer
from ...verbs import CLOSE, CUBIC, LINE, MOVE, QUAD
from ..core import Drawing
from ..measure import unpremultiply


def cairo_module() -> str | None:
    """The importable cairo binding (cairocffi first), or None."""
    for module in ("cairocffi", "cairo"):
        if importlib.util.find_spec(module) is not None:
            return module
    return None


def segments(path):
    """(verb, points) per segment with quadratics raised to cubics (cairo and
    aggdraw have no quadratics); higher degrees refused."""
    pts = path.points
    i, last, start = 0, None, None
    for verb in path.verbs.tolist():
        if verb == MOVE:
            last = start = pts[i]
            yield MOVE, [pts[i]]
            i += 1
        elif verb == LINE:
            last = pts[i]
            yield LINE, [pts[i]]
            i += 1
        elif verb == QUAD:
            c, e = pts[i], pts[i + 1]
            yield CUBIC, [last + 2 / 3 * (c - last), e + 2 / 3 * (c - e), e]
            last, i = e, i + 2
        elif verb == CUBIC:
            last = pts[i + 2]
            yield CUBIC, [pts[i], pts[i + 1], pts[i + 2]]
            i += 3
        elif verb == CLOSE:
            last = start
            yield CLOSE, []
        else:
            raise ValueError(f"this reference renderer has no Bezier of degree {verb}")


def replay(path, move_to, line_to, curve_to, close) -> None:
    """Call a library's path-building methods for each segment (quadratics as cubics)."""
    for verb, p in segments(path):
        if verb == MOVE:
            move_to(*p[0])
        elif verb == LINE:
            line_to(*p[0])
        elif verb == CUBIC:
            curve_to(*p[0], *p[1], *p[2])
        else:
            close()


def cairo_drawing(d: Drawing):
    """A function drawing ``d`` with cairo (cairocffi, else pycairo)."""
    cairo = importlib.import_module(cairo_module() or "cairocffi")
    joins = {"miter": cairo.LINE_JOIN_MITER, "round": cairo.LINE_JOIN_ROUND,
             "bevel": cairo.LINE_JOIN_BEVEL}
    caps = {"butt": cairo.LINE_CAP_BUTT, "round": cairo.LINE_CAP_ROUND,
            "square": cairo.LINE_CAP_SQUARE}

    def trace(ctx, path):
        ctx.new_path()
        replay(path, ctx.move_to, ctx.line_to, ctx.curve_to, ctx.close_path)

    def play(ctx, ops):
        for op in ops:
            if isinstance(op, Layer):
                ctx.push_group()
                play(ctx, op.ops)
                ctx.pop_group_to_source()
                ctx.paint_with_alpha(op.opacity)
                continue
            ctx.set_antialias(cairo.ANTIALIAS_GRAY if op.antialias else cairo.ANTIALIAS_NONE)
            ctx.set_source_rgba(*op.paint)
            if isinstance(op, Fill):
                trace(ctx, op.path)
                ctx.set_fill_rule(cairo.FILL_RULE_EVEN_ODD if op.fill_rule == "evenodd"
                                  else cairo.FILL_RULE_WINDING)
                ctx.fill()
                continue
            s = op.style
            ctx.save()
            if op.transform is not None:
                ctx.transform(cairo.Matrix(*op.transform))
            trace(ctx, op.path)
            ctx.set_line_width(float(s.width))
            ctx.set_line_join(joins[s.join])
            ctx.set_line_cap(caps[s.cap])
            ctx.set_miter_limit(float(s.miter_limit))
            ctx.set_dash(list(s.dash_pattern()), float(s.dash_offset))
            ctx.stroke()
            ctx.restore()

    def render():
        surface = cairo.ImageSurface(cairo.FORMAT_ARGB32, d.width, d.height)
        ctx = cairo.Context(surface)
        if d.background is not None:
            ctx.set_source_rgba(*d.background)
            ctx.paint()
        play(ctx, d.ops)
        surface.flush()
        stride = surface.get_stride()
        bgra = np.frombuffer(surface.get_data(), np.uint8).reshape(d.height, stride)
        bgra = bgra[:, :4 * d.width].reshape(d.height, d.width, 4)  # little-endian ARGB32
        return unpremultiply(bgra[..., [2, 1, 0, 3]])
    return render
