"""Scenes with paint: gradients, blend, clip, groups (opacity, blend, mask,
isolate), drawn as the Canvas API draws them, and refused by place."""

from __future__ import annotations

import json

import numpy as np
import pytest

import bezraster as br
from bezraster.path import Path
from bezraster.display import Layer
from bezraster.scene import plan
from bezraster.scene_schema import SceneError, schema_problems

STOPS = [[0, "#ff0000"], [0.5, "#00ff0080"], [1, "#0000ff"]]


def test_every_paint_golden_scene_is_valid():
    from goldens import layout
    files = layout.case_paths(("paint",))
    assert len(files) >= 40
    for f in files:
        assert schema_problems(json.loads(f.read_text())) == [], f.name


def test_gradient_fill_and_stroke_follow_the_shape_transform_and_scale():
    scene = {"width": 40, "height": 20, "scale": 2, "shapes": [
        {"path": "M 0 0 H 10 V 10 H 0 Z", "transform": [1, 0, 0, 1, 5, 0],
         "fill": {"type": "linear", "start": [0, 0], "end": [10, 0], "stops": STOPS,
                  "spread": "reflect", "transform": [1, 0, 0, 1, 1, 0]}},
        {"path": "M 0 15 H 20", "stroke_width": 3,
         "stroke": {"type": "radial", "center": [10, 15], "radius": 6, "focal": [8, 15],
                    "stops": STOPS}}]}
    canvas = br.Canvas(80, 40)  # scale 2
    g = br.LinearGradient((0, 0), (10, 0), [tuple(s) for s in STOPS], "reflect",
                          transform=(1, 0, 0, 1, 1, 0))
    canvas.fill(Path.from_svg("M 0 0 H 10 V 10 H 0 Z"), g, transform=(2, 0, 0, 2, 10, 0))
    r = br.RadialGradient((10, 15), 6, [tuple(s) for s in STOPS], focal=(8, 15))
    canvas.stroke(Path.from_svg("M 0 15 H 20"), r, width=3, transform=(2, 0, 0, 2, 0, 0))
    assert np.array_equal(br.render(scene).to_array(), canvas.to_array())


def test_blend_and_clip_on_a_shape():
    scene = {"width": 20, "height": 20, "background": "#808080", "shapes": [
        {"path": "M 0 0 H 20 V 20 H 0 Z", "fill": "#ff0000", "blend": "multiply",
         "clip": {"path": "M 10 10 m -6 0 a 6 6 0 1 0 12 0 a 6 6 0 1 0 -12 0",
                  "transform": [1, 0, 0, 1, 0.5, 0]}}]}
    canvas = br.Canvas(20, 20, "#808080")
    with canvas.saved():
        canvas.clip(Path.from_svg("M 10 10 m -6 0 a 6 6 0 1 0 12 0 a 6 6 0 1 0 -12 0")
                    .transformed((1, 0, 0, 1, 0.5, 0)))
        canvas.fill(Path.rect(0, 0, 20, 20), "#ff0000", blend="multiply")
    assert np.array_equal(br.render(scene).to_array(), canvas.to_array())


def test_group_layer_with_transform_clip_mask():
    group = {"group": [{"path": "M 0 0 H 10 V 10 H 0 Z", "fill": "#00ff00"},
                       {"path": "M 5 5 H 15 V 15 H 5 Z", "fill": "#0000ff"}],
             "transform": [1, 0, 0, 1, 2, 3], "opacity": 0.6, "blend": "screen",
             "clip": {"path": "M 0 0 H 12 V 12 H 0 Z", "fill_rule": "evenodd"},
             "mask": {"mode": "alpha",
                      "shapes": [{"path": "M 0 0 H 20 V 20 H 0 Z", "fill": "#00000080"}]}}
    scene = {"width": 24, "height": 24, "background": "#402010", "shapes": [group]}
    canvas = br.Canvas(24, 24, "#402010")
    mask = br.Canvas(24, 24).fill(Path.rect(2, 3, 20, 20), "#00000080")
    with canvas.layer(opacity=0.6, blend="screen", mask=mask, mask_mode="alpha"):
        canvas.clip(Path.rect(2, 3, 12, 12), fill_rule="evenodd")
        canvas.fill(Path.rect(2, 3, 10, 10), "#00ff00")
        canvas.fill(Path.rect(7, 8, 10, 10), "#0000ff")
    assert np.array_equal(br.render(scene).to_array(), canvas.to_array())


def test_group_without_effects_is_not_a_layer_unless_isolated():
    inner = [{"path": "M 0 0 H 10 V 10 H 0 Z", "fill": "#ff0000", "blend": "difference"}]
    plain = plan({"width": 10, "height": 10, "shapes": [{"group": inner}]}).ops[0]
    isolated = plan({"width": 10, "height": 10,
                     "shapes": [{"group": inner, "isolate": True}]}).ops[0]
    assert isinstance(plain, Layer) and isinstance(isolated, Layer)
    assert not plain.needs_layer and isolated.needs_layer
    backdrop = {"path": "M 0 0 H 10 V 10 H 0 Z", "fill": "#00ff00"}
    a = br.render({"width": 10, "height": 10, "shapes": [backdrop, {"group": inner}]})
    b = br.render({"width": 10, "height": 10,
                   "shapes": [backdrop, {"group": inner, "isolate": True}]})
    assert tuple(a.to_array()[5, 5]) == (255, 255, 0, 255)  # difference with the green below
    assert tuple(b.to_array()[5, 5]) == (255, 0, 0, 255)    # difference with transparency


@pytest.mark.parametrize("shape, problem", [
    ({"path": "M0 0 H1 V1Z", "fill": {"type": "linear", "start": [0, 0], "stops": [[0, "red"]]}},
     "shapes[0].fill: 'end' is a required property"),
    ({"path": "M0 0 H1 V1Z", "fill": {"type": "linear", "start": [0, 0], "end": [1, 0],
                                      "stops": [[0, "red"], [2, "blue"]]}},
     "shapes[0].fill.stops[1][0]: 2 is greater than the maximum of 1"),
    ({"path": "M0 0 H1 V1Z", "fill": {"type": "radial", "center": [0, 0], "radius": 1,
                                      "end": [1, 1], "stops": [[0, "red"]]}},
     "shapes[0].fill: a radial gradient has center and radius"),
    ({"path": "M0 0 H1 V1Z", "stroke": {"type": "linear", "start": [0, 0], "end": [1, 0],
                                        "stops": [[0.6, "red"], [0.5, "blue"]]}},
     "shapes[0].stroke: stops[1] offset 0.5 is below the one before (0.6)"),
    ({"path": "M0 0 H1 V1Z", "fill": {"type": "linear", "start": [0, 0], "end": [1, 0],
                                      "stops": [[0, "nocolor"]]}},
     "shapes[0].fill: stops[0] color: 'nocolor' is not a color"),
    ({"path": "M0 0 H1 V1Z", "fill": "red", "blend": "add"},
     "shapes[0].blend: 'add' is not one of"),
    ({"path": "M0 0 H1 V1Z", "fill": "red", "clip": {"path": "M 0 0 Q"}},
     "shapes[0].clip.path: SVG path data"),
    ({"path": "M0 0 H1 V1Z", "fill": "red", "clip": {"fill_rule": "evenodd"}},
     "shapes[0].clip: a clip needs exactly one geometry"),
    ({"group": [{"path": "M0 0 H1 V1Z", "fill": "red", "strok": "blue"}], "opacity": 2},
     "shapes[0].group[0].strok: unknown key (did you mean 'stroke'?)"),
    ({"group": [], "opacity": 2}, "shapes[0].opacity: 2 is greater than the maximum of 1"),
    ({"group": [], "mask": {"shapes": [{"path": "M0 0 Q", "fill": "white"}]}},
     "shapes[0].mask.shapes[0].path: SVG path data"),
    ({"group": [], "mask": {"mode": "lum", "shapes": []}},
     "shapes[0].mask.mode: 'lum' is not one of ['luminance', 'alpha']"),
    ({"group": [{"group": [{"curves": [[[0, 0], [2e15, 0]]], "stroke": "red"}]}],
      "transform": [1, 0, 0, 1, 0, 0]},
     "shapes[0].group[0].group[0].curves[0][1]: (2e+15, 0) is beyond the supported range"),
])
def test_paint_problems_are_refused_by_place(shape, problem):
    with pytest.raises(SceneError) as info:
        br.render({"width": 8, "height": 8, "shapes": [shape]})
    assert any(p.startswith(problem) for p in info.value.problems), info.value.problems


def test_background_must_be_a_color():
    with pytest.raises(SceneError, match="background"):
        br.render({"width": 8, "height": 8, "background": {"type": "linear"}, "shapes": []})


def test_deep_nesting_is_refused_not_a_crash():
    scene = {"width": 4, "height": 4, "shapes": []}
    items = scene["shapes"]
    for _ in range(3000):
        group = {"group": []}
        items.append(group)
        items = group["group"]
    with pytest.raises(SceneError, match=r"shapes\[0\]: groups and masks nest deeper than 64"):
        br.render(scene)


def test_compare_refuses_what_its_references_cannot_draw():
    from bezraster import compare
    source = compare.Source("scene", "x", {"width": 8, "height": 8, "shapes": [
        {"path": "M0 0 H4 V4Z", "fill": {"type": "linear", "start": [0, 0], "end": [4, 0],
                                          "stops": [[0, "red"], [1, "blue"]]}}]})
    with pytest.raises(ValueError, match="gradients or blend modes"):
        compare.drawing(source)
    grouped = compare.Source("scene", "x", {"width": 8, "height": 8, "shapes": [
        {"group": [{"path": "M0 0 H4 V4Z", "fill": "red"}], "opacity": 0.5}]})
    layer = compare.drawing(grouped).ops[0]
    assert isinstance(layer, compare.Layer) and layer.opacity == 0.5
