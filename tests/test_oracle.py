"""Accuracy against the exact-area oracle (tests/oracle.py), and Skia beside it.

The issue's targets, at the default tolerance: over the pixels the outline
passes through, bezraster's mean |coverage error| <= 2/255 and, over all
pixels, its max <= 8/255; both below Skia's on the same shapes.  Asserted
for bezraster's 8-bit output (the alpha of opaque black drawn on a
transparent canvas, what a user gets and what Skia's figure is) and for its
float coverage_mask.

Pixels where the model of area accumulation itself is off (``Truth.limited``:
a few pixels at self-intersections and overlaps, see oracle.Truth) are left
out of those figures; there bezraster is held to the ideal accumulator
instead.  Run with ``-s`` to see the tables.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import oracle as o  # tests/oracle.py: the cases, over bezraster.testing.oracle

TARGET_MEAN = 2.0  # in 1/255
TARGET_MAX = 8.0


def _stats_row(case, t, approx):
    return o.error_stats(approx, t.exact, t.limited)


def _pooled(cases, truths, images):
    """Mean |error| over all the sets' edge pixels together, and the worst max."""
    errs, worst = [], 0.0
    for t, img in zip(truths, images):
        edge = (t.exact > o.EDGE_EPS) & (t.exact < 1 - o.EDGE_EPS) & ~t.limited
        errs.append(np.abs(img - t.exact)[edge] * 255)
        worst = max(worst, float(np.abs(img - t.exact)[~t.limited].max() * 255))
    return float(np.concatenate(errs).mean()), worst


@pytest.fixture(scope="module")
def glyph_set():
    cases = o.glyph_cases()
    return cases, [o.truth(c) for c in cases]


@pytest.fixture(scope="module")
def shape_set():
    cases = o.shape_cases() + [o.circle_case()]
    return cases, [o.truth(c) for c in cases]


def _renders(cases):
    return {"bezraster 8-bit": [o.bezraster_coverage(c, None, True) for c in cases],
            "bezraster float": [o.bezraster_coverage(c, None, False) for c in cases],
            "skia": [o.skia_coverage(c) for c in cases]}


def _table(title, cases, truths, renders):
    import bezraster as br
    names = list(renders)
    print(f"\n{title} (errors in 1/255; mean and bias over edge pixels, max over all;"
          f" tolerance {br.DEFAULT_TOLERANCE})")
    print(f"{'':26}" + "".join(f"{n:>24}" for n in names))
    print(f"{'case':18}{'edge px':>8}" + f"{'mean':>8}{'max':>8}{'bias':>8}" * len(names))
    for i, (case, t) in enumerate(zip(cases, truths)):
        stats = [_stats_row(case, t, renders[n][i]) for n in names]
        print(f"{case.name:18}{stats[0]['edge_pixels']:8d}" + "".join(
            f"{s['mean']:8.2f}{s['max']:8.2f}{s['bias']:8.2f}" for s in stats))
    pooled = {n: _pooled(cases, truths, renders[n]) for n in names}
    print(f"{'pooled':26}" + "".join(f"{m:8.2f}{x:8.2f}{'':8}" for m, x in pooled.values()))
    return pooled


def _check(cases, truths, renders):
    for i, case in enumerate(cases):
        sk = _stats_row(case, truths[i], renders["skia"][i])
        for name in ("bezraster 8-bit", "bezraster float"):
            s = _stats_row(case, truths[i], renders[name][i])
            where = f"{name}, {case.name}"
            assert s["mean"] <= TARGET_MEAN, f"{where}: mean error {s['mean']:.2f}/255"
            assert s["max"] <= TARGET_MAX, f"{where}: max error {s['max']:.2f}/255"
            assert s["mean"] < sk["mean"], f"{where}: mean {s['mean']:.2f} >= Skia's {sk['mean']:.2f}"
            assert s["max"] < sk["max"], f"{where}: max {s['max']:.2f} >= Skia's {sk['max']:.2f}"


# -------------------------------------------------------- the oracle itself

def test_oracle_rectangle_is_exact_per_pixel():
    x0, y0, x1, y1 = 3.3, 2.75, 17.6, 9.125
    verbs = np.array([o.MOVE, o.LINE, o.LINE, o.LINE, o.CLOSE], dtype=np.uint8)
    pts = np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
    exact = o.exact_coverage(verbs, pts, 20, 12)
    cols, rows = np.arange(20), np.arange(12)
    ox = np.clip(np.minimum(cols + 1, x1) - np.maximum(cols, x0), 0, 1)
    oy = np.clip(np.minimum(rows + 1, y1) - np.maximum(rows, y0), 0, 1)
    assert np.abs(exact - oy[:, None] * ox[None, :]).max() < 1e-12


def test_oracle_area_of_a_cubic_circle_matches_greens_formula():
    case = o.circle_case(radii=(3.0, 17.0))
    # Area enclosed by the cubics: 1/2 closed integral of (x y' - y x') dt, exactly.
    area = 0.0
    for ctrl in case.points.reshape(-1, 13, 2):
        for k in range(4):
            p = ctrl[3 * k:3 * k + 4]
            c = np.array([p[0], 3 * (p[1] - p[0]), 3 * (p[2] - 2 * p[1] + p[0]),
                          p[3] - 3 * p[2] + 3 * p[1] - p[0]])  # power basis
            x, y = np.polynomial.Polynomial(c[:, 0]), np.polynomial.Polynomial(c[:, 1])
            integral = (x * y.deriv() - y * x.deriv()).integ()
            area += 0.5 * (integral(1.0) - integral(0.0))
    got = o.exact_coverage(case.verbs, case.points, case.width, case.height).sum()
    # The oracle's own chords lose at most FLAT_TOL * (2/3) per unit of outline.
    assert 0 <= area - got <= o.circle_perimeter(case) * o.FLAT_TOL
    assert area - got > 0  # a real loss, so the bound above is not vacuous


def test_oracle_applies_fill_rules_to_a_pentagram():
    star = {c.name: c for c in o.shape_cases()}
    nonzero, evenodd = o.truth(star["star nonzero"]), o.truth(star["star evenodd"])
    # The centre winds twice: filled under nonzero, a hole under evenodd.
    assert nonzero.exact[127, 128] == pytest.approx(1.0)
    assert evenodd.exact[127, 128] == pytest.approx(0.0)
    assert nonzero.exact.sum() > evenodd.exact.sum() + 1000
    # The ideal accumulator differs from the truth only at the crossings.
    assert 0 < nonzero.limited.sum() < 40


def test_a_quarter_pixel_shift_fails_the_targets(glyph_set):
    """The comparison has teeth: a slightly misplaced rendering is caught."""
    cases, truths = glyph_set
    case, t = cases[2], truths[2]
    shifted = o.Case(case.name, case.verbs, case.points + (0.25, 0.0), case.width, case.height)
    s = o.error_stats(o.bezraster_coverage(shifted, None, True), t.exact, t.limited)
    assert s["mean"] > TARGET_MEAN and s["max"] > TARGET_MAX


# --------------------------------------------------------------- accuracy

def test_glyphs_meet_targets_and_beat_skia(glyph_set):
    cases, truths = glyph_set
    renders = _renders(cases)
    pooled = _table("glyph outlines, DejaVu Sans subset", cases, truths, renders)
    _check(cases, truths, renders)
    for name in ("bezraster 8-bit", "bezraster float"):
        assert pooled[name][0] <= TARGET_MEAN and pooled[name][1] <= TARGET_MAX
        assert pooled[name][0] < pooled["skia"][0] and pooled[name][1] < pooled["skia"][1]


def test_shapes_meet_targets_and_beat_skia(shape_set):
    cases, truths = shape_set
    renders = _renders(cases)
    _table("random curved shapes (model-limited pixels left out)", cases, truths, renders)
    _check(cases, truths, renders)


def test_model_limited_pixels_are_exact_or_follow_the_ideal_accumulator(shape_set):
    cases, truths = shape_set
    print("\nmodel-limited pixels (errors in 1/255, max over them): the ideal accumulator"
          " against the truth, bezraster against the truth and against the ideal, Skia")
    print(f"{'case':18}{'pixels':>7}{'ideal':>8}{'br':>8}{'br-ideal':>9}{'skia':>8}")
    seen = 0
    for case, t in zip(cases, truths):
        if not t.limited.any():
            continue
        seen += 1
        lim = t.limited
        br8 = o.bezraster_coverage(case, None, True)
        brf = o.bezraster_coverage(case, None, False)
        sk = o.skia_coverage(case)
        worst = lambda a, b: float(np.abs(a - b)[lim].max() * 255)
        print(f"{case.name:18}{int(lim.sum()):7d}{worst(t.accumulated, t.exact):8.1f}"
              f"{worst(br8, t.exact):8.1f}{worst(br8, t.accumulated):9.2f}{worst(sk, t.exact):8.1f}")
        # Where the path winds a pixel twice, the exact cut (kernels/exact.py)
        # gives the truth; elsewhere accumulation is at work and its ideal is
        # the reference.  Each pixel must be one or the other.
        for got in (br8, brf):
            either = np.minimum(np.abs(got - t.exact), np.abs(got - t.accumulated))
            assert float(either[lim].max() * 255) <= TARGET_MAX, case.name
    assert seen >= 4  # the self-intersecting cases do reach this check


def test_flattening_error_grows_with_tolerance(glyph_set):
    """The error left is the flattening's: it shrinks with the tolerance."""
    cases, truths = glyph_set
    rows = o.tolerance_sweep(cases[:3], truths[:3], (0.005, 0.02, 0.1))
    means = [r["mean"] for r in rows]
    assert means[0] < means[1] < means[2], means
    assert math.isfinite(rows[0]["max"])
