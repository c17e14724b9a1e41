"""Patterns as display list groups: tiles of the pattern's content, clipped
to the area they paint (SVG 1.1, 13.3; SVG 2, "Patterns").

A pattern's attributes and content are inherited along its ``href`` chain
(the content from the first pattern that has any).  The tile is ``x``,
``y``, ``width``, ``height`` in the bounding box of the painted shape
(patternUnits="objectBoundingBox", the default) or in user space; its
content is in user space, or in bounding box units with
patternContentUnits="objectBoundingBox", or fitted by ``viewBox`` and
``preserveAspectRatio``; ``patternTransform`` maps the whole tiling.  A
tile of no width or height, a pattern without content, or a box of no
width or height under bounding box units, paints nothing.

The content is converted once and moved to each tile that meets the
shape's box; each tile is clipped to its rectangle (overflow: hidden)
when the content reaches past it; the group of tiles is clipped to the
fill area, or to the stroke's outline for a stroke, and composited with
the paint's opacity.
"""

from __future__ import annotations

import math
from dataclasses import replace

from .display import ClipPath, ClipShape, Mask, SVGGroup, SVGShape
from .guard import local
from .servers import INVALID_SERVER
from .units import Viewport, parse_length, to_px
from .viewport import compose, fit, inverse, parse_transform, parse_view_box, scale, translate

#: Most tiles one shape may need (a tiny tile on a huge shape is refused).
MAX_TILES = 4096


class Patterns:
    def __init__(self, converter):
        self.conv = converter
        self.report = converter.report
        self.active: set[int] = set()

    def group(self, ref, path, matrix, area: ClipShape, element: str) -> SVGGroup | None:
        """The tiles of pattern ``ref`` painting ``path`` (drawn through
        ``matrix``), clipped to ``area``; None when it paints nothing,
        INVALID_SERVER when it cannot paint this shape (servers.py)."""
        chain = self.conv.servers.chain(ref.element, ("pattern",))
        if any(id(p) in self.active for p in chain):
            self.report.add(f"pattern #{ref.element.get('id')} inside itself (not painted)")
            return None

        def attribute(key):
            return next((p.get(key) for p in chain if p.get(key) is not None), None)
        content = next((p for p in chain if any(local(c.tag) for c in p)), None)
        if content is None:
            return INVALID_SERVER
        style = ref.style
        box = path.tight_bounds()
        box_units = (attribute("patternUnits") or "").strip() != "userSpaceOnUse"
        if box_units or (attribute("patternContentUnits") or "").strip() == "objectBoundingBox":
            if box is None or box[2] <= box[0] or box[3] <= box[1]:
                return INVALID_SERVER
        viewport = Viewport(1.0, 1.0) if box_units else style.viewport
        x, y, w, h = (to_px(parse_length(attribute(k)) or parse_length("0"), style.font_px,
                            viewport, axis) for k, axis in (("x", "x"), ("y", "y"),
                                                            ("width", "x"), ("height", "y")))
        if box_units:
            bw, bh = box[2] - box[0], box[3] - box[1]
            x, y, w, h = box[0] + x * bw, box[1] + y * bh, w * bw, h * bh
        if not (w > 0 and h > 0):
            return INVALID_SERVER
        to_device = compose(matrix, parse_transform(attribute("patternTransform"),
                                                    style.font_px) or (1.0, 0, 0, 1.0, 0, 0))
        tiles = self._tile_range(box, to_device, matrix, x, y, w, h)
        if tiles is None:
            return None
        inner = self._content_matrix(attribute, w, h, box)
        if inner is None:
            return None
        self.active.update(id(p) for p in chain)
        try:
            base = self.conv.children(content, self.conv.tree_style(content),
                                      compose(to_device, compose(translate(x, y), inner)))
        finally:
            self.active.difference_update(id(p) for p in chain)
        if not base:
            return None
        clip = self.conv.masking.rect_clip(x, y, w, h, to_device, base)
        back = inverse(to_device)
        items = []
        for i, j in tiles:
            shift = compose(to_device, compose(translate(i * w, j * h), back))
            moved = moved_items(base, shift)
            if clip is not None:
                moved = [SVGGroup(1.0, tuple(moved), clip=moved_clip(clip, shift))]
            items.extend(moved)
        return SVGGroup(ref.opacity, tuple(items), clip=ClipPath((area,)), element=element)

    def _tile_range(self, box, to_device, matrix, x, y, w, h):
        """(i, j) of the tiles that meet the shape's box; None if too many."""
        if box is None:
            return []
        to_pattern = inverse(to_device)
        if to_pattern is None:
            return None
        m = compose(to_pattern, matrix)
        corners = [(m[0] * px + m[2] * py + m[4], m[1] * px + m[3] * py + m[5])
                   for px in (box[0], box[2]) for py in (box[1], box[3])]
        i0 = math.floor((min(c[0] for c in corners) - x) / w)
        i1 = math.ceil((max(c[0] for c in corners) - x) / w)
        j0 = math.floor((min(c[1] for c in corners) - y) / h)
        j1 = math.ceil((max(c[1] for c in corners) - y) / h)
        if (i1 - i0) * (j1 - j0) > MAX_TILES:
            self.report.add(f"pattern of over {MAX_TILES} tiles on one shape (not painted)")
            return None
        return [(i, j) for j in range(j0, j1) for i in range(i0, i1)]

    @staticmethod
    def _content_matrix(attribute, w, h, box):
        """The tile's content to tile space (None: nothing is drawn)."""
        vb = parse_view_box(attribute("viewBox"))
        if vb is not None:
            if vb[2] <= 0 or vb[3] <= 0:
                return None
            return fit(vb, 0.0, 0.0, w, h, attribute("preserveAspectRatio"))
        if (attribute("patternContentUnits") or "").strip() == "objectBoundingBox":
            return scale(box[2] - box[0], box[3] - box[1])
        return (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)


def moved_items(items, shift) -> list:
    """Display list items moved by the device-space matrix ``shift``."""
    out = []
    for item in items:
        if isinstance(item, SVGShape):
            out.append(replace(item, transform=compose(shift, item.transform)))
        else:
            out.append(replace(item, items=tuple(moved_items(item.items, shift)),
                               clip=moved_clip(item.clip, shift),
                               mask=None if item.mask is None else Mask(
                                   tuple(moved_items(item.mask.items, shift)),
                                   moved_clip(item.mask.region, shift), item.mask.mode,
                                   item.mask.element)))
    return out


def moved_clip(clip: ClipPath | None, shift) -> ClipPath | None:
    if clip is None:
        return None
    shapes = tuple(replace(s, transform=compose(shift, s.transform), clip=moved_clip(s.clip, shift))
                   for s in clip.shapes)
    return ClipPath(shapes, moved_clip(clip.clip, shift), clip.element)
