"""SVG path data ("M 10 10 C 20 0 ...") to path verbs and coordinates.

A leaf of the geometry: it returns the verb list and the flat coordinate
list of the ``bezraster.path`` format (``parse_svg_data``), and
``bezraster.path.parse_svg_path`` / ``Path.from_svg`` wrap them in a Path.

The grammar is the one of SVG 1.1/2 (section "Path data"): commands
M L H V C S Q T A Z and their relative (lowercase) forms, implicit repeats of
a command's arguments (after M/m the extra pairs are L/l), numbers such as
"1e-3", "-.5.5" (two numbers), "10-5" (two numbers), arc flags packed
without separators ("a1 1 0 00 1 1"), and optional commas/whitespace.

Two parsers share these semantics.  The fast one splits the data at command
letters and converts each command's numbers with ``str.split`` and
``float`` (100k commands in 0.3 to 0.5 s); on anything
irregular it gives up, and the token parser, one regular expression without
backtracking and a flat loop, parses again to report the first error with
its character offset (or, with ``strict=False``, to return the path drawn up
to it).  Both are linear in the length of the data; tests check they agree.

Arcs are converted to cubics with the endpoint-to-center conversion of the
SVG implementation notes (section F.6 in SVG 1.1): out-of-range radii are
scaled up, a zero radius gives a line, identical endpoints omit the arc; the
arc is split into pieces of at most 90 degrees, each approximated by the
cubic with handle length 4/3 tan(angle/4) (the circle-approximation error of
a 90 degree piece is about 2.7e-4 of the radius).
"""

from __future__ import annotations

import math
import re

import numpy as np

from .contours import Contours
from .verbs import CLOSE, CUBIC, LINE, MOVE, QUAD

_WSP = " \t\r\n\f"
_CMD = "MmZzLlHhVvCcSsQqTtAa"
_NUM = r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_NUMBER = re.compile(_NUM)
# Fast path: reject anything but SVG's characters, then rely on float() for
# the numbers (for these characters its grammar is SVG's number grammar),
# and on these searches for misplaced commas.
_FOREIGN = re.compile(rf"[^0-9.eE+\-, \t\r\n\f{_CMD}]")
_BAD_COMMA = re.compile(rf"[{_CMD},][ \t\r\n\f]*+,")  # (a leading comma fails later)
_SPLIT = re.compile(f"([{_CMD}])")
# Token parser (error reports, partial paths): each match is separators (at
# most one comma), then one token: a command letter, a number, or any other
# single character (an error).  Scanning stops at the last non-space
# character; possessive separators then leave no position unmatched except
# after a trailing comma, which the grammar of browsers tolerates too.
_TOKEN = re.compile(rf"[ \t\r\n\f]*+(,?+)[ \t\r\n\f]*+(?:([{_CMD}])|({_NUM})|(.))", re.DOTALL)


def _tokens(d: str):
    return _TOKEN.finditer(d, 0, len(d.rstrip(_WSP)))


# Number of arguments per command, and for arcs which arguments are flags.
_ARITY = {"M": 2, "L": 2, "H": 1, "V": 1, "C": 6, "S": 4, "Q": 4, "T": 2, "A": 7, "Z": 0}
_ARC_FLAGS = (3, 4)
#: The curve commands, each with the commands after which S or T reflects the
#: previous control point (after any other, the current point is the control).
_FAMILY = {"C": ("C", "S"), "S": ("C", "S"), "Q": ("Q", "T"), "T": ("Q", "T")}


class SVGPathError(ValueError):
    """Malformed SVG path data; ``offset`` is the character offset of the problem."""

    def __init__(self, message: str, offset: int):
        super().__init__(f"SVG path data: {message} at offset {offset}")
        self.offset = offset


def _token_offset(d: str, index: int, comma: bool = False) -> int:
    """Character offset of token ``index`` (or of the comma before it),
    recomputed by a second scan, only for error messages."""
    if index >= 0:
        for i, m in enumerate(_tokens(d)):
            if i == index:
                g = 1 if comma else next(k for k in (2, 3, 4) if m.group(k))
                return m.start(g)
    return len(d.rstrip(_WSP))  # past the last token: the end of the data


def parse_svg_data(d: str, strict: bool = True,
                   command_ends: list | None = None) -> tuple[list[int], list[float]]:
    """Parse SVG path data into (verbs, flat coordinates) of the path format.

    Errors raise ``SVGPathError`` (a ValueError) naming the offending token
    and its character offset.  With ``strict=False`` the path is instead
    returned as drawn up to the error, as the SVG error-handling rules ask of
    renderers.  ``command_ends``, a list, receives the number of verbs after
    each command (each argument group of a repeated command): where path
    segments end, since an arc becomes several cubics (markers need this).
    """
    if not isinstance(d, str):
        raise TypeError(f"SVG path data: expected a string, got {type(d).__name__}")
    fast = _parse_fast(d, command_ends)
    if fast is not None:
        return fast
    if command_ends is not None:
        command_ends.clear()
    out = _Builder()
    try:
        _Parser(d, out, command_ends).run()
    except SVGPathError:
        if strict:
            raise
    return out.verbs, out.coords


class _Builder(Contours):
    """Verbs and flat coordinates, with the contour rules of ``Path``'s builder
    (bezraster/contours.py), without a Path."""

    __slots__ = ()

    @property
    def verbs(self) -> list[int]:
        return self._verbs

    @property
    def coords(self) -> list[float]:
        return self._coords


def _unpack_arc_flags(toks: list[str]) -> list[str] | None:
    """Arc arguments with packed flags split ("00" -> "0", "0"), or None if a
    flag is not 0/1.  Flags are single characters, so "0110" is two flags and
    the number 10."""
    out: list[str] = []
    toks = toks[::-1]
    while toks:
        t = toks.pop()
        if len(out) % 7 in _ARC_FLAGS:
            if t[0] not in "01" or (len(t) > 1 and not _NUMBER.fullmatch(t[1:])):
                return None
            if len(t) > 1:
                toks.append(t[1:])
            t = t[0]
        out.append(t)
    return out


def _split_numbers(argstr: str) -> list[str] | None:
    """Numbers of ``argstr`` where separators may be missing, or None if
    ``argstr`` holds anything that is neither a number nor a separator."""
    toks = _NUMBER.findall(argstr)
    separators = sum(argstr.count(c) for c in " \t\r\n\f,")
    return toks if sum(map(len, toks)) + separators == len(argstr) else None


def _parse_fast(d: str, ends: list | None = None) -> tuple[list[int], list[float]] | None:
    """Parse ``d`` in one pass over its commands, or return None when
    anything is irregular: the token parser then reports the error.

    The semantics are those of ``_Parser`` (tests check both agree); this
    version works command by command with bulk regex calls and local state.
    """
    if _FOREIGN.search(d) or _BAD_COMMA.search(d):
        return None
    parts = _SPLIT.split(d)
    if parts[0].strip(_WSP):
        return None  # something before the first command
    verbs: list[int] = []
    coords: list[float] = []
    x = y = sx = sy = cx = cy = 0.0
    last = ""
    needs_move = False  # after Z: the next drawing command re-emits a MOVE
    for j in range(1, len(parts), 2):
        cmd, argstr = parts[j], parts[j + 1]
        up = cmd.upper()
        if j == 1 and up != "M":
            return None
        toks = argstr.replace(",", " ").split()
        try:
            v = list(map(float, toks))
        except ValueError:  # numbers without separators ("10-5", "-.5.5") or junk
            toks = _split_numbers(argstr)
            if toks is None:
                return None
            v = list(map(float, toks))
        if up == "Z":
            if toks:
                return None
            if verbs[-1] != CLOSE:
                verbs.append(CLOSE)
            x, y, last, needs_move = sx, sy, "Z", True
            if ends is not None:
                ends.append(len(verbs))
            continue
        n = _ARITY[up]
        if up == "A" and not all(t in ("0", "1") for t in toks[3::7] + toks[4::7]):
            toks = _unpack_arc_flags(toks)
            if toks is None:
                return None
            v = list(map(float, toks))
        if not toks or len(toks) % n:
            return None
        rel = cmd != up
        for k in range(0, len(v), n):
            ox, oy = (x, y) if rel else (0.0, 0.0)
            if up == "M":
                x = sx = v[k] + ox
                y = sy = v[k + 1] + oy
                if verbs and verbs[-1] == MOVE:
                    coords[-2:] = (x, y)
                else:
                    verbs.append(MOVE)
                    coords += (x, y)
                needs_move, up, last = False, "L", "L"  # further pairs are lines
                if ends is not None:
                    ends.append(len(verbs))
                continue
            if needs_move:
                verbs.append(MOVE)
                coords += (sx, sy)
                needs_move = False
            if up == "L" or up == "H" or up == "V":
                if up == "L":
                    x, y = v[k] + ox, v[k + 1] + oy
                elif up == "H":
                    x = v[k] + ox
                else:
                    y = v[k] + oy
                verbs.append(LINE)
                coords += (x, y)
            elif up != "A":  # C S Q T
                if up == "C" or up == "Q":
                    px, py = v[k] + ox, v[k + 1] + oy
                    k += 2
                elif last in _FAMILY[up]:  # S, T: reflect the previous control point
                    px, py = 2 * x - cx, 2 * y - cy
                else:
                    px, py = x, y
                if up == "C" or up == "S":  # a cubic's second control point
                    cx, cy = v[k] + ox, v[k + 1] + oy
                    x, y = v[k + 2] + ox, v[k + 3] + oy
                    verbs.append(CUBIC)
                    coords += (px, py, cx, cy, x, y)
                else:
                    cx, cy = px, py
                    x, y = v[k] + ox, v[k + 1] + oy
                    verbs.append(QUAD)
                    coords += (px, py, x, y)
            else:  # A
                x2, y2 = v[k + 5] + ox, v[k + 6] + oy
                if not all(math.isfinite(t) for t in v[k:k + 3]):
                    return None
                for c in arc_to_cubics(x, y, v[k], v[k + 1], v[k + 2],
                                       v[k + 3] != 0, v[k + 4] != 0, x2, y2):
                    verbs.append(LINE if len(c) == 2 else CUBIC)
                    coords += c
                x, y = x2, y2
            last = up
            if ends is not None:
                ends.append(len(verbs))
    points = np.array(coords, dtype=np.float64).reshape(-1, 2)
    if not np.isfinite(points).all() or not (math.isfinite(cx) and math.isfinite(cy)):
        return None  # "1e999", or relative coordinates summing past the float range
    return verbs, coords


class _Parser:
    """One pass over the tokens, appending segments to ``path`` (a ``_Builder``)
    as they complete."""

    def __init__(self, d: str, path: _Builder, ends: list | None = None):
        self.d = d
        self.path = path
        self.ends = ends           # verbs after each command, if asked for
        self.tokens = [m.groups() for m in _tokens(d)]
        self.i = 0                 # next token
        self.pending: str | None = None  # rest of a number token split by an arc flag
        self.x = self.y = 0.0      # current point (SVG starts at 0, 0 for a leading m)
        self.sx = self.sy = 0.0    # start of the current subpath
        self.cx = self.cy = 0.0    # last control point, for S/T reflection
        self.last = ""             # previous command letter, upper case
        self.group = 0             # first token of the current argument group

    def error(self, message: str, index: int | None = None, comma: bool = False) -> SVGPathError:
        i = self.i if index is None else index
        return SVGPathError(message, _token_offset(self.d, i, comma))

    def run(self) -> None:
        toks, n = self.tokens, len(self.tokens)
        first = True
        while self.i < n:
            comma, cmd, num, bad = toks[self.i]
            if bad:
                raise self.error(f"unexpected {bad!r}")
            if num:
                raise self.error(f"unexpected number {num!r}, expected a command letter")
            if first and cmd not in "Mm":
                raise self.error(f"path data must start with M or m, got {cmd!r}")
            first = False
            self.i += 1
            self.command(cmd)

    def args(self, cmd: str, count: int, first: bool) -> list[float] | None:
        """The next ``count`` arguments of ``cmd``, or None if a command letter
        (or the end) comes first and this is a repeat, not the first group."""
        out: list[float] = []
        toks = self.tokens
        for k in range(count):
            is_flag = cmd in "Aa" and k in _ARC_FLAGS
            if self.pending is not None:
                text, self.pending = self.pending, None
            else:
                if self.i >= len(toks) or not toks[self.i][2]:
                    if k == 0 and not first:
                        return None
                    got = "the end" if self.i >= len(toks) else repr(toks[self.i][1] or toks[self.i][3])
                    raise self.error(f"expected a number for {cmd!r}, got {got}")
                comma, _, text, _ = toks[self.i]
                if comma and k == 0 and first:
                    raise self.error(f"unexpected ',' after {cmd!r}", comma=True)
                self.i += 1
            if is_flag:
                if text[0] not in "01":
                    raise self.error(f"arc flag must be 0 or 1, got {text!r}", self.i - 1)
                rest = text[1:]
                if rest:
                    if not _NUMBER.fullmatch(rest):
                        raise self.error(f"unexpected {rest!r} after arc flag", self.i - 1)
                    self.pending = rest
                out.append(float(text[0]))
                continue
            v = float(text)
            if not math.isfinite(v):
                raise self.error(f"number {text!r} is not finite", self.i - 1)
            out.append(v)
        return out

    def command(self, cmd: str) -> None:
        upper = cmd.upper()
        if upper == "Z":
            self.close()
            if self.i < len(self.tokens) and self.tokens[self.i][2]:
                raise self.error(f"unexpected number {self.tokens[self.i][2]!r} after {cmd!r}")
            return
        first = True
        while True:
            self.group = self.i  # first token of this argument group
            a = self.args(cmd, _ARITY[upper], first)
            if a is None:
                return
            self.segment(cmd, upper, a)
            if upper == "M":  # extra coordinate pairs after a moveto are linetos
                cmd, upper = ("l", "L") if cmd == "m" else ("L", "L")
            first = False

    def close(self) -> None:
        self.path._close()
        self.x, self.y = self.sx, self.sy
        self.last = "Z"
        if self.ends is not None:
            self.ends.append(len(self.path.verbs))

    def segment(self, cmd: str, upper: str, a: list[float]) -> None:
        """Append one command's segment(s); ``a`` holds its arguments."""
        ox, oy = (self.x, self.y) if cmd != upper else (0.0, 0.0)
        x, y = self.x, self.y
        if upper in "MLT":
            end = (a[0] + ox, a[1] + oy)
        elif upper == "H":
            end = (a[0] + ox, y)
        elif upper == "V":
            end = (x, a[0] + oy)
        else:
            end = (a[-2] + ox, a[-1] + oy)
        ctrl = (self.cx, self.cy)  # kept for the next S/T
        if upper == "M":
            segs = []
        elif upper in "LHV":
            segs = [(LINE, end)]
        elif upper in "CS":
            if upper == "C":
                c1 = (a[0] + ox, a[1] + oy)
            else:  # reflect the previous cubic's second control point
                c1 = (2 * x - ctrl[0], 2 * y - ctrl[1]) if self.last in _FAMILY["S"] else (x, y)
            ctrl = (a[-4] + ox, a[-3] + oy)
            segs = [(CUBIC, c1 + ctrl + end)]
        elif upper in "QT":
            if upper == "Q":
                ctrl = (a[0] + ox, a[1] + oy)
            else:  # reflect the previous quadratic's control point
                ctrl = (2 * x - ctrl[0], 2 * y - ctrl[1]) if self.last in _FAMILY["T"] else (x, y)
            segs = [(QUAD, ctrl + end)]
        else:  # A
            segs = [(LINE if len(c) == 2 else CUBIC, c) for c in
                    arc_to_cubics(x, y, a[0], a[1], a[2], a[3] != 0, a[4] != 0, *end)]
        # Relative coordinates can add up past the float range ("l 1e308 0 ..."),
        # and a Path's points must stay finite: check before appending anything.
        if not all(math.isfinite(v) for v in end + ctrl) or \
                not all(math.isfinite(v) for _, c in segs for v in c):
            raise self.error("coordinates overflow to infinity", self.group)
        if upper == "M":
            self.path._move(*end)
            self.sx, self.sy = end
        for verb, c in segs:
            self.path._append(verb, c)
        self.x, self.y = end
        self.cx, self.cy = ctrl
        self.last = upper
        if self.ends is not None:
            self.ends.append(len(self.path.verbs))


def arc_to_cubics(x1: float, y1: float, rx: float, ry: float, phi_deg: float,
                  large_arc: bool, sweep: bool, x2: float, y2: float) -> list[list[float]]:
    """An SVG elliptical arc from (x1, y1) to (x2, y2) as segments.

    Returns a list of flat coordinate lists after the current point: six
    numbers for a cubic, two for a line (zero radius), nothing when the
    endpoints coincide.  The last segment ends exactly at (x2, y2).
    """
    if x1 == x2 and y1 == y2:
        return []  # F.6.2: identical endpoints omit the arc
    rx, ry = abs(rx), abs(ry)
    if rx == 0 or ry == 0:
        return [[x2, y2]]  # F.6.2: a zero radius makes it a straight line
    phi = math.radians(phi_deg % 360.0)
    cos_p, sin_p = math.cos(phi), math.sin(phi)
    # F.6.5.1: half the chord, in the ellipse's unrotated frame, in radii
    # units (X, Y).  Working in radii units keeps every square below overflow.
    hx, hy = (x1 - x2) / 2.0, (y1 - y2) / 2.0
    X = (cos_p * hx + sin_p * hy) / rx
    Y = (-sin_p * hx + cos_p * hy) / ry
    lam = X * X + Y * Y
    if not math.isfinite(lam) or lam == 0.0:
        return [[x2, y2]]  # radius negligible against the chord (or vice versa)
    # F.6.6: radii too small to reach both endpoints are scaled up uniformly,
    # which puts the center at the chord's midpoint.
    if lam > 1.0:
        s = math.sqrt(lam)
        rx, ry, X, Y, lam = rx * s, ry * s, X / s, Y / s, 1.0
    # F.6.5.2 divided through by rx^2 ry^2: the center (in radii units) is
    # +-sqrt((1 - lam) / lam) * (Y, -X); the sign picks one of two ellipses.
    coef = math.sqrt(max(0.0, (1.0 - lam) / lam))
    if large_arc == sweep:
        coef = -coef
    cxp, cyp = coef * Y, -coef * X
    # F.6.5.3: the center back in user space.
    cx = cos_p * rx * cxp - sin_p * ry * cyp + (x1 + x2) / 2.0
    cy = sin_p * rx * cxp + cos_p * ry * cyp + (y1 + y2) / 2.0
    # F.6.5.5-6: start angle and sweep, on the unit circle.
    ux, uy = X - cxp, Y - cyp
    vx, vy = -X - cxp, -Y - cyp
    theta1 = math.atan2(uy, ux)
    dtheta = math.atan2(ux * vy - uy * vx, ux * vx + uy * vy)
    if not sweep and dtheta > 0:
        dtheta -= 2 * math.pi
    elif sweep and dtheta < 0:
        dtheta += 2 * math.pi
    # Pieces of at most 90 degrees (a hair of slack so exactly 180 gives 2).
    n = max(1, math.ceil(abs(dtheta) / (math.pi / 2) - 1e-9))
    delta = dtheta / n
    alpha = 4.0 / 3.0 * math.tan(delta / 4.0)

    def to_user(px: float, py: float) -> tuple[float, float]:
        ex, ey = rx * px, ry * py
        return cos_p * ex - sin_p * ey + cx, sin_p * ex + cos_p * ey + cy

    out: list[list[float]] = []
    t = theta1
    for k in range(n):
        t2 = theta1 + (k + 1) * delta
        c1, s1, c2, s2 = math.cos(t), math.sin(t), math.cos(t2), math.sin(t2)
        p1 = to_user(c1 - alpha * s1, s1 + alpha * c1)
        p2 = to_user(c2 + alpha * s2, s2 - alpha * c2)
        p3 = (x2, y2) if k == n - 1 else to_user(c2, s2)
        out.append([p1[0], p1[1], p2[0], p2[1], p3[0], p3[1]])
        t = t2
    return out
