"""Golden tests: every scene in goldens/cases/<kind>/ rendered by bezraster, compared with
Skia's reference image beside it (metric and bounds: goldens/support.py,
figures: goldens/README.md).

A failure writes golden-failures/<name>.png (Skia | |bezraster - Skia| |
excess over Skia's own error | bezraster) and names it in the message.

Regenerate the references first with BEZRASTER_REGEN_GOLDENS=1 (or
--regen-goldens, where a conftest registers it: goldens.support.add_options).

The second half renders deliberately wrong pictures (outline shifted half a
pixel, the other fill rule, a contour dropped, alpha x 0.9; for strokes the
width x 1.1, the other join, caps dropped, the dash moved by a pixel, the
miter limit ignored) and asserts that the same comparison rejects each of
them: the golden check can fail. Wrong strokes are drawn by Skia itself as
well as by bezraster, so the stroke goldens are shown to have teeth
independently of the stroker.

Stroke cases (stroke_*) are skipped only while bezraster.Canvas has no
`stroke` method.
"""

from __future__ import annotations

import numpy as np
import pytest

from goldens import layout
from goldens import support as gs

CASES = gs.case_names()
STROKE_CASES = [n for n in CASES if n.startswith("stroke_")]


@pytest.fixture(scope="module", autouse=True)
def regenerated(request):
    if gs.regen_requested(request.config):
        gs.regenerate()


def compare_or_explain(name: str, scene: dict, model_allowance: bool = True):
    """(metrics, failed checks, references, bezraster's image) for a scene against name's references."""
    refs = gs.load_references(name)
    actual = gs.render_actual(scene)
    m = gs.measure(refs, actual, model_allowance)
    return m, gs.violations(m), refs, actual


def test_there_are_enough_cases():
    assert len(CASES) >= 45
    assert len(STROKE_CASES) >= 40


def test_every_case_file_is_in_its_kinds_folder():
    """goldens/layout.py: a case's files sit in cases/<first word of its name>/, so that a
    name finds them; a stray file would be a case no test reads."""
    files = [f for f in layout.CASES_DIR.rglob("*") if f.is_file()]
    assert len(files) >= 3 * len(CASES)
    misplaced = [str(f.relative_to(layout.CASES_DIR)) for f in files
                 if f.parent.parent != layout.CASES_DIR
                 or layout.kind(f.name.split(".", 1)[0]) != f.parent.name]
    assert misplaced == []
    orphans = [f.name for f in files if not layout.case_file(f.name.split(".", 1)[0]).exists()]
    assert orphans == []


def test_stroke_cases_cover_every_rule():
    """Every join, cap and dash rule, and each hard regime, has a golden."""
    shapes = [s for n in STROKE_CASES for s in gs.load_scene(n)["shapes"] if s.get("stroke")]
    assert {s.get("line_join", "miter") for s in shapes} == {"miter", "round", "bevel"}
    assert {s.get("line_cap", "butt") for s in shapes} == {"butt", "round", "square"}
    dashed = [s for s in shapes if s.get("dash")]
    assert any(len(s["dash"]) % 2 for s in dashed)                       # odd arrays repeat
    assert any(s.get("dash_offset", 0) < 0 for s in dashed)              # negative offsets wrap
    assert any(s.get("dash_offset", 0) > sum(s["dash"]) * (1 + len(s["dash"]) % 2) for s in dashed)
    assert any(0 in s["dash"] for s in dashed)                           # zero-length dashes
    widths = [s.get("stroke_width", 1.0) for s in shapes]
    assert 0 in widths and any(0 < w < 1 for w in widths) and any(w >= 20 for w in widths)
    transforms = [s["transform"] for s in shapes if "transform" in s]
    assert any(abs(abs(t[0]) - abs(t[3])) > 0.1 or t[1] or t[2] for t in transforms)  # non-uniform
    assert any(not s["stroke"].startswith("#") or len(s["stroke"]) in (5, 9) for s in shapes)
    limits = {s["miter_limit"] for s in shapes if "miter_limit" in s}
    assert len(limits) >= 3


# Stroke cases bezraster still misses, measured (excess max), strict expected
# failures of both golden tests so that a fix, or a change, is noticed.
STROKE_KNOWN = {
    "stroke_cusp_near_and_loop": "35 in one pixel: Skia's own outline bulges up to 0.26 px "
                                 "beyond its cusp circle at the near-cusp (1.08 px^2 outside "
                                 "both the SVG definition and that circle, measured at "
                                 "resScale 1024), which the reference inherits; bezraster "
                                 "draws the definition and the circle",
}


def _known(names, table, why):
    return [pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=f"{why}: {table[n]}"))
            if n in table else n for n in names]


@pytest.mark.parametrize("name", _known(CASES, STROKE_KNOWN, "known stroke miss"))
def test_golden(name):
    m, bad, refs, actual = compare_or_explain(name, gs.load_scene(name))
    if bad:
        sheet = gs.write_failure_sheet(
            name, refs, actual,
            f"{name}: {'; '.join(bad)} (|bezraster - Skia| max {m.diff_max}, mean {m.diff_mean:.2f})")
        pytest.fail(f"{name} differs from Skia beyond Skia's own error: {'; '.join(bad)}; "
                    f"see {sheet}", pytrace=False)


# Cases where bezraster would be further from Skia than Skia is from the truth
# *because of its coverage model* (accumulated winding x area, the fill rule applied
# to the sum, wrong where edges cross or overlap inside a pixel). There are none:
# bezraster/kernels/exact.py resolves every such pixel, so every case passes the
# strict form too. (At a83a74f five did not: many_random_polygon_200_evenodd,
# degree_quartic_quintic, many_random_spline_300_evenodd / _nonzero and
# transform_skew_and_mirror, up to 244/255.)
MODEL_LIMITED: dict = {}


@pytest.mark.parametrize("name", _known(CASES, {**MODEL_LIMITED, **STROKE_KNOWN},
                                         "accumulation model or known stroke miss"))
def test_golden_without_model_allowance(name):
    """The strict form of test_golden: bezraster may differ from Skia by Skia's own
    error and no more, anywhere."""
    m, bad, _, _ = compare_or_explain(name, gs.load_scene(name), model_allowance=False)
    assert not bad, f"{name}: {'; '.join(bad)}"


# Where the stroke reference deliberately covers what Skia's stroke leaves out
# (goldens/stroke_oracle.py: the reference is Skia's outline united with the
# SVG-definition stroke): a disk (cx, cy, radius) per case, and why.
REFERENCE_BEYOND_SKIA = {
    "stroke_thick_small_circle_and_loop": ((48, 60, 9.0), "a circle of radius 6 stroked 28 "
                                           "wide covers its centre; Skia leaves a hole of radius 8"),
}


@pytest.mark.parametrize("name", CASES)
def test_exact_reference_agrees_with_skia_where_both_are_flat(name):
    """Guards the exact references the metric leans on: a blank, shifted or stale
    exact image would hand out large allowances. Away from edges (both images
    constant over 3x3) Skia and the exact image must show the same color, and
    most of Skia's flat pixels must be flat in the exact image too. Inside a
    REFERENCE_BEYOND_SKIA disk, Skia must show the background and the
    reference the stroke: the departure is the documented one and no other."""
    refs = gs.load_references(name)
    skia, exact = gs.premultiply(refs.skia), gs.premultiply(refs.exact)
    flat_skia, flat_exact = ~gs.edge_mask(skia), ~gs.edge_mask(exact)
    both = flat_skia & flat_exact
    assert both.sum() >= 0.5 * flat_skia.sum(), "exact reference has few flat pixels"
    if name in REFERENCE_BEYOND_SKIA:
        (cx, cy, r), why = REFERENCE_BEYOND_SKIA[name]
        yy, xx = np.mgrid[0:skia.shape[0], 0:skia.shape[1]]
        disk = (xx + 0.5 - cx) ** 2 + (yy + 0.5 - cy) ** 2 <= r * r
        inner = disk & both
        assert inner.sum() > 50, why
        assert (skia[inner] == skia[0, 0]).all(), f"Skia is not background inside the disk: {why}"
        assert (np.abs(exact[inner] - exact[int(cy), int(cx + r + 3)]) <= 1).all(), why
        both &= ~disk
    worst = np.abs(skia - exact).max(axis=-1)[both].max(initial=0)
    assert worst <= 1, f"exact reference and Skia disagree by {worst}/255 away from edges"


# --- the comparison must reject wrong renders -------------------------------------------

WRONG_RENDERS = [
    # (case, kind of wrong render): a spread of shapes, colors and backgrounds
    ("lines_star5", "shift x 0.5"),
    ("arc_circle_svg", "shift y 0.5"),
    ("glyph_sans_12px", "shift x 0.5"),
    ("glyph_serif_24px_on_transparent", "shift 0.5,0.5"),
    ("alpha_twelve_overlaps", "shift x 0.5"),        # low-contrast translucent edges
    ("sliver_subpixel_triangles", "shift x 0.5"),
    ("many_random_spline_300_nonzero", "shift y 0.5"),
    ("rule_pentagram_nonzero", "fill rule"),
    ("cubic_loop_evenodd", "shift 0.5,0.5"),
    ("hole_same_orientation_evenodd", "fill rule"),
    ("hole_nested_same_evenodd", "fill rule"),
    ("many_spirograph_evenodd", "fill rule"),
    ("hole_opposite_orientation_nonzero", "drop contour"),
    ("hole_nested_alternating_nonzero", "drop contour"),
    ("glyph_sans_64px", "drop contour"),
    ("alpha_three_circles", "alpha x0.9"),
    ("alpha_on_transparent", "alpha x0.9"),
    ("color_every_notation", "alpha x0.9"),
]


@pytest.mark.parametrize("name,wrong", WRONG_RENDERS, ids=[f"{n}-{w}" for n, w in WRONG_RENDERS])
def test_wrong_render_is_rejected(name, wrong):
    scene = gs.WRONG[wrong](gs.load_scene(name))
    assert scene is not None, f"{name} has nothing for {wrong!r} to change"
    m, bad, _, _ = compare_or_explain(name, scene)
    assert bad, f"{wrong} render of {name} passed the golden comparison: {m}"


# Wrong strokes: (case, kind of wrong render), a spread over joins, caps, dashes,
# thin and thick pens, curves and lines.
WRONG_STROKES = [
    ("stroke_join_miter_polyline", "width x1.1"),
    ("stroke_cap_all_on_curves", "width x1.1"),
    ("stroke_thin_below_1px", "width x1.1"),           # a hairline's alpha, 10% up
    ("stroke_closed_circles", "shift x 0.5"),
    ("stroke_glyph_thin_outline", "shift y 0.5"),
    ("stroke_dash_across_curves", "shift y 0.5"),
    ("stroke_join_miter_polyline", "other join"),
    ("stroke_join_round_curves", "other join"),
    ("stroke_join_closed_polygon_miter", "other join"),
    ("stroke_cap_round_lines", "no caps"),
    ("stroke_cap_square_lines", "no caps"),
    ("stroke_zero_length_subpaths", "no caps"),         # the dots vanish
    ("stroke_thin_caps", "no caps"),                    # hairline caps
    ("stroke_dash_even", "dash +1px"),
    ("stroke_dash_odd_repeats", "dash +1px"),
    ("stroke_dash_across_curves", "dash +1px"),
    ("stroke_dash_under_transform", "dash +1px"),
    ("stroke_miter_limit_4_boundary", "miter limit ignored"),
    ("stroke_miter_limit_10_boundary", "miter limit ignored"),
    ("stroke_miter_limit_2_closed", "miter limit ignored"),
]


def _wrong_stroke_scene(name: str, wrong: str) -> dict:
    scene = gs.WRONG_STROKE[wrong](gs.load_scene(name))
    assert scene is not None, f"{name} has nothing for {wrong!r} to change"
    return scene


@pytest.mark.parametrize("name,wrong", WRONG_STROKES, ids=[f"{n}-{w}" for n, w in WRONG_STROKES])
def test_wrong_stroke_drawn_by_skia_is_rejected(name, wrong):
    """Skia's own render of the wrong stroke fails the comparison with Skia's golden."""
    m = gs.measure(gs.load_references(name), gs.render_skia(_wrong_stroke_scene(name, wrong)))
    assert gs.violations(m), f"Skia's {wrong} render of {name} passed: {m}"


@pytest.mark.parametrize("name,wrong", WRONG_STROKES, ids=[f"{n}-{w}" for n, w in WRONG_STROKES])
def test_wrong_stroke_drawn_by_bezraster_is_rejected(name, wrong):
    m, bad, _, _ = compare_or_explain(name, _wrong_stroke_scene(name, wrong))
    assert bad, f"bezraster's {wrong} render of {name} passed: {m}"


def test_wrong_render_of_a_model_limited_case_is_rejected():
    """Where the ideal-accumulator allowance applies (coincident edges), a shift
    must still fail: the allowance does not open the gate wide."""
    scene = gs.shifted(gs.load_scene("rule_circle_wound_twice_nonzero"), 0.5, 0.0)
    _, bad, _, _ = compare_or_explain("rule_circle_wound_twice_nonzero", scene)
    assert bad


def test_stale_reference_is_refused(tmp_path, monkeypatch):
    """A reference drawn from another version of the scene is not trusted."""
    name = "lines_triangle"
    copy = tmp_path / layout.kind(name)
    copy.mkdir()
    (copy / f"{name}.json").write_text(layout.case_file(name).read_text().replace("8.3", "8.4"))
    (copy / f"{name}.png").write_bytes(layout.case_file(name, ".png").read_bytes())
    monkeypatch.setattr(layout, "CASES_DIR", tmp_path)
    with pytest.raises(gs.StaleReference, match="another version"):
        gs.load_expected(name)


def test_failure_sheet_heat_map_shows_the_difference():
    name = "lines_triangle"
    refs = gs.load_references(name)
    h, w, _ = refs.skia.shape

    def diff_panel(actual):
        sheet = np.asarray(gs.failure_sheet(refs, actual, name))
        scale = (sheet.shape[0] - 30) // h
        assert scale >= 2 and sheet.shape[1] >= 4 * w * scale  # enlarged, four panels
        x0 = w * scale + 6
        return sheet[30:, x0:x0 + w * scale]

    assert not diff_panel(refs.skia).any()  # identical: black
    assert diff_panel(gs.render_actual(gs.shifted(gs.load_scene(name), 0.5, 0.5))).any()


# --- br.render: the scene format --------------------------------------------------

def _scene(**shape):
    return {"width": 8, "height": 8, "shapes": [{"path": "M 0 0 H 8 V 8 H 0 Z", "fill": "#f00", **shape}]}


def test_render_accepts_a_dict_or_a_json_file(tmp_path):
    import json

    import bezraster as br
    f = tmp_path / "s.json"
    f.write_text(json.dumps(_scene()))
    from_file, from_dict = br.render(f).to_array(), br.render(_scene()).to_array()
    assert np.array_equal(from_file, from_dict)
    assert (from_dict == [255, 0, 0, 255]).all()
    assert br.render(str(f)).to_array().shape == (8, 8, 4)


def test_render_applies_transform_fill_rule_and_background():
    import bezraster as br
    scene = {"width": 8, "height": 8, "background": "#00f",
             "shapes": [{"curves": [[[0, 0], [4, 0]], [[4, 0], [4, 4]], [[4, 4], [0, 4]]],
                         "fill": "#0f0", "transform": [1, 0, 0, 1, 4, 4]},
                        {"path": "M 0 0 h 4 v 4 h -4 z M 0 0 h 4 v 4 h -4 z", "fill": "#f00",
                         "fill_rule": "evenodd"}]}
    img = br.render(scene).to_array()
    assert (img[6, 6] == [0, 255, 0, 255]).all()   # moved by the transform
    assert (img[1, 1] == [0, 0, 255, 255]).all()   # square twice under evenodd: empty
    assert (img[1, 6] == [0, 0, 255, 255]).all()   # background


# The refusals of bad scenes (messages naming the place) are tested in tests/test_scene.py,
# which owns the scene format since the JSON Schema landed.
