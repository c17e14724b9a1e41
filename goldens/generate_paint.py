"""Draw the reference images of the paint goldens (goldens/cases/paint/) with skia-python.

    python -m goldens.generate_paint              # every case
    python -m goldens.generate_paint NAME ...     # some cases

Each <name>.json gets <name>.png (Skia's render, straight RGBA8) and
<name>.exact.png (the ideal image, goldens/paint_oracle.py: exact area
coverage, closed-form shading, float compositing), both with the scene's
SHA-1 like generate.py's references.

No bezraster here (see generate.py): shapes, strokes, colours and
transforms through generate.py's helpers, and the paint keys straight onto
Skia's own API, as an SVG renderer on Skia would use it:

- gradients: `GradientShader.MakeLinear` / `MakeTwoPointConical` (start =
  the focal circle, end = the circle) with 8-bit colours, the stops'
  offsets, TileMode kClamp / kMirror / kRepeat for pad / reflect /
  repeat, and the gradient transform as the local matrix;
- `blend`: the paint's SkBlendMode;
- `clip`: `clipPath(path, kIntersect, antialias)` in the item's
  coordinates (its transform concatenated, the clip's own transform applied
  to the path);
- groups: `save`, the transform, the clip, then, when the group is a layer
  (opacity < 1, a blend mode, a mask or isolate), `saveLayer` with a paint
  of that alpha and blend mode; a mask is a second `saveLayer` inside it
  whose paint has blend mode kDstIn (and `LumaColorFilter` for luminance),
  holding the mask's items.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np
import skia
from PIL import ImageColor

from goldens import generate as g
from goldens import layout
from goldens import skia_scene


BLEND = {
    "normal": skia.BlendMode.kSrcOver, "multiply": skia.BlendMode.kMultiply,
    "screen": skia.BlendMode.kScreen, "overlay": skia.BlendMode.kOverlay,
    "darken": skia.BlendMode.kDarken, "lighten": skia.BlendMode.kLighten,
    "color-dodge": skia.BlendMode.kColorDodge, "color-burn": skia.BlendMode.kColorBurn,
    "hard-light": skia.BlendMode.kHardLight, "soft-light": skia.BlendMode.kSoftLight,
    "difference": skia.BlendMode.kDifference, "exclusion": skia.BlendMode.kExclusion,
    "hue": skia.BlendMode.kHue, "saturation": skia.BlendMode.kSaturation,
    "color": skia.BlendMode.kColor, "luminosity": skia.BlendMode.kLuminosity,
}
TILE = {"pad": skia.TileMode.kClamp, "reflect": skia.TileMode.kMirror,
        "repeat": skia.TileMode.kRepeat}


def sk_color8(value) -> int:
    """A scene colour as an 8-bit SkColor (ARGB)."""
    if isinstance(value, str):
        rgba = ImageColor.getrgb(value.strip())
        r, gr, b = rgba[:3]
        a = rgba[3] if len(rgba) == 4 else 255
    else:
        r, gr, b, *rest = (int(float(v) * 255 + 0.5) for v in value)
        a = rest[0] if rest else 255
    return skia.ColorSetARGB(a, r, gr, b)


def shader(grad: dict):
    colors = [sk_color8(c) for _, c in grad["stops"]]
    offsets = [float(o) for o, _ in grad["stops"]]
    local = skia_scene.skia_matrix(grad["transform"]) if "transform" in grad else None
    tile = TILE[grad.get("spread", "pad")]
    if grad["type"] == "linear":
        ends = [skia.Point(*grad["start"]), skia.Point(*grad["end"])]
        return skia.GradientShader.MakeLinear(ends, colors, offsets, tile, 0, local)
    focal = grad.get("focal", grad["center"])
    return skia.GradientShader.MakeTwoPointConical(
        skia.Point(*focal), float(grad.get("focal_radius", 0.0)), skia.Point(*grad["center"]),
        float(grad["radius"]), colors, offsets, tile, 0, local)


def set_paint(paint: skia.Paint, value) -> skia.Paint:
    if isinstance(value, dict):
        paint.setShader(shader(value))
    else:
        paint.setColor(sk_color8(value))
    return paint


def shape_paints(shape: dict) -> list:
    """(path, paint) of the shape's fill and stroke, in drawing order."""
    mode = BLEND[shape.get("blend", "normal")]
    out = []
    if shape.get("fill") is not None:
        paint = set_paint(skia.Paint(AntiAlias=True, Style=skia.Paint.kFill_Style), shape["fill"])
        paint.setBlendMode(mode)
        out.append((skia_scene.shape_path(shape), paint))
    if shape.get("stroke") is not None:
        paint = set_paint(skia_scene.stroke_paint({**shape, "stroke": "#000"}), shape["stroke"])
        paint.setBlendMode(mode)
        out.append((skia_scene.shape_path(shape), paint))
    return out


def clip_path(clip: dict) -> skia.Path:
    path = skia_scene.shape_path(clip)
    if "transform" in clip:
        path.transform(skia_scene.skia_matrix(clip["transform"]))
    return path


def is_layer(group: dict) -> bool:
    return (group.get("opacity", 1) < 1 or group.get("blend", "normal") != "normal"
            or "mask" in group or group.get("isolate", False))


def draw_items(canvas: skia.Canvas, items: list) -> None:
    for item in items:
        canvas.save()
        if "transform" in item:
            canvas.concat(skia_scene.skia_matrix(item["transform"]))
        if "clip" in item:
            canvas.clipPath(clip_path(item["clip"]), skia.ClipOp.kIntersect,
                            bool(item["clip"].get("antialias", True)))
        if "group" in item:
            draw_group(canvas, item)
        else:
            for path, paint in shape_paints(item):
                canvas.drawPath(path, paint)
        canvas.restore()


def draw_group(canvas: skia.Canvas, group: dict) -> None:
    layer = is_layer(group)
    if layer:
        paint = skia.Paint()
        paint.setAlphaf(float(group.get("opacity", 1.0)))
        paint.setBlendMode(BLEND[group.get("blend", "normal")])
        canvas.saveLayer(None, paint)
    draw_items(canvas, group["group"])
    if "mask" in group:
        paint = skia.Paint()
        paint.setBlendMode(skia.BlendMode.kDstIn)
        if group["mask"].get("mode", "luminance") == "luminance":
            paint.setColorFilter(skia.LumaColorFilter.Make())
        canvas.saveLayer(None, paint)
        draw_items(canvas, group["mask"]["shapes"])
        canvas.restore()
    if layer:
        canvas.restore()


def render_scene(sc: dict) -> np.ndarray:
    """The scene drawn by Skia, straight RGBA8 (height, width, 4)."""
    surface = skia.Surface(int(sc["width"]), int(sc["height"]))
    canvas = surface.getCanvas()
    background = sc.get("background")
    canvas.clear(skia.Color4f(0, 0, 0, 0) if background is None
                 else skia_scene.skia_color(background))
    draw_items(canvas, sc["shapes"])
    return skia_scene.read_straight_rgba(surface)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cases", nargs="*", help="case names (default: all)")
    args = ap.parse_args(argv)
    files = layout.named_paths(args.cases, ("paint",))
    for f in files:
        sc = json.loads(f.read_text())
        g.save_png(render_scene(sc), f.with_suffix(".png"), sc, f"skia-python {skia.__version__}")
        from goldens import paint_oracle
        g.save_png(skia_scene.straight_rgba8(paint_oracle.render_exact_cached(f.stem, sc)),
                   f.with_name(f.stem + ".exact.png"), sc,
                   f"goldens/paint_oracle.py (shapely {paint_oracle.oracle.shapely.__version__}, "
                   f"FLAT_TOL {paint_oracle.fill_oracle.FLAT_TOL})")
    print(f"skia-python {skia.__version__}: {len(files)} paint goldens in {layout.CASES_DIR / 'paint'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
