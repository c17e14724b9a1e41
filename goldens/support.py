"""Golden comparison: bezraster's render of a scene against Skia's reference PNG.

Used by tests/test_goldens.py and goldens/measure.py (which measured the
figures the bounds below come from; tables in goldens/README.md).

Three references per case, all beside the scene in goldens/cases/<kind>/ (layout.py):

- <name>.png: Skia's render (goldens/generate.py), the golden.
- <name>.exact.png: exact area coverage (goldens/fill_oracle.py, shapely).
- <name>.accumulated.png (only where it differs from exact): the ideal area
  accumulator, i.e. bezraster's model of coverage computed exactly.

Why not just a tolerance on |bezraster - Skia|
----------------------------------------------
Skia is not exact. Measured against the exact image, Skia is off by up to
79/255 on a plain circle (arc_circle_svg; drawn as a 4000-gon instead of
conics its error is 21, so most of it is Skia's curve edge stepping), by up
to 28 on plain polygons (its analytic AA), misses sub-quarter-pixel
near-horizontal slivers entirely (sliver_near_horizontal, 45/255: its AA
snaps edge ends to 1/4 px in y) and is off by up to 198/255 where many edges
cross in a pixel row (the spirograph, random polygon and spline cases).
bezraster is within 5/255 of exact on every pixel where no edges cross. A fixed tolerance on |bezraster - Skia| loose
enough to pass Skia's own errors (edge max ~80, edge mean up to 9) overlaps
the figures of real bugs (a half-pixel shift of a translucent shape: edge max
83, edge mean 6), so it cannot tell them apart; measured in goldens/README.md.

The metric
----------
All values are premultiplied RGBA in 1/255 units (straight color is
ill-conditioned where alpha is small: at alpha 1/255 one coverage step flips a
channel between 0 and 255; premultiplied values are what blending uses).
Per pixel and channel::

    skia_error = |skia - exact|                      # Skia's own error, measured
    excess     = max(0, |bezraster - skia| - skia_error)
    excess     = min(excess, |bezraster - accumulated|)

`excess` is how much further bezraster is from Skia than Skia is from the
truth: bezraster may differ from Skia by Skia's own error, no more. Where
Skia is right it is |bezraster - skia| itself; by the triangle inequality it
never exceeds |bezraster - exact|. The second line accepts the ideal
accumulator's value in the few pixels where the accumulation model itself
departs from the truth (edges crossing or coinciding inside a pixel, a design
property that goldens/README.md measures and reports per case), so those
pixels are still held to the model instead of being skipped
(test_golden_without_model_allowance runs the strict form and lists the cases
where the model shows as strict xfails). A pixel's excess is the largest over
its channels.

Checks (bounds in `Tolerance`, derived in goldens/README.md):
- excess_max: no pixel beyond it. Measured over every case, bezraster's
  excess is at most 4 where no edges cross or coincide, 6 on the 300-cubic
  evenodd spline, 8 and 9 on the circle wound twice (rule_circle_wound_twice_*:
  doubled winding doubles bezraster's own sub-pixel flattening error). The
  312 wrong renders that change the picture score 13 or more (the smallest:
  alpha x 0.9 on opaque shapes; shifts >= 22). Bound 10: the largest legit
  figure plus one 8-bit step for the rounding of the stored exact image.
- excess_mean over all pixels: catches a widespread small error that stays
  under excess_max everywhere. Measured legit means are at most 0.25
  (many_random_spline_300_evenodd); bound 0.5.

Strokes (stroke_* cases, goldens/measure_strokes.py) use the same metric and
bounds, without the accumulator allowance (their `accumulated` is `exact`:
the outline is bezraster's own). Measured: an ideal outline through the fill
rasterizer scores excess max <= 2; bezraster's stroker where its outline is
right and free of overlaps at the edge, <= 10; the 244 wrong stroke renders
(WRONG_STROKE, each drawn by Skia and by bezraster) score >= 12.
"""

from __future__ import annotations

import copy
import hashlib
import json
import os
import re
import subprocess
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from PIL import Image

from goldens import layout

REPO = Path(__file__).resolve().parent.parent
FAILURES_DIR = REPO / "golden-failures"


# --- cases and references ------------------------------------------------------------

def case_names() -> list[str]:
    return [f.stem for f in layout.case_paths()]


case_kind = layout.kind


def load_scene(name: str) -> dict:
    return json.loads(layout.case_file(name).read_text())


def scene_sha1(scene: dict) -> str:
    """Same digest as goldens/generate.py writes into each reference PNG."""
    return hashlib.sha1(json.dumps(scene, sort_keys=True).encode()).hexdigest()


class StaleReference(Exception):
    pass


def load_reference(name: str, which: str = "", required: bool = True) -> np.ndarray | None:
    """A reference PNG (which: "" Skia, "exact", "accumulated") as straight RGBA8.

    Refuses a PNG whose recorded scene digest is not the scene's: a reference
    older than its scene must be regenerated, not trusted.
    """
    f = layout.case_file(name, f".{which}.png" if which else ".png")
    if not f.exists():
        if required:
            raise StaleReference(f"{f.name} is missing: run python -m goldens.generate "
                                 f"{'--exact ' if which else ''}{name}")
        return None
    with Image.open(f) as im:
        recorded = im.text.get("scene-sha1")
        rgba = np.asarray(im.convert("RGBA")).copy()
    if recorded != scene_sha1(load_scene(name)):
        raise StaleReference(f"{f.name} was drawn from another version of {name}.json: run "
                             f"python -m goldens.generate {'--exact ' if which else ''}{name}")
    return rgba


def load_expected(name: str) -> np.ndarray:
    return load_reference(name)


@dataclass(frozen=True)
class References:
    skia: np.ndarray
    exact: np.ndarray
    accumulated: np.ndarray


def load_references(name: str) -> References:
    exact = load_reference(name, "exact")
    accumulated = load_reference(name, "accumulated", required=False)
    return References(load_reference(name), exact, exact if accumulated is None else accumulated)


def render_actual(scene) -> np.ndarray:
    """bezraster's straight RGBA8 render of a scene (dict or .json path)."""
    import bezraster as br
    return br.render(scene).to_array()


def regenerate(names: list[str] | None = None) -> None:
    """Redraw the Skia references, and the exact ones where missing or stale
    (python -m goldens.generate --exact-stale, in a fresh process)."""
    subprocess.run([sys.executable, "-m", "goldens.generate", "--exact-stale", *(names or [])],
                   check=True, cwd=REPO)


def add_options(parser) -> None:
    """The --regen-goldens option; a conftest.py enables it with
    ``from goldens.support import add_options as pytest_addoption``
    (or by calling it from its own pytest_addoption)."""
    parser.addoption("--regen-goldens", action="store_true", default=False,
                     help="redraw goldens/cases/<kind>/*.png with skia-python before comparing")


def regen_requested(config) -> bool:
    """--regen-goldens (when a conftest registers it) or BEZRASTER_REGEN_GOLDENS=1."""
    return bool(config.getoption("--regen-goldens", default=False)) or \
        os.environ.get("BEZRASTER_REGEN_GOLDENS", "") not in ("", "0")


# --- metric ------------------------------------------------------------------------------

def premultiply(rgba: np.ndarray) -> np.ndarray:
    """Straight RGBA8 to premultiplied int64 0..255: round(c * a / 255), which undoes
    Skia's (and Canvas.to_array's) unpremultiply exactly."""
    rgba = rgba.astype(np.int64)
    alpha = rgba[..., 3:]
    return np.concatenate([(rgba[..., :3] * alpha + 127) // 255, alpha], axis=-1)


def pixel_diff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per pixel: largest premultiplied channel difference, (H, W) int."""
    return np.abs(premultiply(a) - premultiply(b)).max(axis=-1)


def excess(refs: References, actual: np.ndarray, model_allowance: bool = True) -> np.ndarray:
    """Per pixel: how much further bezraster is from Skia than Skia is from the truth
    (or, with model_allowance, where the accumulation model departs from the truth,
    how far bezraster is from the model)."""
    skia, exact, acc, br = (premultiply(x) for x in (refs.skia, refs.exact, refs.accumulated, actual))
    beyond_skia = np.maximum(np.abs(br - skia) - np.abs(skia - exact), 0)
    if model_allowance:
        beyond_skia = np.minimum(beyond_skia, np.abs(br - acc))
    return beyond_skia.max(axis=-1)


@dataclass(frozen=True)
class Metrics:
    excess_max: int
    excess_mean: float
    diff_max: int          # |bezraster - Skia|, for the record
    diff_mean: float


def measure(refs: References, actual: np.ndarray, model_allowance: bool = True) -> Metrics:
    if refs.skia.shape != actual.shape:
        raise ValueError(f"image shapes differ: expected {refs.skia.shape}, actual {actual.shape}")
    ex = excess(refs, actual, model_allowance)
    diff = pixel_diff(refs.skia, actual)
    return Metrics(int(ex.max()), float(ex.mean()), int(diff.max()), float(diff.mean()))


@dataclass(frozen=True)
class Tolerance:
    excess_max: int
    excess_mean: float


#: From goldens/measure.py over every case; derivation in goldens/README.md.
TOLERANCE = Tolerance(excess_max=10, excess_mean=0.5)


def violations(m: Metrics, tol: Tolerance = TOLERANCE) -> list[str]:
    """The checks `m` fails, as readable strings (empty: it passes)."""
    return [f"{key} = {getattr(m, key):.4g} > {bound}"
            for key, bound in asdict(tol).items() if getattr(m, key) > bound]


# --- deliberately wrong scenes (each must be rejected) ---------------------------------

def shifted(scene: dict, dx: float, dy: float) -> dict:
    """Every shape translated by (dx, dy) device pixels."""
    out = copy.deepcopy(scene)
    for shape in out["shapes"]:
        a, b, c, d, e, f = shape.get("transform", [1, 0, 0, 1, 0, 0])
        shape["transform"] = [a, b, c, d, e + dx, f + dy]
    return out


def other_fill_rule(scene: dict) -> dict:
    out = copy.deepcopy(scene)
    for shape in out["shapes"]:
        shape["fill_rule"] = "nonzero" if shape.get("fill_rule") == "evenodd" else "evenodd"
    return out


def without_last_contour(scene: dict) -> dict | None:
    """The scene with the last subpath (from its last absolute M) of its first
    multi-contour `path` shape removed; None if there is no such shape."""
    out = copy.deepcopy(scene)
    for shape in out["shapes"]:
        if "path" in shape:
            parts = [p for p in re.split(r"(?=M)", shape["path"]) if p.strip()]
            if len(parts) > 1:
                shape["path"] = "".join(parts[:-1])
                return out
    return None


def alpha_scaled(scene: dict, factor: float) -> dict:
    """Every fill's alpha multiplied by `factor` (colors rewritten as float tuples)."""
    from bezraster.color import parse_color
    out = copy.deepcopy(scene)
    for shape in out["shapes"]:
        if shape.get("fill") is not None:
            r, g, b, a = parse_color(shape["fill"])
            shape["fill"] = [r, g, b, a * factor]
    return out


WRONG = {
    "shift x 0.5": lambda s: shifted(s, 0.5, 0.0),
    "shift y 0.5": lambda s: shifted(s, 0.0, 0.5),
    "shift 0.5,0.5": lambda s: shifted(s, 0.5, 0.5),
    "fill rule": other_fill_rule,
    "drop contour": without_last_contour,
    "alpha x0.9": lambda s: alpha_scaled(s, 0.9),
}


# --- deliberately wrong strokes -----------------------------------------------------------

def _restroked(scene: dict, change) -> dict | None:
    """The scene with change(shape) applied to every stroked shape (change returns
    whether it changed anything); None when nothing changed."""
    out = copy.deepcopy(scene)
    changed = [change(s) for s in out["shapes"] if s.get("stroke") is not None]
    return out if any(changed) else None


def _device_scale(shape: dict) -> float:
    a, b, c, d, _, _ = shape.get("transform", [1, 0, 0, 1, 0, 0])
    return abs(a * d - b * c) ** 0.5


def wider_stroke(scene: dict, factor: float = 1.1) -> dict | None:
    def change(shape):
        w = shape.get("stroke_width", 1.0)
        shape["stroke_width"] = w * factor
        return w > 0
    return _restroked(scene, change)


OTHER_JOIN = {"miter": "round", "round": "bevel", "bevel": "miter"}


def other_join(scene: dict) -> dict:
    def change(shape):
        shape["line_join"] = OTHER_JOIN[shape.get("line_join", "miter")]
        return True
    return _restroked(scene, change)


def without_caps(scene: dict) -> dict | None:
    """Round and square caps dropped (butt): the missing cap."""
    def change(shape):
        capped = shape.get("line_cap", "butt") != "butt"
        shape["line_cap"] = "butt"
        return capped
    return _restroked(scene, change)


def dash_shifted(scene: dict, pixels: float = 1.0) -> dict | None:
    """Every dash pattern moved along its path by `pixels` device pixels."""
    def change(shape):
        if not shape.get("dash"):
            return False
        shape["dash_offset"] = shape.get("dash_offset", 0) + pixels / _device_scale(shape)
        return True
    return _restroked(scene, change)


def miter_unlimited(scene: dict) -> dict | None:
    """Miter joins that ignore the miter limit (never bevelled)."""
    def change(shape):
        if shape.get("line_join", "miter") != "miter":
            return False
        shape["miter_limit"] = 1e6
        return True
    return _restroked(scene, change)


WRONG_STROKE = {
    "width x1.1": wider_stroke,
    "shift x 0.5": lambda s: shifted(s, 0.5, 0.0),
    "shift y 0.5": lambda s: shifted(s, 0.0, 0.5),
    "other join": other_join,
    "no caps": without_caps,
    "dash +1px": dash_shifted,
    "miter limit ignored": miter_unlimited,
}


def render_skia(scene: dict) -> np.ndarray:
    """Skia's straight RGBA8 render of a scene, by goldens/generate.py (which never
    imports bezraster): how wrong strokes look when Skia itself draws them."""
    from goldens.skia_scene import render_scene
    return render_scene(scene)


# --- failure images ---------------------------------------------------------------------

def heat_map(diff: np.ndarray) -> np.ndarray:
    """Diff (0..255) to RGB8 on the compare sheets' scale (bezraster.compare.heat_colors:
    inferno on a log scale, 0 black), so that failure images read like the sheets."""
    from bezraster.compare import heat_colors
    return heat_colors(diff)


def _on_checkerboard(rgba: np.ndarray) -> np.ndarray:
    """Straight RGBA over a grey checkerboard (transparency stays visible), as RGB."""
    h, w, _ = rgba.shape
    yy, xx = np.mgrid[0:h, 0:w]
    board = np.where(((yy // 4 + xx // 4) % 2)[..., None] == 0, 204.0, 153.0)
    a = rgba[..., 3:] / 255.0
    return (rgba[..., :3] * a + board * (1 - a)).round().astype(np.uint8)


def failure_sheet(refs: References, actual: np.ndarray, title: str = "") -> Image.Image:
    """Skia | heat map of |bezraster - Skia| | heat map of the excess | bezraster,
    enlarged with nearest neighbour so that small cases are readable."""
    from PIL import ImageDraw
    h, w, _ = actual.shape
    panels = [("Skia (expected)", _on_checkerboard(refs.skia)),
              ("|bezraster - Skia|", heat_map(pixel_diff(refs.skia, actual))),
              ("excess over Skia's own error", heat_map(excess(refs, actual))),
              ("bezraster (actual)", _on_checkerboard(actual))]
    scale = max(1, min(8, 256 // h, 1600 // (4 * w)))
    gap, head = 6, 30
    sheet = Image.new("RGB", (4 * w * scale + 3 * gap, h * scale + head), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    draw.text((2, 1), title, fill=(0, 0, 0))
    for i, (label, panel) in enumerate(panels):
        x = i * (w * scale + gap)
        sheet.paste(Image.fromarray(panel, "RGB").resize((w * scale, h * scale), Image.NEAREST),
                    (x, head))
        draw.text((x + 2, 15), label, fill=(0, 0, 0))
    return sheet


def write_failure_sheet(name: str, refs: References, actual: np.ndarray, title: str = "") -> Path:
    FAILURES_DIR.mkdir(exist_ok=True)
    out = FAILURES_DIR / f"{name}.png"
    failure_sheet(refs, actual, title or name).save(out)
    return out


def edge_mask(premul: np.ndarray) -> np.ndarray:
    """True where the image is not constant over the pixel's 3x3 neighbourhood."""
    h, w, _ = premul.shape
    padded = np.pad(premul, ((1, 1), (1, 1), (0, 0)), mode="edge")
    edge = np.zeros((h, w), dtype=bool)
    for dy in range(3):
        for dx in range(3):
            edge |= (padded[dy:dy + h, dx:dx + w] != premul).any(axis=-1)
    return edge
