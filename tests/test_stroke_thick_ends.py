"""Open curve ends of thick pens (issue 9): nothing of the stroke's region is missing.

At an open end the stroker turns the pen from the last chord's normal to the
curve's true end normal; when that turn's outer side is drawn as a miter tip
(within the tolerance of its arc), the tip stood for the offset corner B and
a butt or round cap's edge started from the tip instead: a straight edge
across the whole pen that cut off a triangle r wide and r tan(turn / 2) deep.
Inside a thick stroke that is a crack (a width-629 stroke under a skew: 18
pixels up to 95/255 short), at a butt end a tilted end edge.  The property
compares only the ink that is missing against the exact region
(tests/stroke_reference.py): the excess a thick pen still leaves beyond an
end where it is wider than the curve's radius of curvature is
test_stroke_properties' known miss.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely.affinity
from hypothesis import example, given
from hypothesis import strategies as st

import bezraster as br
import stroke_reference as ref
from test_stroke_properties import CURVE_MAX, H, JOINS, SETTINGS, W, cubic_chains, cubic_path, render

pytestmark = pytest.mark.kernels


def missing(alpha: np.ndarray, exact: np.ndarray) -> float:
    """The largest shortfall of coverage in a pixel, in 1/255."""
    return float((exact - alpha).max() * 255.0)


@SETTINGS
@given(chain=cubic_chains(), width=st.floats(1.5, 300.0), join=st.sampled_from(JOINS),
       cap=st.sampled_from(("butt", "round", "square")))
@example(chain=((20.0, 70.0), [(70.0, 10.0), (10.0, 10.0), (60.0, 70.0)]), width=120.0,
         join="round", cap="butt")
def test_thick_pens_at_open_ends_miss_nothing_of_the_region(chain, width, join, cap):
    path = cubic_path(*chain)
    region = ref.curve_region(path.verbs, path.points, width, join, cap, 4.0)
    exact = ref.coverage(region, W, H)
    assert missing(render(path, width, join=join, cap=cap), exact) <= CURVE_MAX


#: The crack found among 300 random transformed strokes (session 9): a
#: skewed chain of three cubics at width 629, round joins, butt caps.
CRACK_POINTS = [(-162.41141730511816, 240.32864253189973), (-138.8834654454219, 254.58931101736692),
                (-235.8764707599458, 222.16466396636704), (-259.23335032900064, 236.56707870581124),
                (-176.03986023585563, 13.699362906200776), (-221.23851835846435, 33.642013256759014),
                (-193.07027679183415, -56.1544522771828), (-248.90618892788711, 25.47142207341439),
                (-162.88207800073513, 139.45870314716223), (-94.12019173797322, 149.36907293053184)]
CRACK_TRANSFORM = (-0.6291980549801391, -0.17710779615223968, 0.6732489862708676,
                   -0.6291980549801391, 11.674342286703702, 10.27469868908411)


def test_no_crack_inside_a_wide_skewed_stroke():
    path = cubic_path(CRACK_POINTS[0], CRACK_POINTS[1:])
    width, cw, ch = 629.4097395969908, 48, 40
    canvas = br.Canvas(cw, ch).stroke(path, (0.0, 0.0, 0.0, 1.0), width=width, join="round",
                                      cap="butt", transform=CRACK_TRANSFORM)
    alpha = canvas.to_premultiplied()[..., 3] / 255.0
    a, b, c, d, e, f = CRACK_TRANSFORM
    region = shapely.affinity.affine_transform(
        ref.curve_region(path.verbs, path.points, width, "round", "butt", 4.0), [a, c, b, d, e, f])
    exact = ref.coverage(region, cw, ch)
    assert np.abs(alpha - exact).max() * 255.0 <= CURVE_MAX
