"""bezraster.render_svg: SVG documents to canvases.

Most tests state what an SVG construct means as direct Canvas calls (the
geometry and stroke parameters the document asks for, written out by hand)
and require the document's render to be *identical*: so the test fails on
any mistake in reading sizes, transforms, styles or stroke parameters.
Where SVG semantics are subtler (viewBox fitting, opacity groups) pixel
values are checked.  The cross-check against skia.SVGDOM (an independent
SVG implementation) is at the end; the real-world check is test_svg_icons.py.
"""

from __future__ import annotations

import time
import warnings

import numpy as np
import pytest

import bezraster as br
from bezraster.svg import MAX_DEPTH, MAX_ELEMENTS, UnsupportedSVGWarning, parse_svg, render_svg

NS = 'xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'


def svg(body: str, attrs: str = 'width="40" height="30"') -> str:
    return f"<svg {NS} {attrs}>{body}</svg>"


def render(text: str, **kw) -> np.ndarray:
    with warnings.catch_warnings():
        warnings.simplefilter("error", UnsupportedSVGWarning)  # none expected here
        return render_svg(text, **kw).to_array()


def canvas(w=40, h=30) -> br.Canvas:
    return br.Canvas(w, h)


def same(actual: np.ndarray, expected: br.Canvas) -> None:
    exp = expected.to_array()
    diff = np.abs(actual.astype(int) - exp.astype(int)).max()
    assert diff == 0, f"differs by up to {diff}"


# --------------------------------------------------------------- shapes and transforms

def test_basic_shapes_are_the_paths_svg_defines():
    doc = svg('<rect x="2" y="3" width="10" height="5" fill="red"/>'
              '<circle cx="20" cy="10" r="4" fill="#00f"/>'
              '<ellipse cx="30" cy="20" rx="6" ry="3" fill="green"/>'
              '<polygon points="2,20 10,28 2,28" fill="black"/>')
    expected = (canvas().fill(br.Path.rect(2, 3, 10, 5), "red")
                .fill(br.Path.circle(20, 10, 4), "#00f")
                .fill(br.Path.ellipse(30, 20, 6, 3), "green")
                .fill(br.Path().move_to(2, 20).line_to(10, 28).line_to(2, 28).close(), "black"))
    same(render(doc), expected)


def test_rounded_rect_follows_the_rx_ry_rules():
    # ry missing: equals rx; rx larger than half the width: clamped to it.
    doc = svg('<rect x="4" y="4" width="20" height="16" rx="6" fill="black"/>'
              '<rect x="26" y="2" width="10" height="20" rx="9" ry="3" fill="black"/>')
    d1 = "M 10 4 H 18 A 6 6 0 0 1 24 10 V 14 A 6 6 0 0 1 18 20 H 10 A 6 6 0 0 1 4 14 V 10 " \
         "A 6 6 0 0 1 10 4 Z"
    d2 = "M 31 2 A 5 3 0 0 1 36 5 V 19 A 5 3 0 0 1 31 22 A 5 3 0 0 1 26 19 V 5 A 5 3 0 0 1 31 2 Z"
    expected = canvas().fill(br.Path.from_svg(d1), "black").fill(br.Path.from_svg(d2), "black")
    diff = np.abs(render(doc).astype(int) - expected.to_array().astype(int)).max()
    assert diff <= 1  # the same quarter-ellipse cubics, built two ways


def test_nested_group_transforms_compose_in_svg_order():
    doc = svg('<g transform="translate(20 2)"><g transform="rotate(30) scale(2 1)">'
              '<path d="M 0 0 L 6 0 L 6 8 Z" fill="black" transform="skewX(10)"/></g></g>')
    import math
    t, s = math.radians(30), math.tan(math.radians(10))
    rot = (math.cos(t), math.sin(t), -math.sin(t), math.cos(t), 20, 2)
    path = br.Path.from_svg("M 0 0 L 6 0 L 6 8 Z").transformed((1, 0, s, 1, 0, 0)) \
        .transformed((2, 0, 0, 1, 0, 0)).transformed(rot)
    expected = canvas().fill(path, "black")
    diff = np.abs(render(doc).astype(int) - expected.to_array().astype(int)).max()
    assert diff <= 1


def test_polyline_and_line_are_open_strokes():
    doc = svg('<polyline points="2 2 20 2 20 20" fill="none" stroke="black" stroke-width="3"/>'
              '<line x1="25" y1="5" x2="38" y2="25" stroke="red" stroke-width="2"/>')
    expected = (canvas().stroke(br.Path().move_to(2, 2).line_to(20, 2).line_to(20, 20), "black",
                                width=3, transform=(1, 0, 0, 1, 0, 0))
                .stroke(br.Path().move_to(25, 5).line_to(38, 25), "red", width=2,
                        transform=(1, 0, 0, 1, 0, 0)))
    same(render(doc), expected)


# --------------------------------------------------------------- size, viewBox, units

@pytest.mark.parametrize("attrs,size", [
    ('width="1in" height="0.5in"', (96, 48)),
    ('width="2.54cm" height="72pt"', (96, 96)),
    ('width="25.4mm" height="6pc"', (96, 96)),
    ('viewBox="0 0 30 20"', (30, 20)),
    ('width="60" viewBox="0 0 30 20"', (60, 40)),
    ('height="10" viewBox="0 0 30 20"', (15, 10)),
    ('', (300, 150)),
    ('width="10.2" height="5"', (11, 5)),
])
def test_document_size_from_width_height_units_and_viewbox(attrs, size):
    c = render_svg(f"<svg {NS} {attrs}/>")
    assert (c.width, c.height) == size


def test_font_relative_units_are_the_font_size():
    """em is the element's font size (16 px by default), ex half of it; once
    <use x="1em"> raised a TypeError and rect x="1em" read as 0."""
    doc = svg('<defs><rect id="r" width="4" height="4" fill="black"/></defs>'
              '<use xlink:href="#r" x="1em" y="2ex"/>'                       # (16, 16)
              '<g font-size="10px"><rect x="1em" y="0.2em" width="2em" height="1ex" '
              'fill="red" style="stroke:blue; stroke-width:0.1em" stroke-dasharray="1em 1ex"/>'
              '<g font-size="50%"><circle cx="6em" cy="1em" r="1ex" fill="green"/>'  # 5 px font
              '<use xlink:href="#r" x="1em" transform="translate(1ex)"/></g></g>',
              'width="4em" height="2em"')                                    # 64 x 32
    expected = (canvas(64, 32).fill(br.Path.rect(0, 0, 4, 4).transformed((1, 0, 0, 1, 16, 16)),
                                    "black")
                .fill(br.Path.rect(10, 2, 20, 5), "red")
                .stroke(br.Path.rect(10, 2, 20, 5), "blue", width=1, dash=[10, 5])
                .fill(br.Path.circle(30, 5, 2.5), "green")
                .fill(br.Path.rect(0, 0, 4, 4).transformed((1, 0, 0, 1, 7.5, 0)), "black"))
    same(render(doc), expected)


@pytest.mark.parametrize("font_size,px", [("20", 20), ("12pt", 16), ("large", 18),
                                          ("2em", 32), ("150%", 24), ("larger", 19.2),
                                          ("nonsense", 16)])
def test_font_sizes_resolve_before_em(font_size, px):
    doc = svg(f'<g font-size="{font_size}"><rect width="1em" height="1" fill="black"/></g>')
    (shape, _), = parse_svg(doc).shapes()
    assert shape.path.bounds()[2] == pytest.approx(px)


def test_an_invalid_transform_is_ignored_and_reported_naming_the_element(tmp_path):
    """SVG 2: an attribute with an invalid value is as if it were not given.
    Once a unit the reader did not know here raised a TypeError; then the
    whole document was refused; a browser draws the rect untransformed."""
    from click.testing import CliRunner
    from bezraster.tools.cli import main
    doc = svg('<rect id="q" width="4" height="4" transform="translate(2furlong)"/>')
    with pytest.warns(UnsupportedSVGWarning, match=r"invalid transform on <rect id='q'>"):
        a = render_svg(doc).to_array()
    same(a, canvas().fill(br.Path.rect(0, 0, 4, 4), "black"))
    src = tmp_path / "q.svg"
    src.write_text(doc)
    result = CliRunner().invoke(main, ["render", str(src), "-o", str(tmp_path / "q.png")])
    assert result.exit_code == 0, result.output
    assert "internal error" not in result.output


def test_requested_size_replaces_the_viewport_and_keeps_the_aspect():
    doc = f'<svg {NS} viewBox="0 0 10 5"><rect width="10" height="5" fill="black"/></svg>'
    for kw, size in [({"width": 40}, (40, 20)), ({"height": 40}, (80, 40)),
                     ({"scale": 3}, (30, 15)),
                     ({"width": 40, "height": 20, "scale": 0.5}, (20, 10))]:
        a = render(doc, **kw)
        assert a.shape[:2] == size[::-1]
        assert (a[..., 3] == 255).all(), kw  # the viewBox fills the viewport exactly


@pytest.mark.parametrize("par,filled", [
    ("xMinYMid meet", (0, 20)),      # scale 2: 20 px wide, at the left
    ("xMidYMid meet", (10, 30)),
    ("xMaxYMax meet", (20, 40)),
    ("xMidYMid slice", (0, 40)),     # scale 4, cut top and bottom: all filled
    ("none", (0, 40)),               # stretched
])
def test_preserve_aspect_ratio(par, filled):
    doc = (f'<svg {NS} width="40" height="40" viewBox="0 0 10 20" preserveAspectRatio="{par}">'
           '<rect width="10" height="20" fill="black"/></svg>')
    alpha = render(doc)[..., 3]
    cols = np.flatnonzero(alpha[20] == 255)
    assert (cols.min(), cols.max() + 1) == filled
    assert (alpha[:, filled[0]:filled[1]] == 255).all()


def test_viewbox_origin_is_mapped():
    doc = (f'<svg {NS} width="20" height="20" viewBox="10 10 10 10">'
           '<rect x="10" y="10" width="5" height="5" fill="black"/></svg>')
    alpha = render(doc)[..., 3]
    assert alpha[:10, :10].min() == 255 and alpha[10:, :].max() == 0 and alpha[:, 10:].max() == 0


# --------------------------------------------------------------- style and inheritance

def test_style_beats_attributes_and_inherits_from_groups():
    doc = svg('<style>.blue { fill: #0000ff }</style>'
              '<g fill="red" fill-rule="evenodd" color="#00ff00">'
              '<rect x="0" y="0" width="10" height="10"/>'                      # inherits red
              '<rect x="10" y="0" width="10" height="10" fill="black" style="fill: #ff00ff"/>'
              '<rect x="20" y="0" width="10" height="10" class="blue"/>'
              '<rect x="30" y="0" width="10" height="10" fill="currentColor"/>'
              '<path d="M 0 12 h 10 v 10 h -10 z M 2 14 h 6 v 6 h -6 z"/></g>')
    a = render(doc)
    assert tuple(a[5, 5]) == (255, 0, 0, 255)
    assert tuple(a[5, 15]) == (255, 0, 255, 255)
    assert tuple(a[5, 25]) == (0, 0, 255, 255)
    assert tuple(a[5, 35]) == (0, 255, 0, 255)
    assert tuple(a[13, 1]) == (255, 0, 0, 255) and a[17, 5, 3] == 0  # evenodd hole, inherited


def test_fill_and_stroke_opacity_and_none():
    doc = svg('<rect width="10" height="10" fill="black" fill-opacity="0.5"/>'
              '<rect x="12" width="10" height="10" fill="rgba(0,0,255,0.5)" opacity="50%"/>'
              '<rect x="24" width="10" height="10" fill="none" stroke="none"/>')
    a = render(doc)
    assert a[5, 5, 3] == 128 and abs(int(a[5, 17, 3]) - 64) <= 1 and a[5, 29, 3] == 0


def test_group_opacity_is_a_layer_not_per_shape():
    doc = svg('<g opacity="0.5"><rect width="20" height="10" fill="black"/>'
              '<rect x="10" width="20" height="10" fill="black"/></g>')
    a = render(doc)
    assert a[5, 5, 3] == a[5, 15, 3] == 128  # the overlap is not darker
    per_shape = svg('<rect width="20" height="10" fill="black" opacity="0.5"/>'
                    '<rect x="10" width="20" height="10" fill="black" opacity="0.5"/>')
    b = render(per_shape)
    assert b[5, 5, 3] == 128 and b[5, 15, 3] in (191, 192)  # 0.5 over 0.5: 0.75


def test_opacity_on_a_shape_with_fill_and_stroke_is_a_layer():
    doc = svg('<rect x="5" y="5" width="20" height="15" fill="black" stroke="black" '
              'stroke-width="4" opacity="0.5"/>')
    a = render(doc)
    assert a[5, 15, 3] == 128 and a[12, 15, 3] == 128  # stroke over fill: not darker


def test_visibility_and_display():
    doc = svg('<rect width="10" height="10" fill="black" visibility="hidden"/>'
              '<g visibility="hidden"><rect x="12" width="10" height="10" fill="black" '
              'visibility="visible"/></g>'
              '<g style="display:none"><rect x="24" width="10" height="10" fill="black"/></g>')
    a = render(doc)
    assert a[5, 5, 3] == 0 and a[5, 17, 3] == 255 and a[5, 29, 3] == 0


# --------------------------------------------------------------- strokes

def test_stroke_parameters_reach_the_stroker():
    d = "M 4 20 L 12 4 L 20 20 Q 28 4 34 18"
    doc = svg(f'<path d="{d}" fill="none" stroke="#123456" stroke-width="2.5" '
              'stroke-linejoin="bevel" stroke-linecap="square" stroke-miterlimit="2" '
              'stroke-dasharray="5 2 1" stroke-dashoffset="3" stroke-opacity="0.75" '
              'transform="matrix(1 0.1 0 0.8 1 2)"/>')
    expected = canvas().stroke(br.Path.from_svg(d), (0x12 / 255, 0x34 / 255, 0x56 / 255, 0.75),
                               width=2.5, join="bevel", cap="square", miter_limit=2,
                               dash=[5, 2, 1, 5, 2, 1], dash_offset=3,
                               transform=(1, 0.1, 0, 0.8, 1, 2))
    same(render(doc), expected)


def test_stroke_under_a_nonuniform_transform_is_stretched():
    doc = svg('<g transform="scale(4 1)"><line x1="1" y1="15" x2="9" y2="15" stroke="black" '
              'stroke-width="2"/><line x1="5" y1="2" x2="5" y2="12" stroke="black" '
              'stroke-width="2"/></g>')
    a = render(doc)[..., 3]
    assert (a[14:16, 4:36] == 255).all() and a[13, 20] == 0 and a[16, 20] == 0  # 2 px tall
    assert (a[5, 16:24] == 255).all() and a[5, 15] == 0 and a[5, 24] == 0       # 8 px wide


def test_stroke_width_zero_and_non_scaling_stroke():
    doc = svg('<g transform="scale(3)"><line x1="1" y1="2" x2="12" y2="2" stroke="black" '
              'stroke-width="0"/><line x1="1" y1="6" x2="12" y2="6" stroke="black" '
              'stroke-width="2" vector-effect="non-scaling-stroke"/></g>')
    a = render(doc)[..., 3]
    assert a[:12].max() == 0                       # width 0: no stroke at all (SVG)
    assert (a[17:19, 6:33] == 255).all() and a[16, 20] == 0 and a[19, 20] == 0  # 2 device px


def test_dasharray_none_negative_or_zero_is_solid():
    solid = render(svg('<line x1="2" y1="5" x2="38" y2="5" stroke="black" stroke-width="2"/>'))
    for dash in ("none", "4 -1", "0 0", "bogus"):
        doc = svg(f'<line x1="2" y1="5" x2="38" y2="5" stroke="black" stroke-width="2" '
                  f'stroke-dasharray="{dash}"/>')
        assert np.array_equal(render(doc), solid), dash


# --------------------------------------------------------------- use and symbol

def test_use_places_a_copy_and_symbols_draw_only_when_used():
    doc = svg('<defs><rect id="r" width="5" height="5" fill="black"/></defs>'
              '<symbol id="s"><circle cx="3" cy="3" r="3" fill="red"/></symbol>'
              '<use href="#r" x="10" y="2"/><use xlink:href="#r" transform="translate(20 2)"/>'
              '<use href="#s" x="30" y="20"/>')
    a = render(doc)
    assert a[4, 12, 3] == 255 and a[4, 22, 3] == 255 and a[1, 1, 3] == 0
    assert tuple(a[23, 33]) == (255, 0, 0, 255) and a[3, 3, 3] == 0  # symbol not drawn in place


# --------------------------------------------------------------- unsupported features

def test_unsupported_features_warn_once_and_the_rest_is_drawn():
    doc = svg('<defs><filter id="f"/></defs>'
              '<rect width="10" height="10" fill="url(#nowhere) #00ff00"/>'
              '<rect x="12" width="10" height="10" fill="black" filter="url(#f)"/>'
              '<rect x="24" width="10" height="10" style="fill:url(#nowhere)"/>'
              '<text x="0" y="25">hi</text><image href="x.png" width="5" height="5"/>')
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        a = render_svg(doc).to_array()
    found = [w for w in caught if issubclass(w.category, UnsupportedSVGWarning)]
    assert len(found) == 1
    features = found[0].message.features
    for name in ("filter (filter)", "text", "image",
                 "fill reference to a missing paint server #nowhere"):
        assert name in features, features
    assert tuple(a[5, 5]) == (0, 255, 0, 255)   # a broken reference: the fallback color
    assert a[5, 17, 3] == 255                   # drawn, unfiltered
    assert a[5, 29, 3] == 0                     # no fallback: not painted


def test_broken_and_recursive_references_skip_only_the_element():
    """A browser draws the rest of the document; bezraster once refused it."""
    doc = svg('<g id="a"><rect width="10" height="10" fill="black"/><use href="#a"/></g>'
              '<g id="b"><use href="#c"/></g><g id="c"><use href="#b"/>'
              '<rect x="12" width="10" height="10" fill="red"/></g>'
              '<use href="#missing"/><rect x="24" width="10" height="10" fill="blue" '
              'clip-path="url(#missing)" mask="url(#nomask)" marker-end="url(#b)"/>')
    with pytest.warns(UnsupportedSVGWarning) as caught:
        a = render_svg(doc).to_array()
    assert len(caught) == 1
    text = str(caught[0].message)
    assert "refers back to <g id='a'>" in text and "#missing" in text
    assert a[5, 5, 3] == 255 and tuple(a[5, 17]) == (255, 0, 0, 255)
    assert tuple(a[5, 29]) == (0, 0, 255, 255)  # the broken references are ignored


def test_unused_definitions_do_not_warn():
    doc = svg('<defs><radialGradient id="g"/><mask id="m"/></defs>'
              '<rect width="10" height="10" fill="black"/>')
    render(doc)  # render() turns the warning into an error


# --------------------------------------------------------------- input and bad input

def test_input_kinds(tmp_path):
    doc = svg('<rect width="10" height="10" fill="black"/>')
    f = tmp_path / "a.svg"
    f.write_text(doc)
    images = [render_svg(x).to_array() for x in (doc, doc.encode(), str(f), f)]
    assert all(np.array_equal(images[0], im) for im in images)
    with pytest.raises(TypeError, match="expected SVG text, bytes or a file path"):
        render_svg(12)


def _use_bomb(levels=9, fan=10):
    groups = "".join(f'<g id="a{i + 1}">' + f'<use href="#a{i}"/>' * fan + "</g>"
                     for i in range(levels))
    return svg(f'<defs><rect id="a0" width="1" height="1"/>{groups}</defs>'
               f'<use href="#a{levels}"/>')


BAD = {
    "empty": ("", "empty document"),
    "blank": ("  \n ", "empty document"),
    "not xml": ("this is not <svg", "not well-formed XML"),
    "truncated": (f"<svg {NS}><rect", "not well-formed XML"),
    "not svg": ("<html><body/></html>", "root element is <html>"),
    "billion laughs": ('<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa">'
                       '<!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">]>'
                       f'<svg {NS}><text>&b;</text></svg>', "entity declarations are refused"),
    "external entity": ('<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY x SYSTEM '
                        f'"file:///etc/passwd">]><svg {NS}>&x;</svg>', "entity"),
    "deep nesting": (f"<svg {NS}>" + "<g>" * 200_000 + "</g>" * 200_000 + "</svg>",
                     f"nested more than {MAX_DEPTH} deep"),
    "too many elements": (f"<svg {NS}>" + '<rect width="1" height="1"/>' * (MAX_ELEMENTS + 1)
                          + "</svg>", f"more than {MAX_ELEMENTS} elements"),
    "use bomb": (_use_bomb(), "once <use> references are expanded"),
    "use chain too deep": (svg('<rect id="u0" width="1" height="1"/>' + "".join(
        f'<g id="u{i + 1}"><use href="#u{i}"/></g>' for i in range(MAX_DEPTH))
        + f'<use href="#u{MAX_DEPTH}"/>'), "nested more than"),
    "huge size": (f'<svg {NS} width="100000" height="100000"/>', "100000 x 100000 px"),
    "huge units": (f'<svg {NS} width="1e300in" height="10"/>', "over the limit"),
    "bad width": (f'<svg {NS} width="wide" height="10"/>', "not a length"),
    "bad viewBox": (f'<svg {NS} viewBox="0 0 -1 5"/>', "viewBox"),
}


@pytest.mark.parametrize("name", BAD)
def test_bad_input_is_refused_quickly_with_a_clear_message(name):
    text, message = BAD[name]
    render_svg(svg(""))  # warm (imports) outside the timing
    t0 = time.process_time()  # the work done, which a loaded machine does not stretch
    with pytest.raises(ValueError, match=message):
        render_svg(text)
    assert time.process_time() - t0 < 1.0


def test_coordinates_the_canvas_refuses_skip_only_their_element():
    doc = svg('<path id="far" d="M 0 0 L 1e300 0 L 5 5" transform="scale(1e10)"/>'
              '<rect width="10" height="10" transform="skewX(90)"/>'
              '<rect x="20" width="10" height="10" fill="red"/>')
    with pytest.warns(UnsupportedSVGWarning, match=r"<path id='far'> \(.*overflow"):
        a = render_svg(doc).to_array()
    assert tuple(a[5, 25]) == (255, 0, 0, 255)


def test_bad_path_data_draws_up_to_the_error_and_warns():
    doc = svg('<path d="M 2 2 H 20 V 20 Z M 25 2 L 30 X 5" fill="black"/>')
    with pytest.warns(UnsupportedSVGWarning, match="invalid path data"):
        a = render_svg(doc).to_array()
    assert a[5, 15, 3] == 255 and a[15, 5, 3] == 0  # the triangle before the error


def _long_path(n: int) -> str:
    """n segments of a small zigzag: cheap to draw, so parsing dominates."""
    return "M 1 1 " + " ".join(f"L {1 + (i % 50) * 0.5} {1 + (i % 7) * 0.25}" for i in range(n))


def test_path_data_is_parsed_once_however_often_it_is_used(monkeypatch):
    import bezraster.svg.geometry as geometry
    seen = []
    real = geometry.parse_svg_path

    def parse(d, *args, **kw):
        seen.append(len(d))
        return real(d, *args, **kw)
    monkeypatch.setattr(geometry, "parse_svg_path", parse)
    d = _long_path(100)
    doc = svg(f'<defs><path id="p" d="{d}"/></defs><path d="{d}" fill="red"/>'
              '<use xlink:href="#p" x="2"/><use xlink:href="#p" x="4"/><path fill="blue"/>')
    shapes = [s for s, _ in parse_svg(doc).shapes()]
    assert sorted(seen) == [0, len(d), len(d)]  # each element's data once; no d: empty
    assert len(shapes) == 3 and shapes[1].path is shapes[2].path  # one parse for both uses
    assert shapes[0].path == br.Path.from_svg(d)
    assert [s.transform[4] for s in shapes] == [0.0, 2.0, 4.0]


def test_a_long_path_costs_about_as_much_as_svg_as_as_json():
    """2M segments once took 29 s as SVG and 2.7 s as JSON: svgelements parsed
    the data too.  Paired runs, medians; the bound is the issue's 2x."""
    import json
    import statistics
    d = _long_path(60_000)
    doc = svg(f'<path d="{d}" fill="black"/>', 'width="32" height="8"')
    scene = json.dumps({"width": 32, "height": 8, "shapes": [{"path": d, "fill": "black"}]})
    render_svg(svg('<path d="M 1 1 L 4 4 L 1 4 Z"/>'))  # warm
    as_svg, as_json = [], []
    for _ in range(3):
        t0 = time.perf_counter()
        a = render_svg(doc).to_array()
        t1 = time.perf_counter()
        b = br.render(json.loads(scene)).to_array()
        t2 = time.perf_counter()
        as_svg.append(t1 - t0)
        as_json.append(t2 - t1)
    assert np.array_equal(a, b)
    assert statistics.median(as_svg) < 2.0 * statistics.median(as_json), (as_svg, as_json)


def test_requested_size_is_checked():
    for kw in ({"width": 0}, {"height": -3}, {"width": 2.5}, {"scale": 0},
               {"scale": float("nan")}):
        with pytest.raises(ValueError):
            render_svg(svg(""), **kw)
    with pytest.raises(ValueError, match="over the limit"):
        render_svg(svg(""), scale=1e6)


def test_display_list_is_exposed():
    doc = parse_svg(svg('<g opacity="0.5"><rect width="4" height="4" fill="red"/>'
                        '<rect x="2" width="4" height="4" fill="red"/></g>'))
    (shape, opacity), _ = list(doc.shapes())
    assert opacity == 0.5 and shape.fill == (1.0, 0.0, 0.0, 1.0) and shape.stroke is None
    # one shape with one paint: the opacity is folded into the paint (the same picture)
    (shape, opacity), = parse_svg(svg('<g opacity="0.5"><rect width="4" height="4" '
                                      'fill="red"/></g>')).shapes()
    assert opacity == 1.0 and shape.fill == (1.0, 0.0, 0.0, 0.5)
    assert (doc.width, doc.height, doc.intrinsic_size) == (40, 30, (40.0, 30.0))


# --------------------------------------------------------------- against skia.SVGDOM

TOUR = svg(
    '<g transform="translate(3 2) scale(1.5)" fill="#204080">'
    '<rect x="1" y="1" width="12" height="8" rx="2"/>'
    '<circle cx="20" cy="6" r="5" fill="#c03020" fill-opacity="0.7"/>'
    '<path d="M 2 12 l 8 0 l -4 6 z m 12 0 h 8 v 6 h -8 z m 2 2 v 2 h 4 v -2 z" '
    'fill-rule="evenodd"/></g>'
    '<use xlink:href="#tri" x="6" y="0"/><defs><path id="tri" d="M 40 4 L 52 4 L 46 14 Z" '
    'fill="#2a2"/></defs>'
    '<g opacity="0.6"><rect x="40" y="20" width="12" height="8" fill="#000"/>'
    '<rect x="46" y="24" width="10" height="6" fill="#f80"/></g>'
    '<polyline points="4 36 14 30 24 36 34 30" fill="none" stroke="#333" stroke-width="2.5" '
    'stroke-linejoin="round" stroke-linecap="round"/>', 'width="64" height="40"')


def test_agrees_with_skia_svgdom_away_from_edges():
    skia = pytest.importorskip("skia")
    from bezraster.compare import premultiplied, skia_svg
    ours = premultiplied(render(TOUR))
    theirs = premultiplied(skia_svg(TOUR.encode()))

    def flat(p):  # constant over the pixel's 3x3 neighbourhood
        h, w, _ = p.shape
        q = np.pad(p, ((1, 1), (1, 1), (0, 0)), mode="edge")
        return ~np.any([(q[dy:dy + h, dx:dx + w] != p).any(-1)
                        for dy in range(3) for dx in range(3)], axis=0)
    both = flat(ours) & flat(theirs)
    assert both.sum() > 0.5 * both.size and theirs[..., 3].max() > 0 and skia
    assert np.abs(ours - theirs).max(axis=-1)[both].max() <= 1
