"""Motion along a curve: equal steps of t against equal steps of arc length.

Stepping t evenly does not move a marker evenly: the distance covered per
step is the speed |B'(t)| times the step, and the speed varies along the
curve (it is 3 |P1 - P0| at the start and 3 |P3 - P2| at the end of a
cubic).  Constant speed needs the arc-length parameterisation: the k-th of
n positions is at t_k = t_at_length(k L / n), L the curve's length
(``Bezier.t_at_length``, Newton on the arc-length integral).

Two panels side by side show the same curve traversed both ways, each with
the trail of its past positions and, under it, the length of each step
(one bar per step, the same scale in both panels): uneven on the left, flat
on the right.  ``motion`` is the still (all positions as ticks),
``motion_frames`` the animation frames (save them with ``figures.save``).
"""

from __future__ import annotations

import numpy as np

from ..bezier import Bezier
from ..color import parse_color
from . import style
from .draw import Drawing, View, cap_height, check_canvas
from .legend import headed_panel

#: An arch with a long first handle and a short last one: the speed drops
#: about threefold from the start to the end.
DEFAULT_POINTS = ((0, 20), (120, 300), (380, 120), (400, 40))

PANEL_TITLES = ("Equal steps of t", "Equal steps of arc length")
COLORS = (style.CURVE_ALT, style.CURVE)


def motion_ticks(points, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """Parameters of steps + 1 positions: (equal steps of t, equal steps of
    arc length).  The second are ``t_at_length(k L / steps)``."""
    curve = Bezier(points)
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
        raise ValueError(f"motion: steps={steps!r} must be a positive integer")
    even_t = np.linspace(0.0, 1.0, steps + 1)
    total = curve.length()
    even_s = np.array([curve.t_at_length(total * k / steps) for k in range(steps + 1)])
    return even_t, even_s


def _with_alpha(color, alpha: float):
    r, g, b, a = parse_color(color)
    return (r, g, b, a * alpha)


class _Scene:
    """Layout shared by the still and every frame: panel boxes, the view
    of the curve in each panel, the step-length chart geometry."""

    def __init__(self, points, width: float, height: float):
        self.curve = Bezier(points)
        self.width, self.height = width, height
        gap = 16.0
        top = style.MARGIN + 36
        w = (width - 2 * style.MARGIN - gap) / 2
        self.panels = [(style.MARGIN + i * (w + gap), top, style.MARGIN + i * (w + gap) + w,
                        height - style.MARGIN) for i in range(2)]
        self.chart_h = max(40.0, (height - top - style.MARGIN) * 0.2)
        ctrl = self.curve.control_points
        box = self.curve.bounds()
        bounds = (box[0], box[1], box[2], box[3])
        self.views = []
        for x0, y0, x1, y1 in self.panels:
            plot = (x0 + 12, y0 + 58, x1 - 12, y1 - self.chart_h - 30)
            self.views.append(View(bounds, plot, pad=12))
        self.curve_pts = [v(ctrl) for v in self.views]

    def positions(self, ts_pair):
        return [v(self.curve.points(ts)) for v, ts in zip(self.views, ts_pair)]

    def notes(self, px_steps) -> tuple[str, str]:
        """What each panel shows, from the measured step lengths (px)."""
        a, b = px_steps
        return (f"uneven speed: steps from {a.min():.1f} to {a.max():.1f} px",
                f"constant speed: every step {b.mean():.1f} px")

    def draw_base(self, d: Drawing, title: str, notes) -> None:
        d.text(title, style.MARGIN, style.MARGIN + cap_height(style.TITLE), style.TITLE, style.INK)
        for i, (x0, y0, x1, y1) in enumerate(self.panels):
            headed_panel(d, (x0, y0, x1, y1), PANEL_TITLES[i], notes[i], COLORS[i])
            d.curve(self.curve_pts[i], style.FAINT, style.MEDIUM + 1.0)

    def chart(self, d: Drawing, i: int, steps: np.ndarray, shown: int, scale_max: float) -> None:
        """Bars of the first ``shown`` step lengths (px) in panel i's chart."""
        x0, _, x1, y1 = self.panels[i]
        cx0, cx1 = x0 + 14, x1 - 14
        base = y1 - 26
        top = base - self.chart_h
        d.text("length of each step", cx0, top - 6, style.TINY, style.MUTED)
        n = len(steps)
        pitch = (cx1 - cx0) / n
        bar_w = max(1.0, pitch * 0.7)
        color = COLORS[i]
        for k in range(min(shown, n)):
            h = self.chart_h * steps[k] / scale_max
            bx = cx0 + k * pitch + (pitch - bar_w) / 2
            d.rect(bx, base - h, bx + bar_w, base, fill=_with_alpha(color, 0.8))
        d.line((cx0, base), (cx1, base), style.MUTED, style.HAIR, cap="butt", crisp=True)
        ratio = steps.max() / steps.min() if steps.min() > 0 else float("inf")
        note = (f"longest / shortest = {ratio:.2f}" if shown >= n else "")
        if note:
            d.text(note, cx1, base + 16, style.TINY, style.MUTED, anchor="end")


def _step_lengths(curve: Bezier, ts: np.ndarray) -> np.ndarray:
    """Arc length of each step between consecutive parameters: differences
    of the length from the start, s(t) = length of split(t)[0]."""
    s = [0.0 if t <= 0 else curve.length() if t >= 1 else curve.split(float(t))[0].length()
         for t in ts]
    return np.diff(np.array(s))


def _marker(d: Drawing, p, color) -> None:
    d.dot(*p, style.DOT_LARGE + 1.0, color, edge="white", edge_width=1.75)


def motion(points=DEFAULT_POINTS, steps: int = 16, width: float = 880, height: float = 420,
           scale: float = 1.0, title: str = "Moving along a B\u00e9zier curve"):
    """The still: both panels with all ``steps + 1`` positions as ticks."""
    check_canvas("motion", width, height, scale)
    scene = _Scene(points, width, height)
    ts_pair = motion_ticks(points, steps)
    d = Drawing(width, height, scale)
    pos = scene.positions(ts_pair)
    lengths = [_step_lengths(scene.curve, ts) for ts in ts_pair]
    # Pixel step lengths on the drawing (both views have the same scale).
    px = [l * scene.views[0].k for l in lengths]
    scene.draw_base(d, title, scene.notes(px))
    scale_max = max(float(p.max()) for p in px)
    for i in range(2):
        vel = scene.views[i].vector(scene.curve.derivative().points(ts_pair[i]))
        for p, v in zip(pos[i], vel):
            nv = np.hypot(*v)
            if nv > 0:
                nrm = np.array([-v[1], v[0]]) / nv
                d.line(p - nrm * 7, p + nrm * 7, COLORS[i], style.REGULAR, cap="butt")
        for p in pos[i][[0, -1]]:
            _marker(d, p, COLORS[i])
        scene.chart(d, i, px[i], len(px[i]), scale_max)
    d.canvas.figure_data = {"ticks": ts_pair, "step_lengths": lengths}
    return d.canvas


def motion_frames(points=DEFAULT_POINTS, frames: int = 48, width: float = 880,
                  height: float = 420, scale: float = 1.0,
                  title: str = "Moving along a B\u00e9zier curve") -> list:
    """The animation: one Canvas per frame, the markers at equal steps of
    t (left) and of arc length (right), trails behind them."""
    check_canvas("motion", width, height, scale)
    if isinstance(frames, bool) or not isinstance(frames, int) or not 2 <= frames <= 1000:
        raise ValueError(f"motion: frames={frames!r} must be an integer from 2 to 1000")
    scene = _Scene(points, width, height)
    ts_pair = motion_ticks(points, frames - 1)
    pos = scene.positions(ts_pair)
    px = [_step_lengths(scene.curve, ts) * scene.views[0].k for ts in ts_pair]
    scale_max = max(float(p.max()) for p in px)
    out = []
    for f in range(frames):
        d = Drawing(width, height, scale)
        scene.draw_base(d, title, scene.notes(px))
        for i in range(2):
            for j in range(f):  # the trail (one alpha: frames differ only near the marker)
                d.dot(*pos[i][j], style.DOT_SMALL + 0.5, _with_alpha(COLORS[i], 0.6))
            _marker(d, pos[i][f], COLORS[i])
            scene.chart(d, i, px[i], f, scale_max)
        out.append(d.canvas)
    return out
