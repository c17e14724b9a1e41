"""The issue's stroke accuracy figures, on random self-crossing paths (docs/strokes.md).

    python tests/stroke_accuracy.py [cases]

1. Against the exact region (tests/stroke_reference.py: the SVG definition
   of curves, swept normals sampled finely, with Skia's turning-point
   pieces): random self-crossing cubic chains stroked with round joins and
   caps at widths 1.5-24, bezraster and skia-python side by side; mean
   |error| over the pixels the outline passes through and max over every
   pixel, in 1/255 (the worst case's, and the mean of the means).
2. Against Skia: random polylines and cubic chains with every join, cap,
   miter limit and dash, widths 0.5-30; PSNR of bezraster's alpha against
   Skia's (worst and median), and of each against the exact region of the
   same stroke (where the two disagree, which one is right).

Seeded, so a run repeats its figures.  Not a test: the property tests
(tests/test_stroke_properties.py) hold the bounds; this prints the table.
"""

from __future__ import annotations

import math
import statistics
import sys
from pathlib import Path

import numpy as np
import shapely

# This checkout's bezraster, not an installed one (python puts tests/ first).
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import stroke_reference as ref  # noqa: E402
import test_stroke_properties as props  # noqa: E402

JOINS = ("miter", "round", "bevel")
CAPS = ("butt", "round", "square")


def random_chain(rng):
    start = tuple(rng.uniform(8, 88, 2))
    controls = [tuple(p) for p in rng.uniform(8, 88, (3 * int(rng.integers(1, 4)), 2))]
    return start, controls


def self_crossing(path) -> bool:
    fine = ref.sampled_polylines(path.verbs, path.points, 0.05)[0][0]
    return not shapely.LineString(fine).is_simple


def exact_region_figures(cases: int, rng) -> dict:
    ours, skia = [], []
    while len(ours) < cases:
        path = props.cubic_path(*random_chain(rng))
        if not self_crossing(path):
            continue
        width = float(rng.uniform(1.5, 24.0))
        exact = ref.coverage(ref.curve_region(path.verbs, path.points, width, "round", "round"),
                             props.W, props.H)
        ours.append(ref.error_stats(props.render(path, width, join="round", cap="round"), exact))
        skia.append(ref.error_stats(props.skia_render(path, width, join="round", cap="round"),
                                    exact))
    return {name: {"mean": statistics.mean(s["mean"] for s in stats),
                   "worst mean": max(s["mean"] for s in stats),
                   "max": max(s["max"] for s in stats)}
            for name, stats in (("bezraster", ours), ("skia", skia))}


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    mse = float(np.mean((a - b) ** 2))
    return math.inf if mse == 0.0 else 10.0 * math.log10(1.0 / mse)


def skia_psnr_figures(cases: int, rng) -> dict:
    values = []
    for i in range(cases):
        if i % 2:
            path = props.cubic_path(*random_chain(rng))
        else:
            pts = [tuple(p) for p in rng.uniform(8, 88, (int(rng.integers(3, 8)), 2))]
            path = props.polyline_path(pts, bool(rng.integers(2)))
        width = float(rng.uniform(0.5, 30.0))
        style = {"join": JOINS[rng.integers(3)], "cap": CAPS[rng.integers(3)],
                 "miter_limit": float(rng.uniform(1.0, 8.0))}
        dash = None
        if rng.integers(2):
            dash = (list(rng.uniform(1.0, 24.0, int(rng.integers(1, 5)))),
                    float(rng.uniform(-30, 30)))
        args = dict(style)
        if dash:
            args["dash"], args["dash_offset"] = dash
        ours, skia = props.render(path, width, **args), props.skia_render(path, width, **args)
        exact = ref.coverage(ref.curve_region(path.verbs, path.points, width, style["join"],
                                              style["cap"], style["miter_limit"],
                                              *(dash or (None, 0.0))), props.W, props.H)
        values.append((psnr(ours, skia), psnr(ours, exact), psnr(skia, exact),
                       str(path), width, args))
    worst = min(values, key=lambda v: v[0])
    return {"worst": worst[0], "median": statistics.median(v[0] for v in values),
            "worst case": worst[3:], "worst case against exact": worst[1:3],
            "exact": {name: (min(v[k] for v in values), statistics.median(v[k] for v in values))
                      for k, name in ((1, "bezraster"), (2, "skia"))}}


def main(argv) -> None:
    cases = int(argv[1]) if len(argv) > 1 else 200
    rng = np.random.default_rng(9)
    if len(argv) > 2 and argv[2] == "--skia-only":  # the second table alone
        f = skia_psnr_figures(cases, rng)
        print(f)
        return
    print(f"exact region, {cases} random self-crossing cubic chains, round joins and caps, "
          f"widths 1.5-24 (1/255):")
    for name, f in exact_region_figures(cases, rng).items():
        print(f"  {name:10} edge mean {f['mean']:6.2f} (worst case {f['worst mean']:6.2f}), "
              f"max {f['max']:6.1f}")
    f = skia_psnr_figures(cases, rng)
    print(f"against Skia, {cases} random strokes (every join, cap, miter limit, dash; widths "
          f"0.5-30): PSNR worst {f['worst']:.1f} dB, median {f['median']:.1f} dB")
    print(f"  the worst: {f['worst case']}")
    print("  its PSNR against the exact region: bezraster {:.1f} dB, skia {:.1f} dB".format(
        *f["worst case against exact"]))
    for name, (low, mid) in f["exact"].items():
        print(f"  {name:10} against the exact region: PSNR worst {low:.1f} dB, "
              f"median {mid:.1f} dB")


if __name__ == "__main__":
    main(sys.argv)
