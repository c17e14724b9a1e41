"""Real-world SVG: heroicons (MIT-licensed icon set, the `heroicons` package,
installed by the test extra, not committed) through render_svg, against
Skia's own SVG renderer (skia.SVGDOM), with the golden tolerance.

Icons: every STEP-th icon of the 24 px outline set (stroked paths, round
caps and joins, stroke-width 1.5) and of the solid set (filled paths, some
even-odd), at 48 and 96 px.

The comparison is tests/test_goldens.py's, through golden_support: the
*excess* of bezraster over Skia's own error, measured against the exact
image (golden_support.measure, TOLERANCE).  The exact image is made here:

- fills: tests/oracle.py's truth() (exact area per pixel, and the ideal
  accumulator for the model allowance, as in the fill goldens);
- strokes: every icon stroke has round caps and round joins, so the stroke
  region is exactly the set of points within width/2 of the path (the
  Minkowski sum of the path with a disc: for each point within reach, the
  segment to its nearest path point is a normal of the path or ends at an
  endpoint, where the round cap is), built with shapely.buffer of the path
  flattened to 1e-4 px, circles as 256-gons (error 2e-4 px at these sizes);
  area per pixel by tests/oracle.py.  No model allowance for strokes, as in
  the stroke goldens (goldens/stroke_oracle.py): accumulated = exact.

The exact image is built from bezraster.svg's reading of the document (its
display list), so a misreading would be shared by bezraster and the exact
image, and the excess metric alone could not see it.  Hence
test_exact_image_agrees_with_skia_where_both_are_flat: Skia parses the
document independently, and away from edges the two must agree.

`python tests/test_svg_icons.py [--size N]` prints the per-icon table.
"""

from __future__ import annotations

import functools
import importlib.util
import io
import sys
import warnings
import zipfile
from importlib.resources import files

import numpy as np
import pytest

import golden_support as gs

if importlib.util.find_spec("heroicons") is None:
    pytest.skip("heroicons is not installed (pip install 'bezraster[test]' or pip install "
                "heroicons): the real-world SVG icon check needs its icons",
                allow_module_level=True)
pytest.importorskip("skia", reason="the icon check compares with skia.SVGDOM (skia-python)")
shapely = pytest.importorskip("shapely", reason="the exact icon images need shapely")

import oracle  # noqa: E402  (tests/oracle.py: needs shapely)

from bezraster.compare import skia_svg, straight_rgba8  # noqa: E402
from bezraster.svg import parse_svg, render_svg  # noqa: E402

STEP = 3
SIZES = (48, 96)
STYLES = ("outline", "solid")


@functools.lru_cache(maxsize=1)
def _archive() -> dict[str, bytes]:
    with (files("heroicons") / "heroicons.zip").open("rb") as fh:
        with zipfile.ZipFile(io.BytesIO(fh.read())) as z:
            return {n: z.read(n) for n in z.namelist() if n.endswith(".svg")}


def icon_names(style: str) -> list[str]:
    return sorted(n for n in _archive() if n.startswith(f"{style}/"))[::STEP]


def icon(name: str) -> bytes:
    return _archive()[name]


# --------------------------------------------------------------- the exact image

def stroke_region(shape):
    """The device-space region of a round-capped, round-joined stroke."""
    style = shape.stroke_style
    if (style["join"], style["cap"], style["dash"]) != ("round", "round", None):
        raise ValueError(f"{shape.element}: the exact stroke here needs round joins and caps "
                         "and no dashes")
    a, b, c, d, _, _ = shape.transform
    if not (np.isclose(abs(a), abs(d)) and np.isclose(b, -c) or np.isclose(b, c)
            and np.isclose(a, -d)):
        raise ValueError(f"{shape.element}: the exact stroke here needs a uniform scale")
    radius = style["width"] / 2 * abs(a * d - b * c) ** 0.5
    parts = []
    for contour in shape.path.transformed(shape.transform).contours():
        if not contour.segments and not contour.closed:
            continue  # a lone moveto is not stroked (SVG)
        pts = [np.array([contour.start])]
        for _, ctrl in contour.segments:
            n = oracle.pieces_for(ctrl)
            pts.append(oracle.bezier_points(ctrl, np.arange(1, n + 1) / n))
        line = np.vstack(pts)
        if contour.closed:
            line = np.vstack([line, line[:1]])
        geom = shapely.Point(line[0]) if np.all(line == line[0]) else shapely.LineString(line)
        parts.append(shapely.buffer(geom, radius, quad_segs=64))
    return shapely.union_all(parts)


def region_coverage(region, width: int, height: int) -> np.ndarray:
    cov = np.zeros((height, width))
    for poly in shapely.get_parts(region):
        rows, cols, areas = oracle.polygon_areas(poly, width, height)
        np.add.at(cov, (rows, cols), areas)
    return np.clip(cov, 0.0, 1.0)


def _over(out: np.ndarray, color, cov: np.ndarray) -> np.ndarray:
    r, g, b, a = color
    src = np.array([r * a, g * a, b * a, a])
    return src * cov[..., None] + out * (1.0 - a * cov[..., None])


@functools.lru_cache(maxsize=None)
def references(name: str, size: int) -> gs.References:
    """Skia's image and the exact and ideal-accumulator images of an icon."""
    data = icon(name)
    doc = parse_svg(data, size, size)
    exact = np.zeros((doc.height, doc.width, 4))
    accumulated = exact.copy()
    for shape, opacity in doc.shapes():
        assert opacity == 1.0, "heroicons have no group opacity"
        if shape.fill is not None:
            p = shape.path.transformed(shape.transform)
            t = oracle.truth(oracle.Case(name, p.verbs, p.points, doc.width, doc.height,
                                         shape.fill_rule))
            exact = _over(exact, shape.fill, t.exact)
            accumulated = _over(accumulated, shape.fill, t.accumulated)
        if shape.stroke is not None:
            cov = region_coverage(stroke_region(shape), doc.width, doc.height)
            exact = _over(exact, shape.stroke, cov)
            accumulated = _over(accumulated, shape.stroke, cov)
    return gs.References(skia_svg(data, size, size), straight_rgba8(exact * 255.0),
                         straight_rgba8(accumulated * 255.0))


def bezraster_image(data: bytes, size: int) -> np.ndarray:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # heroicons use nothing unsupported
        return render_svg(data, size, size).to_array()


def measure(name: str, size: int, data: bytes | None = None, model_allowance: bool = True):
    return gs.measure(references(name, size), bezraster_image(data or icon(name), size),
                      model_allowance)


# --------------------------------------------------------------- known differences

# Outline icons whose strokes fail the golden tolerance, measured (excess max / mean).
# Cause: bezraster fills a stroke's outline in one nonzero pass with the accumulation
# model (winding x area summed per pixel, then the rule applied to the sum), and the
# outline pieces of one path overlap: subpaths drawn over each other or meeting at a
# point (heroicons draw arrow heads and corners as separate subpaths from one point,
# film.svg retraces its frame), caps of subpaths that meet, round joins.  Inside a
# pixel that two pieces cover, their areas add up instead of uniting, so edge pixels
# come out too dark (up to 158/255 over the truth; strokes look bolder).  Stroking each
# subpath apart and taking the per-pixel maximum drops film.svg at 48 px from max 132 /
# mean 11.5 to 16 / 0.24 against the exact image.  A rasterizer fix, not an SVG one:
# strict xfails, so that a fix shows up here.
STROKE_OVERLAP: dict[tuple[str, int], str] = {}   # filled below from KNOWN_FAILURES
# Lines "size icon excess-max / excess-mean" (python tests/test_svg_icons.py --known).
KNOWN_FAILURES = """
48 outline/academic-cap.svg 54 / 0.178
48 outline/archive-box-arrow-down.svg 118 / 0.286
48 outline/arrow-down-circle.svg 75 / 0.139
48 outline/arrow-down-on-square.svg 152 / 0.242
48 outline/arrow-down.svg 152 / 0.231
48 outline/arrow-left-on-rectangle.svg 158 / 0.255
48 outline/arrow-long-down.svg 152 / 0.231
48 outline/arrow-long-up.svg 158 / 0.245
48 outline/arrow-right-circle.svg 75 / 0.148
48 outline/arrow-right-start-on-rectangle.svg 75 / 0.122
48 outline/arrow-small-left.svg 158 / 0.252
48 outline/arrow-top-right-on-square.svg 158 / 0.274
48 outline/arrow-turn-down-left.svg 102 / 0.092
48 outline/arrow-turn-left-up.svg 111 / 0.103
48 outline/arrow-turn-up-left.svg 101 / 0.092
48 outline/arrow-up-left.svg 158 / 0.271
48 outline/arrow-up-right.svg 158 / 0.272
48 outline/arrow-uturn-down.svg 152 / 0.240
48 outline/arrow-uturn-up.svg 158 / 0.252
48 outline/arrows-right-left.svg 158 / 0.484
48 outline/backspace.svg 23 / 0.079
48 outline/bars-arrow-down.svg 135 / 0.139
48 outline/battery-100.svg 95 / 0.250
48 outline/bell-alert.svg 134 / 0.253
48 outline/bell.svg 134 / 0.248
48 outline/bug-ant.svg 108 / 0.526
48 outline/building-office.svg 118 / 0.646
48 outline/calendar.svg 128 / 3.821
48 outline/circle-stack.svg 37 / 0.090
48 outline/clipboard-document.svg 127 / 0.623
48 outline/cloud-arrow-down.svg 152 / 0.248
48 outline/computer-desktop.svg 128 / 3.484
48 outline/cube-transparent.svg 158 / 0.602
48 outline/currency-dollar.svg 52 / 0.247
48 outline/cursor-arrow-ripple.svg 65 / 0.103
48 outline/divide.svg 18 / 0.066
48 outline/document-chart-bar.svg 127 / 0.869
48 outline/document-currency-dollar.svg 127 / 1.020
48 outline/document-currency-rupee.svg 127 / 0.925
48 outline/document-magnifying-glass.svg 127 / 0.924
48 outline/document-text.svg 127 / 0.865
48 outline/envelope.svg 23 / 0.062
48 outline/eye.svg 35 / 0.112
48 outline/film.svg 132 / 11.143
48 outline/flag.svg 127 / 0.272
48 outline/folder-open.svg 13 / 0.029
48 outline/gift-top.svg 78 / 0.355
48 outline/globe-americas.svg 89 / 0.218
48 outline/h1.svg 123 / 0.168
48 outline/hand-raised.svg 150 / 0.729
48 outline/home.svg 127 / 1.048
48 outline/inbox-stack.svg 105 / 0.196
48 outline/lifebuoy.svg 145 / 1.286
48 outline/lock-open.svg 95 / 0.151
48 outline/magnifying-glass-plus.svg 62 / 0.188
48 outline/map.svg 38 / 0.062
48 outline/no-symbol.svg 46 / 0.240
48 outline/paper-airplane.svg 70 / 0.095
48 outline/plus-circle.svg 62 / 0.151
48 outline/printer.svg 108 / 0.488
48 outline/rectangle-stack.svg 55 / 0.138
48 outline/scale.svg 109 / 0.347
48 outline/server.svg 80 / 0.179
48 outline/signal-slash.svg 98 / 0.375
48 outline/sparkles.svg 52 / 0.215
48 outline/squares-plus.svg 46 / 0.086
48 outline/swatch.svg 143 / 0.849
48 outline/truck.svg 92 / 0.141
48 outline/user-circle.svg 53 / 0.164
48 outline/user-plus.svg 73 / 0.237
48 outline/variable.svg 58 / 0.120
48 outline/view-columns.svg 95 / 0.555
96 outline/academic-cap.svg 118 / 0.083
96 outline/archive-box-arrow-down.svg 80 / 0.044
96 outline/arrow-down-circle.svg 80 / 0.051
96 outline/arrow-down-on-square.svg 82 / 0.046
96 outline/arrow-down.svg 80 / 0.039
96 outline/arrow-left-on-rectangle.svg 73 / 0.037
96 outline/arrow-long-down.svg 80 / 0.039
96 outline/arrow-long-up.svg 74 / 0.035
96 outline/arrow-right-circle.svg 73 / 0.044
96 outline/arrow-right-start-on-rectangle.svg 73 / 0.038
96 outline/arrow-small-left.svg 73 / 0.032
96 outline/arrow-top-right-on-square.svg 74 / 0.023
96 outline/arrow-turn-down-left.svg 66 / 0.027
96 outline/arrow-turn-left-up.svg 82 / 0.036
96 outline/arrow-turn-up-left.svg 67 / 0.023
96 outline/arrow-up-left.svg 70 / 0.018
96 outline/arrow-up-right.svg 74 / 0.018
96 outline/arrow-uturn-down.svg 80 / 0.042
96 outline/arrow-uturn-up.svg 74 / 0.036
96 outline/arrows-right-left.svg 73 / 0.064
96 outline/backspace.svg 104 / 0.037
96 outline/bars-arrow-down.svg 80 / 0.045
96 outline/bell-alert.svg 46 / 0.030
96 outline/bell.svg 46 / 0.024
96 outline/bug-ant.svg 125 / 0.258
96 outline/calendar.svg 25 / 0.015
96 outline/circle-stack.svg 46 / 0.038
96 outline/clipboard-document.svg 80 / 0.065
96 outline/cloud-arrow-down.svg 80 / 0.061
96 outline/computer-desktop.svg 11 / 0.008
96 outline/cube-transparent.svg 68 / 0.071
96 outline/cursor-arrow-ripple.svg 82 / 0.066
96 outline/document-chart-bar.svg 40 / 0.027
96 outline/document-currency-dollar.svg 40 / 0.032
96 outline/document-currency-rupee.svg 50 / 0.038
96 outline/document-magnifying-glass.svg 40 / 0.025
96 outline/document-text.svg 40 / 0.025
96 outline/envelope.svg 11 / 0.008
96 outline/eye.svg 100 / 0.021
96 outline/film.svg 71 / 0.080
96 outline/folder-open.svg 26 / 0.015
96 outline/globe-americas.svg 114 / 0.089
96 outline/hand-raised.svg 165 / 0.329
96 outline/home.svg 73 / 0.036
96 outline/inbox-stack.svg 150 / 0.089
96 outline/lifebuoy.svg 114 / 0.367
96 outline/magnifying-glass-plus.svg 27 / 0.017
96 outline/map.svg 67 / 0.021
96 outline/no-symbol.svg 100 / 0.073
96 outline/printer.svg 153 / 0.163
96 outline/rectangle-stack.svg 114 / 0.088
96 outline/scale.svg 34 / 0.042
96 outline/server.svg 77 / 0.061
96 outline/signal-slash.svg 73 / 0.136
96 outline/sparkles.svg 108 / 0.045
96 outline/squares-plus.svg 62 / 0.042
96 outline/swatch.svg 122 / 0.242
96 outline/user-circle.svg 102 / 0.081
96 outline/variable.svg 45 / 0.033
"""


def _known() -> dict[tuple[str, int], str]:
    out = {}
    for line in KNOWN_FAILURES.split("\n"):
        if line.strip():
            size, name, figures = line.split(None, 2)
            out[(name, int(size))] = figures
    return out


STROKE_OVERLAP.update(_known())


def _cases():
    for style in STYLES:
        for name in icon_names(style):
            for size in SIZES:
                marks = ()
                if (name, size) in STROKE_OVERLAP:
                    marks = pytest.mark.xfail(strict=True, reason="overlapping stroke pieces "
                                              f"accumulate: {STROKE_OVERLAP[(name, size)]}")
                yield pytest.param(name, size, marks=marks, id=f"{name}-{size}")


CASES = list(_cases())


def test_there_are_at_least_100_icons_of_both_sets():
    names = [n for style in STYLES for n in icon_names(style)]
    assert len(names) >= 100 and all(len(icon_names(s)) >= 50 for s in STYLES)


@pytest.mark.parametrize("name,size", [pytest.param(*c.values, id=c.id) for c in CASES])
def test_exact_image_agrees_with_skia_where_both_are_flat(name, size):
    """Guards the exact images (built from bezraster's own reading of the SVG):
    away from edges, Skia's independent reading must show the same pixels."""
    refs = references(name, size)
    skia, exact = gs.premultiply(refs.skia), gs.premultiply(refs.exact)
    both = ~gs.edge_mask(skia) & ~gs.edge_mask(exact)
    assert both.sum() >= 0.3 * both.size and skia[..., 3].max() == 255
    worst = np.abs(skia - exact).max(axis=-1)[both].max(initial=0)
    assert worst <= 1, f"exact image and Skia disagree by {worst}/255 away from edges"


@pytest.mark.parametrize("name,size", CASES)
def test_icon_within_golden_tolerance(name, size):
    m = measure(name, size)
    bad = gs.violations(m)
    if bad:
        refs = references(name, size)
        sheet = gs.write_failure_sheet(f"icon-{name.replace('/', '-')}-{size}", refs,
                                       bezraster_image(icon(name), size), f"{name} {size}px: "
                                       f"{'; '.join(bad)}")
        pytest.fail(f"{name} at {size} px: {'; '.join(bad)} (|bezraster - Skia| max "
                    f"{m.diff_max}); see {sheet}", pytrace=False)


# --------------------------------------------------------------- the check can fail

def shifted(data: bytes, dx: float, dy: float) -> bytes:
    """The icon with its content translated by (dx, dy) user units."""
    text = data.decode()
    head = text.index(">", text.index("<svg")) + 1
    tail = text.rindex("</svg>")
    return (f"{text[:head]}<g transform=\"translate({dx} {dy})\">{text[head:tail]}</g>"
            f"{text[tail:]}").encode()


def _passing(style: str, size: int, count: int) -> list[str]:
    return [n for n in icon_names(style) if (n, size) not in STROKE_OVERLAP][:count]


WRONG = {
    "shift x half a pixel": lambda d, size: shifted(d, 12 / size, 0),
    "shift y half a pixel": lambda d, size: shifted(d, 0, 12 / size),
    "stroke 15% wider": lambda d, size: d.replace(b'stroke-width="1.5"', b'stroke-width="1.725"'),
    "butt caps": lambda d, size: d.replace(b'stroke-linecap="round"', b'stroke-linecap="butt"'),
    "other fill rule": lambda d, size: d.replace(b'fill-rule="evenodd"', b'fill-rule="nonzero"'),
}


def _changes_the_picture(name: str, size: int, kind: str) -> bool:
    """A wrong render counts only if it changes bezraster's own image by more
    than the bound (closed outlines have no caps to change; many even-odd
    icons wind their holes so that nonzero draws them the same)."""
    legit = bezraster_image(icon(name), size)
    wrong = bezraster_image(WRONG[kind](icon(name), size), size)
    return int(gs.pixel_diff(legit, wrong).max()) > gs.TOLERANCE.excess_max


def _wrong_cases(per_kind: int = 4):
    for size in SIZES:
        for kind, style in [("shift x half a pixel", "solid"), ("shift y half a pixel", "solid"),
                            ("shift x half a pixel", "outline"),
                            ("shift y half a pixel", "outline"),
                            ("stroke 15% wider", "outline"), ("butt caps", "outline"),
                            ("other fill rule", "solid")]:
            names = [n for n in _passing(style, size, 10 ** 6)
                     if _changes_the_picture(n, size, kind)][:per_kind]
            assert len(names) == per_kind, f"too few icons for {kind!r} at {size} px"
            yield from ((n, size, kind) for n in names)


@pytest.mark.parametrize("name,size,kind", list(_wrong_cases()))
def test_wrong_render_of_an_icon_is_rejected(name, size, kind):
    data = WRONG[kind](icon(name), size)
    assert data != icon(name), f"{kind} changes nothing in {name}"
    assert not gs.violations(measure(name, size)), "the legit render must pass first"
    m = measure(name, size, data)
    assert gs.violations(m), f"{kind} render of {name} at {size} px passed: {m}"


# --------------------------------------------------------------- the table

def main(argv=None) -> int:
    import argparse
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", type=int, action="append")
    parser.add_argument("--known", action="store_true", help="print KNOWN_FAILURES lines")
    args = parser.parse_args(argv)
    rows = []
    for style in STYLES:
        for name in icon_names(style):
            for size in args.size or SIZES:
                m = measure(name, size)
                strict = measure(name, size, model_allowance=False)
                rows.append((name, size, m, strict))
    rows.sort(key=lambda r: (r[2].excess_max, r[2].excess_mean), reverse=True)
    if args.known:
        for name, size, m, _ in sorted(rows, key=lambda r: (r[1], r[0])):
            if gs.violations(m):
                print(f"{size} {name} {m.excess_max} / {m.excess_mean:.3f}")
        return 0
    print("| icon | px | excess max / mean | strict max | \\|br - Skia\\| max / mean | verdict |")
    print("|---|---:|---|---:|---|---|")
    for name, size, m, strict in rows:
        print(f"| {name} | {size} | {m.excess_max} / {m.excess_mean:.3f} | {strict.excess_max} | "
              f"{m.diff_max} / {m.diff_mean:.2f} | {'fail' if gs.violations(m) else 'pass'} |")
    for style in STYLES:
        for size in args.size or SIZES:
            sel = [r for r in rows if r[0].startswith(style) and r[1] == size]
            fails = sum(1 for r in sel if gs.violations(r[2]))
            print(f"{style} {size} px: {len(sel)} icons, {fails} fail; excess max "
                  f"{max(r[2].excess_max for r in sel)}, largest mean "
                  f"{max(r[2].excess_mean for r in sel):.3f}, median |br - Skia| max "
                  f"{int(np.median([r[2].diff_max for r in sel]))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
