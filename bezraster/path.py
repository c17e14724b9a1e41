"""Paths: contours of Bezier segments, stored as verbs + points.

A ``Path`` is what every geometry source (curve lists, SVG path data, glyph
outlines) becomes and what the flattener, the stroker and the rasterizer
consume.  The representation is fixed (the kernels read it directly):

* ``verbs``: uint8 array.  MOVE=0 and LINE=1 consume one point, QUAD=2 two
  (control, end), CUBIC=3 three; a Bezier of degree d >= 4 has verb code d and
  consumes d points (its control points after the current point, then its
  end); CLOSE=255 consumes none.
* ``points``: float64 array of shape (n, 2), C-contiguous, always finite.

Every contour starts with MOVE.  The builder follows SVG semantics: drawing
with no current point is an error; after ``close()`` the current point is the
contour's start, and the next drawing verb first inserts an implicit MOVE to
it.  Two MOVEs in a row collapse into the second (the first would be an empty
contour).  A trailing MOVE with nothing after it is kept: it draws nothing
when filled or stroked, and keeping it makes ``Path`` round-trip SVG data
such as ``"M 1 2"``.

While building, verbs and coordinates go into Python lists (cheap appends);
the arrays are built on first access and cached until the next append.  The
cached arrays are read-only so that no consumer can corrupt the path, and
so that what the Canvas checked of them once (every point finite and in
range, their bounding box) holds until the next append.
"""

from __future__ import annotations

import math
from typing import Iterable, Iterator, NamedTuple, Sequence

import numpy as np

from . import stroke_defaults as pen
from . import svgpath
from .checks import check_length, check_numbers, number, number_array
from .contours import Contours
from .transforms import check_matrix  # noqa: F401  (re-exported: bezraster.path.check_matrix)
from .verbs import CLOSE, CUBIC, LINE, MAX_DEGREE, MOVE, QUAD, points_per_verb  # noqa: F401

# Control-point distance for a quarter circle of radius 1 as a cubic:
# the curve passes through the arc's midpoint when k = 4/3 (sqrt(2) - 1).
# The radial error peaks at about 2.7e-4 of the radius (measured in tests).
CIRCLE_K = 4.0 / 3.0 * (math.sqrt(2.0) - 1.0)


def _check_number(where: str, name: str, value) -> float:
    """``value`` as a float, or ValueError/TypeError naming ``where`` and ``name``."""
    return number(value, name, where)  # the one policy: bezraster/checks.py


def _check_point(where: str, name: str, p) -> tuple[float, float]:
    check_length(p, 2, where, f"{name}={p!r} is not an (x, y) pair",
                 f"{name} has {{n}} coordinates, expected 2")
    return (_check_number(where, f"{name}.x", p[0]), _check_number(where, f"{name}.y", p[1]))


class Contour(NamedTuple):
    """One subpath: its start point, its drawing segments, whether it is closed.

    Each segment is ``(verb, control_points)`` where ``control_points`` is a
    (degree + 1, 2) array that starts at the segment's start point.  A closed
    contour whose last point differs from its start does *not* list the
    closing line among the segments (a stroker joins it differently); it is
    implied by ``closed``.
    """

    start: tuple[float, float]
    segments: list[tuple[int, np.ndarray]]
    closed: bool


class Path(Contours):
    """A sequence of contours made of lines and Bezier curves of any degree."""

    __slots__ = ("_verb_array", "_point_array", "_checked")

    def __init__(self) -> None:
        super().__init__()  # the verb and coordinate lists, and the contour state
        self._verb_array: np.ndarray | None = None
        self._point_array: np.ndarray | None = None
        # What the Canvas checked of the arrays (raster.checked_arrays), kept
        # until the path changes: a path drawn again is not checked again.
        self._checked: tuple | None = None

    def _changed(self) -> None:
        self._verb_array = self._point_array = self._checked = None

    def __getstate__(self):
        """Pickled without what the Canvas checked (checked again on first use)."""
        names = Contours.__slots__ + Path.__slots__
        return None, {k: getattr(self, k) for k in names if k != "_checked"}

    def __setstate__(self, state) -> None:
        for name, value in state[1].items():
            setattr(self, name, value)
        self._checked = None
        for array in (self._verb_array, self._point_array):
            if array is not None:  # unpickled arrays are writable copies
                array.setflags(write=False)

    # ----------------------------------------------------------------- arrays
    @property
    def verbs(self) -> np.ndarray:
        """Verb codes, uint8 (read-only, cached)."""
        if self._verb_array is None:
            a = np.array(self._verbs, dtype=np.uint8)
            a.setflags(write=False)
            self._verb_array = a
        return self._verb_array

    @property
    def points(self) -> np.ndarray:
        """Points, float64 (n, 2) C-contiguous (read-only, cached)."""
        if self._point_array is None:
            a = np.array(self._coords, dtype=np.float64).reshape(-1, 2)
            a.setflags(write=False)
            self._point_array = a
        return self._point_array

    @classmethod
    def from_arrays(cls, verbs, points) -> "Path":
        """A path from verb and point arrays, validated like the builder's input."""
        v = np.asarray(verbs)
        p = number_array(points, "points", "Path.from_arrays")  # a copy: ours becomes read-only
        if v.ndim != 1 or not (v.size == 0 or np.issubdtype(v.dtype, np.integer)):
            raise ValueError("Path.from_arrays: verbs must be a 1-D integer array")
        if p.size == 0:
            p = p.reshape(0, 2)
        if p.ndim != 2 or p.shape[1] != 2:
            raise ValueError(f"Path.from_arrays: points must have shape (n, 2), got {p.shape}")
        if not np.isfinite(p).all():
            i = int(np.argwhere(~np.isfinite(p))[0, 0])
            raise ValueError(f"Path.from_arrays: points[{i}]={p[i].tolist()} is not finite")
        bad = (v < 0) | ((v > MAX_DEGREE) & (v != CLOSE))
        if bad.any():
            i = int(np.argmax(bad))
            raise ValueError(f"Path.from_arrays: verbs[{i}]={int(v[i])} is not a verb code")
        v = v.astype(np.uint8)
        counts = np.where(v == CLOSE, 0, np.maximum(v, 1))
        if int(counts.sum()) != len(p):
            raise ValueError(f"Path.from_arrays: verbs consume {int(counts.sum())} points, "
                             f"got {len(p)}")
        prev = np.concatenate(([CLOSE], v[:-1])) if len(v) else v
        orphan = (v != MOVE) & (prev == CLOSE)  # also CLOSE twice, or a first verb not MOVE
        if orphan.any():
            i = int(np.argmax(orphan))
            raise ValueError(f"Path.from_arrays: verbs[{i}]={int(v[i])} has no MOVE before it")
        return cls._from_trusted_arrays(v, p)

    @classmethod
    def _from_trusted_arrays(cls, verbs: np.ndarray, points: np.ndarray,
                             verb_list: list | None = None,
                             coord_list: list | None = None) -> "Path":
        """Wrap arrays already known to be valid (transforms, parsers, text
        layout); pass the equivalent lists too when the caller has them."""
        path = cls()
        path._verbs = verbs.tolist() if verb_list is None else verb_list
        path._coords = points.ravel().tolist() if coord_list is None else coord_list
        v = np.ascontiguousarray(verbs, dtype=np.uint8)
        p = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)
        v.setflags(write=False)
        p.setflags(write=False)
        path._verb_array, path._point_array = v, p
        path._resync_state()
        return path

    def _resync_state(self) -> None:
        """Recompute start/current point from the stored verbs (after bulk appends)."""
        if not self._verbs:
            self._start = self._current = None
            self._needs_move = False
            return
        # The current contour starts at the last MOVE; count the points before it.
        v = self.verbs
        last_move = int(np.flatnonzero(v == MOVE)[-1])
        head = v[:last_move]
        k = int(np.where(head == CLOSE, 0, np.maximum(head, 1)).sum())
        self._start = (float(self.points[k, 0]), float(self.points[k, 1]))
        c = self._coords
        self._needs_move = self._verbs[-1] == CLOSE
        self._current = self._start if self._needs_move else (c[-2], c[-1])

    # ---------------------------------------------------------------- builder
    def _require_current(self, where: str) -> None:
        if self._current is None:
            raise ValueError(f"{where}: no current point: call move_to first")

    def move_to(self, x: float, y: float) -> "Path":
        """Start a new contour at (x, y)."""
        w = "Path.move_to"
        self._move(_check_number(w, "x", x), _check_number(w, "y", y))
        return self

    def line_to(self, x: float, y: float) -> "Path":
        w = "Path.line_to"
        xy = (_check_number(w, "x", x), _check_number(w, "y", y))
        self._require_current(w)
        self._append(LINE, xy)
        return self

    def quad_to(self, x1: float, y1: float, x: float, y: float) -> "Path":
        w = "Path.quad_to"
        c = tuple(_check_number(w, n, v) for n, v in (("x1", x1), ("y1", y1), ("x", x), ("y", y)))
        self._require_current(w)
        self._append(QUAD, c)
        return self

    def cubic_to(self, x1: float, y1: float, x2: float, y2: float,
                 x: float, y: float) -> "Path":
        w = "Path.cubic_to"
        names = ("x1", "y1", "x2", "y2", "x", "y")
        c = tuple(_check_number(w, n, v) for n, v in zip(names, (x1, y1, x2, y2, x, y)))
        self._require_current(w)
        self._append(CUBIC, c)
        return self

    def curve_to(self, points: Sequence[Sequence[float]]) -> "Path":
        """A Bezier of degree ``len(points)`` from the current point.

        ``points`` are the control points after the current point, the last
        one being the end point: one point is a line, two a quadratic, ...
        """
        w = "Path.curve_to"
        try:
            degree = len(points)
        except TypeError:
            raise TypeError(f"{w}: points={points!r} is not a sequence of (x, y)") from None
        if not 1 <= degree <= MAX_DEGREE:
            raise ValueError(f"{w}: got {degree} points, expected 1 to {MAX_DEGREE} "
                             "(the control points after the current point)")
        coords: list[float] = []
        for i, p in enumerate(points):
            coords.extend(_check_point(w, f"points[{i}]", p))
        self._require_current(w)
        self._append(degree, coords)
        return self

    def close(self) -> "Path":
        """Close the current contour (a straight line back to its start).

        Closing twice is a no-op (as in Skia); closing an empty path is an
        error like drawing without a current point.
        """
        self._require_current("Path.close")
        self._close()
        return self

    def extend(self, other: "Path") -> "Path":
        """Append all contours of ``other`` (its first verb is a MOVE)."""
        if not isinstance(other, Path):
            raise TypeError(f"Path.extend: expected a Path, got {type(other).__name__}")
        if not other._verbs:
            return self
        verbs, coords = list(other._verbs), list(other._coords)  # other may be self
        if self._verbs and self._verbs[-1] == MOVE:  # drop our dangling MOVE
            self._verbs.pop()
            del self._coords[-2:]
        self._verbs.extend(verbs)
        self._coords.extend(coords)
        self._start, self._current = other._start, other._current
        self._needs_move = other._needs_move
        self._changed()
        return self

    add_path = extend  # Skia's name for the same operation

    def copy(self) -> "Path":
        p = Path()
        p.extend(self)
        return p

    # ----------------------------------------------------------- constructors
    @classmethod
    def from_svg(cls, d: str) -> "Path":
        """Parse SVG path data (the full grammar, arcs become cubics)."""
        return parse_svg_path(d)

    @classmethod
    def from_curves(cls, curves: Iterable[Sequence[Sequence[float]]],
                    closed: bool = False) -> "Path":
        """A path from control-point lists (2 points a line, 3 a quadratic, ...).

        A curve that starts where the previous one ended (exactly, or within
        1e-9 of the coordinates' magnitude, at least 1e-9 absolute) continues
        its subpath; otherwise it starts a new one.  ``closed=True`` closes
        every subpath.
        """
        w = "Path.from_curves"
        path = cls()
        for i, curve in enumerate(curves):
            try:
                n = len(curve)
            except TypeError:
                raise TypeError(f"{w}: curves[{i}] is not a list of points") from None
            if not 2 <= n <= MAX_DEGREE + 1:
                raise ValueError(f"{w}: curves[{i}] has {n} points, expected 2 to "
                                 f"{MAX_DEGREE + 1}")
            pts = [_check_point(w, f"curves[{i}][{j}]", p) for j, p in enumerate(curve)]
            if path._current is None or path._needs_move or not _meets(path._current, pts[0]):
                if closed and path._current is not None:
                    path.close()
                path._move(*pts[0])
            path._append(n - 1, [c for p in pts[1:] for c in p])
        if closed and path._current is not None:
            path.close()
        return path

    @classmethod
    def rect(cls, x: float, y: float, w: float, h: float) -> "Path":
        """Axis-aligned rectangle, clockwise in y-down space (Skia's default).

        Zero width or height gives an empty path (SVG: rendering disabled).
        """
        x, y, w, h = (_check_number("Path.rect", n, v) for n, v in
                      (("x", x), ("y", y), ("w", w), ("h", h)))
        if w < 0 or h < 0:
            raise ValueError(f"Path.rect: negative size w={w!r}, h={h!r}")
        path = cls()
        if w > 0 and h > 0:
            path._move(x, y)
            for px, py in ((x + w, y), (x + w, y + h), (x, y + h)):
                path._append(LINE, (px, py))
            path.close()
        return path

    @classmethod
    def circle(cls, cx: float, cy: float, r: float) -> "Path":
        """Circle as four cubics (see ``ellipse``)."""
        w = "Path.circle"
        r = _check_number(w, "r", r)
        if r < 0:
            raise ValueError(f"{w}: negative radius r={r!r}")
        return cls._ellipse(w, cx, cy, r, r)

    @classmethod
    def ellipse(cls, cx: float, cy: float, rx: float, ry: float) -> "Path":
        """Axis-aligned ellipse as four cubics with the constant ``CIRCLE_K``.

        Starts at (cx + rx, cy) and runs through (cx, cy + ry): clockwise on
        screen (y down), the point order of Skia's ``addCircle``/``addOval``.
        A zero radius gives an empty path (SVG: rendering disabled).
        """
        w = "Path.ellipse"
        rx, ry = _check_number(w, "rx", rx), _check_number(w, "ry", ry)
        if rx < 0 or ry < 0:
            raise ValueError(f"{w}: negative radius rx={rx!r}, ry={ry!r}")
        return cls._ellipse(w, cx, cy, rx, ry)

    @classmethod
    def _ellipse(cls, where: str, cx, cy, rx: float, ry: float) -> "Path":
        cx, cy = _check_number(where, "cx", cx), _check_number(where, "cy", cy)
        path = cls()
        if rx == 0 or ry == 0:
            return path
        kx, ky = CIRCLE_K * rx, CIRCLE_K * ry
        path._move(cx + rx, cy)
        path._append(CUBIC, (cx + rx, cy + ky, cx + kx, cy + ry, cx, cy + ry))
        path._append(CUBIC, (cx - kx, cy + ry, cx - rx, cy + ky, cx - rx, cy))
        path._append(CUBIC, (cx - rx, cy - ky, cx - kx, cy - ry, cx, cy - ry))
        path._append(CUBIC, (cx + kx, cy - ry, cx + rx, cy - ky, cx + rx, cy))
        return path.close()

    # -------------------------------------------------------------- queries
    def __len__(self) -> int:
        """Number of verbs."""
        return len(self._verbs)

    def is_empty(self) -> bool:
        """True when the path has no verbs at all (as Skia's ``isEmpty``)."""
        return not self._verbs

    def __eq__(self, other) -> bool:
        if not isinstance(other, Path):
            return NotImplemented
        return self._verbs == other._verbs and self._coords == other._coords

    __hash__ = None  # mutable

    def __repr__(self) -> str:
        if not self._verbs:
            return "Path()"
        text = self.to_svg() if max((v for v in self._verbs if v != CLOSE), default=0) <= CUBIC \
            else f"{len(self._verbs)} verbs, {len(self._coords) // 2} points"
        if len(text) > 120:
            text = text[:117] + "..."
        return f"Path({text!r})"

    def bounds(self) -> tuple[float, float, float, float] | None:
        """(xmin, ymin, xmax, ymax) of all points, control points included.

        Contains the curves (a Bezier lies in its control polygon's hull) but
        may be larger than them; ``None`` for a path without points.
        """
        if not self._coords:
            return None
        p = self.points
        lo, hi = p.min(axis=0), p.max(axis=0)
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    def tight_bounds(self) -> tuple[float, float, float, float] | None:
        """Bounds of the drawn curves themselves (from derivative roots, via
        ``Bezier.bounds``); a lone MOVE counts as a point.  ``None`` if empty."""
        from .bezier import Bezier
        boxes = []
        for contour in self.contours():
            boxes.append(contour.start * 2)
            for verb, ctrl in contour.segments:
                boxes.append(Bezier(ctrl).bounds() if verb != LINE else
                             tuple(ctrl.min(axis=0)) + tuple(ctrl.max(axis=0)))
        if not boxes:
            return None
        b = np.array(boxes, dtype=np.float64)
        return (float(b[:, 0].min()), float(b[:, 1].min()),
                float(b[:, 2].max()), float(b[:, 3].max()))

    def stroked(self, width: float = pen.WIDTH, join: str = pen.JOIN, cap: str = pen.CAP,
                miter_limit: float = pen.MITER_LIMIT, dash=pen.DASH,
                dash_offset: float = pen.DASH_OFFSET, tolerance: float | None = None) -> "Path":
        """The outline of this path's stroke, as closed polygons to fill with
        the nonzero rule (they may overlap; see bezraster/kernels/stroke.py).

        Arguments as Canvas.stroke; ``tolerance`` is in this path's units.
        Width 0 (a hairline) has no area: the outline is empty.
        """
        from .display import StrokeStyle
        from .stroke import outline  # the stroker loads the kernels: only when asked
        check_numbers("Path.stroked", width=width, miter_limit=miter_limit, dash=dash,
                      dash_offset=dash_offset)
        style = StrokeStyle(width, join, cap, miter_limit, dash, dash_offset, where="Path.stroked")
        return Path._from_trusted_arrays(*outline(self, style, tolerance, "Path.stroked"))

    def transformed(self, matrix) -> "Path":
        """The path mapped by the affine matrix (a, b, c, d, e, f), SVG order:
        x' = a x + c y + e,  y' = b x + d y + f.

        Affine maps commute with Bezier evaluation (de Casteljau is affine
        combinations), so mapping the control points maps the curves exactly.
        """
        a, b, c, d, e, f = check_matrix("Path.transformed", matrix)
        m = np.array([[a, b], [c, d]])
        with np.errstate(over="ignore", invalid="ignore"):
            pts = self.points @ m + (e, f)
        if not np.isfinite(pts).all():
            raise ValueError("Path.transformed: transformed points overflow to inf/nan")
        return Path._from_trusted_arrays(self.verbs, pts)

    def contours(self) -> Iterator[Contour]:
        """The subpaths in order, as ``Contour`` tuples (see there)."""
        pts = self.points
        i = 0
        contour: Contour | None = None
        for verb in self._verbs:
            if verb == MOVE:
                if contour is not None:
                    yield contour
                contour = Contour((float(pts[i, 0]), float(pts[i, 1])), [], False)
                i += 1
            elif verb == CLOSE:
                yield contour._replace(closed=True)
                contour = None
            else:
                contour.segments.append((verb, pts[i - 1:i + verb]))
                i += verb
        if contour is not None:
            yield contour

    def segments(self) -> Iterator[tuple[int, np.ndarray]]:
        """Every drawn segment as (verb, control points including its start).

        A closed contour whose end differs from its start yields its closing
        line as a LINE segment: this is the geometry a fill sees.
        """
        for contour in self.contours():
            yield from contour.segments
            if contour.closed:
                start = np.array(contour.start)
                end = contour.segments[-1][1][-1] if contour.segments else start
                if (end != start).any():
                    yield LINE, np.array([end, start])

    def to_svg(self, precision: int | None = None) -> str:
        """SVG path data with absolute commands.

        Numbers use the shortest repr that round-trips (``precision=None``) or
        ``precision`` significant digits.  Degrees above 3 have no SVG form.
        """
        fmt = (lambda v: _shortest(v)) if precision is None else \
            (lambda v: _shortest(float(f"{v:.{precision}g}")))
        out: list[str] = []
        c = self._coords
        i = 0
        letters = {MOVE: "M", LINE: "L", QUAD: "Q", CUBIC: "C"}
        for verb in self._verbs:
            if verb == CLOSE:
                out.append("Z")
                continue
            if verb not in letters:
                raise ValueError(f"Path.to_svg: a degree {verb} Bezier has no SVG path form")
            n = points_per_verb(verb)
            out.append(letters[verb] + " " + " ".join(fmt(v) for v in c[2 * i:2 * (i + n)]))
            i += n
        return " ".join(out)


def _shortest(v: float) -> str:
    s = repr(v)
    return s[:-2] if s.endswith(".0") else s


def _meets(p: tuple[float, float], q: tuple[float, float]) -> bool:
    """True when q equals p up to 1e-9 of their magnitude (1e-9 absolute below 1)."""
    tol = 1e-9 * max(1.0, abs(p[0]), abs(p[1]), abs(q[0]), abs(q[1]))
    return abs(p[0] - q[0]) <= tol and abs(p[1] - q[1]) <= tol


def parse_svg_path(d: str, strict: bool = True, command_ends: list | None = None) -> Path:
    """Parse SVG path data into a new ``Path`` (``bezraster.svgpath.parse_svg_data``
    has the grammar, the errors and the meaning of ``strict`` and ``command_ends``)."""
    verbs, coords = svgpath.parse_svg_data(d, strict, command_ends)
    points = np.array(coords, dtype=np.float64).reshape(-1, 2)
    return Path._from_trusted_arrays(np.array(verbs, dtype=np.uint8), points, verbs, coords)
