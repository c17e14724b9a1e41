"""Colors: CSS notations and float tuples to straight RGBA floats in 0..1.

Strings are CSS colours, parsed by tinycss2 (CSS Color 4: "#rgb", "#rgba",
"#rrggbb", "#rrggbbaa", the named colours, ``transparent``, rgb()/rgba()
and hsl()/hsla() with commas or spaces and an optional "/ alpha", hwb()),
so bezraster keeps no colour table of its own.  What is out of range is
brought into range as CSS does (CSS Color 4, "resolving sRGB values"),
never wrapped:

- rgb() components are clamped to 0..255 (or 0..100%): "rgb(300,0,0)" is
  red, "rgb(-5,0,0)" black;
- hsl() and hwb() saturation and lightness (whiteness, blackness) to
  0..100%: "hsl(0,200%,50%)" is red too; the hue wraps ("hsl(-120,100%,50%)"
  is blue);
- alpha to 0..1, as a number or a percentage: "rgba(255,0,0,2)" is opaque.

Colour spaces beyond sRGB (lab(), color(display-p3 ...)) are refused.
Every entry point (Canvas, scenes, --background, SVG) reads strings with
this function, so one string draws one colour everywhere.  Tuples are not
CSS: a component outside 0..1 is refused.
"""

from __future__ import annotations

import math
from functools import lru_cache

import tinycss2.color4

from .checks import is_number

Color = tuple[float, float, float, float]

_NOT_A_COLOR = ("{text!r} is not a color (use #rrggbb, #rgb, #rrggbbaa, a CSS name, rgb(), "
                "rgba(), hsl(), hsla(), or a tuple of 3 or 4 floats in 0..1)")


@lru_cache(maxsize=4096)
def css_color(text: str):
    """(r, g, b, a) in 0..1 for a CSS colour string, the string "currentcolor"
    for ``currentColor`` (which only SVG resolves), or None when ``text`` is
    not a colour bezraster draws."""
    try:
        color = tinycss2.color4.parse_color(text.strip())
    except (ValueError, TypeError, IndexError, AttributeError):
        return None
    if color is None or isinstance(color, str):
        return "currentcolor" if color == "currentcolor" else None
    return _in_range(color)


def _in_range(color) -> Color | None:
    """A tinycss2 colour as clamped sRGB floats (the policy above)."""
    space = color.space
    coordinates = [0.0 if c is None else float(c) for c in color.coordinates]
    if not all(math.isfinite(c) for c in coordinates):
        return None
    if space in ("hsl", "hwb"):
        hue, a, b = coordinates
        a, b = (min(max(v, 0.0), 100.0) for v in (a, b))
        color = type(color)(space, (hue % 360.0, a, b), color.alpha)
        coordinates = [float(c) for c in color.to("srgb").coordinates]
    elif space != "srgb":
        return None
    r, g, b = (min(max(c, 0.0), 1.0) for c in coordinates)
    alpha = 1.0 if color.alpha is None else float(color.alpha)
    if not math.isfinite(alpha):
        return None
    return (r, g, b, min(max(alpha, 0.0), 1.0))


def _parse_string(text: str) -> Color:
    color = css_color(text)
    if color is None or isinstance(color, str):
        raise ValueError(_NOT_A_COLOR.format(text=text))
    return color


def parse_color(value) -> Color:
    """Straight (not premultiplied) (r, g, b, a), each a float in 0..1."""
    if isinstance(value, str):
        return _parse_string(value)
    try:
        parts = list(value)
    except TypeError:
        parts = None
    if parts is None or not all(is_number(c) for c in parts):  # not "1", not True
        raise TypeError(f"{value!r} is not a color: expected a string or 3 or 4 numbers")
    parts = [float(c) for c in parts]
    if len(parts) not in (3, 4):
        raise ValueError(f"{value!r} is not a color: a tuple needs 3 or 4 components, got {len(parts)}")
    for c in parts:
        if not (math.isfinite(c) and 0.0 <= c <= 1.0):
            raise ValueError(f"{value!r} is not a color: components must be in 0..1, got {c!r}")
    if len(parts) == 3:
        parts.append(1.0)
    return tuple(parts)  # type: ignore[return-value]
