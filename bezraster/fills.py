"""Many fills in one call: Canvas.fill_many's checks and dispatch.

``Canvas.fill_many(paths, colors)`` draws what ``Canvas.fill`` would draw
for each path in turn, to the bit.  Flat colours drawn with blend "normal"
under no clip, directly or into a layer, go to kernels/fill.py
``fill_batch``: the same kernels on the same pixels in the same order as
one call each, but one call from Python for all of them (a numba call costs
about a microsecond of dispatch and boxing; a 13 px glyph's fill about
five of work, docs/measurements.md).  Everything is checked before
anything is drawn, and an error names the index.  Inside a layer, the
paths are cut where the layer's buffer grows, each run drawn at the offset
that one call per path would have drawn it at (layers.py).  Anything else
(gradients, blend modes, clips) is drawn by ``Canvas.fill`` one path at a
time, an error naming the index of the path it stopped at.

``play_run`` is display.play's use of it: a run of consecutive flat fills.
"""

from __future__ import annotations

import math

import numpy as np

from .checks import is_number
from .flatten import check_tolerance
from .kernels.fill import fill_batch
from . import layers as _layers
from .paint import Gradient
from .path import Path
from .raster import MAX_COORDINATE, bad_point_error, check_fill_rule, checked_arrays, \
    path_arrays
from .scratch import grow_scratch, scratch
from .transforms import check_matrix

WHERE = "Canvas.fill_many"


def fill_many(canvas, paths, colors, fill_rule, antialias, tolerance, transform, blend,
              premultiplied) -> None:
    """Canvas.fill_many (see there); ``premultiplied``: Canvas's colour cache."""
    paths = paths if isinstance(paths, (list, tuple)) else list(paths)
    n = len(paths)
    colors, one_color = _per_path(colors, n, "colors", _one_color)
    rules, one_rule = _per_path(fill_rule, n, "fill_rule", lambda v: isinstance(v, str))
    if (blend != "normal" or not batched(canvas)
            or any(isinstance(c, Gradient) for c in (colors[:1] if one_color else colors))):
        _one_by_one(canvas, paths, colors, rules, antialias, tolerance, transform, blend)
        return
    try:
        tol = check_tolerance(tolerance)
    except (TypeError, ValueError) as exc:
        raise type(exc)(f"{WHERE}: {exc}") from None
    premul = np.asarray(_each(colors, one_color, premultiplied, "colors"), dtype=np.int64)
    flags = np.asarray(_each(rules, one_rule, check_fill_rule, "fill_rule"), dtype=np.int64)
    flags |= 2 if antialias else 0  # bit 0: even-odd, bit 1: anti-aliased
    if transform is not None:  # as Canvas.fill maps each path
        matrix = check_matrix(f"{WHERE}: transform", transform)
        paths = [_path(i, p).transformed(matrix) for i, p in enumerate(paths)]
    if canvas._layers:
        _into_layer(canvas, [_checked(i, p) for i, p in enumerate(paths)], premul, flags, tol)
        return
    # Paths off the canvas are not culled here: the kernels cull them as cheaply.
    _draw(canvas._pixels, [_arrays(i, p) for i, p in enumerate(paths)], premul, flags,
          MAX_COORDINATE, tol, 0, 0)


def batched(canvas) -> bool:
    """Whether fill_many draws flat colours in one call on ``canvas`` now
    (checking all first): under no clip, or into a layer under an open one."""
    if canvas._layers:
        return canvas._clip is None or canvas._clip.pos is None
    return canvas._clip is None


def play_run(canvas, run, tolerance, play_one) -> None:
    """Play a run of display.Fill operations (flat colours, blend "normal",
    one antialias) as display.play would one by one with ``play_one(op)``,
    in one fill_many where it can.  When an operation is refused, those
    before it are drawn, and it is played alone (which raises or skips it
    with the very error Canvas.fill gives)."""
    if not batched(canvas):
        for op in run:
            play_one(op)
        return
    start = 0
    while start < len(run):
        paths, stop = [], len(run)
        for i in range(start, len(run)):
            try:
                paths.append(_device_path(run[i]))
            except (TypeError, ValueError):
                stop = i  # refused: played alone below
                break
        part = run[start:start + len(paths)]
        try:
            _fill_ops(canvas, paths, part, tolerance)
        except (TypeError, ValueError) as exc:
            k = getattr(exc, "index", None)
            if k is None:  # not one path's fault (the tolerance, say): each says it
                for op in run[start:]:
                    play_one(op)
                return
            _fill_ops(canvas, paths[:k], part[:k], tolerance)
            stop = start + k
        if stop < len(run):
            play_one(run[stop])
        start = stop + 1


def _device_path(op):
    """The op's path in device pixels, mapped as Canvas.fill maps it."""
    if op.transform is None:
        return op.path
    path_arrays(op.path, "Canvas.fill")
    return op.path.transformed(check_matrix("Canvas.fill: transform", op.transform))


def _fill_ops(canvas, paths, ops, tolerance) -> None:
    if paths:
        canvas.fill_many(paths, [op.paint for op in ops], [op.fill_rule for op in ops],
                         ops[0].antialias, tolerance)


def _at(index: int, exc: Exception) -> Exception:
    """``exc`` marked with the index of the path it refuses (play_run reads it)."""
    exc.index = index
    return exc


def _path(i: int, path):
    try:
        path_arrays(path, WHERE)
    except TypeError:
        raise _at(i, TypeError(f"{WHERE}: paths[{i}]: expected a bezraster.Path, got "
                               f"{type(path).__name__}")) from None
    return path


def _arrays(i: int, path) -> tuple:
    """(verbs, points) of path i; its points are checked by the kernel, unless
    a fill checked them before (raster.checked_arrays)."""
    if type(path) is Path:  # the common case in one attribute read (2000 glyphs: 4 ms saved)
        checked = path._checked
        if checked is None:
            return path.verbs, path.points
    else:
        checked = getattr(path, "_checked", None)
    if checked is None:
        return path_arrays(_path(i, path), WHERE)
    if checked.bad >= 0:
        raise _at(i, bad_point_error(checked.points, checked.bad, f"{WHERE}: paths[{i}]"))
    return checked.verbs, checked.points


def _checked(i: int, path):
    c = checked_arrays(_path(i, path), WHERE)
    if c.bad >= 0:
        raise _at(i, bad_point_error(c.points, c.bad, f"{WHERE}: paths[{i}]"))
    return c


def _one_color(value) -> bool:
    """True for what is one colour, not one per path: a string, or 3-4 numbers."""
    if isinstance(value, str) or isinstance(value, Gradient):
        return True
    try:
        return 3 <= len(value) <= 4 and all(is_number(v) for v in value)
    except TypeError:
        return False


def _per_path(value, n: int, name: str, is_one) -> tuple[list, bool]:
    """(``value`` for each of n paths, whether it is one for all): one for
    all, or a sequence of n."""
    if is_one(value):
        return [value] * n, True
    try:
        values = list(value)
    except TypeError:
        raise TypeError(f"{WHERE}: {name} must be one value or a sequence of one per path, "
                        f"got {type(value).__name__}") from None
    if len(values) != n:
        raise ValueError(f"{WHERE}: {n} paths but {len(values)} {name}")
    return values, False


def _each(values: list, one: bool, convert, name: str) -> list:
    """convert(value) for each path (once when one value is for all); an
    error names the index."""
    out = []
    for i, value in enumerate(values[:1] if one else values):
        try:
            out.append(convert(value))
        except (TypeError, ValueError) as exc:
            where = name if one else f"{name}[{i}]"
            raise _at(i, type(exc)(f"{WHERE}: {where}: {exc}")) from None
    return out * len(values) if one else out


def _draw(pixels, arrays: list, premul, flags, limit: float, tol, x0: int, y0: int) -> None:
    """Fill the paths of ``arrays`` ((verbs, points) each) in one kernel call,
    their points moved by (-x0, -y0) as layers._translated moves them; a
    point beyond ±limit is refused naming its path, before anything is drawn."""
    if not arrays or pixels.size == 0:
        return
    verbs = np.concatenate([v for v, _ in arrays])
    points = np.concatenate([p for _, p in arrays])
    if x0 or y0:
        points -= np.array([float(x0), float(y0)])
    verbs.flags.writeable = False  # the kernels' one specialisation (raster.path_arrays)
    points.flags.writeable = False
    verb_starts = np.zeros(len(arrays) + 1, dtype=np.int64)
    np.cumsum([v.size for v, _ in arrays], out=verb_starts[1:])
    bad, wanted = fill_batch(pixels, verbs, points, verb_starts, premul, flags, limit, tol,
                             scratch())
    if wanted:
        grow_scratch(wanted)
    if bad >= 0:
        starts = np.cumsum([0] + [len(p) for _, p in arrays])
        k = int(np.searchsorted(starts, bad, side="right")) - 1
        raise _at(k, bad_point_error(arrays[k][1], int(bad - starts[k]), f"{WHERE}: paths[{k}]"))


def _into_layer(canvas, checked: list, premul, flags, tol) -> None:
    """The paths into the top layer, as layers._fill_layer_flat draws each:
    the layer grown to hold a path's control box first, so a run of paths
    is drawn at once only while the layer's buffer stays where it is."""
    layer = canvas._layers[-1]
    bounds = _layers.raster_box(canvas) or (0, 0, 0, 0)
    run = []
    for k, c in enumerate(checked):
        if not c.verbs.size:
            continue
        if layer.box != layer.limit:
            px0, py0, px1, py1 = c.box
            box = (math.floor(px0), math.floor(py0), math.ceil(px1) + 1, math.ceil(py1) + 1)
            if not layer.holds(box):
                _draw_run(layer, checked, premul, flags, run, tol)
                run = []
                layer.include(box)
            if layer.box is None or _layers._intersect(layer.box, bounds) is None:
                continue
        run.append(k)
    _draw_run(layer, checked, premul, flags, run, tol)


def _draw_run(layer, checked: list, premul, flags, run: list, tol) -> None:
    # Checked already (math.inf: moved to the layer's corner, a point may
    # pass the limit, as layers.fill lets it).
    if run:
        _draw(layer.pixels, [checked[k][:2] for k in run], premul[run], flags[run], math.inf,
              tol, layer.x0, layer.y0)


def _one_by_one(canvas, paths, colors, rules, antialias, tolerance, transform, blend) -> None:
    for i, path in enumerate(paths):
        try:
            canvas.fill(path, colors[i], rules[i], antialias, tolerance, transform, blend)
        except (TypeError, ValueError) as exc:
            if type(exc) not in (TypeError, ValueError):
                raise
            message = str(exc).removeprefix("Canvas.fill: ")
            raise type(exc)(f"{WHERE}: paths[{i}]: {message}") from exc
