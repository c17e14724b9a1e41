"""Canvas: an RGBA8 pixel buffer that paths are drawn into.

The only stage that touches pixels.  Pixels are stored premultiplied in a
(height, width) uint32 array (bytes R, G, B, A) as Skia's N32 surfaces are,
so that blending matches Skia's; ``to_array`` converts to straight RGBA.
"""

from __future__ import annotations

import sys
from contextlib import contextmanager
from functools import lru_cache

import numpy as np

from .atomic import write_atomically
from . import stroke_defaults as pen
from .checks import check_numbers
from .color import parse_color
from .flatten import DEFAULT_TOLERANCE, check_tolerance
from .path import Path
from .kernels.composite import premultiplied_color
from .kernels.fill import fill_checked, stroke_checked
from . import fills as _fills
from . import layers as _layers
from .paint import Gradient
from .png import encode_png
from .raster import (MAX_COORDINATE, bad_point_error, check_device_reach, check_fill_rule,
                     checked_arrays, path_arrays)
from .scratch import grow_scratch as _grow_scratch
from .scratch import keep_scratch as _keep_scratch
from .scratch import scratch as _scratch
from .stroke import hairline_color, prepare_stroke_call, refusal
from .transforms import check_matrix

if sys.byteorder != "little":  # the uint32 <-> RGBA byte view below assumes it
    raise ImportError("bezraster needs a little-endian machine (pixels are RGBA bytes "
                      "packed in uint32 with R lowest)")

#: Largest canvas side, in pixels.
MAX_SIDE = 65536
#: Largest canvas area: 2^28 pixels is 1 GiB of RGBA8.
MAX_PIXELS = 1 << 28


def _check_size(width, height) -> tuple[int, int]:
    for name, value in (("width", width), ("height", height)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"Canvas {name} must be an integer, got {value!r}")
        if not 1 <= value <= MAX_SIDE:
            raise ValueError(f"Canvas {name} must be between 1 and {MAX_SIDE}, got {value}")
    if width * height > MAX_PIXELS:
        raise ValueError(f"Canvas of {width} x {height} = {width * height} pixels is over the "
                         f"limit of {MAX_PIXELS} pixels (1 GiB of RGBA)")
    return int(width), int(height)


class Canvas:
    """A width x height RGBA image; ``background=None`` is transparent."""

    # Drawing state (bezraster/layers.py): no clip, no layer.  While both
    # hold, a flat colour drawn with blend "normal" takes the fast path.
    _clip = None
    _layers = ()

    def __init__(self, width: int, height: int, background=None):
        self.width, self.height = _check_size(width, height)
        self._pixels = np.zeros((self.height, self.width), dtype=np.uint32)
        if background is not None:
            self._pixels[:] = premultiplied_color(*parse_color(background))

    def __repr__(self) -> str:
        return f"Canvas({self.width}, {self.height})"

    def fill(self, path, color, fill_rule: str = "nonzero", antialias: bool = True,
             tolerance: float | None = None, transform=None, blend: str = "normal") -> "Canvas":
        """Fill ``path`` with ``color``; returns self.

        Every contour is closed implicitly.  ``tolerance`` is the flatness
        tolerance in pixels (None: bezraster.flatten.DEFAULT_TOLERANCE).
        ``transform`` (a, b, c, d, e, f), SVG order, maps the path to device
        pixels; None: the path is in device pixels already.  ``color`` may
        also be a gradient (bezraster.paint, mapped by ``transform`` too);
        ``blend`` is a W3C blend mode (bezraster.paint.BLEND_MODES).
        """
        if (blend != "normal" or self._clip is not None or self._layers
                or isinstance(color, Gradient)):
            _layers.fill(self, path, color, fill_rule, antialias, tolerance, transform, blend)
            return self
        # The common case (a Path drawn before, no transform) costs about
        # 1.5 us of Python here, before the kernel: a page of glyphs is
        # thousands of calls, and each line below was measured.
        premul = _premultiplied(color)
        evenodd = check_fill_rule(fill_rule)
        tol = DEFAULT_TOLERANCE if tolerance is None else check_tolerance(tolerance)
        if transform is not None:
            path_arrays(path, "Canvas.fill")  # a TypeError naming us for a non-path
            path = path.transformed(check_matrix("Canvas.fill: transform", transform))
        checked = path._checked if type(path) is Path else None
        if checked is None:
            checked = checked_arrays(path, "Canvas.fill")  # then kept on the Path
        verbs, points, bad, box = checked
        if bad >= 0:
            raise bad_point_error(points, bad, "Canvas.fill")
        if (verbs.shape[0] == 0 or box[0] >= self.width or box[1] >= self.height
                or box[2] <= 0.0 or box[3] <= 0.0):  # raster.outside_box, inline
            return self
        wanted = fill_checked(self._pixels, verbs, points, tol, evenodd, antialias is True or
                              bool(antialias), premul, _scratch())
        if wanted:
            _grow_scratch(wanted)
        return self

    def _play_fills(self, run, tolerance, play_one) -> None:
        """display.play's runs of flat-colour fills, in one fill_many where it
        can (fills.play_run)."""
        _fills.play_run(self, run, tolerance, play_one)

    def fill_many(self, paths, colors, fill_rule="nonzero", antialias: bool = True,
                  tolerance: float | None = None, transform=None,
                  blend: str = "normal") -> "Canvas":
        """Fill each of ``paths`` in turn, as ``fill`` would one by one (the
        same pixels, to the bit); returns self.

        ``colors``: one colour (or gradient) per path, or one for all (a
        string, or a tuple of 3 or 4 numbers); ``fill_rule`` likewise one
        for all or one per path; the other keywords as in fill, for all.
        Flat colours drawn with blend "normal" and no transform, under no
        clip (into a layer or not), are checked before any is drawn, and
        then drawn in one kernel call; other fills are drawn one at a time.
        Errors name the index: ``Canvas.fill_many: paths[3]: ...``.
        """
        _fills.fill_many(self, paths, colors, fill_rule, antialias, tolerance, transform, blend,
                         _premultiplied)
        return self

    def stroke(self, path, color, width: float = pen.WIDTH, join: str = pen.JOIN,
               cap: str = pen.CAP, miter_limit: float = pen.MITER_LIMIT, dash=pen.DASH,
               dash_offset: float = pen.DASH_OFFSET, antialias: bool = True,
               tolerance: float | None = None, transform=None, blend: str = "normal",
               style=None) -> "Canvas":
        """Stroke ``path`` with ``color``; returns self.

        Style arguments as in bezraster.stroke (SVG semantics; width 0 is a
        one-pixel hairline), or ``style``, a bezraster.display.StrokeStyle
        (then the six pen keywords must be left out).  ``transform`` maps the
        path *and the pen* to device pixels (a non-uniform scale makes the
        stroke thicker one way); ``tolerance`` is in device pixels whatever
        the transform.  ``color`` and ``blend`` as in fill.
        """
        if style is not None:
            width, join, cap, miter_limit, dash, dash_offset = _pen_of(
                style, (width, join, cap, miter_limit, dash, dash_offset))
        if not (type(width) in _PLAIN and type(miter_limit) in _PLAIN and dash is None
                and type(dash_offset) in _PLAIN):  # the plain case passes: 3 us saved a call
            check_numbers("Canvas.stroke", width=width, miter_limit=miter_limit, dash=dash,
                          dash_offset=dash_offset)  # before the cache, where True == 1
        if blend != "normal" or self._clip is not None or self._layers \
                or isinstance(color, Gradient):
            _layers.stroke(self, path, color, width, join, cap, miter_limit, dash, dash_offset,
                           antialias, tolerance, transform, blend)
            return self
        style, plan, pen = prepare_stroke_call(width, join, cap, miter_limit, dash, dash_offset,
                                               tolerance, transform, self.width, self.height,
                                               antialias, MAX_COORDINATE)
        verbs, points = path_arrays(path, "Canvas.stroke")
        if verbs.size == 0 or plan is None:  # None: a singular transform, no area anywhere
            return self
        if transform is not None:
            check_device_reach(points, plan, "Canvas.stroke")
        if plan.coverage < 1.0:
            premul = premultiplied_color(*hairline_color(parse_color(color), plan.coverage))
        else:
            premul = _premultiplied(color)
        # The pen, plan and limits travel as one array (stroke.pen_array):
        # the dispatcher types every argument of a call.
        bad, refused, amount, wanted = stroke_checked(self._pixels, verbs, points, pen,
                                                      style.dash, premul, _scratch())
        if wanted:
            _grow_scratch(wanted)
        if bad >= 0:
            raise bad_point_error(points, bad, "Canvas.stroke")
        if refused:
            raise ValueError(f"Canvas.stroke: {refusal(refused, amount, dash)}")
        return self

    # ------------------------------------------- clips and layers (layers.py)
    def clip(self, path, fill_rule: str = "nonzero", antialias: bool = True,
             tolerance: float | None = None, transform=None) -> "Canvas":
        """Intersect the clip with ``path``: later drawing is multiplied by
        its exact area coverage (its aliased one when ``antialias`` is
        False) until the enclosing ``saved()`` or ``layer()`` ends; returns
        self.  Arguments as in fill."""
        _layers.clip(self, path, fill_rule, antialias, tolerance, transform)
        return self

    @contextmanager
    def saved(self):
        """``with canvas.saved():`` restores the clip on exit."""
        clip = self._clip
        try:
            yield self
        finally:
            self._clip = clip

    @contextmanager
    def layer(self, opacity: float = 1.0, blend: str = "normal", mask=None,
              mask_mode: str = "luminance"):
        """``with canvas.layer(...):`` draws into an isolated group that is
        composited on exit with ``opacity`` (0..1), ``blend`` (as in fill)
        and ``mask``: None, a Path in device pixels (its coverage), or a
        Canvas aligned with this one whose luminance, or alpha with
        ``mask_mode="alpha"``, multiplies the group.  The clip set inside
        ends with it; if the block raises, the group is dropped."""
        layer = _layers.begin_layer(self, opacity, blend, mask, mask_mode, Canvas)
        try:
            yield self
        except BaseException:
            self._layers = self._layers[:self._layers.index(layer)]
            self._clip = layer.clip
            layer.release()
            raise
        _layers.end_layer(self, layer)

    @classmethod
    def from_array(cls, array, premultiplied: bool = False) -> "Canvas":
        """A canvas holding ``array``: (H, W, 4) RGBA or (H, W, 3) RGB, uint8
        or floats in 0..1, straight unless ``premultiplied``.  A C-contiguous
        writable (H, W, 4) uint8 premultiplied array is drawn onto in place
        (the canvas shares its memory); anything else is converted (a copy)."""
        pixels = _pixels_from_array(array, premultiplied)
        canvas = cls.__new__(cls)
        canvas.width, canvas.height = _check_size(pixels.shape[1], pixels.shape[0])
        canvas._pixels = pixels
        return canvas

    def _repr_png_(self) -> bytes:
        """PNG bytes, so that Jupyter shows a canvas as an image."""
        import io
        buffer = io.BytesIO()
        self.to_image().save(buffer, format="PNG")
        return buffer.getvalue()

    def to_premultiplied(self) -> np.ndarray:
        """(H, W, 4) uint8 premultiplied RGBA view of the pixels (no copy)."""
        return self._pixels.view(np.uint8).reshape(self.height, self.width, 4)

    def to_array(self) -> np.ndarray:
        """(H, W, 4) uint8 straight (not premultiplied) RGBA, a new array."""
        premul = self.to_premultiplied()
        alpha = premul[..., 3:4].astype(np.uint32)
        out = premul.copy()
        partial = (alpha[..., 0] > 0) & (alpha[..., 0] < 255)
        if partial.any():
            a = alpha[partial]
            c = premul[partial][:, :3].astype(np.uint32)
            out[partial, :3] = np.minimum((c * 255 + a // 2) // a, 255).astype(np.uint8)
        out[alpha[..., 0] == 0] = 0
        return out

    def to_image(self):
        """A Pillow image, mode "RGBA"."""
        from PIL import Image
        return Image.fromarray(self.to_array(), "RGBA")

    def save(self, filename, tolerance: float | None = None) -> None:
        """Write a PNG atomically: a temporary file renamed into place."""
        text = {} if tolerance is None else {"bezraster:tolerance":
                                             repr(check_tolerance(tolerance))}
        data = encode_png(self, text)
        write_atomically(filename, lambda fh: fh.write(data), suffix=".png")


def _pixels_from_array(array, premultiplied: bool) -> np.ndarray:
    """The (H, W) uint32 premultiplied pixels of Canvas.from_array's input."""
    if not isinstance(array, np.ndarray):
        raise TypeError(f"Canvas.from_array: expected a numpy array, got {type(array).__name__}")
    if array.ndim != 3 or array.shape[2] not in (3, 4):
        raise ValueError(f"Canvas.from_array: expected an (H, W, 4) or (H, W, 3) array, "
                         f"got shape {array.shape}")
    _check_size(array.shape[1], array.shape[0])
    if array.dtype == np.uint8:
        if premultiplied and (array[..., :3] > array[..., 3:]).any():
            raise ValueError("Canvas.from_array: a premultiplied color channel exceeds its alpha")
        if (premultiplied and array.shape[2] == 4 and array.flags.c_contiguous
                and array.flags.writeable):
            return array.view(np.uint32).reshape(array.shape[:2])  # drawn onto in place
        rgba = array.astype(np.int64)
    elif np.issubdtype(array.dtype, np.floating):
        if not (np.isfinite(array).all() and array.min() >= 0.0 and array.max() <= 1.0):
            raise ValueError("Canvas.from_array: float values must be finite and in 0..1")
        rgba = np.floor(array * 255.0 + 0.5).astype(np.int64)
    else:
        raise TypeError(f"Canvas.from_array: expected uint8 or float values, got {array.dtype}")
    if rgba.shape[2] == 3:
        rgba = np.concatenate([rgba, np.full(rgba.shape[:2] + (1,), 255)], axis=2)
    if premultiplied:
        if (rgba[..., :3] > rgba[..., 3:]).any():
            raise ValueError("Canvas.from_array: a premultiplied color channel exceeds its alpha")
    else:  # Skia's premultiplication of 8-bit values
        rgba[..., :3] = (rgba[..., :3] * rgba[..., 3:] + 127) // 255
    rgba = rgba.astype(np.uint32)
    return np.ascontiguousarray(rgba[..., 0] | (rgba[..., 1] << 8) | (rgba[..., 2] << 16)
                                | (rgba[..., 3] << 24))


def _pen_of(style, keywords: tuple) -> tuple:
    """The six pen arguments of a StrokeStyle; TypeError if keywords were given too."""
    if not all(hasattr(style, k) for k in ("width", "join", "cap", "miter_limit", "dash",
                                           "dash_offset")):
        raise TypeError(f"Canvas.stroke: style must be a bezraster.display.StrokeStyle, "
                        f"got {type(style).__name__}")
    defaults = (pen.WIDTH, pen.JOIN, pen.CAP, pen.MITER_LIMIT, pen.DASH, pen.DASH_OFFSET)
    if any(k is not d and k != d for k, d in zip(keywords, defaults)):
        raise TypeError("Canvas.stroke: give style= or the pen keywords (width, join, cap, "
                        "miter_limit, dash, dash_offset), not both")
    return (style.width, style.join, style.cap, style.miter_limit,
            None if style.dash is None else list(style.dash), style.dash_offset)


@lru_cache(maxsize=1024)
def _premultiplied_of_string(color: str) -> int:
    return premultiplied_color(*parse_color(color))


#: Exact types that check_numbers passes as they are (bool is not int here).
_PLAIN = (float, int)

#: The last colour object quantised, and its value.  Drawing many shapes in
#: one colour passes the same object each time; an identity test (30 ns) is
#: exact for a string or a tuple of floats, both immutable, and the memo
#: keeps the object alive, so its id cannot be reused.  (A cache by value
#: cannot be exact for tuples: (True, 0, 0) == (1, 0, 0), and only the
#: second is a colour.)
_last_color: tuple = (None, 0)


def _premultiplied(color) -> int:
    """Skia-quantised premultiplied uint32 of a color (parse_color's rules).

    A tuple of four floats in 0..1 is quantised directly: parse_color would
    return it unchanged, and scenes of random colours (5000 strokes, each
    its own) would otherwise parse every time, some 6 us a call."""
    global _last_color
    last = _last_color
    if color is last[0]:
        return last[1]
    if type(color) is str:
        premul = _premultiplied_of_string(color)
    elif type(color) is tuple and len(color) == 4 and _unit_floats(*color):
        premul = premultiplied_color(*color)
    elif type(color) is tuple and len(color) == 3 and _unit_floats(*color, 1.0):
        premul = premultiplied_color(*color, 1.0)
    else:  # other numbers, other lengths, lists, arrays: parse each time
        return premultiplied_color(*parse_color(color))
    _last_color = (color, premul)
    return premul


def _unit_floats(r, g, b, a) -> bool:
    return (type(r) is float and type(g) is float and type(b) is float and type(a) is float
            and 0.0 <= r <= 1.0 and 0.0 <= g <= 1.0 and 0.0 <= b <= 1.0 and 0.0 <= a <= 1.0)
