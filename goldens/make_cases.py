"""Write the golden scenes, goldens/cases/<kind>/<name>.json, in the scene format (docs/usage.md).

Run `python -m goldens.make_cases` (from the repository root) to rewrite every
JSON; then `python -m goldens.generate` draws the reference PNGs with Skia.
The JSONs are committed, so nobody needs to run this unless a case changes.
Everything random comes from `random.Random(SEED)` per case, so reruns write
byte-identical files.

Each case exercises one thing a fill rasterizer gets wrong (fill rules,
orientation, sub-pixel slivers, clipping, far coordinates, blending, glyphs,
many segments, color notations). The case *name* starts with its kind
(`lines_`, `quad_`, `cubic_`, `arc_`, `rule_`, `hole_`, `sliver_`, `offcanvas_`,
`alpha_`, `size_`, `glyph_`, `many_`, `color_`, `transform_`, `degree_`), which
the tests use to report figures per kind.

Glyph outlines come from the DejaVu fonts through fontTools' SVGPathPen and
are written into the JSON as SVG path data, so a scene is self-contained and
does not depend on the fonts being installed where the tests run.
"""

from __future__ import annotations

import json
import math
import random
import sys
from pathlib import Path

from goldens import layout

FONT_DIR = Path("/usr/share/fonts/truetype/dejavu")
SEED = 20240611


# --- small geometry helpers ---------------------------------------------------

def r4(v: float) -> float:
    """Round to 4 decimals: plenty for 1/256-pixel detail, keeps the JSON short."""
    v = round(float(v), 4)
    return int(v) if v == int(v) and abs(v) < 1e15 else v


def pts(points) -> list:
    return [[r4(x), r4(y)] for x, y in points]


def polygon_curves(points) -> list:
    """A closed polygon as a `curves` list of 2-point lines (last one closes it)."""
    n = len(points)
    return [pts([points[i], points[(i + 1) % n]]) for i in range(n)]


def polygon_svg(points, close: bool = True) -> str:
    head, *rest = points
    s = f"M {r4(head[0])} {r4(head[1])} " + " ".join(f"L {r4(x)} {r4(y)}" for x, y in rest)
    return s + (" Z" if close else "")


def star(cx, cy, r_out, r_in, n, phase=-math.pi / 2):
    out = []
    for i in range(2 * n):
        r = r_out if i % 2 == 0 else r_in
        a = phase + math.pi * i / n
        out.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    return out


def pentagram(cx, cy, r, phase=-math.pi / 2):
    """The self-intersecting {5/2} star: one contour, its centre winds twice."""
    return [(cx + r * math.cos(phase + 4 * math.pi * i / 5),
             cy + r * math.sin(phase + 4 * math.pi * i / 5)) for i in range(5)]


KAPPA = 0.5522847498307936  # 4/3 (sqrt(2) - 1): quarter circle as one cubic


def circle_cubics(cx, cy, r, clockwise=True) -> list:
    """A circle as four cubic `curves` (clockwise on screen, y down, by default)."""
    k = KAPPA * r
    quads = [
        [(cx + r, cy), (cx + r, cy + k), (cx + k, cy + r), (cx, cy + r)],
        [(cx, cy + r), (cx - k, cy + r), (cx - r, cy + k), (cx - r, cy)],
        [(cx - r, cy), (cx - r, cy - k), (cx - k, cy - r), (cx, cy - r)],
        [(cx, cy - r), (cx + k, cy - r), (cx + r, cy - k), (cx + r, cy)],
    ]
    if not clockwise:
        quads = [list(reversed(q)) for q in reversed(quads)]
    return [pts(q) for q in quads]


def circle_svg(cx, cy, r, clockwise=True) -> str:
    """A circle as two SVG arcs (sweep flag 1 = clockwise on screen)."""
    s = 1 if clockwise else 0
    return (f"M {r4(cx + r)} {r4(cy)} A {r4(r)} {r4(r)} 0 1 {s} {r4(cx - r)} {r4(cy)} "
            f"A {r4(r)} {r4(r)} 0 1 {s} {r4(cx + r)} {r4(cy)} Z")


def rect_svg(x, y, w, h, clockwise=True) -> str:
    if clockwise:
        return f"M {r4(x)} {r4(y)} h {r4(w)} v {r4(h)} h {r4(-w)} Z"
    return f"M {r4(x)} {r4(y)} v {r4(h)} h {r4(w)} v {r4(-h)} Z"


def scene(width, height, shapes, background="#ffffff"):
    return {"width": width, "height": height, "background": background, "shapes": shapes}


# --- glyphs ---------------------------------------------------------------------

def glyph_path(text: str, font_file: str, size_px: float, x: float, baseline: float) -> str:
    """SVG path data of `text` laid out with advance widths (no kerning) at size_px.

    Font units are y-up; the TransformPen flips y and scales to pixels, so the path
    data is already in device pixels (y down).
    """
    from fontTools.pens.svgPathPen import SVGPathPen
    from fontTools.pens.transformPen import TransformPen
    from fontTools.ttLib import TTFont

    font = TTFont(str(FONT_DIR / font_file))
    glyph_set = font.getGlyphSet()
    cmap = font.getBestCmap()
    scale = size_px / font["head"].unitsPerEm

    def ntos(v: float) -> str:
        return f"{v:.3f}".rstrip("0").rstrip(".")

    svg_pen = SVGPathPen(glyph_set, ntos=ntos)
    pen_x = x
    for ch in text:
        name = cmap[ord(ch)]
        glyph = glyph_set[name]
        glyph.draw(TransformPen(svg_pen, (scale, 0, 0, -scale, pen_x, baseline)))
        pen_x += glyph.width * scale
    return svg_pen.getCommands()


def glyph_font_units(char: str, font_file: str):
    """One glyph's path data in font units (y up) and its units per em."""
    from fontTools.pens.svgPathPen import SVGPathPen
    from fontTools.ttLib import TTFont

    font = TTFont(str(FONT_DIR / font_file))
    glyph_set = font.getGlyphSet()
    pen = SVGPathPen(glyph_set)
    glyph_set[font.getBestCmap()[ord(char)]].draw(pen)
    return pen.getCommands(), font["head"].unitsPerEm


# --- the cases ------------------------------------------------------------------

def lines_cases(cases):
    cases["lines_triangle"] = scene(64, 64, [
        {"curves": polygon_curves([(8.3, 55.1), (32.7, 6.2), (57.9, 50.4)]), "fill": "#1f77b4"}])
    hexagon = [(64 + 50 * math.cos(math.pi / 3 * i + 0.2), 64 + 50 * math.sin(math.pi / 3 * i + 0.2))
               for i in range(6)]
    cases["lines_hexagon_svg"] = scene(128, 128, [{"path": polygon_svg(hexagon), "fill": "#2ca02c"}])
    cases["lines_star5"] = scene(128, 128, [
        {"curves": polygon_curves(star(64, 66, 58, 23, 5)), "fill": "#d62728"}])
    cases["lines_star24_thin_spikes"] = scene(160, 160, [
        {"path": polygon_svg(star(80, 80, 76, 8, 24, phase=0.05)), "fill": "#9467bd"}])
    cases["lines_rect_pixel_aligned"] = scene(64, 64, [
        {"path": "M 8 8 H 40 V 30 H 8 Z", "fill": "#000"},
        {"path": "M 20 36 h 30 v 20 h -30 z", "fill": "#ff7f0e"}])
    cases["lines_rect_half_pixel"] = scene(64, 64, [
        {"path": "M 8.5 8.5 H 40.5 V 30.5 H 8.5 Z", "fill": "#000"},
        {"path": "M 20.25 36.75 h 30.5 v 19.5 h -30.5 z", "fill": "#17becf"}])
    square = [(64 + 48 * math.cos(a), 64 + 48 * math.sin(a))
              for a in (0.3, 0.3 + math.pi / 2, 0.3 + math.pi, 0.3 + 3 * math.pi / 2)]
    cases["lines_rotated_square"] = scene(128, 128, [{"curves": polygon_curves(square), "fill": "navy"}])
    cases["lines_open_subpaths_implicit_close"] = scene(96, 96, [
        # Fills close open subpaths implicitly; several M without Z in one path.
        {"path": "M 10 10 L 50 12 L 30 50 M 60 20 L 90 30 L 70 80 L 55 60 "
                 "M 10 60 l 30 5 l -10 25", "fill": "#8c564b"}])


def quad_cases(cases):
    cases["quad_lens"] = scene(128, 96, [
        {"curves": [pts([(10, 48), (64, -20), (118, 48)]), pts([(118, 48), (64, 116), (10, 48)])],
         "fill": "#e377c2"}])
    cases["quad_smooth_T_wave"] = scene(192, 96, [
        {"path": "M 4 48 Q 28 4 52 48 T 100 48 T 148 48 T 188 48 L 188 92 L 4 92 Z", "fill": "#1f77b4"}])
    cases["quad_relative_qt"] = scene(128, 128, [
        {"path": "M 20 100 q 20 -90 44 -40 t 44 -30 t -10 60 q -30 30 -78 10 z", "fill": "#bcbd22"}])


def cubic_cases(cases):
    cases["cubic_blob"] = scene(128, 128, [{"curves": [
        pts([(20, 64), (20, 10), (90, 0), (110, 40)]),
        pts([(110, 40), (130, 80), (100, 120), (64, 118)]),
        pts([(64, 118), (30, 116), (20, 100), (20, 64)])], "fill": "#ff7f0e"}])
    cases["cubic_smooth_S"] = scene(160, 96, [
        {"path": "M 8 80 C 20 10 50 10 60 50 S 100 90 110 40 S 150 0 152 80 Z", "fill": "#2ca02c"}])
    loop = [(20, 100), (180, 0), (-20, 0), (140, 100)]  # a cubic with a self-intersection loop
    cases["cubic_loop_nonzero"] = scene(160, 112, [
        {"curves": [pts(loop)], "fill": "#d62728", "fill_rule": "nonzero"}])
    cases["cubic_loop_evenodd"] = scene(160, 112, [
        {"curves": [pts(loop)], "fill": "#d62728", "fill_rule": "evenodd"}])
    cases["cubic_cusp_and_inflection"] = scene(128, 128, [
        {"path": "M 10 110 C 110 10 10 10 110 110 Z M 10 60 C 50 -10 80 130 120 60 L 120 70 L 10 70 Z",
         "fill": "#7f7f7f"}])


def arc_cases(cases):
    cases["arc_circle_svg"] = scene(96, 96, [{"path": circle_svg(48.3, 47.6, 40.2), "fill": "#1f77b4"}])
    cases["arc_circle_cubics"] = scene(96, 96, [{"curves": circle_cubics(48.3, 47.6, 40.2), "fill": "#1f77b4"}])
    cases["arc_rotated_ellipse"] = scene(128, 128, [
        {"path": "M 20 64 A 50 22 30 1 1 108 64 A 50 22 30 1 1 20 64 Z", "fill": "#9467bd"}])
    cases["arc_all_flag_combinations"] = scene(160, 160, [
        {"path": "M 20 40 A 25 25 0 0 0 60 40 Z", "fill": "#d62728"},
        {"path": "M 100 40 A 25 25 0 0 1 140 40 Z", "fill": "#2ca02c"},
        {"path": "M 20 120 A 25 25 0 1 0 60 120 Z", "fill": "#1f77b4"},
        {"path": "M 100 120 a 25 25 0 1 1 40 0 z", "fill": "#ff7f0e"}])
    cases["arc_radii_scaled_up"] = scene(96, 96, [
        # Radii too small to reach the end point: SVG scales them up to a half ellipse.
        {"path": "M 10 50 A 5 3 20 0 1 86 50 Z", "fill": "teal"}])
    cases["arc_ellipse_via_transform"] = scene(128, 96, [
        {"curves": circle_cubics(0, 0, 1), "fill": "#8c564b",
         "transform": [55, 12, -8, 30, 64, 48]}])


def rule_cases(cases):
    pent = pentagram(64, 68, 58)
    cases["rule_pentagram_nonzero"] = scene(128, 128, [
        {"path": polygon_svg(pent), "fill": "#1f77b4", "fill_rule": "nonzero"}])
    cases["rule_pentagram_evenodd"] = scene(128, 128, [
        {"path": polygon_svg(pent), "fill": "#1f77b4", "fill_rule": "evenodd"}])
    twice = circle_svg(48, 48, 36) + " " + circle_svg(48, 48, 36)  # wound twice: evenodd cancels
    cases["rule_circle_wound_twice_nonzero"] = scene(96, 96, [
        {"path": twice, "fill": "#ff7f0e", "fill_rule": "nonzero"},
        {"path": circle_svg(48, 48, 12), "fill": "#000"}])
    cases["rule_circle_wound_twice_evenodd"] = scene(96, 96, [
        {"path": twice, "fill": "#ff7f0e", "fill_rule": "evenodd"},
        {"path": circle_svg(48, 48, 12), "fill": "#000"}])
    spiral = []  # a polygon winding three times around its centre
    for i in range(3 * 40):
        a = 2 * math.pi * i / 40
        r = 20 + 40 * i / 120
        spiral.append((64 + r * math.cos(a), 64 + r * math.sin(a)))
    cases["rule_triple_winding_nonzero"] = scene(128, 128, [
        {"path": polygon_svg(spiral), "fill": "#2ca02c", "fill_rule": "nonzero"}])
    cases["rule_triple_winding_evenodd"] = scene(128, 128, [
        {"path": polygon_svg(spiral), "fill": "#2ca02c", "fill_rule": "evenodd"}])


def hole_cases(cases):
    outer, inner = rect_svg(10, 10, 76, 76), circle_svg(48, 48, 24, clockwise=False)
    cases["hole_opposite_orientation_nonzero"] = scene(96, 96, [
        {"path": outer + " " + inner, "fill": "#1f77b4"}])
    same = rect_svg(10, 10, 76, 76) + " " + circle_svg(48, 48, 24, clockwise=True)
    cases["hole_same_orientation_nonzero"] = scene(96, 96, [{"path": same, "fill": "#1f77b4"}])
    cases["hole_same_orientation_evenodd"] = scene(96, 96, [
        {"path": same, "fill": "#1f77b4", "fill_rule": "evenodd"}])
    # Five nested squares, alternating orientation: nonzero gives rings with holes.
    nested_alt = " ".join(rect_svg(8 + 10 * i + 0.3, 8 + 10 * i + 0.3, 112 - 20 * i, 112 - 20 * i,
                                   clockwise=(i % 2 == 0)) for i in range(5))
    cases["hole_nested_alternating_nonzero"] = scene(128, 128, [{"path": nested_alt, "fill": "#d62728"}])
    nested_same = [circle_cubics(64, 64, 56 - 11 * i) for i in range(5)]
    cases["hole_nested_same_evenodd"] = scene(128, 128, [
        {"curves": [c for circle in nested_same for c in circle], "fill": "#9467bd",
         "fill_rule": "evenodd"}])
    cases["hole_nested_same_nonzero"] = scene(128, 128, [
        {"curves": [c for circle in nested_same for c in circle], "fill": "#9467bd",
         "fill_rule": "nonzero"}])
    # Two overlapping rings (holes) under evenodd, translucent on top of each other.
    ring = lambda cx: circle_svg(cx, 48, 34) + " " + circle_svg(cx, 48, 18, clockwise=False)
    cases["hole_two_rings_translucent"] = scene(144, 96, [
        {"path": ring(48), "fill": "#1f77b4b3"}, {"path": ring(96), "fill": "#ff7f0e99"}])


def sliver_cases(cases):
    rng = random.Random(SEED + 1)
    fan = []
    for i in range(14):  # triangles whose base is 0.05 .. 0.95 px wide
        x = 6 + 9 * i + rng.random()
        w = 0.05 + 0.9 * i / 13
        fan.append({"path": polygon_svg([(x, 4), (x + w, 4), (x + w / 2 + rng.random(), 92)]),
                    "fill": "#000"})
    cases["sliver_subpixel_triangles"] = scene(136, 96, fan)
    near_h = [{"path": polygon_svg([(2, 10 + 9 * i), (190, 10 + 9 * i + 0.4 + 0.5 * i),
                                     (190, 10 + 9 * i + 0.6 + 0.5 * i)]), "fill": "#1f77b4"}
              for i in range(10)]
    cases["sliver_near_horizontal"] = scene(192, 112, near_h)
    near_v = [{"path": polygon_svg([(10 + 9 * i, 2), (10 + 9 * i + 0.4 + 0.5 * i, 190),
                                     (10 + 9 * i + 0.6 + 0.5 * i, 190)]), "fill": "#d62728"}
              for i in range(10)]
    cases["sliver_near_vertical"] = scene(112, 192, near_v)
    hair = [{"path": rect_svg(4 + 7.3 * i, 4, 0.1 * (i + 1), 56), "fill": "#000"} for i in range(8)]
    hair += [{"path": rect_svg(4, 66 + 3.1 * i, 56, 0.1 * (i + 1)), "fill": "#000"} for i in range(8)]
    cases["sliver_hairline_rects"] = scene(64, 96, hair)
    cases["sliver_thin_curved_crescent"] = scene(128, 128, [
        {"path": "M 10 64 C 10 10 118 10 118 64 C 118 11.5 10 11.5 10 64 Z", "fill": "#2ca02c"},
        {"path": "M 10 100 Q 64 60.3 118 100 Q 64 60 10 100 Z", "fill": "#9467bd"}])


def offcanvas_cases(cases):
    cases["offcanvas_negative_coords"] = scene(96, 96, [
        {"path": circle_svg(-10, -6, 50), "fill": "#1f77b4"},
        {"path": polygon_svg([(-200, 60), (40, 70), (-30, 140)]), "fill": "#ff7f0e"}])
    cases["offcanvas_beyond_right_bottom"] = scene(96, 96, [
        {"path": circle_svg(100, 90, 40), "fill": "#2ca02c"},
        {"curves": [pts([(50, 60), (300, 20), (200, 400), (60, 90)])], "fill": "#d6272899"}])
    cases["offcanvas_wholly_outside"] = scene(64, 64, [
        {"path": circle_svg(-40, 30, 20), "fill": "#000"},
        {"path": rect_svg(70, 70, 30, 30), "fill": "#000"},
        {"path": rect_svg(10, -50, 30, 40), "fill": "#000"},
        {"path": circle_svg(32, 32, 8), "fill": "#e377c2"}])
    cases["offcanvas_huge_coordinate_1e6"] = scene(128, 128, [
        # Edges from far away: at the canvas they are almost straight lines of known slope.
        {"path": "M 10 20 L 1000000 60 L 1000000 1000000 Z", "fill": "#1f77b4"},
        {"path": "M -1000000 -1000000 L 120 100 L -1000000 128 Z", "fill": "#ff7f0eb3"}])
    cases["offcanvas_huge_circle_edge"] = scene(128, 128, [
        # A circle of radius 2000 whose edge crosses the canvas: flattening accuracy at scale.
        {"path": circle_svg(64 - 2000 + 60, 64, 2000), "fill": "#9467bd"}])


def alpha_cases(cases):
    cases["alpha_three_circles"] = scene(128, 128, [
        {"path": circle_svg(48, 48, 36), "fill": "#ff00007f"},
        {"path": circle_svg(80, 48, 36), "fill": "#00ff0099"},
        {"path": circle_svg(64, 80, 36), "fill": "#0000ffb3"}])
    rng = random.Random(SEED + 2)
    shapes = []
    for _ in range(12):
        cx, cy, r = rng.uniform(20, 140), rng.uniform(20, 108), rng.uniform(12, 40)
        rgb = "".join(f"{rng.randrange(256):02x}" for _ in range(3))
        alpha = rng.uniform(0.3, 0.7)
        shapes.append({"path": circle_svg(cx, cy, r), "fill": f"#{rgb}{round(alpha * 255):02x}"})
    cases["alpha_twelve_overlaps"] = scene(160, 128, shapes)
    cases["alpha_on_transparent"] = scene(96, 96, [
        {"path": rect_svg(8, 8, 56, 56), "fill": "#1f77b480"},
        {"path": circle_svg(60, 60, 28), "fill": "#d62728b3"},
        {"path": polygon_svg(star(40, 60, 30, 12, 5)), "fill": "#2ca02c4d"}], background=None)
    cases["alpha_translucent_background"] = scene(96, 96, [
        {"path": circle_svg(48, 48, 36), "fill": "#00000080"},
        {"path": rect_svg(30, 10, 30, 76), "fill": "#ffff00"}], background="#3366ff80")


def size_cases(cases):
    tiny = []
    for i in range(6):
        tiny.append({"path": rect_svg(4 + 8 * i + 0.17 * i, 4 + 0.2 * i, 1, 1), "fill": "#000"})
        tiny.append({"path": circle_svg(4.5 + 8 * i + 0.1 * i, 16.5 + 0.13 * i, 0.5), "fill": "#000"})
        tiny.append({"path": polygon_svg([(4 + 8 * i, 26), (5 + 8 * i + 0.1 * i, 26), (4.3 + 8 * i, 27.2)]),
                     "fill": "#d62728"})
    cases["size_tiny_1px"] = scene(56, 32, tiny)
    cases["size_canvas_filling"] = scene(64, 48, [
        {"path": rect_svg(0, 0, 64, 48), "fill": "#2ca02c"},
        {"path": rect_svg(0.5, 0.5, 63, 47), "fill": "#ffffff80"}])
    cases["size_larger_than_canvas"] = scene(80, 64, [
        {"path": circle_svg(40, 32, 70), "fill": "#1f77b4"},
        {"path": rect_svg(-1000, -1000, 2080, 1040), "fill": "#ff7f0e80"}])


def glyph_cases(cases):
    cases["glyph_sans_9px"] = scene(160, 16, [
        {"path": glyph_path("Hamburgefonstiv 0123", "DejaVuSans.ttf", 9, 2, 11), "fill": "#000"}])
    cases["glyph_sans_12px"] = scene(192, 20, [
        {"path": glyph_path("The quick brown fox jumps", "DejaVuSans.ttf", 12, 2.3, 15), "fill": "#222"}])
    cases["glyph_serif_16px"] = scene(224, 28, [
        {"path": glyph_path("Bezier & glyphs: 8BQ@%", "DejaVuSerif.ttf", 16, 3, 20.4), "fill": "#000080"}])
    cases["glyph_serif_24px_on_transparent"] = scene(224, 36, [
        {"path": glyph_path("Sphinx of quartz", "DejaVuSerif.ttf", 24, 2, 27), "fill": "#000"}],
        background=None)
    cases["glyph_sans_bold_32px"] = scene(192, 48, [
        {"path": glyph_path("R&D 48%", "DejaVuSans-Bold.ttf", 32, 2, 37), "fill": "#d62728"}])
    cases["glyph_sans_64px"] = scene(256, 80, [
        {"path": glyph_path("g@B8", "DejaVuSans.ttf", 64, 4, 62), "fill": "#1f77b4"}])
    d, upem = glyph_font_units("&", "DejaVuSerif.ttf")
    s = 96 / upem  # font units (y up) to pixels through the scene transform
    cases["glyph_font_units_transform"] = scene(96, 96, [
        {"path": d, "fill": "#2ca02c", "transform": [s, 0, 0.25 * s, -s, 10, 80]}])


def many_cases(cases):
    spiro = []  # hypotrochoid: hundreds of self-crossing line segments
    R, r, d = 50.0, 21.0, 35.0
    for i in range(630):
        t = 2 * math.pi * 21 * i / 630
        spiro.append((100 + (R - r) * math.cos(t) + d * math.cos((R - r) / r * t),
                      100 + (R - r) * math.sin(t) - d * math.sin((R - r) / r * t)))
    cases["many_spirograph_nonzero"] = scene(200, 200, [
        {"path": polygon_svg(spiro), "fill": "#1f77b4", "fill_rule": "nonzero"}])
    cases["many_spirograph_evenodd"] = scene(200, 200, [
        {"path": polygon_svg(spiro), "fill": "#1f77b4", "fill_rule": "evenodd"}])
    rng = random.Random(SEED + 3)
    curves, p = [], (128.0, 128.0)
    for _ in range(300):  # a C0 random spline of 300 cubics around the centre
        c1 = (rng.uniform(8, 248), rng.uniform(8, 248))
        c2 = (rng.uniform(8, 248), rng.uniform(8, 248))
        end = (rng.uniform(16, 240), rng.uniform(16, 240))
        curves.append(pts([p, c1, c2, end]))
        p = (curves[-1][-1][0], curves[-1][-1][1])
    curves.append(pts([p, (128.0, 128.0)]))
    cases["many_random_spline_300_nonzero"] = scene(256, 256, [
        {"curves": curves, "fill": "#2ca02c", "fill_rule": "nonzero"}])
    cases["many_random_spline_300_evenodd"] = scene(256, 256, [
        {"curves": curves, "fill": "#2ca02c", "fill_rule": "evenodd"}])
    poly = [(rng.uniform(4, 124), rng.uniform(4, 124)) for _ in range(200)]
    cases["many_random_polygon_200_evenodd"] = scene(128, 128, [
        {"path": polygon_svg(poly), "fill": "#000000", "fill_rule": "evenodd"}])
    # Many small shapes (one path each): a 16x16 grid of quarter-pixel-offset discs.
    discs = " ".join(circle_svg(4 + 8 * i + i / 16, 4 + 8 * j + j / 16, 2.6)
                     for i in range(16) for j in range(16))
    cases["many_disc_grid_one_path"] = scene(128, 128, [{"path": discs, "fill": "#8c564b"}])


def color_cases(cases):
    shapes = []
    colors = ["#f00", "#0f08", "#0000ff", "#ff00ff80", "orange", "rebeccapurple", "Teal",
              "#ABC", "#12345678", [0.2, 0.4, 0.6], [0.9, 0.1, 0.3, 0.5], "black", "white",
              "#FfFf00", "darkslategray", "#fe0A"]
    for i, col in enumerate(colors):
        x, y = 4 + 30 * (i % 4), 4 + 30 * (i // 4)
        shapes.append({"path": rect_svg(x, y, 26, 26), "fill": col})
    cases["color_every_notation"] = scene(124, 124, shapes, background="#888")
    cases["color_every_notation_transparent"] = scene(124, 124, shapes, background=None)
    cases["color_background_name"] = scene(64, 64, [
        {"path": circle_svg(32, 32, 20), "fill": "cornflowerblue"}], background="ivory")


def transform_cases(cases):
    cases["transform_rotate_scale_curves"] = scene(128, 128, [
        {"curves": [pts([(-1, -1), (1, -1)]), pts([(1, -1), (1.5, 0), (1, 1)]),
                    pts([(1, 1), (0, 2), (-1, 0), (-1, 1)]), pts([(-1, 1), (-1, -1)])],
         "fill": "#1f77b4", "transform": [30 * math.cos(0.5), 30 * math.sin(0.5),
                                          -30 * math.sin(0.5), 30 * math.cos(0.5), 64, 60]}])
    cases["transform_skew_and_mirror"] = scene(128, 96, [
        {"path": polygon_svg(star(0, 0, 1, 0.4, 7)), "fill": "#d62728",
         "transform": [-40, 0, 20, 40, 60, 48]},
        {"path": "M 0 0 Q 20 -30 40 0 T 80 0 L 80 10 L 0 10 Z", "fill": "#2ca02c80",
         "transform": [1, 0.3, 0, 1, 40, 50]}])
    cases["transform_half_pixel_translate"] = scene(64, 64, [
        {"path": rect_svg(8, 8, 20, 20), "fill": "#000", "transform": [1, 0, 0, 1, 0.5, 0.5]},
        {"path": circle_svg(44, 40, 14), "fill": "#000", "transform": [1, 0, 0, 1, 0.25, -0.5]}])


def degree_cases(cases):
    cases["degree_quartic_quintic"] = scene(128, 128, [
        {"curves": [pts([(10, 110), (30, -40), (64, 180), (98, -40), (118, 110)]),
                    pts([(118, 110), (100, 130), (64, 80), (28, 130), (10, 110)])],
         "fill": "#ff7f0e"},
        {"curves": [pts([(20, 20), (120, 0), (0, 60), (128, 60), (40, 100), (60, 10)]),
                    pts([(60, 10), (20, 20)])], "fill": "#1f77b480", "fill_rule": "evenodd"}])


def all_cases() -> dict:
    cases: dict = {}
    for make in (lines_cases, quad_cases, cubic_cases, arc_cases, rule_cases, hole_cases,
                 sliver_cases, offcanvas_cases, alpha_cases, size_cases, glyph_cases,
                 many_cases, color_cases, transform_cases, degree_cases):
        make(cases)
    return cases


def to_json(sc: dict) -> str:
    """Scene keys one per line, each shape on one line: diffable and compact."""
    head = ",\n".join(f" {json.dumps(k)}: {json.dumps(v)}" for k, v in sc.items() if k != "shapes")
    shapes = ",\n".join("  " + json.dumps(shape) for shape in sc["shapes"])
    return "{\n" + head + ',\n "shapes": [\n' + shapes + "\n ]\n}\n"


if __name__ == "__main__":
    sys.exit(layout.write_scenes(all_cases(), to_json))
