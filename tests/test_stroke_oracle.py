"""Stroke accuracy against exact outlines known in closed form, and Skia beside it.

The fill targets of tests/test_oracle.py hold for strokes too: over the edge
pixels (exact coverage strictly inside (0, 1)) bezraster's mean |coverage
error| <= 2/255, and over all pixels its max <= 8/255, for the alpha of opaque
black stroked on a transparent canvas (what a user gets). The exact outlines
are built in shapely, independently of any stroker:

- a segment with round caps is a capsule, with butt caps a rectangle, with
  square caps a rectangle longer by the width;
- a circle's stroke is an annulus; a circle stroked wider than its diameter
  is a disk (no hole); the same under a non-uniform scale is the affine image
  of the annulus (the pen is transformed too);
- a polyline corner is two rectangles and the miter quadrilateral, the bevel
  triangle or the round sector (goldens/svg_stroke.py's pieces, exact for
  lines);
- a dashed segment is its dashes' rectangles;
- a hairline (device width <= 1, Skia's and bezraster's model): a horizontal
  one is a 1-px band at alpha x width, a diagonal one a parallelogram of unit
  height.

Circles are Path.circle's four cubics, whose radius is off the true circle by
< 3e-4 r (under 0.02/255 of coverage here). Skia's figures are printed beside
(run with -s); they are not asserted. Every test is skipped while
bezraster.Canvas has no `stroke`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pytest
import shapely
import shapely.affinity

import bezraster as br

from goldens import svg_stroke  # its join pieces are exact for straight lines

TARGET_MEAN = 2.0  # in 1/255, as tests/test_oracle.py
TARGET_MAX = 8.0
EDGE_EPS = 1e-9
W, H = 96, 64


@dataclass
class StrokeCase:
    """A stroke, its exact region (device space) and the alpha factor of a hairline."""
    name: str
    path: br.Path
    style: dict
    region: shapely.Geometry
    alpha: float = 1.0
    transform: tuple | None = None
    notes: list = field(default_factory=list)


# --- exact coverage ------------------------------------------------------------------------

def coverage(region) -> np.ndarray:
    """Area of the region in each pixel square, (H, W)."""
    cov = np.zeros((H, W))
    region = shapely.intersection(region, shapely.box(0, 0, W, H))
    for y in range(H):
        strip = shapely.intersection(region, shapely.box(0, y, W, y + 1))
        if strip.is_empty:
            continue
        x0, _, x1, _ = strip.bounds
        xs = np.arange(max(0, math.floor(x0)), min(W, math.ceil(x1)))
        cov[y, xs] = shapely.area(shapely.intersection(strip, shapely.box(xs, y, xs + 1, y + 1)))
    return np.clip(cov, 0.0, 1.0)


def error_stats(approx: np.ndarray, exact: np.ndarray) -> dict:
    """mean |error| over edge pixels, max over all, in 1/255 (tests/oracle.error_stats)."""
    edge = (exact > EDGE_EPS) & (exact < 1 - EDGE_EPS)
    err = (approx - exact) * 255.0
    return {"mean": float(np.abs(err[edge]).mean()), "max": float(np.abs(err).max()),
            "bias": float(err[edge].mean()), "edge_pixels": int(edge.sum())}


# --- renders ---------------------------------------------------------------------------------

def bezraster_alpha(case: StrokeCase) -> np.ndarray:
    canvas = br.Canvas(W, H)
    canvas.stroke(case.path, (0.0, 0.0, 0.0, 1.0), transform=case.transform, **case.style)
    return canvas.to_premultiplied()[..., 3] / 255.0


def skia_alpha(case: StrokeCase) -> np.ndarray:
    import skia

    from bezraster.interop.skia import skia_path
    joins = {"miter": skia.Paint.kMiter_Join, "round": skia.Paint.kRound_Join,
             "bevel": skia.Paint.kBevel_Join}
    caps = {"butt": skia.Paint.kButt_Cap, "round": skia.Paint.kRound_Cap,
            "square": skia.Paint.kSquare_Cap}
    s = case.style
    paint = skia.Paint(AntiAlias=True, Style=skia.Paint.kStroke_Style, Color4f=skia.Color4f(0, 0, 0, 1),
                       StrokeWidth=s.get("width", 1.0), StrokeJoin=joins[s.get("join", "miter")],
                       StrokeCap=caps[s.get("cap", "butt")], StrokeMiter=s.get("miter_limit", 4.0))
    if s.get("dash"):
        paint.setPathEffect(skia.DashPathEffect.Make(list(s["dash"]), s.get("dash_offset", 0.0)))
    surface = skia.Surface(W, H)
    canvas = surface.getCanvas()
    canvas.clear(skia.ColorTRANSPARENT)
    if case.transform is not None:
        a, b, c, d, e, f = case.transform
        canvas.concat(skia.Matrix.MakeAll(a, c, e, b, d, f, 0, 0, 1))
    canvas.drawPath(skia_path(case.path.verbs, case.path.points), paint)
    return surface.makeImageSnapshot().toarray()[..., 3] / 255.0


# --- the closed forms ------------------------------------------------------------------------

def segments():
    """Segments at several angles, widths and sub-pixel end points, one per canvas row band."""
    out = []
    for angle, width, (x, y) in ((0.0, 3.0, (10.3, 12.6)), (17.0, 7.5, (12.1, 30.2)),
                                 (45.0, 12.0, (20.7, 22.4)), (73.0, 5.2, (64.4, 10.1))):
        a = math.radians(angle)
        length = 34.0 if angle < 60 else 40.0
        out.append((angle, width, (x, y), (x + length * math.cos(a), y + length * math.sin(a))))
    return out


def line(p0, p1) -> br.Path:
    return br.Path().move_to(*p0).line_to(*p1)


def polyline(points) -> br.Path:
    path = br.Path().move_to(*points[0])
    for p in points[1:]:
        path.line_to(*p)
    return path


def annulus(cx, cy, r_out, r_in):
    outer = shapely.Point(cx, cy).buffer(r_out, quad_segs=2048)
    return outer.difference(shapely.Point(cx, cy).buffer(r_in, quad_segs=2048)) if r_in > 0 else outer


def corner(points, width, join, limit=4.0):
    p0, v, p2 = (np.asarray(p, dtype=float) for p in points)
    r = width / 2
    d1, d2 = (v - p0) / np.hypot(*(v - p0)), (p2 - v) / np.hypot(*(p2 - v))
    return shapely.union_all([svg_stroke.segment_sweep(np.array([p0, v]), 1.0, r, 1.0),
                              svg_stroke.segment_sweep(np.array([v, p2]), 1.0, r, 1.0),
                              svg_stroke.join(v, d1, d2, r, join, limit)])


def cases() -> list[StrokeCase]:
    out = []
    for angle, width, p0, p1 in segments():
        seg = shapely.LineString([p0, p1])
        r = width / 2
        tag = f"{angle:g}deg w{width:g}"
        out.append(StrokeCase(f"capsule {tag}", line(p0, p1), {"width": width, "cap": "round"},
                              seg.buffer(r, quad_segs=2048)))
        out.append(StrokeCase(f"rectangle {tag}", line(p0, p1), {"width": width, "cap": "butt"},
                              seg.buffer(r, cap_style="flat")))
        out.append(StrokeCase(f"square caps {tag}", line(p0, p1), {"width": width, "cap": "square"},
                              seg.buffer(r, cap_style="square", join_style="mitre")))
    out.append(StrokeCase("annulus r20.4 w5", br.Path.circle(30.3, 31.6, 20.4), {"width": 5.0},
                          annulus(30.3, 31.6, 22.9, 17.9)))
    out.append(StrokeCase("annulus r9.3 w2.5", br.Path.circle(70.6, 20.2, 9.3), {"width": 2.5},
                          annulus(70.6, 20.2, 10.55, 8.05)))
    out.append(StrokeCase("annulus r6 w28 (a disk)", br.Path.circle(48.2, 31.7, 6.0), {"width": 28.0},
                          annulus(48.2, 31.7, 20.0, 0.0)))
    ring = annulus(0.0, 0.0, 1.1, 0.9)
    out.append(StrokeCase("annulus under scale 30 x 12", br.Path.circle(0.0, 0.0, 1.0),
                          {"width": 0.2}, shapely.affinity.affine_transform(
                              ring, [30, 0, 0, 12, 48.3, 31.8]), transform=(30, 0, 0, 12, 48.3, 31.8)))
    chevron = [(12.3, 52.1), (40.6, 9.4), (70.2, 50.7)]
    for join in ("miter", "bevel", "round"):
        out.append(StrokeCase(f"corner {join}", polyline(chevron), {"width": 8.0, "join": join},
                              corner(chevron, 8.0, join)))
    sharp = [(14.2, 54.3), (48.3, 8.7), (50.9, 55.6)]  # 40 degrees: miter ratio 2.9, bevelled at limit 2
    out.append(StrokeCase("corner beyond the miter limit", polyline(sharp),
                          {"width": 5.0, "join": "miter", "miter_limit": 2.0},
                          corner(sharp, 5.0, "miter", 2.0)))
    dashes = shapely.union_all([shapely.box(max(6.3, x), 29.5, min(90.1, x + 7), 34.5)
                                for x in np.arange(6.3 - 2.5, 90.1, 11.0)])
    out.append(StrokeCase("dashed [7, 4] offset 2.5", line((6.3, 32.0), (90.1, 32.0)),
                          {"width": 5.0, "dash": [7.0, 4.0], "dash_offset": 2.5}, dashes))
    out.append(StrokeCase("hairline horizontal w0.4", line((8.3, 20.3), (88.6, 20.3)), {"width": 0.4},
                          shapely.box(8.3, 19.8, 88.6, 20.8), alpha=0.4))
    para = shapely.Polygon([(8.3, 10.2 - 0.5), (88.6, 40.7 - 0.5), (88.6, 40.7 + 0.5),
                            (8.3, 10.2 + 0.5)])
    out.append(StrokeCase("hairline diagonal w0", line((8.3, 10.2), (88.6, 40.7)), {"width": 0.0},
                          para, alpha=1.0))
    return out


CASES = cases()


@pytest.fixture(scope="module")
def truths():
    return [coverage(c.region) * c.alpha for c in CASES]


def test_closed_forms_are_what_they_say():
    """The shapely constructions themselves, by area: a capsule is a rectangle plus
    a disk, an annulus is pi (R^2 - r^2), a square-capped segment is w (L + w)."""
    by_name = {c.name: c for c in CASES}
    _, width, p0, p1 = segments()[1]
    length = math.dist(p0, p1)
    tag = f"17deg w{width:g}"
    r = width / 2
    assert by_name[f"capsule {tag}"].region.area == pytest.approx(length * width + math.pi * r * r,
                                                                 rel=1e-6)
    assert by_name[f"rectangle {tag}"].region.area == pytest.approx(length * width, rel=1e-9)
    assert by_name[f"square caps {tag}"].region.area == pytest.approx((length + width) * width,
                                                                     rel=1e-9)
    assert by_name["annulus r20.4 w5"].region.area == pytest.approx(
        math.pi * (22.9 ** 2 - 17.9 ** 2), rel=1e-6)
    assert by_name["dashed [7, 4] offset 2.5"].region.area == pytest.approx(5 * (4.5 + 7 * 7))


#: Cases bezraster is known to miss, tested apart as strict expected failures.
#: (None now: the pen wider than a circle's diameter, "annulus r6 w28 (a
#: disk)", missed by 33/255 at a53339c, is exact since the stroker builds its
#: outline as the sum of its pieces and the raster core resolves overlaps.)
KNOWN_MISSES: dict = {}


def test_strokes_meet_the_fill_targets(truths):
    print(f"\nstrokes with closed-form outlines (errors in 1/255: mean and bias over edge pixels,"
          f" max over all)\n{'case':34}{'edge px':>8}{'br mean':>9}{'br max':>8}{'br bias':>8}"
          f"{'skia mean':>10}{'skia max':>9}")
    failures = []
    for case, exact in zip(CASES, truths):
        if case.name in KNOWN_MISSES:
            continue
        b = error_stats(bezraster_alpha(case), exact)
        s = error_stats(skia_alpha(case), exact)
        print(f"{case.name:34}{b['edge_pixels']:8d}{b['mean']:9.2f}{b['max']:8.2f}{b['bias']:8.2f}"
              f"{s['mean']:10.2f}{s['max']:9.2f}")
        if b["mean"] > TARGET_MEAN or b["max"] > TARGET_MAX:
            failures.append(f"{case.name}: mean {b['mean']:.2f}, max {b['max']:.2f}")
    assert not failures, "beyond the fill targets (mean <= 2, max <= 8): " + "; ".join(failures)


def test_a_wrong_stroke_fails_the_targets(truths):
    """The comparison has teeth: width x 1.1, a quarter-pixel shift, the wrong cap."""
    by_name = {c.name: (c, t) for c, t in zip(CASES, truths)}
    case, exact = by_name["capsule 17deg w7.5"]
    wider = StrokeCase(case.name, case.path, {**case.style, "width": 7.5 * 1.1}, case.region)
    shifted = StrokeCase(case.name, case.path.transformed((1, 0, 0, 1, 0.25, 0)), case.style,
                         case.region)
    butt = StrokeCase(case.name, case.path, {**case.style, "cap": "butt"}, case.region)
    for wrong in (wider, shifted, butt):
        s = error_stats(bezraster_alpha(wrong), exact)
        assert s["mean"] > TARGET_MEAN or s["max"] > TARGET_MAX, wrong.style
