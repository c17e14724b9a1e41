"""Partial kite cuts on the inner side of a thick pen on a tight curve (issue 9).

Where the pen is wider than about the curve's radius of curvature, a
vertex's kite is not inside both chords' pieces and used to be left whole:
the side ran A -> V -> B, a spike r long on each side of the centre vertex,
crossing every other spike of the fan (at width 30 on the stroke sweep,
spikes were 147,000 of the exact pass's 271,000 row entries of the main
outlines).  kernels/stroke.py now cuts the kite's part inside both pieces
(_partial_cut), so the spike stops at the neighbouring chords' end lines.
The region must stay the union: the renders are held to the exact region
both ways (excess and shortfall), and the spikes must no longer reach V.
"""

from __future__ import annotations

import numpy as np
import pytest

import bezraster as br
import stroke_reference as ref
from bezraster.kernels.flatten import flatten_path_measured
from bezraster.stroke import outline_arrays, stroke_style
from test_stroke_properties import CURVE_MAX, H, W, cubic_path, render

pytestmark = pytest.mark.kernels

#: Cubics that turn tighter than the pens below somewhere (loops, near-cusps,
#: hairpins), inside the 96 x 96 canvas.
TIGHT = [((20.0, 70.0), [(70.0, 10.0), (10.0, 10.0), (60.0, 70.0)]),
         ((10.0, 50.0), [(90.0, 20.0), (90.0, 80.0), (10.0, 48.0)]),
         ((30.0, 80.0), [(60.0, 10.0), (40.0, 10.0), (70.0, 80.0)]),
         ((15.0, 20.0), [(80.0, 90.0), (85.0, 5.0), (20.0, 75.0)])]


#: Random cubics (seeded search, 40 draws) on which cutting the whole kite at
#: those vertices, without the proof's condition, loses up to 255/255 of a
#: pixel inside the stroke (checked under NUMBA_DISABLE_JIT with
#: _partial_cut replaced by the kite's point X).
WHOLE_KITE_HOLES = [([(28.7, 68.4), (26.1, 73.2), (14.8, 72.7), (22.5, 38.5)], 20.0),
                    ([(42.0, 60.5), (44.7, 54.6), (73.8, 65.2), (37.7, 44.1)], 12.0),
                    ([(67.7, 55.4), (79.7, 62.4), (48.0, 15.9), (47.1, 26.2)], 8.0),
                    ([(48.5, 69.7), (32.4, 68.4), (49.9, 21.3), (83.3, 40.5)], 20.0)]


@pytest.mark.parametrize("points, width", WHOLE_KITE_HOLES)
def test_no_hole_where_a_whole_kite_would_cut_one(points, width):
    path = cubic_path(points[0], points[1:])
    exact = ref.coverage(ref.curve_region(path.verbs, path.points, width, "round", "butt", 4.0),
                         W, H)
    got = render(path, width, join="round", cap="butt")
    assert (exact - got).max() * 255.0 <= CURVE_MAX


@pytest.mark.parametrize("width", [6.0, 17.0, 30.0])
@pytest.mark.parametrize("chain", TIGHT)
@pytest.mark.parametrize("cap", ["butt", "round"])
def test_partial_cuts_keep_the_union(chain, width, cap):
    path = cubic_path(*chain)
    exact = ref.coverage(ref.curve_region(path.verbs, path.points, width, "round", cap, 4.0), W, H)
    got = render(path, width, join="round", cap=cap)
    assert np.abs(got - exact).max() * 255.0 <= CURVE_MAX


def _spike_vertices(chain, width: float) -> tuple[int, int]:
    """(interior centre vertices the main contour passes through, interior centre vertices)."""
    path = cubic_path(*chain)
    verbs, points = np.array(path.verbs), np.array(path.points)
    style = stroke_style(width=width, join="round", cap="butt")
    verts, starts = outline_arrays(verbs, points, style, 0.01)
    centre = flatten_path_measured(verbs, points, 0.01, np.array([-1e30, -1e30, 1e30, 1e30]),
                                   True, np.zeros((0, 2)), False, 10**7)[0]
    inner = {tuple(p) for p in centre[1:-1].tolist()}
    main = verts[starts[0]:starts[1]].tolist()
    return sum(tuple(p) in inner for p in main), len(inner)


@pytest.mark.parametrize("chain", TIGHT)
def test_spikes_stop_short_of_the_centre_line(chain):
    through, interior = _spike_vertices(chain, 30.0)
    assert interior > 20
    assert through == 0
