"""Easing: a CSS timing curve and the motion it produces.

A CSS ``cubic-bezier(x1, y1, x2, y2)`` is the cubic with control points
(0, 0), (x1, y1), (x2, y2), (1, 1) read as progress (y) against time (x);
``bezraster.timing`` evaluates it (solve x(t) = time, return y(t)).  The
left of the figure plots it, with its two control points and the linear
timing as a dashed reference; dots mark equal steps of time.  The right
moves a marker along a path, its arc length proportional to progress
(so all the unevenness comes from the timing, none from the path's own
speed): the still shows the marker at the same equal steps of time, the
animation moves it.  A second strip shows linear timing for comparison.

Progress outside [0, 1] (allowed when y1 or y2 are) continues the path
along its end tangent, and the plot's progress axis grows to show it.
"""

from __future__ import annotations

import math
import re

import numpy as np

from ..bezier import Bezier
from ..timing import NAMED, cubic_bezier
from . import style
from .draw import Drawing, View, block_extent, cap_height, check_canvas, number, snap
from .layout import Layout, align_for
from .legend import legend_row
from .motion import _with_alpha

#: The path the marker follows (user coordinates, y up): a gentle wave.
PATH = ((0, 0), (110, 70), (250, -70), (360, 0))
SNAPSHOTS = 10  # equal time steps in the still


def parse_timing(spec) -> tuple[str, tuple[float, float, float, float]]:
    """(display name, control values) from a CSS keyword, "cubic-bezier(a, b,
    c, d)", "a,b,c,d" or a 4-sequence; ValueError (from ``cubic_bezier``
    for x1, x2 outside [0, 1]) otherwise."""
    if isinstance(spec, str):
        text = spec.strip().lower()
        if text in NAMED:
            return text, NAMED[text]
        m = re.fullmatch(r"(?:cubic-bezier\()?\s*([^,()]+),([^,()]+),([^,()]+),([^,()]+)\)?",
                         text)
        if not m:
            raise ValueError(f"easing: timing {spec!r} is not a CSS keyword "
                             f"({', '.join(NAMED)}) or cubic-bezier(x1, y1, x2, y2)")
        try:
            values = tuple(float(v) for v in m.groups())
        except ValueError:
            raise ValueError(f"easing: timing {spec!r} has a value that is not a number") from None
    else:
        try:
            values = tuple(float(v) for v in spec)
        except (TypeError, ValueError):
            raise ValueError(f"easing: timing {spec!r} is not 4 numbers") from None
        if len(values) != 4:
            raise ValueError(f"easing: timing needs 4 numbers (x1, y1, x2, y2), got {len(values)}")
    cubic_bezier(*values)  # refuses x1, x2 outside [0, 1] and non-finite values
    return "", values


def _css(values) -> str:
    return "cubic-bezier(" + ", ".join(number(v, 3) for v in values) + ")"


class _Track:
    """The marker's path, by arc length; progress p puts the marker at arc
    length p L (beyond the ends along the end tangents)."""

    def __init__(self, progress_range, region):
        self.curve = Bezier(PATH)
        self.total = self.curve.length()
        lo, hi = progress_range
        ends = [self._user_point(lo), self._user_point(hi)]
        box = self.curve.bounds()
        xs = [box[0], box[2]] + [p[0] for p in ends]
        ys = [box[1], box[3]] + [p[1] for p in ends]
        self.view = View((min(xs), min(ys), max(xs), max(ys)), region, pad=10)
        self.range = (lo, hi)

    def draw(self, d: Drawing) -> None:
        """The path, and dashed end tangents where progress overshoots."""
        d.curve(self.view(self.curve.control_points), style.FAINT, style.MEDIUM + 1.0)
        lo, hi = self.range
        for over, end in ((lo, 0.0), (hi, 1.0)):
            if over != end:
                d.line(self.point(end), self.point(over), style.FAINT, style.REGULAR,
                       dash=style.DASHED, cap="butt")

    def _user_point(self, progress: float) -> np.ndarray:
        ctrl = self.curve.control_points
        if progress < 0 or progress > 1:
            end, inner = (ctrl[0], ctrl[1]) if progress < 0 else (ctrl[3], ctrl[2])
            u = (inner - end) if progress < 0 else (end - inner)
            u = u / math.hypot(*u)
            over = progress if progress < 0 else progress - 1
            return end + u * over * self.total
        return np.array(self.curve.point(self.curve.t_at_length(progress * self.total)))

    def point(self, progress: float) -> np.ndarray:
        return self.view(self._user_point(progress))


class _Scene:
    def __init__(self, values, name: str, width: float, height: float):
        self.values = values
        self.name = name
        self.timing = cubic_bezier(*values)
        self.curve = Bezier([(0, 0), values[:2], values[2:], (1, 1)])
        ys = self.curve.points(np.linspace(0, 1, 401))[:, 1]
        # The progress axis shows [0, 1], any overshoot, and the control points.
        self.ylo = min(0.0, float(ys.min()), values[1], values[3])
        self.yhi = max(1.0, float(ys.max()), values[1], values[3])
        self.width, self.height = width, height
        top = style.MARGIN + 44
        side = min(height - top - style.MARGIN - 90, 320.0)
        px0 = style.MARGIN + 52
        # Corners on pixel centres, so the box outline is crisp and the data
        # (mapped through the same corners) meets it exactly.
        self.plot = tuple(snap(v) for v in (px0, top + 14, px0 + side, top + 14 + side))
        px0, py0, px1, py1 = self.plot
        self.sx = px1 - px0
        self.sy = (py1 - py0) / (self.yhi - self.ylo)
        rx0, rx1 = px1 + 56, width - style.MARGIN
        ry0, ry1 = py0 - 14, py1 + 40
        mid = (ry0 + ry1) / 2
        self.rows = [(rx0, ry0, rx1, mid - 8), (rx0, mid + 8, rx1, ry1)]
        ranges = [(min(0.0, float(ys.min())), max(1.0, float(ys.max()))), (0.0, 1.0)]
        self.tracks = [_Track(r, (x0 + 16, y0 + 34, x1 - 16, y1 - 26))
                       for r, (x0, y0, x1, y1) in zip(ranges, self.rows)]

    def to_plot(self, time, progress):
        px0, _, _, py1 = self.plot
        return np.array([px0 + time * self.sx, py1 - (progress - self.ylo) * self.sy])

    def title(self) -> str:
        css = _css(self.values)
        return f"Easing: {self.name} = {css}" if self.name else f"Easing: {css}"

    def draw_plot(self, d: Drawing, snapshots: int) -> Layout:
        px0, py0, px1, py1 = self.plot
        lay = Layout((px0 + 2, py0 - 30, px1 + 50, py1 - 2))
        d.rect(px0, py0, px1, py1, fill="white", edge=style.PANEL_EDGE, width=style.HAIR)
        for v in (0.25, 0.5, 0.75):
            x = px0 + v * self.sx
            d.line((x, py0), (x, py1), style.PANEL_EDGE, style.HAIR, cap="butt", crisp=True)
        for v in np.arange(math.ceil(self.ylo * 4), math.floor(self.yhi * 4) + 1) / 4:
            y = self.to_plot(0, v)[1]
            d.line((px0, y), (px1, y), style.PANEL_EDGE, style.HAIR, cap="butt", crisp=True)
        for v in (0.0, 0.5, 1.0):
            p = self.to_plot(v, self.ylo)
            d.text(number(v), p[0], py1 + 16, style.SMALL, style.MUTED, anchor="middle")
        for v in sorted({0.0, 0.5, 1.0, round(self.ylo, 2), round(self.yhi, 2)}):
            y = self.to_plot(0, v)[1]
            d.text(number(v), px0 - 8, y + 4, style.SMALL, style.MUTED, anchor="end")
        d.text("time", (px0 + px1) / 2, py1 + 36, style.SMALL, style.INK, anchor="middle")
        d.text("progress", px0 - 34, (py0 + py1) / 2, style.SMALL, style.INK, anchor="middle",
               vertical=True)
        d.line(self.to_plot(0, 0), self.to_plot(1, 1), style.FAINT, style.THIN,
               dash=style.DASHED, cap="butt")
        ctrl = np.array([self.to_plot(*p) for p in self.curve.control_points])
        d.line(ctrl[0], ctrl[1], style.HANDLE, style.REGULAR)
        d.line(ctrl[3], ctrl[2], style.HANDLE, style.REGULAR)
        d.curve(ctrl, style.CURVE, style.BOLD)
        lay.avoid_polyline([self.to_plot(*p) for p in self.curve.points(np.linspace(0, 1, 101))],
                           5.0, 10.0)
        lay.avoid_polyline(ctrl, 3.0, 6.0)
        lay.avoid_polyline([self.to_plot(0, 0), self.to_plot(1, 1)], 2.0, 2.0)
        for k in range(snapshots + 1 if snapshots else 0):
            time = k / snapshots
            d.dot(*self.to_plot(time, float(self.timing(time))), style.DOT_MEDIUM,
                  style.CURVE_ALT, edge="white", edge_width=1.25)
        for p in ctrl[[0, 3]]:
            d.dot(*p, style.DOT_MEDIUM, style.INK, edge="white", edge_width=1.25)
        for i in (1, 2):
            d.square(*ctrl[i], style.DOT_MEDIUM + 0.5, "white", edge=style.CONTROL,
                     edge_width=style.REGULAR)
            lay.avoid_point(*ctrl[i], style.DOT_LARGE + 2)
        centre = self.to_plot(0.5, 0.5)
        for i in (1, 2):
            p = ctrl[i]
            lines = [(f"P_{i}  ({number(self.values[2 * i - 2], 3)}, "
                      f"{number(self.values[2 * i - 1], 3)})", style.SMALL, style.INK)]
            box = lay.place(p, block_extent(lines), offsets=(7, 11, 16, 24),
                            prefer=p - centre)
            d.text_block(lines, box, align_for(box, p))
        return lay

    def draw_legend(self, d: Drawing, still: bool) -> None:
        items = [("curve", "progress against time"), ("control", "control points"),
                 ("dashed_reference", "linear timing")]
        items.append(("timed", "equal steps of time") if still else ("timed", "now"))
        legend_row(d, items, self.height - style.MARGIN - 12)

    def draw_rows(self, d: Drawing, shown: float | None, snapshots: int) -> None:
        """Both strips; ``shown`` None: the still (markers at each snapshot),
        else the animation's time (marker there, trail of snapshots before)."""
        labels = (self.name or "this timing", "linear, for comparison")
        timings = (self.timing, cubic_bezier(0, 0, 1, 1))
        colors = (style.CURVE_ALT, style.MUTED)
        for i, ((x0, y0, x1, y1), track) in enumerate(zip(self.rows, self.tracks)):
            d.rect(x0, y0, x1, y1, fill=style.PANEL, edge=style.PANEL_EDGE, width=style.HAIR)
            d.text(f"{labels[i]}: the marker at equal steps of time" if shown is None
                   else labels[i], x0 + 12, y0 + 12 + cap_height(style.SMALL), style.SMALL,
                   style.INK)
            track.draw(d)
            times = np.arange(snapshots + 1) / snapshots
            if shown is not None:
                times = np.append(times[times < shown], shown)
            for k, time in enumerate(times):
                p = track.point(float(timings[i](time)))
                last = k == len(times) - 1 and shown is not None
                if last:
                    d.dot(*p, style.DOT_LARGE + 1.0, colors[i], edge="white", edge_width=1.75)
                else:
                    d.dot(*p, style.DOT_MEDIUM, _with_alpha(colors[i], 0.75 if shown is None
                                                            else 0.45),
                          edge="white", edge_width=style.HAIR)
            if shown is None:
                lay = Layout((x0 + 4, y0 + 26, x1 - 4, y1 - 4))
                lay.avoid_polyline(track.view(track.curve.points(np.linspace(0, 1, 101))), 4.0)
                for time in times:
                    lay.avoid_point(*track.point(float(timings[i](time))), style.DOT_MEDIUM + 1)
                for time in (0.0, 1.0):
                    p = track.point(float(timings[i](time)))
                    text = f"time {number(time)}"
                    box = lay.place(p, block_extent([(text, style.TINY, None)]),
                                    offsets=(5, 8, 12), prefer=(0, 1))
                    d.text_block([(text, style.TINY, style.MUTED)], box, align_for(box, p))


def easing(timing="ease", width: float = 880, height: float = 450, scale: float = 1.0):
    """The still: the timing curve plotted, and the marker strips at equal
    steps of time.  ``timing``: a CSS keyword, "cubic-bezier(...)" or 4 numbers."""
    check_canvas("easing", width, height, scale)
    name, values = parse_timing(timing)
    scene = _Scene(values, name, width, height)
    d = Drawing(width, height, scale)
    d.text(scene.title(), style.MARGIN, style.MARGIN + cap_height(style.TITLE), style.TITLE,
           style.INK)
    scene.draw_plot(d, SNAPSHOTS)
    scene.draw_rows(d, None, SNAPSHOTS)
    scene.draw_legend(d, still=True)
    return d.canvas


def easing_frames(timing="ease", frames: int = 48, width: float = 880, height: float = 450,
                  scale: float = 1.0) -> list:
    """The animation: a cursor runs along the timing curve, the markers move."""
    check_canvas("easing", width, height, scale)
    if isinstance(frames, bool) or not isinstance(frames, int) or not 2 <= frames <= 1000:
        raise ValueError(f"easing: frames={frames!r} must be an integer from 2 to 1000")
    name, values = parse_timing(timing)
    scene = _Scene(values, name, width, height)
    out = []
    for f in range(frames):
        time = f / (frames - 1)
        d = Drawing(width, height, scale)
        d.text(scene.title(), style.MARGIN, style.MARGIN + cap_height(style.TITLE),
               style.TITLE, style.INK)
        scene.draw_plot(d, 0)
        p = scene.to_plot(time, float(scene.timing(time)))
        px0, py0, px1, py1 = scene.plot
        d.line((p[0], py1), p, style.CURVE_ALT, style.HAIR, dash=(3, 3), cap="butt")
        d.line((px0, p[1]), p, style.CURVE_ALT, style.HAIR, dash=(3, 3), cap="butt")
        d.dot(*p, style.DOT_LARGE, style.CURVE_ALT, edge="white", edge_width=1.5)
        scene.draw_rows(d, time, frames - 1)
        scene.draw_legend(d, still=False)
        out.append(d.canvas)
    return out
