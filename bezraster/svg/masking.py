"""clip-path and mask references, and viewport clips, as display list values.

clip-path (CSS Masking 1, SVG 1.1 14.3): a ``clipPath``'s children
(shapes, and ``use`` of shapes) in the user space of the element it
clips, or of its bounding box with clipPathUnits="objectBoundingBox";
each child with its ``clip-rule`` and its own ``clip-path``, the union
intersected with the clipPath's own ``clip-path``.  Children that are
hidden (``visibility``) or not displayed contribute nothing; a clipPath
without children clips everything away.  A reference to nothing, or to
what is not a clipPath, is as if clip-path were not given (CSS basic
shapes: basic_shapes.py); a clipPath
that refers back to itself (directly or not) is an error, and the element
is not drawn.

mask (SVG 1.1 14.4): the mask's content drawn in the element's user space
(maskContentUnits) inside the mask's region (x, y, width, height: -10%,
-10%, 120%, 120% of the bounding box by default, maskUnits), read by
luminance or, with ``mask-type: alpha``, by alpha.  References are
recovered as clip-path's.
"""

from __future__ import annotations

import math

from ..path import Path
from . import basic_shapes
from .display import ClipPath, ClipShape, Mask, SVGGroup, SVGShape
from .geometry import SHAPES
from .guard import conditions_hold, href, local, local_id
from .units import Viewport, parse_length, to_px
from .viewport import compose, inverse, translate

MASK_REGION = {"x": "-10%", "y": "-10%", "width": "120%", "height": "120%"}


class Masking:
    def __init__(self, converter):
        self.conv = converter
        self.report = converter.report
        self.active: set[int] = set()

    def _target(self, style, name: str, tag: str, el):
        """(referenced element or None, False if the element must not be drawn)."""
        ref = style[name]
        if ref is None:
            return None, True
        if ref.ref is None:
            self.report.add(f"{name}: {ref.other or 'reference outside the document'} (ignored)")
            return None, True
        target = self.conv.ids.get(ref.ref)
        if target is None or local(target.tag) != tag:
            self.report.add(f"{name} reference to no <{tag}> (#{ref.ref}, ignored)")
            return None, True
        if id(target) in self.active:
            # A reference that closes a cycle is dropped, as browsers break
            # resource cycles: the element draws as if it had none.
            self.report.add(f"{name}: <{tag} id={ref.ref!r}> used inside itself (ignored)")
            return None, True
        return target, True

    # ------------------------------------------------------------ clip-path

    def clip_of(self, el, style, matrix, items):
        """(ClipPath or None, whether the element is drawn at all)."""
        ref = style["clip-path"]
        if ref is not None and ref.ref is None and ref.other is not None:
            return self.basic_shape(ref.other, style, matrix, items)
        target, drawn = self._target(style, "clip-path", "clipPath", el)
        if target is None:
            return None, drawn
        clip = self.clip_path(target, matrix, items)
        return clip, clip is not None

    def clip_path(self, target, matrix, items) -> ClipPath | None:
        """The clipPath ``target`` applied in the space ``matrix`` to ``items``;
        None when nothing may be drawn (an error, or an empty box)."""
        cstyle = self.conv.tree_style(target)
        space = compose(matrix, self.conv.transform_of(target, cstyle))
        if (target.get("clipPathUnits") or "").strip() == "objectBoundingBox":
            box = bounding_box(items, matrix)
            if box is None:
                return None
            space = compose(space, box_matrix(box))
        self.active.add(id(target))
        try:
            outer, drawn = self._target(cstyle, "clip-path", "clipPath", target)
            outer_clip = self.clip_path(outer, matrix, items) if outer is not None else None
            if not drawn or (outer is not None and outer_clip is None):
                return None
            shapes = [s for child in target for s in self._clip_child(child, cstyle, space,
                                                                        matrix, items)]
        finally:
            self.active.discard(id(target))
        return ClipPath(tuple(shapes), outer_clip, f"<clipPath id={target.get('id')!r}>")

    def _clip_child(self, child, parent_style, space, matrix, items):
        tag = local(child.tag)
        if tag not in SHAPES and tag != "use":
            if tag in ("text", "image"):
                self.report.add(f"{tag} in clipPath")
            return []
        if not conditions_hold(child):
            return []
        style = parent_style.child(self.conv.cascade.of(child))
        if style["display"] == "none" or style.hidden():
            return []
        m = compose(space, self.conv.transform_of(child, style))
        shape_el, shape_style = child, style
        if tag == "use":
            shape_el = self.conv.ids.get(local_id(href(child)) or "")
            if shape_el is None or local(shape_el.tag) not in SHAPES:
                return []  # a use in a clipPath must refer to a shape directly
            m = compose(m, translate(style.attribute_px(child, "x", "x"),
                                     style.attribute_px(child, "y", "y")))
            shape_style = style.child(self.conv.cascade.of(shape_el))
            if shape_style["display"] == "none" or shape_style.hidden():
                return []
            m = compose(m, self.conv.transform_of(shape_el, shape_style))
        path = self.conv.geometry.path(shape_el, local(shape_el.tag), shape_style)
        if path is None or path.is_empty():
            return []
        own, drawn = self._target(style, "clip-path", "clipPath", child)
        own_clip = self.clip_path(own, matrix, items) if own is not None else None
        if not drawn or (own is not None and own_clip is None):
            return []
        antialias = shape_style["shape-rendering"] not in ("crispEdges", "optimizeSpeed")
        return [ClipShape(path, m, shape_style["clip-rule"], antialias, own_clip)]

    def basic_shape(self, text, style, matrix, items):
        """(ClipPath, drawn) of a CSS basic shape in its reference box."""
        function, kind = basic_shapes.parse(text)
        if kind == "view":
            box = (0.0, 0.0, style.viewport.width, style.viewport.height)
        else:
            box = bounding_box(items, matrix)
            if box is None:
                return None, False
            if kind == "stroke" and style.paint("stroke").kind != "none":
                grow = style.px("stroke-width") / 2
                box = (box[0] - grow, box[1] - grow, box[2] + grow, box[3] + grow)
        path, rule = basic_shapes.outline(function, box, style.font_px)
        return ClipPath((ClipShape(path, matrix, rule),), element=f"clip-path: {text}"), True

    def rect_clip(self, x, y, w, h, matrix, items, element: str = "") -> ClipPath | None:
        """A viewport's clip, None when the content lies inside it anyway
        (``element``: whose viewport, for reports)."""
        device = Path.rect(x, y, w, h).transformed(matrix).bounds()
        content = device_bounds(items)
        if content is not None and matrix[1] == matrix[2] == 0 and \
                device[0] <= content[0] and device[1] <= content[1] and \
                content[2] <= device[2] and content[3] <= device[3]:
            return None
        return ClipPath((ClipShape(Path.rect(x, y, w, h), matrix, "nonzero"),),
                        element=f"the viewport of {element}" if element else "")

    # ------------------------------------------------------------ mask

    def mask_of(self, el, style, matrix, items):
        """(Mask or None, whether the element is drawn at all)."""
        target, drawn = self._target(style, "mask", "mask", el)
        if target is None:
            return None, drawn
        mstyle = self.conv.tree_style(target)
        box = None
        if (target.get("maskUnits") or "").strip() != "userSpaceOnUse" or \
                (target.get("maskContentUnits") or "").strip() == "objectBoundingBox":
            box = bounding_box(items, matrix)
            if box is None:
                return None, False
        region = self._region(target, mstyle, box)
        if region is None:
            return None, False
        content = matrix
        if (target.get("maskContentUnits") or "").strip() == "objectBoundingBox":
            content = compose(matrix, box_matrix(box))
        self.active.add(id(target))
        try:
            inner = self.conv.children(target, mstyle, content)
            inner = self.conv.wrap(target, mstyle, inner, matrix) if inner else []
        finally:
            self.active.discard(id(target))
        rx, ry, rw, rh = region
        clip = ClipPath((ClipShape(Path.rect(rx, ry, rw, rh), matrix, "nonzero"),))
        return Mask(tuple(inner), clip, mstyle["mask-type"],
                    f"<mask id={target.get('id')!r}>"), True

    def _region(self, target, style, box):
        """The mask region (x, y, width, height) in user space; None if empty."""
        user = (target.get("maskUnits") or "").strip() == "userSpaceOnUse"
        viewport = style.viewport if user else Viewport(1.0, 1.0)
        values = []
        for key, axis in (("x", "x"), ("y", "y"), ("width", "x"), ("height", "y")):
            length = parse_length(target.get(key)) or parse_length(MASK_REGION[key])
            values.append(to_px(length, style.font_px, viewport, axis))
        x, y, w, h = values
        if w <= 0 or h <= 0:
            return None
        if not user:
            bx, by, bw, bh = box[0], box[1], box[2] - box[0], box[3] - box[1]
            x, y, w, h = bx + x * bw, by + y * bh, w * bw, h * bh
        return x, y, w, h


def box_matrix(box) -> tuple:
    x0, y0, x1, y1 = box
    return (x1 - x0, 0.0, 0.0, y1 - y0, x0, y0)


def bounding_box(items, matrix):
    """The object bounding box of drawn content in the user space of
    ``matrix`` (geometry only: no stroke, no markers); None when it has no
    width or no height, which object-bounding-box units cannot use."""
    to_user = inverse(matrix)
    if to_user is None:
        return None
    boxes = []
    for shape in _shapes(items):
        b = shape.path.transformed(compose(to_user, shape.transform)).tight_bounds()
        if b is not None:
            boxes.append(b)
    if not boxes:
        return None
    box = (min(b[0] for b in boxes), min(b[1] for b in boxes),
           max(b[2] for b in boxes), max(b[3] for b in boxes))
    return box if box[2] > box[0] and box[3] > box[1] else None


def _shapes(items):
    for item in items:
        if isinstance(item, SVGShape):
            yield item
        elif isinstance(item, SVGGroup) and not item.element.startswith("<marker"):
            yield from _shapes(item.items)


def device_bounds(items):
    """A box around everything ``items`` may paint, strokes included (generous)."""
    boxes = []
    for shape in _all_shapes(items):
        b = shape.path.transformed(shape.transform).bounds()
        if b is None:
            continue
        pad = 0.0
        if shape.stroke is not None:
            a, bb, c, d = shape.transform[:4]
            norm = 1.0 if shape.non_scaling_stroke else math.sqrt(abs(a * d - bb * c)) + \
                abs(a) + abs(bb) + abs(c) + abs(d)
            style = shape.stroke_style
            pad = style["width"] * norm * max(style["miter_limit"], 2.0) + 1.0
        boxes.append((b[0] - pad, b[1] - pad, b[2] + pad, b[3] + pad))
    if not boxes:
        return None
    return (min(b[0] for b in boxes), min(b[1] for b in boxes),
            max(b[2] for b in boxes), max(b[3] for b in boxes))


def _all_shapes(items):
    for item in items:
        if isinstance(item, SVGShape):
            yield item
        elif isinstance(item, SVGGroup):
            yield from _all_shapes(item.items)
