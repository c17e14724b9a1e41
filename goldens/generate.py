"""Draw the reference image of every golden scene with skia-python.

    python -m goldens.generate                 # every goldens/cases/<kind>/*.json
    python -m goldens.generate arc_circle_svg  # only the named case(s)
    python -m goldens.generate --check-svg     # also cross-check the path-data parser
    python -m goldens.generate --exact         # also the exact-area references (slow:
                                               # minutes for the two 300-cubic splines)
    python -m goldens.generate --exact-stale   # exact references only where missing or
                                               # older than their scene

Each goldens/cases/<kind>/<name>.json gets <name>.png beside it (layout.py): straight
(unpremultiplied) RGBA8, the layout of `bezraster.Canvas.to_array()`.

With --exact it also gets <name>.exact.png, the scene drawn with exact area
coverage by goldens/fill_oracle.py (shapely), and, where they differ,
<name>.accumulated.png, the ideal area accumulator's image (see fill_oracle.py).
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
  `svg_to_skia_path` (skia_scene.py) is a small SVG path-data tokenizer that calls Skia's
  own path verbs, including Skia's SVG-semantics `arcTo(rx, ry, rotation,
  large, sweep, x, y)` for arcs. `--check-svg` renders every path-data shape
  a second time through Skia's SVG DOM (which does use SkParsePath) and checks
  that both coverages agree, so the tokenizer is itself checked against Skia.
- colors: PIL.ImageColor (CSS names, #rgb, #rgba, #rrggbb, #rrggbbaa);
  float tuples go in as skia.Color4f.
- transform: SVG order (a, b, c, d, e, f) concatenated on the canvas as the
  matrix [[a, c, e], [b, d, f], [0, 0, 1]].
- strokes (`stroke` and the stroke keys of the scene format): a Skia stroke paint,
  `stroke_paint` (skia_scene.py); a shape with both is filled first, then stroked (SVG
  order). Skia strokes in user space, so the transform maps the pen too, and
  it draws device widths <= 1 px as hairlines; goldens/stroke_oracle.py
  makes the exact references of strokes.

Paint: anti-alias on, fill style, kWinding (nonzero) or kEvenOdd, default
source-over blending on an N32 premultiplied surface without a color space
(so sRGB values are blended as stored, as the scene format says).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

import numpy as np
import skia
from PIL import Image
from PIL.PngImagePlugin import PngInfo

from goldens import layout
from goldens.skia_scene import (fill_paint, read_straight_rgba, render_scene, shape_path,
                                skia_matrix, straight_rgba8)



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


def write_exact(f: Path, sc: dict) -> None:
    from bezraster.testing import oracle
    from goldens import fill_oracle, stroke_oracle
    if stroke_oracle.has_strokes(sc):
        exact, accumulated = stroke_oracle.render_exact_cached(f.stem, sc)
        made_by = (f"goldens/stroke_oracle.py (skia-python {skia.__version__} stroke outlines at "
                   f"resScale {stroke_oracle.RES_SCALE:g}, shapely {oracle.shapely.__version__}, "
                   f"FLAT_TOL {fill_oracle.FLAT_TOL})")
    else:
        exact, accumulated = fill_oracle.render_exact_cached(f.stem, sc)
        made_by = (f"goldens/fill_oracle.py (shapely {oracle.shapely.__version__}, "
                   f"FLAT_TOL {fill_oracle.FLAT_TOL})")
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
    for f in layout.named_paths(args.cases):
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
    print(f"skia-python {skia.__version__}: {len(layout.named_paths(args.cases))} goldens in "
          f"{layout.CASES_DIR}")
    if stale:
        print(f"exact references missing or older than their scene (run with --exact): "
              f"{' '.join(stale)}")
    return status


if __name__ == "__main__":
    sys.exit(main())
