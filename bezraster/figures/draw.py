"""Drawing primitives the figures share: a Canvas seen in logical pixels.

A ``Drawing`` wraps a ``Canvas`` of ``scale`` times the logical size.
Figures give every coordinate, width and text size in logical pixels; the
drawing maps paths by the matrix (scale, 0, 0, scale, 0, 0) and multiplies
widths and text sizes by ``scale``.  Mapping the path instead of passing the
transform to ``Canvas.stroke`` gives the same pixels for a uniform scale and
keeps one code path.

Text is a tiny markup on top of ``bezraster.text``: ``_x`` or ``_{xy}`` is a
subscript and ``^3`` or ``^{10}`` a superscript (70% size, shifted), because
the bundled font has subscript digits but no subscript x or y, and figure
labels need both (``P_0``, ``a_x``).  Everything else is literal text.

Every text drawn is recorded in ``Drawing.labels`` (text and logical ink
box) and the finished canvas carries them as ``canvas.figure_labels``, so
tests can read what a figure printed and check that labels do not overlap.
"""

from __future__ import annotations

import math
import re
from typing import NamedTuple, Sequence

import numpy as np

from ..canvas import Canvas
from ..path import Path
from ..text import load_font, measure_text, text_path
from . import style

_SUB, _SUP = 0.7, 0.7            # script size, relative
_SUB_DROP, _SUP_RISE = 0.22, 0.40  # baseline shift, relative to the main size
_MARKUP = re.compile(r"([_^])(\{[^}]*\}|.)")


class Run(NamedTuple):
    text: str
    size: float   # em size, logical px
    rise: float   # baseline shift, logical px, y down (negative: up)


def runs(markup: str, size: float) -> list[Run]:
    """Split markup into runs of plain text, subscripts and superscripts."""
    out: list[Run] = []
    pos = 0
    for m in _MARKUP.finditer(markup):
        if m.start() > pos:
            out.append(Run(markup[pos:m.start()], size, 0.0))
        body = m.group(2)
        body = body[1:-1] if body.startswith("{") else body
        if m.group(1) == "_":
            out.append(Run(body, size * _SUB, size * _SUB_DROP))
        else:
            out.append(Run(body, size * _SUP, -size * _SUP_RISE))
        pos = m.end()
    if pos < len(markup):
        out.append(Run(markup[pos:], size, 0.0))
    return out


def plain(markup: str) -> str:
    """The markup's text without the markup characters."""
    return "".join(r.text for r in runs(markup, 1.0))


class TextExtent(NamedTuple):
    """A markup string's advance and ink box relative to its pen origin
    (baseline at y = 0, start at x = 0), logical px."""

    advance: float
    ink: tuple[float, float, float, float]


def measure(markup: str, size: float) -> TextExtent:
    """Advance and ink box of one line of markup."""
    x = 0.0
    boxes = []
    for run in runs(markup, size):
        m = measure_text(run.text, run.size, x, run.rise)
        if m.ink is not None:
            boxes.append(m.ink)
        x += m.advance
    if not boxes:
        font = load_font()
        cap = font.cap_height * size / font.units_per_em
        return TextExtent(x, (0.0, -cap, x, 0.0))
    b = np.array(boxes)
    return TextExtent(x, (float(b[:, 0].min()), float(b[:, 1].min()),
                          float(b[:, 2].max()), float(b[:, 3].max())))


def cap_height(size: float) -> float:
    font = load_font()
    return font.cap_height * size / font.units_per_em


class Drawing:
    """A canvas of (width * scale) x (height * scale) pixels, drawn in logical px."""

    def __init__(self, width: float, height: float, scale: float = 1.0,
                 background=style.BACKGROUND):
        self.width, self.height, self.scale = float(width), float(height), float(scale)
        self.canvas = Canvas(max(1, round(width * scale)), max(1, round(height * scale)),
                             background)
        self.labels: list[tuple[str, tuple[float, float, float, float]]] = []
        self.canvas.figure_labels = self.labels

    # ------------------------------------------------------------ geometry
    def _device(self, path: Path) -> Path:
        s = self.scale
        return path if s == 1.0 else path.transformed((s, 0.0, 0.0, s, 0.0, 0.0))

    def fill(self, path: Path, color, fill_rule: str = "nonzero") -> "Drawing":
        self.canvas.fill(self._device(path), color, fill_rule=fill_rule)
        return self

    def stroke(self, path: Path, color, width: float = style.REGULAR, dash=None,
               cap: str = "round", join: str = "round", dash_offset: float = 0.0) -> "Drawing":
        s = self.scale
        dev_dash = None if dash is None else [d * s for d in dash]
        dev_width = width * s
        if abs(dev_width - 1.0) < 0.02:
            # At most 1 device px is a hairline (drawn differently); keep
            # clear of that switch so rounding cannot flip it.
            dev_width = 1.02
        args = dict(width=dev_width, join=join, cap=cap, dash=dev_dash,
                    dash_offset=dash_offset * s)
        self.canvas.stroke(self._device(path), color, **args)
        return self

    def polyline(self, points, color, width: float = style.REGULAR, dash=None,
                 closed: bool = False, cap: str = "round", join: str = "round") -> "Drawing":
        pts = np.asarray(points, dtype=float)
        path = Path().move_to(*pts[0])
        for p in pts[1:]:
            path.line_to(*p)
        if closed:
            path.close()
        return self.stroke(path, color, width, dash=dash, cap=cap, join=join)

    def line(self, p, q, color, width: float = style.REGULAR, dash=None,
             cap: str = "round", crisp: bool = False) -> "Drawing":
        """A segment; ``crisp``: an axis-aligned line is moved to the nearest
        pixel centre (see ``snap``) so that a 1 px line covers one pixel
        column fully instead of two by half."""
        if crisp:
            p, q = list(p), list(q)
            for i in (0, 1):
                if p[i] == q[i]:
                    p[i] = q[i] = snap(p[i])
        return self.polyline([p, q], color, width, dash=dash, cap=cap)

    def curve(self, control_points, color, width: float = style.BOLD, dash=None) -> "Drawing":
        """One Bezier of any degree from its (logical) control points."""
        return self.stroke(Path.from_curves([np.asarray(control_points, float)]), color, width,
                           dash=dash)

    def polygon(self, points, color) -> "Drawing":
        pts = np.asarray(points, dtype=float)
        path = Path().move_to(*pts[0])
        for p in pts[1:]:
            path.line_to(*p)
        return self.fill(path.close(), color)

    def rect(self, x0: float, y0: float, x1: float, y1: float, fill=None, edge=None,
             width: float = style.HAIR, dash=None, crisp: bool = True) -> "Drawing":
        """A rectangle, filled and/or outlined; ``crisp`` snaps an outlined
        rectangle's sides to pixel centres (see ``snap``)."""
        if crisp and edge is not None:
            x0, y0, x1, y1 = (snap(v) for v in (x0, y0, x1, y1))
        path = Path.rect(x0, y0, x1 - x0, y1 - y0)
        if fill is not None:
            self.fill(path, fill)
        if edge is not None:
            # A snapped rectangle has whole-pixel sides, so a dash boundary
            # could fall exactly on a corner or the closing point, where the
            # tiniest rounding decides whether a miter is drawn; an offset
            # of half a pixel keeps every dash boundary off whole lengths.
            offset = 0.5 if crisp and dash else 0.0
            self.stroke(path, edge, width, dash=dash, cap="butt", join="miter",
                        dash_offset=offset)
        return self

    def dot(self, x: float, y: float, r: float, color, edge=None,
            edge_width: float = style.THIN) -> "Drawing":
        """A filled disc, optionally ringed (the ring's outer edge at r)."""
        if edge is None:
            return self.fill(Path.circle(x, y, r), color)
        self.fill(Path.circle(x, y, r - edge_width / 2), color)
        return self.stroke(Path.circle(x, y, r - edge_width / 2), edge, edge_width)

    def square(self, x: float, y: float, half: float, color, edge=None,
               edge_width: float = style.THIN) -> "Drawing":
        """A filled square marker centred on (x, y), optionally outlined."""
        inset = 0.0 if edge is None else edge_width / 2
        h = half - inset
        path = Path.rect(x - h, y - h, 2 * h, 2 * h)
        self.fill(path, color)
        if edge is not None:
            self.stroke(path, edge, edge_width, join="miter", cap="butt")
        return self

    def arrow_head(self, tip, direction, color, length: float = 9.0,
                   half_width: float = 4.0) -> "Drawing":
        """A filled triangular arrow head with its tip at ``tip``."""
        d = np.asarray(direction, float)
        n = math.hypot(*d)
        if n == 0:
            return self
        d = d / n
        perp = np.array([-d[1], d[0]])
        tip = np.asarray(tip, float)
        base = tip - d * length
        return self.polygon([tip, base + perp * half_width, base - perp * half_width], color)

    # ---------------------------------------------------------------- text
    def text(self, markup: str, x: float, y: float, size: float = style.LABEL,
             color=style.INK, anchor: str = "start",
             vertical: bool = False) -> tuple[float, float, float, float]:
        """Draw one line of markup with its baseline at y; returns its ink box.

        ``anchor``: which end (or the middle) of the line is at x.
        ``vertical``: turned 90 degrees counter-clockwise about (x, y), read
        bottom to top (an axis title beside a vertical axis).
        """
        ext = measure(markup, size)
        x0 = -{"start": 0.0, "middle": ext.advance / 2, "end": ext.advance}[anchor]
        s = self.scale
        path = Path()
        pen = x0
        for run in runs(markup, size):  # laid out at the origin, then placed
            if run.text.strip():
                path.extend(text_path(run.text, run.size * s, pen * s, run.rise * s))
            pen += measure_text(run.text, run.size).advance
        ix0, iy0, ix1, iy1 = x0 + ext.ink[0], ext.ink[1], x0 + ext.ink[2], ext.ink[3]
        if vertical:  # (u, v) -> (x + v, y - u)
            matrix = (0.0, -1.0, 1.0, 0.0, x * s, y * s)
            box = (x + iy0, y - ix1, x + iy1, y - ix0)
        else:
            matrix = (1.0, 0.0, 0.0, 1.0, x * s, y * s)
            box = (x + ix0, y + iy0, x + ix1, y + iy1)
        if not path.is_empty():
            self.canvas.fill(path.transformed(matrix), color)
        self.labels.append((plain(markup), box))
        return box

    def text_block(self, lines: Sequence[tuple[str, float, object]], box, align: str = "start",
                   leading: float = 1.3) -> None:
        """Draw lines of (markup, size, color) so their ink fills ``box`` as
        ``block_extent`` measured it; ``align`` is start, middle or end."""
        x0, y0, x1, _ = box
        y = y0
        for i, (markup, size, color) in enumerate(lines):
            y += cap_height(size) if i == 0 else size * leading
            ext = measure(markup, size)
            x = {"start": x0 - ext.ink[0], "middle": (x0 + x1) / 2 - ext.advance / 2,
                 "end": x1 - ext.ink[2]}[align]
            self.text(markup, x, y, size, color)


def block_extent(lines: Sequence[tuple[str, float, object]], leading: float = 1.3):
    """(width, height) of a text block drawn by ``Drawing.text_block``: lines
    stacked at ``leading`` x size, the first line's cap height at the top, the
    last line's lowest ink at the bottom."""
    width, y, bottom = 0.0, 0.0, 0.0
    for i, (markup, size, _) in enumerate(lines):
        y += cap_height(size) if i == 0 else size * leading
        ext = measure(markup, size)
        width = max(width, ext.ink[2] - ext.ink[0])
        bottom = max(bottom, y + ext.ink[3])
    return width, bottom


def snap(v: float) -> float:
    """The pixel centre at or below v (logical px).  A line of about 1 px
    centred there covers one pixel column at 1x, and two whole device
    columns at 2x (the centre maps to a device pixel boundary)."""
    return math.floor(v) + 0.5


class View:
    """Maps user coordinates (y up, as in PostScript) into a box of the
    drawing (y down), uniformly scaled and centred: ``view(points)``."""

    def __init__(self, bounds, region, pad: float = 0.0, y_up: bool = True):
        bx0, by0, bx1, by1 = bounds
        rx0, ry0, rx1, ry1 = region
        w, h = max(bx1 - bx0, 1e-12), max(by1 - by0, 1e-12)
        avail_w, avail_h = rx1 - rx0 - 2 * pad, ry1 - ry0 - 2 * pad
        self.k = min(avail_w / w, avail_h / h)
        self.y_up = y_up
        cx, cy = (bx0 + bx1) / 2, (by0 + by1) / 2
        self.cx, self.cy = cx, cy
        self.ox, self.oy = (rx0 + rx1) / 2, (ry0 + ry1) / 2

    def __call__(self, points) -> np.ndarray:
        p = np.asarray(points, dtype=float)
        x = self.ox + (p[..., 0] - self.cx) * self.k
        dy = (p[..., 1] - self.cy) * self.k
        y = self.oy - dy if self.y_up else self.oy + dy
        return np.stack([x, y], axis=-1)

    def vector(self, v) -> np.ndarray:
        """A direction (not a point) mapped: scaled, y flipped."""
        v = np.asarray(v, dtype=float)
        return np.stack([v[..., 0] * self.k, (-1 if self.y_up else 1) * v[..., 1] * self.k],
                        axis=-1)


def number(v: float, digits: int = 2) -> str:
    """A coordinate as a label shows it: integers plainly, else up to
    ``digits`` decimals, a true minus sign."""
    if abs(v - round(v)) < 10 ** -(digits + 1) / 2:
        s = str(int(round(v)))
    else:
        s = f"{v:.{digits}f}".rstrip("0").rstrip(".")
    if s in ("-0", "0"):
        s = "0"
    return s.replace("-", "\u2212")


def point_text(p) -> str:
    return f"({number(p[0])}, {number(p[1])})"


def check_canvas(where: str, width, height, scale) -> None:
    """Refuse sizes a figure cannot be laid out in, and silly scales."""
    for what, v, lo in (("width", width, 200), ("height", height, 150)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not lo <= v <= 4000:
            raise ValueError(f"{where}: {what}={v!r} must be a number from {lo} to 4000")
    if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not 0 < scale <= 8:
        raise ValueError(f"{where}: scale={scale!r} must be a number in (0, 8]")
