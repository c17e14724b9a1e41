"""The explanatory figures (bezraster.figures): they render, they match their
regression images, what they print is right, and the CLI refuses bad options.

Regression images
-----------------
docs/figures/<name>.png, the documentation's pictures, is bezraster's own
rendering of each figure's default, and the regression image too (one copy).
Rewrite them after an intended change with ``--regen-figures`` (or
BEZRASTER_REGEN_FIGURES=1, or ``bezraster figure all -o docs/figures``),
look at them, and commit them.

The comparison is near-exact: every pixel within MAX_LEVELS (of 255,
premultiplied, any channel) and at most MAX_CHANGED_FRACTION of the pixels
different at all.  Measured: redrawing each figure at scale 1 + 1e-9 (every
coordinate moved by up to ~1e-6 px, a million times what float rounding
differences between machines do) changes at most 1 level on at most 32
pixels of ~480 000; at scale 1 + 1e-6 (moves of ~1e-3 px) at most 2 levels
on at most 0.46% of the pixels.  So the bounds (2 levels, 0.5%) pass any
float noise and a 1e-3 px drift, and ``test_float_noise_stays_within_the_bounds``
re-measures the first case on every run.  Real changes are far outside:
``test_a_changed_figure_fails`` moves a control point by one unit, changes a
title, a step count, a timing, the circle constant by 0.1%, and each fails.

Getting there needed two fixes in the figures, found by this measurement:
strokes of exactly 1 device px sit on the hairline switch (a 1x figure with
1 px lines flipped between hairline and true stroke under a 1e-12 change:
54 levels), and dashes on whole-pixel rectangles could end exactly on a
corner (a miter drawn or not: 14 levels).  See style.HAIR and Drawing.rect.
"""

from __future__ import annotations

import math
import os
import re
from itertools import combinations
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import given, settings, strategies as st
from PIL import Image

import bezraster as br
from bezraster import figures
from bezraster.figures.cli import figure as figure_command
from bezraster.figures.make_docs import DOCS
from bezraster.figures.motion import DEFAULT_POINTS as MOTION_POINTS
from bezraster.figures.shape_grid import DEFAULT_CURVES, TITLES
from bezraster.path import CIRCLE_K
from goldens.support import heat_map, pixel_diff

HERE = Path(__file__).resolve().parent
REGRESSION_DIR = HERE.parent / "docs" / "figures"  # the documentation's pictures
FAILURES_DIR = HERE.parent / "golden-failures" / "figures"

MAX_LEVELS = 2
MAX_CHANGED_FRACTION = 0.005

#: name -> function of scale drawing that figure's default (as in make_docs).
FIGURES = {
    "anatomy": lambda scale=1.0: figures.anatomy(scale=scale),
    "anatomy-casteljau": lambda scale=1.0: figures.anatomy(t=0.4, ticks=10, scale=scale),
    "shapes": lambda scale=1.0: figures.shapes(scale=scale),
    "motion": lambda scale=1.0: figures.motion(scale=scale),
    "easing": lambda scale=1.0: figures.easing(scale=scale),
    "circle": lambda scale=1.0: figures.circle(scale=scale),
}


def _regen_requested(config) -> bool:
    return bool(config.getoption("--regen-figures", default=False)) or \
        os.environ.get("BEZRASTER_REGEN_FIGURES", "") not in ("", "0")


@pytest.fixture(scope="module")
def rendered(request):
    """Each figure's default, drawn once for the module (and written to
    docs/figures/ first when regeneration is asked for)."""
    out = {name: fn() for name, fn in FIGURES.items()}
    if _regen_requested(request.config):
        REGRESSION_DIR.mkdir(exist_ok=True)
        for name, canvas in out.items():
            canvas.save(REGRESSION_DIR / f"{name}.png")
    return out


def load_regression(name: str) -> np.ndarray:
    path = REGRESSION_DIR / f"{name}.png"
    if not path.exists():
        pytest.fail(f"{path} is missing: run pytest tests/test_figures.py --regen-figures")
    return np.asarray(Image.open(path).convert("RGBA"))


def problems(expected: np.ndarray, actual: np.ndarray) -> list[str]:
    """What is wrong with ``actual`` against the regression image (empty: a match)."""
    if expected.shape != actual.shape:
        return [f"size {actual.shape[1]} x {actual.shape[0]}, expected "
                f"{expected.shape[1]} x {expected.shape[0]}"]
    diff = pixel_diff(expected, actual)
    out = []
    if diff.max() > MAX_LEVELS:
        out.append(f"a pixel differs by {diff.max()} levels (bound {MAX_LEVELS})")
    changed = np.count_nonzero(diff) / diff.size
    if changed > MAX_CHANGED_FRACTION:
        out.append(f"{changed:.3%} of the pixels differ (bound {MAX_CHANGED_FRACTION:.1%})")
    return out


def write_failure(name: str, expected: np.ndarray, actual: np.ndarray) -> Path:
    """expected | actual | heat map of the difference, side by side."""
    FAILURES_DIR.mkdir(parents=True, exist_ok=True)
    h = max(expected.shape[0], actual.shape[0])
    panels = [expected, actual]
    if expected.shape == actual.shape:
        panels.append(heat_map(pixel_diff(expected, actual)))
    sheet = Image.new("RGBA", (sum(p.shape[1] for p in panels), h), "white")
    x = 0
    for p in panels:
        sheet.paste(Image.fromarray(np.ascontiguousarray(p[..., :4] if p.shape[-1] == 4 else p)),
                    (x, 0))
        x += p.shape[1]
    path = FAILURES_DIR / f"{name}.png"
    sheet.save(path)
    return path


# ------------------------------------------------------------------ regression

@pytest.mark.parametrize("name", list(FIGURES))
def test_figure_matches_its_regression_image(rendered, name):
    expected, actual = load_regression(name), rendered[name].to_array()
    found = problems(expected, actual)
    if found:
        path = write_failure(name, expected, actual)
        pytest.fail(f"{name}: " + "; ".join(found) + f" (see {path})")


@pytest.mark.parametrize("name", list(FIGURES))
def test_float_noise_stays_within_the_bounds(rendered, name):
    nudged = FIGURES[name](scale=1.0 + 1e-9).to_array()
    diff = pixel_diff(rendered[name].to_array(), nudged)
    assert problems(rendered[name].to_array(), nudged) == []
    assert diff.max() <= 1 and np.count_nonzero(diff) <= 64  # as measured (docstring)


CHANGED = {
    "anatomy: P1 moved by one unit": (
        "anatomy", lambda: figures.anatomy(((40, 50), (91, 290), (330, 320), (380, 70)))),
    "anatomy: another title": (
        "anatomy", lambda: figures.anatomy(title="Anatomy of a cubic Bezier curve")),
    "anatomy-casteljau: t = 0.41": (
        "anatomy-casteljau", lambda: figures.anatomy(t=0.41, ticks=10)),
    "shapes: the loop a little wider": (
        "shapes", lambda: figures.shapes(DEFAULT_CURVES[:4] + (
            ((0, 0), (132, 100), (-32, 100), (100, 0)),) + DEFAULT_CURVES[5:])),
    "motion: 15 steps": ("motion", lambda: figures.motion(steps=15)),
    "easing: ease-in": ("easing", lambda: figures.easing("ease-in")),
    "circle: k 0.1% larger": ("circle", lambda: figures.circle(k=CIRCLE_K * 1.001)),
}


@pytest.mark.parametrize("case", list(CHANGED))
def test_a_changed_figure_fails(case):
    name, draw = CHANGED[case]
    assert problems(load_regression(name), draw().to_array()), f"{case} passed the comparison"


# ------------------------------------------------------------------- quality

@pytest.mark.parametrize("name", list(FIGURES))
def test_labels_do_not_overlap_and_stay_inside(rendered, name):
    canvas = rendered[name]
    labels = canvas.figure_labels
    assert len(labels) >= 5
    for text, (x0, y0, x1, y1) in labels:
        assert 0 <= x0 < x1 <= canvas.width and 0 <= y0 < y1 <= canvas.height, text
    for (ta, a), (tb, b) in combinations(labels, 2):
        w = min(a[2], b[2]) - max(a[0], b[0])
        h = min(a[3], b[3]) - max(a[1], b[1])
        assert w <= 0 or h <= 0, f"{name}: labels {ta!r} and {tb!r} overlap"


@pytest.mark.parametrize("name", list(FIGURES))
def test_2x_is_the_same_figure_with_twice_the_pixels(rendered, name):
    one, two = rendered[name], FIGURES[name](scale=2.0)
    assert (two.width, two.height) == (2 * one.width, 2 * one.height)
    assert [t for t, _ in two.figure_labels] == [t for t, _ in one.figure_labels]
    assert np.allclose([b for _, b in two.figure_labels], [b for _, b in one.figure_labels])
    # Averaged down to 1x it looks like the 1x figure (edges differ a little).
    small = two.to_array().astype(float).reshape(one.height, 2, one.width, 2, 4).mean(axis=(1, 3))
    assert np.abs(small - one.to_array()).mean() < 1.5


@pytest.mark.parametrize("name", ["anatomy", "anatomy-casteljau"])
def test_anatomy_labels_keep_off_the_curve(rendered, name):
    canvas = rendered[name]
    curve = canvas.figure_data["curve"]  # 257 samples, logical px
    dense = np.concatenate([np.linspace(p, q, 8) for p, q in zip(curve[:-1], curve[1:])])
    for text, (x0, y0, x1, y1) in canvas.figure_labels:
        inside = (dense[:, 0] > x0 - 1) & (dense[:, 0] < x1 + 1) & \
                 (dense[:, 1] > y0 - 1) & (dense[:, 1] < y1 + 1)
        assert not inside.any(), f"label {text!r} covers the curve"


def _texts(canvas) -> list[str]:
    return [t for t, _ in canvas.figure_labels]


# ------------------------------------------------------------------- anatomy

def test_anatomy_labels_every_point_with_its_coordinates():
    pts = [(40, 50), (90, 290), (330, 320), (380, 70)]
    texts = _texts(figures.anatomy(pts))
    for i, (x, y) in enumerate(pts):
        assert f"P{i}  ({x}, {y})" in texts
    assert "origin" in texts and "destination" in texts and texts.count("control point") == 2


def test_anatomy_prints_the_postscript_coefficients():
    # The seed document's formulas, computed here independently.
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = pts = [(10, 20), (35, 180), (240, 150), (260, 5)]
    cx, cy = 3 * (x1 - x0), 3 * (y1 - y0)
    bx, by = 3 * (x2 - x1) - cx, 3 * (y2 - y1) - cy
    ax, ay = x3 - x0 - cx - bx, y3 - y0 - cy - by
    texts = _texts(figures.anatomy(pts))
    fmt = lambda v: str(v).replace("-", "\u2212")
    for name, (vx, vy) in zip("abc", ((ax, ay), (bx, by), (cx, cy))):
        i = texts.index(name)
        assert texts[i + 1:i + 3] == [fmt(vx), fmt(vy)], name


def test_anatomy_de_casteljau_point_is_on_the_curve():
    pts = np.array([(40, 50), (90, 290), (330, 320), (380, 70)], float)
    t = 0.3
    expected = sum(math.comb(3, i) * t ** i * (1 - t) ** (3 - i) * pts[i] for i in range(4))
    texts = _texts(figures.anatomy(pts, t=t))
    label = next(s for s in texts if s.startswith("B(0.3)"))
    x, y = (float(v.replace("\u2212", "-")) for v in re.findall(r"[\u2212\d.]+", label)[1:])
    assert abs(x - expected[0]) < 0.006 and abs(y - expected[1]) < 0.006


@pytest.mark.parametrize("pts, name", [
    ([(0, 0), (100, 60)], "linear"),
    ([(0, 0), (0, 100), (100, 100)], "quadratic"),
    ([(0, 0), (30, 120), (100, 150), (160, -40), (220, 60), (260, 10)], "quintic"),
])
def test_anatomy_draws_any_degree(pts, name):
    canvas = figures.anatomy(pts, t=0.5, ticks=4)
    texts = _texts(canvas)
    assert texts[0] == f"Anatomy of a {name} B\u00e9zier curve"
    assert all(any(s.startswith(f"P{i}  ") for s in texts) for i in range(len(pts)))
    assert "B(0.5)" in " ".join(texts)


@pytest.mark.parametrize("kwargs, message", [
    ({"t": 1.5}, "t=1.5"), ({"t": float("nan")}, "t=nan"), ({"ticks": -1}, "ticks=-1"),
    ({"ticks": 2.5}, "ticks=2.5"), ({"points": [(0, 0)]}, "at least 2"),
    ({"scale": 0}, "scale=0"), ({"width": 50}, "width=50"),
])
def test_anatomy_refuses_bad_arguments(kwargs, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        figures.anatomy(**kwargs)


# -------------------------------------------------------------------- shapes

def test_shapes_titles_are_the_computed_kinds():
    texts = _texts(figures.shapes())
    titles = [TITLES[k] for k in
              ("arch", "one bend", "two bends", "cusp", "loop", "collinear")]
    assert [s for s in texts if s in titles] == titles
    # Same panels, other order: the titles follow the curves, not the slots.
    flipped = figures.shapes(DEFAULT_CURVES[::-1])
    assert [s for s in _texts(flipped) if s in titles] == titles[::-1]


def test_shapes_explain_the_kind_with_its_parameters():
    texts = _texts(figures.shapes())
    loop = ((0, 0), (130, 100), (-30, 100), (100, 0))
    t1, t2 = br.shapes.self_intersection(loop)
    assert f"B(t) crosses itself: t = {t1:.2f} and {t2:.2f}" in texts
    assert "B\u2032(t) = 0 at t = 0.5" in texts


# -------------------------------------------------------------------- motion

def _arc_lengths(points, ts, samples: int = 20000) -> np.ndarray:
    """Arc length between consecutive parameters, independently: a dense
    polyline from the Bernstein form (error ~ (step / samples)^2)."""
    p = np.asarray(points, float)
    out = []
    for a, b in zip(ts[:-1], ts[1:]):
        t = np.linspace(a, b, samples + 1)[:, None]
        u = 1 - t
        q = u ** 3 * p[0] + 3 * u * u * t * p[1] + 3 * u * t * t * p[2] + t ** 3 * p[3]
        out.append(np.hypot(*np.diff(q, axis=0).T).sum())
    return np.array(out)


def test_motion_arc_length_ticks_are_equally_spaced():
    pts = MOTION_POINTS
    even_t, even_s = figures.motion_ticks(pts, 16)
    steps = _arc_lengths(pts, even_s)
    step = steps.sum() / 16
    assert np.abs(steps - step).max() <= 1e-3 * step
    # ... and equal steps of t are not: the test can tell.
    uneven = _arc_lengths(pts, even_t)
    assert uneven.max() / uneven.min() > 2.5


@settings(deadline=None, max_examples=25)
@given(st.lists(st.tuples(st.integers(-300, 300), st.integers(-300, 300)), min_size=4,
                max_size=4, unique=True),
       st.integers(2, 40))
def test_motion_ticks_equally_spaced_on_random_cubics(pts, steps):
    even_s = figures.motion_ticks(pts, steps)[1]
    lengths = _arc_lengths(pts, even_s, 4000)
    step = lengths.sum() / steps
    assert np.abs(lengths - step).max() <= 1e-3 * step


def test_motion_ticks_at_a_cusp():
    cusp = ((0, 0), (100, 100), (0, 100), (100, 0))
    even_s = figures.motion_ticks(cusp, 10)[1]
    lengths = _arc_lengths(cusp, even_s)
    assert np.abs(lengths - lengths.mean()).max() <= 1e-3 * lengths.mean()


def test_motion_still_draws_the_ticks_it_reports():
    canvas = figures.motion(steps=12)
    even_t, even_s = figures.motion_ticks(MOTION_POINTS, 12)
    got_t, got_s = canvas.figure_data["ticks"]
    assert np.array_equal(got_t, even_t) and np.array_equal(got_s, even_s)


def test_motion_frames_move_and_save_as_gif_and_apng(tmp_path):
    frames = figures.motion_frames(frames=6, width=400, height=260)
    assert len(frames) == 6 and all((f.width, f.height) == (400, 260) for f in frames)
    a = [f.to_array() for f in frames]
    assert all(np.any(x != y) for x, y in zip(a, a[1:]))  # every frame differs
    for ext in ("gif", "apng"):
        figures.save(frames, tmp_path / f"m.{ext}", duration=1.2)
        im = Image.open(tmp_path / f"m.{ext}")
        assert im.n_frames == 6 and im.is_animated
        assert im.format == ("GIF" if ext == "gif" else "PNG")
        assert im.info["duration"] == 200


# -------------------------------------------------------------------- easing

def test_easing_names_and_css_notation():
    assert figures.parse_timing("ease") == ("ease", (0.25, 0.1, 0.25, 1.0))
    assert figures.parse_timing("cubic-bezier(0.1, -0.5, 0.9, 1.5)") == \
        ("", (0.1, -0.5, 0.9, 1.5))
    assert figures.parse_timing([0.42, 0, 1, 1]) == ("", (0.42, 0.0, 1.0, 1.0))
    for bad in ("cubic-bezier(1.2, 0, 0.5, 1)", "bouncy", "0.1, 0.2, 0.3", (0, 0, 1)):
        with pytest.raises(ValueError):
            figures.parse_timing(bad)


def test_easing_still_and_frames_render():
    still = figures.easing("ease-in-out")
    assert "Easing: ease-in-out = cubic-bezier(0.42, 0, 0.58, 1)" in _texts(still)
    over = figures.easing("cubic-bezier(0.5, -0.6, 0.4, 1.6)")  # overshoots both ways
    assert "\u22120.6" in _texts(over) and "1.6" in _texts(over)
    frames = figures.easing_frames("ease", frames=4)
    assert len(frames) == 4


# -------------------------------------------------------------------- circle

def independent_max_error(k: float) -> float:
    """max | |B(t)| - 1 | by dense sampling of the Bernstein form (spacing
    5e-7: the sampled maximum is within ~1e-15 of the true one)."""
    t = np.linspace(0.0, 1.0, 2_000_001)
    u = 1.0 - t
    x = u ** 3 + 3 * u * u * t + 3 * u * t * t * k
    y = 3 * u * u * t * k + 3 * u * t * t + t ** 3
    return float(np.abs(np.hypot(x, y) - 1.0).max())


def test_circle_prints_the_measured_maximum_error():
    canvas = figures.circle()
    expected = independent_max_error(CIRCLE_K)
    printed = [s for s in _texts(canvas) if s.startswith("maximum radial error")]
    assert printed == [f"maximum radial error {expected * 100:.5f}% of the radius (limit 0.06%)"]
    assert f"{expected * 100:.5f}%" in _texts(canvas)  # at each peak of the plot
    assert expected * 100 < 0.06 and abs(expected - 2.7253e-4) < 1e-8
    assert abs(figures.radial_error().max_error - expected) < 1e-12


@pytest.mark.parametrize("k", [0.55, 0.5519, 0.56])
def test_circle_error_for_other_constants(k):
    assert abs(figures.radial_error(k).max_error - independent_max_error(k)) < 1e-12


def test_circle_cli_prints_the_same_error(tmp_path):
    result = CliRunner().invoke(figure_command, ["circle", "-o", str(tmp_path / "c.png")])
    assert result.exit_code == 0, result.output
    expected = independent_max_error(CIRCLE_K)
    assert f"maximum radial error {expected * 100:.5f}%" in result.stdout


# ----------------------------------------------------------------------- CLI

@pytest.mark.parametrize("args, size", [
    (["anatomy", "--t", "0.3", "--ticks", "8", "--points", "0,0 50,90 120,80 160,0"],
     (880, 556)),
    (["anatomy", "--scale", "2"], (1760, 1080)),
    (["shapes", "--columns", "2", "--points", "0,0 20,85 80,85 100,0 / 0,0 100,100 0,100 100,0"],
     None),
    (["motion", "--steps", "8", "--width", "600", "--height", "300"], (600, 300)),
    (["easing", "--timing", "cubic-bezier(0.3, 0, 0.2, 1)"], (880, 450)),
    (["circle", "--width", "700", "--height", "320"], (700, 320)),
])
def test_cli_writes_a_still(tmp_path, args, size):
    out = tmp_path / "f.png"
    result = CliRunner().invoke(figure_command, [args[0], "-o", str(out), *args[1:]])
    assert result.exit_code == 0, result.output
    im = Image.open(out)
    assert im.format == "PNG" and not getattr(im, "is_animated", False)
    if size:
        assert im.size == size


@pytest.mark.parametrize("name, ext, extra", [
    ("motion", "gif", []), ("motion", "apng", ["--frames", "5"]),
    ("easing", "gif", ["--frames", "5", "--duration", "0.5"]),
    ("easing", "png", ["--animate", "--frames", "3"]),
])
def test_cli_writes_an_animation(tmp_path, name, ext, extra):
    out = tmp_path / f"a.{ext}"
    result = CliRunner().invoke(figure_command, [name, "-o", str(out), *extra])
    assert result.exit_code == 0, result.output
    im = Image.open(out)
    assert im.is_animated and im.n_frames == (48 if "--frames" not in extra else
                                              int(extra[extra.index("--frames") + 1]))


@pytest.mark.parametrize("args, message", [
    (["anatomy", "--t", "1.5"], "t=1.5 must be a number in [0, 1]"),
    (["anatomy", "--ticks", "-3"], "ticks=-3"),
    (["anatomy", "--points", "1,2,3 4,5"], "--points: every point needs exactly two numbers"),
    (["anatomy", "--points", "a,b c,d"], "--points"),
    (["anatomy", "--scale", "0"], "scale=0.0 must be a number in (0, 8]"),
    (["anatomy", "--width", "10"], "width=10.0"),
    (["shapes", "--t", "0.5"], "--t does not apply to the shapes figure"),
    (["shapes", "--points", "0,0 1,1 2,0"], "a cubic needs 4"),
    (["circle", "--timing", "ease"], "--timing does not apply to the circle figure"),
    (["circle", "--k", "-1"], "k=-1.0"),
    (["motion", "--frames", "5"], "--frames applies to animations"),
    (["easing", "--duration", "2"], "--duration applies to animations"),
    (["easing", "--timing", "cubic-bezier(1.2, 0, 0.5, 1)", "--frames", "4"], "x1=1.2"),
    (["easing", "--timing", "wobbly"], "not a CSS keyword"),
    (["all", "--t", "0.5"], "--t does not apply to the all figure"),
])
def test_cli_refuses_bad_options_and_writes_nothing(tmp_path, args, message):
    ext = ".gif" if args[0] == "easing" and "--frames" in args else ".png"
    out = tmp_path / ("out" + ext)
    result = CliRunner().invoke(figure_command, [args[0], "-o", str(out), *args[1:]])
    assert result.exit_code == 2, result.output
    assert message in result.output
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name, filename, message", [
    ("circle", "c.jpg", "written as .png, not '.jpg'"),
    ("motion", "m.webp", "an animation is written as .gif or .apng or .png"),
    ("anatomy", "missing/a.png", "the folder does not exist"),
])
def test_cli_refuses_bad_output_names(tmp_path, name, filename, message):
    args = [name, "-o", str(tmp_path / filename)] + (["--animate"] if name == "motion" else [])
    result = CliRunner().invoke(figure_command, args)
    assert result.exit_code == 2 and message in result.output
    assert list(tmp_path.iterdir()) == []


def test_cli_unknown_figure_is_a_usage_error(tmp_path):
    result = CliRunner().invoke(figure_command, ["teapot", "-o", str(tmp_path / "t.png")])
    assert result.exit_code == 2 and "teapot" in result.output
    assert list(tmp_path.iterdir()) == []


def test_cli_all_writes_the_documentation_set(tmp_path):
    result = CliRunner().invoke(figure_command, ["all", "-o", str(tmp_path / "docs")])
    assert result.exit_code == 0, result.output
    names = sorted(p.name for p in (tmp_path / "docs").iterdir())
    assert names == sorted(name for name, _, _ in DOCS)
    assert Image.open(tmp_path / "docs" / "motion.gif").n_frames == 48
