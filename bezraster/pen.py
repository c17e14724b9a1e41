"""A fontTools pen that draws glyph outlines into a ``Path``.

``glyph.draw(PathPen(glyph_set))`` records the outline.  The pen protocol's
moveTo/lineTo/curveTo/qCurveTo/closePath/endPath/addComponent come from
fontTools' ``BasePen``, which also does the decompositions a pen would get
wrong on its own:

* ``qCurveTo`` with several off-curve points (TrueType's implied on-curve
  points halfway between consecutive off-curve points) becomes a chain of
  quadratics, and a contour with no on-curve point at all is handled;
* ``curveTo`` with more than two off-curve points (a "super bezier") is
  split into cubics;
* components are drawn from ``glyph_set`` through their transformation.

So only the one-segment primitives are implemented here.  Font outlines are
y-up in font units; pass ``transform`` (an SVG-order matrix, e.g.
``(s, 0, 0, -s, x, y)``) to land in y-down device space directly.
"""

from __future__ import annotations

from fontTools.pens.basePen import BasePen

from .path import Path
from .transforms import check_matrix


class PathPen(BasePen):
    """Pen drawing into ``self.path`` (a new Path, or the one passed in)."""

    def __init__(self, glyph_set=None, transform=None, path: Path | None = None):
        super().__init__(glyph_set)
        self.path = Path() if path is None else path
        self._matrix = None if transform is None else check_matrix("PathPen", transform)

    def _map(self, pt) -> tuple[float, float]:
        x, y = pt
        if self._matrix is None:
            return x, y
        a, b, c, d, e, f = self._matrix
        return a * x + c * y + e, b * x + d * y + f

    def _moveTo(self, pt):
        self.path.move_to(*self._map(pt))

    def _lineTo(self, pt):
        self.path.line_to(*self._map(pt))

    def _qCurveToOne(self, pt1, pt2):
        self.path.quad_to(*self._map(pt1), *self._map(pt2))

    def _curveToOne(self, pt1, pt2, pt3):
        self.path.cubic_to(*self._map(pt1), *self._map(pt2), *self._map(pt3))

    def _closePath(self):
        self.path.close()

    def _endPath(self):
        pass  # an open contour just ends; the next moveTo starts another


def glyph_path(glyph_set, name: str, transform=None) -> Path:
    """The outline of glyph ``name`` of ``glyph_set`` (e.g. ``TTFont.getGlyphSet()``)."""
    pen = PathPen(glyph_set, transform)
    glyph_set[name].draw(pen)
    return pen.path
