"""Dash kernel: flattened contours to the open polylines of their dashes.

SVG semantics, as Skia implements them: the pattern (even length; the
caller repeats an odd one) alternates on and off lengths, measured along
the flattened contour, continuing across segment and curve boundaries.
Every contour starts the pattern afresh at ``phase`` (the offset, already
wrapped into [0, period)).  On a closed contour that starts and ends "on",
the last dash continues through the start into the first one, so the
closing point gets a join rather than two caps.  A zero-length "on" entry
makes a zero-length dash: two equal points, which the stroker draws as a
dot for round and square caps.

Arc length is that of the polyline, within the flattening tolerance of the
curve's: a chord of length l and sagitta h is shorter than its arc by about
8 h^2 / (3 l), far below a pixel over any dash.

Culled chords
-------------
A curve piece that lies wholly beyond one side of the canvas and the pen's
reach is flattened to its chord, with its true arc length beside it
(``lengths``, kernels/flatten.py).  Nothing drawn along such a chord can be
seen, so the pattern crosses it in closed form: the dash in progress ends
at the chord's start, whole periods are skipped by a remainder, and a dash
that is on at the chord's end starts there; the chord itself is kept only
inside a dash that spans it.  So a dash pattern costs nothing along curves
off the canvas, and dashes are counted (dash_count) from lengths, not made.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .flatten import polyline_tangent


@kernel(inline=True)
def _segment_length(verts, lengths, i, j):
    """Length of the path from vertex i to j: a culled chord's arc length,
    else the chord's."""
    if lengths.shape[0] > 0 and lengths[j] > 0.0:
        return lengths[j]
    return math.hypot(verts[j, 0] - verts[i, 0], verts[j, 1] - verts[i, 1])


@kernel
def polyline_length(verts, a, b, closed, lengths):
    total = 0.0
    for i in range(a + 1, b):
        total += _segment_length(verts, lengths, i - 1, i)
    if closed and b - a > 1:
        total += math.hypot(verts[a, 0] - verts[b - 1, 0], verts[a, 1] - verts[b - 1, 1])
    return total


@kernel
def dash_count(verts, starts, closed, pattern, lengths):
    """An upper bound on the dashes the pattern makes of these contours, in
    closed form (their lengths over the period)."""
    period = 0.0
    for v in pattern:
        period += v
    total = 0.0
    for c in range(starts.shape[0] - 1):
        length = polyline_length(verts, starts[c], starts[c + 1], closed[c] != 0, lengths)
        total += (length / period + 2.0) * (pattern.shape[0] // 2)
    return total


@kernel(inline=True)
def _emit(out, corner_out, n, x, y, flag):
    out[n, 0] = x
    out[n, 1] = y
    corner_out[n] = flag
    return n + 1


@kernel(inline=True)
def _carry(tangent, v, tangent_out, n):
    """Vertex v's curve tangents (flatten.flatten_path) onto output vertex n - 1."""
    if tangent.shape[0] > 0:
        for c in range(4):
            tangent_out[n - 1, c] = tangent[v, c]
    return n


@kernel(inline=True)
def _end_tangent(verts, corner, tangent, a, b, closed, i, j, t, tangent_out, n, c):
    """A dash end made inside the chord i -> j: its tangent estimate
    (flatten.polyline_tangent) into columns c, c + 1 of output vertex n - 1."""
    if tangent.shape[0] > 0:
        tx, ty = polyline_tangent(verts, corner, tangent, a, b, closed, i, j, t)
        tangent_out[n - 1, c] = tx
        tangent_out[n - 1, c + 1] = ty
    return n


@kernel
def _start_state(pattern, phase):
    """(index, remaining length) of the interval the pattern is in at phase."""
    i = 0
    rem = pattern[0]
    while phase > 0.0:
        if phase < rem:
            return i, rem - phase
        phase -= rem
        i = (i + 1) % pattern.shape[0]
        rem = pattern[i]
    return i, rem


@kernel
def _skip(pattern, i, left):
    """(index, remaining) of the interval a length ``left`` past the start
    of interval i ends in; whole periods are skipped by a remainder."""
    period = 0.0
    for v in pattern:
        period += v
    left = left % period
    while left > pattern[i]:
        left -= pattern[i]
        i = (i + 1) % pattern.shape[0]
    return i, pattern[i] - left


@kernel
def _dash_contour(verts, corner, tangent, a, b, is_closed, pattern, phase, out, corner_out,
                  tangent_out, n, begin, end, k, lengths):
    """Append one contour's dashes; returns (n, k) after them."""
    i, rem = _start_state(pattern, phase)
    on = i % 2 == 0
    first = k  # the dash that starts at the contour's start, if any
    starts_on = on
    if on:
        begin[k] = n
        n = _emit(out, corner_out, n, verts[a, 0], verts[a, 1], 1)
        n = _carry(tangent, a, tangent_out, n)
    count = b - a + (1 if is_closed else 0)
    for s in range(1, count):
        j = a + s if a + s < b else a  # the closing segment ends at the start
        x0, y0 = verts[a + s - 1, 0], verts[a + s - 1, 1]
        x1, y1 = verts[j, 0], verts[j, 1]
        if j != a and lengths.shape[0] > 0 and lengths[j] > rem:  # a culled chord
            if on:
                end[k] = n
                k += 1
            i, rem = _skip(pattern, (i + 1) % pattern.shape[0], lengths[j] - rem)
            on = i % 2 == 0
            if on:
                begin[k] = n
                n = _carry(tangent, j, tangent_out,
                           _emit(out, corner_out, n, x1, y1, corner[j]))
            continue
        seg = _segment_length(verts, lengths, a + s - 1, j)
        pos = 0.0
        while seg - pos > rem:
            pos += rem
            t = pos / seg
            x, y = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
            if on:
                n = _emit(out, corner_out, n, x, y, 0)
                n = _end_tangent(verts, corner, tangent, a, b, is_closed, a + s - 1, j, t,
                                 tangent_out, n, 0)
                end[k] = n
                k += 1
            else:
                begin[k] = n
                n = _emit(out, corner_out, n, x, y, 0)
                n = _end_tangent(verts, corner, tangent, a, b, is_closed, a + s - 1, j, t,
                                 tangent_out, n, 2)
            on = not on
            i = (i + 1) % pattern.shape[0]
            rem = pattern[i]
        rem -= seg - pos
        if on:
            n = _carry(tangent, j, tangent_out, _emit(out, corner_out, n, x1, y1, corner[j]))
    if on:
        if is_closed and starts_on and first < k:
            # Continue the last dash into the first: copy the first dash's
            # points (its start is this end) and drop the first dash.
            for v in range(begin[first] + 1, end[first]):
                n = _carry(tangent_out, v, tangent_out,
                           _emit(out, corner_out, n, out[v, 0], out[v, 1], corner_out[v]))
            begin[first] = end[first]
        end[k] = n
        k += 1
    return n, k


@kernel
def dash_polylines(verts, starts, corner, tangent, closed, pattern, phase, max_dashes,
                   lengths):
    """The dashes of flattened contours as open polylines.

    Returns (vertices, corner flags, tangents, begin, end): dash i is
    vertices[begin[i]:end[i]]; ``tangent`` (flatten.flatten_path's, or
    (0, 4)) is carried to the vertices kept, and the dash ends made inside a
    chord get the curve's tangent there, estimated (flatten.polyline_tangent).
    ``max_dashes`` bounds the output (see dash_count, which the caller
    checks first); ``lengths``: culled chords' arc lengths (module notes),
    or empty.
    """
    dashes = int(max_dashes) + 4
    # Every vertex is kept at most twice (a closed contour's last dash runs
    # on into its first, whose points are copied), and every dash adds two.
    size = 2 * verts.shape[0] + 2 * dashes + 2 * starts.shape[0] + 16
    out = np.empty((size, 2))
    corner_out = np.zeros(size, dtype=np.uint8)
    tangent_out = np.zeros((size if tangent.shape[0] > 0 else 0, 4))
    begin = np.empty(dashes, dtype=np.int64)
    end = np.empty(dashes, dtype=np.int64)
    n = 0
    k = 0
    for c in range(starts.shape[0] - 1):
        a = starts[c]
        b = starts[c + 1]
        if b - a < 2 and not (b - a == 1 and closed[c] != 0):
            continue
        n, k = _dash_contour(verts, corner, tangent, a, b, closed[c] != 0, pattern, phase,
                             out, corner_out, tangent_out, n, begin, end, k, lengths)
    return out[:n], corner_out[:n], tangent_out[:n], begin[:k], end[:k]
