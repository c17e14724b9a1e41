"""bezraster.compare and the `bezraster compare` command (compare/cli.py).

The reference adapters are checked against what is known independently:
Skia's drawing of a golden scene must equal the golden PNG that
goldens/generate.py drew without bezraster (same Skia, same geometry: only
cases whose geometry both sides build identically, lines and cubics); the
oracle's image must equal the golden's exact image; cairo and aggdraw must
agree with the golden wherever both images are flat (away from edges),
which fails on any wrong color, position, fill rule, width or opacity.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from click.testing import CliRunner
from PIL import Image

from goldens import layout
from goldens import support as gs
from bezraster import compare as cmp
from bezraster.compare.cli import compare as compare_command, sheet_names

skia = pytest.importorskip("skia")


def case(name: str) -> str:
    return str(layout.case_file(name))


def flat_agreement(a: np.ndarray, b: np.ndarray) -> int:
    """Largest premultiplied difference over pixels flat (3x3) in both images."""
    pa, pb = gs.premultiply(a), gs.premultiply(b)
    both = ~gs.edge_mask(pa) & ~gs.edge_mask(pb)
    assert both.mean() > 0.3
    return int(np.abs(pa - pb).max(axis=-1)[both].max(initial=0))


# --------------------------------------------------------------- metrics

def test_metrics_of_identical_and_known_images():
    a = np.zeros((10, 10, 4), np.uint8)
    a[..., 3] = 255
    m = cmp.metrics(a, a)
    assert m == {"max": 0, "mean": 0.0, "psnr": math.inf, "over_8": 0.0}
    b = a.copy()
    b[2, 3, 0] = 10     # one channel of one pixel off by 10
    b[5, 5, 1] = 8      # another by 8: not counted in over_8
    m = cmp.metrics(a, b)
    assert m["max"] == 10 and m["mean"] == pytest.approx(18 / 100)
    assert m["over_8"] == pytest.approx(1 / 100)
    assert m["psnr"] == pytest.approx(10 * math.log10(255 ** 2 / ((100 + 64) / 400)))


def test_metrics_compare_premultiplied_values():
    a = np.array([[[255, 0, 0, 0]]], np.uint8)   # invisible red
    b = np.array([[[0, 0, 255, 0]]], np.uint8)   # invisible blue: the same pixel
    assert cmp.metrics(a, b)["max"] == 0
    with pytest.raises(ValueError, match="shapes differ"):
        cmp.metrics(a, np.zeros((2, 1, 4), np.uint8))


# --------------------------------------------------------------- renderers

@pytest.mark.parametrize("name", ["lines_star5", "cubic_blob", "glyph_serif_24px_on_transparent",
                                  "glyph_font_units_transform",
                                  "stroke_join_round_curves", "stroke_dash_under_transform",
                                  "stroke_cap_square_lines"])
def test_skia_adapter_draws_what_the_golden_generator_draws(name):
    d = cmp.drawing(cmp.load_source(case(name)))
    image = cmp.skia_drawing(d)()
    assert np.array_equal(image, gs.load_expected(name))


def test_bezraster_rendering_is_the_scene_render():
    import bezraster as br
    d = cmp.drawing(cmp.load_source(case("quad_lens")))
    assert np.array_equal(cmp.render_bezraster(d, repeats=1).image,
                          br.render(case("quad_lens")).to_array())


@pytest.mark.parametrize("name", ["lines_star5", "hole_nested_same_evenodd", "quad_lens",
                                  "color_every_notation"])
def test_oracle_image_is_the_golden_exact_image(name):
    d = cmp.drawing(cmp.load_source(case(name)))
    exact = cmp.render_oracle(d).image
    reference = gs.load_reference(name, "exact")
    assert gs.pixel_diff(exact, reference).max() <= 1


FEATURES = ["hole_same_orientation_evenodd", "alpha_three_circles", "transform_rotate_scale_curves",
            "stroke_join_miter_polyline", "stroke_dash_even", "stroke_transform_nonuniform_circle"]


@pytest.mark.parametrize("name", FEATURES)
def test_cairo_agrees_with_skia_away_from_edges(name):
    if "cairo" not in cmp.available_references():
        pytest.skip("cairo (cairocffi or pycairo) is not installed")
    d = cmp.drawing(cmp.load_source(case(name)))
    assert flat_agreement(cmp.cairo_drawing(d)(), gs.load_expected(name)) <= 1


@pytest.mark.parametrize("name", ["lines_star5", "alpha_three_circles",
                                  "stroke_join_miter_polyline"])
def test_aggdraw_agrees_with_skia_away_from_edges(name):
    pytest.importorskip("aggdraw")
    d = cmp.drawing(cmp.load_source(case(name)))
    notes = []
    image = cmp.aggdraw_drawing(d, notes)()
    assert flat_agreement(image, gs.load_expected(name)) <= 2  # its own 8-bit blending
    assert not [n for n in notes if "fill rule" in n or "dash" in n]


def test_aggdraw_names_what_it_cannot_draw():
    pytest.importorskip("aggdraw")
    notes = []
    cmp.aggdraw_drawing(cmp.drawing(cmp.load_source(case("stroke_dash_even"))), notes)()
    cmp.aggdraw_drawing(cmp.drawing(cmp.load_source(case("hole_same_orientation_evenodd"))),
                        notes)()
    assert any("dash" in n for n in notes) and any("fill rule" in n for n in notes)


SVG = ('<svg xmlns="http://www.w3.org/2000/svg" width="32" height="24" viewBox="0 0 16 12">'
       '<rect x="1" y="1" width="8" height="6" rx="2" fill="#1f77b4"/>'
       '<circle cx="11" cy="7" r="4" fill="#d62728" fill-opacity="0.6"/></svg>')


def test_svg_input_goes_through_skia_svgdom(tmp_path):
    f = tmp_path / "a.svg"
    f.write_text(SVG)
    result = cmp.compare(f, references=["skia"], oracle=True, repeats=1)
    assert result.kind == "svg" and (result.width, result.height) == (32, 24)
    assert "SVGDOM" in result.renderings["skia"].notes[0]
    skia_image = result.renderings["skia"].image
    assert flat_agreement(skia_image, result.renderings["exact"].image) <= 1
    assert result.pairs[("bezraster", "exact")]["mean"] < result.pairs[("skia", "exact")]["mean"]


# --------------------------------------------------------------- the sheet

def test_sheet_shows_the_difference():
    result = cmp.compare(case("lines_triangle"), references=["skia"], repeats=1)
    ours = result.renderings["bezraster"]
    same = cmp.Comparison(result.source, "scene", result.width, result.height,
                          {"bezraster": ours, "skia": cmp.Rendering("skia", ours.image)},
                          {("bezraster", "skia"): cmp.metrics(ours.image, ours.image)})
    differs, identical = (cmp.sheet(c, "skia").to_array() for c in (result, same))
    assert differs.shape == identical.shape and differs.shape[1] >= 760
    heat = cmp.heat_colors(np.arange(1, 256))  # every nonzero difference's color
    palette = {tuple(c) for c in heat}

    def heat_pixels(img):
        rgb = img[..., :3].reshape(-1, 3)
        return sum(tuple(p) in palette for p in rgb[::7])
    # the identical sheet shows the color bar only; the other also its heat map
    assert heat_pixels(differs) > heat_pixels(identical) > 0


def test_heat_colors_scale():
    c = cmp.heat_colors(np.array([0, 1, 255]))
    assert tuple(c[0]) == (0, 0, 0) and tuple(c[-1]) == tuple(cmp.HEAT_STOPS[-1].astype(int))
    assert c[1].sum() > 0


# --------------------------------------------------------------- the command

def run(*args):
    return CliRunner().invoke(compare_command, [str(a) for a in args])


def test_command_writes_one_sheet_per_reference_and_json(tmp_path):
    out = tmp_path / "sheet.png"
    r = run(case("lines_star5"), "-o", out, "--json", "--repeats", "1")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    refs = cmp.available_references()
    assert doc["sheets"] == list(sheet_names(str(out), refs).values())
    for f in doc["sheets"]:
        with Image.open(f) as im:
            assert im.size[0] >= 760 and im.mode == "RGBA"
    pairs = {(p["a"], p["b"]): p for p in doc["comparisons"]}
    assert set(pairs) == {("bezraster", n) for n in refs}
    assert pairs[("bezraster", "skia")]["max"] > 0 and doc["renderers"]["skia"]["seconds"] > 0


def test_command_oracle_adds_the_exact_image(tmp_path):
    out = tmp_path / "s.png"
    r = run(case("lines_star5"), "-o", out, "--oracle", "--reference", "skia", "--json",
            "--repeats", "1")
    assert r.exit_code == 0, r.output
    pairs = {(p["a"], p["b"]): p for p in json.loads(r.stdout)["comparisons"]}
    assert pairs[("bezraster", "exact")]["mean"] < pairs[("skia", "exact")]["mean"]
    with Image.open(out) as im:
        assert im.size[1] > 700  # two rows of panels


def test_oracle_is_refused_for_strokes_and_without_shapely(tmp_path, monkeypatch):
    out = tmp_path / "s.png"
    r = run(case("stroke_defaults"), "-o", out, "--oracle")
    assert r.exit_code == 2 and "fill-only" in r.output and not out.exists()
    real = cmp.importlib.util.find_spec
    monkeypatch.setattr(cmp.importlib.util, "find_spec",
                        lambda name, *a: None if name == "shapely" else real(name, *a))
    r = run(case("lines_star5"), "-o", out, "--oracle")
    assert r.exit_code == 2 and "needs shapely" in r.output and not out.exists()


@pytest.mark.parametrize("content,message", [
    (None, "cannot read"),
    ("", "not a JSON scene"),
    ("{not json", "not a JSON scene"),
    ('{"width": -4, "height": 8, "shapes": []}', "width"),
    ("<svg", "not well-formed XML"),
])
def test_command_refuses_bad_input_without_writing(tmp_path, content, message):
    f = tmp_path / ("in.svg" if content and content.startswith("<") else "in.json")
    if content is not None:
        f.write_text(content)
    out = tmp_path / "s.png"
    r = run(f, "-o", out)
    assert r.exit_code == 2, r.output
    assert message in r.output and not out.exists() and not list(tmp_path.glob("*.png"))


def test_command_usage_errors():
    assert run(case("lines_star5")).exit_code == 2                     # no -o
    assert run(case("lines_star5"), "-o", "x.png", "--scale", "0").exit_code == 2
    assert run(case("lines_star5"), "-o", "x.png", "--reference", "gdi").exit_code == 2
