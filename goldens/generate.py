"""Draw the reference image of every golden scene with skia-python.

    python goldens/generate.py                 # every goldens/cases/*.json
    python goldens/generate.py arc_circle_svg  # only the named case(s)
    python goldens/generate.py --check-svg     # also cross-check the path-data parser
    python goldens/generate.py --exact         # also the exact-area references (slow:
                                               # minutes for the two 300-cubic splines)
    python goldens/generate.py --exact-stale   # exact references only where missing or
                                               # older than their scene

Each goldens/cases/<name>.json gets goldens/cases/<name>.png beside it: straight
(unpremultiplied) RGBA8, the layout of `bezraster.Canvas.to_array()`.

With --exact it also gets <name>.exact.png, the scene drawn with exact area
coverage by goldens/oracle.py (shapely), and, where they differ,
<name>.accumulated.png, the ideal area accumulator's image (see oracle.py).
The golden test uses them to tell Skia's own errors from bezraster's. Every
PNG records the SHA-1 of its scene ("scene-sha1" text chunk) so that a
reference older than its scene is detected, not trusted.

This script must not use bezraster at all: a reference that shares the code it
checks would agree with its bugs. So the scene geometry goes straight into a
`skia.Path`:

- `curves`: lines, quadratics and cubics become lineTo / quadTo / cubicTo; a
  Bezier of degree >= 4 (Skia has none) is evaluated densely in Bernstein form
  into a polyline, DENSE_SEGMENTS segments per curve: its chords are then within
  ~1e-4 px of the curve for the scene sizes used here, far below an 8-bit step.
- `path`: skia-python does not expose Skia's SVG path parser (SkParsePath), so
  `svg_to_skia_path` below is a small SVG path-data tokenizer that calls Skia's
  own path verbs, including Skia's SVG-semantics `arcTo(rx, ry, rotation,
  large, sweep, x, y)` for arcs. `--check-svg` renders every path-data shape
  a second time through Skia's SVG DOM (which does use SkParsePath) and checks
  that both coverages agree, so the tokenizer is itself checked against Skia.
- colors: PIL.ImageColor (CSS names, #rgb, #rgba, #rrggbb, #rrggbbaa);
  float tuples go in as skia.Color4f.
- transform: SVG order (a, b, c, d, e, f) concatenated on the canvas as the
  matrix [[a, c, e], [b, d, f], [0, 0, 1]].
- strokes (`stroke` and the stroke keys of DESIGN.md): a Skia stroke paint,
  `stroke_paint` below; a shape with both is filled first, then stroked (SVG
  order). Skia strokes in user space, so the transform maps the pen too, and
  it draws device widths <= 1 px as hairlines; goldens/stroke_oracle.py
  makes the exact references of strokes.

Paint: anti-alias on, fill style, kWinding (nonzero) or kEvenOdd, default
source-over blending on an N32 premultiplied surface without a color space
(so sRGB values are blended as stored, as DESIGN.md asks).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import re
import sys
from pathlib import Path

import numpy as np
import skia
from PIL import Image, ImageColor
from PIL.PngImagePlugin import PngInfo

CASES_DIR = Path(__file__).resolve().parent / "cases"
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
    """Skia's paint for a shape's stroke keys, with the DESIGN.md defaults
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


# --- cross-check of the SVG tokenizer against Skia's own parser ----------------------

def svgdom_alpha(shape: dict, width: int, height: int) -> np.ndarray:
    """Coverage (alpha) of one path-data shape drawn by Skia's SVG DOM (SkParsePath)."""
    rule = shape.get("fill_rule", "nonzero")
    transform = ""
    if "transform" in shape:
        transform = ' transform="matrix(%s)"' % " ".join(repr(float(v)) for v in shape["transform"])
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}">'
           f'<path d="{shape["path"]}" fill="#000" fill-rule="{rule}"{transform}/></svg>')
    dom = skia.SVGDOM.MakeFromStream(skia.MemoryStream(svg.encode()))
    surface = skia.Surface(width, height)
    surface.getCanvas().clear(skia.Color4f(0, 0, 0, 0))
    dom.render(surface.getCanvas())
    return read_straight_rgba(surface)[..., 3]


def own_alpha(shape: dict, width: int, height: int) -> np.ndarray:
    surface = skia.Surface(width, height)
    canvas = surface.getCanvas()
    canvas.clear(skia.Color4f(0, 0, 0, 0))
    if "transform" in shape:
        canvas.concat(skia_matrix(shape["transform"]))
    canvas.drawPath(shape_path(shape), fill_paint("#000"))
    return read_straight_rgba(surface)[..., 3]


def check_svg_parser(name: str, sc: dict) -> int:
    """Max alpha difference between our tokenizer and SkParsePath over the case's path shapes."""
    worst = 0
    for shape in sc["shapes"]:
        if "path" in shape:
            a = own_alpha(shape, sc["width"], sc["height"]).astype(int)
            b = svgdom_alpha(shape, sc["width"], sc["height"]).astype(int)
            worst = max(worst, int(np.abs(a - b).max()))
    return worst


# --- writing the references -------------------------------------------------------------

def scene_sha1(sc: dict) -> str:
    return hashlib.sha1(json.dumps(sc, sort_keys=True).encode()).hexdigest()


def save_png(rgba: np.ndarray, filename: Path, sc: dict, made_by: str) -> None:
    info = PngInfo()
    info.add_text("scene-sha1", scene_sha1(sc))
    info.add_text("Software", made_by)
    Image.fromarray(rgba, "RGBA").save(filename, pnginfo=info, optimize=True)


def straight_rgba8(premul: np.ndarray) -> np.ndarray:
    """Premultiplied RGBA floats in 0..255 to straight RGBA8 (rounded)."""
    alpha = premul[..., 3:]
    color = np.where(alpha > 0, premul[..., :3] * 255.0 / np.maximum(alpha, 1e-12), 0.0)
    out = np.concatenate([color, alpha], axis=-1)
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)


def write_exact(f: Path, sc: dict) -> None:
    import oracle
    import stroke_oracle
    if stroke_oracle.has_strokes(sc):
        exact, accumulated = stroke_oracle.render_exact_cached(f.stem, sc)
        made_by = (f"goldens/stroke_oracle.py (skia-python {skia.__version__} stroke outlines at "
                   f"resScale {stroke_oracle.RES_SCALE:g}, shapely {oracle.shapely.__version__}, "
                   f"FLAT_TOL {oracle.FLAT_TOL})")
    else:
        exact, accumulated = oracle.render_exact_cached(f.stem, sc)
        made_by = f"goldens/oracle.py (shapely {oracle.shapely.__version__}, FLAT_TOL {oracle.FLAT_TOL})"
    save_png(straight_rgba8(exact), f.with_suffix(".exact.png"), sc, made_by)
    acc_file = f.with_suffix(".accumulated.png")
    if np.abs(exact - accumulated).max() > 0.5:
        save_png(straight_rgba8(accumulated), acc_file, sc, made_by + ", ideal accumulator")
    elif acc_file.exists():
        acc_file.unlink()


def png_scene_sha1(filename: Path) -> str | None:
    if not filename.exists():
        return None
    with Image.open(filename) as im:
        return im.text.get("scene-sha1")


# --- command line ----------------------------------------------------------------------

def case_files(names, cases_dir: Path = CASES_DIR) -> list[Path]:
    if not names:
        return sorted(cases_dir.glob("*.json"))
    files = [cases_dir / f"{n.removesuffix('.json')}.json" for n in names]
    missing = [str(f) for f in files if not f.exists()]
    if missing:
        raise SystemExit(f"no such case: {', '.join(missing)}")
    return files


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cases", nargs="*", help="case names (default: all)")
    ap.add_argument("--check-svg", action="store_true",
                    help="compare the path-data tokenizer with Skia's SVG DOM parser")
    ap.add_argument("--exact", action="store_true",
                    help="also write the exact-area references (<name>.exact.png; slow)")
    ap.add_argument("--exact-stale", action="store_true",
                    help="write the exact-area references that are missing or stale")
    args = ap.parse_args(argv)
    status = 0
    stale = []
    for f in case_files(args.cases):
        sc = json.loads(f.read_text())
        save_png(render_scene(sc), f.with_suffix(".png"), sc, f"skia-python {skia.__version__}")
        line = f"{f.stem}"
        exact_stale = png_scene_sha1(f.with_suffix(".exact.png")) != scene_sha1(sc)
        if args.exact or (args.exact_stale and exact_stale):
            write_exact(f, sc)
            line += "  (+ exact)"
        elif exact_stale:
            stale.append(f.stem)
        if args.check_svg:
            worst = check_svg_parser(f.stem, sc)
            line += f"  svg-parser max alpha diff vs SkParsePath: {worst}"
            status |= worst > 0
        print(line)
    print(f"skia-python {skia.__version__}: {len(case_files(args.cases))} goldens in {CASES_DIR}")
    if stale:
        print(f"exact references missing or older than their scene (run with --exact): "
              f"{' '.join(stale)}")
    return status


if __name__ == "__main__":
    sys.exit(main())
