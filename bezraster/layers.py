"""Clips and layers: a Canvas's drawing state, and drawing through it.

Canvas.fill and Canvas.stroke draw a flat colour with source-over straight
into the canvas (kernels/fill.py, the benchmark path).  Everything else
comes here: gradients, blend modes, and any drawing while a clip or a layer
is in effect.  Paths go through the same scan conversion (coverage spans),
then kernels/paint.py paints the spans.

Clip.  ``Canvas.clip(path)`` multiplies the current clip by the path's exact
area coverage (as Skia's anti-aliased clips multiply coverage): a float32
coverage map over the clip's bounding box, never the canvas.  Paths drawn
while it holds are scan converted on a raster of that box only (the path
translated to its corner), so their cost is bounded by the box, and a path
whose control points lie wholly outside it does no raster work at all.
``Canvas.saved()`` restores the clip on exit.

Layer.  ``Canvas.layer(...)`` starts an isolated group: a transparent
buffer that later drawing goes into.  It grows with what is drawn (at least
doubling a side when it grows, so growing costs amortised linear time), up
to the clip's box at the layer's start: memory follows the drawn extent,
not the canvas.  On exit it is composited onto what is below with its
opacity, blend mode and mask, through the clip of its start; the clip set
inside it ends with it.  A mask is a Path (its coverage) or a Canvas
(luminance: 0.2126 R + 0.7152 G + 0.0722 B of its premultiplied pixels, as
SVG and Skia's luma filter define it; or its alpha), aligned with the
canvas.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .flatten import check_tolerance
from .kernels import fill as _fill
from .kernels import paint as _k
from .paint import Source, check_blend, source_of
from .path import check_matrix
from .raster import MAX_COORDINATE, bad_point_error, check_device_points, check_fill_rule, \
    path_arrays
from .stroke import MAX_DASHES, MAX_OUTLINE_VERTICES, prepare_stroke, refusal

MASK_MODES = ("luminance", "alpha")

_NO_MAP = np.zeros((0, 0), dtype=np.float32)
_NO_IMAGE = np.zeros((0, 0), dtype=np.uint32)
_NO_PARAMS = np.zeros(_k.N_PARAMS)
_NO_INTERVALS = (np.zeros(1), np.zeros((1, 4)), np.zeros((1, 4)))


class Clip(NamedTuple):
    """Coverage multipliers (float32, (h, w)) of the device box at (x0, y0);
    ``mask`` None: fully open within the box (a layer's view of the clip it
    began under, which applies when the layer is composited)."""
    mask: np.ndarray | None
    x0: int
    y0: int
    x1: int
    y1: int

    @property
    def box(self) -> tuple[int, int, int, int]:
        return self.x0, self.y0, self.x1, self.y1


def _clip_of(mask: np.ndarray, x0: int, y0: int) -> Clip:
    h, w = mask.shape
    return Clip(mask, x0, y0, x0 + w, y0 + h)


EMPTY_CLIP = Clip(None, 0, 0, 0, 0)


def _intersect(a, b):
    """The intersection of boxes (x0, y0, x1, y1), or None when empty."""
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[2], b[2]), min(a[3], b[3])
    return (x0, y0, x1, y1) if x1 > x0 and y1 > y0 else None


class Layer:
    """An isolated group's pixels: premultiplied uint32 over the box at (x0, y0)."""

    def __init__(self, limit, opacity: float, blend: int, mask, mask_mode: str, clip):
        self.limit = limit          # the box it may grow to (None: nothing can be drawn)
        self.opacity = opacity
        self.blend = blend
        self.mask = mask
        self.mask_mode = mask_mode
        self.clip = clip            # the canvas's clip when the layer began
        self.pixels = np.zeros((0, 0), dtype=np.uint32)
        self.x0 = self.y0 = 0

    @property
    def box(self):
        h, w = self.pixels.shape
        return (self.x0, self.y0, self.x0 + w, self.y0 + h) if h and w else None

    def include(self, box) -> None:
        """Grow the buffer to hold ``box`` (clamped to the limit)."""
        if self.limit is None or (box := _intersect(box, self.limit)) is None:
            return
        old = self.box
        if old is not None and _intersect(box, old) == box:
            return
        if old is not None:
            grown = [min(box[0], old[0]), min(box[1], old[1]),
                     max(box[2], old[2]), max(box[3], old[3])]
            # at least double a side that grows: amortised linear copying
            for lo, hi, size in ((0, 2, old[2] - old[0]), (1, 3, old[3] - old[1])):
                if grown[lo] < old[lo]:
                    grown[lo] = min(grown[lo], old[lo] - size)
                if grown[hi] > old[hi]:
                    grown[hi] = max(grown[hi], old[hi] + size)
            box = _intersect(grown, self.limit)
        pixels = np.zeros((box[3] - box[1], box[2] - box[0]), dtype=np.uint32)
        if old is not None:
            pixels[old[1] - box[1]:old[3] - box[1], old[0] - box[0]:old[2] - box[0]] = \
                self.pixels
        self.pixels, self.x0, self.y0 = pixels, box[0], box[1]


# ----------------------------------------------------------------- the state
def raster_box(canvas):
    """The device box drawing may touch now (the clip's, else the canvas), or None."""
    clip = canvas._clip
    if clip is None:
        return 0, 0, canvas.width, canvas.height
    box = clip.box
    return box if box[2] > box[0] and box[3] > box[1] else None


def _target(canvas, pos: np.ndarray, rx: int, ry: int):
    """(pixels, x0, y0) to draw spans into: the top layer, grown to hold
    them, or the canvas."""
    if not canvas._layers:
        return canvas._pixels, 0, 0
    layer = canvas._layers[-1]
    layer.include((int(pos[:, 1].min()) + rx, int(pos[:, 0].min()) + ry,
                   int(pos[:, 2].max()) + rx, int(pos[:, 0].max()) + ry + 1))
    return layer.pixels, layer.x0, layer.y0


def _sample(clip: Clip, box) -> np.ndarray:
    """The clip's coverage over ``box`` (zero outside the clip's own box)."""
    x0, y0, x1, y1 = box
    out = np.zeros((y1 - y0, x1 - x0), dtype=np.float32)
    common = _intersect(box, clip.box)
    if common is not None:
        cx0, cy0, cx1, cy1 = common
        out[cy0 - y0:cy1 - y0, cx0 - x0:cx1 - x0] = 1.0 if clip.mask is None else \
            clip.mask[cy0 - clip.y0:cy1 - clip.y0, cx0 - clip.x0:cx1 - clip.x0]
    return out


def paint_spans(canvas, pos, cov, rx: int, ry: int, source, blend: int, alpha: float = 1.0,
                image=_NO_IMAGE, ix: int = 0, iy: int = 0, coverage=None) -> None:
    """Paint spans (raster coordinates, device = raster + (rx, ry)) with
    ``source`` through the canvas's clip, or through ``coverage`` (a Clip)
    when given, into the current target."""
    if pos.shape[0] == 0:
        return
    target, tx, ty = _target(canvas, pos, rx, ry)
    cmap = canvas._clip if coverage is None else coverage
    use_map = cmap is not None and cmap.mask is not None
    mask, cx, cy = (cmap.mask, cmap.x0, cmap.y0) if use_map else (_NO_MAP, 0, 0)
    _k.paint_spans(target, int(tx), int(ty), pos, cov, int(rx), int(ry), mask, int(cx),
                   int(cy), use_map, source.shader, int(source.solid), source.params,
                   source.ts, source.fs, source.bs, source.spread, image, int(ix), int(iy),
                   float(alpha), blend)


def _scratch():
    from .canvas import _scratch
    return _scratch()


def _keep(scratch) -> None:
    from .canvas import _keep_scratch
    _keep_scratch(scratch)


# ------------------------------------------------------------------ fills
def _device_path(path, transform, where):
    """(verbs, points, matrix) of a path mapped to device space, checked."""
    matrix = None
    if transform is not None:
        path_arrays(path, where)  # a TypeError naming us for a non-path
        matrix = check_matrix(f"{where}: transform", transform)
        path = path.transformed(matrix)
    verbs, points = path_arrays(path, where)
    check_device_points(points, where)
    return verbs, points, matrix


def _outside(points: np.ndarray, box) -> bool:
    """True when every control point (so the whole curve) lies outside ``box``
    on one side."""
    lo = points.min(axis=0)
    hi = points.max(axis=0)
    return bool(hi[0] <= box[0] or hi[1] <= box[1] or lo[0] >= box[2] or lo[1] >= box[3])


def fill_spans_in(verbs, points, box, evenodd: bool, antialias: bool, tol: float):
    """Spans of a device-space path scan converted on the raster of ``box``
    (raster coordinates: device minus the box's corner)."""
    x0, y0, x1, y1 = box
    if x0 or y0:
        points = points - (float(x0), float(y0))
        points.flags.writeable = False  # the kernels' usual argument type
    pos, cov, scratch = _fill.path_spans(verbs, points, float(x1 - x0), float(y1 - y0), tol,
                                         evenodd, antialias, _scratch())
    _keep(scratch)
    return pos, cov


def fill(canvas, path, paint, fill_rule, antialias, tolerance, transform, blend) -> None:
    """Canvas.fill beyond the fast path (see Canvas.fill)."""
    where = "Canvas.fill"
    mode = check_blend(blend, where)
    evenodd = check_fill_rule(fill_rule)
    tol = check_tolerance(tolerance)
    verbs, points, matrix = _device_path(path, transform, where)
    source = source_of(paint, matrix, where)
    box = raster_box(canvas)
    if verbs.size == 0 or source is None or box is None or _outside(points, box):
        return
    pos, cov = fill_spans_in(verbs, points, box, evenodd, bool(antialias), tol)
    paint_spans(canvas, pos, cov, box[0], box[1], source, mode)


def stroke(canvas, path, paint, width, join, cap, miter_limit, dash, dash_offset, antialias,
           tolerance, transform, blend) -> None:
    """Canvas.stroke beyond the fast path (see Canvas.stroke)."""
    from .canvas import _check_device_reach
    where = "Canvas.stroke"
    mode = check_blend(blend, where)
    box = raster_box(canvas)
    x0, y0, x1, y1 = box or (0, 0, canvas.width, canvas.height)
    matrix = None if transform is None else check_matrix(f"{where}: transform", transform)
    a, b, c, d, e, f = matrix or (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
    # The pen drawn on the raster of the box: the transform moved to its corner.
    style, plan = prepare_stroke(width, join, cap, miter_limit, dash, dash_offset, tolerance,
                                 (a, b, c, d, e - x0, f - y0), x1 - x0, y1 - y0, antialias)
    verbs, points = path_arrays(path, where)
    coverage = 1.0 if plan is None else plan.coverage
    source = source_of(paint, matrix, where, coverage)
    if verbs.size == 0 or plan is None or source is None or box is None:
        return
    if matrix is not None:
        _check_device_reach(points, plan, where)
    if np.isfinite(points).all() and _outside(points, plan.clip):
        return  # plan.clip: the box grown by the pen's reach, in user space
    bad, refused, amount, pos, cov, scratch = _k.stroke_spans(
        verbs, points, MAX_COORDINATE, plan.tolerance, plan.clip, plan.radius, style.join,
        style.cap, style.miter_limit, style.dash, style.dash_phase, float(MAX_DASHES),
        plan.hairline, plan.extend, plan.matrix, MAX_OUTLINE_VERTICES, float(x1 - x0),
        float(y1 - y0), bool(antialias), _scratch())
    _keep(scratch)
    if bad >= 0:
        raise bad_point_error(points, bad, where)
    if refused:
        raise ValueError(f"{where}: {refusal(refused, amount, dash)}")
    alpha = coverage if source.shader != _k.SHADER_SOLID else 1.0
    paint_spans(canvas, pos, cov, x0, y0, source, mode, alpha)


# ------------------------------------------------------------------- clips
def _coverage_map(verbs, points, box, evenodd, antialias, tol) -> Clip:
    """The path's coverage over ``box`` as a Clip cut to its spans' extent."""
    pos, cov = fill_spans_in(verbs, points, box, evenodd, antialias, tol)
    if pos.shape[0] == 0:
        return EMPTY_CLIP
    ex0 = int(pos[:, 1].min()) + box[0]
    ey0 = int(pos[:, 0].min()) + box[1]
    ex1 = int(pos[:, 2].max()) + box[0]
    ey1 = int(pos[:, 0].max()) + box[1] + 1
    mask = np.zeros((ey1 - ey0, ex1 - ex0), dtype=np.float32)
    _k.spans_to_map(mask, ex0, ey0, pos, cov, int(box[0]), int(box[1]))
    return _clip_of(mask, ex0, ey0)


def clip(canvas, path, fill_rule, antialias, tolerance, transform) -> None:
    """Intersect the canvas's clip with ``path`` (see Canvas.clip)."""
    where = "Canvas.clip"
    evenodd = check_fill_rule(fill_rule)
    tol = check_tolerance(tolerance)
    verbs, points, _ = _device_path(path, transform, where)
    box = raster_box(canvas)
    if box is None or verbs.size == 0 or _outside(points, box):
        canvas._clip = EMPTY_CLIP
        return
    new = _coverage_map(verbs, points, box, evenodd, bool(antialias), tol)
    old = canvas._clip
    if old is not None and old.mask is not None and new.mask is not None:
        new.mask[...] *= _sample(old, new.box)
    canvas._clip = new


# ------------------------------------------------------------------ layers
def _opacity(value, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{where}: opacity must be a number in 0..1, got {value!r}")
    if not (math.isfinite(value) and 0.0 <= value <= 1.0):
        raise ValueError(f"{where}: opacity must be in 0..1, got {value!r}")
    return float(value)


def _check_mask(mask, mask_mode, where: str):
    from .canvas import Canvas
    if mask_mode not in MASK_MODES:
        raise ValueError(f"{where}: mask_mode must be 'luminance' or 'alpha', got {mask_mode!r}")
    if mask is None or isinstance(mask, Canvas):
        return mask
    verbs, points = path_arrays(mask, f"{where}: mask")  # TypeError: neither
    check_device_points(points, f"{where}: mask")
    return verbs, points


def begin_layer(canvas, opacity, blend, mask, mask_mode) -> Layer:
    """Push a new layer (see Canvas.layer)."""
    where = "Canvas.layer"
    box = raster_box(canvas)
    layer = Layer(box, _opacity(opacity, where), check_blend(blend, where),
                  _check_mask(mask, mask_mode, where), mask_mode, canvas._clip)
    canvas._layers = (*canvas._layers, layer)
    # Inside, the clip it began under only bounds the drawing: its coverage
    # applies once, when the layer is composited (as Skia's layers do).
    if canvas._clip is not None:
        canvas._clip = EMPTY_CLIP if box is None else Clip(None, *box)
    return layer


def _mask_map(layer: Layer, box) -> Clip:
    """The layer's mask over ``box``."""
    if isinstance(layer.mask, tuple):
        verbs, points = layer.mask
        if verbs.size == 0 or _outside(points, box):
            return _clip_of(np.zeros((box[3] - box[1], box[2] - box[0]), np.float32), *box[:2])
        cut = _coverage_map(verbs, points, box, False, True, check_tolerance(None))
        return _clip_of(_sample(cut, box), *box[:2])
    x0, y0, x1, y1 = box
    out = np.zeros((y1 - y0, x1 - x0), dtype=np.float32)
    source = layer.mask
    common = _intersect(box, (0, 0, source.width, source.height))
    if common is not None:
        cx0, cy0, cx1, cy1 = common
        px = source.to_premultiplied()[cy0:cy1, cx0:cx1].astype(np.float64)
        if layer.mask_mode == "alpha":
            values = px[..., 3]
        else:
            values = 0.2126 * px[..., 0] + 0.7152 * px[..., 1] + 0.0722 * px[..., 2]
        out[cy0 - y0:cy1 - y0, cx0 - x0:cx1 - x0] = values / 255.0
    return _clip_of(out, x0, y0)


def end_layer(canvas, layer: Layer) -> None:
    """Pop ``layer`` (the top one) and composite it onto what is below."""
    canvas._layers = canvas._layers[:-1]
    canvas._clip = layer.clip
    bounds = raster_box(canvas)
    box = None if layer.box is None or bounds is None else _intersect(layer.box, bounds)
    if box is None:
        return
    coverage = None
    if layer.mask is not None:
        coverage = _mask_map(layer, box)
        if canvas._clip is not None:
            coverage.mask[...] *= _sample(canvas._clip, box)
    elif canvas._clip is not None:
        coverage = _clip_of(_sample(canvas._clip, box), box[0], box[1])
    x0, y0, x1, y1 = box
    rows = np.arange(y0, y1, dtype=np.int64)
    pos = np.column_stack([rows, np.full_like(rows, x0), np.full_like(rows, x1)])
    cov = np.ones(rows.shape[0])
    source = Source(_k.SHADER_IMAGE, 0, _NO_PARAMS, *_NO_INTERVALS, _k.SPREAD_PAD)
    paint_spans(canvas, pos, cov, 0, 0, source, layer.blend, layer.opacity, layer.pixels,
                layer.x0, layer.y0, coverage)
