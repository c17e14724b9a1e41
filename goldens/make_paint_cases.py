"""Write the paint golden scenes, goldens/cases/paint/<name>.json.

Run `python -m goldens.make_paint_cases` (from the repository root) to rewrite
every JSON, then `python -m goldens.generate_paint` for Skia's references.
Conventions of make_cases.py: deterministic, one shape per line.

The scenes use the paint keys of the scene format (gradient objects,
`blend`, `clip`, groups with `opacity`, `blend`, `mask`). The name's first
word after `paint_` is the kind, which goldens/README.md reports by:

- `linear`, `radial`: every spread method (pad, reflect, repeat), several
  stops with translucent colours and hard stops, gradient and shape
  transforms, focal points inside, on and outside the circle, a focal
  radius; `gradient`: gradients on strokes (dashed polygon, a circle, a
  curve with round caps) and on a transparent canvas;
- `clip`: anti-aliased and aliased clips, nested clips under both fill
  rules, clips under transforms, a clip on one shape;
- `layer`: group opacity over overlapping shapes, nested groups, a clipped
  translucent group;
- `mask`: luminance and alpha masks, a mask of plain shapes;
- `blend`: each of the 16 blend modes, on a flat fill, a gradient fill and
  a stroke, and on a group, over a gradient backdrop that is translucent in
  places (so every mode sees partial destination alpha).

Hard stops and repeat seams are kept off pixel centres: at a centre that
lies exactly on one, which side it takes is decided by the last bit of
rounding, differently in every renderer.
"""

from __future__ import annotations

import json
import math
import sys

from goldens import layout
from goldens.make_cases import to_json  # noqa: E402  (one shape per line, as the fill cases)

W, H = 128, 96

BLEND_MODES = ["normal", "multiply", "screen", "overlay", "darken", "lighten", "color-dodge",
               "color-burn", "hard-light", "soft-light", "difference", "exclusion", "hue",
               "saturation", "color", "luminosity"]


def r4(v: float):
    v = round(float(v), 4)
    return int(v) if v == int(v) else v


def circle(cx, cy, r) -> str:
    return (f"M {r4(cx + r)} {r4(cy)} A {r4(r)} {r4(r)} 0 1 1 {r4(cx - r)} {r4(cy)} "
            f"A {r4(r)} {r4(r)} 0 1 1 {r4(cx + r)} {r4(cy)} Z")


def rect(x, y, w, h) -> str:
    return f"M {r4(x)} {r4(y)} H {r4(x + w)} V {r4(y + h)} H {r4(x)} Z"


def star(cx, cy, r_out, r_in, n, phase=-math.pi / 2) -> str:
    points = []
    for i in range(2 * n):
        r = r_out if i % 2 == 0 else r_in
        a = phase + math.pi * i / n
        points.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    head, *rest = points
    return (f"M {r4(head[0])} {r4(head[1])} "
            + " ".join(f"L {r4(x)} {r4(y)}" for x, y in rest) + " Z")


def pentagram(cx, cy, r) -> str:
    """A five-pointed star drawn as one self-crossing pentagon (its middle
    winds twice: filled under nonzero, a hole under evenodd)."""
    points = [(cx + r * math.sin(4 * math.pi * k / 5), cy - r * math.cos(4 * math.pi * k / 5))
              for k in range(5)]
    head, *rest = points
    return (f"M {r4(head[0])} {r4(head[1])} "
            + " ".join(f"L {r4(x)} {r4(y)}" for x, y in rest) + " Z")


STOPS = [[0, "#e6194b"], [0.35, "#3cb44bc0"], [0.6, "#4363d8"], [1, "#ffe11980"]]
HARD = [[0, "#000000"], [0.5, "#ff8800"], [0.5, "#0088ffcc"], [1, "#ffffff"]]


def linear(start, end, stops=STOPS, spread="pad", **extra) -> dict:
    return {"type": "linear", "start": list(start), "end": list(end), "stops": stops,
            "spread": spread, **extra}


def radial(center, radius, stops=STOPS, spread="pad", **extra) -> dict:
    return {"type": "radial", "center": list(center), "radius": radius, "stops": stops,
            "spread": spread, **extra}


def scene(shapes, background="#ffffff") -> dict:
    sc = {"width": W, "height": H}
    if background is not None:
        sc["background"] = background
    sc["shapes"] = shapes
    return sc


def backdrop() -> dict:
    """A canvas-wide gradient, translucent at one end."""
    return {"path": rect(0, 0, W, H),
            "fill": linear((0, 0), (W, H * 0.3),
                           [[0, "#1f77b4"], [0.45, "#ff7f0e"], [0.75, "#2ca02c80"],
                            [1, "#d6272800"]])}


# ---------------------------------------------------------------- gradients
def gradient_cases() -> dict:
    cases = {}
    for spread in ("pad", "reflect", "repeat"):
        cases[f"paint_linear_{spread}"] = scene([
            {"path": rect(4, 4, 120, 40), "fill": linear((30, 10), (60, 30), spread=spread)},
            {"path": circle(64, 68, 24), "fill": linear((40, 60), (56, 88), spread=spread)},
            {"path": rect(96, 50, 28, 42), "fill": linear((100, 60), (118, 60), HARD, spread)},
        ])
        cases[f"paint_radial_{spread}"] = scene([
            {"path": rect(4, 4, 56, 88), "fill": radial((32, 48), 26, spread=spread)},
            {"path": rect(64, 4, 60, 88), "fill": radial((94, 48), 17, HARD, spread)},
        ])
    cases["paint_linear_transformed"] = scene([
        {"path": rect(4, 4, 120, 88),
         "fill": linear((0, 0), (30, 0), spread="reflect",
                        transform=[0.8, 0.6, -0.9, 1.2, 40, 10])},
        {"path": star(64, 48, 40, 18, 6), "fill": linear((-30, 0), (30, 0), HARD, "repeat"),
         "transform": [0.9, 0.45, -0.45, 0.9, 64, 48]},
    ])
    cases["paint_radial_focal"] = scene([
        {"path": rect(4, 4, 56, 88), "fill": radial((32, 48), 26, focal=[22, 38])},
        {"path": rect(64, 4, 60, 88),
         "fill": radial((94, 48), 20, spread="reflect", focal=[100, 40], focal_radius=6)},
    ])
    cases["paint_radial_focal_outside"] = scene([
        {"path": rect(4, 4, 120, 88),
         "fill": radial((80, 48), 18, spread="repeat", focal=[20, 30], focal_radius=4)},
    ])
    cases["paint_radial_focal_on_circle"] = scene([
        {"path": rect(4, 4, 120, 88), "fill": radial((64, 48), 30, focal=[94, 48])},
    ])
    cases["paint_radial_transformed"] = scene([
        {"path": rect(4, 4, 120, 88),
         "fill": radial((0, 0), 20, spread="reflect", transform=[2.2, 0.5, -0.3, 0.9, 64, 48])},
    ])
    cases["paint_gradient_stroke"] = scene([
        {"path": "M 14 14 L 114 14 L 64 70 Z",
         "stroke": linear((30, 20), (100, 80), spread="repeat"),
         "stroke_width": 9, "line_join": "round", "dash": [30, 9]},
        {"path": circle(64, 36, 14), "stroke": radial((64, 36), 16, spread="reflect"),
         "stroke_width": 6},
        {"path": "M 10 86 C 40 60 90 100 120 70",
         "stroke": radial((64, 80), 30, HARD, "reflect"), "stroke_width": 5, "line_cap": "round"},
    ])
    cases["paint_gradient_on_transparent"] = scene([
        {"path": circle(64, 48, 40), "fill": linear((24, 0), (104, 0), STOPS, "reflect")},
        {"path": rect(20, 30, 88, 36),
         "fill": radial((64, 48), 30, [[0, "#ffffff00"], [1, "#00008080"]])},
    ], background=None)
    return cases


# -------------------------------------------------------------------- clips
def clip_cases() -> dict:
    cases = {}
    cases["paint_clip_circle"] = scene([
        {"group": [
            {"path": rect(0, 0, W, H), "fill": linear((0, 0), (W, 0))},
            {"path": "M 0 90 L 128 10", "stroke": "#000000", "stroke_width": 5},
        ], "clip": {"path": circle(60.3, 47.6, 36.2)}},
    ])
    for rule in ("nonzero", "evenodd"):
        cases[f"paint_clip_nested_{rule}"] = scene([
            {"group": [
                {"group": [
                    {"path": rect(0, 0, W, H), "fill": "#2060c0"},
                    {"path": circle(64, 48, 20), "fill": "#ffcc00c0"},
                ], "clip": {"path": pentagram(64, 50, 44), "fill_rule": rule}},
            ], "clip": {"path": circle(64, 48, 38.4)}},
            {"path": circle(20, 20, 12), "fill": "#c0206080"},
        ])
    cases["paint_clip_aliased"] = scene([
        {"group": [{"path": rect(0, 0, W, H), "fill": radial((64, 48), 40)}],
         "clip": {"path": star(64, 48, 44, 20, 7), "antialias": False}},
    ])
    cases["paint_clip_transformed"] = scene([
        {"group": [
            {"path": rect(-60, -40, 120, 80),
             "fill": linear((-60.3, 0), (59.9, 0), HARD, "reflect")},
            {"path": circle(0, 0, 10), "fill": "#00000080"},
        ], "transform": [0.85, 0.35, -0.35, 0.85, 64, 48],
         "clip": {"path": rect(-25, -25, 50, 50), "transform": [1, 0, 0.5, 1, 0, 0]}},
    ])
    cases["paint_clip_on_shape"] = scene([
        {"path": circle(64, 48, 40), "fill": "#ff4040", "stroke": "#202020", "stroke_width": 6,
         "clip": {"path": star(60, 44, 46, 26, 5), "fill_rule": "evenodd"}},
        {"path": rect(8, 60, 112, 28), "fill": linear((8, 0), (120, 0)),
         "clip": {"path": circle(64, 96, 30.5)}},
    ])
    return cases


# ------------------------------------------------------------ layers, masks
def layer_cases() -> dict:
    cases = {}
    pair = [{"path": circle(48, 44, 30), "fill": "#ff0000"},
            {"path": circle(80, 52, 30), "fill": "#0000ffc0"}]
    cases["paint_layer_opacity"] = scene([
        backdrop(),
        {"group": pair, "opacity": 0.5},
    ])
    cases["paint_layer_nested"] = scene([
        backdrop(),
        {"group": [
            {"path": rect(10, 10, 70, 50), "fill": linear((10, 0), (80, 0))},
            {"group": pair, "opacity": 0.6, "transform": [0.7, 0, 0, 0.7, 40, 30]},
        ], "opacity": 0.75},
    ])
    cases["paint_layer_clipped"] = scene([
        backdrop(),
        {"group": pair + [{"path": "M 10 10 L 118 86", "stroke": "#000000", "stroke_width": 7}],
         "opacity": 0.7, "clip": {"path": star(64, 48, 46, 20, 5)}},
    ])
    content = [{"path": rect(0, 0, W, H), "fill": "#2040a0"},
               {"path": circle(64, 48, 30), "fill": "#ffd700"}]
    cases["paint_mask_luminance"] = scene([
        backdrop(),
        {"group": content, "mask": {"shapes": [
            {"path": rect(0, 0, W, H), "fill": linear((0, 0), (W, 0), [[0, "#000000"],
                                                                        [0.5, "#ff8040"],
                                                                        [1, "#ffffff"]])}]}},
    ])
    cases["paint_mask_alpha"] = scene([
        backdrop(),
        {"group": content, "opacity": 0.8, "mask": {"mode": "alpha", "shapes": [
            {"path": rect(0, 0, W, H), "fill": radial((64, 48), 50, [[0, "#00000000"],
                                                                      [0.6, "#ff0000ff"],
                                                                      [1, "#0000ff40"]])}]}},
    ])
    cases["paint_mask_shapes"] = scene([
        backdrop(),
        {"group": content, "mask": {"shapes": [
            {"path": star(64, 48, 44, 22, 8), "fill": "#ffffff"},
            {"path": circle(64, 48, 12), "fill": "#808080"}]}},
    ])
    return cases


# ------------------------------------------------------------- blend modes
def blend_cases() -> dict:
    cases = {}
    for mode in BLEND_MODES:
        cases[f"paint_blend_{mode}"] = scene([
            backdrop(),
            {"path": circle(30, 30, 24), "fill": "#e0c02090", "blend": mode},
            {"path": rect(58, 6, 64, 44), "fill": linear((58, 0), (122, 0), [[0, "#00ffff"],
                                                                             [1, "#ff00ff60"]]),
             "blend": mode},
            {"path": "M 6 60 L 60 90", "stroke": "#4020ff", "stroke_width": 8, "blend": mode},
            {"group": [{"path": circle(88, 72, 20), "fill": "#ff3000"},
                       {"path": circle(104, 72, 16), "fill": "#30ff00a0"}],
             "blend": mode, "opacity": 0.9},
        ], background="#ffffffc0")
    return cases


def all_cases() -> dict:
    return {**gradient_cases(), **clip_cases(), **layer_cases(), **blend_cases()}


if __name__ == "__main__":
    sys.exit(layout.write_scenes(all_cases(), to_json))
