"""Paints: flat colours, and gradients resolved for the shape they paint.

A ``url(#id)`` paint names a paint server.  A gradient's attributes and
stops are inherited along its ``href`` chain (a linear and a radial
gradient share gradientUnits, gradientTransform, spreadMethod and stops;
each kind's geometry comes only from its own kind); a chain that comes
back to itself stops there and is reported.  Then (SVG 1.1, 13.2; SVG 2,
"Paint servers"):

- gradientUnits="objectBoundingBox" (the default) maps the unit square
  onto the shape's bounding box; a box without width or height paints
  nothing; userSpaceOnUse lengths are of the shape's viewport;
- stops: offsets clamped to 0..1 and never below the one before; no stop
  paints nothing, one stop paints its colour flat;
- a radial gradient of radius 0 paints its last stop's colour;
- fill-opacity (and an element opacity folded in) scales every stop.

A reference to nothing, or to what is not a paint server, uses the
fallback colour if there is one, else paints nothing (and is reported).  So
does a paint server that cannot paint this shape (INVALID_SERVER: an
objectBoundingBox gradient or pattern on a box without width or height, a
pattern tile of zero size or a pattern without content), as browsers treat
such a server as invalid; a gradient without stops is a valid server that
paints nothing (SVG: "as if none were specified").
A pattern becomes a PatternRef here, and a group of tiles in patterns.py.
"""

from __future__ import annotations

from dataclasses import replace
from typing import NamedTuple
from xml.etree import ElementTree as ET

from .colors import CURRENT
from .display import GRADIENTS, LinearGradientPaint, RadialGradientPaint
from .guard import href, local, local_id
from .units import Viewport, parse_length, to_px
from .values import alpha as parse_alpha
from .viewport import IDENTITY, compose, parse_transform

GRADIENT_TAGS = ("linearGradient", "radialGradient")
SHARED = ("gradientUnits", "gradientTransform", "spreadMethod")
GEOMETRY = {"linearGradient": ("x1", "y1", "x2", "y2"),
            "radialGradient": ("cx", "cy", "r", "fx", "fy", "fr")}
DEFAULTS = {"x1": "0%", "y1": "0%", "x2": "100%", "y2": "0%", "cx": "50%", "cy": "50%",
            "r": "50%", "fr": "0%"}
AXES = {"x1": "x", "x2": "x", "cx": "x", "fx": "x", "y1": "y", "y2": "y", "cy": "y", "fy": "y",
        "r": "d", "fr": "d"}
UNIT_BOX = Viewport(1.0, 1.0)


#: What gradient() and patterns.group() return for a paint server that
#: cannot paint the shape (module notes): the fallback colour applies.
INVALID_SERVER = object()


class PatternRef(NamedTuple):
    """A pattern paint before it meets its shape (patterns.py makes it a
    group of tiles clipped to the shape); ``opacity`` is the paint's."""
    element: ET.Element
    style: object
    opacity: float = 1.0
    fallback: object = None  # (r, g, b, a) faded by opacity, or None


def faded(paint, opacity: float):
    """A paint with its alpha (every stop's) multiplied by ``opacity``."""
    if paint is None or opacity >= 1.0:
        return paint
    if isinstance(paint, PatternRef):
        return paint._replace(opacity=paint.opacity * opacity)
    if isinstance(paint, GRADIENTS):
        return replace(paint, stops=tuple((o, (*c[:3], c[3] * opacity)) for o, c in paint.stops))
    return (*paint[:3], paint[3] * opacity)


class PaintServers:
    def __init__(self, converter):
        self.conv = converter
        self.report = converter.report

    def paint(self, style, name: str, path):
        """The fill or stroke of a shape: (r, g, b, a), a gradient paint, or
        None for no paint."""
        paint = style.paint(name)
        opacity = style[f"{name}-opacity"]
        if paint.kind in ("context-fill", "context-stroke"):
            value = self.conv.context[0 if paint.kind == "context-fill" else 1]
            return _visible(faded(value, opacity))
        if paint.kind == "none":
            return None
        if paint.kind == "color":
            return _visible(faded(paint.color, opacity))
        target = self.conv.ids.get(paint.ref or "")
        tag = local(target.tag) if target is not None else None
        fallback = paint.fallback
        fallback = (None if fallback is None or fallback.kind == "none"
                    else _visible(faded(fallback.color, opacity)))
        if tag in GRADIENT_TAGS:
            gradient = self.gradient(target, style, path)
            return fallback if gradient is INVALID_SERVER else _visible(faded(gradient, opacity))
        if tag == "pattern":
            return PatternRef(target, style, opacity, fallback)
        self.report.add(f"{name} reference to a missing paint server "
                        f"{('#' + paint.ref) if paint.ref else 'outside the document'}")
        return fallback

    # ------------------------------------------------------------ gradients

    def chain(self, el, tags=GRADIENT_TAGS) -> list:
        """The paint server and those its href inherits from, in order."""
        chain, seen = [el], {id(el)}
        while True:
            target = self.conv.ids.get(local_id(href(chain[-1])) or "")
            if target is None or local(target.tag) not in tags:
                return chain
            if id(target) in seen:
                self.report.add(f"{local(el.tag)} href cycle at #{target.get('id')} (cut there)")
                return chain
            seen.add(id(target))
            chain.append(target)

    def gradient(self, el, style, path):
        chain = self.chain(el)
        kind = local(el.tag)

        def attribute(key, kinds=GRADIENT_TAGS):
            for g in chain:
                if local(g.tag) in kinds and g.get(key) is not None:
                    return g.get(key)
            return None
        stops = self.stops(next((g for g in chain if any(local(c.tag) == "stop" for c in g)),
                                None))
        if not stops:
            return None
        if len(stops) == 1:
            return stops[0][1]
        bbox_units = (attribute("gradientUnits") or "").strip() != "userSpaceOnUse"
        matrix = parse_transform(attribute("gradientTransform"), style.font_px) or IDENTITY
        if bbox_units:
            box = path.tight_bounds()
            if box is None or box[2] - box[0] <= 0 or box[3] - box[1] <= 0:
                return INVALID_SERVER  # SVG: no width or height, no gradient
            x0, y0, x1, y1 = box
            matrix = compose((x1 - x0, 0.0, 0.0, y1 - y0, x0, y0), matrix)
        spread = (attribute("spreadMethod") or "pad").strip()
        spread = spread if spread in ("pad", "reflect", "repeat") else "pad"
        viewport = UNIT_BOX if bbox_units else style.viewport
        own = GEOMETRY[kind]

        def coordinate(key, default=None):
            text = attribute(key, (kind,))
            length = parse_length(text) if text is not None else None
            if length is None:
                if default is None:
                    return None
                length = parse_length(default)
            return to_px(length, style.font_px, viewport, AXES[key])
        c = {key: coordinate(key, DEFAULTS.get(key)) for key in own}
        transform = None if matrix == IDENTITY else matrix
        if kind == "linearGradient":
            return LinearGradientPaint((c["x1"], c["y1"]), (c["x2"], c["y2"]), stops, spread,
                                       transform)
        if c["r"] < 0 or c["fr"] < 0:
            self.report.add("radialGradient with a negative radius (not painted)")
            return None
        if c["r"] == 0:
            return stops[-1][1]
        focal = (c["cx"] if c["fx"] is None else c["fx"], c["cy"] if c["fy"] is None else c["fy"])
        return RadialGradientPaint((c["cx"], c["cy"]), c["r"], stops, focal, c["fr"], spread,
                                   transform)

    def stops(self, el) -> tuple:
        """((offset, (r, g, b, a)), ...) of a gradient's <stop> children."""
        if el is None:
            return ()
        out, last = [], 0.0
        for child in el:
            if local(child.tag) != "stop":
                continue
            style = self.conv.tree_style(child)
            offset = parse_alpha(child.get("offset") or "0")
            offset = 0.0 if not isinstance(offset, float) else offset
            last = max(last, offset)
            color = style.resolve_color(style["stop-color"])
            if color == CURRENT:
                color = (0.0, 0.0, 0.0, 1.0)
            out.append((last, (*color[:3], color[3] * style["stop-opacity"])))
        return tuple(out)


def _visible(paint):
    """None for a paint that paints nothing (a flat colour of alpha 0)."""
    if paint is None or isinstance(paint, (GRADIENTS, PatternRef)):
        return paint
    return paint if paint[3] > 0 else None
