"""CSS colours in SVG: bezraster.color's policy, CSS Color 4's syntax.

One colour for one string everywhere: what bezraster.color reads (names,
hex, comma-separated rgb() and hsl(), the strings Canvas and scenes take)
is read by it, with its clamping policy.  What it does not read is CSS
Color 4 syntax that only style sheets and SVG use (``rgb(0 128 0)``,
``hsl(120 100% 25% / 50%)``, ``rgba()`` and ``hsla()`` with alpha in 0..1,
``hwb()``, ``transparent``): tinycss2 parses those, and the result is
brought into range by the same policy (rgb components clamped, hsl
saturation and lightness clamped to 0..100%, the hue wrapped), then to
0..1.  ``rgba()``/``hsla()`` go to tinycss2 first, because Pillow (under
bezraster.color) takes their alpha in 0..255 where CSS has 0..1.

Colour spaces beyond sRGB (lab(), color(display-p3 ...)) are not read:
the declaration is invalid, and CSS then ignores it.
"""

from __future__ import annotations

import math
from functools import lru_cache

import tinycss2.color4

from ..color import parse_color

#: The value of ``currentColor`` (resolved on the element that uses it).
CURRENT = "currentColor"


@lru_cache(maxsize=4096)
def css_color(text: str):
    """(r, g, b, a) floats in 0..1, CURRENT, or None when ``text`` is not a colour."""
    text = text.strip()
    if text.lower() == "currentcolor":
        return CURRENT
    if text[:4].lower() not in ("rgba", "hsla"):
        try:
            return parse_color(text)
        except ValueError:
            pass
    try:
        color = tinycss2.color4.parse_color(text)
    except (ValueError, TypeError, IndexError):
        return None
    if color is None or isinstance(color, str):
        return CURRENT if color == "currentcolor" else None
    return _in_range(color)


def _in_range(color) -> tuple | None:
    """A tinycss2 colour as clamped sRGB floats (bezraster.color's policy)."""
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
    alpha = 1.0 if color.alpha is None else min(max(float(color.alpha), 0.0), 1.0)
    return (r, g, b, alpha)
