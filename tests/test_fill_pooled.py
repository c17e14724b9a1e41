"""The pooled fill pipeline (kernels/fill.py fill_pooled) against the one
that allocates every stage's arrays (fill_path: draw_polygons).

Canvas.fill (fill_checked) and Canvas.fill_many (fill_batch) flatten into
kept buffers, grow them when a path needs more, and composite the dense
sweep's spans as they are found; they must give fill_path's pixels to the
bit: the same vertices, cells, corrections and spans.  The cases reach
every branch: buffers grown (vertices, verbs, cells), contours dropped
wholly left of the canvas, sparse cells (the sorted sweep), bands, no
anti-aliasing, even-odd, translucent colours over a background.
"""

from __future__ import annotations

import numba
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster.canvas import _premultiplied
from bezraster.kernels.fill import FIRST_VERTICES, fill_path
from bezraster.path import Path
from bezraster.raster import MAX_COORDINATE

pytestmark = pytest.mark.kernels

SIZE = 64


def _reference(canvas, paths, colors, rules, antialias=True):
    """The pixels of filling each path with fill_path, in turn."""
    pixels = canvas._pixels.copy()
    for path, color, rule in zip(paths, colors, rules):
        bad, _ = fill_path(pixels, path.verbs, path.points, MAX_COORDINATE, 0.01,
                           rule == "evenodd", antialias, _premultiplied(color), np.zeros(0))
        assert bad < 0
    return pixels


def _check(paths, colors, rules, antialias=True, background=(0.2, 0.6, 0.9, 0.5),
           size=SIZE):
    base = br.Canvas(size, size, background)
    expected = _reference(base, paths, colors, rules, antialias)
    one = br.Canvas(size, size, background)
    for path, color, rule in zip(paths, colors, rules):
        one.fill(path, color, fill_rule=rule, antialias=antialias)
    many = br.Canvas(size, size, background)
    many.fill_many(paths, colors, rules, antialias=antialias)
    assert np.array_equal(one._pixels, expected)
    assert np.array_equal(many._pixels, expected)


def _circle(cx, cy, r, n=4):
    """A circle of n cubics, clockwise or not by the sign of r."""
    path = Path()
    k = 0.5522847498 * abs(r)
    s = 1.0 if r > 0 else -1.0
    r = abs(r)
    pts = [(cx + r, cy), (cx, cy + s * r), (cx - r, cy), (cx, cy - s * r)]
    path.move_to(*pts[0])
    for i in range(4):
        (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % 4]
        dx0, dy0 = -(y0 - cy) * s, (x0 - cx) * s
        dx1, dy1 = -(y1 - cy) * s, (x1 - cx) * s
        path.cubic_to(x0 + dx0 * k / r, y0 + dy0 * k / r, x1 - dx1 * k / r, y1 - dy1 * k / r,
                      x1, y1)
    path.close()
    return path


def test_buffers_grow_between_paths():
    """Small paths, then one of more vertices, verbs and cells than the first
    buffers hold, then small ones again (drawn with the grown buffers)."""
    small = _circle(10, 10, 5)
    wavy = Path()
    wavy.move_to(2, 2)
    for i in range(120):  # 120 quadratics: over 64 verbs and 256 vertices
        x = 2 + i * 0.5
        wavy.quad_to(x + 0.25, 2 + (8 if i % 2 else -8) + 30, x + 0.5, 32)
    wavy.line_to(62, 62).line_to(2, 62).close()
    paths = [small, wavy, _circle(40, 40, -12), small]
    colors = [(0.1, 0.2, 0.3, 1.0), (0.9, 0.1, 0.1, 0.6), (0.0, 0.5, 0.0, 0.8),
              (1.0, 1.0, 1.0, 0.3)]
    from bezraster.kernels.flatten import estimate_vertices
    assert estimate_vertices(wavy.verbs, wavy.points, 0.01) > FIRST_VERTICES
    for rule in ("nonzero", "evenodd"):
        _check(paths, colors, [rule] * 4)
    _check(paths, colors, ["nonzero"] * 4, antialias=False)


def test_sparse_cells_and_left_contours():
    """A long thin sliver (sparse cells: the sorted sweep), and a contour
    wholly left of the canvas beside one on it."""
    sliver = Path().move_to(1, 1).line_to(63, 62.5).line_to(63, 63).close()
    both = Path.from_arrays(np.concatenate([_circle(-30, 20, 6).verbs, _circle(20, 20, 8).verbs]),
                            np.concatenate([_circle(-30, 20, 6).points,
                                            _circle(20, 20, 8).points]))
    _check([sliver, both], [(0, 0, 0, 1.0), (0.5, 0.2, 0.7, 0.7)], ["nonzero", "evenodd"])


@pytest.mark.skipif(numba.core.config.DISABLE_JIT,
                    reason="over a million cells: minutes as plain Python")
def test_bands():
    """A path of over a million cells (kernels/bands.py draws it in bands)."""
    rng = np.random.default_rng(3)
    scribble = Path().move_to(0, 0)
    for x, y in rng.uniform(0, 1200, (1500, 2)):
        scribble.line_to(x, y)
    scribble.close()
    _check([scribble], [(0.3, 0.3, 0.3, 0.9)], ["evenodd"], size=1200, background="white")


coord = st.floats(-12, SIZE + 12, allow_nan=False)


@st.composite
def curved_paths(draw):
    path = Path()
    for _ in range(draw(st.integers(1, 3))):
        path.move_to(draw(coord), draw(coord))
        for _ in range(draw(st.integers(2, 6))):
            kind = draw(st.sampled_from(["line", "quad", "cubic"]))
            n = {"line": 2, "quad": 4, "cubic": 6}[kind]
            getattr(path, f"{kind}_to")(*(draw(coord) for _ in range(n)))
        path.close()
    return path


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(curved_paths(), st.tuples(st.floats(0, 1), st.floats(0, 1),
                                                    st.floats(0, 1), st.floats(0, 1)),
                          st.sampled_from(["nonzero", "evenodd"])), min_size=1, max_size=5),
       st.booleans())
def test_random_paths_match(items, antialias):
    paths, colors, rules = zip(*items)
    _check(list(paths), list(colors), list(rules), antialias=antialias)
