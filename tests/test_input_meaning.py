"""What inputs mean: colour strings out of range, font-relative SVG units,
the tolerance's bounds, and one policy for numbers at every entry point."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import example, given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster.tools.cli import main
from bezraster.color import parse_color

# ------------------------------------------------------------------ colours
# CSS clamps what is out of range (CSS Color 3, 4.2.1 and 4.2.4): rgb()
# components to 0..255, hsl() saturation and lightness to 0..100%.
OUT_OF_RANGE = {
    "rgb(300,0,0)": (255, 0, 0),          # drew (44, 1, 0): 300 wrapped modulo 256
    "rgb(999,999,999)": (255, 255, 255),  # drew (231, 231, 231)
    "rgb(200%, 0%, 300%)": (255, 0, 255),
    "hsl(0,200%,50%)": (255, 0, 0),       # drew (127, 131, 255)
    "hsl(120, 100%, 150%)": (255, 255, 255),
    "hsl(240, 500%, 40%)": (0, 0, 204),
    "rgb(-5, 300, 0)": (0, 255, 0),       # refused by Canvas, clamped by SVG
    "hsl(-120, 100%, 50%)": (0, 0, 255),  # hue wraps
    "hsl(600, 100%, 50%)": (0, 0, 255),   # svgelements drew (0, 0, 255) at 600, grey at 720
    "hsl(720, 50%, 50%)": (191, 64, 64),
    # rgba() once went to Pillow, which takes its alpha in 0..255 and does not
    # clamp its channels: "rgba(300,0,0,2)" was r=1.18 at alpha 2/255.
    "rgba(300, 0, 0, 2)": (255, 0, 0),
    "rgba(0 300 0 / 150%)": (0, 255, 0),
    "hsla(240, 200%, 50%, 7)": (0, 0, 255),
}


# Alpha in CSS is 0..1 or a percentage, clamped (Pillow read "0.5" as refused
# and "2" as 2/255).  Drawn over white, so the alpha shows in the pixel.
ALPHAS = {
    "rgba(0, 0, 0, 0.5)": 0.5, "rgba(0 0 0 / 25%)": 0.25, "hsla(0, 0%, 0%, 0.75)": 0.75,
    "rgba(0, 0, 0, -1)": 0.0, "rgb(0 0 0 / 2)": 1.0, "#00000080": 128 / 255,
}


@pytest.mark.parametrize("text", sorted(ALPHAS))
def test_alpha_is_css_alpha_at_every_entry_point(text):
    assert parse_color(text)[3] == pytest.approx(ALPHAS[text])
    scene = {"width": 4, "height": 4, "background": "white",
             "shapes": [{"path": "M 0 0 H 4 V 4 H 0 Z", "fill": text}]}
    svg = ('<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4">'
           f'<rect width="4" height="4" fill="white"/><rect width="4" height="4" fill="{text}"/></svg>')
    expected = round(255 * (1 - ALPHAS[text]))
    for canvas in (br.render(scene), br.render_svg(svg)):
        assert abs(_pixel(canvas)[0] - expected) <= 1, text


def _pixel(canvas) -> tuple:
    return tuple(int(v) for v in canvas.to_array()[1, 1, :3])


def _by_canvas_background(text):
    return _pixel(br.Canvas(4, 4, background=text))


def _by_canvas_fill(text):
    return _pixel(br.Canvas(4, 4).fill(br.Path.rect(0, 0, 4, 4), text))


def _by_canvas_stroke(text):
    return _pixel(br.Canvas(4, 4).stroke(br.Path().move_to(0, 1.5).line_to(4, 1.5), text, width=3))


def _by_scene(text):
    return _pixel(br.render({"width": 4, "height": 4, "background": text, "shapes": [
        {"path": "M 0 0 H 2 V 2 H 0 Z", "fill": text}]}))


def _by_render_background(text):
    return _pixel(br.render({"width": 4, "height": 4, "shapes": []}, background=text))


def _by_svg(text):
    return _pixel(br.render_svg(f'<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4">'
                                f'<rect width="4" height="4" fill="{text}"/></svg>'))


def _by_cli_background(text, tmp_path):
    from PIL import Image
    src = tmp_path / "s.json"
    src.write_text(json.dumps({"width": 4, "height": 4, "shapes": []}))
    out = tmp_path / "s.png"
    result = CliRunner().invoke(main, ["render", str(src), "-o", str(out), "--background", text])
    assert result.exit_code == 0, result.output
    return tuple(int(v) for v in np.asarray(Image.open(out))[1, 1, :3])


ENTRY_POINTS = [_by_canvas_background, _by_canvas_fill, _by_canvas_stroke, _by_scene,
                _by_render_background, _by_svg]


@pytest.mark.parametrize("text", sorted(OUT_OF_RANGE))
def test_out_of_range_colour_strings_clamp_as_css_does_at_every_entry_point(text, tmp_path):
    expected = OUT_OF_RANGE[text]
    r, g, b, a = parse_color(text)
    assert all(0.0 <= c <= 1.0 for c in (r, g, b, a)), (r, g, b, a)
    assert tuple(round(c * 255) for c in (r, g, b)) == expected
    got = {f.__name__: f(text) for f in ENTRY_POINTS}
    got["cli --background"] = _by_cli_background(text, tmp_path)
    assert set(got.values()) == {expected}, got


@settings(deadline=None, max_examples=60)
@given(st.integers(0, 2000), st.integers(0, 2000), st.integers(0, 2000))
def test_rgb_components_clamp_to_255(r, g, b):
    got = parse_color(f"rgb({r}, {g}, {b})")
    assert got == (min(r, 255) / 255, min(g, 255) / 255, min(b, 255) / 255, 1.0)


@settings(deadline=None, max_examples=60)
@given(st.integers(-1000, 1000), st.integers(-50, 400), st.integers(-50, 400))
@example(0, 100, 85)  # a random run found it: a channel of exactly 178.5
def test_hsl_out_of_range_is_the_clamped_colour_everywhere(h, s, lightness):
    import colorsys
    text = f"hsl({h}, {s}%, {lightness}%)"
    css = colorsys.hls_to_rgb((h % 360) / 360, min(max(lightness, 0), 100) / 100,
                              min(max(s, 0), 100) / 100)  # CSS: hue wraps, the rest clamps
    got = parse_color(text)
    assert max(abs(round(g * 255) - c * 255) for g, c in zip(got, css)) <= 0.5 + 1e-9
    # Quantised as the Canvas quantises (Skia: half up), not by Python's
    # round, which takes ties to even: hsl(0, 100%, 85%) has g = 178.5.
    assert _by_svg(text) == _by_canvas_fill(text) == tuple(int(g * 255 + 0.5) for g in got[:3])


def test_a_colour_equal_to_one_drawn_before_is_still_checked():
    """The colour memo is exact: (True, 0, 0) == (1, 0, 0) and hashes alike,
    but only the second is a colour (a cache by value once let the first
    through after the second had been drawn)."""
    canvas = br.Canvas(8, 8)
    square = br.Path().move_to(0, 0).line_to(8, 0).line_to(8, 8).line_to(0, 8).close()
    canvas.fill(square, (1, 0, 0))
    with pytest.raises(TypeError, match="not a color"):
        canvas.fill(square, (True, 0, 0))
    colour = (0.25, 0.5, 1.0, 0.5)
    canvas.fill(square, colour)
    memo = canvas.to_array()[0, 0].tolist()
    fresh = br.Canvas(8, 8)
    fresh.fill(square, (1, 0, 0)).fill(square, tuple(list(colour)))  # equal, not the same object
    assert memo == fresh.to_array()[0, 0].tolist()
    canvas.fill(square, "red").fill(square, (1.0, 0.0, 0.0))  # a 3-tuple of floats
    assert canvas.to_array()[0, 0].tolist() == [255, 0, 0, 255]
    with pytest.raises(ValueError, match="0..1"):
        canvas.fill(square, (1.5, 0.0, 0.0, 1.0))


# ------------------------------------------------------- one policy for numbers
LINE = br.Path().move_to(2, 2).line_to(10, 6)
SCENE = {"width": 8, "height": 8, "shapes": [{"path": "M 1 1 L 6 6", "stroke": "black"}]}
SVG = '<svg xmlns="http://www.w3.org/2000/svg" width="8" height="8"><rect width="4" height="4"/></svg>'


def _stroke(**kw):
    return lambda: br.Canvas(16, 16).stroke(LINE, "black", **kw)


# Every entry point that takes a number, each given a string and a bool
# where a number belongs.  Before the one policy, about half accepted them.
CUBIC = [(0, 0), (1, 2), (3, 2), (4, 0)]
NOT_NUMBERS = {
    "Canvas.stroke width='3'": _stroke(width="3"),
    "Canvas.stroke width=True": _stroke(width=True),
    "Canvas.stroke miter_limit='4'": _stroke(miter_limit="4"),
    "Canvas.stroke dash_offset=True": _stroke(dash=[2, 1], dash_offset=True),
    "Canvas.stroke dash=['2', 1]": _stroke(dash=["2", 1]),
    "Canvas.stroke dash=[True, 1]": _stroke(dash=[True, 1]),
    "Canvas.stroke tolerance='0.5'": _stroke(tolerance="0.5"),
    "Canvas.fill tolerance=True": lambda: br.Canvas(8, 8).fill(LINE, "black", tolerance=True),
    "Canvas.fill tolerance='0.5'": lambda: br.Canvas(8, 8).fill(LINE, "black", tolerance="0.5"),
    "Canvas.save tolerance=True": lambda: br.Canvas(2, 2).save("/nonexistent/x.png",
                                                               tolerance=True),
    "Path.stroked width='3'": lambda: LINE.stroked("3"),
    "Path.stroked tolerance=True": lambda: LINE.stroked(2, tolerance=True),
    "Path.line_to x='3'": lambda: br.Path().move_to(0, 0).line_to("3", 0),
    "Path.rect w=True": lambda: br.Path.rect(0, 0, True, 2),
    "Path.from_arrays points of strings": lambda: br.Path.from_arrays(
        [0, 1], [["0", "0"], ["1", "1"]]),
    "Path.from_arrays points of bools": lambda: br.Path.from_arrays(
        [0, 1], [[True, False], [False, True]]),
    "Path.transformed matrix with '2'": lambda: LINE.transformed(("2", 0, 0, 1, 0, 0)),
    "render tolerance=True": lambda: br.render(SCENE, tolerance=True),
    "render tolerance='0.1'": lambda: br.render(SCENE, tolerance="0.1"),
    "render scale='2'": lambda: br.render(SCENE, scale="2"),
    "render_svg tolerance=True": lambda: br.render_svg(SVG, tolerance=True),
    "render_svg scale='2'": lambda: br.render_svg(SVG, scale="2"),
    "render_svg width='8'": lambda: br.render_svg(SVG, width="8"),
    "coverage_mask tolerance=True": lambda: br.coverage_mask(LINE, 8, 8, tolerance=True),
    "flatten_curve points of strings": lambda: br.flatten.flatten_curve([["0", "0"], ["1", "1"]]),
    "parse_color ('1', '0', '0')": lambda: parse_color(("1", "0", "0")),
    "parse_color (True, False, False)": lambda: parse_color((True, False, False)),
    "Canvas background (1, 0, '0')": lambda: br.Canvas(2, 2, background=(1, 0, "0")),
    "Bezier.point t='0.5'": lambda: br.Bezier(CUBIC).point("0.5"),
    "Bezier.split t=True": lambda: br.Bezier(CUBIC).split(True),
    "Bezier.length tolerance='1e-9'": lambda: br.Bezier(CUBIC).length(tolerance="1e-9"),
    "Bezier.t_at_length s='1'": lambda: br.Bezier(CUBIC).t_at_length("1"),
}


@pytest.mark.parametrize("case", sorted(NOT_NUMBERS))
def test_strings_and_bools_are_not_numbers_anywhere(case):
    with pytest.raises(TypeError, match=r"not a number|must be numbers|is not a color"):
        NOT_NUMBERS[case]()


def test_the_batch_options_follow_the_same_policy(tmp_path):
    from bezraster.tools import batch
    src = tmp_path / "s.json"
    src.write_text(json.dumps(SCENE))
    job = batch.Job(str(src), "scene", str(tmp_path / "s.png"))
    outcome = batch.render_job(job, batch.Options(tolerance=True))
    assert outcome.refused and "tolerance=True is not a number" in outcome.error


def test_numpy_numbers_are_numbers():
    c = br.Canvas(16, 16).stroke(LINE, "black", width=np.float32(2), miter_limit=np.int64(4),
                                 dash=np.array([2.0, 1.0]), dash_offset=np.float64(0.5),
                                 tolerance=np.float64(0.05))
    assert c.to_array()[..., 3].any()
    assert parse_color((np.float64(1), np.int8(0), 0)) == (1.0, 0.0, 0.0, 1.0)
    br.Path().move_to(np.int32(1), np.float16(2)).line_to(3, 4)


# ------------------------------------------------------------------ tolerance
from bezraster.flatten import MAX_TOLERANCE, MIN_TOLERANCE, check_tolerance  # noqa: E402


def _ink(canvas) -> float:
    return canvas.to_array()[..., 3].astype(float).sum() / 255


def test_tolerance_has_an_upper_bound_everywhere(tmp_path):
    """A 16 px line stroked at tolerance 16001 drew nothing, silently."""
    assert check_tolerance(MAX_TOLERANCE) == MAX_TOLERANCE
    assert check_tolerance(MIN_TOLERANCE) == MIN_TOLERANCE
    line = br.Path().move_to(20, 32).line_to(36, 32)
    calls = [lambda t: br.Canvas(64, 64).stroke(line, "black", width=2, tolerance=t),
             lambda t: br.Canvas(64, 64).fill(br.Path.circle(32, 32, 20), "black", tolerance=t),
             lambda t: line.stroked(2, tolerance=t),
             lambda t: br.render(SCENE, tolerance=t),
             lambda t: br.render_svg(SVG, tolerance=t)]
    for call in calls:
        with pytest.raises(ValueError, match=f"tolerance must be .*<= {MAX_TOLERANCE:g}"):
            call(16001)
        with pytest.raises(ValueError, match="tolerance"):
            call(MAX_TOLERANCE * 1.0001)
        call(MAX_TOLERANCE)
    src = tmp_path / "s.json"
    src.write_text(json.dumps(SCENE))
    result = CliRunner().invoke(main, ["render", str(src), "-o", str(tmp_path / "s.png"),
                                       "--tolerance", "16001"])
    assert result.exit_code == 2 and "--tolerance" in result.output
    assert not (tmp_path / "s.png").exists()


@pytest.mark.parametrize("length", [16, 1, 0.1, 0.01])
def test_at_the_largest_tolerance_short_straight_strokes_are_drawn_whole(length):
    """The bound's reason: a straight stroke vanishes once the tolerance is
    about 1000 times its length (measured), and at MAX_TOLERANCE every
    stroke of 0.01 px or more is still drawn exactly (butt caps: a
    rectangle, which flattening cannot change)."""
    line = br.Path().move_to(20, 32).line_to(20 + length, 32)
    fine = _ink(br.Canvas(64, 64).stroke(line, "black", width=4))
    coarse = _ink(br.Canvas(64, 64).stroke(line, "black", width=4, tolerance=MAX_TOLERANCE))
    assert fine == pytest.approx(4 * length, abs=4 * 2 / 255)  # 8-bit rounding of 4 pixels
    assert coarse == pytest.approx(fine, rel=1e-6)
