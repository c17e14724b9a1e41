"""The benchmark's stroke sweep: every join and cap at widths 1.5 to 30.

Issue 9's target is a ratio to skia-python on "strokes of every join and
cap at widths 1.5-30", not only on the three stroke scenes (e, f, g).  The
sweep is one scene per (join, cap, width), named ``s-<join>-<cap>-<width>``
(``s-round-butt-6``), each the same 120 open chains of four cubics whose
knots scatter around their centre, so that most chains cross themselves and
turn tightly somewhere (loops, cusps, folds of the pen): the cases a
stroker gets wrong or slow.  They are not in the default run (27 scenes);
``bezraster bench --scenes strokes`` runs them all, and single names run
alone.
"""

from __future__ import annotations

import numpy as np

from ..verbs import CUBIC, MOVE
from .bench_scenes import WHITE, BenchScene, stroke_op

JOINS = ("miter", "round", "bevel")
CAPS = ("butt", "round", "square")
WIDTHS = (1.5, 6.0, 30.0)

#: name -> builder, as bench_scenes.SCENES; GROUP names them all.
SCENES = {}
GROUP = "strokes"


def tangled_chains(count: int = 120, seed: int = 12) -> list[tuple[np.ndarray, np.ndarray, tuple]]:
    """``count`` open chains of 4 cubics (13 points scattered normally, sigma
    15-60 px, around a centre on 1024 x 1024) with random opaque colours."""
    rng = np.random.default_rng(seed)
    verbs = np.array([MOVE] + [CUBIC] * 4, dtype=np.uint8)
    chains = []
    for _ in range(count):
        centre = rng.uniform(64, 960, 2)
        points = centre + rng.normal(0.0, rng.uniform(15, 60), (13, 2))
        color = (*rng.uniform(0, 0.8, 3).tolist(), 1.0)
        chains.append((verbs, points, color))
    return chains


def _label(width: float) -> str:
    return f"{width:g}"


def _builder(join: str, cap: str, width: float):
    def build() -> BenchScene:
        ops = [stroke_op(verbs, points, color, width, join=join, cap=cap)
               for verbs, points, color in tangled_chains()]
        return BenchScene(f"s-{join}-{cap}-{_label(width)}",
                          f"120 tangled 4-cubic chains, width {width:g}, {join} joins, "
                          f"{cap} caps", 1024, 1024, WHITE, ops)
    return build


for _join in JOINS:
    for _cap in CAPS:
        for _width in WIDTHS:
            SCENES[f"s-{_join}-{_cap}-{_label(_width)}"] = _builder(_join, _cap, _width)
