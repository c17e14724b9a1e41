"""Shapes' outlines in user space, with SVG 2's rules for their attributes.

- rect: ``width`` or ``height`` missing, zero or negative: not rendered;
  ``rx``/``ry``: a missing (or negative, which is invalid) one takes the
  other's value, both missing are 0, each is clamped to half the side.
- circle: ``r`` zero or negative: not rendered.
- ellipse: a missing ``rx``/``ry`` takes the other's value (SVG 2's auto);
  zero or negative: not rendered.
- polyline/polygon: drawn up to the first error in ``points`` (an odd
  coordinate is dropped).
- path: data parsed once per element, however often ``use`` draws it, by
  bezraster's own parser (which agrees with Skia's); an error draws the
  path up to it and is reported.

Rects and ellipses follow SVG 2's equivalent paths (they start at their
rightmost top point and run clockwise on screen, which is where dashes
start), each quarter ellipse one cubic.
"""

from __future__ import annotations

from xml.etree import ElementTree as ET

from ..path import LINE, MOVE, Path, parse_svg_path
from .basic_shapes import rounded_rect
from .report import Report
from .style import Style
from .units import parse_numbers

SHAPES = {"path", "rect", "circle", "ellipse", "line", "polyline", "polygon"}
MARKABLE = {"path", "line", "polyline", "polygon"}


class Geometry:
    """Shape outlines of one document, path data parsed once per element."""

    def __init__(self, report: Report):
        self.report = report
        self._paths: dict[int, tuple[Path, list[int]]] = {}

    def path(self, el: ET.Element, tag: str, style: Style) -> Path | None:
        """The element's outline; None when it is not rendered."""
        if tag == "path":
            return self.path_data(el)[0]
        if tag == "rect":
            return _rect(style, el)
        if tag == "circle":
            r = style.geometry(el, tag, "r", "d")
            if r <= 0:
                return None
            return Path.circle(style.geometry(el, tag, "cx", "x"), style.geometry(el, tag, "cy", "y"), r)
        if tag == "ellipse":
            return _ellipse(style, el)
        if tag == "line":
            x1, y1, x2, y2 = (style.attribute_px(el, k, k[0]) for k in ("x1", "y1", "x2", "y2"))
            return Path().move_to(x1, y1).line_to(x2, y2)
        if tag in ("polyline", "polygon"):
            return self.points(el, tag == "polygon")[0]
        return None

    def path_data(self, el: ET.Element) -> tuple[Path, list[int]]:
        """(outline, verbs after each command) of a <path>."""
        key = id(el)
        if key not in self._paths:
            d, ends = el.get("d") or "", []
            try:
                path = parse_svg_path(d, command_ends=ends)
            except ValueError:
                self.report.add("invalid path data (drawn up to the error)")
                path = parse_svg_path(d, strict=False, command_ends=ends)
            self._paths[key] = (path, ends)
        return self._paths[key]

    def points(self, el: ET.Element, closed: bool) -> tuple[Path, list[int]]:
        """(outline, command ends) of a polyline or polygon."""
        values, whole = parse_numbers(el.get("points"))
        if not whole or len(values) % 2:
            self.report.add("an error in points (drawn up to it)")
            values = values[:len(values) // 2 * 2]
        path, ends = Path(), []
        for i in range(0, len(values), 2):
            (path.line_to if i else path.move_to)(values[i], values[i + 1])
            ends.append(len(path.verbs))
        if closed and len(values) >= 4:
            path.close()
            ends.append(len(path.verbs))
        return path, ends


def command_ends(path: Path) -> list[int]:
    """Each verb its own command (a line's path)."""
    return list(range(1, len(path.verbs) + 1))


def _rect(style: Style, el: ET.Element) -> Path | None:
    x, y = style.geometry(el, "rect", "x", "x"), style.geometry(el, "rect", "y", "y")
    w, h = style.geometry(el, "rect", "width", "x"), style.geometry(el, "rect", "height", "y")
    if w <= 0 or h <= 0:
        return None
    rx = style.geometry(el, "rect", "rx", "x", None)
    ry = style.geometry(el, "rect", "ry", "y", None)
    rx = None if rx is not None and rx < 0 else rx  # negative: invalid, so auto
    ry = None if ry is not None and ry < 0 else ry
    rx, ry = (rx if rx is not None else ry or 0.0), (ry if ry is not None else rx or 0.0)
    return rounded_rect(x, y, w, h, min(rx, w / 2), min(ry, h / 2))


def _ellipse(style: Style, el: ET.Element) -> Path | None:
    rx = style.geometry(el, "ellipse", "rx", "x", None)
    ry = style.geometry(el, "ellipse", "ry", "y", None)
    rx, ry = (rx if rx is not None else ry), (ry if ry is not None else rx)
    if rx is None or ry is None or rx <= 0 or ry <= 0:
        return None
    return Path.ellipse(style.geometry(el, "ellipse", "cx", "x"),
                        style.geometry(el, "ellipse", "cy", "y"), rx, ry)


__all__ = ["Geometry", "LINE", "MARKABLE", "MOVE", "SHAPES", "command_ends", "rounded_rect"]
