"""Paint goldens: gradients, clips, layers, masks and blend modes against Skia.

Every scene in goldens/cases/paint/ rendered by bezraster is compared with
Skia's reference beside it, by the fill goldens' metric (bezraster may
differ from Skia by Skia's own error against the exact image, no more;
goldens/paint_support.py has the bounds, goldens/README.md the
measurement). A failure writes golden-failures/<name>.png.

The second half renders deliberately wrong pictures (the other spread
method, the other blend mode, a clip or a mask half a pixel off, an evenodd
clip drawn nonzero, the focal point moved, the opacity 10% low, the mask
mode swapped), drawn by bezraster and by Skia, and checks that each is
rejected: the comparison can fail.
"""

from __future__ import annotations

import numpy as np
import pytest

from goldens import layout
from goldens import support as gs
from goldens import paint_support as ps

CASES = ps.case_names()


def _walk(items):
    for item in items:
        yield item
        yield from _walk(item.get("group", []))
        yield from _walk(item.get("mask", {}).get("shapes", []))


def _items():
    return [it for n in CASES for it in _walk(ps.load_scene(n)["shapes"])]


def _gradients():
    return [it[k] for it in _items() for k in ("fill", "stroke") if isinstance(it.get(k), dict)]


def test_the_cases_cover_every_paint():
    grads = _gradients()
    for kind in ("linear", "radial"):
        assert {g.get("spread", "pad") for g in grads if g["type"] == kind} == \
            {"pad", "reflect", "repeat"}
    radial = [g for g in grads if g["type"] == "radial"]
    assert any("focal" in g and g.get("focal_radius", 0) == 0 for g in radial)  # a focal point
    assert any(g.get("focal_radius", 0) > 0 for g in radial)                     # a focal circle
    assert any("transform" in g for g in grads)
    assert any(len({o for o, _ in g["stops"]}) < len(g["stops"]) for g in grads)  # hard stops
    items = _items()
    blends = {it.get("blend") for it in items if "group" not in it}
    group_blends = {it.get("blend") for it in items if "group" in it}
    modes = set(gs_modes())
    assert modes <= blends and modes <= group_blends
    clips = [it["clip"] for it in items if "clip" in it]
    assert {c.get("fill_rule", "nonzero") for c in clips} == {"nonzero", "evenodd"}
    assert any(not c.get("antialias", True) for c in clips)
    nested = [it for it in items if "group" in it and "clip" in it
              and any("clip" in child for child in _walk(it["group"]))]
    assert {c["clip"].get("fill_rule", "nonzero") for n in nested
            for c in _walk(n["group"]) if "clip" in c} == {"nonzero", "evenodd"}
    masks = [it["mask"] for it in items if "mask" in it]
    assert {m.get("mode", "luminance") for m in masks} == {"luminance", "alpha"}
    assert any(it.get("opacity", 1) < 1 for it in items if "group" in it)


def gs_modes():
    import bezraster as br
    return br.BLEND_MODES


@pytest.mark.parametrize("name", CASES)
def test_paint_golden(name):
    m, bad, refs, actual = ps.compare(name)
    if bad:
        sheet = gs.write_failure_sheet(name, refs, actual,
                                       f"{name}: {'; '.join(bad)} (|bezraster - Skia| max "
                                       f"{m.diff_max}, mean {m.diff_mean:.2f})")
        pytest.fail(f"{name} differs from Skia beyond Skia's own error: {'; '.join(bad)}; "
                    f"see {sheet}", pytrace=False)


@pytest.mark.parametrize("name", CASES)
def test_paint_psnr_meets_the_target(name):
    refs = ps.load_references(name)
    value = ps.psnr(refs.skia, ps.render_actual(ps.load_scene(name)))
    assert value >= ps.PSNR_TARGET, f"{name}: PSNR {value:.1f} dB against Skia"


@pytest.mark.parametrize("name", CASES)
def test_exact_reference_agrees_with_skia_away_from_edges(name):
    """Guards the exact references the metric leans on (a blank, shifted or
    stale one would hand out large allowances): away from steps in Skia's
    image (no 4-neighbour more than 24 away within the 3x3 neighbourhood:
    no edge, hard stop or seam), the closed-form shading and compositing
    agree with Skia's to a few 8-bit steps. Measured: at most 7 (color-dodge,
    whose division magnifies the 8-bit rounding of its inputs), over at
    least 42% of every image."""
    refs = ps.load_references(name)
    skia, exact = gs.premultiply(refs.skia), gs.premultiply(refs.exact)
    step = np.zeros(skia.shape[:2], dtype=bool)
    across = np.abs(np.diff(skia, axis=1)).max(axis=-1) > 24
    down = np.abs(np.diff(skia, axis=0)).max(axis=-1) > 24
    step[:, 1:] |= across
    step[:, :-1] |= across
    step[1:] |= down
    step[:-1] |= down
    smooth = ~ps.dilate(step)
    assert smooth.mean() > 0.4, f"{name}: too little smooth area to check"
    worst = np.abs(skia - exact).max(axis=-1)[smooth].max()
    assert worst <= 8, f"{name}: exact reference and Skia disagree by {worst}/255"


# (case, kind of wrong render): each kind, on cases where goldens/measure_paint.py
# finds the wrong picture's own exact image more than the bound away from the case's.
WRONG_PAINTS = [
    ("paint_linear_pad", "other spread"),
    ("paint_linear_reflect", "other spread"),
    ("paint_radial_repeat", "other spread"),
    ("paint_radial_focal_outside", "other spread"),
    ("paint_mask_luminance", "other spread"),
    ("paint_blend_multiply", "other blend mode"),
    ("paint_blend_soft-light", "other blend mode"),
    ("paint_blend_hue", "other blend mode"),
    ("paint_blend_exclusion", "other blend mode"),
    ("paint_clip_circle", "clip shifted 0.5,0"),
    ("paint_clip_nested_nonzero", "clip shifted 0.5,0.5"),
    ("paint_clip_aliased", "clip shifted 0.5,0"),
    ("paint_layer_clipped", "clip shifted 0.5,0"),
    ("paint_clip_nested_evenodd", "clip evenodd as nonzero"),
    ("paint_radial_focal", "focal moved 2 px"),
    ("paint_layer_opacity", "opacity x 0.9"),
    ("paint_blend_soft-light", "opacity x 0.9"),
    ("paint_mask_alpha", "mask mode swapped"),
    ("paint_mask_shapes", "mask shifted 0.5,0.5"),
]
_IDS = [f"{n}-{w}" for n, w in WRONG_PAINTS]


def _wrong(name, kind):
    scene = ps.WRONG[kind](ps.load_scene(name))
    assert scene is not None, f"{name} has nothing for {kind!r} to change"
    return scene


@pytest.mark.parametrize("name,kind", WRONG_PAINTS, ids=_IDS)
def test_wrong_paint_drawn_by_bezraster_is_rejected(name, kind):
    m, bad, _, _ = ps.compare(name, _wrong(name, kind))
    assert bad, f"bezraster's {kind} render of {name} passed: {m}"


@pytest.mark.parametrize("name,kind", WRONG_PAINTS, ids=_IDS)
def test_wrong_paint_drawn_by_skia_is_rejected(name, kind):
    m = gs.measure(ps.load_references(name), ps.render_skia(_wrong(name, kind)),
                   model_allowance=False)
    assert gs.violations(m, ps.TOLERANCE), f"Skia's {kind} render of {name} passed: {m}"


def test_stale_paint_reference_is_refused(tmp_path, monkeypatch):
    name = "paint_clip_circle"
    copy = tmp_path / layout.kind(name)
    copy.mkdir()
    (copy / f"{name}.json").write_text(layout.case_file(name).read_text().replace("36.2", "36.3"))
    for suffix in (".png", ".exact.png"):
        (copy / f"{name}{suffix}").write_bytes(layout.case_file(name, suffix).read_bytes())
    monkeypatch.setattr(layout, "CASES_DIR", tmp_path)
    with pytest.raises(gs.StaleReference):
        ps.load_references(name)
