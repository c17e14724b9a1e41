"""Measure the paint goldens: the figures their tolerance is derived from.

    python -m goldens.measure_paint            # every case, markdown tables
    python -m goldens.measure_paint NAME ...   # some cases

All figures in 1/255 of a premultiplied channel, per pixel the largest over
the channels (goldens/support.py). Per case: Skia and bezraster
against the exact image (goldens/paint_oracle.py), |bezraster - Skia|, the
golden metric (excess max / mean) with its verdict, and PSNR against Skia.

Then the wrong renders (goldens.paint_support.WRONG: the other spread,
the other blend mode, a clip or a mask moved by half a pixel, an evenodd
clip drawn nonzero, the focal point moved, the opacity x 0.9, the mask mode
swapped), each drawn by bezraster and by Skia. A wrong render counts when
its own exact image differs from the case's by more than the bound
(otherwise no tolerance should be asked to see it); every counted one must
be rejected.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from collections import defaultdict

import numpy as np

from goldens import paint_oracle
from goldens import paint_support as ps
from goldens import support as gs
from goldens.generate_paint import render_scene


def max_mean(d: np.ndarray) -> str:
    return f"{d.max():.0f} / {d.mean():.2f}"


def legit_table(names) -> list:
    print("| case | Skia vs exact | bezraster vs exact | \\|bezraster - Skia\\| | "
          "excess max / mean | PSNR dB | verdict |")
    print("|---|---|---|---|---|---:|---|")
    rows = []
    for name in names:
        m, bad, refs, actual = ps.compare(name)
        p = ps.psnr(refs.skia, actual)
        rows.append((name, m, p))
        print(f"| {name} | {max_mean(gs.pixel_diff(refs.skia, refs.exact))} | "
              f"{max_mean(gs.pixel_diff(actual, refs.exact))} | "
              f"{m.diff_max} / {m.diff_mean:.2f} | {m.excess_max} / {m.excess_mean:.3f} | "
              f"{p:.1f} | {'pass' if not bad else 'FAIL ' + '; '.join(bad)} |")
    return rows


def wrong_table(names) -> dict:
    bound = ps.TOLERANCE.excess_max
    by_kind = defaultdict(list)
    for name in names:
        scene = ps.load_scene(name)
        refs = ps.load_references(name)
        truth = gs.premultiply(refs.exact)
        for kind, wrong in ps.WRONG.items():
            changed = wrong(scene)
            if changed is None:
                continue
            change = float(np.abs(paint_oracle.render_exact(changed) - truth).max())
            ours = gs.measure(refs, ps.render_actual(changed), model_allowance=False)
            skias = gs.measure(refs, render_scene(changed), model_allowance=False)
            by_kind[kind].append((name, change, ours, skias))
    print("\n| wrong render | renders | counted (ideal image changes > "
          f"{bound}) | rejected (bezraster / Skia) | smallest excess max (bezraster / Skia) "
          "| median |")
    print("|---|---:|---:|---:|---:|---:|")
    for kind, items in by_kind.items():
        counted = [(n, c, o, s) for n, c, o, s in items if c > bound]
        rejected_ours = sum(bool(gs.violations(o, ps.TOLERANCE)) for _, _, o, _ in counted)
        rejected_skia = sum(bool(gs.violations(s, ps.TOLERANCE)) for _, _, _, s in counted)
        smallest = (min(o.excess_max for _, _, o, _ in counted) if counted else "-",
                    min(s.excess_max for _, _, _, s in counted) if counted else "-")
        median = statistics.median(o.excess_max for _, _, o, _ in counted) if counted else "-"
        print(f"| {kind} | {len(items)} | {len(counted)} | {rejected_ours} / {rejected_skia} | "
              f"{smallest[0]} / {smallest[1]} | {median} |")
    return by_kind


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cases", nargs="*", help="case names (default: all)")
    args = ap.parse_args(argv)
    names = args.cases or ps.case_names()
    rows = legit_table(names)
    by_kind = wrong_table(names)
    worst = max(rows, key=lambda r: r[1].excess_max)
    worst_mean = max(rows, key=lambda r: r[1].excess_mean)
    worst_psnr = min(rows, key=lambda r: r[2])
    counted = [(k, n, o) for k, items in by_kind.items() for n, c, o, _ in items
               if c > ps.TOLERANCE.excess_max]
    smallest = min(counted, key=lambda t: t[2].excess_max) if counted else None
    print("\n### Summary\n")
    print(f"- legit renders: largest excess max {worst[1].excess_max} ({worst[0]}), largest "
          f"excess mean {worst_mean[1].excess_mean:.3f} ({worst_mean[0]}), worst PSNR "
          f"{worst_psnr[2]:.1f} dB ({worst_psnr[0]})")
    if smallest:
        rejected = sum(bool(gs.violations(o, ps.TOLERANCE)) for _, _, o in counted)
        print(f"- wrong renders counted: {len(counted)}, rejected {rejected}; smallest excess "
              f"max {smallest[2].excess_max} ({smallest[1]}, {smallest[0]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
