"""Pixels filled throughout (kernels/resolve.py, its module notes): the bound
that spares a resolved pixel its sweep.

resolve._one_signed says a pixel's windings are all >= 1 (or all <= -1)
from its entering profile and the heights of its pieces alone; then its
area is 1 and accumulation is already right.  Checked three ways: on
random pixels against the windings themselves (sampled on a fine grid: a
bound that says yes where some stretch has a winding below 1 fails), with
a deliberately wrong bound (>= 0 instead of >= 1, made from the kernel's
own source) caught by the same check, and end to end on thick overlapping
same-direction quads (a wide pen's pieces, winding up to 4) against the
exact-area oracle.
"""

from __future__ import annotations

import inspect
import math
import textwrap

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster.kernels import resolve

from oracle import exact_coverage
from test_exact_overlaps import POLYGON_MAX, polygon_path

#: The plain Python function (NUMBA_DISABLE_JIT=1 leaves the kernel one).
_ONE_SIGNED = getattr(resolve._one_signed, "py_func", resolve._one_signed)

pytestmark = pytest.mark.kernels

GRID = 48  # samples a side: thin slivers may be missed, which only weakens the check


def _pixel(rng):
    """(colp, a, b, base, pb, fw) of a random pixel of column 0: a few
    pieces (x in [0, 1], 0 <= ya < yb <= 1, sign +-1) and an entering
    profile of a few steps."""
    k = int(rng.integers(0, 6))
    colp = np.empty((k, 5))
    for p in range(k):
        ya, yb = np.sort(rng.choice(np.linspace(0.0, 1.0, 9), 2, replace=False))
        colp[p] = rng.uniform(0, 1), ya, rng.uniform(0, 1), yb, rng.choice([-1.0, 1.0])
    sgn = rng.choice([-1.0, 1.0])
    base = sgn * float(rng.integers(0, 5))
    pb = int(rng.integers(0, 4))
    fw = np.zeros((9, 2 * k + pb + 8))
    fw[2, :pb] = np.sort(rng.choice(np.linspace(0.125, 1.0, 8), pb, replace=False))
    fw[3, :pb] = sgn * rng.integers(0, 5, pb)
    return colp, 0, k, base, pb, fw


def _windings(colp, a, b, base, pb, fw):
    """The winding at GRID x GRID sample points (in general position)."""
    s = (np.arange(GRID) + 0.4321) / GRID
    x, y = np.meshgrid(s, s)
    w = np.full(x.shape, base)
    for i in range(pb):
        w = np.where(y >= fw[2, i], fw[3, i], w)
    for p in range(a, b):
        xa, ya, xb, yb, sign = colp[p]
        xp = xa + (xb - xa) * (y - ya) / (yb - ya)
        w = w + sign * ((ya < y) & (y < yb) & (xp < x))
    return w


def _unsound(one_signed, seeds):
    """Seeds of pixels where one_signed says yes but the windings do not
    all have one sign and magnitude >= 1."""
    bad = []
    for seed in seeds:
        colp, a, b, base, pb, fw = _pixel(np.random.default_rng(seed))
        for sgn in (1.0, -1.0):
            if one_signed(colp, a, b, base, pb, fw.copy(), sgn):
                if not (sgn * _windings(colp, a, b, base, pb, fw) >= 1.0).all():
                    bad.append(seed)
    return bad


def _wrong_bound():
    """_one_signed with >= 0 for >= 1 (its three comparisons with the bound)."""
    src = textwrap.dedent(inspect.getsource(_ONE_SIGNED))
    src = src[src.index("def "):]
    for bound in ("least < 1.0", "least - 0.5 * m >= 1.0", "wl + low < 1.0"):
        assert bound in src
        src = src.replace(bound, bound.replace("1.0", "0.0"))
    scope = dict(vars(resolve))
    exec(src, scope)
    return scope["_one_signed"]


def test_the_bound_holds_on_random_pixels():
    seeds = range(3000)
    assert _unsound(_ONE_SIGNED, seeds) == []
    # And it says yes often enough to matter on these pixels.
    said = sum(_ONE_SIGNED(*_pixel(np.random.default_rng(s)), sg)
               for s in range(300) for sg in (1.0, -1.0))
    assert said >= 30


def test_a_wrong_bound_is_caught():
    assert len(_unsound(_wrong_bound(), range(3000))) >= 10


def test_known_pixels():
    one = _ONE_SIGNED
    fw = np.zeros((9, 16))
    down = np.array([[0.2, 0.0, 0.3, 1.0, -1.0]])  # a piece stepping the winding down
    assert one(down, 0, 1, 2.0, 0, fw, 1.0)  # windings 2 then 1
    assert not one(down, 0, 1, 1.0, 0, fw, 1.0)  # 1 then 0
    half = np.array([[0.2, 0.5, 0.3, 1.0, -1.0]])  # present in the lower half only
    fw[2, 0], fw[3, 0] = 0.5, 2.0  # the entering winding 1 above y = 0.5, 2 below
    assert one(half, 0, 1, 1.0, 1, fw, 1.0)
    fw[2, 0], fw[3, 0] = 0.25, 2.0  # the piece starts where the winding is 2 already
    assert one(half, 0, 1, 1.0, 1, fw, 1.0)
    assert not one(half, 0, 1, 0.0, 1, fw, 1.0)  # 0 on [0, 0.25)
    fw[2, 0], fw[3, 0] = 1.0, 0.0  # a step at the bottom edge: a stretch of no height
    assert one(np.empty((0, 5)), 0, 0, 3.0, 1, fw, 1.0)
    assert one(np.array([[0.5, 0.0, 0.5, 1.0, 1.0]]), 0, 1, -2.0, 0, fw, -1.0)


def _quads(chain, r):
    """A wide pen's pieces along a polyline: one rectangle per segment, all
    wound the same way (they overlap at every joint)."""
    quads = []
    for (x0, y0), (x1, y1) in zip(chain[:-1], chain[1:]):
        dx, dy = x1 - x0, y1 - y0
        n = math.hypot(dx, dy)
        if n < 1e-6:
            continue
        nx, ny = -dy / n * r, dx / n * r
        quads.append([(x0 + nx, y0 + ny), (x1 + nx, y1 + ny), (x1 - nx, y1 - ny),
                      (x0 - nx, y0 - ny)])
    return quads


@settings(max_examples=40, deadline=None)
@given(chain=st.lists(st.tuples(st.floats(2.0, 38.0), st.floats(2.0, 30.0)), min_size=3,
                      max_size=7),
       r=st.floats(0.3, 6.0), reverse=st.booleans())
def test_thick_same_direction_pieces_are_exact(chain, r, reverse):
    quads = _quads(chain, r)
    if reverse:
        quads = [q[::-1] for q in quads]
    if not quads:
        return
    path = polygon_path(quads)
    alpha = br.Canvas(40, 32).fill(path, (0, 0, 0, 1)).to_premultiplied()[..., 3]
    truth = exact_coverage(path.verbs, path.points, 40, 32, "nonzero")
    assert np.abs(alpha / 255.0 - truth).max() * 255.0 <= POLYGON_MAX
