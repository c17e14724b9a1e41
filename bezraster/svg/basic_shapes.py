"""CSS basic shapes as clip paths: ``clip-path: circle(40% at 50% 50%)``
(CSS Shapes 1, CSS Masking 1).

``circle()``, ``ellipse()``, ``inset()`` (with one ``round`` radius),
``polygon()`` and ``path()``, with an optional reference box: fill-box
(the default for SVG elements: CSS Masking maps border-box and the other
CSS boxes to it), stroke-box (the fill box grown by half the stroke width)
or view-box (the nearest viewport).  Positions take one or two values:
keywords, lengths or percentages of the box.  Four-value positions and
per-corner inset radii are not read: the value is then invalid, and CSS
ignores it.
"""

from __future__ import annotations

import math

import tinycss2

from ..path import CIRCLE_K, Path, parse_svg_path
from .units import FONT_RELATIVE, UNITS, Length, to_px

SHAPES = ("circle", "ellipse", "inset", "polygon", "path")
BOXES = {"fill-box": "fill", "content-box": "fill", "padding-box": "fill", "border-box": "fill",
         "margin-box": "fill", "stroke-box": "stroke", "view-box": "view"}
_X = {"left": 0.0, "center": 0.5, "right": 1.0}
_Y = {"top": 0.0, "center": 0.5, "bottom": 1.0}


def parse(text: str):
    """(function token, reference box kind) of a basic shape, or None."""
    tokens = [t for t in tinycss2.parse_component_value_list(text, skip_comments=True)
              if t.type != "whitespace"]
    function, box = None, "fill"
    for t in tokens:
        if t.type == "function" and t.lower_name in SHAPES and function is None:
            function = t
        elif t.type == "ident" and t.lower_value in BOXES:
            box = BOXES[t.lower_value]
        else:
            return None
    if function is None:
        return None
    return (function, box) if outline(function, (0.0, 0.0, 1.0, 1.0), 16.0) is not None \
        else None


def outline(function, box, font_px: float) -> tuple[Path, str] | None:
    """(the shape's outline in user space, fill rule) in ``box`` (x0, y0,
    x1, y1), or None if its arguments are not valid."""
    args = [t for t in function.arguments if t.type not in ("whitespace", "comment")]
    x0, y0, x1, y1 = box
    w, h = x1 - x0, y1 - y0
    try:
        return _BUILDERS[function.lower_name](args, x0, y0, w, h, font_px)
    except (ValueError, IndexError, TypeError, ZeroDivisionError):
        return None


def _length(token, size: float, font_px: float) -> float:
    if token.type == "percentage":
        return token.value / 100.0 * size
    if token.type == "number" and token.value == 0:
        return 0.0
    if token.type == "dimension" and (token.lower_unit in UNITS or
                                      token.lower_unit in FONT_RELATIVE):
        return to_px(Length(float(token.value), token.lower_unit), font_px)
    raise ValueError(token)


def _split_at(args, word: str):
    for i, t in enumerate(args):
        if t.type == "ident" and t.lower_value == word:
            return args[:i], args[i + 1:]
    return args, None


def _position(args, x0, y0, w, h, font_px):
    if args is None or not args:
        return x0 + w / 2, y0 + h / 2
    if len(args) == 1:
        t = args[0]
        if t.type == "ident" and t.lower_value in _Y and t.lower_value != "center":
            return x0 + w / 2, y0 + _Y[t.lower_value] * h
        return _coordinate(t, _X, x0, w, font_px), y0 + h / 2
    if len(args) != 2:
        raise ValueError(args)
    a, b = args
    if (a.type == "ident" and a.lower_value in ("top", "bottom")) or \
            (b.type == "ident" and b.lower_value in ("left", "right")):
        a, b = b, a
    return _coordinate(a, _X, x0, w, font_px), _coordinate(b, _Y, y0, h, font_px)


def _coordinate(token, keywords, origin, size, font_px):
    if token.type == "ident":
        return origin + keywords[token.lower_value] * size
    return origin + _length(token, size, font_px)


def _radius(token, size, near, far, font_px):
    if token.type == "ident":
        return {"closest-side": near, "farthest-side": far}[token.lower_value]
    value = _length(token, size, font_px)
    if value < 0:
        raise ValueError(token)
    return value


def _circle(args, x0, y0, w, h, font_px):
    radius, at = _split_at(args, "at")
    cx, cy = _position(at, x0, y0, w, h, font_px)
    sides = (cx - x0, x0 + w - cx, cy - y0, y0 + h - cy)
    near, far = min(map(abs, sides)), max(map(abs, sides))
    if len(radius) > 1:
        raise ValueError(radius)
    r = _radius(radius[0], math.sqrt((w * w + h * h) / 2), near, far, font_px) if radius \
        else near
    return (Path.circle(cx, cy, r) if r > 0 else Path()), "nonzero"


def _ellipse(args, x0, y0, w, h, font_px):
    radii, at = _split_at(args, "at")
    cx, cy = _position(at, x0, y0, w, h, font_px)
    sx, sy = (abs(cx - x0), abs(x0 + w - cx)), (abs(cy - y0), abs(y0 + h - cy))
    if len(radii) not in (0, 2):
        raise ValueError(radii)
    rx = _radius(radii[0], w, min(sx), max(sx), font_px) if radii else min(sx)
    ry = _radius(radii[1], h, min(sy), max(sy), font_px) if radii else min(sy)
    return (Path.ellipse(cx, cy, rx, ry) if rx > 0 and ry > 0 else Path()), "nonzero"


def _inset(args, x0, y0, w, h, font_px):
    offsets, rounding = _split_at(args, "round")
    if not 1 <= len(offsets) <= 4 or (rounding is not None and len(rounding) != 1):
        raise ValueError(args)
    # CSS's margin order: top, right, bottom, left, the missing ones copied
    sides = [offsets[i] for i in ((0, 0, 0, 0), (0, 1, 0, 1), (0, 1, 2, 1),
                                  (0, 1, 2, 3))[len(offsets) - 1]]
    top, right, bottom, left = (_length(token, size, font_px)
                                for token, size in zip(sides, (h, w, h, w)))
    iw, ih = w - left - right, h - top - bottom
    if iw <= 0 or ih <= 0:
        return Path(), "nonzero"
    r = _length(rounding[0], math.sqrt((w * w + h * h) / 2), font_px) if rounding else 0.0
    return rounded_rect(x0 + left, y0 + top, iw, ih, min(r, iw / 2), min(r, ih / 2)), "nonzero"


def _rule_and_rest(args):
    groups, current = [], []
    for t in args:
        if t.type == "literal" and t.value == ",":
            groups.append(current)
            current = []
        else:
            current.append(t)
    groups.append(current)
    rule = "nonzero"
    if groups and len(groups[0]) == 1 and groups[0][0].type == "ident" \
            and groups[0][0].lower_value in ("nonzero", "evenodd"):
        rule = groups.pop(0)[0].lower_value
    return rule, groups


def _polygon(args, x0, y0, w, h, font_px):
    rule, groups = _rule_and_rest(args)
    path = Path()
    for i, pair in enumerate(groups):
        if len(pair) != 2:
            raise ValueError(pair)
        x, y = x0 + _length(pair[0], w, font_px), y0 + _length(pair[1], h, font_px)
        (path.line_to if i else path.move_to)(x, y)
    return path.close(), rule


def _path(args, x0, y0, w, h, font_px):
    rule, groups = _rule_and_rest(args)
    if len(groups) != 1 or len(groups[0]) != 1 or groups[0][0].type != "string":
        raise ValueError(args)
    return parse_svg_path(groups[0][0].value).transformed((1, 0, 0, 1, x0, y0)), rule


_BUILDERS = {"circle": _circle, "ellipse": _ellipse, "inset": _inset, "polygon": _polygon,
             "path": _path}


def rounded_rect(x: float, y: float, w: float, h: float, rx: float, ry: float) -> Path:
    if rx <= 0 or ry <= 0:
        return Path.rect(x, y, w, h)
    kx, ky = (1 - CIRCLE_K) * rx, (1 - CIRCLE_K) * ry
    r, b = x + w, y + h
    return (Path().move_to(x + rx, y).line_to(r - rx, y)
            .cubic_to(r - kx, y, r, y + ky, r, y + ry).line_to(r, b - ry)
            .cubic_to(r, b - ky, r - kx, b, r - rx, b).line_to(x + rx, b)
            .cubic_to(x + kx, b, x, b - ky, x, b - ry).line_to(x, y + ry)
            .cubic_to(x, y + ky, x + kx, y, x + rx, y).close())
