"""Strangers' SVG: any mix of elements, attributes and values, valid or not,
draws (with at most one warning) or is refused with a ValueError; never
another exception, never a hang.  Documents are generated from SVG's own
vocabulary with values that are often wrong (units, negative numbers,
broken references, references to the element itself or to its parent)."""

from __future__ import annotations

import warnings

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from bezraster.svg import UnsupportedSVGWarning, render_svg

NS = 'xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'
TAGS = ["g", "rect", "circle", "ellipse", "line", "polyline", "polygon", "path", "use",
        "symbol", "svg", "switch", "defs", "clipPath", "mask", "marker", "linearGradient",
        "radialGradient", "stop", "pattern", "style", "a", "text", "filter"]
IDS = ["a", "b", "c", "d"]
NUMBERS = ["0", "1", "-5", "10", "50%", "2em", "3mm", "1e3", "auto", "bogus", "", ".5.5", "1e400"]
VALUES = {
    "x": NUMBERS, "y": NUMBERS, "width": NUMBERS, "height": NUMBERS, "r": NUMBERS,
    "rx": NUMBERS, "ry": NUMBERS, "cx": NUMBERS, "cy": NUMBERS, "x1": NUMBERS, "x2": NUMBERS,
    "refX": NUMBERS + ["center"], "markerWidth": NUMBERS, "offset": NUMBERS + ["2"],
    "fx": NUMBERS, "fr": NUMBERS, "stroke-width": NUMBERS,
    "d": ["M 0 0 L 10 10 Z", "M 0 0 A 5 5 0 0 1 10 10", "M 1 1 X", "", "m 1 1 h 5 v 5 z m 2 2"],
    "points": ["0 0 10 10 20 0", "1", "0,0 5", ""],
    "fill": ["red", "none", "url(#a)", "url(#b) green", "currentColor", "rgb(0 0 0 / 50%)",
             "context-fill", "bogus"],
    "stroke": ["blue", "url(#c)", "context-stroke", "none"],
    "transform": ["rotate(30)", "scale(0)", "translate(1em, 2)", "matrix(1 2)", "skewX(90)"],
    "viewBox": ["0 0 10 10", "0 0 0 10", "0 0 -1 1", "x"],
    "href": ["#a", "#b", "#c", "#d", "#nothing", "other.svg#a"],
    "clip-path": ["url(#a)", "url(#b)", "circle(5px)", "none"],
    "mask": ["url(#c)", "url(#d)"],
    "marker-start": ["url(#a)", "url(#b)"], "marker-mid": ["url(#d)"],
    "orient": ["auto", "auto-start-reverse", "45deg", "x"],
    "clipPathUnits": ["objectBoundingBox", "userSpaceOnUse"],
    "gradientUnits": ["objectBoundingBox", "userSpaceOnUse"],
    "maskUnits": ["userSpaceOnUse"], "maskContentUnits": ["objectBoundingBox"],
    "spreadMethod": ["reflect", "repeat", "x"],
    "style": ["fill: green; stroke-dasharray: 1 -1", "opacity: .5; mix-blend-mode: multiply",
              "marker: url(#a)", "display: none", "paint-order: markers", "font-size: 200%",
              "isolation: isolate", "overflow: visible", "transform: scale(2)"],
    "opacity": ["0.5", "-1", "x"], "stroke-dasharray": ["5 5", "50%", "-1"],
    "systemLanguage": ["en", "xx"], "font-size": ["10", "larger", "-3"],
}
BASE = {"rect": {"width": "10", "height": "10"}, "circle": {"r": "5", "cx": "8"},
        "ellipse": {"rx": "5", "ry": "3", "cy": "9"}, "line": {"x2": "20", "stroke": "red"},
        "polyline": {"points": "0 0 10 20 20 5", "stroke": "blue"},
        "path": {"d": "M 2 2 L 20 4 L 10 20 Z"}, "use": {"href": "#a"},
        "stop": {"stop-color": "red"}, "marker": {"overflow": "visible"}}
CSS = ["rect { fill: red }", "g > * { stroke: blue !important }", "#a, .b { opacity: 0.5 }",
       "[fill] { fill: inherit }", "@media screen { rect { fill: red } }", "}{ broken",
       "circle:not(:first-child) { r: 5px }"]


@st.composite
def element(draw, depth=0):
    tag = draw(st.sampled_from(TAGS))
    attrs = dict(BASE.get(tag, {}))  # mostly drawable, then anything may be overridden
    if draw(st.booleans()):
        attrs["id"] = draw(st.sampled_from(IDS))
    for key in draw(st.lists(st.sampled_from(sorted(VALUES)), max_size=5, unique=True)):
        attrs[key] = draw(st.sampled_from(VALUES[key]))
    text = "".join(f' {k}="{v}"' for k, v in attrs.items())
    if tag == "style":
        return f"<style>{draw(st.sampled_from(CSS))}</style>"
    children = ""
    if depth < 3:
        children = "".join(draw(st.lists(element(depth + 1), max_size=3)))
    return f"<{tag}{text}>{children}</{tag}>"


@settings(deadline=None, max_examples=300, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(element(), min_size=1, max_size=5))
# A random run found it: a nested viewport's clip beyond the Canvas's range
# raised the Canvas's own error instead of skipping the viewport.
@example(['<svg clip-path="url(#a)" clipPathUnits="objectBoundingBox" viewBox="0 0 10 10" '
          'cx="0" transform="skewX(90)"><rect width="10" height="10"></rect></svg>'])
def test_any_document_draws_or_is_refused_cleanly(body):
    doc = f'<svg {NS} width="24" height="24">{"".join(body)}</svg>'
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            render_svg(doc)
        except ValueError as exc:  # a refusal names the document
            assert str(exc).startswith("SVG document: "), exc
    assert len([w for w in caught if issubclass(w.category, UnsupportedSVGWarning)]) <= 1
