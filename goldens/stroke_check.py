"""Check the stroke references (goldens/stroke_oracle.py) against geometry Skia did not make.

    python -m goldens.stroke_check            # closed forms and every stroke case
    python -m goldens.stroke_check NAME ...   # some cases

The reference of a stroke is Skia's outline at resScale 1024 united with the
SVG-definition region of goldens/svg_stroke.py. This script shows what each
part contributes and checks both, in 1/255 of coverage:

1. Closed forms built directly in shapely: a capsule (a segment with round
   caps), a rectangle (butt caps), a longer rectangle (square caps), an
   annulus (a circle's stroke), a disk (a circle stroked wider than its
   diameter), a dashed line (its dashes' rectangles), a miter corner.
2. Every stroke case: Skia's outline against the SVG-definition rebuild (not
   for dashed strokes, which are not rebuilt), with the area only one of them
   covers; Skia's outline against itself at 4 x resScale (convergence); and
   the reference against Skia's outline alone (what the union changes).

The figures, and where and why the two geometries differ, are in
goldens/README.md.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np
import shapely

from bezraster.testing import oracle
from goldens import stroke_oracle as so
from goldens import layout
from goldens.svg_stroke import join, segment_sweep


# --- comparisons ---------------------------------------------------------------------------------

def compare(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """max and mean |a - b| in 1/255."""
    diff = np.abs(a - b) * 255
    return float(diff.max()), float(diff.mean())


def closed_forms() -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
    """(name, Skia-outline coverage, reference coverage, closed-form coverage), 64 x 48 px."""
    W, H = 64, 48
    out = []

    def add(label: str, d: str, width: float, region, **keys):
        shape = {"path": d, "stroke": "#000", "stroke_width": width, **keys}
        exact = oracle.region_coverage(shapely.intersection(region, shapely.box(0, 0, W, H)), W, H)
        out.append((label, so.stroke_coverage(shape, W, H, "skia"),
                    so.stroke_coverage(shape, W, H), exact))

    line = "M 9.3 30.2 L 51.7 14.6"
    seg = shapely.LineString([(9.3, 30.2), (51.7, 14.6)])
    add("capsule (round caps)", line, 9, seg.buffer(4.5, quad_segs=1024), line_cap="round")
    add("rectangle (butt caps)", line, 9, seg.buffer(4.5, cap_style="flat"), line_cap="butt")
    add("longer rectangle (square caps)", line, 9,
        seg.buffer(4.5, cap_style="square", join_style="mitre"), line_cap="square")
    centre = shapely.Point(31.7, 23.4)
    add("annulus (SVG-arc circle)",
        "M 48.2 23.4 A 16.5 16.5 0 1 1 15.2 23.4 A 16.5 16.5 0 1 1 48.2 23.4 Z", 5.5,
        centre.buffer(19.25, quad_segs=1024).difference(centre.buffer(13.75, quad_segs=1024)))
    add("disk (circle r 5 stroked 16 wide)",
        "M 36.7 23.4 A 5 5 0 1 1 26.7 23.4 A 5 5 0 1 1 36.7 23.4 Z", 16,
        centre.buffer(13, quad_segs=1024))
    add("dashed line [7, 4] offset 2.5", "M 4.3 24 L 60.1 24", 5,
        shapely.union_all([shapely.box(max(4.3, x), 21.5, min(60.1, x + 7), 26.5)
                           for x in np.arange(4.3 - 2.5, 60.1, 11.0)]), dash=[7, 4], dash_offset=2.5)
    v, r = np.array([32.2, 8.6]), 3.0
    p0, p2 = np.array([8.1, 40.3]), np.array([55.4, 38.9])
    d1, d2 = (v - p0) / np.hypot(*(v - p0)), (p2 - v) / np.hypot(*(p2 - v))
    add("miter corner", "M 8.1 40.3 L 32.2 8.6 L 55.4 38.9", 6,
        shapely.union_all([segment_sweep(np.array([p0, v]), 1.0, r, 1.0),
                           segment_sweep(np.array([v, p2]), 1.0, r, 1.0),
                           join(v, d1, d2, r, "miter", 4.0)]), line_join="miter")
    return out


def case_check(name: str) -> dict:
    """Figures of one case, worst over its stroked shapes (1/255; areas in px^2)."""
    sc = json.loads(layout.case_file(name).read_text())
    W, H = sc["width"], sc["height"]
    row = {"svg max": None, "svg mean": None, "skia only": 0.0, "svg only": 0.0,
           "4x max": 0.0, "union max": 0.0, "not rebuilt": set()}
    for shape in sc["shapes"]:
        if shape.get("stroke") is None:
            continue
        skia_cov = so.stroke_coverage(shape, W, H, "skia")
        saved = so.RES_SCALE
        so.RES_SCALE = saved * 4
        try:
            finer = so.stroke_coverage(shape, W, H, "skia")
        finally:
            so.RES_SCALE = saved
        row["4x max"] = max(row["4x max"], compare(skia_cov, finer)[0])
        reference = so.stroke_coverage(shape, W, H)
        row["union max"] = max(row["union max"], compare(reference, skia_cov)[0])
        skia_region, _ = so.stroke_region(shape, W, H, "skia")
        svg_region = so.svg_region(shape, W, H)
        if svg_region is None:
            hair = so.hairline_factor(float(shape.get("stroke_width", 1.0)),
                                      shape.get("transform", so.IDENTITY)) is not None
            row["not rebuilt"].add("hairline" if hair else "dashed")
            continue
        m, a = compare(skia_cov, so.stroke_coverage(shape, W, H, "svg"))
        row["svg max"], row["svg mean"] = max(row["svg max"] or 0, m), max(row["svg mean"] or 0, a)
        row["skia only"] += shapely.difference(skia_region, svg_region).area
        row["svg only"] += shapely.difference(svg_region, skia_region).area
    return row


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cases", nargs="*")
    args = ap.parse_args(argv)
    if not args.cases:
        print("### Closed forms (1/255, max / mean over the canvas)\n")
        print("| stroke | Skia's outline vs closed form | reference vs closed form |")
        print("|---|---|---|")
        for label, skia_cov, reference, exact in closed_forms():
            (m1, a1), (m2, a2) = compare(skia_cov, exact), compare(reference, exact)
            print(f"| {label} | {m1:.3f} / {a1:.4f} | {m2:.3f} / {a2:.4f} |", flush=True)
    names = args.cases or [f.stem for f in layout.case_paths(("stroke",))]
    print("\n### Every stroke case\n")
    print("Skia's outline (resScale 1024) against the SVG-definition rebuild: max / mean (1/255) and")
    print("the area (px^2) only one of them covers; Skia's outline against 4 x resScale; and how far")
    print("the reference (the union) is from Skia's outline alone. Hairlines have no Skia outline:")
    print("their reference is the hairline model, and the 4x column checks its dashing only.\n")
    print("| case | Skia vs SVG max / mean | Skia-only area | SVG-only area | Skia vs 4x resScale "
          "| reference vs Skia |")
    print("|---|---|---:|---:|---:|---:|")
    for name in names:
        r = case_check(name)
        skipped = " and ".join(sorted(r["not rebuilt"]))
        if r["svg max"] is None:
            svg = f"{skipped}: not rebuilt | - | -"
        else:
            svg = (f"{r['svg max']:.2f} / {r['svg mean']:.4f}{' (' + skipped + ' shapes not rebuilt)' if skipped else ''}"
                   f" | {r['skia only']:.2f} | {r['svg only']:.2f}")
        print(f"| {name} | {svg} | {r['4x max']:.3f} | {r['union max']:.2f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
