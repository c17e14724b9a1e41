"""Golden tests: every scene in goldens/cases/ rendered by bezraster, compared with
Skia's reference image beside it (metric and bounds: tests/golden_support.py,
figures: goldens/README.md).

A failure writes golden-failures/<name>.png (Skia | |bezraster - Skia| |
excess over Skia's own error | bezraster) and names it in the message.

Regenerate the references first with BEZRASTER_REGEN_GOLDENS=1 (or
--regen-goldens, where a conftest registers it: golden_support.add_options).

The second half renders deliberately wrong pictures (outline shifted half a
pixel, the other fill rule, a contour dropped, alpha x 0.9) and asserts that
the same comparison rejects each of them: the golden check can fail.
"""

from __future__ import annotations

import numpy as np
import pytest

import golden_support as gs

CASES = gs.case_names()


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


@pytest.mark.parametrize("name", CASES)
def test_golden(name):
    m, bad, refs, actual = compare_or_explain(name, gs.load_scene(name))
    if bad:
        sheet = gs.write_failure_sheet(
            name, refs, actual,
            f"{name}: {'; '.join(bad)} (|bezraster - Skia| max {m.diff_max}, mean {m.diff_mean:.2f})")
        pytest.fail(f"{name} differs from Skia beyond Skia's own error: {'; '.join(bad)}; "
                    f"see {sheet}", pytrace=False)


# Cases where bezraster is further from Skia than Skia is from the truth *because
# of its coverage model*: the accumulated winding x area per pixel, with the fill
# rule applied to the sum, is not the area of the filled region when edges cross
# or coincide inside the pixel. Figures without the model allowance (goldens/README.md):
# excess max / mean / pixels over the bound. They pass test_golden, which holds those
# pixels to the ideal accumulator instead; here they are expected to fail, strictly, so
# that a change of model (or of these scenes) is noticed.
MODEL_LIMITED = {
    "cubic_cusp_and_inflection": "37 / 0.008 / 2 px: the cusp's self-crossing",
    "degree_quartic_quintic": "35 / 0.015 / 1 px: a self-crossing of the quintic",
    "many_random_polygon_200_evenodd": "244 / 7.25 / 1937 px: hundreds of crossings",
    "many_random_spline_300_evenodd": "187 / 6.99 / 8696 px: thousands of crossings",
    "many_random_spline_300_nonzero": "165 / 1.56 / 2304 px: thousands of crossings",
    "many_spirograph_evenodd": "177 / 0.54 / 402 px: crossings",
    "many_spirograph_nonzero": "52 / 0.025 / 30 px: crossings",
    "rule_circle_wound_twice_evenodd": "239 / 2.74 / 244 px: coincident edges leave a "
                                       "visible ring where evenodd leaves nothing",
    "rule_circle_wound_twice_nonzero": "119 / 1.32 / 196 px: coincident edges, the outline "
                                       "pixels doubled (too dark)",
    "rule_triple_winding_evenodd": "14 / 0.014 / 1 px: a crossing",
    "transform_skew_and_mirror": "19 / 0.021 / 2 px: the star's self-crossings",
}


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=f"accumulation model: {MODEL_LIMITED[n]}"))
    if n in MODEL_LIMITED else n for n in CASES])
def test_golden_without_model_allowance(name):
    """The strict form of test_golden: bezraster may differ from Skia by Skia's own
    error and no more, anywhere."""
    m, bad, _, _ = compare_or_explain(name, gs.load_scene(name), model_allowance=False)
    assert not bad, f"{name}: {'; '.join(bad)}"


@pytest.mark.parametrize("name", CASES)
def test_exact_reference_agrees_with_skia_where_both_are_flat(name):
    """Guards the exact references the metric leans on: a blank, shifted or stale
    exact image would hand out large allowances. Away from edges (both images
    constant over 3x3) Skia and the exact image must show the same color, and
    most of Skia's flat pixels must be flat in the exact image too."""
    refs = gs.load_references(name)
    skia, exact = gs.premultiply(refs.skia), gs.premultiply(refs.exact)
    flat_skia, flat_exact = ~gs.edge_mask(skia), ~gs.edge_mask(exact)
    both = flat_skia & flat_exact
    assert both.sum() >= 0.5 * flat_skia.sum(), "exact reference has few flat pixels"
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


def test_wrong_render_of_a_model_limited_case_is_rejected():
    """Where the ideal-accumulator allowance applies (coincident edges), a shift
    must still fail: the allowance does not open the gate wide."""
    scene = gs.shifted(gs.load_scene("rule_circle_wound_twice_nonzero"), 0.5, 0.0)
    _, bad, _, _ = compare_or_explain("rule_circle_wound_twice_nonzero", scene)
    assert bad


def test_stale_reference_is_refused(tmp_path, monkeypatch):
    """A reference drawn from another version of the scene is not trusted."""
    name = "lines_triangle"
    (tmp_path / f"{name}.json").write_text(
        (gs.CASES_DIR / f"{name}.json").read_text().replace("8.3", "8.4"))
    (tmp_path / f"{name}.png").write_bytes((gs.CASES_DIR / f"{name}.png").read_bytes())
    monkeypatch.setattr(gs, "CASES_DIR", tmp_path)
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


# --- br.render: the scene format (fills) --------------------------------------------------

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


@pytest.mark.parametrize("scene,message", [
    ({"width": 0, "height": 8, "shapes": []}, r"^width: must be a positive integer"),
    ({"width": 8, "height": 8.0, "shapes": []}, r"^height: must be a positive integer"),
    ({"width": 8, "shapes": []}, r"missing required key 'height'"),
    ({"width": 8, "height": 8, "shapes": {}}, r"^shapes: must be a list"),
    ({"width": 8, "height": 8, "shapes": [], "fill": "red"}, r"^scene: unknown key 'fill'"),
    ({"width": 8, "height": 8, "background": "blu", "shapes": []}, r"^background: 'blu' is not a color"),
    (_scene(fill="blu"), r"^shapes\[0\]\.fill: 'blu' is not a color$"),
    (_scene(fill=[1, 2, 3]), r"^shapes\[0\]\.fill: \[1, 2, 3\] is not a color$"),
    (_scene(fill_rule="winding"), r"^shapes\[0\]\.fill_rule: must be 'nonzero' or 'evenodd'"),
    (_scene(transform=[1, 0, 0, 1, 0]), r"^shapes\[0\]\.transform: must be 6 finite numbers"),
    (_scene(transform=[1, 0, 0, 1, 0, float("inf")]), r"^shapes\[0\]\.transform: must be 6 finite"),
    (_scene(curves=[[[0, 0], [1, 1]]]), r"^shapes\[0\]: needs exactly one of 'curves' or 'path'"),
    (_scene(path="M 0 0 L 1 X"), r"^shapes\[0\]\.path: .*'X'"),
    (_scene(stroke="#000"), r"^shapes\[0\]\.stroke: strokes are not supported"),
    (_scene(colour="#000"), r"^shapes\[0\]: unknown key 'colour'"),
])
def test_render_refuses_bad_scenes_naming_the_place(scene, message):
    import bezraster as br
    with pytest.raises(ValueError, match=message):
        br.render(scene)


@pytest.mark.parametrize("curves,message", [
    ([[[0, 0]]], r"^shapes\[1\]\.curves\[0\]: a curve is a list of at least 2 points"),
    ([[[0, 0], [1, "a"]]], r"^shapes\[1\]\.curves\[0\]\[1\]: a point is \[x, y\]"),
    ([[[0, 0], [1, 2]], [[1, 2], [float("nan"), 0]]], r"^shapes\[1\]\.curves\[1\]\[1\]"),
    ([], r"^shapes\[1\]\.curves: must be a non-empty list"),
])
def test_render_refuses_bad_curves_before_drawing(curves, message):
    import bezraster as br
    scene = _scene()
    scene["shapes"].append({"curves": curves, "fill": "#000"})
    with pytest.raises(ValueError, match=message):
        br.render(scene)
