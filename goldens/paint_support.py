"""Paint goldens: bezraster's render of goldens/cases/paint/*.json against Skia's.

Used by tests/test_paint_goldens.py and goldens/measure_paint.py (which
measured the bounds below; tables in goldens/README.md, "Paint goldens").

References beside each scene (goldens/generate_paint.py): <name>.png, Skia's
render, and <name>.exact.png, the ideal image (goldens/paint_oracle.py:
exact area coverage of every fill, stroke and clip, shading from the
definitions, float compositing with the W3C formulas).

The metric is the fill goldens' (goldens/support.py): per pixel and
premultiplied channel, the excess of |bezraster - Skia| over Skia's own
error |Skia - exact|, so that bezraster may differ from Skia where Skia is
off the ideal (its anti-aliasing at edges, its 8-bit rounding) and nowhere
else.  Bounds (TOLERANCE), from the measurement in goldens/README.md:

- excess_max <= 6: legit renders score at most 4 (one 8-bit step of
  rounding each in Skia, bezraster and the stored exact image, plus the
  occasional second step of a blend formula); every wrong render whose own
  ideal image differs from the case's by more than 6 scores 7 or more.
- excess_mean <= 0.3: 2.5 times the largest legit mean (0.12).

PSNR against Skia over all pixels is reported too (the issue's target is a
worst case of at least 34 dB; test_paint_goldens checks it).
"""

from __future__ import annotations

import copy
import json
import math

import numpy as np
from PIL import Image

from goldens import layout
from goldens import support as gs


TOLERANCE = gs.Tolerance(excess_max=6, excess_mean=0.3)
#: The issue's target for the worst case.
PSNR_TARGET = 34.0


def case_names() -> list[str]:
    return [f.stem for f in layout.case_paths(("paint",))]


def case_kind(name: str) -> str:
    """paint_<kind>_...: linear, radial, gradient, clip, layer, mask, blend."""
    return name.split("_")[1]


def load_scene(name: str) -> dict:
    return json.loads(layout.case_file(name).read_text())


def load_reference(name: str, which: str = "") -> np.ndarray:
    """<name>.png (Skia) or <name>.exact.png, refused when missing or stale."""
    f = layout.case_file(name, f".{which}.png" if which else ".png")
    if not f.exists():
        raise gs.StaleReference(f"{f.name} is missing: run python -m goldens.generate_paint {name}")
    with Image.open(f) as im:
        recorded = im.text.get("scene-sha1")
        rgba = np.asarray(im.convert("RGBA")).copy()
    if recorded != gs.scene_sha1(load_scene(name)):
        raise gs.StaleReference(f"{f.name} was drawn from another version of {name}.json: "
                                f"run python -m goldens.generate_paint {name}")
    return rgba


def load_references(name: str) -> gs.References:
    exact = load_reference(name, "exact")
    return gs.References(load_reference(name), exact, exact)


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    """Over all pixels and premultiplied channels, in dB."""
    mse = float(((gs.premultiply(a) - gs.premultiply(b)) ** 2).mean())
    return math.inf if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse)


def dilate(mask: np.ndarray) -> np.ndarray:
    """A boolean image grown by one pixel in each of the 8 directions."""
    h, w = mask.shape
    padded = np.pad(mask, 1)
    out = np.zeros_like(mask)
    for dy in range(3):
        for dx in range(3):
            out |= padded[dy:dy + h, dx:dx + w]
    return out


def render_actual(scene: dict) -> np.ndarray:
    import bezraster as br
    return br.render(scene).to_array()


def compare(name: str, scene: dict | None = None):
    """(metrics, violations, references, bezraster's image) of a case, or of
    ``scene`` (a changed version of it) against the case's references."""
    refs = load_references(name)
    actual = render_actual(load_scene(name) if scene is None else scene)
    m = gs.measure(refs, actual, model_allowance=False)
    return m, gs.violations(m, TOLERANCE), refs, actual


# --- wrong renders ----------------------------------------------------------------------
# Each takes a scene and returns a changed copy, or None when the change does
# not apply to it.  They stand for the bugs the checks must catch.

OTHER_SPREAD = {"pad": "repeat", "reflect": "pad", "repeat": "reflect"}
OTHER_BLEND = {"normal": "multiply", "multiply": "screen", "screen": "multiply",
               "overlay": "hard-light", "darken": "lighten", "lighten": "darken",
               "color-dodge": "color-burn", "color-burn": "color-dodge",
               "hard-light": "overlay", "soft-light": "overlay", "difference": "exclusion",
               "exclusion": "difference", "hue": "saturation", "saturation": "hue",
               "color": "luminosity", "luminosity": "color"}


def _walk(items):
    """Every item, nested groups and masks included."""
    for item in items:
        yield item
        if "group" in item:
            yield from _walk(item["group"])
        if "mask" in item:
            yield from _walk(item["mask"]["shapes"])


def _gradients(scene):
    for item in _walk(scene["shapes"]):
        for key in ("fill", "stroke"):
            if isinstance(item.get(key), dict):
                yield item[key]


def _changed(scene, change) -> dict | None:
    """A copy of ``scene`` with ``change(copy)`` applied, None if nothing changed."""
    out = copy.deepcopy(scene)
    return out if change(out) else None


def wrong_spread(scene):
    def change(sc):
        grads = [gr for gr in _gradients(sc)]
        for gr in grads:
            gr["spread"] = OTHER_SPREAD[gr.get("spread", "pad")]
        return bool(grads)
    return _changed(scene, change)


def wrong_blend(scene):
    def change(sc):
        items = [it for it in _walk(sc["shapes"]) if it.get("blend", "normal") != "normal"]
        for it in items:
            it["blend"] = OTHER_BLEND[it["blend"]]
        return bool(items)
    return _changed(scene, change)


def clip_shifted(scene, dx=0.5, dy=0.5):
    """Every clip moved by (dx, dy) in its own coordinates."""
    def change(sc):
        clips = [it["clip"] for it in _walk(sc["shapes"]) if "clip" in it]
        for clip in clips:
            a, b, c, d, e, f = clip.get("transform", [1, 0, 0, 1, 0, 0])
            clip["transform"] = [a, b, c, d, e + dx, f + dy]
        return bool(clips)
    return _changed(scene, change)


def clip_other_rule(scene):
    def change(sc):
        clips = [it["clip"] for it in _walk(sc["shapes"])
                 if "clip" in it and it["clip"].get("fill_rule", "nonzero") == "evenodd"]
        for clip in clips:
            clip["fill_rule"] = "nonzero"
        return bool(clips)
    return _changed(scene, change)


def focal_moved(scene, dx=2.0):
    def change(sc):
        grads = [gr for gr in _gradients(sc) if gr["type"] == "radial" and "focal" in gr]
        for gr in grads:
            gr["focal"] = [gr["focal"][0] + dx, gr["focal"][1]]
        return bool(grads)
    return _changed(scene, change)


def opacity_off(scene, factor=0.9):
    def change(sc):
        groups = [it for it in _walk(sc["shapes"]) if it.get("opacity", 1) < 1]
        for it in groups:
            it["opacity"] = round(it["opacity"] * factor, 4)
        return bool(groups)
    return _changed(scene, change)


def mask_other_mode(scene):
    def change(sc):
        masks = [it["mask"] for it in _walk(sc["shapes"]) if "mask" in it]
        for mask in masks:
            mask["mode"] = "alpha" if mask.get("mode", "luminance") == "luminance" else "luminance"
        return bool(masks)
    return _changed(scene, change)


def mask_shifted(scene, dx=0.5, dy=0.5):
    def change(sc):
        masks = [it["mask"] for it in _walk(sc["shapes"]) if "mask" in it]
        for mask in masks:
            mask["shapes"] = [{"group": mask["shapes"], "transform": [1, 0, 0, 1, dx, dy]}]
        return bool(masks)
    return _changed(scene, change)


WRONG = {
    "other spread": wrong_spread,
    "other blend mode": wrong_blend,
    "clip shifted 0.5,0.5": clip_shifted,
    "clip shifted 0.5,0": lambda sc: clip_shifted(sc, 0.5, 0.0),
    "clip evenodd as nonzero": clip_other_rule,
    "focal moved 2 px": focal_moved,
    "opacity x 0.9": opacity_off,
    "mask mode swapped": mask_other_mode,
    "mask shifted 0.5,0.5": mask_shifted,
}


def render_skia(scene: dict) -> np.ndarray:
    """Skia's straight RGBA8 render of a paint scene (goldens/generate_paint.py)."""
    from goldens.generate_paint import render_scene
    return render_scene(scene)
