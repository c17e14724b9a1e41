"""Measure the figures the golden tolerance is derived from; print markdown tables.

    python -m goldens.measure            # every case (needs the .exact.png references)
    python -m goldens.measure NAME ...   # some cases

All figures are in 1/255 of a premultiplied channel value, per pixel the
largest over the four channels (goldens/support.py). Per case:

- Skia vs exact, bezraster vs exact, bezraster vs ideal accumulator: who is
  how far from the truth (max / mean over pixels).
- model px: pixels where the ideal accumulator itself departs from the truth
  by more than 1 (edges crossing or coinciding inside a pixel).
- |bezraster - Skia| on Skia's edge pixels (3x3 neighbourhood not constant):
  max and mean, the figures a plain bezraster-vs-Skia tolerance would bound.
- excess max / mean: the golden metric, and the verdict under TOLERANCE.

Then the same for deliberately wrong bezraster renders (goldens.support.WRONG),
and a summary of the gap between legit and wrong figures.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from goldens import support as gs
from goldens.skia_scene import render_scene


def max_mean(d: np.ndarray) -> str:
    return f"{d.max(initial=0):.0f} / {d.mean() if d.size else 0:.2f}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("cases", nargs="*")
    args = ap.parse_args(argv)
    names = args.cases or gs.case_names()

    print("### Per case, legit renders\n")
    print("| case | Skia vs exact | bezraster vs exact | bezraster vs accumulator | model px "
          "| edge \\|br-Skia\\| max / mean | excess max / mean | verdict |")
    print("|---|---|---|---|---:|---|---|---|")
    legit, wrong_rows = [], []
    for name in names:
        scene, refs = gs.load_scene(name), gs.load_references(name)
        actual = gs.render_actual(scene)
        skia, exact, acc, br = (gs.premultiply(x) for x in
                                (refs.skia, refs.exact, refs.accumulated, actual))
        dist = lambda a, b: np.abs(a - b).max(axis=-1)  # noqa: E731
        model_px = int((dist(acc, exact) > 1).sum())
        edge = gs.edge_mask(skia)
        m = gs.measure(refs, actual)
        legit.append((name, m))
        bad = gs.violations(m)
        print(f"| {name} | {max_mean(dist(skia, exact))} | {max_mean(dist(br, exact))} | "
              f"{max_mean(dist(br, acc))} | {model_px} | {max_mean(dist(br, skia)[edge])} | "
              f"{m.excess_max} / {m.excess_mean:.3f} | {'FAIL ' + '; '.join(bad) if bad else 'pass'} |",
              flush=True)
        for label, make in gs.WRONG.items():
            wrong = make(scene)
            if wrong is None or gs.pixel_diff(render_scene(wrong), refs.skia).max() \
                    <= gs.TOLERANCE.excess_max:
                continue  # nothing to change, or a change even Skia's own render hardly shows
            wa = gs.render_actual(wrong)
            wm = gs.measure(refs, wa)
            wedge = dist(gs.premultiply(wa), skia)[edge]
            wrong_rows.append((name, label, wm, max_mean(wedge), gs.violations(wm)))

    print("\n### Deliberately wrong bezraster renders\n")
    print("| case | wrong render | edge \\|br-Skia\\| max / mean | excess max / mean | rejected by |")
    print("|---|---|---|---|---|")
    for name, label, wm, edge_fig, caught in wrong_rows:
        print(f"| {name} | {label} | {edge_fig} | {wm.excess_max} / {wm.excess_mean:.3f} | "
              f"{', '.join(c.split(' ')[0] for c in caught) or '**not rejected**'} |")

    print("\n### Wrong renders by kind\n")
    print("| wrong render | renders | rejected | smallest excess max | median excess max |")
    print("|---|---:|---:|---:|---:|")
    for label in gs.WRONG:
        rows = [r for r in wrong_rows if r[1] == label]
        if rows:
            ex = sorted(r[2].excess_max for r in rows)
            print(f"| {label} | {len(rows)} | {sum(bool(r[4]) for r in rows)} | {ex[0]} | "
                  f"{ex[len(ex) // 2]} |")

    print("\n### Summary\n")
    lm = max(m.excess_max for _, m in legit)
    lmean = max(m.excess_mean for _, m in legit)
    print(f"- legit renders: largest excess_max {lm} "
          f"({', '.join(n for n, m in legit if m.excess_max == lm)}), "
          f"largest excess_mean {lmean:.3f}")
    if wrong_rows:
        wmin = min(wm.excess_max for _, _, wm, _, _ in wrong_rows)
        print(f"- wrong renders: smallest excess_max {wmin} "
              f"({', '.join(f'{n} {lab}' for n, lab, wm, _, _ in wrong_rows if wm.excess_max == wmin)})")
        missed = [f"{n} ({lab})" for n, lab, _, _, c in wrong_rows if not c]
        print(f"- wrong renders rejected: {len(wrong_rows) - len(missed)} of {len(wrong_rows)}"
              + (f"; not rejected: {', '.join(missed)}" if missed else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
