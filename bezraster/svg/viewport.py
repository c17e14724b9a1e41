"""Matrices: transform lists, viewBox fitting, the document's size.

Sizes: the document's size is its ``width``/``height`` (any absolute or
font-relative unit), a missing one taken from the viewBox's aspect ratio,
else the viewBox's size, else 300 x 150 (CSS's default object size).
``render_svg(width=, height=)`` replaces the viewport size (one of them
alone keeps the aspect ratio), and the viewBox is then mapped into it with
its ``preserveAspectRatio``, as a browser does for an ``<img>`` of that
size; a document without a viewBox is scaled as if its viewBox were
``0 0 width height``.  ``scale`` multiplies the result.
"""

from __future__ import annotations

import math

import numpy as np
import tinycss2

from ..canvas import MAX_PIXELS, MAX_SIDE
from ..checks import number
# svg/ imports the transforms from here.
from ..transforms import compose, inverse, rotate, scale, translate  # noqa: F401
from .units import FONT_RELATIVE, UNITS, Length, parse_length, parse_numbers, to_px

IDENTITY = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
#: CSS's default object size, for a document with neither size nor viewBox.
DEFAULT_SIZE = (300.0, 150.0)
_ANGLES = {"": 1.0, "deg": 1.0, "rad": 180.0 / math.pi, "grad": 0.9, "turn": 360.0}


def parse_transform(text: str | None, font_px: float):
    """A transform list as a matrix; IDENTITY for none, None when invalid
    (SVG 2: an invalid transform attribute is as if it were not given; the
    caller reports it).  Lengths may carry units (px, em, ...), angles deg,
    rad, grad or turn, as CSS transforms allow."""
    if text is None or not text.strip():
        return IDENTITY
    matrix = IDENTITY
    tokens = [t for t in tinycss2.parse_component_value_list(text, skip_comments=True)
              if t.type not in ("whitespace",) and not (t.type == "literal" and t.value == ",")]
    for token in tokens:
        if token.type != "function":
            return None
        args = _arguments(token.arguments, token.lower_name, font_px)
        step = None if args is None else _step(token.lower_name, args)
        if step is None:
            return None
        matrix = compose(matrix, step)
    return matrix


def _arguments(tokens, name: str, font_px: float) -> list[float] | None:
    """The numbers of a transform function (None if any is not a number, a
    length or an angle, or commas are misplaced)."""
    out, comma_ok = [], False
    for t in tokens:
        if t.type in ("whitespace", "comment"):
            continue
        if t.type == "literal" and t.value == ",":
            if not comma_ok:
                return None
            comma_ok = False
            continue
        if t.type == "number":
            out.append(float(t.value))
        elif t.type == "dimension":
            unit = t.lower_unit
            if name.startswith(("rotate", "skew")) and unit in _ANGLES:
                out.append(float(t.value) * _ANGLES[unit])
            elif unit in UNITS or unit in FONT_RELATIVE:
                out.append(to_px(Length(float(t.value), unit), font_px))
            else:
                return None
        else:
            return None
        comma_ok = True
    return out if comma_ok or not out else None


def _step(name: str, a: list[float]):
    n = len(a)
    if name == "matrix" and n == 6:
        return tuple(a)
    if name == "translate" and n in (1, 2):
        return translate(a[0], a[1] if n == 2 else 0.0)
    if name == "scale" and n in (1, 2):
        return scale(a[0], a[1] if n == 2 else a[0])
    if name == "rotate" and n in (1, 3):
        return rotate(*a)
    if name in ("translatex", "translatey") and n == 1:  # CSS transforms
        return translate(a[0], 0.0) if name == "translatex" else translate(0.0, a[0])
    if name in ("scalex", "scaley") and n == 1:
        return scale(a[0], 1.0) if name == "scalex" else scale(1.0, a[0])
    if name == "skewx" and n == 1:
        return (1.0, 0.0, math.tan(math.radians(a[0])), 1.0, 0.0, 0.0)
    if name == "skewy" and n == 1:
        return (1.0, math.tan(math.radians(a[0])), 0.0, 1.0, 0.0, 0.0)
    return None


def parse_view_box(text: str | None):
    """[min-x, min-y, width, height], or None when absent or invalid (a
    negative width or height is an error: as if there were no viewBox)."""
    if text is None or not text.strip():
        return None
    vb, whole = parse_numbers(text)
    if not whole or len(vb) != 4 or not all(map(math.isfinite, vb)) or vb[2] < 0 or vb[3] < 0:
        return None
    return vb


def fit(vb, x: float, y: float, width: float, height: float, par: str | None):
    """The viewBox-to-viewport matrix of preserveAspectRatio (SVG 1.1, 7.8)
    for a viewport at (x, y) of width x height."""
    minx, miny, vbw, vbh = vb
    sx, sy = width / vbw, height / vbh
    words = (par or "").split()
    if words and words[0] == "defer":
        words = words[1:]
    align = words[0] if words else "xMidYMid"
    if align == "none":
        return (sx, 0.0, 0.0, sy, x - minx * sx, y - miny * sy)
    s = max(sx, sy) if len(words) > 1 and words[1] == "slice" else min(sx, sy)
    fx = {"xMin": 0.0, "xMid": 0.5, "xMax": 1.0}.get(align[:4], 0.5)
    fy = {"YMin": 0.0, "YMid": 0.5, "YMax": 1.0}.get(align[4:], 0.5)
    return (s, 0.0, 0.0, s, x - minx * s + (width - vbw * s) * fx,
            y - miny * s + (height - vbh * s) * fy)


def document_size(root, font_px: float, name: str):
    """((width, height) of the document in px, its viewBox or None)."""
    vb = parse_view_box(root.get("viewBox"))
    if vb is None and root.get("viewBox") not in (None, ""):
        raise ValueError(f"{name}: viewBox={root.get('viewBox')!r}: expected 4 finite numbers "
                         "min-x min-y width height, width and height >= 0")
    w, h = (_root_length(root.get(key), name, key, font_px) for key in ("width", "height"))
    if vb is not None and vb[2] > 0 and vb[3] > 0:
        if w is None and h is None:
            w, h = vb[2], vb[3]
        elif w is None:
            w = h * vb[2] / vb[3]
        elif h is None:
            h = w * vb[3] / vb[2]
    w = DEFAULT_SIZE[0] if w is None else w
    h = DEFAULT_SIZE[1] if h is None else h
    return (w, h), vb


def _root_length(value: str | None, name: str, what: str, font_px: float) -> float | None:
    """The root's width or height in px; None when absent, a percentage or
    'auto' (the document then sizes itself from its viewBox)."""
    if value is None or value.strip() in ("", "auto") or value.strip().endswith("%"):
        return None
    length = parse_length(value)
    if length is None:
        raise ValueError(f"{name}: <svg {what}={value!r}>: not a length")
    px = to_px(length, font_px)
    if not math.isfinite(px) or px < 0:
        raise ValueError(f"{name}: <svg {what}={value!r}>: must be a finite length >= 0")
    return px


def output_size(w, h, width, height, scale_by, name):
    """((viewport width, height) in px, (canvas width, height)): the canvas is
    the viewport rounded up to whole pixels."""
    for what, value in (("width", width), ("height", height)):
        if value is not None and (number(value, what, "render_svg") <= 0
                                  or not isinstance(value, (int, np.integer))):
            raise ValueError(f"render_svg: {what} must be a positive integer, got {value!r}")
    if width is not None and height is None:
        height = width * h / w if w > 0 else width
    elif height is not None and width is None:
        width = height * w / h if h > 0 else height
    elif width is None:
        width, height = w, h
    if scale_by is not None:
        scale_by = number(scale_by, "scale", "render_svg", low=0.0, low_open=True,
                          rule="a finite number > 0")
        width, height = width * scale_by, height * scale_by
    if not (width <= MAX_SIDE and height <= MAX_SIDE and width * height <= MAX_PIXELS):
        raise ValueError(f"{name}: refused: the image would be {width:.6g} x {height:.6g} px, "
                         "over the "
                         f"limit ({MAX_SIDE} px a side, {MAX_PIXELS} px in all); pass a smaller "
                         "width/height or scale")
    return (width, height), (max(1, math.ceil(width - 1e-9)), max(1, math.ceil(height - 1e-9)))


__all__ = ["IDENTITY", "compose", "document_size", "fit", "inverse", "output_size",
           "parse_transform", "parse_view_box", "rotate", "scale", "translate"]
