"""Affine transforms in SVG order ``(a, b, c, d, e, f)``: a leaf module.

The matrix is [[a, c, e], [b, d, f], [0, 0, 1]]: x' = a x + c y + e,
y' = b x + d y + f.  ``compose(m, n)`` is m after n (n applied first).
"""

from __future__ import annotations

import math

from .checks import check_length, number

IDENTITY = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)


def check_matrix(where: str, matrix) -> tuple[float, ...]:
    """Validate an SVG-order affine matrix (a, b, c, d, e, f); the floats, or an
    error naming ``where`` and the entry."""
    check_length(matrix, 6, where, f"matrix {matrix!r} is not a sequence of 6 numbers",
                 "matrix has {n} entries, expected 6 (a, b, c, d, e, f)")
    return tuple(number(v, f"matrix[{i}]", where) for i, v in enumerate(matrix))


def compose(m, n) -> tuple[float, ...]:
    """m after n, both (a, b, c, d, e, f)."""
    a, b, c, d, e, f = m
    p, q, r, s, t, u = n
    return (a * p + c * q, b * p + d * q, a * r + c * s, b * r + d * s,
            a * t + c * u + e, b * t + d * u + f)


def inverse(m, singular: float = 0.0) -> tuple[float, ...] | None:
    """The inverse of m, or None when it is singular: its determinant not finite,
    or at most ``singular`` times the square of its largest linear entry."""
    a, b, c, d, e, f = m
    det = a * d - b * c
    scale = max(abs(a), abs(b), abs(c), abs(d)) ** 2
    if not math.isfinite(det) or det == 0.0 or abs(det) <= singular * scale:
        return None
    ia, ib, ic, id_ = d / det, -b / det, -c / det, a / det
    return (ia, ib, ic, id_, -(ia * e + ic * f), -(ib * e + id_ * f))


def translate(x: float, y: float) -> tuple[float, ...]:
    return (1.0, 0.0, 0.0, 1.0, x, y)


def scale(sx: float, sy: float) -> tuple[float, ...]:
    return (sx, 0.0, 0.0, sy, 0.0, 0.0)


def rotate(degrees: float, cx: float = 0.0, cy: float = 0.0) -> tuple[float, ...]:
    t = math.radians(degrees)
    c, s = math.cos(t), math.sin(t)
    return compose(translate(cx, cy), compose((c, s, -s, c, 0.0, 0.0), translate(-cx, -cy)))
