"""Colors: CSS notations and float tuples to straight RGBA floats in 0..1.

String parsing is Pillow's (ImageColor knows "#rgb", "#rgba", "#rrggbb",
"#rrggbbaa", the CSS color names, rgb() and hsl()), so bezraster keeps no
color table of its own.  What is out of range is brought into range as
CSS does (CSS Color 3, sections 4.2.1 and 4.2.4) before Pillow sees it,
where Pillow would compute with it and the 8-bit value would wrap: rgb()
components are clamped to 0..255 ("rgb(300,0,0)" is red, "rgb(-5,0,0)"
black), hsl() saturation and lightness to 0..100% ("hsl(0,200%,50%)" is
red too), and the hue wraps ("hsl(-120,100%,50%)" is blue).  SVG documents
read these strings with the same function (svg.py), so every entry point
(Canvas, scenes, --background, SVG) draws one colour for one string.
Tuples are not CSS: a component outside 0..1 is refused.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache

from PIL import ImageColor

from .checks import is_number

Color = tuple[float, float, float, float]

# rgb() and hsl() (and Pillow's hsv(), hsb()) with three plain arguments.
_FUNCTION = re.compile(r"^(rgb|hsl|hsv|hsb)\(([^()]*)\)$", re.IGNORECASE)
_ARGUMENT = re.compile(r"^\s*([+-]?(?:\d+\.?\d*|\.\d+))(%?)\s*$")


@lru_cache(maxsize=1024)
def _parse_string(text: str) -> Color:
    try:
        rgba = ImageColor.getrgb(in_css_range(text.strip()))
    except ValueError:
        raise ValueError(f"{text!r} is not a color (use #rrggbb, #rgb, #rrggbbaa, a CSS name "
                         "or a tuple of 3 or 4 floats in 0..1)") from None
    if len(rgba) == 3:
        rgba = (*rgba, 255)
    return tuple(c / 255.0 for c in rgba)  # type: ignore[return-value]


def in_css_range(text: str) -> str:
    """rgb() and hsl() with their arguments brought into range as CSS does,
    in the syntax Pillow reads: rgb components clamped to 0..255 (or
    0..100%), saturation and lightness to 0..100%, the hue wrapped into
    0..360 ("hsl(-120, 200%, 50%)" -> "hsl(240, 100%, 50%)").  Anything
    else is returned as it is, for Pillow to read or refuse."""
    m = _FUNCTION.match(text)
    args = [_ARGUMENT.match(a) for a in m.group(2).split(",")] if m else []
    if len(args) != 3 or not all(args):
        return text
    name, out = m.group(1).lower(), []
    for i, arg in enumerate(args):
        value, percent = float(arg.group(1)), arg.group(2)
        if i == 0 and name != "rgb":
            value = value % 360.0
        else:
            value = min(max(value, 0.0), 100.0 if percent else 255.0)
        out.append(f"{value:.6f}".rstrip("0").rstrip(".") + percent)
    return f"{name}({', '.join(out)})"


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
