"""Paint goldens: bezraster's render of goldens/cases/paint/*.json against Skia's.

Used by tests/test_paint_goldens.py and goldens/measure_paint.py (which
measured the bounds below; tables in goldens/README.md, "Paint").

References beside each scene (goldens/generate_paint.py): <name>.png, Skia's
render, and <name>.edges.png, the pixels at a geometry edge (every fill,
stroke, clip and mask shape of the scene drawn alone by Skia; a pixel whose
3x3 neighbourhood of coverage is not constant).

The fill goldens hold bezraster to Skia's own error against exact area
coverage (golden_support.py). Paint adds no geometry of its own: its cases
check shading (gradient colour, every spread), blending arithmetic, and how
clip, mask and layer coverage combine, so the metric separates the two:

- interior_max: the largest |bezraster - Skia| (premultiplied channel,
  1/255) away from edges, where no anti-aliasing is involved and both
  renderers compute the same colour from the same inputs. "Away from
  edges": not an edge pixel, nor next to one, nor next to a jump of more
  than JUMP in Skia's own image (a hard stop, a repeat seam, where one
  pixel's position decides the colour).
- edge_mean: the mean |bezraster - Skia| over edge pixels, where the two
  anti-aliasing methods legitimately differ (Skia is off the exact area by
  up to 80/255 at single pixels, goldens/README.md) but only by a few
  levels on average; a clip or mask moved by half a pixel moves every edge
  pixel by about half its contrast.
- psnr over all pixels and channels: the summary figure (issue target:
  worst >= 34 dB).
"""

from __future__ import annotations

import copy
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image

import golden_support as gs

CASES_DIR = gs.REPO / "goldens" / "cases" / "paint"
GENERATOR = gs.REPO / "goldens" / "generate_paint.py"

#: A step in Skia's image larger than this (1/255, premultiplied channel,
#: between 4-neighbours) is a discontinuity of the paint itself.
JUMP = 24


@dataclass(frozen=True)
class Tolerance:
    interior_max: int = 3
    edge_mean: float = 12.0
    psnr: float = 34.0


TOLERANCE = Tolerance()


def case_names() -> list[str]:
    return sorted(p.stem for p in CASES_DIR.glob("*.json"))


def load_scene(name: str) -> dict:
    return json.loads((CASES_DIR / f"{name}.json").read_text())


def load_reference(name: str, which: str = "") -> np.ndarray:
    """<name>.png (Skia) or <name>.edges.png, refused when missing or stale."""
    f = CASES_DIR / (f"{name}.{which}.png" if which else f"{name}.png")
    if not f.exists():
        raise gs.StaleReference(f"{f.name} is missing: run python goldens/generate_paint.py {name}")
    with Image.open(f) as im:
        recorded = im.text.get("scene-sha1")
        rgba = np.asarray(im.convert("RGBA")).copy()
    if recorded != gs.scene_sha1(load_scene(name)):
        raise gs.StaleReference(f"{f.name} was drawn from another version of {name}.json: "
                                f"run python goldens/generate_paint.py {name}")
    return rgba


def _dilate(mask: np.ndarray) -> np.ndarray:
    padded = np.pad(mask, 1)
    out = np.zeros_like(mask)
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            out |= padded[dy:dy + mask.shape[0], dx:dx + mask.shape[1]]
    return out


def regions(golden: np.ndarray, edges_png: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(edge pixels, interior pixels) of a case."""
    edges = edges_png[..., 0] > 127
    skia = gs.premultiply(golden)
    jumps = np.zeros(edges.shape, dtype=bool)
    dx = np.abs(np.diff(skia, axis=1)).max(axis=-1) > JUMP
    dy = np.abs(np.diff(skia, axis=0)).max(axis=-1) > JUMP
    jumps[:, 1:] |= dx
    jumps[:, :-1] |= dx
    jumps[1:, :] |= dy
    jumps[:-1, :] |= dy
    return edges, ~_dilate(edges | jumps)


@dataclass(frozen=True)
class Measure:
    interior_max: int
    edge_mean: float
    psnr: float
    interior_pixels: int
    edge_pixels: int


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    mse = float(((gs.premultiply(a) - gs.premultiply(b)) ** 2).mean())
    return math.inf if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse)


def measure(golden: np.ndarray, edges_png: np.ndarray, actual: np.ndarray) -> Measure:
    edges, interior = regions(golden, edges_png)
    diff = gs.pixel_diff(golden, actual)
    return Measure(int(diff[interior].max(initial=0)),
                   float(diff[edges].mean()) if edges.any() else 0.0,
                   psnr(golden, actual), int(interior.sum()), int(edges.sum()))


def violations(m: Measure, tol: Tolerance = TOLERANCE) -> list[str]:
    bad = []
    if m.interior_max > tol.interior_max:
        bad.append(f"interior max {m.interior_max} > {tol.interior_max}")
    if m.edge_mean > tol.edge_mean:
        bad.append(f"edge mean {m.edge_mean:.2f} > {tol.edge_mean}")
    if m.psnr < tol.psnr:
        bad.append(f"PSNR {m.psnr:.1f} dB < {tol.psnr}")
    return bad


def render_actual(scene: dict) -> np.ndarray:
    import bezraster as br
    return br.render(scene).to_array()


def compare(name: str, scene: dict | None = None) -> tuple[Measure, list[str], np.ndarray]:
    """(measure, violations, bezraster's image) of a case, or of ``scene``
    (a changed version of it) against the case's references."""
    actual = render_actual(load_scene(name) if scene is None else scene)
    m = measure(load_reference(name), load_reference(name, "edges"), actual)
    return m, violations(m), actual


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
