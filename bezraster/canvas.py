"""Canvas: an RGBA8 pixel buffer that paths are drawn into.

The only stage that touches pixels.  Pixels are stored premultiplied in a
(height, width) uint32 array (bytes R, G, B, A) as Skia's N32 surfaces are,
so that blending matches Skia's; ``to_array`` converts to straight RGBA.
"""

from __future__ import annotations

import sys
import threading
from functools import lru_cache

import numpy as np

from . import __version__
from .atomic import write_atomically
from .color import parse_color
from .flatten import check_tolerance
from .kernels.composite import premultiplied_color
from .kernels.fill import fill_path, stroke_path
from .path import check_matrix
from .raster import MAX_COORDINATE, bad_point_error, check_fill_rule, path_arrays
from .stroke import MAX_DASHES, MAX_OUTLINE_VERTICES, hairline_color, prepare_stroke, refusal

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

    def __init__(self, width: int, height: int, background=None):
        self.width, self.height = _check_size(width, height)
        self._pixels = np.zeros((self.height, self.width), dtype=np.uint32)
        if background is not None:
            self._pixels[:] = premultiplied_color(*parse_color(background))

    def __repr__(self) -> str:
        return f"Canvas({self.width}, {self.height})"

    def fill(self, path, color, fill_rule: str = "nonzero", antialias: bool = True,
             tolerance: float | None = None, transform=None) -> "Canvas":
        """Fill ``path`` with ``color``; returns self.

        Every contour is closed implicitly.  ``tolerance`` is the flatness
        tolerance in pixels (None: bezraster.flatten.DEFAULT_TOLERANCE).
        ``transform`` (a, b, c, d, e, f), SVG order, maps the path to device
        pixels; None: the path is in device pixels already.
        """
        premul = _premultiplied(color)
        evenodd = check_fill_rule(fill_rule)
        tol = check_tolerance(tolerance)
        if transform is not None:
            path_arrays(path, "Canvas.fill")  # a TypeError naming us for a non-path
            path = path.transformed(check_matrix("Canvas.fill: transform", transform))
        verbs, points = path_arrays(path, "Canvas.fill")
        if verbs.size == 0:
            return self
        bad, scratch = fill_path(self._pixels, verbs, points, MAX_COORDINATE, tol,
                                 evenodd, bool(antialias), premul, _scratch())
        _keep_scratch(scratch)
        if bad >= 0:
            raise bad_point_error(points, bad, "Canvas.fill")
        return self

    def stroke(self, path, color, width: float = 1.0, join: str = "miter", cap: str = "butt",
               miter_limit: float = 4.0, dash=None, dash_offset: float = 0.0,
               antialias: bool = True, tolerance: float | None = None,
               transform=None) -> "Canvas":
        """Stroke ``path`` with ``color``; returns self.

        Style arguments as in bezraster.stroke (SVG semantics; width 0 is a
        one-pixel hairline).  ``transform`` maps the path *and the pen* to
        device pixels (a non-uniform scale makes the stroke thicker one way);
        ``tolerance`` is in device pixels whatever the transform.
        """
        style, plan = prepare_stroke(width, join, cap, miter_limit, dash, dash_offset,
                                     tolerance, transform, self.width, self.height, antialias)
        verbs, points = path_arrays(path, "Canvas.stroke")
        if verbs.size == 0 or plan is None:  # None: a singular transform, no area anywhere
            return self
        if transform is not None:
            _check_device_reach(points, plan, "Canvas.stroke")
        if plan.coverage < 1.0:
            premul = premultiplied_color(*hairline_color(parse_color(color), plan.coverage))
        else:
            premul = _premultiplied(color)
        bad, refused, amount, scratch = stroke_path(
            self._pixels, verbs, points, MAX_COORDINATE, plan.tolerance, plan.clip,
            plan.radius, style.join, style.cap, style.miter_limit, style.dash,
            style.dash_phase, float(MAX_DASHES), plan.hairline, plan.extend, plan.matrix,
            MAX_OUTLINE_VERTICES, plan.corners, bool(antialias), premul, _scratch())
        _keep_scratch(scratch)
        if bad >= 0:
            raise bad_point_error(points, bad, "Canvas.stroke")
        if refused:
            raise ValueError(f"Canvas.stroke: {refusal(refused, amount, dash)}")
        return self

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
        from PIL.PngImagePlugin import PngInfo
        info = PngInfo()
        info.add_text("Software", f"bezraster {__version__}")
        if tolerance is not None:
            info.add_text("bezraster:tolerance", repr(check_tolerance(tolerance)))
        write_atomically(filename, lambda fh: self.to_image().save(
            fh, format="PNG", pnginfo=info, compress_level=6), suffix=".png")


def _check_device_reach(points, plan, where: str) -> None:
    """Refuse a transformed stroke whose outline would leave the supported
    coordinate range (the user points themselves are checked by the kernel)."""
    if not np.isfinite(points).all():
        return  # the kernel names the bad point
    a, b, c, d, e, f = plan.matrix
    lo, hi = points.min(axis=0), points.max(axis=0)
    corners = np.array([(x, y) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])])
    with np.errstate(over="ignore", invalid="ignore"):
        xs = a * corners[:, 0] + c * corners[:, 1] + e
        ys = b * corners[:, 0] + d * corners[:, 1] + f
        reach = np.abs(plan.matrix[:4]).sum() * (plan.radius + 1.0)
        extent = max(np.abs(xs).max(), np.abs(ys).max()) + reach
    if not extent <= MAX_COORDINATE:
        raise ValueError(f"{where}: the transformed stroke reaches {extent:.3g} px, beyond the "
                         f"supported range of ±{MAX_COORDINATE:g}")


# The dense sweep's accumulation buffer (kernels/scan.py sweep_dense), kept
# all zero between fills and reused across canvases of one thread: fresh
# memory costs a page fault per 4 KiB on first touch, as much as the sweep
# itself.  Buffers over SCRATCH_KEEP_BYTES are not kept.
SCRATCH_KEEP_BYTES = 64 << 20
_scratch_pool = threading.local()


def _scratch() -> np.ndarray:
    buf = getattr(_scratch_pool, "buffer", None)
    return buf if buf is not None else np.zeros(0)


def _keep_scratch(buf: np.ndarray) -> None:
    if buf.nbytes <= SCRATCH_KEEP_BYTES:
        _scratch_pool.buffer = buf


@lru_cache(maxsize=1024)
def _premultiplied_cached(color) -> int:
    return premultiplied_color(*parse_color(color))


def _premultiplied(color) -> int:
    """Skia-quantised premultiplied uint32 of a color, cached by value."""
    try:
        return _premultiplied_cached(color)
    except TypeError:  # unhashable (a list or an array): parse each time
        return premultiplied_color(*parse_color(color))
