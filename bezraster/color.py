"""Colors: CSS notations and float tuples to straight RGBA floats in 0..1.

String parsing is Pillow's (ImageColor knows "#rgb", "#rgba", "#rrggbb",
"#rrggbbaa", the CSS color names, rgb() and hsl()), so bezraster keeps no
color table of its own.
"""

from __future__ import annotations

import math
from functools import lru_cache

from PIL import ImageColor

Color = tuple[float, float, float, float]


@lru_cache(maxsize=1024)
def _parse_string(text: str) -> Color:
    try:
        rgba = ImageColor.getrgb(text.strip())
    except ValueError:
        raise ValueError(f"{text!r} is not a color (use #rrggbb, #rgb, #rrggbbaa, a CSS name "
                         "or a tuple of 3 or 4 floats in 0..1)") from None
    if len(rgba) == 3:
        rgba = (*rgba, 255)
    return tuple(c / 255.0 for c in rgba)  # type: ignore[return-value]


def parse_color(value) -> Color:
    """Straight (not premultiplied) (r, g, b, a), each a float in 0..1."""
    if isinstance(value, str):
        return _parse_string(value)
    try:
        parts = [float(c) for c in value]
    except (TypeError, ValueError):
        raise TypeError(f"{value!r} is not a color: expected a string or 3 or 4 numbers") from None
    if len(parts) not in (3, 4):
        raise ValueError(f"{value!r} is not a color: a tuple needs 3 or 4 components, got {len(parts)}")
    for c in parts:
        if not (math.isfinite(c) and 0.0 <= c <= 1.0):
            raise ValueError(f"{value!r} is not a color: components must be in 0..1, got {c!r}")
    if len(parts) == 3:
        parts.append(1.0)
    return tuple(parts)  # type: ignore[return-value]
