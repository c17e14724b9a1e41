"""The built-in example scene (``bezraster render --example``).

Built in code rather than shipped as JSON so that the lettering comes from
the bundled font through the same text layout the figures use.
"""

from __future__ import annotations

import math

from ..text import text_path

WIDTH, HEIGHT = 640, 360


def _blob(cx: float, cy: float, r: float, wobble: float, phase: float) -> list:
    """A closed curve of four cubics around (cx, cy), as scene curves."""
    k = 4.0 / 3.0 * (math.sqrt(2.0) - 1.0)
    pts = []
    for i in range(4):
        a = phase + i * math.pi / 2
        rr = r * (1.0 + wobble * (-1) ** i)
        pts.append((cx + rr * math.cos(a), cy + rr * math.sin(a), a, rr))
    curves = []
    for i in range(4):
        x0, y0, a0, r0 = pts[i]
        x3, y3, a3, r3 = pts[(i + 1) % 4]
        c1 = (x0 - k * r0 * math.sin(a0), y0 + k * r0 * math.cos(a0))
        c2 = (x3 + k * r3 * math.sin(a3), y3 - k * r3 * math.cos(a3))
        curves.append([[x0, y0], list(c1), list(c2), [x3, y3]])
    return curves


def _star(cx: float, cy: float, r: float, points: int = 5) -> str:
    corners = []
    for i in range(points):
        a = -math.pi / 2 + i * 2 * math.pi * 2 / points
        corners.append(f"{cx + r * math.cos(a):.3f} {cy + r * math.sin(a):.3f}")
    return "M " + " L ".join(corners) + " Z"


def scene() -> dict:
    """A scene showing fills of cubics, quadratics, both fill rules and text."""
    title = text_path("bezraster", 64, 40, 300).to_svg(precision=3)
    caption = text_path("exact-area anti-aliasing of Bézier curves", 18, 44, 334).to_svg(precision=3)
    return {
        "width": WIDTH, "height": HEIGHT, "background": "#fbfaf7",
        "shapes": [
            {"curves": _blob(170, 135, 95, 0.18, 0.3), "fill": "#1f77b4aa"},
            {"curves": _blob(300, 120, 80, 0.25, 1.1), "fill": "#ff7f0e99"},
            {"curves": _blob(235, 190, 70, 0.3, 2.0), "fill": "#2ca02c88"},
            {"path": "M 380 250 Q 440 80 500 250 T 620 250 Z", "fill": "#9467bdcc"},
            {"path": _star(500, 120, 80), "fill": "#d62728bb", "fill_rule": "evenodd"},
            {"path": title, "fill": "#222222"},
            {"path": caption, "fill": "#555555"},
        ],
    }
