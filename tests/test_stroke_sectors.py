"""The inner sectors of a thick pen on a tight turn (kernels/stroke.py, _inner_sector).

A sector is emitted less the parts its two chords' rectangles cover, so
that it stays clear of its vertex, where the chords' detours and the
neighbouring sectors meet: the exact pass (kernels/exact.py) then has
fewer overlapping chains to resolve.  The region drawn is the same; the
property tests (test_stroke_properties.py) hold it to the SVG definition.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely

import bezraster as br
from bezraster.stroke import outline_arrays, stroke_style

#: Open cubics whose curvature radius falls below the pen's (radius 3) at a
#: turn, and no cusp: the outline is one polygon, then the sectors.
TIGHT = [((0, 20), (30, 0), (30, 0), (0, 0)),
         ((0, 0), (40, 10), (40, 10), (0, 20))]


def _contours(points, width: float):
    path = br.Path().move_to(*points[0]).cubic_to(*points[1], *points[2], *points[3])
    style = stroke_style(width=width, join="round", cap="butt")
    verts, starts = outline_arrays(np.array(path.verbs), np.array(path.points), style, 0.01)
    bounds = zip(starts[:-1].tolist(), starts[1:].tolist())
    return [verts[a:b] for a, b in bounds if b - a >= 3]


@pytest.mark.parametrize("points", TIGHT)
def test_consecutive_inner_sectors_do_not_overlap(points):
    contours = _contours(points, 6.0)
    sectors = [shapely.Polygon(c) for c in contours[1:]]
    assert len(sectors) >= 3, "the case no longer makes inner sectors"
    for a, b in zip(sectors, sectors[1:]):
        assert a.is_valid and b.is_valid
        assert a.intersection(b).area <= 1e-9
