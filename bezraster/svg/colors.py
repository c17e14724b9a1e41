"""CSS colours in SVG: bezraster.color's parser and policy, plus currentColor.

SVG reads colour strings exactly as Canvas and scenes do (bezraster.color:
CSS Color 4 syntax through tinycss2, out-of-range values clamped as CSS
does), so one string draws one colour everywhere.  The one thing only SVG
has is ``currentColor``, which the cascade resolves on the element that
uses it.
"""

from __future__ import annotations

from ..color import css_color as _css_color

#: The value of ``currentColor`` (resolved on the element that uses it).
CURRENT = "currentColor"


def css_color(text: str):
    """(r, g, b, a) floats in 0..1, CURRENT, or None when ``text`` is not a colour."""
    color = _css_color(text)
    return CURRENT if color == "currentcolor" else color
