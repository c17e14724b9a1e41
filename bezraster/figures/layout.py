"""Label placement: put each label near its anchor, off the curve and off the
other labels.

The figure first registers what labels must not cover (obstacles): lines
and curves as polylines, markers as discs, placed text as boxes.  Polylines
are resampled to points at most ``STEP`` apart, so "does this box cover
the curve" is "does the box, grown by the obstacle's clearance, contain a
sample", a vectorised count.  A sample spacing of STEP with clearance c
misses no line thicker than 0 as long as c >= STEP / 2 (a segment crossing
the grown box passes within STEP / 2 of a sample inside it).

``place`` tries candidate boxes around the anchor (16 directions, a few
distances) and keeps the cheapest, where the cost adds up:

* each covered obstacle sample, times the obstacle's weight (the curve
  weighs most; a light fill like the hull weighs nothing and is not added);
* the area shared with placed labels (they must not overlap at all);
* the area outside the allowed region;
* the distance from the anchor (near is better), and a small penalty for
  directions away from a preferred one (``prefer``), so that ties go to a
  consistent side.

Greedy, in the order the figure places labels: the most important first.
Not optimal, but figures have a dozen labels, not hundreds, and a fixed
order gives the same figure every time.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

STEP = 2.0            # obstacle sample spacing, logical px
OVERLAP_COST = 400.0  # per px^2 of overlap with a placed label
OUTSIDE_COST = 400.0  # per px^2 outside the region
DISTANCE_COST = 0.6   # per px from the anchor
DIRECTION_COST = 4.0  # for the direction opposite to ``prefer`` (0 along it)

Box = tuple[float, float, float, float]


def resample(points, step: float = STEP) -> np.ndarray:
    """The polyline's vertices plus points on each segment at most ``step`` apart."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    if len(pts) < 2:
        return pts
    out = [pts[:1]]
    for p, q in zip(pts[:-1], pts[1:]):
        n = max(1, int(math.ceil(math.hypot(*(q - p)) / step)))
        f = np.arange(1, n + 1)[:, None] / n
        out.append(p + (q - p) * f)
    return np.concatenate(out)


def _overlap(a: Box, b: Box) -> float:
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return w * h if w > 0 and h > 0 else 0.0


def _area(b: Box) -> float:
    return max(0.0, b[2] - b[0]) * max(0.0, b[3] - b[1])


class Layout:
    """Obstacles and placed labels inside a region (x0, y0, x1, y1)."""

    def __init__(self, region: Box, gap: float = 2.0):
        self.region = region
        self.gap = gap  # minimum empty space kept between two labels
        self._samples: list[np.ndarray] = []   # (n, 2) arrays
        self._pads: list[float] = []
        self._weights: list[float] = []
        self.boxes: list[Box] = []

    # ---------------------------------------------------------- obstacles
    def avoid_polyline(self, points, clearance: float = 3.0, weight: float = 10.0) -> None:
        """Keep labels ``clearance`` px away from the polyline."""
        self._add(resample(points), max(clearance, STEP / 2), weight)

    def avoid_point(self, x: float, y: float, radius: float, weight: float = 20.0) -> None:
        """Keep labels off a disc (a marker) of ``radius``."""
        a = np.linspace(0, 2 * math.pi, 13)
        ring = np.column_stack([x + radius * np.cos(a), y + radius * np.sin(a)])
        self._add(np.vstack([[x, y], resample(ring)]), 1.5, weight)

    def avoid_box(self, box: Box) -> None:
        """A region no label may overlap (a panel, a legend, a placed label)."""
        self.boxes.append(tuple(box))

    def _add(self, samples: np.ndarray, pad: float, weight: float) -> None:
        self._samples.append(samples)
        self._pads.append(pad)
        self._weights.append(weight)

    # ------------------------------------------------------------- scoring
    def cost(self, box: Box) -> float:
        """What covering ``box`` costs (see the module docstring)."""
        x0, y0, x1, y1 = box
        total = 0.0
        for pts, pad, weight in zip(self._samples, self._pads, self._weights):
            inside = ((pts[:, 0] > x0 - pad) & (pts[:, 0] < x1 + pad) &
                      (pts[:, 1] > y0 - pad) & (pts[:, 1] < y1 + pad))
            total += weight * float(np.count_nonzero(inside))
        g = self.gap
        grown = (x0 - g, y0 - g, x1 + g, y1 + g)
        total += OVERLAP_COST * sum(_overlap(grown, b) for b in self.boxes)
        rx0, ry0, rx1, ry1 = self.region
        inside_area = _overlap(box, self.region)
        total += OUTSIDE_COST * (_area(box) - inside_area)
        return total

    def candidates(self, anchor, size, offsets: Sequence[float], directions: int = 16,
                   prefer=None):
        """(box, penalty) pairs around ``anchor`` for a block of ``size``.

        A candidate in direction u at offset d puts the box so that its
        centre is anchor + u d + (u_x w / 2, u_y h / 2): the box's nearest
        side or corner is about d from the anchor, whatever the direction.
        """
        ax, ay = anchor
        w, h = size
        if prefer is not None:
            pn = math.hypot(*prefer)
            prefer = (prefer[0] / pn, prefer[1] / pn) if pn > 0 else None
        for d in offsets:
            for k in range(directions):
                a = 2 * math.pi * k / directions
                ux, uy = math.cos(a), math.sin(a)
                cx = ax + ux * d + ux * w / 2
                cy = ay + uy * d + uy * h / 2
                box = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
                penalty = DISTANCE_COST * d
                if prefer is not None:
                    penalty += DIRECTION_COST * (1 - (ux * prefer[0] + uy * prefer[1])) / 2
                yield box, penalty

    def place(self, anchor, size, offsets: Sequence[float] = (6, 10, 16, 24, 34, 46),
              prefer=None, directions: int = 16) -> Box:
        """The cheapest candidate box for a block of ``size`` = (w, h) near
        ``anchor``; it is recorded so later labels avoid it."""
        best, best_cost = None, math.inf
        for box, penalty in self.candidates(anchor, size, offsets, directions, prefer):
            c = self.cost(box) + penalty
            if c < best_cost:
                best, best_cost = box, c
        self.boxes.append(best)
        return best

    def place_among(self, boxes: Sequence[Box], optional: bool = False) -> Box | None:
        """The cheapest of explicitly given candidate boxes (recorded).
        ``optional``: return None (place nothing) rather than overlap a
        placed label or leave the region; for labels a figure can do without."""
        best = min(boxes, key=self.cost)
        if optional and (self._overlaps_label(best) or _overlap(best, self.region) < _area(best)):
            return None
        self.boxes.append(tuple(best))
        return tuple(best)

    def _overlaps_label(self, box: Box) -> bool:
        return any(_overlap(box, b) > 0 for b in self.boxes)


def align_for(box: Box, anchor) -> str:
    """Text alignment inside a label box placed beside ``anchor``: flush
    towards the anchor (right-aligned to the left of it, centred above or
    below it)."""
    cx = (box[0] + box[2]) / 2
    w = box[2] - box[0]
    if cx < anchor[0] - w * 0.3:
        return "end"
    if cx > anchor[0] + w * 0.3:
        return "start"
    return "middle"
