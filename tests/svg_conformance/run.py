"""Score renderers on the conformance cases, per category.

    python tests/svg_conformance/run.py            # bezraster of this tree and skia
    PYTHONPATH=/other/tree python tests/svg_conformance/run.py --renderer bezraster
    python tests/svg_conformance/run.py --failures  # list what fails, and why

The bezraster scored is the one ``import bezraster`` finds: run from the
source tree, or point PYTHONPATH at another one to score it.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from cases import CASES  # noqa: E402
from harness import RENDERERS, expected, judge  # noqa: E402


def score(renderers, show_failures: bool = False):
    table = defaultdict(lambda: defaultdict(int))
    references = {c.name: expected(c) for c in CASES}
    for case in CASES:
        table[case.category]["cases"] += 1
        for name in renderers:
            try:
                ok, why = judge(case, RENDERERS[name](case.svg), references[case.name])
            except Exception as exc:  # a crash fails the case, and says so
                ok, why = False, f"{type(exc).__name__}: {exc}"
            table[case.category][name] += ok
            if show_failures and not ok:
                print(f"FAIL {name:9s} {case.category}/{case.name}: {why}")
    return table


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--renderer", action="append", choices=sorted(RENDERERS))
    parser.add_argument("--failures", action="store_true")
    args = parser.parse_args()
    renderers = args.renderer or ["bezraster", "skia"]
    table = score(renderers, args.failures)
    print(f"{'category':15s} {'cases':>5s} " + " ".join(f"{r:>9s}" for r in renderers))
    totals = defaultdict(int)
    for category, row in table.items():
        print(f"{category:15s} {row['cases']:5d} " + " ".join(f"{row[r]:9d}" for r in renderers))
        for key, value in row.items():
            totals[key] += value
    print(f"{'all':15s} {totals['cases']:5d} " + " ".join(f"{totals[r]:9d}" for r in renderers))


if __name__ == "__main__":
    main()
