"""What one cubic can do: a grid of cubics, each labelled with its kind.

The kind of each panel is computed from its control points by
``bezraster.shapes.classify_cubic``, never typed in: give other curves and
the labels follow.  The features that decide the kind are marked on the
curve: inflection points (where the curvature changes sign), the cusp (where
B' = 0), the self-intersection of a loop.
"""

from __future__ import annotations

import numpy as np

from ..bezier import Bezier
from ..shapes import classify_cubic, cusp, inflections, self_intersection
from . import style
from .draw import Drawing, View, cap_height, check_canvas, number
from .legend import headed_panel, legend_row

#: One cubic of each kind, in the order of the grid (user coordinates, y up).
DEFAULT_CURVES = (
    ((0, 0), (20, 85), (80, 85), (100, 0)),        # arch
    ((0, 0), (70, 0), (30, 100), (100, 100)),      # one bend
    ((0, 60), (75, -25), (25, -25), (100, 60)),    # two bends
    ((0, 0), (100, 100), (0, 100), (100, 0)),      # cusp
    ((0, 0), (130, 100), (-30, 100), (100, 0)),    # loop
    ((0, 0), (90, 60), (30, 20), (75, 50)),        # collinear
)

TITLES = {"arch": "Arch", "one bend": "One bend", "two bends": "Two bends",
          "cusp": "Sharp turn (cusp)", "loop": "Loop", "collinear": "Collinear (degenerate)"}


def describe(points) -> tuple[str, str]:
    """(kind, one line saying why) for a cubic, both computed."""
    kind = classify_cubic(points)
    if kind == "arch":
        why = "no inflection: curvature keeps its sign"
    elif kind in ("one bend", "two bends"):
        ts = inflections(points)
        s = "s" if len(ts) > 1 else ""
        why = f"inflection{s} at t = " + ", ".join(number(t, 2) for t in ts)
    elif kind == "cusp":
        why = f"B\u2032(t) = 0 at t = {number(cusp(points), 2)}"
    elif kind == "loop":
        t1, t2 = self_intersection(points)
        why = f"B(t) crosses itself: t = {number(t1, 2)} and {number(t2, 2)}"
    else:
        why = "all four points on one line"
    return kind, why


def _check(curves, columns) -> list[np.ndarray]:
    if isinstance(columns, bool) or not isinstance(columns, int) or columns < 1:
        raise ValueError(f"shapes: columns={columns!r} must be a positive integer")
    out = []
    for i, c in enumerate(curves):
        b = Bezier(c)
        if b.degree != 3:
            raise ValueError(f"shapes: curves[{i}] has {b.degree + 1} points, a cubic needs 4")
        out.append(b.control_points)
    if not out:
        raise ValueError("shapes: no curves given")
    return out


def _panel(d: Drawing, ctrl: np.ndarray, box) -> None:
    x0, y0, x1, y1 = box
    kind, why = describe(ctrl)
    headed_panel(d, box, TITLES.get(kind, kind), why)
    plot = (x0 + 10, y0 + 58, x1 - 10, y1 - 10)
    curve = Bezier(ctrl)
    box_ = curve.bounds()
    lo, hi = ctrl.min(axis=0), ctrl.max(axis=0)
    view = View((min(lo[0], box_[0]), min(lo[1], box_[1]),
                 max(hi[0], box_[2]), max(hi[1], box_[3])), plot, pad=14)
    P = view(ctrl)
    d.line(P[0], P[1], style.HANDLE, style.THIN)
    d.line(P[2], P[3], style.HANDLE, style.THIN)
    d.curve(P, style.CURVE, style.BOLD)
    for i, p in enumerate(P):
        if i in (0, 3):
            d.dot(*p, style.DOT_MEDIUM, style.INK, edge="white", edge_width=1.25)
        else:
            d.square(*p, style.DOT_MEDIUM, "white", edge=style.CONTROL, edge_width=style.THIN)
    _features(d, curve, kind, view)


def _features(d: Drawing, curve: Bezier, kind: str, view: View) -> None:
    """Mark where the kind comes from: inflections, the cusp, the crossing."""
    ctrl = curve.control_points
    marks = []
    if kind in ("one bend", "two bends"):
        marks = inflections(ctrl)
    elif kind == "cusp":
        marks = [cusp(ctrl)]
    elif kind == "loop":
        marks = [self_intersection(ctrl)[0]]
    for t in marks:
        p = view(np.array(curve.point(t)))
        d.dot(*p, style.DOT_MEDIUM + 0.5, style.HIGHLIGHT, edge="white", edge_width=1.5)


def shapes(curves=DEFAULT_CURVES, columns: int = 3, width: float = 880,
           height: float | None = None, scale: float = 1.0, title: str | None = None):
    """A grid of cubics, each panel titled with its computed kind (Canvas)."""
    ctrls = _check(curves, columns)
    check_canvas("shapes", width, 400 if height is None else height, scale)
    columns = min(columns, len(ctrls))
    rows = -(-len(ctrls) // columns)
    gap = 14.0
    top = style.MARGIN + 36
    legend = [("curve", "cubic B\u00e9zier curve"), ("endpoint", "end points"),
              ("control", "control points"), ("point", "where its kind shows")]
    legend_h = 16.0
    cell_w = (width - 2 * style.MARGIN - gap * (columns - 1)) / columns
    cell_h = cell_w * 0.78 if height is None else \
        (height - top - style.MARGIN - legend_h - 16 - gap * (rows - 1)) / rows
    if height is None:
        height = top + rows * cell_h + gap * (rows - 1) + 16 + legend_h + style.MARGIN
    d = Drawing(width, height, scale)
    d.text(title or "What one cubic can do", style.MARGIN,
           style.MARGIN + cap_height(style.TITLE), style.TITLE, style.INK)
    for i, ctrl in enumerate(ctrls):
        r, c = divmod(i, columns)
        x0 = style.MARGIN + c * (cell_w + gap)
        y0 = top + r * (cell_h + gap)
        _panel(d, ctrl, (x0, y0, x0 + cell_w, y0 + cell_h))
    legend_row(d, legend, height - style.MARGIN - legend_h)
    return d.canvas
