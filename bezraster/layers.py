"""Clips and layers: a Canvas's drawing state, and drawing through it.

Canvas.fill and Canvas.stroke draw a flat colour with source-over straight
into the canvas (kernels/fill.py, the benchmark path).  Everything else
comes here: gradients, blend modes, and any drawing while a clip or a layer
is in effect.  Paths go through the same scan conversion (coverage spans),
then kernels/paint.py paints the spans.

Clip.  ``Canvas.clip(path)`` multiplies the current clip by the path's exact
area coverage (as Skia's anti-aliased clips multiply coverage), kept as
sorted coverage runs (kernels/paint.py): memory grows with the clip's edges
and rows, never with the canvas.  Paths drawn while it holds are scan
converted on a raster of its bounding box only (the path translated to its
corner), so their cost is bounded by the box, and a path whose control
points lie wholly outside it, or within it but under no run, does no
raster work at all.  (The box's edges act as the canvas's: a path that
overlaps itself across one is cut exactly only where the overlap shows
inside, kernels/fill.py resolved_spans.)
``Canvas.saved()`` restores the clip on exit.

Layer.  ``Canvas.layer(...)`` starts an isolated group: a transparent
buffer that later drawing goes into.  It grows with what is drawn (at least
doubling a side when it grows, so growing costs amortised linear time; to
all of the limit once it would hold a quarter of it), up to the clip's box
at the layer's start: memory follows the drawn extent (at most 4 times its
area), not the canvas.  On exit it is composited onto what is below with its
opacity, blend mode and mask, through the clip of its start; the clip set
inside it ends with it.  A mask is a Path (its coverage) or a Canvas
(luminance: 0.2126 R + 0.7152 G + 0.0722 B of its premultiplied pixels, as
SVG and Skia's luma filter define it; or its alpha), aligned with the
canvas.
"""

from __future__ import annotations

import math
import threading
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from .flatten import check_tolerance
from .kernels import blend as _b
from .kernels import fill as _fill
from .kernels import paint as _k
from .paint import Source, check_blend, source_of
from .raster import (MAX_COORDINATE, bad_point_error, check_device_reach, check_fill_rule,
                     checked_arrays, path_arrays)
from . import scratch as _scratch_pool
from .stroke import MAX_DASHES, MAX_OUTLINE_VERTICES, prepare_stroke, refusal
from .transforms import check_matrix

MASK_MODES = ("luminance", "alpha")

_NO_RUNS = (np.zeros((0, 3), dtype=np.int64), np.zeros(0), np.zeros(1, dtype=np.int64))
_NO_IMAGE = np.zeros((0, 0), dtype=np.uint32)
_NO_PARAMS = np.zeros(_k.N_PARAMS)
_NO_INTERVALS = (np.zeros(1), np.zeros((1, 4)), np.zeros((1, 4)))


class Clip(NamedTuple):
    """Coverage as sorted runs (kernels/paint.py): device positions (m, 3)
    (row, x0, x1), coverage (m,), and ``rows[r]``, the first run of device
    row y0 + r; ``box`` bounds them.  ``pos`` None: fully open within the box
    (a layer's view of the clip it began under, which applies when the layer
    is composited)."""
    pos: np.ndarray | None
    cov: np.ndarray | None
    rows: np.ndarray | None
    box: tuple

    @property
    def y0(self) -> int:
        return self.box[1]


EMPTY_CLIP = Clip(None, None, None, (0, 0, 0, 0))


def _clip_of(pos: np.ndarray, cov: np.ndarray) -> Clip:
    """The Clip of sorted device runs (EMPTY_CLIP when there are none)."""
    if pos.shape[0] == 0:
        return EMPTY_CLIP
    box = (int(pos[:, 1].min()), int(pos[0, 0]), int(pos[:, 2].max()), int(pos[-1, 0]) + 1)
    return Clip(pos, cov, _k.row_index(pos), box)


def _open(box) -> Clip:
    return EMPTY_CLIP if box is None else Clip(None, None, None, box)


def _intersect(a, b):
    """The intersection of boxes (x0, y0, x1, y1), or None when empty."""
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[2], b[2]), min(a[3], b[3])
    return (x0, y0, x1, y1) if x1 > x0 and y1 > y0 else None


def _area(box) -> int:
    return (box[2] - box[0]) * (box[3] - box[1])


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

    def holds(self, box) -> bool:
        """True when include(box) would leave the buffer as it is."""
        if self.limit is None or (box := _intersect(box, self.limit)) is None:
            return True
        old = self.box
        return old is not None and _intersect(box, old) == box

    def include(self, box) -> None:
        """Grow the buffer to hold ``box`` (clamped to the limit)."""
        if self.holds(box):
            return
        box = _intersect(box, self.limit)
        old = self.box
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
            if 4 * _area(box) > _area(self.limit):  # near the limit: one last growth
                box = self.limit
        pixels = _take_buffer(box[3] - box[1], box[2] - box[0])
        if old is not None:
            pixels[old[1] - box[1]:old[3] - box[1], old[0] - box[0]:old[2] - box[0]] = \
                self.pixels
            _give_back(self.pixels)
        self.pixels, self.x0, self.y0 = pixels, box[0], box[1]

    def release(self) -> None:
        """Hand the buffer back to the pool (the layer is done)."""
        if self.pixels.size:
            _give_back(self.pixels)
        self.pixels = np.zeros((0, 0), dtype=np.uint32)


# Layer buffers are reused, cleared, within a thread: fresh memory costs a
# page fault per 4 KiB on first touch, several times the cost of clearing it
# (canvas.py keeps its sweep buffer for the same reason).  Buffers over
# POOL_KEEP_BYTES are not kept, nor more than POOL_SIZE; a layer may use a
# kept buffer larger than it needs (memory already held, not new).
POOL_KEEP_BYTES = 64 << 20
POOL_SIZE = 4
_pool = threading.local()


def _take_buffer(h: int, w: int) -> np.ndarray:
    """An all-zero (h, w) uint32 array: the smallest pooled buffer that holds
    it (only the part used is cleared), else a new one."""
    free = getattr(_pool, "free", None) or []
    fits = [i for i, flat in enumerate(free) if flat.size >= h * w]
    if not fits:
        return np.zeros((h, w), dtype=np.uint32)
    flat = free.pop(min(fits, key=lambda i: free[i].size))
    pixels = flat[:h * w].reshape(h, w)
    pixels.fill(0)
    return pixels


def _give_back(pixels: np.ndarray) -> None:
    flat = pixels.base if pixels.base is not None else pixels.reshape(-1)
    while flat.base is not None:  # the whole allocation, not a view of it
        flat = flat.base
    if flat.nbytes > POOL_KEEP_BYTES:
        return
    free = getattr(_pool, "free", None)
    if free is None:
        free = _pool.free = []
    if len(free) >= POOL_SIZE:
        free.pop(0)
    free.append(flat.reshape(-1))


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
    x0, y0, x1, y1 = _k.span_box(pos)
    layer.include((int(x0) + rx, int(y0) + ry, int(x1) + rx, int(y1) + ry))
    return layer.pixels, layer.x0, layer.y0


def _empty(clip: Clip) -> bool:
    x0, y0, x1, y1 = clip.box
    return x1 <= x0 or y1 <= y0


def _times(a: Clip, b: Clip | None) -> Clip:
    """The product of clip ``a`` and the clip ``b`` it is drawn within (None:
    no clip; open: a, which was made within b's box)."""
    if b is None:
        return a
    if _empty(a) or _empty(b):
        return EMPTY_CLIP
    if a.pos is None or b.pos is None:
        return b if a.pos is None else a
    pos, cov = _k.intersect_runs(a.pos, a.cov, a.rows, a.y0, b.pos, b.cov, b.rows, b.y0)
    return _clip_of(pos, cov)


def _current_target(canvas):
    """(pixels, x0, y0) of where drawing goes now, without growing it."""
    if not canvas._layers:
        return canvas._pixels, 0, 0
    layer = canvas._layers[-1]
    return layer.pixels, layer.x0, layer.y0


def _clip_args(clip):
    """(use runs, (positions, coverage, row index), first row) for the kernels."""
    if clip is None or clip.pos is None:
        return False, _NO_RUNS, 0
    return True, (clip.pos, clip.cov, clip.rows), int(clip.y0)


def paint_spans(canvas, pos, cov, rx: int, ry: int, source, blend: int, alpha: float = 1.0,
                image=_NO_IMAGE, ix: int = 0, iy: int = 0, coverage=None) -> None:
    """Paint spans (raster coordinates, device = raster + (rx, ry)) with
    ``source`` through the canvas's clip, or through ``coverage`` (a Clip)
    when given, into the current target (grown to hold them)."""
    if pos.shape[0] == 0:
        return
    target, tx, ty = _target(canvas, pos, rx, ry)
    runs, (cpos, ccov, crows), cy = _clip_args(canvas._clip if coverage is None else coverage)
    _k.paint_spans(target, int(tx), int(ty), pos, cov, int(rx), int(ry), cpos, ccov, crows, cy,
                   runs, source.shader, int(source.solid), source.params, source.ts, source.fs,
                   source.bs, source.spread, image, int(ix), int(iy), float(alpha), blend)


# ------------------------------------------------------------------ fills
def _mapped(path, transform, where):
    """(path in device space, matrix or None), the transform checked."""
    if transform is None:
        return path, None
    path_arrays(path, where)  # a TypeError naming us for a non-path
    matrix = check_matrix(f"{where}: transform", transform)
    return path.transformed(matrix), matrix


def _device_path(path, transform, where, box):
    """(verbs, points, matrix, outside) of a path mapped to device space,
    checked; outside: it lies wholly outside ``box`` (or box is None)."""
    path, matrix = _mapped(path, transform, where)
    verbs, points = path_arrays(path, where)
    x0, y0, x1, y1 = box or (0, 0, 0, 0)
    bad, outside = _k.points_outside(points, MAX_COORDINATE, float(x0), float(y0), float(x1),
                                     float(y1))
    if bad >= 0:
        raise bad_point_error(points, bad, where)
    return verbs, points, matrix, bool(outside) or box is None


def _outside(points: np.ndarray, box) -> bool:
    """True when every control point (so the whole curve) lies outside ``box``
    on one side (points already checked)."""
    x0, y0, x1, y1 = box
    return bool(_k.points_outside(points, math.inf, float(x0), float(y0), float(x1),
                                  float(y1))[1])


def fill_spans_in(verbs, points, box, evenodd: bool, antialias: bool, tol: float):
    """Spans of a device-space path scan converted on the raster of ``box``
    (raster coordinates: device minus the box's corner)."""
    x0, y0, x1, y1 = box
    points = _translated(points, x0, y0)
    pos, cov, scratch = _fill.path_spans(verbs, points, float(x1 - x0), float(y1 - y0), tol,
                                         evenodd, antialias, _scratch_pool.scratch())
    _scratch_pool.keep_scratch(scratch)
    return pos, cov


def _translated(points: np.ndarray, x0: int, y0: int) -> np.ndarray:
    """points - (x0, y0), read-only (the kernels' usual argument type)."""
    if not (x0 or y0):
        return points
    out = np.subtract(points, _offset(x0, y0))
    out.flags.writeable = False
    return out


@lru_cache(maxsize=64)
def _offset(x0: int, y0: int) -> np.ndarray:
    return np.array([float(x0), float(y0)])


def fill(canvas, path, paint, fill_rule, antialias, tolerance, transform, blend) -> None:
    """Canvas.fill beyond the fast path (see Canvas.fill)."""
    where = "Canvas.fill"
    mode = check_blend(blend, where)
    evenodd = check_fill_rule(fill_rule)
    tol = check_tolerance(tolerance)
    path, matrix = _mapped(path, transform, where)
    verbs, points, bad, control_box = checked_arrays(path, where)  # cached on the Path
    source = source_of(paint, matrix, where)
    box = raster_box(canvas) or (0, 0, 0, 0)  # an empty raster still checks the points
    if verbs.size == 0 or source is None:
        return
    x0, y0, x1, y1 = box
    if (canvas._layers and mode == _b.BLEND_NORMAL and source.shader == _k.SHADER_SOLID
            and (canvas._clip is None or canvas._clip.pos is None)):
        if bad >= 0:
            raise bad_point_error(points, bad, where)
        _fill_layer_flat(canvas, verbs, points, control_box, box, tol, evenodd, antialias,
                         source)
        return
    raster = _translated(points, x0, y0)
    target, tx, ty = _current_target(canvas)
    runs, (cpos, ccov, crows), cy = _clip_args(canvas._clip)
    code, pos, cov, scratch = _k.fill_paint(
        target, int(tx), int(ty), verbs, raster, float(x1 - x0), float(y1 - y0), int(x0),
        int(y0), MAX_COORDINATE, tol, evenodd, bool(antialias), _scratch_pool.scratch(), cpos, ccov,
        crows, cy, runs, source.shader, int(source.solid), source.params, source.ts, source.fs,
        source.bs, source.spread, _NO_IMAGE, 0, 0, 1.0, mode)
    _scratch_pool.keep_scratch(scratch)
    if code >= 0:
        raise bad_point_error(points, code, where)
    if code == _k.GROW:
        paint_spans(canvas, pos, cov, x0, y0, source, mode)


def _fill_layer_flat(canvas, verbs, points, control_box, box, tol, evenodd, antialias,
                     source):
    """A flat colour with source-over into a layer under no clip: the layer
    grown to the path's control box first, then the fast path's own kernel
    (fill.fill_checked) on the layer's raster.  (fills.py draws runs of
    these in one call, and must cut them where this grows the layer.)"""
    layer = canvas._layers[-1]
    if layer.box != layer.limit:  # (once grown to its limit, it holds everything drawable)
        px0, py0, px1, py1 = control_box
        layer.include((math.floor(px0), math.floor(py0), math.ceil(px1) + 1,
                       math.ceil(py1) + 1))
        if layer.box is None or _intersect(layer.box, box) is None:
            return
    raster = _translated(points, layer.x0, layer.y0)
    wanted = _fill.fill_checked(layer.pixels, verbs, raster, tol, evenodd, bool(antialias),
                                int(source.solid), _scratch_pool.scratch())
    if wanted:
        _scratch_pool.grow_scratch(wanted)


def stroke(canvas, path, paint, width, join, cap, miter_limit, dash, dash_offset, antialias,
           tolerance, transform, blend) -> None:
    """Canvas.stroke beyond the fast path (see Canvas.stroke)."""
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
        check_device_reach(points, plan, where)
    if np.isfinite(points).all() and _outside(points, plan.clip):
        return  # plan.clip: the box grown by the pen's reach, in user space
    bad, refused, amount, pos, cov, scratch = _k.stroke_spans(
        verbs, points, MAX_COORDINATE, plan.tolerance, plan.clip, plan.radius, style.join,
        style.cap, style.miter_limit, style.dash, style.dash_phase, float(MAX_DASHES),
        plan.hairline, plan.extend, plan.matrix, MAX_OUTLINE_VERTICES, plan.corners,
        float(x1 - x0),
        float(y1 - y0), bool(antialias), _scratch_pool.scratch())
    _scratch_pool.keep_scratch(scratch)
    if bad >= 0:
        raise bad_point_error(points, bad, where)
    if refused:
        raise ValueError(f"{where}: {refusal(refused, amount, dash)}")
    alpha = coverage if source.shader != _k.SHADER_SOLID else 1.0
    paint_spans(canvas, pos, cov, x0, y0, source, mode, alpha)


# ------------------------------------------------------------------- clips
def _coverage_runs(verbs, points, box, evenodd, antialias, tol) -> Clip:
    """The path's coverage, scan converted within ``box``, as a Clip."""
    pos, cov = fill_spans_in(verbs, points, box, evenodd, antialias, tol)
    runs, run_cov, _, _ = _k.runs_from_spans(pos, cov, int(box[0]), int(box[1]))
    return _clip_of(runs, run_cov)


def clip(canvas, path, fill_rule, antialias, tolerance, transform) -> None:
    """Intersect the canvas's clip with ``path`` (see Canvas.clip)."""
    where = "Canvas.clip"
    evenodd = check_fill_rule(fill_rule)
    tol = check_tolerance(tolerance)
    box = raster_box(canvas)
    verbs, points, _, outside = _device_path(path, transform, where, box)
    if verbs.size == 0 or outside:
        canvas._clip = EMPTY_CLIP
        return
    new = _coverage_runs(verbs, points, box, evenodd, bool(antialias), tol)
    canvas._clip = _times(new, canvas._clip)


# ------------------------------------------------------------------ layers
def _opacity(value, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{where}: opacity must be a number in 0..1, got {value!r}")
    if not (math.isfinite(value) and 0.0 <= value <= 1.0):
        raise ValueError(f"{where}: opacity must be in 0..1, got {value!r}")
    return float(value)


def _check_mask(mask, mask_mode, where: str, canvas_type: type):
    if mask_mode not in MASK_MODES:
        raise ValueError(f"{where}: mask_mode must be 'luminance' or 'alpha', got {mask_mode!r}")
    if mask is None or isinstance(mask, canvas_type):
        return mask
    verbs, points, _, _ = _device_path(mask, None, f"{where}: mask", None)
    return verbs, points


def begin_layer(canvas, opacity, blend, mask, mask_mode, canvas_type: type) -> Layer:
    """Push a new layer (see Canvas.layer); a mask of ``canvas_type`` (Canvas) is an image."""
    where = "Canvas.layer"
    box = raster_box(canvas)
    layer = Layer(box, _opacity(opacity, where), check_blend(blend, where),
                  _check_mask(mask, mask_mode, where, canvas_type), mask_mode, canvas._clip)
    canvas._layers = (*canvas._layers, layer)
    # Inside, the clip it began under only bounds the drawing: its coverage
    # applies once, when the layer is composited (as Skia's layers do).
    if canvas._clip is not None:
        canvas._clip = _open(box)
    return layer


def _mask_runs(layer: Layer, box) -> Clip:
    """The layer's mask over ``box`` as a Clip."""
    if isinstance(layer.mask, tuple):
        verbs, points = layer.mask
        if verbs.size == 0 or _outside(points, box):
            return EMPTY_CLIP
        return _coverage_runs(verbs, points, box, False, True, check_tolerance(None))
    source = layer.mask
    common = _intersect(box, (0, 0, source.width, source.height))
    if common is None:
        return EMPTY_CLIP
    x0, y0, x1, y1 = common
    px = source.to_premultiplied()[y0:y1, x0:x1].astype(np.float64)
    if layer.mask_mode == "alpha":
        values = px[..., 3] / 255.0
    else:
        values = (0.2126 * px[..., 0] + 0.7152 * px[..., 1] + 0.0722 * px[..., 2]) / 255.0
    return _clip_of(*_k.runs_from_map(values, x0, y0))


def end_layer(canvas, layer: Layer) -> None:
    """Pop ``layer`` (the top one) and composite it onto what is below."""
    canvas._layers = canvas._layers[:-1]
    canvas._clip = layer.clip
    try:
        _composite(canvas, layer)
    finally:
        layer.release()


def _composite(canvas, layer: Layer) -> None:
    bounds = raster_box(canvas)
    box = None if layer.box is None or bounds is None else _intersect(layer.box, bounds)
    if box is None:
        return
    coverage = canvas._clip
    if layer.mask is not None:
        coverage = _times(_mask_runs(layer, box), coverage)
        if _empty(coverage):
            return  # nothing of the mask shows
    x0, y0, x1, y1 = box
    rows = np.arange(y0, y1, dtype=np.int64)
    pos = np.column_stack([rows, np.full_like(rows, x0), np.full_like(rows, x1)])
    cov = np.ones(rows.shape[0])
    source = Source(_k.SHADER_IMAGE, 0, _NO_PARAMS, *_NO_INTERVALS, _k.SPREAD_PAD)
    paint_spans(canvas, pos, cov, 0, 0, source, layer.blend, layer.opacity, layer.pixels,
                layer.x0, layer.y0, coverage)
