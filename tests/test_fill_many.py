"""Canvas.fill_many, the checks cached on a Path, and display.play's runs.

The truth is Canvas.fill called on each path in turn: fill_many must give
the same pixels to the bit (it runs the same kernels in the same order),
directly, into a layer whose buffer grows between the paths, and under a
clip (where it fills one by one); display.play, which draws runs of fills
with it, must give what playing each operation alone gives.
"""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster import display as d
from bezraster.path import Path
from bezraster.raster import checked_arrays

pytestmark = pytest.mark.kernels

SIZE = 48


@st.composite
def curved_paths(draw, size=SIZE):
    """1-2 closed contours of 2-5 lines, quadratics or cubics, partly off the
    canvas sometimes (they overlap each other and themselves)."""
    coord = st.floats(-12, size + 12, allow_nan=False)
    path = Path()
    for _ in range(draw(st.integers(1, 2))):
        path.move_to(draw(coord), draw(coord))
        for _ in range(draw(st.integers(2, 5))):
            kind = draw(st.sampled_from(["line", "quad", "cubic"]))
            if kind == "line":
                path.line_to(draw(coord), draw(coord))
            elif kind == "quad":
                path.quad_to(*(draw(coord) for _ in range(4)))
            else:
                path.cubic_to(*(draw(coord) for _ in range(6)))
        path.close()
    return path


alpha = st.one_of(st.just(1.0), st.just(0.0), st.floats(0.0, 1.0))
colors = st.tuples(st.floats(0, 1), st.floats(0, 1), st.floats(0, 1), alpha)
rules = st.sampled_from(["nonzero", "evenodd"])
backgrounds = st.sampled_from([None, "white", (0.2, 0.6, 0.9, 0.5)])


def _one_by_one(canvas, paths, cols, fill_rules, antialias=True):
    for p, c, r in zip(paths, cols, fill_rules):
        canvas.fill(p, c, fill_rule=r, antialias=antialias)
    return canvas


@settings(deadline=None, max_examples=60)
@given(paths=st.lists(curved_paths(), min_size=1, max_size=6), data=st.data(),
       background=backgrounds, antialias=st.booleans())
def test_fill_many_is_fill_one_by_one_to_the_bit(paths, data, background, antialias):
    cols = data.draw(st.lists(colors, min_size=len(paths), max_size=len(paths)))
    fill_rules = data.draw(st.lists(rules, min_size=len(paths), max_size=len(paths)))
    ours = br.Canvas(SIZE, SIZE, background).fill_many(paths, cols, fill_rules, antialias)
    truth = _one_by_one(br.Canvas(SIZE, SIZE, background), paths, cols, fill_rules, antialias)
    np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())


@settings(deadline=None, max_examples=40)
@given(paths=st.lists(curved_paths(size=96), min_size=1, max_size=6), data=st.data(),
       opacity=st.floats(0.1, 1.0))
def test_fill_many_into_a_growing_layer_is_fill_one_by_one(paths, data, opacity):
    """The layer's buffer grows with what is drawn, so the paths are drawn at
    different offsets: fill_many cuts its runs where it grows, drawing each
    path at the offset one fill would.  (Drawing a run at the grown offset
    instead differs only where moving a point by a whole pixel rounds it,
    left of or above the layer's corner: no example found here shows it.)"""
    cols = data.draw(st.lists(colors, min_size=len(paths), max_size=len(paths)))
    ours, truth = br.Canvas(96, 96, "white"), br.Canvas(96, 96, "white")
    with ours.layer(opacity=opacity):
        ours.fill_many(paths, cols)
    with truth.layer(opacity=opacity):
        _one_by_one(truth, paths, cols, ["nonzero"] * len(paths))
    np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())


def test_a_layer_grown_between_paths_draws_each_at_its_own_offset():
    """Three small far-apart squares: the layer grows twice (the run is cut
    twice), and each square lands where one fill call puts it."""
    squares = [Path.rect(x, y, 3.3, 3.3) for x, y in ((40.2, 40.7), (2.5, 3.1), (90.6, 91.2))]
    ours, truth = br.Canvas(100, 100), br.Canvas(100, 100)
    with ours.layer(opacity=0.7):
        ours.fill_many(squares, "#3366cc")
    with truth.layer(opacity=0.7):
        for s in squares:
            truth.fill(s, "#3366cc")
    np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())
    assert (ours.to_premultiplied()[..., 3] > 0).sum() == 3 * 16


@settings(deadline=None, max_examples=20)
@given(paths=st.lists(curved_paths(), min_size=1, max_size=4), clip=curved_paths())
def test_fill_many_under_a_clip_is_fill_one_by_one(paths, clip):
    ours, truth = br.Canvas(SIZE, SIZE, "white"), br.Canvas(SIZE, SIZE, "white")
    for canvas in (ours, truth):
        canvas.clip(clip)
    ours.fill_many(paths, (0.9, 0.1, 0.3, 0.6))
    _one_by_one(truth, paths, [(0.9, 0.1, 0.3, 0.6)] * len(paths), ["nonzero"] * len(paths))
    np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())


def test_fill_many_with_gradients_blend_and_transform_falls_back_to_fill():
    g = br.LinearGradient((0, 0), (40, 0), [(0, "red"), (1, "blue")])
    paths = [Path.circle(20, 20, 12), Path.rect(5, 5, 30, 10)]
    for kw in ({}, {"blend": "multiply"}, {"transform": (1, 0, 0.3, 1, 2, 0)}):
        ours = br.Canvas(SIZE, SIZE, "white").fill_many(paths, [g, "#80ff0080"], **kw)
        truth = br.Canvas(SIZE, SIZE, "white")
        truth.fill(paths[0], g, **kw).fill(paths[1], "#80ff0080", **kw)
        np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())


def test_one_color_for_all_and_per_path_colors():
    paths = [Path.circle(10, 10, 6), Path.circle(30, 30, 9)]
    for one in ("teal", (0.5, 0.2, 0.1), (0.5, 0.2, 0.1, 0.5), np.array([0.1, 0.2, 0.3, 0.4])):
        ours = br.Canvas(SIZE, SIZE).fill_many(paths, one)
        truth = br.Canvas(SIZE, SIZE).fill(paths[0], one).fill(paths[1], one)
        np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())
    table = np.array([[1.0, 0, 0, 1], [0, 0, 1, 0.5]])  # an (n, 4) array: one row each
    ours = br.Canvas(SIZE, SIZE).fill_many(paths, table)
    truth = br.Canvas(SIZE, SIZE).fill(paths[0], table[0]).fill(paths[1], table[1])
    np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())
    assert br.Canvas(4, 4).fill_many([], "red").to_premultiplied().max() == 0


@pytest.mark.parametrize("paths, colors, kw, error, message", [
    ([Path.circle(5, 5, 3), "M 0 0 L 9 9"], "red", {}, TypeError,
     r"Canvas.fill_many: paths\[1\]: expected a bezraster.Path, got str"),
    ([Path.circle(5, 5, 3)] * 3, ["red", "blue"], {}, ValueError,
     r"Canvas.fill_many: 3 paths but 2 colors"),
    ([Path.circle(5, 5, 3)] * 2, ["red", "nocolor"], {}, ValueError,
     r"Canvas.fill_many: colors\[1\]: 'nocolor' is not a color"),
    ([Path.circle(5, 5, 3)] * 2, "red", {"fill_rule": ["nonzero", "odd"]}, ValueError,
     r"Canvas.fill_many: fill_rule\[1\]: fill_rule must be"),
    ([Path.circle(5, 5, 3), Path().move_to(1, 1).line_to(2e15, 3).line_to(1, 5)], "red", {},
     ValueError, r"Canvas.fill_many: paths\[1\]: path point 1 \(2000000000000000.0, 3.0\) is "
                 r"beyond"),
    ([Path.circle(5, 5, 3)], "red", {"tolerance": -1}, ValueError,
     r"Canvas.fill_many: tolerance"),
    ([Path.circle(5, 5, 3)], 7, {}, TypeError, r"Canvas.fill_many: colors must be one value"),
])
def test_bad_input_is_refused_by_index_before_anything_is_drawn(paths, colors, kw, error,
                                                                 message):
    canvas = br.Canvas(16, 16)
    with pytest.raises(error, match=message):
        canvas.fill_many(paths, colors, **kw)
    assert canvas.to_premultiplied().max() == 0


def test_the_fallback_names_the_index_it_stopped_at():
    canvas = br.Canvas(16, 16)
    canvas.clip(Path.rect(0, 0, 8, 8))
    with pytest.raises(ValueError, match=r"Canvas.fill_many: paths\[1\]: path point 0"):
        canvas.fill_many([Path.circle(5, 5, 3), Path().move_to(3e15, 0).line_to(1, 1)], "red")


# ----------------------------------------------------------- the path cache
def test_a_changed_path_is_checked_again():
    """The check is cached on the Path until it changes: after each kind of
    change the fill is that of a fresh path with the same contours."""
    def fresh(path):
        return Path.from_arrays(np.array(path.verbs), np.array(path.points))

    changes = [lambda p: p.line_to(40, 2), lambda p: p.close(),
               lambda p: p.move_to(1, 40).line_to(20, 47).line_to(3, 30),
               lambda p: p.extend(Path.circle(30, 30, 8)),
               lambda p: p.cubic_to(60, 60, -5, 50, 2, 2)]
    path = Path().move_to(2, 2).line_to(30, 6).line_to(12, 30)
    for change in changes:
        br.Canvas(SIZE, SIZE).fill(path, "black")  # cache the check
        change(path)
        for fill in (lambda c, p: c.fill(p, "black"), lambda c, p: c.fill_many([p], "black")):
            ours, truth = fill(br.Canvas(SIZE, SIZE), path), fill(br.Canvas(SIZE, SIZE),
                                                                    fresh(path))
            np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())
    assert checked_arrays(path, "test").points.shape == path.points.shape


def test_a_bad_point_is_refused_on_every_fill_not_just_the_first():
    path = Path().move_to(0, 0).line_to(1, -2e15).line_to(3, 3)
    for _ in range(2):
        with pytest.raises(ValueError, match=r"Canvas.fill: path point 1 "
                                             r"\(1.0, -2000000000000000.0\) is beyond"):
            br.Canvas(8, 8).fill(path, "red")


def test_an_unpickled_path_is_checked_again_with_read_only_arrays():
    path = Path.circle(10, 10, 6)
    br.Canvas(SIZE, SIZE).fill(path, "red")
    copy = pickle.loads(pickle.dumps(path))
    checked = checked_arrays(copy, "test")
    assert not checked.points.flags.writeable and not checked.verbs.flags.writeable
    np.testing.assert_array_equal(br.Canvas(SIZE, SIZE).fill(copy, "red").to_premultiplied(),
                                  br.Canvas(SIZE, SIZE).fill(path, "red").to_premultiplied())


def test_paths_wholly_outside_draw_nothing_and_are_still_checked():
    canvas = br.Canvas(16, 16)
    for x, y in ((-30, 4), (40, 4), (4, -30), (4, 40)):
        canvas.fill(Path.circle(x, y, 5), "red")
        canvas.fill_many([Path.circle(x, y, 5)], "red")
    assert canvas.to_premultiplied().max() == 0
    with pytest.raises(ValueError, match="beyond the supported range"):
        canvas.fill(Path().move_to(-30, 0).line_to(-2e15, 3).line_to(-25, 5), "red")


# ------------------------------------------------------------ display.play
def test_play_draws_runs_of_fills_as_one_by_one_and_refuses_by_place():
    good = [d.Fill(Path.circle(10 + 5 * i, 12, 7), (0.1 * i, 0.3, 0.8, 0.6), where=f"s[{i}]")
            for i in range(5)]
    bad = d.Fill(Path().move_to(0, 0).line_to(5e15, 3).line_to(4, 4), "red", where="s[bad]")
    ops = good[:2] + [bad] + good[2:] + [d.Stroke(Path.circle(20, 20, 9), "black"),
                                         d.Fill(Path.rect(2, 30, 20, 9), "#00f8", "evenodd")]
    refused = []
    ours, truth = br.Canvas(SIZE, SIZE, "white"), br.Canvas(SIZE, SIZE, "white")

    def refuse(where, exc):
        refused.append((where, str(exc)))

    d.play(ours, ops, refuse=refuse)
    for op in ops:  # each operation alone: no runs
        d.play(truth, [op], refuse=lambda where, exc: None)
    np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())
    assert refused == [("s[bad]", "Canvas.fill: path point 1 (5000000000000000.0, 3.0) is beyond "
                                  "the supported range of ±1e+15")]


def test_play_inside_layers_draws_runs_as_one_by_one():
    fills = tuple(d.Fill(Path.circle(6 + 9 * i, 6 + 7 * i, 5), (0.9, 0.4, 0.1, 0.7))
                  for i in range(5))
    ops = [d.Layer(fills, opacity=0.6), d.Layer(fills[::-1], clip=d.Clip(Path.circle(24, 24, 14)))]
    ours, truth = br.Canvas(SIZE, SIZE, "white"), br.Canvas(SIZE, SIZE, "white")
    d.play(ours, ops)
    with truth.layer(opacity=0.6):
        for f in fills:
            truth.fill(f.path, f.paint)
    with truth.saved():
        truth.clip(Path.circle(24, 24, 14))
        for f in fills[::-1]:
            truth.fill(f.path, f.paint)
    np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())


def test_play_runs_of_transformed_fills_as_one_by_one():
    """SVG's fills all carry a transform: a run maps each path as Canvas.fill
    does; a transform that throws the path out of range is refused by place."""
    shapes = [Path.circle(4, 4, 3), Path.rect(0, 0, 5, 3), Path.circle(2, 6, 2)]
    ops = [d.Fill(shapes[i % 3], (0.2 * i, 0.5, 0.9, 0.7), transform=(2, 0.3, -0.2, 1.5, 3 * i, 2),
                  where=f"s[{i}]") for i in range(6)]
    ops.insert(3, d.Fill(shapes[0], "red", transform=(1e15, 0, 0, 1, 0, 0), where="s[huge]"))
    refused = []
    ours, truth = br.Canvas(SIZE, SIZE, "white"), br.Canvas(SIZE, SIZE, "white")
    d.play(ours, ops, refuse=lambda where, exc: refused.append(where))
    for op in ops:
        d.play(truth, [op], refuse=lambda where, exc: None)
    np.testing.assert_array_equal(ours.to_premultiplied(), truth.to_premultiplied())
    assert refused == ["s[huge]"]


def test_svg_draws_runs_of_fills_with_fill_many(monkeypatch):
    calls = []
    fill_many, fill = br.Canvas.fill_many, br.Canvas.fill
    monkeypatch.setattr(br.Canvas, "fill_many",
                        lambda self, paths, *a, **k: calls.append(len(paths)) or
                        fill_many(self, paths, *a, **k))
    monkeypatch.setattr(br.Canvas, "fill",
                        lambda self, *a, **k: calls.append("fill") or fill(self, *a, **k))
    br.render_svg('<svg xmlns="http://www.w3.org/2000/svg" width="40" height="40">'
                  '<rect width="9" height="9" fill="red"/><circle cx="20" cy="20" r="8"/>'
                  '<g opacity="0.5"><rect x="5" y="25" width="9" height="9"/>'
                  '<rect x="15" y="25" width="9" height="9" fill="green"/></g></svg>')
    assert calls == [2, 2]
