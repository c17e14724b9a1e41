"""The golden scenes drawn with skia-python, and never with bezraster.

The leaf module of the goldens package: scene geometry to ``skia.Path``,
colours to ``skia.Color4f``, transforms to ``skia.Matrix``, stroke keys to a
``skia.Paint``, and ``render_scene``, Skia's straight RGBA8 picture of a
scene.  A reference that shared the code it checks would agree with its
bugs, so nothing here imports bezraster (see generate.py for how each part
of a scene maps onto Skia's own verbs).
"""

from __future__ import annotations

import math
import re

import numpy as np
import skia
from PIL import ImageColor

DENSE_SEGMENTS = 2048


# --- colors -------------------------------------------------------------------

def skia_color(value) -> skia.Color4f:
    """Scene color (CSS string or 3/4 floats in 0..1) as a straight-alpha Color4f."""
    if isinstance(value, str):
        rgba = ImageColor.getrgb(value.strip())
        r, g, b = rgba[:3]
        a = rgba[3] if len(rgba) == 4 else 255
        return skia.Color4f(r / 255, g / 255, b / 255, a / 255)
    r, g, b, *rest = (float(v) for v in value)
    return skia.Color4f(r, g, b, rest[0] if rest else 1.0)


# --- geometry: curves -----------------------------------------------------------

def bezier_polyline(ctrl: np.ndarray, n: int = DENSE_SEGMENTS) -> np.ndarray:
    """Points of a Bezier of any degree at n+1 uniform t, Bernstein form."""
    degree = len(ctrl) - 1
    t = np.linspace(0.0, 1.0, n + 1)[:, None]
    out = np.zeros((n + 1, 2))
    for i, p in enumerate(ctrl):
        out += math.comb(degree, i) * t**i * (1 - t) ** (degree - i) * p
    return out


def curves_to_skia_path(curves) -> skia.Path:
    """`curves` list to a skia.Path; a curve starting where the last ended continues it."""
    path = skia.Path()
    last_end = None
    for curve in curves:
        ctrl = np.asarray(curve, dtype=float)
        start = tuple(ctrl[0])
        if last_end is None or start != last_end:
            path.moveTo(*start)
        if len(ctrl) == 2:
            path.lineTo(*ctrl[1])
        elif len(ctrl) == 3:
            path.quadTo(*ctrl[1], *ctrl[2])
        elif len(ctrl) == 4:
            path.cubicTo(*ctrl[1], *ctrl[2], *ctrl[3])
        else:
            for x, y in bezier_polyline(ctrl)[1:]:
                path.lineTo(x, y)
        last_end = tuple(ctrl[-1])
    return path


# --- geometry: SVG path data -----------------------------------------------------

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_SEPARATORS = " \t\r\n,"
_ARITY = {"M": 2, "L": 2, "H": 1, "V": 1, "C": 6, "S": 4, "Q": 4, "T": 2, "A": 7, "Z": 0}


class _Scanner:
    """Reads SVG path data: command letters, numbers, and arc flags ('0'/'1', which
    may be written without separators, as in `a1 1 0 00.5.5`)."""

    def __init__(self, text: str):
        self.text, self.i = text, 0

    def skip(self) -> None:
        while self.i < len(self.text) and self.text[self.i] in _SEPARATORS:
            self.i += 1

    def at_end(self) -> bool:
        self.skip()
        return self.i >= len(self.text)

    def peek_command(self):
        self.skip()
        if self.i < len(self.text) and self.text[self.i].upper() in _ARITY:
            return self.text[self.i]
        return None

    def command(self) -> str:
        c = self.peek_command()
        if c is None:
            raise ValueError(f"SVG path: expected a command at {self.i}: {self.text[self.i:self.i + 20]!r}")
        self.i += 1
        return c

    def number(self) -> float:
        self.skip()
        m = _NUMBER.match(self.text, self.i)
        if not m:
            raise ValueError(f"SVG path: expected a number at {self.i}: {self.text[self.i:self.i + 20]!r}")
        self.i = m.end()
        return float(m.group())

    def flag(self) -> bool:
        self.skip()
        c = self.text[self.i:self.i + 1]
        if c not in ("0", "1"):
            raise ValueError(f"SVG path: expected an arc flag at {self.i}")
        self.i += 1
        return c == "1"


def svg_to_skia_path(d: str) -> skia.Path:
    """SVG path data (SVG 1.1 grammar) to a skia.Path, in absolute coordinates."""
    sc = _Scanner(d)
    path = skia.Path()
    cx = cy = 0.0          # current point
    sx = sy = 0.0          # start of the current subpath
    prev_ctrl = None       # last control point of the previous C/S or Q/T
    prev_kind = None       # "C" or "Q": which reflection S / T may use
    cmd = None
    while not sc.at_end():
        if sc.peek_command() is not None:
            cmd = sc.command()
        elif cmd is None or cmd in "Zz":
            raise ValueError(f"SVG path: numbers without a command at {sc.i}")
        rel = cmd.islower()
        up = cmd.upper()
        ox, oy = (cx, cy) if rel else (0.0, 0.0)
        kind = None
        if up == "M":
            cx, cy = ox + sc.number(), oy + sc.number()
            path.moveTo(cx, cy)
            sx, sy = cx, cy
            cmd = "l" if rel else "L"   # further pairs are implicit line-tos
        elif up == "L":
            cx, cy = ox + sc.number(), oy + sc.number()
            path.lineTo(cx, cy)
        elif up == "H":
            cx = ox + sc.number()
            path.lineTo(cx, cy)
        elif up == "V":
            cy = oy + sc.number()
            path.lineTo(cx, cy)
        elif up in "CS":
            if up == "C":
                x1, y1 = ox + sc.number(), oy + sc.number()
            elif prev_kind == "C":
                x1, y1 = 2 * cx - prev_ctrl[0], 2 * cy - prev_ctrl[1]
            else:
                x1, y1 = cx, cy
            x2, y2 = ox + sc.number(), oy + sc.number()
            cx, cy = ox + sc.number(), oy + sc.number()
            path.cubicTo(x1, y1, x2, y2, cx, cy)
            prev_ctrl, kind = (x2, y2), "C"
        elif up in "QT":
            if up == "Q":
                x1, y1 = ox + sc.number(), oy + sc.number()
            elif prev_kind == "Q":
                x1, y1 = 2 * cx - prev_ctrl[0], 2 * cy - prev_ctrl[1]
            else:
                x1, y1 = cx, cy
            cx, cy = ox + sc.number(), oy + sc.number()
            path.quadTo(x1, y1, cx, cy)
            prev_ctrl, kind = (x1, y1), "Q"
        elif up == "A":
            rx, ry, rot = abs(sc.number()), abs(sc.number()), sc.number()
            large, sweep = sc.flag(), sc.flag()
            cx, cy = ox + sc.number(), oy + sc.number()
            # SVG sweep-flag 1 is clockwise on screen (y down), Skia's kCW.
            path.arcTo(rx, ry, rot,
                       skia.Path.ArcSize.kLarge_ArcSize if large else skia.Path.ArcSize.kSmall_ArcSize,
                       skia.PathDirection.kCW if sweep else skia.PathDirection.kCCW, cx, cy)
        elif up == "Z":
            path.close()
            cx, cy = sx, sy
        prev_kind = kind
    return path


def shape_path(shape: dict) -> skia.Path:
    path = curves_to_skia_path(shape["curves"]) if "curves" in shape else svg_to_skia_path(shape["path"])
    rule = shape.get("fill_rule", "nonzero")
    path.setFillType(skia.PathFillType.kEvenOdd if rule == "evenodd" else skia.PathFillType.kWinding)
    return path


def skia_matrix(transform) -> skia.Matrix:
    a, b, c, d, e, f = (float(v) for v in transform)
    return skia.Matrix.MakeAll(a, c, e, b, d, f, 0, 0, 1)


# --- drawing -------------------------------------------------------------------------

def fill_paint(color) -> skia.Paint:
    paint = skia.Paint(AntiAlias=True, Style=skia.Paint.kFill_Style)
    paint.setColor4f(skia_color(color))
    return paint


JOINS = {"miter": skia.Paint.kMiter_Join, "round": skia.Paint.kRound_Join,
         "bevel": skia.Paint.kBevel_Join}
CAPS = {"butt": skia.Paint.kButt_Cap, "round": skia.Paint.kRound_Cap,
        "square": skia.Paint.kSquare_Cap}


def dash_intervals(dash) -> list[float]:
    """An SVG dash array as Skia intervals: an odd-length array repeats once (SVG)."""
    intervals = [float(v) for v in dash]
    return intervals * 2 if len(intervals) % 2 else intervals


def stroke_paint(shape: dict) -> skia.Paint:
    """Skia's paint for a shape's stroke keys, with the default pen
    (width 1, miter join, butt cap, miter limit 4, no dash)."""
    paint = skia.Paint(AntiAlias=True, Style=skia.Paint.kStroke_Style,
                       StrokeWidth=float(shape.get("stroke_width", 1.0)),
                       StrokeJoin=JOINS[shape.get("line_join", "miter")],
                       StrokeCap=CAPS[shape.get("line_cap", "butt")],
                       StrokeMiter=float(shape.get("miter_limit", 4.0)))
    paint.setColor4f(skia_color(shape["stroke"]))
    if shape.get("dash"):
        paint.setPathEffect(skia.DashPathEffect.Make(dash_intervals(shape["dash"]),
                                                     float(shape.get("dash_offset", 0.0))))
    return paint


def render_scene(sc: dict) -> np.ndarray:
    """The scene drawn by Skia, as straight RGBA8 of shape (height, width, 4)."""
    surface = skia.Surface(int(sc["width"]), int(sc["height"]))
    canvas = surface.getCanvas()
    background = sc.get("background")
    canvas.clear(skia.Color4f(0, 0, 0, 0) if background is None else skia_color(background))
    for shape in sc["shapes"]:
        if shape.get("fill") is None and shape.get("stroke") is None:
            continue
        canvas.save()
        if "transform" in shape:
            canvas.concat(skia_matrix(shape["transform"]))
        if shape.get("fill") is not None:
            canvas.drawPath(shape_path(shape), fill_paint(shape["fill"]))
        if shape.get("stroke") is not None:
            canvas.drawPath(shape_path(shape), stroke_paint(shape))
        canvas.restore()
    return read_straight_rgba(surface)


def read_straight_rgba(surface: skia.Surface) -> np.ndarray:
    image = surface.makeImageSnapshot()
    return np.ascontiguousarray(image.toarray(colorType=skia.ColorType.kRGBA_8888_ColorType,
                                              alphaType=skia.AlphaType.kUnpremul_AlphaType))


def straight_rgba8(premul: np.ndarray) -> np.ndarray:
    """Premultiplied RGBA floats in 0..255 to straight RGBA8 (rounded)."""
    alpha = premul[..., 3:]
    color = np.where(alpha > 0, premul[..., :3] * 255.0 / np.maximum(alpha, 1e-12), 0.0)
    out = np.concatenate([color, alpha], axis=-1)
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)
