"""Computed values along the rendered tree: inheritance, em, %, currentColor.

A ``Style`` is one element's view of the properties: its declared values
(css.py), else its parent's computed value for inherited properties (and
for ``inherit``), else the initial value.  Lengths in em and ex are made
absolute on the element that declares them, so they inherit as px, as CSS
computes them; percentages stay percentages and are resolved against the
viewport of the element that uses them.  ``currentColor`` is resolved where
it is used, from that element's ``color`` (CSS Color 4: it inherits as the
keyword).
"""

from __future__ import annotations

from xml.etree import ElementTree as ET

from .colors import CURRENT
from .units import DEFAULT_FONT_SIZE, FONT_RELATIVE, Length, Viewport, font_size_px, \
    parse_length, to_px
from .values import GEOMETRY, INHERIT, INITIAL, PROPERTIES, UNSET, Paint

_MISSING = object()


class Style:
    """The computed properties of one element in one place of the rendered tree."""

    __slots__ = ("parent", "declared", "viewport", "font_px", "_computed")

    def __init__(self, parent: "Style | None", declared: dict, viewport: Viewport | None = None):
        self.parent = parent
        self.declared = declared
        self.viewport = viewport if viewport is not None else parent.viewport
        self._computed: dict = {}
        parent_font = parent.font_px if parent is not None else DEFAULT_FONT_SIZE
        font = declared.get("font-size", _MISSING)
        if font is _MISSING or font in (INHERIT, UNSET):
            self.font_px = parent_font
        elif font == INITIAL:
            self.font_px = DEFAULT_FONT_SIZE
        else:
            self.font_px = font_size_px(font, parent_font)

    def child(self, declared: dict, viewport: Viewport | None = None) -> "Style":
        return Style(self, declared, viewport)

    def __getitem__(self, name: str):
        try:
            return self._computed[name]
        except KeyError:
            value = self._computed[name] = self._compute(name)
            return value

    def _compute(self, name: str):
        prop = PROPERTIES[name]
        value = self.declared.get(name, _MISSING)
        if value is _MISSING or value == UNSET:
            value = INHERIT if prop.inherited else INITIAL
        if value == INHERIT:
            return self.parent[name] if self.parent is not None else prop.initial
        if value == INITIAL:
            return prop.initial
        return self._absolute(value)

    def _absolute(self, value):
        """em and ex made px on this element (the computed value)."""
        if isinstance(value, Length) and value.unit in FONT_RELATIVE:
            return Length(to_px(value, self.font_px), "px")
        if isinstance(value, tuple) and value and isinstance(value[0], Length):
            return tuple(self._absolute(v) for v in value)
        return value

    # ------------------------------------------------------------ resolved values

    def px(self, name: str, axis: str = "d") -> float:
        """A length property in px (user units)."""
        return to_px(self[name], self.font_px, self.viewport, axis)

    def color(self):
        """The used value of ``color``."""
        value = self["color"]
        if value == CURRENT:  # color: currentColor is the parent's color
            return self.parent.color() if self.parent is not None else (0.0, 0.0, 0.0, 1.0)
        return value

    def resolve_color(self, value):
        return self.color() if value == CURRENT else value

    def paint(self, name: str) -> Paint:
        """fill or stroke, currentColor resolved."""
        value = self[name]
        if value.kind == "color" and value.color == CURRENT:
            return Paint("color", self.color())
        if value.fallback is not None and value.fallback.color == CURRENT:
            return value._replace(fallback=Paint("color", self.color()))
        return value

    def hidden(self) -> bool:
        return self["visibility"] != "visible"

    def geometry(self, el: ET.Element, tag: str, name: str, axis: str,
                 default: float | None = 0.0) -> float | None:
        """A geometry attribute in px: for the elements where SVG 2 makes it a
        property (rect x, circle r, ...) CSS may set it; elsewhere the
        attribute.  ``default`` when absent, invalid or "auto"."""
        if name in GEOMETRY.get(tag, ()):
            value = self[name]
        else:
            value = parse_length(el.get(name))
        if value is None or value == "auto":
            return default
        return to_px(value, self.font_px, self.viewport, axis, default)

    def attribute_px(self, el: ET.Element, name: str, axis: str,
                     default: float | None = 0.0) -> float | None:
        """A length attribute that no CSS sets (x1 of a line, refX, ...)."""
        return to_px(parse_length(el.get(name)), self.font_px, self.viewport, axis, default)
