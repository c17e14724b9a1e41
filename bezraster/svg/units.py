"""SVG lengths in px: absolute units, font-relative units and percentages.

CSS units at 96 px per inch (px, in, cm, mm, Q, pt, pc); ``em`` is the
element's font size (for ``font-size`` itself, the parent's), 16 px unless
the document says otherwise, and ``ex`` half an em (CSS's fallback for a
font without an x-height: bezraster draws no text from SVG, so there is no
font to ask).  A percentage is of the nearest viewport (SVG 2, "Units"):
of its width for horizontal lengths (x, cx, width, rx of a rect, ...), of
its height for vertical ones, and of the normalized diagonal
sqrt((w^2 + h^2) / 2) for the others (r, stroke-width, dashes).

Lengths are parsed once (``parse_length``, into a ``Length``) and resolved
where they are used (``to_px``), since the same value means different
pixels on elements with other font sizes or viewports.  A property's value
in em is resolved on the element that declares it (``Style``, in
style.py), so that it inherits as an absolute length, as CSS computes it.
"""

from __future__ import annotations

import math
import re
from typing import NamedTuple

#: Absolute length units in px (CSS: 96 px per inch).
UNITS = {"": 1.0, "px": 1.0, "in": 96.0, "cm": 96.0 / 2.54, "mm": 96.0 / 25.4,
         "q": 96.0 / 101.6, "pt": 4.0 / 3.0, "pc": 16.0}
FONT_RELATIVE = {"em": 1.0, "ex": 0.5}
#: The initial font size (CSS "medium").
DEFAULT_FONT_SIZE = 16.0
#: CSS absolute font-size keywords at a 16 px medium (CSS Fonts 4, 2.5).
FONT_KEYWORDS = {"xx-small": 9.0, "x-small": 10.0, "small": 13.0, "medium": 16.0,
                 "large": 18.0, "x-large": 24.0, "xx-large": 32.0, "xxx-large": 48.0}
#: CSS's relative keywords: a step of 1.2 (as browsers do between keywords).
FONT_STEPS = {"larger": 1.2, "smaller": 1.0 / 1.2}

NUMBER = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_LENGTH = re.compile(rf"^[ \t\r\n\f]*({NUMBER})([a-zA-Z]*|%)[ \t\r\n\f]*$")


class Length(NamedTuple):
    """A number and its unit ("" for a plain number, "%" for a percentage)."""
    value: float
    unit: str


class Viewport(NamedTuple):
    """The width and height percentages are of, in user units."""
    width: float
    height: float

    @property
    def diagonal(self) -> float:
        return math.sqrt((self.width ** 2 + self.height ** 2) / 2.0)

    def of(self, axis: str) -> float:
        return self.width if axis == "x" else self.height if axis == "y" else self.diagonal


def parse_length(text, percent: bool = True) -> Length | None:
    """A length attribute or property value; None when it is not one."""
    if text is None:
        return None
    m = _LENGTH.match(str(text))
    if not m:
        return None
    value, unit = float(m.group(1)), m.group(2).lower()
    if not math.isfinite(value) or (unit == "%" and not percent):
        return None
    if unit not in UNITS and unit not in FONT_RELATIVE and unit != "%":
        return None
    return Length(value, unit)


_LIST_ITEM = re.compile(rf"[ \t\r\n\f]*({NUMBER})[ \t\r\n\f]*,?")


def parse_numbers(text: str) -> tuple[list[float], bool]:
    """(the numbers of a list such as a polyline's points, "1,2 3-4", up to
    the first thing that is not one; whether the whole text was read)."""
    text = text or ""
    out, pos, end = [], 0, len(text.rstrip(" \t\r\n\f"))
    while pos < end:
        m = _LIST_ITEM.match(text, pos)
        if not m:
            return out, False
        out.append(float(m.group(1)))
        pos = m.end()
    return out, True


def to_px(length: Length | None, font_px: float, viewport: Viewport | None = None,
          axis: str = "d", default: float | None = 0.0) -> float | None:
    """A Length in px (user units): em and ex of ``font_px``, percentages
    of ``viewport`` along ``axis`` ("x", "y", or "d" for the diagonal);
    ``default`` when there is no length (or a percentage without viewport)."""
    if length is None:
        return default
    value, unit = length
    if unit == "%":
        return default if viewport is None else value / 100.0 * viewport.of(axis)
    if unit in FONT_RELATIVE:
        return value * FONT_RELATIVE[unit] * font_px
    return value * UNITS[unit]


def length_px(text, font_px: float = DEFAULT_FONT_SIZE, viewport: Viewport | None = None,
              axis: str = "d", default: float | None = None) -> float | None:
    """A length given as text (or a number) in px; ``default`` if it is none."""
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        return float(text)
    return to_px(parse_length(text), font_px, viewport, axis, default)


def font_size_px(value, parent_px: float) -> float | None:
    """A ``font-size`` value in px, relative sizes (em, ex, %, larger,
    smaller) against the parent's; None if it is not a font size."""
    text = str(value).strip().lower()
    if text in FONT_KEYWORDS:
        return FONT_KEYWORDS[text]
    if text in FONT_STEPS:
        return parent_px * FONT_STEPS[text]
    length = parse_length(text)
    if length is None or length.value < 0:
        return None
    if length.unit == "%":
        return length.value / 100.0 * parent_px
    return to_px(length, parent_px)
