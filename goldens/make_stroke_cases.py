"""Write the stroke golden scenes, goldens/cases/stroke/stroke_<name>.json (the scene format of docs/usage.md).

Run `python -m goldens.make_stroke_cases` (from the repository root) to rewrite
them; then `python -m goldens.generate --exact-stale` draws Skia's references
and the exact ones (goldens/stroke_oracle.py). The conventions are those of
make_cases.py (whose helpers this uses): fixed seeds, byte-identical reruns,
one shape per line in the JSON.

Every name starts with `stroke_`, then the topic: `join`, `cap`, `miter`
(limit boundaries), `dash`, `zero` (zero-length segments, subpaths and
curves), `collinear`, `cusp`, `turn` (180-degree turns), `thick` (wide pens on
tight curves), `thin` (device widths below or just above one pixel, Skia's
hairline regime), `hairline` (width 0), `transform` (the pen under
non-uniform, skewed and mirroring transforms), and general ones (`curves`,
`closed`, `fill`, `overlap`, `glyph`, `many`, `offcanvas`, `degree`,
`defaults`, `aligned`).

Stroke keys are written out in full (`stroke_width`, `line_join`, `line_cap`,
and `miter_limit` where it matters) except in `stroke_defaults`, which relies
on the default pen (width 1, miter join, butt cap, limit 4: bezraster/stroke_defaults.py).
"""

from __future__ import annotations

import math
import random
import sys

from goldens import layout
from goldens.make_cases import (circle_cubics, circle_svg, glyph_path, pts,
                        polygon_svg, scene, to_json)

SEED = 20261213


def stroke(geometry: dict, color, width, join="miter", cap="butt", **keys) -> dict:
    """A stroked shape: geometry ({"path": ...} or {"curves": ...}) plus stroke keys."""
    return {**geometry, "stroke": color, "stroke_width": width, "line_join": join,
            "line_cap": cap, **keys}


def path(d: str) -> dict:
    return {"path": d}


def polyline(points) -> dict:
    return {"path": polygon_svg(points, close=False)}


def chevron(vx, vy, angle_deg, arm, up=True) -> list:
    """Two arms of length `arm` meeting at (vx, vy) with the given interior angle."""
    half = math.radians(angle_deg) / 2
    sy = 1 if up else -1
    return [(vx - arm * math.sin(half), vy + sy * arm * math.cos(half)), (vx, vy),
            (vx + arm * math.sin(half), vy + sy * arm * math.cos(half))]


def limit_angle(limit: float) -> float:
    """Interior angle (degrees) at which the miter length / width ratio equals `limit`:
    1 / sin(angle / 2) = limit (SVG and Skia: beyond it, the join is beveled)."""
    return math.degrees(2 * math.asin(1 / limit))


def triangle(ax, ay, base, alpha, beta) -> list:
    """Triangle on a horizontal base from (ax, ay), angles alpha at its start and beta
    at its end (degrees), apex above the base."""
    a, b = math.radians(alpha), math.radians(beta)
    side = base * math.sin(b) / math.sin(a + b)
    return [(ax, ay), (ax + base, ay), (ax + side * math.cos(a), ay - side * math.sin(a))]


ZIGZAG = [(12, 70), (36, 18), (62, 72), (98, 26), (128, 72), (150, 40), (182, 66)]


# --- joins ------------------------------------------------------------------------------

def join_cases(cases):
    for join in ("miter", "round", "bevel"):
        cases[f"stroke_join_{join}_polyline"] = scene(196, 90, [
            stroke(polyline(ZIGZAG), "#1f77b4", 10, join=join)])
    corner = ("M 14 86 C 30 14 70 14 86 60 C 98 14 142 10 156 86 "
              "Q 166 40 186 30")  # corners between two cubics, and a cubic and a quad
    for join in ("miter", "round", "bevel"):
        cases[f"stroke_join_{join}_curves"] = scene(200, 100, [
            stroke(path(corner), "#d62728", 9, join=join)])
    hexagon = [(64 + 46 * math.cos(math.pi / 3 * i + 0.25), 54 + 40 * math.sin(math.pi / 3 * i + 0.25))
               for i in range(6)]
    cases["stroke_join_closed_polygon_miter"] = scene(128, 108, [
        # Closed with Z: the start vertex gets a join, no caps.
        stroke({"path": polygon_svg(hexagon)}, "#2ca02c", 8, join="miter"),
        stroke({"path": "M 20 20 L 50 12 L 40 40 Z"}, "#9467bd", 5, join="miter")])
    cases["stroke_join_closed_round_translucent"] = scene(128, 108, [
        # One path drawn once: the overlaps of segments and joins must not darken.
        stroke({"path": "M 16 90 L 64 10 L 112 90 Z M 40 70 L 88 70 L 64 30 Z"},
               "#ff7f0e99", 12, join="round")])


# --- caps ---------------------------------------------------------------------------------

def cap_cases(cases):
    spokes = []
    for i, deg in enumerate((-8, 15, 35, 55, 75, 90, 120)):  # several angles, sub-pixel ends
        a = math.radians(deg)
        cx, cy = 20 + 31 * i + 0.3 * i, 50 + 0.17 * i
        spokes.append(polyline([(cx - 15 * math.cos(a), cy - 30 * math.sin(a) - 0.2),
                                (cx + 15 * math.cos(a), cy + 30 * math.sin(a))]))
    for cap in ("butt", "round", "square"):
        cases[f"stroke_cap_{cap}_lines"] = scene(232, 100, [
            stroke(g, "#000", 9, cap=cap) for g in spokes])
    curve = lambda dy: path(f"M 16 {30 + dy} C 40 {-10 + dy} 90 {90 + dy} 150 {20 + dy}")  # noqa: E731
    cases["stroke_cap_all_on_curves"] = scene(170, 150, [
        stroke(curve(0), "#1f77b4", 12, cap="butt"),
        stroke(curve(45), "#2ca02c", 12, cap="round"),
        stroke(curve(90), "#d62728", 12, cap="square")])


# --- miter limit boundary -------------------------------------------------------------------

def miter_cases(cases):
    for limit, width, arm, deltas in ((4.0, 6, 34, (-2.0, -0.4, 0.4, 2.0)),
                                      (10.0, 3, 44, (-1.0, -0.25, 0.25, 1.0)),
                                      (1.5, 8, 30, (-3.0, -0.6, 0.6, 3.0))):
        star = limit_angle(limit)
        shapes = []
        for i, d in enumerate(deltas):  # below the limit angle: bevel; above: miter
            vx, vy = 26 + 44 * i + 0.25, 16 if limit < 10 else 26
            shapes.append(stroke(polyline(chevron(vx, vy, star + d, arm)), "#000", width,
                                 join="miter", miter_limit=limit))
        name = f"stroke_miter_limit_{str(limit).replace('.', '_').removesuffix('_0')}_boundary"
        cases[name] = scene(184, 78 if limit < 10 else 80, shapes)
    # Closed triangles whose corners straddle limit 2 (limit angle 60 degrees): angles
    # 59, 62, 59 and 61, 58, 61; the corner at the Z (the start) included.
    cases["stroke_miter_limit_2_closed"] = scene(190, 96, [
        stroke({"path": polygon_svg(triangle(16.3, 84, 72, 59, 62))}, "#8c564b", 7,
               join="miter", miter_limit=2.0),
        stroke({"path": polygon_svg(triangle(104.1, 84.4, 72, 61, 58))}, "#8c564b", 7,
               join="miter", miter_limit=2.0)])


# --- dashes ---------------------------------------------------------------------------------

def dash_cases(cases):
    lines = lambda y0: [polyline([(8.3, y0), (182.6, y0 + 0.4)]),  # noqa: E731
                        polyline([(8, y0 + 22), (40, y0 + 10), (90, y0 + 30), (182, y0 + 14)])]
    def dashed(name, dash, offset=None, **keys):
        extra = {"dash": dash} | ({"dash_offset": offset} if offset is not None else {})
        cases[name] = scene(192, 48, [stroke(g, "#1f77b4", 4, **keys, **extra) for g in lines(10)])
    dashed("stroke_dash_even", [12, 6])
    dashed("stroke_dash_odd_repeats", [10, 4, 3])  # SVG: as [10, 4, 3, 10, 4, 3]
    dashed("stroke_dash_offset_positive", [12, 6], 5)
    dashed("stroke_dash_offset_negative", [12, 6], -7)
    cases["stroke_dash_offset_wraps"] = scene(192, 64, [
        # Offsets beyond the period (18) and below minus it: 47 = 11 (mod 18), -40 = 14.
        stroke(polyline([(8.3, 12), (182.6, 12)]), "#000", 4, dash=[12, 6], dash_offset=11),
        stroke(polyline([(8.3, 24), (182.6, 24)]), "#d62728", 4, dash=[12, 6], dash_offset=47),
        stroke(polyline([(8.3, 40), (182.6, 40)]), "#000", 4, dash=[12, 6], dash_offset=14),
        stroke(polyline([(8.3, 52), (182.6, 52)]), "#d62728", 4, dash=[12, 6], dash_offset=-40)])
    short = [(10 + 9 * i, 40 + (14 if i % 2 else -14) + 0.3 * i) for i in range(20)]
    cases["stroke_dash_across_segments"] = scene(192, 80, [
        # Segments ~17 px long, dashes 26 on: most dashes hold a miter join.
        stroke(polyline(short), "#2ca02c", 3, join="miter", dash=[26, 7], dash_offset=3)])
    cases["stroke_dash_across_curves"] = scene(192, 96, [
        stroke(path("M 10 60 C 30 0 60 0 70 50 S 110 100 130 40 Q 150 -10 182 60"),
               "#9467bd", 5, join="round", cap="round", dash=[15, 7])])
    cases["stroke_dash_closed_contours"] = scene(192, 96, [
        # Where the pattern meets itself at the start of a closed contour.
        stroke(path("M 12.5 12.5 H 84.5 V 84.5 H 12.5 Z"), "#000", 4, dash=[10, 6]),
        stroke(path(circle_svg(140, 48, 36)), "#d62728", 4, dash=[14, 5], dash_offset=2)])
    cases["stroke_dash_zero_length_dots"] = scene(192, 72, [
        # Zero-length dashes: dots with round caps, squares with square caps, nothing with butt.
        stroke(polyline([(10, 14), (182, 14.3)]), "#000", 5, cap="round", dash=[0, 9]),
        stroke(path("M 10 40 C 60 20 120 60 182 40"), "#1f77b4", 5, cap="square", dash=[0, 11]),
        stroke(polyline([(10, 62), (182, 62)]), "#d62728", 5, cap="butt", dash=[0, 9])])
    cases["stroke_dash_square_caps"] = scene(192, 48, [
        stroke(g, "#8c564b", 4, join="bevel", cap="square", dash=[6, 10], dash_offset=1.5)
        for g in lines(10)])
    cases["stroke_dash_under_transform"] = scene(192, 96, [
        # Dash lengths are in user space: x stretched 2.5 times, y 1.5 times.
        stroke(path("M 0 0 C 15 -20 35 20 50 0 S 70 -20 70 10"), "#2ca02c", 3, join="round",
               dash=[6, 3], transform=[2.5, 0, 0, 1.5, 8, 48])])


# --- degenerate and hard cases -----------------------------------------------------------------

def hard_cases(cases):
    dots = []
    for i, cap in enumerate(("round", "square", "butt")):
        y = 18 + 32 * i + 0.3
        dots.append(stroke(path(f"M {20.4} {y} L {20.4} {y}"), "#000", 14, cap=cap))        # lineTo itself
        dots.append(stroke(path(f"M {52.7} {y} Z"), "#000", 14, cap=cap))                    # moveTo, close
        dots.append(stroke({"curves": [pts([(84.2, y)] * 4)]}, "#1f77b4", 14, cap=cap))     # cubic, one point
        dots.append(stroke({"curves": [pts([(116.5, y)] * 3)]}, "#1f77b4", 14, cap=cap))    # quad, one point
        dots.append(stroke(path(f"M 140 {y} L 140 {y} M 160 {y} L 176 {y}"), "#d62728", 8, cap=cap))
    cases["stroke_zero_length_subpaths"] = scene(192, 100, dots)
    cases["stroke_zero_length_segments_inside"] = scene(160, 80, [
        # A zero-length segment between two real ones must not break the join or add caps.
        stroke(path("M 12 64 L 52 64 L 52 64 L 80 20"), "#000", 8, join="miter"),
        stroke(path("M 92 64 L 112 20 L 112 20 L 112 20 L 148 60"), "#2ca02c", 8, join="round"),
        stroke(path("M 12 30 L 30 10 Q 30 10 30 10 L 50 30"), "#d62728", 6, join="bevel")])
    cases["stroke_zero_length_square_rotated"] = scene(96, 64, [
        # A square dot's orientation follows the transform (the pen is transformed).
        stroke(path("M 0 0 L 0 0"), "#000", 16, cap="square",
               transform=[math.cos(0.5), math.sin(0.5), -math.sin(0.5), math.cos(0.5), 30, 32]),
        stroke(path("M 0 0 L 0 0"), "#1f77b4", 10, cap="round", transform=[2, 0, 0, 1, 70, 32])])
    cases["stroke_collinear_controls_beyond_ends"] = scene(192, 112, [
        # Control points on the line but beyond the end points: the curve doubles back.
        stroke({"curves": [pts([(30, 20), (130, 20), (-10, 20), (90, 20)])]}, "#000", 8),
        stroke({"curves": [pts([(20, 46), (150, 46), (80, 46)])]}, "#1f77b4", 8, join="round",
               cap="round"),
        stroke({"curves": [pts([(20, 70), (110, 100), (-10, 60), (89, 93)])]}, "#d62728", 6,
               join="bevel", cap="square"),
        stroke({"curves": [pts([(120, 70), (180, 100), (110, 65), (170, 95)])]}, "#2ca02c", 6,
               join="round", cap="butt")])
    cusp = "M 10 110 C 110 10 10 10 110 110"
    cases["stroke_cusp_thin_and_thick"] = scene(240, 120, [
        stroke(path(cusp), "#000", 3, join="miter"),
        stroke({**path(cusp), "transform": [1, 0, 0, 1, 116, 0]}, "#1f77b4b3", 22, join="miter",
               cap="round")])
    cases["stroke_cusp_near_and_loop"] = scene(200, 110, [
        # A cubic cusp approached slightly off (near-cusp) and a loop.
        stroke(path("M 10 100 C 90 10.5 10 10 90 100"), "#d62728", 10, join="bevel", cap="butt"),
        stroke(path("M 110 100 C 230 10 70 10 190 100"), "#2ca02c", 8, join="round", cap="square")])
    turn = "M 20 {y} L 120 {y} L 40 {y}"
    cases["stroke_turn_180_lines"] = scene(150, 112, [
        stroke(path(turn.format(y=22)), "#000", 12, join="miter"),
        stroke(path(turn.format(y=56)), "#000", 12, join="round"),
        stroke(path(turn.format(y=90)), "#000", 12, join="bevel", cap="square")])
    cases["stroke_turn_180_curves"] = scene(170, 112, [
        # A cubic whose end tangent is reversed by the next segment.
        stroke(path("M 20 30 C 60 0 100 30 140 30 L 60 30"), "#1f77b4", 10, join="round"),
        stroke(path("M 20 80 C 60 50 100 80 140 80 C 100 80 60 110 20 80"), "#d62728", 10,
               join="miter")])
    cases["stroke_thick_tight_curves"] = scene(216, 150, [
        # Pen far wider than the curvature radius: the inner side folds over itself.
        stroke(path("M 30 130 C 30 20 70 20 70 130"), "#1f77b4", 40, join="miter"),
        stroke(path("M 110 130 Q 150 -40 190 130"), "#ff7f0eb3", 30, join="round", cap="round")])
    cases["stroke_thick_small_circle_and_loop"] = scene(200, 120, [
        stroke(path(circle_svg(48, 60, 6)), "#2ca02c", 28),
        stroke(path("M 100 100 C 220 20 80 20 180 100"), "#9467bd", 26, join="round", cap="butt")])


# --- thin pens: Skia's hairline regime ----------------------------------------------------------

def thin_cases(cases):
    shapes = []
    for i, w in enumerate((0.2, 0.5, 0.8, 1.0)):
        x = 10 + 44 * i + 0.3 * i
        shapes.append(stroke(polyline([(x, 8), (x + 0.3, 40)]), "#000", w))           # near vertical
        shapes.append(stroke(polyline([(x, 48.5), (x + 38, 50.25)]), "#000", w))    # near horizontal
        shapes.append(stroke(polyline([(x, 60), (x + 34, 90)]), "#000", w))          # diagonal
        shapes.append(stroke(path(f"M {x} 100 Q {x + 18} 80 {x + 36} 116"), "#000", w))
    cases["stroke_thin_below_1px"] = scene(192, 124, shapes)
    cases["stroke_thin_below_1px_translucent_curves"] = scene(160, 100, [
        stroke(path(circle_svg(40, 50, 30)), "#1f77b480", 0.6),
        stroke(path("M 90 90 C 100 10 140 10 150 90"), "#d62728b3", 0.9, join="round"),
        stroke(polyline(ZIGZAG[:4]), "#000000cc", 0.4, join="miter")])
    cases["stroke_thin_caps"] = scene(120, 60, [
        # Hairline caps: butt ends at the end point, round and square go half a pixel on.
        stroke(polyline([(10.25, 10), (60.6, 10)]), "#000", 0.7, cap="butt"),
        stroke(polyline([(10.25, 30), (60.6, 30.5)]), "#000", 0.7, cap="round"),
        stroke(polyline([(10.25, 50), (60.6, 50)]), "#000", 0.7, cap="square"),
        stroke(polyline([(70.5, 10.25), (70.5, 50.6)]), "#000", 0.5, cap="butt"),
        stroke(polyline([(90.5, 10.25), (90.5, 50.6)]), "#000", 0.5, cap="round"),
        stroke(polyline([(110.5, 10.25), (110.5, 50.6)]), "#000", 0.5, cap="square")])
    shapes = []
    for i, w in enumerate((1.2, 1.5, 2.0, 3.0)):
        x = 10 + 44 * i + 0.3 * i
        shapes.append(stroke(polyline([(x, 8), (x + 0.3, 40)]), "#000", w))
        shapes.append(stroke(polyline([(x, 60), (x + 34, 90)]), "#000", w))
        shapes.append(stroke(path(f"M {x} 100 Q {x + 18} 80 {x + 36} 116"), "#000", w, join="round"))
    cases["stroke_thin_just_above_1px"] = scene(192, 124, shapes)
    cases["stroke_thin_through_transform"] = scene(160, 80, [
        # Device width decides: 2 x 0.4 = 0.8 px is a hairline, 0.5 x 3 = 1.5 px is not.
        stroke(path("M 0 0 C 50 -60 150 60 200 0 L 300 40"), "#000", 2, join="round",
               transform=[0.4, 0, 0, 0.4, 20, 30]),
        stroke(path("M 0 0 C 10 -12 30 12 40 0 L 45 10"), "#1f77b4", 0.5,
               transform=[3, 0, 0, 3, 20, 55])])
    cases["stroke_hairline_width_0"] = scene(160, 100, [
        stroke(polyline(ZIGZAG[:5]), "#000", 0),
        stroke(path(circle_svg(120, 60, 30)), "#d62728", 0),
        stroke(path("M 10 90 C 40 60 70 120 100 90"), "#1f77b4", 0, cap="round"),
        # Width 0 stays 1 device pixel under a scale.
        stroke(path("M 0 0 L 10 2"), "#2ca02c", 0, transform=[5, 0, 0, 5, 100, 12])])


# --- the pen under transforms -------------------------------------------------------------------

def transform_cases(cases):
    cases["stroke_transform_nonuniform_circle"] = scene(192, 80, [
        # Width 0.1 on a unit circle scaled 84 x 28: the pen is an ellipse too,
        # 8.4 px wide left and right, 2.8 px top and bottom.
        stroke({"curves": circle_cubics(0, 0, 1)}, "#1f77b4", 0.1,
               transform=[84, 0, 0, 28, 96, 40])])
    cases["stroke_transform_skew_polyline"] = scene(192, 120, [
        stroke(polyline([(0, 0), (20, 30), (40, 0), (60, 30)]), "#d62728", 5, join="miter",
               cap="square", transform=[2, 0, 1.2, 2, 12, 14]),
        stroke(path("M 0 0 L 30 0 L 30 20 Z"), "#000", 3, join="bevel",
               transform=[1.5, 0.8, -0.2, 1, 140, 70])])
    cases["stroke_transform_rotated_nonuniform_curve"] = scene(160, 128, [
        stroke(path("M -40 0 C -20 -30 20 30 40 0"), "#2ca02c", 6, join="round", cap="round",
               transform=[1.6 * math.cos(0.6), 1.6 * math.sin(0.6), -0.7 * math.sin(0.6),
                          0.7 * math.cos(0.6), 80, 64])])
    cases["stroke_transform_mirrored_joins"] = scene(160, 96, [
        # Mirroring reverses the orientation: outer and inner side of every join swap.
        stroke(polyline([(0, 0), (20, 30), (40, 0), (60, 30)]), "#9467bd", 6, join="round",
               transform=[-1.2, 0, 0, 1.2, 150, 20]),
        stroke(polyline([(0, 0), (20, 30), (40, 0), (60, 30)]), "#000", 6, join="miter",
               transform=[1.2, 0, 0, -1.2, 10, 76])])


# --- general ---------------------------------------------------------------------------------------

def general_cases(cases):
    cases["stroke_curves_open_translucent"] = scene(192, 112, [
        stroke(path("M 10 90 Q 40 10 70 60 T 130 60 C 150 100 170 100 182 20"), "#1f77b4b3", 4,
               join="round", cap="round"),
        stroke(path("M 10 20 C 60 60 120 -20 182 50"), "#d62728", 2.5)])
    cases["stroke_closed_circles"] = scene(192, 96, [
        # Annuli: an SVG-arc circle (conics in Skia) and a four-cubic circle.
        stroke(path(circle_svg(48.3, 47.6, 36.2)), "#1f77b4", 6.5),
        stroke({"curves": circle_cubics(142.7, 48.2, 30)}, "#2ca02c", 3, join="round")])
    cases["stroke_fill_and_stroke"] = scene(160, 112, [
        # Fill first, then stroke over it (SVG order), both translucent.
        {"path": "M 20 90 C 20 10 80 0 100 40 L 140 90 Z", "fill": "#ffcc0099",
         "stroke": "#1f77b4b3", "stroke_width": 10, "line_join": "round", "line_cap": "butt"},
        {"path": circle_svg(110, 40, 22), "fill": "#d62728", "stroke": "#000", "stroke_width": 3,
         "line_join": "miter", "line_cap": "butt"}])
    cases["stroke_overlap_self_crossing"] = scene(160, 112, [
        # One self-crossing stroke drawn once: the crossing is not darker.
        stroke(path("M 20 100 C 180 0 -20 0 140 100"), "#1f77b480", 14, join="round"),
        stroke(polyline([(10, 60), (150, 20), (150, 60), (10, 20)]), "#d6272880", 6, join="bevel")])
    cases["stroke_many_subpaths"] = scene(192, 96, [
        stroke(path("M 10 20 L 60 20 L 40 50 M 70 20 Q 100 90 130 20 Z M 140 80 C 150 10 170 10 "
                    "180 80 M 20 70 h 30 v 15 h -30 z"), "#2ca02c", 3.5, join="round", cap="square")])
    d = glyph_path("Sg&", "DejaVuSans.ttf", 56, 4, 56)
    cases["stroke_glyph_outline"] = scene(144, 72, [
        {"path": d, "fill": "#ffcc00", "stroke": "#000", "stroke_width": 1.5, "line_join": "round",
         "line_cap": "butt"}])
    cases["stroke_glyph_thin_outline"] = scene(144, 72, [
        stroke({"path": d}, "#1f77b4", 0.75, join="miter")])
    rng = random.Random(SEED)
    shapes = []
    for _ in range(24):  # short open cubics, as bench (f)
        p0 = (rng.uniform(8, 184), rng.uniform(8, 120))
        c = [(p0[0] + rng.uniform(-30, 30), p0[1] + rng.uniform(-30, 30)) for _ in range(3)]
        shapes.append(stroke({"curves": [pts([p0, *c])]}, "#000000b3", 1.5))
    cases["stroke_many_short_cubics"] = scene(192, 128, shapes)
    spiral = []
    for i in range(16):  # an Archimedean spiral as 16 quarter-turn cubics
        a0, a1 = i * math.pi / 2, (i + 1) * math.pi / 2
        r0, r1 = 3 + 3.2 * i, 3 + 3.2 * (i + 1)
        k = 4 / 3 * math.tan(math.pi / 8)
        p0 = (80 + r0 * math.cos(a0), 64 + r0 * math.sin(a0))
        p3 = (80 + r1 * math.cos(a1), 64 + r1 * math.sin(a1))
        c1 = (p0[0] - k * r0 * math.sin(a0), p0[1] + k * r0 * math.cos(a0))
        c2 = (p3[0] + k * r1 * math.sin(a1), p3[1] - k * r1 * math.cos(a1))
        spiral.append(pts([p0, c1, c2, p3]))
    cases["stroke_many_spiral"] = scene(160, 128, [
        stroke({"curves": spiral}, "#9467bd", 2.5, join="round", cap="round")])
    cases["stroke_offcanvas"] = scene(96, 96, [
        stroke(path(circle_svg(48 - 1000 + 30, 48, 1000)), "#1f77b4", 12),
        stroke(polyline([(-3000, -2000), (60, 70), (3000, -1000)]), "#d62728", 6, join="miter"),
        stroke(path(circle_svg(-30, -30, 20)), "#000", 8)])
    cases["stroke_degree_quartic"] = scene(128, 112, [
        stroke({"curves": [pts([(10, 100), (30, -40), (64, 160), (98, -40), (118, 100)])]},
               "#ff7f0e", 5, join="round", cap="round")])
    cases["stroke_defaults"] = scene(128, 64, [
        {"path": "M 10 50 L 40 10 L 70 50 L 100 12 Q 120 30 118 56", "stroke": "#000"}])
    cases["stroke_aligned_pixel_grid"] = scene(96, 64, [
        # Even widths on integer lines and odd widths on half-integer lines are crisp.
        stroke(polyline([(8, 10), (88, 10)]), "#000", 2, cap="butt"),
        stroke(polyline([(8, 20.5), (88, 20.5)]), "#000", 1, cap="butt"),
        stroke(polyline([(8, 31), (88, 31)]), "#000", 1, cap="butt"),   # blurred over 2 px
        stroke(path("M 10 40 H 40 V 58 H 10 Z"), "#1f77b4", 4, join="miter"),
        stroke(path("M 54.5 40.5 H 84.5 V 57.5 H 54.5 Z"), "#d62728", 3, join="bevel")])


def all_cases() -> dict:
    cases: dict = {}
    for make in (join_cases, cap_cases, miter_cases, dash_cases, hard_cases, thin_cases,
                 transform_cases, general_cases):
        make(cases)
    return cases


if __name__ == "__main__":
    sys.exit(layout.write_scenes(all_cases(), to_json, "stroke scenes"))
