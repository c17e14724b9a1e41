"""The display list (bezraster/display.py): the pen checked once, play = the Canvas calls."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster import stroke_defaults as pen
from bezraster.display import (DEFAULT_STROKE, Clip, Document, Fill, Layer, Mask, Stroke,
                               StrokeStyle, play)


def test_the_default_pen_is_the_canvas_default():
    assert DEFAULT_STROKE == StrokeStyle(pen.WIDTH, pen.JOIN, pen.CAP, pen.MITER_LIMIT,
                                         pen.DASH, pen.DASH_OFFSET)
    path = br.Path.from_svg("M 3 3 L 17 5 L 9 17")
    a = br.Canvas(20, 20).stroke(path, "black").to_array()
    b = br.Canvas(20, 20).stroke(path, "black", style=DEFAULT_STROKE).to_array()
    assert np.array_equal(a, b)


@pytest.mark.parametrize("fields, problem", [
    ({"width": -1}, "width must be between"), ({"join": "mitre"}, "join must be one of"),
    ({"cap": None}, "cap must be one of"), ({"miter_limit": 0.5}, "miter_limit must be >= 1"),
    ({"dash": (0, 0)}, "has no length"), ({"dash": (1, -2)}, "negative"),
    ({"width": True}, "must be a number"), ({"dash_offset": float("nan")}, "finite"),
])
def test_a_bad_pen_is_refused_when_made(fields, problem):
    with pytest.raises((ValueError, TypeError), match=problem):
        StrokeStyle(**fields)


def test_an_odd_dash_is_drawn_twice_and_an_empty_one_is_solid():
    assert StrokeStyle(dash=[1, 2, 3]).dash_pattern() == (1, 2, 3, 1, 2, 3)
    assert StrokeStyle(dash=[4, 2]).dash_pattern() == (4, 2)
    assert StrokeStyle(dash=[]).dash is None and StrokeStyle(dash=[]).dash_pattern() == ()


def test_canvas_stroke_takes_a_style_or_keywords_not_both():
    style = StrokeStyle(3, "round", "square", dash=(4, 2))
    path = br.Path.from_svg("M 2 10 C 8 0 14 20 22 10")
    a = br.Canvas(24, 20).stroke(path, "navy", width=3, join="round", cap="square",
                                 dash=[4, 2]).to_array()
    b = br.Canvas(24, 20).stroke(path, "navy", style=style).to_array()
    assert np.array_equal(a, b) and a[..., 3].any()
    with pytest.raises(TypeError, match="not both"):
        br.Canvas(24, 20).stroke(path, "navy", width=2, style=style)
    with pytest.raises(TypeError, match="StrokeStyle"):
        br.Canvas(24, 20).stroke(path, "navy", style={"width": 2})


class Recorder:
    """A canvas that records the calls play makes."""

    def __init__(self, width=8, height=8):
        self.width, self.height, self.calls = width, height, []

    def fill(self, path, paint, **kw):
        self.calls.append(("fill", paint, kw))

    def stroke(self, path, paint, **kw):
        self.calls.append(("stroke", paint, kw))

    def clip(self, path, **kw):
        self.calls.append(("clip", kw))

    def saved(self):
        return self._scope("saved")

    def layer(self, opacity, blend, mask, mode):
        return self._scope(("layer", opacity, blend, mask is not None, mode))

    def _scope(self, what):
        calls = self.calls

        class Scope:
            def __enter__(self):
                calls.append(("begin", what))

            def __exit__(self, *exc):
                calls.append(("end", what))
        return Scope()


def test_play_makes_the_canvas_calls_and_sends_only_what_is_not_default():
    path = br.Path.rect(0, 0, 4, 4)
    ops = [Fill(path, "red"),
           Stroke(path, "blue", StrokeStyle(2), (1, 0, 0, 1, 1, 1), blend="multiply"),
           Layer((Fill(path, "green", "evenodd", antialias=False),), clip=Clip(path)),
           Layer((Fill(path, "black"),), 0.5, mask=Mask((Fill(path, "white"),), "alpha"))]
    rec = Recorder()
    play(rec, ops, tolerance=0.1)
    assert rec.calls == [
        ("fill", "red", {"fill_rule": "nonzero", "tolerance": 0.1}),
        ("stroke", "blue", {**StrokeStyle(2).keywords(), "tolerance": 0.1,
                            "transform": (1, 0, 0, 1, 1, 1), "blend": "multiply"}),
        ("begin", "saved"), ("clip", {"fill_rule": "nonzero", "antialias": True,
                                      "tolerance": 0.1}),
        ("fill", "green", {"fill_rule": "evenodd", "tolerance": 0.1, "antialias": False}),
        ("end", "saved"),
        ("begin", ("layer", 0.5, "normal", True, "alpha")),
        ("fill", "black", {"fill_rule": "nonzero", "tolerance": 0.1}),
        ("end", ("layer", 0.5, "normal", True, "alpha"))]


def test_play_names_the_operation_that_fails():
    bad = Fill(br.Path.rect(0, 0, 4, 4), "not a colour", where="shapes[7]")
    with pytest.raises(ValueError, match=r"^shapes\[7\]: "):
        play(br.Canvas(8, 8), [bad], refuse=lambda where, exc: ValueError(f"{where}: {exc}"))
    with pytest.raises(ValueError):
        play(br.Canvas(8, 8), [bad])


@settings(deadline=None, max_examples=30)
@given(st.lists(st.tuples(st.floats(0, 20), st.floats(0, 20), st.floats(1, 8), st.floats(1, 8),
                          st.sampled_from(["#ff000080", "#00ff00", "#0000ffc0"])),
                min_size=1, max_size=4),
       st.floats(0.1, 1.0))
def test_played_scene_equals_the_canvas_drawn_by_hand(rects, opacity):
    """A Document played on a Canvas is the picture of the same Canvas calls by
    hand.  A Layer at opacity 1 (and no blend, mask or isolation) is drawn
    straight onto the canvas, as play draws it: source-over is associative,
    but not in 8 bits, so an isolated group differs by rounding (1/255)."""
    ops = [Fill(br.Path.rect(x, y, w, h), color) for x, y, w, h, color in rects]
    layer = Layer(tuple(ops[1:]), opacity)
    doc = Document(24, 24, "white", [ops[0], layer])
    played = br.Canvas(doc.width, doc.height, doc.background)
    play(played, doc.ops)
    by_hand = br.Canvas(24, 24, "white")
    x, y, w, h, color = rects[0]
    by_hand.fill(br.Path.rect(x, y, w, h), color)
    assert layer.needs_layer == (opacity < 1.0)
    with by_hand.layer(opacity) if opacity < 1.0 else by_hand.saved():
        for x, y, w, h, color in rects[1:]:
            by_hand.fill(br.Path.rect(x, y, w, h), color)
    assert np.array_equal(played.to_array(), by_hand.to_array())
    assert doc.fill_only()
