"""Strokes: checking a stroke's style and planning how the kernels draw it.

The geometry is in kernels/stroke.py (outlines, joins, caps, hairlines) and
kernels/dash.py (dashes); this module validates the user's arguments,
decides between a true stroke and a hairline the way Skia does, and works
out the user-space tolerance and culling box when a transform is given.

Semantics (SVG's, which are Skia's):

* ``width`` is the full width in user units; 0 is a hairline (one device
  pixel, whatever the transform).  A stroke whose pen maps to at most one
  device pixel in both axes is also drawn as a hairline, with its alpha
  scaled by that width, as Skia does (a true 0.3 px stroke and a 0.3-alpha
  hairline differ in look only where the line runs off-axis).
* ``join``: "miter", "round" or "bevel"; ``miter_limit`` (>= 1) is the
  largest ratio of miter length to stroke width: sharper corners are
  bevelled.  ``cap``: "butt", "round" or "square"; a zero-length subpath is
  a dot for round and square caps (an upright square) and nothing for butt.
* ``dash``: lengths, alternately on and off, along the path; an odd-length
  list is repeated to make it even; ``dash_offset`` shifts the start (it
  wraps, and may be negative).  Every subpath starts the pattern afresh.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from .flatten import check_tolerance
from .kernels import outline as _outline
from .kernels import stroke as _k
from .kernels.hairline import HAIRLINE_CAP_EXTENSION
from .transforms import check_matrix
from .verbs import CLOSE, LINE, MOVE

JOINS = {"miter": _k.JOIN_MITER, "round": _k.JOIN_ROUND, "bevel": _k.JOIN_BEVEL}
CAPS = {"butt": _k.CAP_BUTT, "round": _k.CAP_ROUND, "square": _k.CAP_SQUARE}

#: Most dashes one stroke may make.  A pattern of 1e-9 along a long path
#: would otherwise make billions; Skia has the same cap (it then ignores
#: the pattern, bezraster refuses it).
MAX_DASHES = 1_000_000

#: Widest accepted stroke, in user units (as MAX_COORDINATE for points).
MAX_WIDTH = 1e15

#: Most vertices of one stroke's outline (2^23: 128 MiB); its flattened,
#: dashed centre line may have half as many.  A stroke that would need more
#: is refused before it is built (see kernels/outline.py).
MAX_OUTLINE_VERTICES = _outline.MAX_OUTLINE_VERTICES

#: How far outside the canvas (device pixels, beyond the stroke's reach)
#: curves are still flattened finely; see kernels/fill.py CULL_MARGIN.
CULL_MARGIN = 2.0

_NO_DASH = np.zeros(0)
_NO_CORNERS = np.zeros((0, 2))  # no canvas: the pen is not bounded
_IDENTITY = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)


class StrokeStyle(NamedTuple):
    """A checked stroke style, in user units."""
    width: float
    join: int
    cap: int
    miter_limit: float
    dash: np.ndarray      # even length, or empty for a solid stroke
    dash_phase: float     # dash_offset wrapped into [0, period)


def _number(value, name: str, where: str) -> float:
    if isinstance(value, bool):
        raise TypeError(f"{where}: {name} must be a number, got {value!r}")
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{where}: {name} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise ValueError(f"{where}: {name} must be finite, got {value!r}")
    return number


def _choice(value, table: dict, name: str, where: str) -> int:
    try:
        return table[value]
    except (KeyError, TypeError):
        options = ", ".join(repr(k) for k in table)
        raise ValueError(f"{where}: {name} must be one of {options}, got {value!r}") from None


def check_dash(dash, dash_offset, where: str) -> tuple[np.ndarray, float]:
    """(pattern of even length, phase in [0, period)), or (empty, 0.0)."""
    offset = _number(dash_offset, "dash_offset", where)
    if dash is None:
        return _NO_DASH, 0.0
    if isinstance(dash, (str, bytes)) or not hasattr(dash, "__iter__"):
        raise TypeError(f"{where}: dash must be a list of lengths, got {dash!r}")
    pattern = [_number(v, f"dash[{i}]", where) for i, v in enumerate(dash)]
    if not pattern:
        return _NO_DASH, 0.0
    for i, v in enumerate(pattern):
        if v < 0:
            raise ValueError(f"{where}: dash[{i}] = {v!r} is negative; dash lengths must be >= 0")
    period = sum(pattern) * (2 if len(pattern) % 2 else 1)
    if period <= 0:
        raise ValueError(f"{where}: dash {list(dash)!r} has no length (all entries are zero)")
    if len(pattern) % 2:
        pattern = pattern * 2
    return np.array(pattern, dtype=np.float64), offset % period


@lru_cache(maxsize=256)
def _stroke_style_cached(width, join, cap, miter_limit, dash, dash_offset, where):
    return _check_style(width, join, cap, miter_limit, dash, dash_offset, where)


def _check_style(width, join, cap, miter_limit, dash, dash_offset, where) -> StrokeStyle:
    w = _number(width, "width", where)
    if not 0 <= w <= MAX_WIDTH:
        raise ValueError(f"{where}: width must be between 0 and {MAX_WIDTH:g}, got {width!r}")
    limit = _number(miter_limit, "miter_limit", where)
    if limit < 1:
        raise ValueError(f"{where}: miter_limit must be >= 1 (SVG), got {miter_limit!r}")
    pattern, phase = check_dash(dash, dash_offset, where)
    pattern.flags.writeable = False
    return StrokeStyle(w, _choice(join, JOINS, "join", where), _choice(cap, CAPS, "cap", where),
                       limit, pattern, phase)


def stroke_style(width=1.0, join="miter", cap="butt", miter_limit=4.0, dash=None,
                 dash_offset=0.0, where: str = "stroke") -> StrokeStyle:
    """Check a stroke's style; ValueError or TypeError naming the argument."""
    if isinstance(dash, list):
        dash = tuple(dash)
    try:
        return _stroke_style_cached(width, join, cap, miter_limit, dash, dash_offset, where)
    except TypeError as exc:
        if "unhashable" not in str(exc):
            raise
        return _check_style(width, join, cap, miter_limit, dash, dash_offset, where)


class StrokePlan(NamedTuple):
    """How the kernels draw one stroke on one canvas."""
    tolerance: float      # user units
    clip: np.ndarray      # user-space culling box
    radius: float         # half the width, user units
    hairline: bool
    coverage: float       # alpha scale of a hairline (1 for true strokes)
    extend: float         # hairline cap extension, device pixels (kernels/hairline.py)
    matrix: np.ndarray    # user to device
    corners: np.ndarray   # the canvas's corners (grown by CULL_MARGIN) in user space


def _fast_len(x: float, y: float) -> float:
    """Skia's cheap vector length (max + min / 2), which decides hairlines."""
    x, y = abs(x), abs(y)
    return max(x, y) + 0.5 * min(x, y)


def plan_stroke(style: StrokeStyle, matrix, tolerance: float, width: int, height: int,
                antialias: bool) -> StrokePlan | None:
    """The plan for ``style`` under ``matrix`` (a checked 6-tuple, or None),
    or None when the transform flattens everything (nothing to draw)."""
    a, b, c, d, e, f = _IDENTITY if matrix is None else matrix
    if max(abs(a), abs(b), abs(c), abs(d), abs(e), abs(f)) > MAX_WIDTH:
        raise ValueError(f"Canvas.stroke: transform {matrix!r} has entries beyond the "
                         f"supported range of ±{MAX_WIDTH:g}")
    det = a * d - b * c
    if det == 0.0:
        return None
    # The largest singular value: user lengths grow at most this much.
    s = math.sqrt(0.5 * (a * a + b * b + c * c + d * d)
                  + math.sqrt(0.25 * (a * a + b * b - c * c - d * d) ** 2 + (a * c + b * d) ** 2))
    w = style.width
    hairline, coverage = w == 0.0, 1.0
    if w > 0.0 and antialias:
        len_x = _fast_len(a * w, b * w)
        len_y = _fast_len(c * w, d * w)
        if len_x <= 1.0 and len_y <= 1.0:
            hairline, coverage = True, 0.5 * (len_x + len_y)
    extend = float(HAIRLINE_CAP_EXTENSION[style.cap]) if hairline else 0.0
    reach = 1.0 if hairline else 0.5 * w * s * max(style.miter_limit, math.sqrt(2.0))
    clip = _user_clip(a, b, c, d, e, f, det, width, height, reach + CULL_MARGIN)
    corners = _user_corners(a, b, c, d, e, f, det, width, height, CULL_MARGIN)
    return StrokePlan(tolerance / s, clip, 0.5 * w, hairline, coverage, extend,
                      np.array((a, b, c, d, e, f), dtype=np.float64), corners)


def _user_corners(a, b, c, d, e, f, det, width, height, margin) -> np.ndarray:
    """The corners of the device box grown by ``margin``, mapped back to
    user space: (4, 2)."""
    corners = []
    for x in (-margin, width + margin):
        for y in (-margin, height + margin):
            x0, y0 = x - e, y - f
            corners.append(((d * x0 - c * y0) / det, (-b * x0 + a * y0) / det))
    return np.array(corners)


def _user_clip(a, b, c, d, e, f, det, width, height, margin) -> np.ndarray:
    """The device box grown by ``margin``, mapped back to user space (its
    bounding box).  Curves beyond it are culled, dashed ones too: the
    dashes that follow a culled curve are placed by its arc length
    (kernels/dash.py)."""
    corners = _user_corners(a, b, c, d, e, f, det, width, height, margin)
    return np.concatenate((corners.min(axis=0), corners.max(axis=0)))


def hairline_color(rgba: tuple[float, float, float, float], coverage: float):
    """The color Skia draws a thin hairline with: 8-bit alpha times coverage,
    rounded."""
    r, g, b, alpha = rgba
    a8 = int(alpha * 255.0 + 0.5)
    return r, g, b, int(coverage * a8 + 0.5) / 255.0


def refusal(refused: int, amount: float, dash) -> str:
    """Why the stroke pipeline refused a stroke (its refusal code and amount,
    kernels/outline.py; ``dash`` the pattern as given), for a ValueError."""
    if refused == _outline.REFUSED_DASHES:
        return (f"dash pattern {list(dash)!r} would make about {amount:.3g} dashes, "
                f"over the limit of {MAX_DASHES}")
    part = "flattened centre line" if refused == _outline.REFUSED_CENTRE else "outline"
    budget = MAX_OUTLINE_VERTICES // (2 if refused == _outline.REFUSED_CENTRE else 1)
    return (f"the stroke's {part} would have at least {amount:.3g} vertices, over the budget "
            f"of {budget} (bezraster.stroke.MAX_OUTLINE_VERTICES); a larger tolerance, a "
            f"narrower pen or fewer dashes make fewer")


def outline_arrays(verbs: np.ndarray, points: np.ndarray, style: StrokeStyle,
                   tolerance: float, dash=None) -> tuple[np.ndarray, np.ndarray]:
    """The stroke outline polygons of a path (user space, nothing culled):
    (vertices (n, 2), contour_starts).  Raises ValueError for too many
    dashes (``dash``: the pattern as given, for the message) or an outline
    over the budget."""
    from .kernels.fill import stroke_outline
    no_clip = np.array([-np.inf, -np.inf, np.inf, np.inf])
    verts, starts, refused, amount = stroke_outline(
        verbs, points, tolerance, no_clip, 0.5 * style.width, style.join, style.cap,
        style.miter_limit, style.dash, style.dash_phase, float(MAX_DASHES), False, 0.0,
        np.array(_IDENTITY), MAX_OUTLINE_VERTICES, _NO_CORNERS)
    if refused:
        raise ValueError(refusal(refused, amount, dash))
    return verts, starts


def outline(path, style, tolerance: float | None = None,
            where: str = "stroke.outline") -> tuple[np.ndarray, np.ndarray]:
    """The outline of ``path``'s stroke with the pen ``style`` (a
    display.StrokeStyle), as path arrays (verbs, points): closed polygons to
    fill with the nonzero rule (they may overlap; see kernels/stroke.py).
    ``path``: anything with ``verbs`` and ``points`` arrays (a Path);
    ``tolerance`` is in its units.  Width 0 (a hairline) has no area: no
    polygons.  Path.stroked is this, as a Path.

    The arrays, not a Path, so that the stroker stays below path.py in the
    import graph (as svgpath does: path.py wraps what they return)."""
    checked = stroke_style(style.width, style.join, style.cap, style.miter_limit, style.dash,
                           style.dash_offset, where)
    tol = check_tolerance(tolerance)
    if checked.width == 0.0 or path.verbs.size == 0:
        return np.zeros(0, dtype=np.uint8), np.zeros((0, 2))
    try:
        verts, starts = outline_arrays(path.verbs, path.points, checked, tol, style.dash)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None
    spans = [(a, b) for a, b in zip(starts[:-1].tolist(), starts[1:].tolist()) if b - a >= 2]
    verbs = []
    for a, b in spans:  # a contour of one vertex has no area
        verbs += [MOVE] + [LINE] * (b - a - 1) + [CLOSE]
    keep = np.concatenate([np.arange(a, b) for a, b in spans] or [np.zeros(0, dtype=np.int64)])
    return np.array(verbs, dtype=np.uint8), verts[keep]


def _hashable(value):
    return tuple(value) if isinstance(value, list) else value


@lru_cache(maxsize=512)
def _prepare_cached(width, join, cap, miter_limit, dash, dash_offset, tolerance, transform,
                    canvas_width, canvas_height, antialias):
    return _prepare(width, join, cap, miter_limit, dash, dash_offset, tolerance, transform,
                    canvas_width, canvas_height, antialias)


def _prepare(width, join, cap, miter_limit, dash, dash_offset, tolerance, transform,
             canvas_width, canvas_height, antialias):
    style = _check_style(width, join, cap, miter_limit, dash, dash_offset, "Canvas.stroke")
    tol = check_tolerance(tolerance)
    matrix = None if transform is None else check_matrix("Canvas.stroke: transform", transform)
    return style, plan_stroke(style, matrix, tol, canvas_width, canvas_height, bool(antialias))


def prepare_stroke(width, join, cap, miter_limit, dash, dash_offset, tolerance, transform,
                   canvas_width: int, canvas_height: int, antialias) -> tuple:
    """(StrokeStyle, StrokePlan or None) for Canvas.stroke's arguments,
    cached: a scene of thousands of strokes in one style checks it once."""
    return _cached(_prepare_cached, _prepare, (
        width, join, cap, miter_limit, _hashable(dash), dash_offset, tolerance,
        _hashable(transform), canvas_width, canvas_height, antialias))


def _cached(cached, plain, args):
    """cached(*args), or plain(*args) where an argument cannot be hashed
    (a numpy dash or transform, which _hashable leaves as it is)."""
    try:
        return cached(*args)
    except TypeError as exc:
        if "unhashable" not in str(exc):
            raise
        return plain(*args)


def prepare_stroke_call(width, join, cap, miter_limit, dash, dash_offset, tolerance, transform,
                        canvas_width: int, canvas_height: int, antialias, limit: float) -> tuple:
    """prepare_stroke's (style, plan), and the pen array kernels/fill.py's
    stroke_checked takes (None when the plan is), cached as one: Canvas.stroke
    of a scene of short strokes in one pen builds it once."""
    return _cached(_call_cached, _call, (
        width, join, cap, miter_limit, _hashable(dash), dash_offset, tolerance,
        _hashable(transform), canvas_width, canvas_height, antialias, limit))


@lru_cache(maxsize=512)
def _call_cached(*args):
    return _call(*args)


def _call(width, join, cap, miter_limit, dash, dash_offset, tolerance, transform, canvas_width,
          canvas_height, antialias, limit):
    style, plan = prepare_stroke(width, join, cap, miter_limit, dash, dash_offset, tolerance,
                                 transform, canvas_width, canvas_height, antialias)
    return style, plan, None if plan is None else pen_array(style, plan, bool(antialias), limit)


def pen_array(style: StrokeStyle, plan: StrokePlan, antialias: bool, limit: float) -> np.ndarray:
    """The float array of kernels/fill.py's stroke_checked (its PEN_ layout)."""
    from .kernels import fill as f
    pen = np.zeros(f.PEN_SIZE)
    pen[f.PEN_LIMIT] = limit
    pen[f.PEN_TOL] = plan.tolerance
    pen[f.PEN_CLIP:f.PEN_CLIP + 4] = plan.clip
    pen[f.PEN_R] = plan.radius
    pen[f.PEN_JOIN] = style.join
    pen[f.PEN_CAP] = style.cap
    pen[f.PEN_MITER] = style.miter_limit
    pen[f.PEN_PHASE] = style.dash_phase
    pen[f.PEN_MAX_DASHES] = float(MAX_DASHES)
    pen[f.PEN_HAIRLINE] = float(plan.hairline)
    pen[f.PEN_EXTEND] = plan.extend
    pen[f.PEN_MATRIX:f.PEN_MATRIX + 6] = plan.matrix
    pen[f.PEN_BUDGET] = float(MAX_OUTLINE_VERTICES)
    pen[f.PEN_ANTIALIAS] = float(antialias)
    pen[f.PEN_CORNERS:f.PEN_CORNERS + 8] = plan.corners.ravel()
    return pen
