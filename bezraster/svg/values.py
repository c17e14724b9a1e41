"""Property values: each CSS property bezraster reads, parsed from its text.

A parser returns the value, or INVALID: CSS then drops the declaration, so
that the next one down the cascade (or inheritance) applies, as browsers do
with ``fill="bogus"`` or a negative ``stroke-width``.  Values that depend on
where they are used (lengths in em or %, ``currentColor``) stay unresolved
here; style.py resolves them on the element.
"""

from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import tinycss2

from .. import stroke_defaults as pen
from .colors import css_color
from .units import Length, font_size_px, parse_length
from .viewport import parse_transform

INVALID = object()
#: CSS-wide keywords, kept as markers through the cascade.
INHERIT, INITIAL, UNSET = "inherit", "initial", "unset"
WIDE_KEYWORDS = {INHERIT, INITIAL, UNSET}


class Paint(NamedTuple):
    """A fill or stroke: kind "none", "color" (``color`` holds (r, g, b, a)
    or CURRENT), "url" (``ref``: the id, None for another document; with a
    ``fallback`` Paint or None), "context-fill" or "context-stroke"."""
    kind: str
    color: object = None
    ref: str | None = None
    fallback: "Paint | None" = None


class Reference(NamedTuple):
    """A url(...) of clip-path, mask, marker-*, filter: ``ref`` is the local
    id (None: not a same-document reference); ``other`` holds any other
    value (a CSS basic shape for clip-path), which bezraster does not draw."""
    ref: str | None
    other: str | None = None


NO_PAINT = Paint("none")
BLACK = Paint("color", (0.0, 0.0, 0.0, 1.0))
PAINT_ORDER = ("fill", "stroke", "markers")
BLEND_MODES = ("normal", "multiply", "screen", "overlay", "darken", "lighten", "color-dodge",
               "color-burn", "hard-light", "soft-light", "difference", "exclusion", "hue",
               "saturation", "color", "luminosity")


def _tokens(text: str) -> list:
    return [t for t in tinycss2.parse_component_value_list(text, skip_comments=True)
            if t.type != "whitespace"]


def url_of(token) -> tuple[bool, str | None]:
    """(is a url, the local id or None) of one component value."""
    if token.type == "url":
        target = token.value
    elif token.type == "function" and token.lower_name == "url":
        args = [t for t in token.arguments if t.type not in ("whitespace", "comment")]
        if len(args) != 1 or args[0].type != "string":
            return False, None
        target = args[0].value
    else:
        return False, None
    target = target.strip()
    return True, (target[1:] if target.startswith("#") and len(target) > 1 else None)


def paint(text: str):
    if "(" not in text or text.lstrip()[:4].lower() != "url(":  # no url: a colour or keyword
        word = text.strip().lower()
        if word == "none":
            return NO_PAINT
        if word in ("context-fill", "context-stroke"):
            return Paint(word)
        rgba = css_color(text)
        return INVALID if rgba is None else Paint("color", rgba)
    tokens = _tokens(text)
    if not tokens:
        return INVALID
    is_url, ref = url_of(tokens[0])
    if is_url:
        fallback = None
        if len(tokens) > 1:
            fallback = paint(tinycss2.serialize(tokens[1:]))
            if fallback is INVALID or fallback.kind not in ("none", "color"):
                return INVALID
        return Paint("url", ref=ref, fallback=fallback)
    return INVALID


def color(text: str):
    rgba = css_color(text)
    return INVALID if rgba is None else rgba


def alpha(text: str):
    """opacity, fill-opacity, ...: a number or percentage, clamped to 0..1."""
    length = parse_length(text)
    if length is None or length.unit not in ("", "%"):
        return INVALID
    value = length.value / 100.0 if length.unit == "%" else length.value
    return min(max(value, 0.0), 1.0)


def length(text: str):
    value = parse_length(text)
    return INVALID if value is None else value


def length_or_auto(text: str):
    return "auto" if text.strip().lower() == "auto" else length(text)


def nonnegative_length(text: str):
    value = parse_length(text)
    return INVALID if value is None or value.value < 0 else value


def miter_limit(text: str):
    value = parse_length(text, percent=False)
    return INVALID if value is None or value.unit != "" or value.value < 1 else value.value


def dash_array(text: str):
    """None for none; a tuple of Lengths (SVG 2: any negative value makes the
    whole list invalid)."""
    if text.strip().lower() == "none":
        return None
    parts = text.replace(",", " ").split()
    values = [parse_length(p) for p in parts]
    if not values or any(v is None or v.value < 0 for v in values):
        return INVALID
    return tuple(values)


def reference(text: str):
    """clip-path, mask, marker-*, filter: None for none, else a Reference."""
    tokens = _tokens(text)
    if len(tokens) == 1 and tokens[0].type == "ident" and tokens[0].lower_value == "none":
        return None
    if tokens:
        is_url, ref = url_of(tokens[0])
        if is_url and len(tokens) == 1:
            return Reference(ref)
        return Reference(None, text.strip())
    return INVALID


def clip_reference(text: str):
    """clip-path: as ``reference``, and CSS basic shapes (basic_shapes.py)."""
    value = reference(text)
    if isinstance(value, Reference) and value.ref is None and value.other is not None:
        from .basic_shapes import parse
        return value if parse(value.other) is not None else INVALID
    return value


def paint_order(text: str):
    words = text.strip().lower().split()
    if words == ["normal"]:
        return PAINT_ORDER
    if not words or len(words) > 3 or len(set(words)) < len(words) \
            or any(w not in PAINT_ORDER for w in words):
        return INVALID
    return tuple(words) + tuple(w for w in PAINT_ORDER if w not in words)


def font_size(text: str):
    return INVALID if font_size_px(text, 16.0) is None else text.strip()


def keywords(*allowed: str, aliases: dict | None = None):
    table = {word.lower(): word for word in allowed}
    table.update(aliases or {})

    def parse(text: str):
        return table.get(text.strip().lower(), INVALID)
    return parse


def any_ident(text: str):
    tokens = _tokens(text)
    return tokens[0].lower_value if len(tokens) == 1 and tokens[0].type == "ident" else INVALID


class Property(NamedTuple):
    inherited: bool
    initial: object
    parse: object


_LINEJOIN = keywords("miter", "round", "bevel", aliases={"miter-clip": "miter", "arcs": "miter"})
#: The properties bezraster reads.  Initial values are parsed values.
PROPERTIES: dict[str, Property] = {
    "fill": Property(True, BLACK, paint),
    "fill-opacity": Property(True, 1.0, alpha),
    "fill-rule": Property(True, "nonzero", keywords("nonzero", "evenodd")),
    "stroke": Property(True, NO_PAINT, paint),
    "stroke-opacity": Property(True, 1.0, alpha),
    "stroke-width": Property(True, Length(pen.WIDTH, ""), nonnegative_length),
    "stroke-linecap": Property(True, pen.CAP, keywords("butt", "round", "square")),
    "stroke-linejoin": Property(True, pen.JOIN, _LINEJOIN),
    "stroke-miterlimit": Property(True, pen.MITER_LIMIT, miter_limit),
    "stroke-dasharray": Property(True, None, dash_array),
    "stroke-dashoffset": Property(True, Length(pen.DASH_OFFSET, ""), length),
    "color": Property(True, (0.0, 0.0, 0.0, 1.0), color),
    "visibility": Property(True, "visible", keywords("visible", "hidden", "collapse")),
    "display": Property(False, "inline", any_ident),
    "opacity": Property(False, 1.0, alpha),
    "font-size": Property(True, "medium", font_size),
    "clip-path": Property(False, None, clip_reference),
    "clip-rule": Property(True, "nonzero", keywords("nonzero", "evenodd")),
    "mask": Property(False, None, reference),
    "mask-type": Property(False, "luminance", keywords("luminance", "alpha")),
    "filter": Property(False, None, reference),
    "marker-start": Property(True, None, reference),
    "marker-mid": Property(True, None, reference),
    "marker-end": Property(True, None, reference),
    "paint-order": Property(True, PAINT_ORDER, paint_order),
    "mix-blend-mode": Property(False, "normal", keywords(*BLEND_MODES)),
    "isolation": Property(False, "auto", keywords("auto", "isolate")),
    "vector-effect": Property(False, "none", keywords("none", "non-scaling-stroke")),
    "shape-rendering": Property(True, "auto", keywords(
        "auto", "optimizeSpeed", "crispEdges", "geometricPrecision")),
    "stop-color": Property(False, (0.0, 0.0, 0.0, 1.0), color),
    "stop-opacity": Property(False, 1.0, alpha),
    "overflow": Property(False, "visible", keywords("visible", "hidden", "scroll", "auto",
                                                    "clip")),
}
#: SVG 2's geometry properties: attributes of these elements that CSS may set too.
GEOMETRY = {"rect": ("x", "y", "width", "height", "rx", "ry"),
            "circle": ("cx", "cy", "r"), "ellipse": ("cx", "cy", "rx", "ry")}
for _name in ("x", "y", "cx", "cy", "r"):
    PROPERTIES[_name] = Property(False, None, length)
for _name in ("width", "height", "rx", "ry"):
    PROPERTIES[_name] = Property(False, "auto", length_or_auto)
def transform(text: str):
    """The CSS transform property: its text, kept for viewport.parse_transform
    (which needs the element's font size); only checked here."""
    if text.strip().lower() == "none":
        return "none"
    return text.strip() if parse_transform(text, 16.0) is not None else INVALID


PROPERTIES["transform"] = Property(False, None, transform)

#: transform-origin keywords, as fractions of the reference box.
_ORIGIN_X = {"left": 0.0, "center": 50.0, "right": 100.0}
_ORIGIN_Y = {"top": 0.0, "center": 50.0, "bottom": 100.0}


def transform_origin(text: str):
    """CSS Transforms' transform-origin as (x, y) Lengths (percentages of the
    reference box, SVG's nearest viewport); one value sets x, or y for
    ``top``/``bottom``, the other being ``center``; a third (z) value is
    read and dropped, as a 2D renderer may."""
    items = _tokens(text)
    if not 1 <= len(items) <= 3:
        return INVALID
    values = []
    for t in items:
        if t.type == "ident" and (t.lower_value in _ORIGIN_X or t.lower_value in _ORIGIN_Y):
            values.append(t.lower_value)
        else:
            value = parse_length(t.serialize())
            if value is None:
                return INVALID
            values.append(value)
    if len(values) == 3:
        if not isinstance(values[2], Length) or values[2].unit == "%":
            return INVALID
        values.pop()
    if len(values) == 1:
        values.append("center")
        if values[0] in ("top", "bottom"):
            values.reverse()
    x, y = values
    if x in ("top", "bottom") or y in ("left", "right"):
        x, y = y, x  # "top left" is "left top"
    if (isinstance(x, str) and x not in _ORIGIN_X) or (isinstance(y, str) and y not in _ORIGIN_Y):
        return INVALID
    x = Length(_ORIGIN_X[x], "%") if isinstance(x, str) else x
    y = Length(_ORIGIN_Y[y], "%") if isinstance(y, str) else y
    return (x, y)


PROPERTIES["transform-origin"] = Property(False, None, transform_origin)
#: Properties that are not read from presentation attributes here (marker:
#: CSS only; transform: the attribute is read, and reported when invalid,
#: by the converter, and a style sheet's transform wins over it).
CSS_ONLY = {"marker", "transform"}
#: Shorthands, expanded into their longhands.
SHORTHANDS = {"marker": ("marker-start", "marker-mid", "marker-end")}


@lru_cache(maxsize=1 << 16)
def parse_declaration(name: str, text: str):
    """The parsed value of ``name: text``, a CSS-wide keyword, or INVALID
    (cached: documents repeat their values, and parsed values are immutable)."""
    word = text.strip().lower()
    if word in WIDE_KEYWORDS:
        return word
    prop = PROPERTIES.get(name)
    return INVALID if prop is None else prop.parse(text)
