"""A pen so wide that one chord's piece holds the whole canvas (kernels/outline.py,
covering_piece): the stroke is then drawn as the canvas's box.  Checked
against the fill of the stroke's own outline (Path.stroked, which knows
nothing of the canvas), and for the cost on the input that found it."""

from __future__ import annotations

import math
import time

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster.kernels.outline import covering_piece
from bezraster.kernels.stroke import CAP_BUTT, CAP_ROUND, JOIN_MITER, JOIN_ROUND

W, H = 48, 40
CORNERS = np.array([(-2.0, -2.0), (W + 2.0, -2.0), (W + 2.0, H + 2.0), (-2.0, H + 2.0)])
NO_TANGENTS = np.zeros((0, 4))


def alpha(canvas) -> np.ndarray:
    return canvas.to_array()[..., 3].astype(int)


def holds(points, r, tangent=NO_TANGENTS) -> bool:
    verts = np.asarray(points, dtype=np.float64)
    return bool(covering_piece(verts, tangent, np.array([0]), np.array([len(verts)]), r,
                               JOIN_MITER, CAP_BUTT, CORNERS))


def test_a_chord_holds_the_canvas_only_when_its_rectangle_does():
    line = [(-100.0, 20.0), (150.0, 20.0)]
    # The grown canvas reaches 22 px above and below y = 20, and x from -2 to 50.
    assert holds(line, 22.0)
    assert not holds(line, 21.9)
    assert not holds([(-1.0, 20.0), (150.0, 20.0)], 30.0)      # starts inside the canvas
    assert not holds([(-100.0, 20.0), (49.0, 20.0)], 30.0)     # ends inside it
    assert not holds([(-100.0, 20.0), (-100.0, 20.0)], 1e9)    # no length
    assert not holds([(-100.0, 20.0), (150.0, 20.0)], float("nan"))


def test_a_curve_ends_true_normal_cuts_the_piece():
    """Where the chord ends a curve whose tangent there is turned, the
    half-plane behind that normal is not part of the piece: near the canvas,
    it takes part of the canvas out of the piece."""
    def tangents(at, degrees):
        out = np.zeros((2, 4))
        a = math.radians(degrees)
        out[1 if at == "end" else 0, 0 if at == "end" else 2] = math.cos(a)
        out[1 if at == "end" else 0, 1 if at == "end" else 3] = math.sin(a)
        return out
    ends_near = [(-100.0, 20.0), (60.0, 20.0)]
    assert holds(ends_near, 1000.0)
    assert holds(ends_near, 1000.0, tangents("end", 0.0))    # the rectangle's own end edge
    assert not holds(ends_near, 1000.0, tangents("end", 80.0))
    assert not holds(ends_near, 1000.0, tangents("end", -80.0))
    starts_near = [(-10.0, 20.0), (200.0, 20.0)]
    assert holds(starts_near, 1000.0, tangents("start", 0.0))
    assert not holds(starts_near, 1000.0, tangents("start", 80.0))
    # Far from the canvas the same turn leaves it on the kept side.
    assert holds([(-100.0, 20.0), (400.0, 20.0)], 50.0, tangents("end", 60.0))


def test_with_round_joins_and_caps_a_vertex_disk_holds_the_canvas():
    """Round joins and caps: the stroke is the points within r of the path."""
    def disk(point, r, join=JOIN_ROUND, cap=CAP_ROUND):
        verts = np.array([point, (point[0] - 0.001, point[1] - 0.001)])  # away from the canvas
        return bool(covering_piece(verts, NO_TANGENTS, np.array([0]), np.array([2]), r, join,
                                   cap, CORNERS))
    reach = math.hypot(W + 4.0, H + 4.0)        # from a grown corner to the opposite one
    assert disk((-2.0, -2.0), reach + 1e-9)
    assert not disk((-2.0, -2.0), reach - 1e-6)
    assert not disk((-2.0, -2.0), reach + 1.0, JOIN_MITER)  # a butt or square end is no disk
    assert not disk((-2.0, -2.0), reach + 1.0, JOIN_ROUND, CAP_BUTT)
    assert disk((24.0, 20.0), 40.0)


segment = st.tuples(st.floats(-400, 450), st.floats(-400, 450))


@settings(max_examples=60, deadline=None)
@given(points=st.lists(segment, min_size=2, max_size=5), width=st.floats(60.0, 1500.0),
       join=st.sampled_from(["miter", "round", "bevel"]),
       cap=st.sampled_from(["butt", "round", "square"]), closed=st.booleans(),
       curve=st.booleans(), dash=st.one_of(st.none(), st.tuples(st.floats(20, 400),
                                                                 st.floats(1, 100))))
def test_a_wide_pen_is_the_fill_of_its_outline(points, width, join, cap, closed, curve, dash):
    """Wide pens over long segments (the canvas often wholly inside one piece,
    sometimes just not): the stroke equals the nonzero fill of Path.stroked."""
    path = br.Path().move_to(*points[0])
    for a, b in zip(points, points[1:]):
        if curve:
            path.cubic_to(a[0] + 0.3 * (b[0] - a[0]), a[1] - 40.0,
                          a[0] + 0.7 * (b[0] - a[0]), b[1] + 40.0, *b)
        else:
            path.line_to(*b)
    if closed:
        path.close()
    style = dict(width=width, join=join, cap=cap)
    if dash and not curve:
        # (On curves the canvas places dashes by the arc length of pieces it
        # culls, Path.stroked by flattened length: 1 px gaps after 500 px of
        # curve sit up to 0.1 px apart at tolerance 0.01, none at 0.001.)
        style["dash"] = list(dash)
    canvas = br.Canvas(W, H)
    canvas.stroke(path, "black", **style)
    expected = br.Canvas(W, H)
    expected.fill(path.stroked(**style), "black")
    assert np.abs(alpha(canvas) - alpha(expected)).max() <= 1


def test_a_pen_of_5e10_along_a_curve_reaching_1e9_px_away_is_quick():
    """Found by tests/bounded_fuzz.py (huge_strokes, random run): 250,000
    pieces each over the whole canvas, 8 s of CPU before covering_piece."""
    path = (br.Path().move_to(0.0, 3.151488750733197)
            .cubic_to(523815858.10109216, 907005936.3009104, 925230459.5331705,
                      607814272.797037, 925230460.9151406, 607814280.7081195)
            .cubic_to(523815858.10109216, 907005936.3009104, 925230459.5331705,
                      607814272.797037, 0.0, 0.0)
            .cubic_to(-0.5, -15.472220237669124, 5.138533688507007, 0.25,
                      -19.0, 39.750376865255326))
    turn, scale = 0.25, 1.0
    c, s = math.cos(turn) * scale, math.sin(turn) * scale
    canvas = br.Canvas(W, H)
    canvas.stroke(br.Path.circle(5, 5, 3), "black", width=3)  # kernels loaded
    t0 = time.process_time()
    canvas = br.Canvas(W, H)
    canvas.stroke(path, "black", width=50964945904.65736, join="round", cap="round",
                  transform=(c, s, -s, c, W / 2, H / 2))
    spent = time.process_time() - t0
    assert np.all(alpha(canvas) == 255)
    assert spent < 1.0, f"{spent:.2f} s of CPU"
