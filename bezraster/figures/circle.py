"""A circle from cubics: the quarter-circle approximation and its error.

A cubic cannot be a circular arc (a circle needs a rational curve), but one
comes close.  For the quarter of the unit circle from (1, 0) to (0, 1) take

    P0 = (1, 0),  P1 = (1, k),  P2 = (k, 1),  P3 = (0, 1):

end points on the circle, end tangents along it.  The classic choice of k
makes the midpoint B(1/2) lie on the circle:

    B(1/2) = (P0 + 3 P1 + 3 P2 + P3) / 8 = ((4 + 3k) / 8) (1, 1),

and (4 + 3k) / 8 = 1 / sqrt(2) gives k = 4 (sqrt(2) - 1) / 3 = 0.5522847...

Radial error.  e(t) = |B(t)| - 1.  |B(t)|^2 is a polynomial of degree 6
(from the power coefficients of x and y), so the extremes of e are at t = 0,
t = 1 and the real roots in (0, 1) of d|B|^2/dt, a quintic; ``radial_error``
finds them with numpy's companion-matrix roots, polishes each by Newton on
the quintic, and evaluates e there.  For the classic k the error is
positive (the cubic bulges outwards), zero at t = 0, 1/2, 1, and peaks at
about 2.7253e-4 of the radius near t = 0.2113 and 0.7887 (the issue
requires under 0.06%).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.polynomial import polynomial as poly

from ..bezier import Bezier
from ..path import CIRCLE_K
from . import style
from .draw import Drawing, View, block_extent, cap_height, check_canvas, snap
from .layout import Layout, align_for
from .legend import draw_legend, headed_panel, legend_extent

#: The error is drawn this many times larger on the arc.
MAGNIFY = 250.0


class RadialError(NamedTuple):
    """Radial error of the quarter-circle cubic, relative to the radius."""

    max_error: float          # max over t of | |B(t)| - 1 |
    t_max: tuple[float, ...]  # where it is reached (both peaks for the classic k)
    angle_max: tuple[float, ...]  # the same places as angles, degrees
    signed: float             # the error with its sign at the first peak


def quarter(k: float = CIRCLE_K) -> Bezier:
    """The cubic approximating the unit quarter circle from (1, 0) to (0, 1)."""
    return Bezier([(1.0, 0.0), (1.0, k), (k, 1.0), (0.0, 1.0)])


def radial_error(k: float = CIRCLE_K) -> RadialError:
    """The maximum radial error of ``quarter(k)`` (see the module docstring)."""
    if not (isinstance(k, (int, float)) and math.isfinite(k) and 0 < k < 2):
        raise ValueError(f"circle: k={k!r} must be a number in (0, 2)")
    co = quarter(k).coefficients()  # lowest power first, columns x, y
    r2 = poly.polyadd(poly.polymul(co[:, 0], co[:, 0]), poly.polymul(co[:, 1], co[:, 1]))
    dr2 = poly.polyder(r2)
    cands = [0.0, 1.0]
    for root in np.roots(dr2[::-1]):
        if abs(root.imag) < 1e-9 and -1e-9 < root.real < 1 + 1e-9:
            t = min(max(root.real, 0.0), 1.0)
            ddr2 = poly.polyder(dr2)
            for _ in range(3):  # Newton polish on the quintic
                slope = poly.polyval(t, ddr2)
                if slope == 0:
                    break
                t = min(max(t - poly.polyval(t, dr2) / slope, 0.0), 1.0)
            cands.append(t)
    errs = [math.sqrt(poly.polyval(t, r2)) - 1.0 for t in cands]
    top = max(abs(e) for e in errs)
    # Every place within rounding of the maximum (the classic k has two peaks).
    peaks = sorted((t, e) for t, e in zip(cands, errs) if abs(e) >= top * (1 - 1e-9))
    at = [peaks[0]]
    for t, e in peaks[1:]:
        if t - at[-1][0] > 1e-9:
            at.append((t, e))
    b = quarter(k)
    angles = tuple(math.degrees(math.atan2(b.point(t)[1], b.point(t)[0])) for t, _ in at)
    return RadialError(top, tuple(t for t, _ in at), angles, at[0][1])


def error_caption(err: RadialError) -> str:
    """The sentence the figure prints (tests compare it with their own value)."""
    return f"maximum radial error {err.max_error * 100:.5f}% of the radius (limit 0.06%)"


def _arc(view: View, radius: float, n: int = 181) -> np.ndarray:
    a = np.linspace(0, math.pi / 2, n)
    return view(np.column_stack([radius * np.cos(a), radius * np.sin(a)]))


def _quarter_panel(d: Drawing, box, k: float, err: RadialError) -> None:
    x0, y0, x1, y1 = box
    headed_panel(d, box, "A quarter circle as one cubic",
                 f"k = 4(\u221a2 \u2212 1)/3 \u2248 {k:.7f}")
    view = View((0, 0, 1.1, 1.1), (x0 + 30, y0 + 62, x1 - 40, y1 - 40), pad=6)
    lay = Layout((x0 + 4, y0 + 56, x1 - 4, y1 - 4))
    curve = quarter(k)
    P = view(curve.control_points)
    centre = view(np.array([0.0, 0.0]))
    # Radii to the end points, and the magnified error: r = 1 + MAGNIFY e(t).
    for p in (P[0], P[3]):
        d.line(centre, p, style.FAINT, style.HAIR, dash=(3, 3), cap="butt")
    ts = np.linspace(0, 1, 241)
    pts = curve.points(ts)
    r = np.hypot(pts[:, 0], pts[:, 1])
    mag = pts / r[:, None] * (1 + MAGNIFY * (r - 1))[:, None]
    band = np.vstack([view(mag), view(pts)[::-1]])
    d.polygon(band, "#cf222e1f")
    d.polyline(view(mag), style.ERROR, style.REGULAR)
    d.line(P[0], P[1], style.HANDLE, style.REGULAR)
    d.line(P[3], P[2], style.HANDLE, style.REGULAR)
    d.polyline(_arc(view, 1.0), style.FAINT, style.BOLD + 3.0)
    d.curve(P, style.CURVE, style.REGULAR)
    lay.avoid_polyline(view(mag), 3.0)
    lay.avoid_polyline(_arc(view, 1.0), 5.0)
    lay.avoid_polyline(P[:2], 3.0, 5.0)
    lay.avoid_polyline(P[2:], 3.0, 5.0)
    for i, p in enumerate(P):
        if i in (0, 3):
            d.dot(*p, style.DOT_MEDIUM + 0.5, style.INK, edge="white", edge_width=1.25)
        else:
            d.square(*p, style.DOT_MEDIUM + 0.5, "white", edge=style.CONTROL,
                     edge_width=style.REGULAR)
        lay.avoid_point(*p, style.DOT_LARGE + 2)
    d.dot(*centre, style.DOT_SMALL, style.MUTED)
    names = ("(1, 0)", "(1, k)", "(k, 1)", "(0, 1)")
    for i, p in enumerate(P):
        lines = [(f"P_{i}  {names[i]}", style.SMALL, style.INK)]
        box_ = lay.place(p, block_extent(lines), offsets=(7, 11, 16, 24), prefer=p - centre)
        d.text_block(lines, box_, align_for(box_, p))
    items = [("curve", "cubic"), ("reference", "circle"),
             ("error", f"error \u00d7 {MAGNIFY:.0f}")]
    x = x0 + 14
    for item in items:
        draw_legend(d, [item], x, y1 - 24)
        x += legend_extent([item])[0] + 14


def _error_panel(d: Drawing, box, k: float, err: RadialError) -> None:
    """The radial error (percent of the radius) against the angle."""
    x0, y0, x1, y1 = box
    headed_panel(d, box, "Radial error along the arc", "|B(t)| \u2212 1, in % of the radius")
    px0, py0, px1, py1 = (snap(v) for v in (x0 + 62, y0 + 80, x1 - 18, y1 - 52))
    top = math.ceil(err.max_error * 100 / 0.01 + 0.3) * 0.01  # axis top, percent
    d.rect(px0, py0, px1, py1, fill="white", edge=style.PANEL_EDGE, width=style.HAIR)

    def at(angle, pct):
        return (px0 + (px1 - px0) * angle / 90.0, py1 - (py1 - py0) * pct / top)

    steps = int(round(top / 0.01))
    for j in range(steps + 1):
        v = j * 0.01
        y = at(0, v)[1]
        if 0 < j < steps:
            d.line((px0, y), (px1, y), style.PANEL_EDGE, style.HAIR, cap="butt", crisp=True)
        d.text(f"{v:.2f}%", px0 - 8, y + 4, style.TINY, style.MUTED, anchor="end")
    for a in (0, 30, 45, 60, 90):
        x = at(a, 0)[0]
        if 0 < a < 90:
            d.line((x, py0), (x, py1), style.PANEL_EDGE, style.HAIR, cap="butt", crisp=True)
        d.text(f"{a}\u00b0", x, py1 + 16, style.TINY, style.MUTED, anchor="middle")
    d.text("angle along the quarter circle", (px0 + px1) / 2, py1 + 34, style.SMALL, style.INK,
           anchor="middle")
    limit = 0.06
    if limit <= top:
        y = at(0, limit)[1]
        d.line((px0, y), (px1, y), style.ERROR, style.HAIR, dash=(4, 3), cap="butt")
    curve = quarter(k)
    pts = curve.points(np.linspace(0, 1, 401))
    ang = np.degrees(np.arctan2(pts[:, 1], pts[:, 0]))
    pct = (np.hypot(pts[:, 0], pts[:, 1]) - 1) * 100
    line = np.column_stack([px0 + (px1 - px0) * ang / 90, py1 - (py1 - py0) * pct / top])
    d.polyline(line, style.ERROR, style.MEDIUM)
    lay = Layout((px0 + 2, py0 + 2, px1 - 2, py1 - 2))
    lay.avoid_polyline(line, 4.0)
    for a in err.angle_max:
        p = at(a, err.max_error * 100)
        d.dot(*p, style.DOT_MEDIUM, style.ERROR, edge="white", edge_width=1.25)
        lay.avoid_point(*p, style.DOT_LARGE)
    for a in err.angle_max:
        p = at(a, err.max_error * 100)
        lines = [(f"{err.max_error * 100:.5f}%", style.TINY, style.INK),
                 (f"at {a:.1f}\u00b0", style.TINY, style.MUTED)]
        box_ = lay.place(p, block_extent(lines), offsets=(5, 8, 12, 18), prefer=(0, -1))
        d.text_block(lines, box_, align_for(box_, p))


def _full_panel(d: Drawing, box, k: float) -> None:
    """The full circle: four cubics, their joins and control points."""
    x0, y0, x1, y1 = box
    headed_panel(d, box, "The full circle: four cubics", "4 end points, 8 control points")
    view = View((-1.0, -1.0, 1.0, 1.0), (x0 + 16, y0 + 62, x1 - 16, y1 - 16), pad=14)
    base = quarter(k).control_points
    quarters = []
    for q in range(4):
        c, s = math.cos(q * math.pi / 2), math.sin(q * math.pi / 2)
        rot = base @ np.array([[c, s], [-s, c]])
        quarters.append(view(rot))
    for P in quarters:
        d.line(P[0], P[1], style.HANDLE, style.THIN)
        d.line(P[3], P[2], style.HANDLE, style.THIN)
    for q, P in enumerate(quarters):
        d.curve(P, (style.CURVE, style.CURVE_ALT)[q % 2], style.BOLD)
    for P in quarters:
        for p in P[1:3]:
            d.square(*p, style.DOT_SMALL + 1.0, "white", edge=style.CONTROL, edge_width=style.THIN)
        d.dot(*P[0], style.DOT_MEDIUM, style.INK, edge="white", edge_width=1.25)


def circle(k: float = CIRCLE_K, width: float = 920, height: float = 400, scale: float = 1.0):
    """The circle figure (Canvas): the quarter circle and its cubic with the
    magnified error, the error plotted against the angle with its measured
    maximum printed, and the full circle of four cubics."""
    err = radial_error(k)
    check_canvas("circle", width, height, scale)
    d = Drawing(width, height, scale)
    d.text("A circle from cubic B\u00e9zier curves", style.MARGIN,
           style.MARGIN + cap_height(style.TITLE), style.TITLE, style.INK)
    caption = error_caption(err)
    d.text(caption, width - style.MARGIN, style.MARGIN + cap_height(style.TITLE), style.LABEL,
           style.ERROR, anchor="end")
    top, bottom = style.MARGIN + 36, height - style.MARGIN
    gap = 14.0
    avail = width - 2 * style.MARGIN - 2 * gap
    w_side = (bottom - top) * 0.86
    w_err = avail - 2 * w_side
    xa = style.MARGIN
    _quarter_panel(d, (xa, top, xa + w_side, bottom), k, err)
    xb = xa + w_side + gap
    _error_panel(d, (xb, top, xb + w_err, bottom), k, err)
    xc = xb + w_err + gap
    _full_panel(d, (xc, top, xc + w_side, bottom), k)
    d.canvas.figure_data = {"radial_error": err, "caption": caption}
    return d.canvas
