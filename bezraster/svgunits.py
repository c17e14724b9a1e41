"""SVG lengths in px: absolute units, and the font-relative em and ex.

CSS units at 96 px per inch (px, in, cm, mm, pt, pc); ``em`` is the
element's font size (for ``font-size`` itself, the parent's), 16 px unless
the document says otherwise, and ``ex`` half an em (CSS's fallback for a
font without an x-height: bezraster draws no text from SVG, so there is no
font to ask).

svgelements keeps em and ex as unresolved Length objects, which once
reached the drawing code (``<use x="1em">`` raised a TypeError), and it
misreads "2ex" inside a transform as the number 2.  So they are resolved
in two places:

- ``resolve_font_units``, on the XML tree before svgelements reads it:
  every element's ``font-size`` becomes px (nested relative sizes
  multiply), and em and ex in ``<use>`` positions and in ``transform``
  attributes (which svgelements turns into matrices) become px;
- ``length_px``, where svg.py reads a shape's lengths (geometry, stroke
  width, dashes) from svgelements: em and ex against the element's font
  size, which svgelements inherits (through ``<use>`` too) and which is px
  by then.

Font sizes from CSS style sheets are honoured by svgelements' cascade, but
a relative one there (``font-size: 2em`` in a ``<style>``) is taken
relative to the default 16 px, not to the parent element's.
"""

from __future__ import annotations

import math
import re
from xml.etree import ElementTree as ET

#: Absolute length units in px (CSS: 96 px per inch).
UNITS = {"": 1.0, "px": 1.0, "in": 96.0, "cm": 96.0 / 2.54, "mm": 96.0 / 25.4,
         "q": 96.0 / 101.6, "pt": 4.0 / 3.0, "pc": 16.0}
#: The initial font size (CSS "medium").
DEFAULT_FONT_SIZE = 16.0
#: CSS absolute font-size keywords at a 16 px medium (CSS Fonts 4, 2.5).
FONT_KEYWORDS = {"xx-small": 9.0, "x-small": 10.0, "small": 13.0, "medium": 16.0,
                 "large": 18.0, "x-large": 24.0, "xx-large": 32.0, "xxx-large": 48.0}
#: CSS's relative keywords: a step of 1.2 (as browsers do between keywords).
FONT_STEPS = {"larger": 1.2, "smaller": 1.0 / 1.2}

_NUMBER = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_LENGTH = re.compile(rf"^\s*({_NUMBER})\s*([a-zA-Z%]*)\s*$")
_FONT_RELATIVE = re.compile(rf"({_NUMBER})(em|ex)\b", re.IGNORECASE)
#: Attributes svgelements turns into matrices, where em and ex are resolved first.
_USE_POSITION = ("x", "y", "width", "height")


def length_px(value, font_px: float = DEFAULT_FONT_SIZE, percent_of: float | None = None):
    """A length (a number, a string such as "2.5mm", or an svgelements
    Length) in px; None when it is not a length (or a percentage without
    ``percent_of``)."""
    if value is None or isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return float(value)
    m = _LENGTH.match(str(value))
    if not m:
        return None
    amount, unit = float(m.group(1)), m.group(2).lower()
    if unit == "em":
        return amount * font_px
    if unit == "ex":
        return amount * font_px / 2.0
    if unit == "%":
        return None if percent_of is None else amount / 100.0 * percent_of
    scale = UNITS.get(unit)
    return None if scale is None else amount * scale


def font_size_px(value, parent_px: float) -> float:
    """A ``font-size`` value in px; relative sizes (em, ex, %, larger,
    smaller) against the parent's; what is not a size inherits."""
    if value is None:
        return parent_px
    text = str(value).strip().lower()
    if text in FONT_KEYWORDS:
        return FONT_KEYWORDS[text]
    if text in FONT_STEPS:
        return parent_px * FONT_STEPS[text]
    px = length_px(text, parent_px, percent_of=parent_px)
    return px if px is not None and math.isfinite(px) and px >= 0 else parent_px


def resolve_font_units(root: ET.Element) -> None:
    """Rewrite the tree so that svgelements meets no font size other than
    px, and no em or ex where it builds matrices (see the module docstring)."""
    stack = [(root, DEFAULT_FONT_SIZE)]
    while stack:
        el, parent_px = stack.pop()
        font = _own_font_size(el)
        px = font_size_px(font, parent_px)
        if font is not None:
            _set_property(el, "font-size", f"{_short(px)}px")
        if el.tag.rpartition("}")[2] == "use":
            for key in _USE_POSITION:
                if key in el.attrib:
                    el.attrib[key] = _in_px(el.attrib[key], px)
        if "transform" in el.attrib:
            el.attrib["transform"] = _in_px(el.attrib["transform"], px)
        stack.extend((child, px) for child in el)


def _own_font_size(el: ET.Element) -> str | None:
    """The element's own font-size (a style declaration wins over the attribute)."""
    value = el.get("font-size")
    for decl in (el.get("style") or "").split(";"):
        key, colon, v = decl.partition(":")
        if colon and key.strip() == "font-size":
            value = v.strip()
    return value


def _set_property(el: ET.Element, key: str, value: str) -> None:
    el.attrib[key] = value
    style = el.get("style")
    if style and key in style:
        decls = [d for d in style.split(";") if d.partition(":")[0].strip() != key]
        el.attrib["style"] = ";".join(decls)


def _in_px(text: str, font_px: float) -> str:
    """em and ex numbers in ``text`` as px numbers ("translate(1em, 2ex)" at
    16 px -> "translate(16, 16)")."""
    return _FONT_RELATIVE.sub(lambda m: _short(length_px(m.group(0), font_px)), text)


def _short(v: float) -> str:
    return repr(float(v))
