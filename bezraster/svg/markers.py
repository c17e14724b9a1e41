"""Markers: marker-start, marker-mid and marker-end on paths, lines,
polylines and polygons (SVG 1.1, 11.6; SVG 2, "Markers").

The vertices are the ends of the path's segments (an arc is one segment,
however many cubics it becomes: svgpath reports where each command ends),
its first point carries marker-start, its last marker-end, every other one
marker-mid.  ``orient="auto"`` turns the marker to the bisector of the
directions in and out of the vertex (at a subpath's start only out, at its
end only in, except that a closed subpath's first and last vertex take the
closing segment and the first segment); ``auto-start-reverse`` turns the
start marker round; an angle fixes it.

Each marker is its content in the marker's viewport (markerWidth x
markerHeight, default 3 x 3, with viewBox and preserveAspectRatio), scaled
by the stroke width unless markerUnits="userSpaceOnUse", its (refX, refY)
put on the vertex, clipped to the viewport unless overflow is visible.
The content inherits from the marker's ancestors, and ``context-fill`` /
``context-stroke`` in it are the shape's paints.  A marker drawn from
inside itself is skipped and reported.
"""

from __future__ import annotations

import math
import re

from ..path import CLOSE, MOVE, points_per_verb
from .display import SVGGroup
from .geometry import command_ends
from .guard import local
from .units import Viewport, parse_length, to_px
from .viewport import compose, fit, parse_view_box, rotate, scale, translate

_ANGLE_UNITS = {"": 1.0, "deg": 1.0, "rad": 180.0 / math.pi, "grad": 0.9, "turn": 360.0}


class Markers:
    def __init__(self, converter):
        self.conv = converter
        self.report = converter.report
        self.active: set[int] = set()

    def of_shape(self, el, tag, style, matrix, path, paints) -> list:
        refs = [style[f"marker-{k}"] for k in ("start", "mid", "end")]
        if not any(refs):
            return []
        markers = [self._marker(ref) for ref in refs]
        if not any(markers):
            return []
        ends = self.conv.geometry.path_data(el)[1] if tag == "path" else \
            self.conv.geometry.points(el, tag == "polygon")[1] if tag != "line" else \
            command_ends(path)
        points = vertices(path, ends)
        # A path of movetos alone draws nothing, and renderers agree it gets
        # no markers either: markers mark the vertices of drawn segments.
        if not points or all(v == MOVE for v in path.verbs.tolist()):
            return []
        width = style.px("stroke-width")
        items = []
        for i, (x, y, angle) in enumerate(points):
            which = 0 if i == 0 else 2 if i == len(points) - 1 else 1
            for k in ([0, 2] if len(points) == 1 else [which]):
                if markers[k] is not None:
                    items += self.instance(markers[k], x, y, angle, k == 0, width, matrix,
                                           paints)
        return items

    def _marker(self, ref):
        if ref is None:
            return None
        target = self.conv.ids.get(ref.ref or "")
        if target is None or local(target.tag) != "marker":
            self.report.add(f"marker reference to no <marker> ({ref.ref or ref.other}, ignored)")
            return None
        if id(target) in self.active:
            self.report.add(f"<marker id={ref.ref!r}> inside itself (skipped)")
            return None
        return target

    def instance(self, marker, x, y, angle, is_start, stroke_width, matrix, paints) -> list:
        mstyle = self.conv.tree_style(marker)
        vp = mstyle.viewport
        mw = to_px(parse_length(marker.get("markerWidth")) or parse_length("3"),
                   mstyle.font_px, vp, "x")
        mh = to_px(parse_length(marker.get("markerHeight")) or parse_length("3"),
                   mstyle.font_px, vp, "y")
        if mw <= 0 or mh <= 0:
            return []
        vb = parse_view_box(marker.get("viewBox"))
        if vb is not None and (vb[2] <= 0 or vb[3] <= 0):
            return []
        inner = fit(vb, 0.0, 0.0, mw, mh, marker.get("preserveAspectRatio")) if vb \
            else (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
        viewport = Viewport(vb[2], vb[3]) if vb else Viewport(mw, mh)
        ref_x = _reference(marker.get("refX"), vb, mw, 0, mstyle.font_px)
        ref_y = _reference(marker.get("refY"), vb, mh, 1, mstyle.font_px)
        rx, ry = inner[0] * ref_x + inner[2] * ref_y + inner[4], \
            inner[1] * ref_x + inner[3] * ref_y + inner[5]
        orient = _orient(marker.get("orient"), angle, is_start)
        units = (marker.get("markerUnits") or "").strip()
        s = 1.0 if units == "userSpaceOnUse" else stroke_width
        if s <= 0:
            return []
        placed = compose(matrix, compose(translate(x, y), compose(rotate(orient), compose(
            scale(s, s), translate(-rx, -ry)))))
        context, self.conv.context = self.conv.context, paints
        self.active.add(id(marker))
        try:
            items = self.conv.children(marker, mstyle, compose(placed, inner), viewport)
        finally:
            self.active.discard(id(marker))
            self.conv.context = context
        if not items:
            return []
        overflow = mstyle["overflow"] if "overflow" in mstyle.declared else "hidden"
        clip = None
        if overflow in ("hidden", "scroll", "clip"):
            clip = self.conv.masking.rect_clip(0.0, 0.0, mw, mh, placed, items)
        element = f"<marker id={marker.get('id')!r}>"
        opacity = mstyle["opacity"]
        return [SVGGroup(opacity, tuple(items), clip=clip, element=element)]


def _reference(text, vb, size: float, axis: int, font_px: float) -> float:
    """refX / refY in the marker's content coordinates (SVG 2 keywords too)."""
    word = (text or "").strip().lower()
    origin, extent = (vb[axis], vb[axis + 2]) if vb else (0.0, size)
    keywords = {"left": 0.0, "top": 0.0, "center": 0.5, "right": 1.0, "bottom": 1.0}
    if word in keywords:
        return origin + keywords[word] * extent
    length = parse_length(text)
    if length is None:
        return 0.0
    return to_px(length, font_px, Viewport(extent, extent), "x")


def _orient(text, angle: float, is_start: bool) -> float:
    word = (text or "").strip().lower()
    if word == "auto":
        return angle
    if word == "auto-start-reverse":
        return angle + 180.0 if is_start else angle
    m = re.fullmatch(r"\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)(deg|rad|grad|turn)?\s*",
                     text or "")
    return float(m.group(1)) * _ANGLE_UNITS[m.group(2) or ""] if m else 0.0


# ------------------------------------------------------------------ vertices

def _segments(path, ends):
    """Per path command: ("move", point), or (kind, start, end, direction
    out of start, direction into end) for kind "segment" or "close"."""
    verbs, points = path.verbs.tolist(), path.points
    offsets = [0]
    for v in verbs:
        offsets.append(offsets[-1] + points_per_verb(v))
    out, begin, current, start = [], 0, (0.0, 0.0), (0.0, 0.0)
    for end in ends:
        kind, ctrl = None, []
        for i in range(begin, end):
            v = verbs[i]
            if v == MOVE:  # explicit, or implied by a command after Z
                current = start = tuple(points[offsets[i]].tolist())
                if kind is None:
                    kind, ctrl = "move", [current]
            elif v == CLOSE:
                kind, ctrl, current = "close", [current, start], start
            else:
                if kind != "segment":
                    kind, ctrl = "segment", [current]
                ctrl += [tuple(p) for p in points[offsets[i]:offsets[i + 1]].tolist()]
                current = ctrl[-1]
        begin = end
        if kind == "move":
            out.append(("move", ctrl[0]))
        elif kind is not None:
            out.append((kind, ctrl[0], ctrl[-1], _direction(ctrl), _direction(ctrl[::-1], True)))
    return out


def _direction(ctrl, reverse: bool = False):
    """The angle (degrees) of the curve leaving its first point (entering
    its last, with ``reverse``); None for a segment of zero length."""
    p = ctrl[0]
    for q in ctrl[1:]:
        if q != p:
            dx, dy = q[0] - p[0], q[1] - p[1]
            if reverse:
                dx, dy = -dx, -dy
            return math.degrees(math.atan2(dy, dx))
    return None


def _bisector(a, b):
    if a is None:
        return b if b is not None else 0.0
    if b is None:
        return a
    d = (b - a + 180.0) % 360.0 - 180.0
    return a + d / 2.0


def vertices(path, ends) -> list[tuple[float, float, float]]:
    """(x, y, auto angle in degrees) of every marker vertex, in order."""
    segments = _segments(path, ends)
    out = []
    i = 0
    while i < len(segments):
        if segments[i][0] != "move":
            i += 1
            continue
        j = i + 1
        while j < len(segments) and segments[j][0] != "move":
            j += 1
        sub = segments[i + 1:j]
        start = segments[i][1]
        closed = bool(sub) and sub[-1][0] == "close"
        first_out = sub[0][3] if sub else None
        last_in = sub[-1][4] if sub else None
        if closed and sub[-1][3] is None and len(sub) > 1:
            last_in = sub[-2][4]  # a closing segment of zero length
        out.append((*start, _bisector(last_in, first_out) if closed else
                    (first_out if first_out is not None else 0.0)))
        for k, seg in enumerate(sub):
            incoming = seg[4] if seg[4] is not None else (sub[k - 1][4] if k else first_out)
            if k + 1 < len(sub):
                outgoing = sub[k + 1][3]
                angle = _bisector(incoming, outgoing)
            elif closed:
                angle = _bisector(last_in, first_out)
            else:
                angle = incoming if incoming is not None else 0.0
            out.append((*seg[2], angle))
        i = j
    return out
