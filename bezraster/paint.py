"""Paints beyond flat colour: gradients and blend modes.

Wherever a colour is accepted (Canvas.fill, Canvas.stroke, scenes) a
gradient is too::

    br.LinearGradient(start, end, stops, spread="pad", transform=None)
    br.RadialGradient(center, radius, stops, focal=None, focal_radius=0.0,
                      spread="pad", transform=None)

``stops`` is a list of (offset, color) with offsets in 0..1, non-decreasing
(two stops at one offset make a hard edge); ``spread`` is "pad", "reflect"
or "repeat"; ``transform`` (a, b, c, d, e, f) maps gradient coordinates to
the coordinates of the path the gradient paints (SVG's gradientTransform).
A radial gradient is SVG's two-point form: t = 0 on the focal circle
(``focal``, default the centre, radius ``focal_radius``), t = 1 on the
circle (``center``, ``radius``), each point painted with the largest t whose
circle passes through it, as SVG 2, the HTML canvas and Skia define it.

Colours are interpolated as Skia does by default: unpremultiplied, between
stop colours quantised to 8 bits.  Degenerate gradients follow Skia: a
linear gradient whose ends (nearly) coincide, or a radial one of (nearly)
zero radius, paints the last stop's colour under "pad" and the average
colour under "reflect" and "repeat"; a single stop paints its colour; a
gradient transform that cannot be inverted paints nothing.

Blend modes are the separable and non-separable modes of W3C Compositing
and Blending Level 1 (``BLEND_MODES``), computed as Skia's SkBlendMode.

This module checks and converts; kernels/paint.py draws.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from .color import parse_color
from .kernels import blend as _b
from .kernels import paint as _k
from .kernels.composite import premultiplied_color
from .transforms import IDENTITY as _IDENTITY
from .transforms import check_matrix, compose, inverse as invert

BLEND_MODES = {
    "normal": _b.BLEND_NORMAL, "multiply": _b.BLEND_MULTIPLY, "screen": _b.BLEND_SCREEN,
    "overlay": _b.BLEND_OVERLAY, "darken": _b.BLEND_DARKEN, "lighten": _b.BLEND_LIGHTEN,
    "color-dodge": _b.BLEND_COLOR_DODGE, "color-burn": _b.BLEND_COLOR_BURN,
    "hard-light": _b.BLEND_HARD_LIGHT, "soft-light": _b.BLEND_SOFT_LIGHT,
    "difference": _b.BLEND_DIFFERENCE, "exclusion": _b.BLEND_EXCLUSION,
    "hue": _b.BLEND_HUE, "saturation": _b.BLEND_SATURATION, "color": _b.BLEND_COLOR,
    "luminosity": _b.BLEND_LUMINOSITY,
}

SPREADS = {"pad": _k.SPREAD_PAD, "reflect": _k.SPREAD_REFLECT, "repeat": _k.SPREAD_REPEAT}

#: Skia's threshold for a degenerate gradient (SK_ScalarNearlyZero), in
#: gradient units: ends closer than this, or a radius below it.
DEGENERATE = 1.0 / 4096.0

def check_blend(blend, where: str) -> int:
    """The kernel code of a blend mode name; ValueError listing the names."""
    try:
        return BLEND_MODES[blend]
    except (KeyError, TypeError):
        raise ValueError(f"{where}: blend must be one of {', '.join(BLEND_MODES)}; "
                         f"got {blend!r}") from None


def _number(value, name: str, where: str, minimum: float | None = None) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{where}: {name} must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{where}: {name} must be finite, got {value!r}")
    if minimum is not None and number < minimum:
        raise ValueError(f"{where}: {name} must be >= {minimum:g}, got {value!r}")
    return number


def _point(value, name: str, where: str) -> tuple[float, float]:
    try:
        x, y = value
    except (TypeError, ValueError):
        raise TypeError(f"{where}: {name} must be a point (x, y), got {value!r}") from None
    return _number(x, f"{name}[0]", where), _number(y, f"{name}[1]", where)


def _stops(stops, where: str) -> tuple[np.ndarray, np.ndarray]:
    """(offsets (n,), straight colours (n, 4) quantised to 8 bits) of a stop list."""
    try:
        items = list(stops)
    except TypeError:
        raise TypeError(f"{where}: stops must be a list of (offset, color), "
                        f"got {stops!r}") from None
    if not items:
        raise ValueError(f"{where}: stops must not be empty")
    offsets, colors = [], []
    for i, stop in enumerate(items):
        try:
            offset, color = stop
        except (TypeError, ValueError):
            raise TypeError(f"{where}: stops[{i}] must be (offset, color), got {stop!r}") from None
        offset = _number(offset, f"stops[{i}] offset", where)
        if not 0.0 <= offset <= 1.0:
            raise ValueError(f"{where}: stops[{i}] offset must be in 0..1, got {offset!r}")
        if offsets and offset < offsets[-1]:
            raise ValueError(f"{where}: stops[{i}] offset {offset!r} is below the one before "
                             f"({offsets[-1]!r}); offsets must not decrease")
        try:
            rgba = parse_color(color)
        except (TypeError, ValueError) as exc:
            raise type(exc)(f"{where}: stops[{i}] color: {exc}") from None
        offsets.append(offset)
        colors.append([int(c * 255.0 + 0.5) / 255.0 for c in rgba])  # Skia's SkColor
    return np.array(offsets), np.array(colors)


class Source(NamedTuple):
    """What kernels/paint.py paint_spans needs to know of a paint."""
    shader: int
    solid: int             # premultiplied uint32 of a flat colour
    params: np.ndarray     # see kernels/paint.py N_PARAMS
    ts: np.ndarray
    fs: np.ndarray
    bs: np.ndarray
    spread: int


_NO_INTERVALS = (np.zeros(1), np.zeros((1, 4)), np.zeros((1, 4)))


def solid_source(rgba) -> Source:
    """A flat colour (straight floats in 0..1) as a Source."""
    params = np.zeros(_k.N_PARAMS)
    params[:4] = [int(c * 255.0 + 0.5) / 255.0 for c in rgba]
    return Source(_k.SHADER_SOLID, premultiplied_color(*rgba), params, *_NO_INTERVALS,
                  _k.SPREAD_PAD)


#: A gradient whose transform's determinant is within this factor of zero
#: (relative to its largest entry squared) draws nothing.
SINGULAR = 1e-14


class Gradient:
    """Stops, spread and transform, shared by the two kinds of gradient."""

    def __init__(self, stops, spread: str, transform, where: str):
        self.offsets, self.colors = _stops(stops, where)
        if spread not in SPREADS:
            raise ValueError(f"{where}: spread must be 'pad', 'reflect' or 'repeat', "
                             f"got {spread!r}")
        self.spread = spread
        self.transform = None if transform is None else check_matrix(
            f"{where}: transform", transform)
        self._intervals = self._make_intervals()

    @property
    def stops(self) -> list[tuple[float, tuple]]:
        """The stops as (offset, straight RGBA floats), colours as quantised."""
        return [(float(o), tuple(float(v) for v in c)) for o, c in zip(self.offsets, self.colors)]

    def _make_intervals(self):
        """(ts, fs, bs): interval k holds t >= ts[k] with colour fs[k] t + bs[k]
        (Skia's gradient context: stops at 0 and 1 implied, hard stops kept)."""
        ts, fs, bs = [-math.inf], [np.zeros(4)], [self.colors[0]]
        offsets = [0.0, *self.offsets, 1.0]
        colors = [self.colors[0], *self.colors, self.colors[-1]]
        for (t0, c0), (t1, c1) in zip(zip(offsets, colors), zip(offsets[1:], colors[1:])):
            if t1 > t0:
                f = (c1 - c0) / (t1 - t0)
                ts.append(t0)
                fs.append(f)
                bs.append(c0 - f * t0)
        ts.append(1.0)
        fs.append(np.zeros(4))
        bs.append(self.colors[-1])
        return np.array(ts), np.array(fs), np.array(bs)

    def _average(self) -> tuple:
        """The mean straight colour over t in [0, 1] (Skia's for degenerate
        repeat and reflect)."""
        offsets = np.concatenate([[0.0], self.offsets, [1.0]])
        colors = np.vstack([self.colors[:1], self.colors, self.colors[-1:]])
        widths = np.diff(offsets)[:, None]
        mean = (0.5 * (colors[:-1] + colors[1:]) * widths).sum(axis=0)
        return tuple(float(v) for v in np.clip(mean, 0.0, 1.0))

    def _degenerate(self) -> Source:
        rgba = tuple(self.colors[-1]) if self.spread == "pad" else self._average()
        return solid_source(rgba)

    def source(self, matrix) -> Source | None:
        """The kernel's view of this gradient drawn through ``matrix`` (user
        to device; None for identity); None when it paints nothing."""
        if len(self.offsets) == 1:
            return solid_source(tuple(self.colors[0]))
        if self._is_degenerate():
            return self._degenerate()
        to_device = compose(matrix or _IDENTITY, self.transform or _IDENTITY)
        inverse = invert(to_device, SINGULAR)
        if inverse is None:
            return None
        params = np.zeros(_k.N_PARAMS)
        shader = self._fill_params(params, inverse)
        return Source(shader, 0, params, *self._intervals, SPREADS[self.spread])


class LinearGradient(Gradient):
    """t = 0 at ``start``, 1 at ``end``, constant across the line between them."""

    def __init__(self, start, end, stops, spread: str = "pad", transform=None):
        where = "LinearGradient"
        self.start = _point(start, "start", where)
        self.end = _point(end, "end", where)
        super().__init__(stops, spread, transform, where)

    def __repr__(self) -> str:
        return (f"LinearGradient({self.start}, {self.end}, {len(self.offsets)} stops, "
                f"spread={self.spread!r})")

    def _is_degenerate(self) -> bool:
        return math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1]) <= DEGENERATE

    def _fill_params(self, params, inverse) -> int:
        (sx, sy), (ex, ey) = self.start, self.end
        vx, vy = ex - sx, ey - sy
        length2 = vx * vx + vy * vy
        a, b, c, d, e, f = inverse
        # t = ((g - start) . v) / |v|^2 with g = inverse(device point)
        params[0] = (a * vx + b * vy) / length2
        params[2] = (c * vx + d * vy) / length2
        params[4] = ((e - sx) * vx + (f - sy) * vy) / length2
        return _k.SHADER_LINEAR


class RadialGradient(Gradient):
    """SVG's radial gradient: from the focal circle (t = 0) to the circle (t = 1)."""

    def __init__(self, center, radius, stops, focal=None, focal_radius: float = 0.0,
                 spread: str = "pad", transform=None):
        where = "RadialGradient"
        self.center = _point(center, "center", where)
        self.radius = _number(radius, "radius", where, minimum=0.0)
        self.focal = self.center if focal is None else _point(focal, "focal", where)
        self.focal_radius = _number(focal_radius, "focal_radius", where, minimum=0.0)
        super().__init__(stops, spread, transform, where)

    def __repr__(self) -> str:
        return (f"RadialGradient({self.center}, {self.radius}, {len(self.offsets)} stops, "
                f"focal={self.focal}, focal_radius={self.focal_radius}, "
                f"spread={self.spread!r})")

    def _is_degenerate(self) -> bool:
        (cx, cy), (fx, fy) = self.center, self.focal
        same_center = math.hypot(cx - fx, cy - fy) <= DEGENERATE
        return same_center and abs(self.radius - self.focal_radius) <= DEGENERATE

    def _fill_params(self, params, inverse) -> int:
        (cx, cy), (fx, fy) = self.center, self.focal
        params[:6] = inverse
        dx, dy, dr = cx - fx, cy - fy, self.radius - self.focal_radius
        a = dx * dx + dy * dy - dr * dr
        if abs(a) <= 1e-9 * (dx * dx + dy * dy + dr * dr):
            a = 0.0  # the focal circle touches the circle: t is linear in the point
        params[6:13] = (fx, fy, self.focal_radius, dx, dy, dr, a)
        return _k.SHADER_RADIAL if dx == dy == 0.0 else _k.SHADER_CONICAL


def is_paint_object(value) -> bool:
    """True for a gradient (anything that is not a plain colour)."""
    return isinstance(value, Gradient)


def source_of(paint, matrix, where: str, coverage: float = 1.0) -> Source | None:
    """The Source for a colour or gradient drawn through ``matrix``; a flat
    colour's alpha is scaled by ``coverage`` (a thin hairline's) as Skia does."""
    if isinstance(paint, Gradient):
        return paint.source(matrix)
    try:
        return _solid_cached(paint, coverage)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None
    except TypeError as exc:
        if "unhashable" not in str(exc):
            raise TypeError(f"{where}: {exc}") from None
    try:  # a list or an array: parsed each time
        return _solid(paint, coverage)
    except (TypeError, ValueError) as exc:
        raise type(exc)(f"{where}: {exc}") from None


def _solid(paint, coverage: float) -> Source:
    rgba = parse_color(paint)
    if coverage < 1.0:
        from .stroke import hairline_color
        rgba = hairline_color(rgba, coverage)
    return solid_source(rgba)


@lru_cache(maxsize=1024)
def _solid_cached(paint, coverage: float) -> Source:
    """_solid by value: thousands of shapes in one colour make one Source (its
    arrays are never written)."""
    return _solid(paint, coverage)


__all__ = ["BLEND_MODES", "Gradient", "LinearGradient", "RadialGradient", "SPREADS",
           "check_blend"]
