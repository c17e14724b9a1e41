"""The SVG conformance cases (tests/svg_conformance/): each small document
tests one rule; bezraster's image must meet the issue's criterion against
the expected image (harness.py); the cases of gradients, patterns, clips,
masks and blend modes check the reader's wiring to the Canvas paint API.
``python tests/svg_conformance/run.py`` prints the per-category scores of
bezraster and skia.SVGDOM.
"""

from __future__ import annotations

import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "svg_conformance"))
pytest.importorskip("skia", reason="the expected images are drawn by skia.SVGDOM")

from cases import CASES, PLAIN  # noqa: E402
from harness import expected, judge, render_bezraster  # noqa: E402


@pytest.mark.parametrize("case", [pytest.param(c, id=f"{c.category}/{c.name}") for c in CASES])
def test_case(case):
    ok, why = judge(case, render_bezraster(case.svg))
    assert ok, why


def test_case_names_are_unique():
    names = [c.name for c in CASES]
    assert len(names) == len(set(names))


def test_the_criterion_rejects_wrong_renders():
    """A render shifted 2 px, or a square of another colour, fails; the
    expected image itself and an edge-only difference pass."""
    from harness import Case, render_skia
    case = Case("plain", "self", PLAIN, ref=PLAIN)
    good = render_skia(PLAIN)
    assert judge(case, good)[0]
    shifted = np.roll(good, 2, axis=1)
    assert not judge(case, shifted)[0]
    recolored = good.copy()
    recolored[good[..., 3] > 0, 0] = 60
    assert not judge(case, recolored)[0]
    edge = good.copy()
    edge[10, 10:20, 3] = 128  # 10 half-covered pixels (0.28%): under the 0.5% allowed
    assert judge(case, edge)[0]
    # probes: a wrong colour at a probe fails
    probe = Case("p", "self", PLAIN, probes=((30, 30, (0, 128, 0)),))
    assert judge(probe, good)[0] and not judge(probe, recolored)[0]


def test_expected_images_are_not_blank():
    """A reference that draws nothing would make 'draws nothing' pass."""
    blank = [c.name for c in CASES if c.ref is not None and c.ref.count("<") > 2
             and (expected(c) > 250).all()]
    assert not blank, blank
