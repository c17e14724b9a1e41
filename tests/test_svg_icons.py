"""Real-world SVG: heroicons (MIT-licensed icon set, the `heroicons` package,
installed by the test extra, not committed) through render_svg, against
Skia's own SVG renderer (skia.SVGDOM), with the golden tolerance.

Icons: every STEP-th icon of the 24 px outline set (stroked paths, round
caps and joins, stroke-width 1.5) and of the solid set (filled paths, some
even-odd), at 48 and 96 px.

The comparison is tests/test_goldens.py's, through goldens.support: the
*excess* of bezraster over Skia's own error, measured against the exact
image (goldens.support.measure, TOLERANCE).  The exact image is made here:

- fills: bezraster.testing.oracle's truth() (exact area per pixel, and the ideal
  accumulator for the model allowance, as in the fill goldens);
- strokes: every icon stroke has round caps and round joins, so the stroke
  region is exactly the set of points within width/2 of the path (the
  Minkowski sum of the path with a disc: for each point within reach, the
  segment to its nearest path point is a normal of the path or ends at an
  endpoint, where the round cap is), built with shapely.buffer of the path
  flattened to 1e-4 px, circles as 256-gons (error 2e-4 px at these sizes);
  area per pixel by bezraster.testing.oracle.  No model allowance for strokes, as in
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

from goldens import support as gs

if importlib.util.find_spec("heroicons") is None:
    pytest.skip("heroicons is not installed (pip install 'bezraster[test]' or pip install "
                "heroicons): the real-world SVG icon check needs its icons",
                allow_module_level=True)
pytest.importorskip("skia", reason="the icon check compares with skia.SVGDOM (skia-python)")
shapely = pytest.importorskip("shapely", reason="the exact icon images need shapely")

from bezraster.testing import oracle  # noqa: E402  (needs shapely)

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

# Outline icons whose strokes fail the golden tolerance, measured (excess max / mean),
# as strict xfails so that a change shows up here.  The list was 131 cases long while
# overlapping outline pieces (heroicons draw arrow heads and corners as separate
# subpaths from one point, film.svg retraces its frame) were accumulated: inside a pixel
# two pieces covered, their areas added instead of uniting (up to 158/255 too dark).
# Since strokes that overlap are cut exactly (bezraster/kernels/exact.py) it is empty.
STROKE_OVERLAP: dict[tuple[str, int], str] = {}   # filled below from KNOWN_FAILURES
# Lines "size icon excess-max / excess-mean" (python tests/test_svg_icons.py --known).
KNOWN_FAILURES = """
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
