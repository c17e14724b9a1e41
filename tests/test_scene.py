"""Scenes: the schema, refusals naming the place, and every feature of the format.

Features are checked against the same picture drawn through the Canvas API by
hand (the scene layer adds no geometry of its own, so equal bytes are the
expectation, not an approximation).
"""

from __future__ import annotations

import json
import math
import time

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import bezraster as br
from bezraster import scene as scene_mod
from bezraster.path import CLOSE, MOVE
from bezraster.scene_schema import (SceneError, non_finite_numbers, plain_control_points,
                                    schema, schema_problems)
from goldens.support import case_names, load_scene

TRI = "M 2 2 L 30 4 L 16 14 Z"


def one_shape(**shape) -> dict:
    shape.setdefault("path", TRI)
    return {"width": 32, "height": 16, "background": "white", "shapes": [shape]}


def refusal(scene, timed: bool = True) -> str:
    """The message of a refused scene, refused within a second (when no
    kernel runs: a first call may compile for longer).  The clock starts
    after bezraster.render is imported (its first use in a process imports
    the drawing pipeline: about 1 s on a busy machine, not the refusal's)."""
    render = br.render
    start = time.perf_counter()
    with pytest.raises(SceneError) as info:
        render(scene)
    assert not timed or time.perf_counter() - start < 1.0
    return str(info.value)


# ------------------------------------------------------------------ the schema
def test_schema_is_valid_draft_2020_12():
    from jsonschema import Draft202012Validator
    Draft202012Validator.check_schema(schema())
    assert schema()["$schema"] == "https://json-schema.org/draft/2020-12/schema"


@pytest.mark.parametrize("name", case_names())
def test_every_golden_scene_is_valid(name):
    assert schema_problems(load_scene(name)) == []


def test_schema_documents_the_stroke_keys_of_canvas_stroke():
    shape = schema()["$defs"]["shape"]["properties"]
    for key in ("stroke", "stroke_width", "line_join", "line_cap", "miter_limit", "dash",
                "dash_offset", "fill", "fill_rule", "transform", "curves", "closed", "path"):
        assert key in shape
    assert shape["line_join"]["enum"] == ["miter", "round", "bevel"]
    assert shape["line_cap"]["enum"] == ["butt", "round", "square"]


# --------------------------------------------------------------- bad input
@pytest.mark.parametrize("text,message", [
    ("", r"^.*: not a scene: the file is empty$"),
    ("  \n", r"the file is empty"),
    ('{"width": 10,', r"invalid JSON at line 1, column 14"),
    ("[" * 100000, r"nested too deeply|invalid JSON"),
    (b"\xff\xfe{}", r"not UTF-8"),
    ("[]", r"s\.json: scene: \[\] is not of type 'object'$"),
    ('"scene"', r"s\.json: scene: 'scene' is not of type 'object'$"),
])
def test_unreadable_files_are_refused(tmp_path, text, message):
    f = tmp_path / "s.json"
    f.write_bytes(text if isinstance(text, bytes) else text.encode())
    assert __import__("re").search(message, refusal(f))


@pytest.mark.parametrize("scene,message", [
    ({"width": 8, "height": 8}, r"^scene: 'shapes' is a required property$"),
    ({"width": -3, "height": 8, "shapes": []}, r"^width: -3 is less than or equal to the minimum of 0$"),
    ({"width": 8, "height": "8", "shapes": []}, r"^height: '8' is not of type 'integer' \(write numbers without quotes"),
    ({"width": 8, "height": 8.5, "shapes": []}, r"^height: 8.5 is not of type 'integer'$"),
    ({"width": 8, "height": 8, "shapes": {}}, r"^shapes: \{\} is not of type 'array'$"),
    (one_shape(stroke="#000", stroke_width=-2), r"^shapes\[0\]\.stroke_width: -2 is less than the minimum of 0$"),
    (one_shape(miter_limit=0.5), r"^shapes\[0\]\.miter_limit: 0.5 is less than the minimum of 1$"),
    (one_shape(dash=[3, -1]), r"^shapes\[0\]\.dash\[1\]: -1 is less than the minimum of 0$"),
    (one_shape(line_join="rond"), r"^shapes\[0\]\.line_join: 'rond' is not one of \['miter', 'round', 'bevel'\]$"),
    (one_shape(fill_rule="winding"), r"^shapes\[0\]\.fill_rule: 'winding' is not one of"),
    (one_shape(transform=[1, 0, 0, 1, 0]), r"^shapes\[0\]\.transform: \[1, 0, 0, 1, 0\] is not a matrix"),
    (one_shape(fill="blu"), r"^shapes\[0\]\.fill: 'blu' is not a color"),
    (one_shape(fill=[1, 2, 3]), r"^shapes\[0\]\.fill: \[1, 2, 3\] is not a color"),
    ({"width": 8, "height": 8, "background": "blu", "shapes": []}, r"^background: 'blu' is not a color"),
    (one_shape(path="M 0 0 L 1 X"), r"^shapes\[0\]\.path: SVG path data: .*'X'"),
    (one_shape(curves=[[[0, 0], [1, 1]]]), r"^shapes\[0\]: a shape needs exactly one geometry"),
    ({"width": 8, "height": 8, "shapes": [{"fill": "red"}]}, r"^shapes\[0\]: a shape needs exactly one geometry"),
    (one_shape(closed=True), r"^shapes\[0\]: 'closed' applies to 'curves' only"),
    ({"width": 8, "height": 8, "shapes": [{"curves": [], "fill": "red"}]}, r"^shapes\[0\]\.curves: \[\] should be non-empty$"),
    ({"width": 8, "height": 8, "shapes": [{"curves": [[[0, 0]]]}]}, r"^shapes\[0\]\.curves\[0\]: \[\[0, 0\]\] is too short$"),
    ({"width": 8, "height": 8, "shapes": [{"curves": [[[0, 0], [1]]]}]}, r"^shapes\[0\]\.curves\[0\]\[1\]: \[1\] is not a point \[x, y\]$"),
    ({"width": 8, "height": 8, "shapes": [{"curves": [5]}]}, r"^shapes\[0\]\.curves\[0\]: 5 is not a curve"),
    ({"width": 8, "height": 8, "shapes": [{"curves": [[[0, 0], [1, True]]]}]}, r"^shapes\[0\]\.curves\[0\]\[1\]\[1\]: True is not of type 'number'$"),
])
def test_bad_scenes_are_refused_naming_the_place(scene, message):
    assert __import__("re").search(message, refusal(scene))


def test_nan_written_as_a_string_names_the_place():
    scene = {"width": 8, "height": 8, "shapes": [{"curves": [[[0, 0], ["NaN", 1]]], "fill": "red"}]}
    assert refusal(scene).startswith("shapes[0].curves[0][1][0]: 'NaN' is not of type 'number' "
                                     "(write numbers without quotes")


@pytest.mark.parametrize("literal", ["NaN", "Infinity", "-Infinity"])
def test_nan_and_infinity_literals_are_refused_from_files(tmp_path, literal):
    f = tmp_path / "s.json"
    f.write_text('{"width": 8, "height": 8, "shapes": [{"path": "M 0 0 L 4 4 Z", "fill": "red", '
                 f'"stroke_width": {literal}}}]}}')
    message = refusal(f)
    assert message.startswith(f"{f}: shapes[0].stroke_width: ")
    assert "is not a finite number" in message


def test_non_finite_numbers_anywhere_are_found_iteratively():
    deep = [float("nan")]
    for _ in range(5000):  # deeper than the recursion limit
        deep = [deep]
    assert len(non_finite_numbers({"a": deep})) == 1
    assert non_finite_numbers({"a": [1, 2.5, {"b": -1e308}]}) == []


def test_huge_coordinates_are_refused_naming_the_point():
    scene = {"width": 8, "height": 8, "shapes": [
        {"path": "M 0 0 L 4 4 Z", "fill": "red"},
        {"curves": [[[0, 0], [1, 1]], [[1, 1], [1e308, 0]]], "fill": "red"}]}
    message = refusal(scene)
    assert message.startswith("shapes[1].curves[1][1]: (1e+308, 0) is beyond the supported range")


def test_coordinates_are_checked_on_the_canvas_after_transform_and_scale():
    inside = {"width": 8, "height": 8, "shapes": [
        {"path": "M 0 0 L 1e12 0 L 0 1 Z", "fill": "red", "transform": [1e2, 0, 0, 1, 0, 0]}]}
    br.render(inside)  # 1e14 on the canvas: fine
    assert "at (1e+16, 0) on the canvas" in refusal({**inside, "scale": 100})
    overflow = one_shape(transform=[1e308, 0, 0, 1e308, 0, 0], fill="red")
    assert refusal({**overflow, "scale": 10}).startswith("shapes[0].path: point 0 (2, 2), at (inf")


def test_a_canvas_over_the_limits_is_refused_before_allocating():
    assert refusal({"width": 100000, "height": 100000, "shapes": []}) == (
        "scene refused, 2 problems:\n"
        "  width: 100000 pixels is over the limit of 65536 pixels a side\n"
        "  height: 100000 pixels is over the limit of 65536 pixels a side")
    assert refusal({"width": 30000, "height": 30000, "shapes": []}).startswith(
        "scene: a canvas of 30000 x 30000 = 900000000 pixels is over the limit")
    assert refusal({"width": 100, "height": 100, "scale": 1e300, "shapes": []}).startswith(
        "scene refused, 2 problems:\n  width: 100 x scale 1e+300")


def test_unknown_keys_are_named_with_a_guess():
    scene = one_shape(fill="red", strok="blue")
    scene["bakground"] = "white"
    assert refusal(scene) == ("scene refused, 2 problems:\n"
                              "  shapes[0].strok: unknown key (did you mean 'stroke'?)\n"
                              "  bakground: unknown key (did you mean 'background'?)")


def test_every_problem_is_listed_and_nothing_is_drawn(monkeypatch):
    calls = []
    monkeypatch.setattr(br.Canvas, "fill", lambda self, *a, **k: calls.append(a))
    monkeypatch.setattr(br.Canvas, "fill_many", lambda self, *a, **k: calls.append(a))
    scene = {"width": 8, "height": 8, "shapes": [
        {"path": "M 0 0 L 4 4 Z", "fill": "red"},
        {"path": "M 0 0 L 4 4 Z", "fill": "red", "stroke_width": -1},
        {"path": "M 0 0 L", "fill": "red"}]}
    with pytest.raises(SceneError) as info:
        br.render(scene)
    assert info.value.problems[0].startswith("shapes[1].stroke_width: -1 is less than")
    assert calls == []
    scene["shapes"][1]["stroke_width"] = 1  # now only the geometry check is left
    with pytest.raises(SceneError) as info:
        br.render(scene)
    assert info.value.problems[0].startswith("shapes[2].path: SVG path data:")
    assert calls == []


def test_stroke_style_problems_the_schema_cannot_see():
    assert refusal(one_shape(stroke="black", dash=[0, 0])).startswith(
        "shapes[0].dash: [0.0, 0.0] has no length")
    assert refusal(one_shape(stroke="black", stroke_width=1e16)).startswith(
        "shapes[0].stroke_width: must be between 0 and 1e+15")
    too_many = one_shape(stroke="black", path="M 0 0 L 1e12 0", dash=[1e-3])
    assert refusal(too_many, timed=False).startswith("shapes[0]: Canvas.stroke: dash pattern")


def test_coefficient_lists_of_different_lengths():
    scene = {"width": 8, "height": 8, "shapes": [
        {"curves": [{"coefficients": {"x": [0, 1, 2], "y": [0, 1]}}], "fill": "red"}]}
    assert refusal(scene).startswith("shapes[0].curves[0].coefficients: x has 3 coefficients "
                                     "and y has 2")


def test_render_arguments_are_checked():
    with pytest.raises(ValueError, match="scale must be a positive"):
        br.render(one_shape(fill="red"), scale=0)
    with pytest.raises(ValueError, match="background"):
        br.render(one_shape(fill="red"), background="blu")
    with pytest.raises(TypeError, match="expected a dict"):
        br.render(42)


# ------------------------------------------------- the schema shortcut for curves
json_number = st.one_of(st.integers(-10**6, 10**6), st.floats(-1e6, 1e6))
json_value = st.recursive(
    st.one_of(json_number, st.booleans(), st.none(), st.text(max_size=2)),
    lambda inner: st.one_of(st.lists(inner, max_size=4),
                            st.dictionaries(st.sampled_from(["x", "y", "coefficients"]), inner,
                                            max_size=3)),
    max_leaves=12)
point_like = st.one_of(st.lists(json_number, min_size=2, max_size=2), json_value)
curve_like = st.one_of(st.lists(st.lists(json_number, min_size=2, max_size=2), min_size=0,
                                max_size=5),
                       st.lists(point_like, max_size=4), json_value)


@settings(deadline=None, max_examples=300)
@given(st.lists(curve_like, min_size=1, max_size=4))
def test_curve_shortcut_changes_no_verdict_and_no_message(curves):
    doc = {"width": 8, "height": 8, "shapes": [{"curves": curves, "fill": "red"}]}
    assert schema_problems(doc, shortcut=True) == schema_problems(doc, shortcut=False)
    for j, curve in enumerate(curves):
        if plain_control_points(curve):
            assert not any(p.startswith(f"shapes[0].curves[{j}]")
                           for p in schema_problems(doc, shortcut=False))


def test_curve_shortcut_makes_big_scenes_cheap_to_validate():
    rng = np.random.default_rng(1)
    curves = rng.uniform(0, 100, (25000, 4, 2)).tolist()
    doc = {"width": 100, "height": 100, "shapes": [{"curves": curves, "fill": "red"}]}
    start = time.perf_counter()
    assert schema_problems(doc) == []
    assert time.perf_counter() - start < 0.5  # the validator alone takes about 4 s


# -------------------------------------------------------------- features
def by_hand(width, height, background="white"):
    return br.Canvas(width, height, background)


@pytest.mark.parametrize("curve,build", [
    ([[2, 2], [30, 14]], lambda p: p.line_to(30, 14)),
    ([[2, 2], [30, -10], [30, 14]], lambda p: p.quad_to(30, -10, 30, 14)),
    ([[2, 2], [40, 0], [-10, 10], [30, 14]], lambda p: p.cubic_to(40, 0, -10, 10, 30, 14)),
    ([[2, 2], [40, 0], [10, 30], [-10, 10], [30, 14]],
     lambda p: p.curve_to([[40, 0], [10, 30], [-10, 10], [30, 14]])),
])
def test_curves_of_each_degree(curve, build):
    scene = {"width": 32, "height": 16, "background": "white",
             "shapes": [{"curves": [curve, [[30, 14], [2, 14]]], "fill": "#1f77b4"}]}
    expected = by_hand(32, 16).fill(build(br.Path().move_to(2, 2)).line_to(2, 14), "#1f77b4")
    assert np.array_equal(br.render(scene).to_array(), expected.to_array())


def test_curves_that_meet_form_one_subpath_and_others_start_new_ones():
    shape = {"curves": [[[0, 0], [4, 0]], [[4, 0], [4, 4]], [[9, 9], [12, 9]]], "stroke": "red"}
    path = scene_mod.plan({"width": 16, "height": 16, "shapes": [shape]}).ops[0].path
    assert list(path.verbs).count(MOVE) == 2
    closed = scene_mod.plan({"width": 16, "height": 16,
                             "shapes": [{**shape, "closed": True}]}).ops[0].path
    assert list(closed.verbs).count(CLOSE) == 2


def test_closed_flag_strokes_the_closing_side():
    open_ = {"curves": [[[4, 4], [28, 4]], [[28, 4], [16, 14]]], "stroke": "black",
             "stroke_width": 2}
    img_open = br.render({"width": 32, "height": 16, "shapes": [open_]}).to_array()
    img_closed = br.render({"width": 32, "height": 16,
                            "shapes": [{**open_, "closed": True}]}).to_array()
    # (10, 9) lies on the side from (16, 14) back to (4, 4)
    assert img_open[9, 10, 3] == 0 and img_closed[9, 10, 3] > 128


@pytest.mark.parametrize("points", [
    [[10, 200], [60, 20], [200, 20], [246, 200]],
    [[10, 30], [120, -40], [246, 230]],
    [[10, 200], [40, -60], [128, 300], [220, -60], [246, 200]],
])
def test_coefficient_form_equals_control_points(points):
    coeffs = br.Bezier(points).coefficients()
    as_coefficients = {"coefficients": {"x": coeffs[:, 0].tolist(), "y": coeffs[:, 1].tolist()}}
    close = [points[-1], points[0]]
    def scene(curve):
        return {"width": 256, "height": 256, "background": "white",
                "shapes": [{"curves": [curve, close], "fill": "#2ca02c",
                            "stroke": "black", "stroke_width": 3}]}
    a = br.render(scene(points)).to_array()
    b = br.render(scene(as_coefficients)).to_array()
    assert a[..., 3].min() == 255 and len(np.unique(a.reshape(-1, 4), axis=0)) > 3
    assert np.array_equal(a, b)


def test_postscript_cubic_coefficients_as_written_in_the_issue():
    # x(t) = ax t^3 + bx t^2 + cx t + x0 for the cubic (10,200) (60,20) (200,20) (246,200)
    curve = {"coefficients": {"x": [10, 150, 270, -184], "y": [200, -540, 540, 0]}}
    path = scene_mod.plan({"width": 8, "height": 8,
                           "shapes": [{"curves": [curve], "stroke": "red"}]}).ops[0].path
    assert np.allclose(path.points, [[10, 200], [60, 20], [200, 20], [246, 200]], atol=1e-12)


def test_scale_doubles_the_canvas_and_matches_geometry_scaled_by_hand():
    curve = [[5, 35], [20, 0], [40, 40], [55, 5]]
    scene = {"width": 60, "height": 40, "background": "white", "scale": 2, "shapes": [
        {"curves": [curve], "stroke": "#1f77b4", "stroke_width": 3, "line_cap": "round",
         "dash": [7, 3], "dash_offset": 2},
        {"path": "M 10 10 L 50 12 L 30 30 Z", "fill": "#ff000080", "stroke": "black",
         "stroke_width": 1.5, "line_join": "round", "transform": [1, 0, 0, 1, 2, 3]}]}
    got = br.render(scene)
    assert (got.width, got.height) == (120, 80)
    two = (2, 0, 0, 2, 0, 0)
    c = by_hand(120, 80)
    c.stroke(br.Path.from_curves([curve]).transformed(two), "#1f77b4", width=6, cap="round",
             dash=[14, 6], dash_offset=4)
    tri = br.Path.from_svg("M 10 10 L 50 12 L 30 30 Z").transformed((2, 0, 0, 2, 4, 6))
    c.fill(tri, "#ff000080").stroke(tri, "black", width=3, join="round")
    assert np.array_equal(got.to_array(), c.to_array())
    # render(scale=) multiplies the scene's own scale
    assert br.render(scene, scale=0.5).width == 60
    assert np.array_equal(br.render({**scene, "scale": 1}, scale=2).to_array(), c.to_array())


def test_scale_rounds_the_canvas_up():
    canvas = br.render({"width": 10, "height": 3, "scale": 0.25, "shapes": []})
    assert (canvas.width, canvas.height) == (3, 1)
    canvas = br.render({"width": 10, "height": 10, "scale": 0.3, "shapes": []})
    assert (canvas.width, canvas.height) == (3, 3)  # 0.3 * 10 is 3.0000000000000004


def test_transform_maps_fills_and_the_pen():
    scene = {"width": 40, "height": 40, "shapes": [
        {"path": "M 0 5 L 10 5", "stroke": "black", "stroke_width": 2,
         "transform": [3, 0, 0, 4, 5, 0]}]}
    alpha = br.render(scene).to_array()[..., 3]
    rows = np.flatnonzero(alpha[:, 20] > 128)
    cols = np.flatnonzero(alpha[20] > 128)
    assert (rows.min(), rows.max()) == (16, 23)   # 2 px pen x 4 around y = 20
    assert (cols.min(), cols.max()) == (5, 34)    # x from 5 to 35, butt caps
    fill = {"width": 16, "height": 16, "shapes": [
        {"path": "M 0 0 h 4 v 4 h -4 Z", "fill": "red", "transform": [0, 2, -2, 0, 12, 2]}]}
    expected = by_hand(16, 16, None).fill(br.Path.rect(4, 2, 8, 8), "red")
    assert np.array_equal(br.render(fill).to_array(), expected.to_array())


def test_background_override():
    scene = one_shape(fill="#0000ff")
    assert tuple(br.render(scene).to_array()[0, 0]) == (255, 255, 255, 255)
    assert tuple(br.render(scene, background="#f00").to_array()[0, 0]) == (255, 0, 0, 255)
    assert tuple(br.render(scene, background="none").to_array()[0, 0]) == (0, 0, 0, 0)
    assert tuple(br.render({**scene, "background": None}).to_array()[0, 0]) == (0, 0, 0, 0)
    assert tuple(br.render(scene, background="#f00").to_array()[8, 16]) == (0, 0, 255, 255)


def test_no_paint_draws_nothing_and_stroke_goes_over_fill():
    for paint in ({}, {"fill": None}, {"fill": "none", "stroke": "none"}):
        assert br.render(one_shape(**paint)).to_array()[..., :3].min() == 255
    both = one_shape(fill="#ff0000", stroke="#0000ff", stroke_width=4)
    assert tuple(br.render(both).to_array()[3, 16]) == (0, 0, 255, 255)  # on the top edge


class FakeCanvas:
    def __init__(self):
        self.calls = []

    def fill(self, path, color, **kw):
        self.calls.append(("fill", path, color, kw))

    def stroke(self, path, color, **kw):
        self.calls.append(("stroke", path, color, kw))


def test_stroke_keys_reach_canvas_stroke():
    scene = {"width": 32, "height": 16, "scale": 2, "shapes": [
        {"path": TRI, "fill": [0.1, 0.2, 0.3], "fill_rule": "evenodd", "stroke": "#123",
         "stroke_width": 3, "line_join": "bevel", "line_cap": "square", "miter_limit": 7,
         "dash": [4, 2, 1], "dash_offset": -1.5, "transform": [1, 0.5, 0, 1, 3, 4]}]}
    fake = scene_mod.paint(FakeCanvas(), scene_mod.plan(scene), tolerance=0.05)
    (m1, fill_path, fill_color, fill_kw), (m2, path, color, kw) = fake.calls
    assert (m1, fill_color, fill_kw) == ("fill", (0.1, 0.2, 0.3),
                                         {"fill_rule": "evenodd", "tolerance": 0.05})
    assert m2 == "stroke" and color == "#123"
    assert kw == {"width": 3.0, "join": "bevel", "cap": "square", "miter_limit": 7.0,
                  "dash": [4.0, 2.0, 1.0], "dash_offset": -1.5, "tolerance": 0.05,
                  "transform": (2.0, 1.0, 0.0, 2.0, 6.0, 8.0)}
    user = br.Path.from_svg(TRI)
    assert path == user                                         # the pen's own coordinates
    assert fill_path == user.transformed((2, 1, 0, 2, 6, 8))    # the canvas's
    plain = scene_mod.paint(FakeCanvas(), scene_mod.plan(one_shape(stroke="red")))
    assert plain.calls[0][3] == {"width": 1.0, "join": "miter", "cap": "butt", "miter_limit": 4.0,
                                 "dash": None, "dash_offset": 0.0, "tolerance": None,
                                 "transform": None}


def test_hairline_width_zero_is_drawn():
    img = br.render(one_shape(path="M 2 8.5 L 30 8.5", stroke="black", stroke_width=0)).to_array()
    assert img[8, 16, 0] < 64 and img[4, 16, 0] == 255


def test_file_and_dict_render_the_same(tmp_path):
    scene = one_shape(fill="#ff7f0e", stroke="#1f77b4", stroke_width=2)
    f = tmp_path / "s.json"
    f.write_text(json.dumps(scene))
    assert np.array_equal(br.render(f).to_array(), br.render(scene).to_array())
    assert np.array_equal(br.render(str(f)).to_array(), br.render(scene).to_array())


def test_tolerance_reaches_the_flattener():
    circle = {"width": 64, "height": 64, "shapes": [
        {"path": "M 60 32 A 28 28 0 1 1 4 32 A 28 28 0 1 1 60 32 Z", "fill": "black"}]}
    fine, coarse = br.render(circle).to_array(), br.render(circle, tolerance=2.0).to_array()
    assert not np.array_equal(fine, coarse)
    assert math.isclose(fine[..., 3].sum() / 255, math.pi * 28 ** 2, rel_tol=1e-3)


any_float = st.floats(allow_nan=True, allow_infinity=True)
nested = st.recursive(st.one_of(any_float, st.integers(), st.booleans(), st.none(), st.text(max_size=3)),
                      lambda inner: st.one_of(st.lists(inner, max_size=4),
                                              st.dictionaries(st.text(max_size=2), inner, max_size=3)),
                      max_leaves=20)


def naive_non_finite(value, where="") -> list[str]:
    if isinstance(value, float):
        return [] if math.isfinite(value) else [where]
    if isinstance(value, dict):
        return [w for k, v in value.items() for w in naive_non_finite(v, f"{where}.{k}")]
    if isinstance(value, list):
        return [w for i, v in enumerate(value) for w in naive_non_finite(v, f"{where}[{i}]")]
    return []


@settings(deadline=None, max_examples=300)
@given(nested)
def test_non_finite_numbers_are_all_found(doc):
    assert len(non_finite_numbers(doc)) == len(naive_non_finite(doc))


# ------------------------------------------------------------------ input size
def test_a_huge_scene_file_is_refused_from_its_size_without_reading_it(tmp_path):
    """A 200 MB scene once took 31 s and 3 GB before failing; JSON input is
    limited to 64 MiB as SVG input is."""
    import tracemalloc
    from click.testing import CliRunner
    from bezraster.checks import MAX_INPUT_BYTES
    from bezraster.tools.cli import main
    huge = tmp_path / "huge.json"
    with open(huge, "wb") as fh:
        fh.write(b'{"width": 8, "height": 8, "shapes": [')
        fh.truncate(200 << 20)  # sparse: no 200 MB written, and none may be read
    tracemalloc.start()
    t0 = time.perf_counter()
    with pytest.raises(SceneError, match=r"huge.json: not a scene: the file is 200.0 MiB, over "
                                         r"the limit of 64 MiB"):
        br.render(huge)
    elapsed = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert elapsed < 0.5 and peak < 4 << 20, (elapsed, peak)
    result = CliRunner().invoke(main, ["render", str(huge), "-o", str(tmp_path / "h.png")])
    assert result.exit_code == 2 and "over the limit of 64 MiB" in result.output
    with open(huge, "r+b") as fh:
        fh.truncate(MAX_INPUT_BYTES)  # at the limit: read, and refused as JSON, not for size
    with pytest.raises(SceneError, match="invalid JSON"):
        br.render(huge)


def test_a_scene_from_a_stream_stops_reading_at_the_limit():
    """A stream has no size to look at: reading stops one byte past the limit
    (/dev/zero never ends)."""
    import os
    if not os.path.exists("/dev/zero"):
        pytest.skip("no /dev/zero")
    with pytest.raises(SceneError, match="over the limit of 64 MiB"):
        br.render("/dev/zero")
