"""The exact-area oracle as a reference: the true area of every shape in every pixel
(bezraster.testing.oracle, which needs shapely), composited in floating point:
which renderer is closer to the truth.  Fill-only inputs."""

from __future__ import annotations

import importlib.util
import time

import numpy as np

from ...display import Layer
from ..core import Drawing, OracleUnavailable, Rendering
from ..measure import straight_rgba8


def load_oracle():
    """bezraster.testing.oracle (exact area coverage by shapely)."""
    if importlib.util.find_spec("shapely") is None:
        raise OracleUnavailable("the exact-area oracle needs shapely: "
                                "pip install 'bezraster[compare]' (or pip install shapely)")
    from ...testing import oracle
    return oracle


def render_oracle(d: Drawing) -> Rendering:
    """The exact-area image of a fill-only drawing, composited in floating point."""
    if not d.fill_only():
        raise OracleUnavailable("the oracle draws fills only, and this input has strokes")
    oracle = load_oracle()
    t0 = time.perf_counter()
    out = np.zeros((d.height, d.width, 4))
    if d.background is not None:
        out[:] = _premul_float(d.background)
    out = _oracle_ops(oracle, d, d.ops, out)
    image = straight_rgba8(out * 255.0)
    notes = ["exact area of every shape in every pixel (bezraster.testing.oracle, shapely), "
             "composited in floating point"]
    return Rendering("exact", image, time.perf_counter() - t0, 1, notes, "exact area")


def _oracle_ops(oracle, d: Drawing, ops, out: np.ndarray) -> np.ndarray:
    for op in ops:
        if isinstance(op, Layer):
            layer = _oracle_ops(oracle, d, op.ops, np.zeros_like(out)) * op.opacity
            out = layer + out * (1.0 - layer[..., 3:4])
            continue
        case = oracle.Case("", op.path.verbs, op.path.points, d.width, d.height, op.fill_rule)
        cov = oracle.truth(case).exact[..., None]
        src = _premul_float(op.paint)
        out = src * cov + out * (1.0 - src[3] * cov)
    return out


def _premul_float(color) -> np.ndarray:
    r, g, b, a = color
    return np.array([r * a, g * a, b * a, a])
