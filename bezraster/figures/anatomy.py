"""The anatomy of a Bezier curve (any degree; the cubic by default).

What is drawn, back to front: the convex hull of the control points
(lightly shaded: the curve never leaves it), the tight bounding box (from
the derivative's roots, ``Bezier.bounds``), the end tangents (the curve
leaves P0 along P0P1 and arrives at Pn along P(n-1)Pn), the handles P0P1
and P(n-1)Pn, the curve, optional ticks at equal steps of t, optional de
Casteljau construction at one t, then the points: end points as dark
discs, control points as hollow squares, each labelled with its name,
coordinates and role.  Beside the plot: the power-basis coefficients (for
a cubic, PostScript's ax, bx, cx, ay, by, cy) and a legend.

Coordinates are the user's, y up (PostScript's convention, as in the seed
document's formulas); the figure fits them to its plot area.
"""

from __future__ import annotations

import math

import numpy as np

from ..bezier import Bezier
from . import style
from .draw import (Drawing, View, block_extent, cap_height, check_canvas, measure, number,
                   point_text)
from .layout import Layout, align_for
from .legend import PAD, legend_extent, legend_panel, panel

#: The default cubic: an asymmetric arch whose hull, box and tangents are all
#: distinct and whose coefficients are small integers.
DEFAULT_POINTS = ((40, 50), (90, 290), (330, 320), (380, 70))
DEGREE_NAMES = {1: "linear", 2: "quadratic", 3: "cubic", 4: "quartic", 5: "quintic"}

SIDE = 268.0        # width of the side column (coefficients, legend)
TANGENT_OUT = 46.0  # how far the end tangents run past the end points, px
TANGENT_IN = 26.0   # ... and past the first / last control point


def _check(points, t, ticks) -> Bezier:
    curve = Bezier(points)
    if curve.degree < 1:
        raise ValueError("anatomy: a curve needs at least 2 control points")
    if t is not None and not (isinstance(t, (int, float)) and 0.0 <= t <= 1.0):
        raise ValueError(f"anatomy: t={t!r} must be a number in [0, 1]")
    if isinstance(ticks, bool) or not isinstance(ticks, int) or not 0 <= ticks <= 100:
        raise ValueError(f"anatomy: ticks={ticks!r} must be an integer from 0 (none) to 100")
    return curve


def _tangent_dir(ctrl: np.ndarray, at_end: bool) -> np.ndarray | None:
    """Unit direction of the curve at its start (or end), in the direction of
    travel; the first control point distinct from the end point gives it
    (a repeated point makes the first derivative 0, the next one decides)."""
    pts = ctrl[::-1] if at_end else ctrl
    for p in pts[1:]:
        v = p - pts[0]
        n = math.hypot(*v)
        if n > 1e-12:
            return -v / n if at_end else v / n
    return None


def _coefficient_lines(curve: Bezier):
    """Text rows of the coefficient panel: title, formulas, a table."""
    co = curve.coefficients()  # rows t^0, t^1, ..., lowest first
    n = curve.degree
    if n == 3:
        title = "PostScript coefficients"
        formulas = ["x(t) = a_x t^3 + b_x t^2 + c_x t + x_0",
                    "y(t) = a_y t^3 + b_y t^2 + c_y t + y_0"]
        names = ["a", "b", "c", "start"]
        rows = [co[3], co[2], co[1], co[0]]
        notes = ["c = 3 (P_1 \u2212 P_0)", "b = 3 (P_2 \u2212 P_1) \u2212 c",
                 "a = P_3 \u2212 P_0 \u2212 c \u2212 b"]
    else:
        title = "Power-basis coefficients"
        terms = " + ".join(f"c_{k} t^{k}" if k > 1 else "c_1 t" for k in range(n, 0, -1))
        formulas = [f"B(t) = {terms} + c_0"] if n <= 4 else \
            [f"B(t) = \u2211 c_k t^k,  k = 0 \u2026 {n}"]
        names = [f"c_{{{k}}}" for k in range(n, -1, -1)]
        rows = [co[k] for k in range(n, -1, -1)]
        notes = [f"c_k = C({n}, k) \u0394^k P_0"]
    return title, formulas, names, rows, notes


def _coefficient_panel(d: Drawing, curve: Bezier, x0: float, y0: float, width: float,
                       draw: bool = True) -> float:
    """Draw (or just measure) the coefficient panel; returns its bottom."""
    title, formulas, names, rows, notes = _coefficient_lines(curve)
    line = style.SMALL * 1.45
    col_x, col_y = x0 + width - PAD - 76, x0 + width - PAD
    height = PAD + cap_height(style.LABEL) + 12 + line * (len(formulas) + 1.2 + len(rows)) \
        + 6 + style.TINY * 1.4 * len(notes) + PAD - 4
    if not draw:
        return y0 + height
    y = panel(d, (x0, y0, x0 + width, y0 + height), title)
    y += cap_height(style.SMALL)
    for f in formulas:
        d.text(f, x0 + PAD, y, style.SMALL, style.INK)
        y += line
    y += line * 0.2
    d.text("x", col_x, y, style.SMALL, style.MUTED, anchor="end")
    d.text("y", col_y, y, style.SMALL, style.MUTED, anchor="end")
    d.line((x0 + PAD, y + 5), (x0 + width - PAD, y + 5), style.PANEL_EDGE, style.HAIR,
           cap="butt", crisp=True)
    y += line
    for name, (vx, vy) in zip(names, rows):
        label = name if name != "start" else "x_0, y_0"
        d.text(label, x0 + PAD, y, style.SMALL, style.INK)
        d.text(number(vx, 3), col_x, y, style.SMALL, style.INK, anchor="end")
        d.text(number(vy, 3), col_y, y, style.SMALL, style.INK, anchor="end")
        y += line
    y += 6 - line + style.TINY * 1.4
    for note in notes:
        d.text(note, x0 + PAD, y, style.TINY, style.MUTED)
        y += style.TINY * 1.4
    return y0 + height


def _legend_items(curve: Bezier, t, ticks) -> list[tuple[str, str]]:
    n = curve.degree
    last = f"P_{n}"
    controls = ", ".join(f"P_{i}" for i in range(1, n)) if n <= 4 else f"P_1 \u2026 P_{n - 1}"
    items = [("curve", "curve B(t), 0 \u2264 t \u2264 1"),
             ("endpoint", f"end points P_0 and {last}")]
    if n >= 2:
        items.append(("control", f"control point{'s' if n > 2 else ''} {controls}"))
        items.append(("handle", f"handles P_0P_1, P_{n - 1}{last}"))
    items += [("hull", "convex hull of the control points"),
              ("bounds", "tight bounding box"),
              ("tangent", "end tangents")]
    if ticks:
        items.append(("ticks", f"equal steps of t (\u0394t = {number(1 / ticks, 3)})"))
    if t is not None:
        items.append(("casteljau", "de Casteljau construction"))
        items.append(("point", f"B({number(t, 3)}), the point at t = {number(t, 3)}"))
    return items


def _label_block(i: int, n: int, p) -> list[tuple[str, float, object]]:
    role = "origin" if i == 0 else "destination" if i == n else "control point"
    return [(f"P_{i}  {point_text(p)}", style.LABEL, style.INK), (role, style.SMALL, style.MUTED)]


def _clip_to(p, q, region):
    """Shorten segment p->q so that q stays in the region (p is inside)."""
    x0, y0, x1, y1 = region
    f = 1.0
    d = q - p
    for i, (lo, hi) in enumerate(((x0, x1), (y0, y1))):
        if d[i] > 0 and p[i] + d[i] > hi:
            f = min(f, (hi - p[i]) / d[i])
        elif d[i] < 0 and p[i] + d[i] < lo:
            f = min(f, (lo - p[i]) / d[i])
    return p + d * max(f, 0.0)


def anatomy(points=DEFAULT_POINTS, t: float | None = None, ticks: int = 0,
            width: float = 880, height: float = 540, scale: float = 1.0, title: str | None = None):
    """The anatomy figure of the Bezier with ``points`` (user coordinates, y
    up) as a Canvas; ``t``: draw the de Casteljau construction there;
    ``ticks``: mark t = k / ticks; ``scale``: pixel density (2 for 2x)."""
    curve = _check(points, t, ticks)
    check_canvas("anatomy", width, height, scale)
    n = curve.degree
    if title is None:
        kind = DEGREE_NAMES.get(n, f"degree-{n}")
        title = f"Anatomy of a {kind} B\u00e9zier curve"

    items = _legend_items(curve, t, ticks)
    side = max(SIDE, legend_extent(items)[0] + 2 * PAD)
    side_x0 = width - style.MARGIN - side
    coef_bottom = _coefficient_panel(None, curve, side_x0, 0, side, draw=False)
    needed = style.MARGIN + 36 + coef_bottom + 14 + PAD * 2 + cap_height(style.LABEL) + 12 \
        + legend_extent(items)[1] + style.MARGIN
    height = max(height, needed)
    d = Drawing(width, height, scale)
    d.text(title, style.MARGIN, style.MARGIN + cap_height(style.TITLE), style.TITLE, style.INK)

    plot = (style.MARGIN, style.MARGIN + 36, side_x0 - 16, height - style.MARGIN)
    samples = _draw_plot(d, curve, t, ticks, plot)

    top = style.MARGIN + 36
    bottom = _coefficient_panel(d, curve, side_x0, top, side)
    legend_panel(d, items, side_x0, bottom + 14, side)
    d.canvas.figure_data = {"curve": samples}  # the curve in logical px, for tests
    return d.canvas


def _draw_plot(d: Drawing, curve: Bezier, t, ticks: int, plot) -> np.ndarray:
    """Everything left of the side column; returns the curve's samples."""
    ctrl = curve.control_points
    n = curve.degree
    box = curve.bounds()
    lo, hi = ctrl.min(axis=0), ctrl.max(axis=0)
    view = View((min(lo[0], box[0]), min(lo[1], box[1]), max(hi[0], box[2]), max(hi[1], box[3])),
                plot, pad=62)
    P = view(ctrl)
    samples = view(curve.points(np.linspace(0, 1, 257)))
    lay = Layout(plot)

    # Convex hull, lightly shaded (the labels may sit on it).
    hull = view(curve.convex_hull())
    if len(hull) >= 3:
        d.polygon(hull, style.HULL)
        d.polyline(hull, style.HULL_EDGE, style.HAIR, closed=True)

    # Tight bounding box.
    bx = view(np.array([[box[0], box[1]], [box[2], box[3]]]))
    x0, x1 = sorted((bx[0, 0], bx[1, 0]))
    y0, y1 = sorted((bx[0, 1], bx[1, 1]))
    d.rect(x0, y0, x1, y1, edge=style.BOUNDS, width=style.THIN, dash=(4.0, 3.0))
    lay.avoid_polyline([(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)], 2.0, 2.0)

    # End tangents: through each end point along its handle, past both ends.
    for at_end in (False, True):
        u = _tangent_dir(ctrl, at_end)
        if u is None:
            continue
        u = view.vector(u)
        u /= math.hypot(*u)
        end = P[-1] if at_end else P[0]
        inner = P[-2] if at_end else P[1]
        reach = max(float(np.dot(inner - end, -u if at_end else u)), 0.0)
        if at_end:
            a, b = end - u * (reach + TANGENT_IN), _clip_to(end, end + u * TANGENT_OUT, plot)
            tip = b
        else:
            a, b = _clip_to(end, end - u * TANGENT_OUT, plot), end + u * (reach + TANGENT_IN)
            tip = b
        d.line(a, b, style.TANGENT, style.THIN, dash=style.DASHED, cap="butt")
        d.arrow_head(tip, u, style.TANGENT, 9, 3.8)
        lay.avoid_polyline([a, b], 3.0, 4.0)

    # Handles (and, with a construction, the whole control polygon).
    if t is not None and n >= 2:
        d.polyline(P, style.HANDLE, style.THIN, dash=style.DASHED)
    if n >= 2:
        d.line(P[0], P[1], style.HANDLE, style.REGULAR)
        d.line(P[-2], P[-1], style.HANDLE, style.REGULAR)
    lay.avoid_polyline(P, 3.0, 6.0)

    d.curve(P, style.CURVE, style.BOLD)
    lay.avoid_polyline(samples, 5.0, 10.0)

    centre = P.mean(axis=0)
    tick_labels = _draw_ticks(d, curve, view, ticks, lay) if ticks else []
    point_label = _draw_casteljau(d, curve, view, t, lay) if t is not None else None

    # Points: end points as discs, control points as hollow squares.
    for i, p in enumerate(P):
        if i in (0, n):
            d.dot(*p, style.DOT_LARGE, style.INK, edge="white", edge_width=1.5)
        else:
            d.square(*p, style.DOT_MEDIUM + 0.5, "white", edge=style.CONTROL,
                     edge_width=style.REGULAR)
        lay.avoid_point(*p, style.DOT_LARGE + 2)

    # Labels, most important first: each later one avoids the earlier ones.
    for i, p in enumerate(P):
        lines = _label_block(i, n, ctrl[i])
        box = lay.place(p, block_extent(lines), offsets=(8, 12, 18, 26, 36), prefer=p - centre)
        d.text_block(lines, box, align_for(box, p))
    if point_label is not None:
        p, lines = point_label
        box = lay.place(p, block_extent(lines), offsets=(8, 12, 18, 26), prefer=p - centre)
        d.text_block(lines, box, align_for(box, p))
    for p, normal, text in tick_labels:
        _place_tick_label(d, lay, p, normal, centre, text)
    return samples


def _draw_ticks(d, curve, view, ticks, lay) -> list:
    """Ticks across the curve at t = k / ticks; returns the labels to place
    (anchor, unit normal, text): all of them up to 10 steps, else about 5."""
    ts = np.arange(1, ticks) / ticks
    pts = view(curve.points(ts))
    vel = view.vector(curve.derivative().points(ts))
    label_every = 1 if ticks <= 10 else max(1, ticks // 5)
    labels = []
    for k, (p, v) in enumerate(zip(pts, vel), start=1):
        nv = math.hypot(*v)
        if nv == 0:  # a cusp: no direction to draw the tick across
            continue
        normal = np.array([-v[1], v[0]]) / nv
        d.line(p - normal * 6, p + normal * 6, style.INK, style.THIN, cap="butt")
        lay.avoid_polyline([p - normal * 6, p + normal * 6], 2.0, 6.0)
        if k % label_every == 0:
            labels.append((p, normal, number(k / ticks, 3)))
    return labels


def _place_tick_label(d, lay, p, normal, centre, text) -> None:
    """A tick's t value just beyond the tick, outside the curve if free;
    left out where every candidate spot would overlap another label."""
    out = normal if np.dot(normal, p - centre) >= 0 else -normal
    ext = measure(text, style.TINY)
    w, h = ext.ink[2] - ext.ink[0], ext.ink[3] - ext.ink[1]
    cands = []
    for side in (out, -out):
        for dist in (9, 13, 18):
            c = p + side * (dist + abs(side[0]) * w / 2 + abs(side[1]) * h / 2)
            cands.append((c[0] - w / 2, c[1] - h / 2, c[0] + w / 2, c[1] + h / 2))
    box = lay.place_among(cands, optional=True)
    if box is not None:  # no room (a label already there): the tick speaks for itself
        d.text(text, box[0] - ext.ink[0], box[3] - ext.ink[3], style.TINY, style.MUTED)


def _draw_casteljau(d, curve, view, t, lay):
    """The intermediate points and lines of de Casteljau's algorithm at t;
    returns the label to place for the point on the curve."""
    level = view(curve.control_points)
    k = 0
    while len(level) > 1:
        level = (1 - t) * level[:-1] + t * level[1:]
        color = style.LEVELS[min(k, len(style.LEVELS) - 1)]
        if len(level) > 1:
            d.polyline(level, color, style.THIN)
            lay.avoid_polyline(level, 3.0, 8.0)
        for p in (level if len(level) > 1 else []):
            d.dot(*p, style.DOT_SMALL + 0.5, color, edge="white", edge_width=style.HAIR)
            lay.avoid_point(*p, style.DOT_SMALL + 2)
        k += 1
    p = level[0]
    d.dot(*p, style.DOT_LARGE, style.HIGHLIGHT, edge="white", edge_width=1.5)
    lay.avoid_point(*p, style.DOT_LARGE + 2)
    x, y = curve.point(t)
    return p, [(f"B({number(t, 3)})  {point_text((x, y))}", style.LABEL, style.HIGHLIGHT)]
