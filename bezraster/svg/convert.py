"""The rendered tree to the display list (display.py).

One walk over the document as a browser renders it: ``use`` instances are
expanded where they are used (their content styled by the selectors that
match it where it is defined, inheriting from the ``use``), ``symbol`` and
nested ``svg`` establish viewports, ``switch`` draws its first child whose
conditions hold, and each element's ``opacity``, ``mix-blend-mode``,
``isolation``, ``clip-path`` and ``mask`` make a group around its content.

Recovery is a browser's: an element with a reference to nothing, to the
wrong kind of element, or back to itself (a ``use`` inside what it uses)
is skipped or drawn without the reference, reported once in the document's
warning, and the rest is drawn.
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from dataclasses import replace
from types import MappingProxyType
from xml.etree import ElementTree as ET

from .. import stroke_defaults as pen
from .css import Cascade
from .display import ClipShape, SVGGroup, SVGShape
from .geometry import MARKABLE, SHAPES, Geometry
from .guard import conditions_hold, href, id_map, local, local_id
from .markers import Markers
from .masking import Masking
from .patterns import Patterns
from .report import Report
from .servers import INVALID_SERVER, PaintServers, PatternRef, faded
from .style import Style
from .units import Viewport, to_px
from .viewport import IDENTITY, compose, fit, parse_transform, parse_view_box, translate

#: Elements never rendered where they stand (referenced, or not graphics).
NOT_RENDERED = {"defs", "symbol", "clipPath", "mask", "marker", "linearGradient",
                "radialGradient", "pattern", "filter", "style", "title", "desc", "metadata",
                "script", "cursor", "view", "color-profile", "font", "font-face", "glyph",
                "missing-glyph", "hkern", "vkern", "stop"}
#: Content bezraster cannot draw: reported.
UNSUPPORTED_CONTENT = {"text", "image", "foreignObject"}
ANIMATIONS = {"animate", "animateTransform", "animateMotion", "animateColor", "set", "mpath"}
#: What a <switch> may choose.
GRAPHICS = SHAPES | UNSUPPORTED_CONTENT | {"g", "svg", "use", "switch", "a"}


def describe(el: ET.Element) -> str:
    tag = local(el.tag) or el.tag
    return f"<{tag} id={el.get('id')!r}>" if el.get("id") else f"<{tag}>"


class Converter:
    """Converts one document; see the module docstring."""

    def __init__(self, root: ET.Element, report: Report, cascade: Cascade | None = None):
        self.root = root
        self.report = report
        self.ids = id_map(root)
        self.cascade = cascade or Cascade(root, report)
        self.geometry = Geometry(report)
        self.parents = {id(child): el for el in root.iter() for child in el}
        self.active: set[int] = set()         # elements on the path being drawn
        self.context: tuple = (None, None)     # context-fill, context-stroke (markers)
        self.servers = PaintServers(self)
        self.masking = Masking(self)
        self.markers = Markers(self)
        self.patterns = Patterns(self)
        self._tree_styles: dict[int, Style] = {}
        self.root_viewport: Viewport | None = None

    # ------------------------------------------------------------ entry

    def document(self, matrix, viewport: Viewport) -> list:
        self.root_viewport = viewport
        style = Style(None, self.cascade.of(self.root), viewport)
        matrix = compose(matrix, self.transform_of(self.root, style))  # SVG 2 allows one
        items = self.children(self.root, style, matrix)
        return self.wrap(self.root, style, items, matrix)

    @contextmanager
    def entering(self, el: ET.Element):
        self.active.add(id(el))
        try:
            yield
        finally:
            self.active.discard(id(el))

    def tree_style(self, el: ET.Element) -> Style:
        """The element's style where it is defined (for the content of
        clipPath, mask, marker, pattern and gradient stops, which inherit
        from their definition's ancestors, not from what uses them)."""
        key = id(el)
        if key not in self._tree_styles:
            parent = self.parents.get(key)
            self._tree_styles[key] = (Style(None, self.cascade.of(el), self.root_viewport)
                                      if parent is None
                                      else self.tree_style(parent).child(self.cascade.of(el)))
        return self._tree_styles[key]

    def transform_of(self, el: ET.Element, style: Style):
        """The element's transform, about its transform-origin (CSS Transforms:
        translate(origin) . transform . translate(-origin))."""
        css = style.declared.get("transform")
        if isinstance(css, str) and css not in ("inherit", "initial", "unset"):
            matrix = parse_transform(css if css != "none" else "", style.font_px) or IDENTITY
        else:
            matrix = parse_transform(el.get("transform"), style.font_px)
            if matrix is None:
                self.report.add(f"invalid transform on {describe(el)} (ignored)")
                return IDENTITY
        origin = style["transform-origin"] if matrix != IDENTITY else None
        if origin is None:
            return matrix
        ox = to_px(origin[0], style.font_px, style.viewport, "x")
        oy = to_px(origin[1], style.font_px, style.viewport, "y")
        return compose(compose(translate(ox, oy), matrix), translate(-ox, -oy))

    # ------------------------------------------------------------ elements

    def children(self, el: ET.Element, style: Style, ctm, viewport: Viewport | None = None) -> list:
        items = []
        for child in el:
            items.extend(self.element(child, style, ctm, viewport))
        return items

    def element(self, el: ET.Element, parent: Style, ctm, viewport: Viewport | None = None) -> list:
        tag = local(el.tag)
        if tag is None or tag in NOT_RENDERED:
            return []
        if tag in UNSUPPORTED_CONTENT:
            self.report.add(tag)
            return []
        if tag in ANIMATIONS:
            self.report.add("animation (drawn as the static document)")
            return []
        if not conditions_hold(el):
            return []
        style = parent.child(self.cascade.of(el), viewport)
        if style["display"] == "none":
            return []
        if id(el) in self.active:
            self.report.add(f"{describe(el)} inside itself (skipped)")
            return []
        with self.entering(el):
            if tag in SHAPES:
                return self.shape(el, tag, style, ctm)
            matrix = compose(ctm, self.transform_of(el, style))
            if tag in ("g", "a"):
                items = self.children(el, style, matrix)
            elif tag == "switch":
                items = self.switch(el, style, matrix)
            elif tag == "svg":
                items = self.nested_svg(el, el, style, matrix)
            elif tag == "use":
                items = self.use(el, style, matrix)
            else:
                self.report.add(f"<{tag}>")
                return []
            return self.wrap(el, style, items, matrix)

    def switch(self, el: ET.Element, style: Style, matrix) -> list:
        for child in el:
            if local(child.tag) in GRAPHICS and conditions_hold(child):
                return self.element(child, style, matrix)
        return []

    def use(self, el: ET.Element, style: Style, matrix) -> list:
        target = self.ids.get(local_id(href(el)) or "")
        if target is None:
            self.report.add(f"{describe(el)} of a missing element {href(el)!r} (skipped)")
            return []
        if id(target) in self.active:
            self.report.add(f"{describe(el)} refers back to {describe(target)} (skipped)")
            return []
        x, y = style.attribute_px(el, "x", "x"), style.attribute_px(el, "y", "y")
        matrix = compose(matrix, translate(x, y))
        if local(target.tag) in ("symbol", "svg"):  # a new viewport, sized by the use
            if not conditions_hold(target):
                return []
            inner = style.child(self.cascade.of(target))
            if inner["display"] == "none":
                return []
            with self.entering(target):
                if local(target.tag) == "svg":  # SVG 2: a nested svg may have a transform
                    matrix = compose(matrix, self.transform_of(target, inner))
                items = self.nested_svg(target, el, inner, matrix)
                return self.wrap(target, inner, items, matrix)
        return self.element(target, style, matrix)

    def nested_svg(self, el: ET.Element, sizer: ET.Element, style: Style, matrix) -> list:
        """The content of a nested svg (or of a symbol through ``sizer``, its
        use) in its viewport: x, y, width and height (100% unless given;
        the use's width and height win), viewBox, preserveAspectRatio, and
        the viewport's clip unless overflow is visible."""
        def size(key, axis):
            value = style.attribute_px(sizer, key, axis, None) if sizer is not el else None
            return value if value is not None else style.attribute_px(el, key, axis, None)
        x, y = style.attribute_px(el, "x", "x"), style.attribute_px(el, "y", "y")
        w, h = size("width", "x"), size("height", "y")
        vp = style.viewport
        w = vp.width if w is None else w
        h = vp.height if h is None else h
        if w <= 0 or h <= 0:
            return []
        vb = parse_view_box(el.get("viewBox"))
        if vb is not None and (vb[2] <= 0 or vb[3] <= 0):
            return []  # SVG: a viewBox of zero size disables rendering
        if vb is not None:
            inner, viewport = fit(vb, x, y, w, h, el.get("preserveAspectRatio")), \
                Viewport(vb[2], vb[3])
        else:
            inner, viewport = translate(x, y), Viewport(w, h)
        items = self.children(el, style, compose(matrix, inner), viewport)
        overflow = style["overflow"] if "overflow" in style.declared else "hidden"
        if items and overflow in ("hidden", "scroll", "clip"):
            clip = self.masking.rect_clip(x, y, w, h, matrix, items, describe(el))
            if clip is not None:
                items = [SVGGroup(1.0, tuple(items), clip=clip, element=describe(el))]
        return items

    # ------------------------------------------------------------ shapes

    def shape(self, el: ET.Element, tag: str, style: Style, ctm) -> list:
        matrix = compose(ctm, self.transform_of(el, style))
        path = self.geometry.path(el, tag, style)
        if path is None or path.is_empty():
            return []
        element = describe(el)
        fill = stroke = None
        if not style.hidden():
            fill = self.servers.paint(style, "fill", path)
            width = style.px("stroke-width")
            stroke = self.servers.paint(style, "stroke", path) if width > 0 else None
        parts = {"fill": None, "stroke": None, "markers": []}
        if fill is not None:
            parts["fill"] = self._part(path, matrix, style, fill, None, element)
        if stroke is not None:
            parts["stroke"] = self._part(path, matrix, style, None, stroke, element)
        if tag in MARKABLE:
            parts["markers"] = self.markers.of_shape(el, tag, style, matrix, path,
                                                     (fill, stroke))
        items = []
        for part in style["paint-order"]:
            item = parts[part]
            if part == "markers":
                items.extend(item)
            elif item is not None:
                if part == "stroke" and isinstance(item, SVGShape) and items \
                        and _fill_only(items[-1]):
                    item = _merged(items.pop(), item)  # fill then stroke: one shape
                items.append(item)
        return self.wrap(el, style, items, matrix)

    def _part(self, path, matrix, style: Style, fill, stroke, element: str):
        """The fill or the stroke of a shape: an SVGShape, or for a pattern
        paint its group of tiles clipped to the area painted."""
        paint = fill if fill is not None else stroke
        if not isinstance(paint, PatternRef):
            return self._shape(path, matrix, style, fill, stroke, element)
        antialias = style["shape-rendering"] not in ("crispEdges", "optimizeSpeed")
        if fill is not None:
            area = ClipShape(path, matrix, style["fill-rule"], antialias)
        elif style["vector-effect"] == "non-scaling-stroke":
            self.report.add("pattern on a non-scaling stroke")
            return None
        else:
            a, b, c, d = matrix[:4]
            tolerance = min(max(0.1 / max(math.sqrt(abs(a * d - b * c)), 1e-12), 1e-4), 10.0)
            outline = path.stroked(**self._stroke_style(style), tolerance=tolerance)
            area = ClipShape(outline, matrix, "nonzero", antialias)
        group = self.patterns.group(paint, path, matrix, area,
                                    f"<pattern id={paint.element.get('id')!r}>")
        if group is not INVALID_SERVER:
            return group
        if paint.fallback is None:
            return None
        return self._part(path, matrix, style, paint.fallback if fill is not None else None,
                          paint.fallback if fill is None else None, element)

    def _stroke_style(self, style: Style) -> dict:
        dash = self._dashes(style)
        return dict(width=style.px("stroke-width"), join=style["stroke-linejoin"],
                    cap=style["stroke-linecap"], miter_limit=style["stroke-miterlimit"],
                    dash=dash, dash_offset=style.px("stroke-dashoffset") if dash else 0.0)

    def _shape(self, path, matrix, style: Style, fill, stroke, element: str) -> SVGShape:
        stroke_style = self._stroke_style(style) if stroke is not None else dict(
            width=pen.WIDTH, join=pen.JOIN, cap=pen.CAP, miter_limit=pen.MITER_LIMIT,
            dash=pen.DASH, dash_offset=pen.DASH_OFFSET)
        shape = SVGShape(path, matrix, fill, style["fill-rule"], stroke,
                         MappingProxyType(stroke_style),
                         style["vector-effect"] == "non-scaling-stroke",
                         style["shape-rendering"] not in ("crispEdges", "optimizeSpeed"), element)
        problem = _bad_number(shape)
        if problem is not None:
            self.report.add(f"{element}: {problem} (skipped)")
            return None
        return shape

    def _dashes(self, style: Style):
        """Dash lengths in px, or None for solid (SVG: none, and lists that
        add up to zero, draw solid; an odd count repeats the list)."""
        lengths = style["stroke-dasharray"]
        if not lengths:
            return None
        dash = [to_px(v, style.font_px, style.viewport, "d") for v in lengths]
        if sum(dash) <= 0 or not all(math.isfinite(v) for v in dash):
            return None
        return dash * 2 if len(dash) % 2 else dash

    # ------------------------------------------------------------ groups

    def wrap(self, el: ET.Element, style: Style, items: list, matrix) -> list:
        """The element's content as one group when its opacity, blend mode,
        isolation, clip path or mask ask for one."""
        if not items:
            return []
        opacity = style["opacity"]
        if opacity <= 0:
            return []
        if style["filter"] is not None:
            self.report.add(f"filter ({'filter' if style['filter'].ref else 'CSS filter'})")
        clip, visible = self.masking.clip_of(el, style, matrix, items)
        mask, masked_visible = self.masking.mask_of(el, style, matrix, items)
        if not (visible and masked_visible):
            return []
        blend = style["mix-blend-mode"]
        group = SVGGroup(opacity, tuple(items), blend, clip, mask,
                         style["isolation"] == "isolate", describe(el))
        if group.is_plain():
            return items
        if clip is None and mask is None and not group.isolate and len(items) == 1:
            folded = _folded(items[0], opacity, blend)
            if folded is not None:
                return [folded]
        return [group]


def _fill_only(item) -> bool:
    return isinstance(item, SVGShape) and item.stroke is None


def _merged(fill: SVGShape, stroke: SVGShape) -> SVGShape:
    return replace(stroke, fill=fill.fill)


def _folded(item, opacity: float, blend: str):
    """A shape with one paint under opacity and a blend mode: the same
    picture as its group, with the opacity in the paint and the blend mode
    on the shape (None when that is not the same picture)."""
    if not isinstance(item, SVGShape) or (item.fill is not None and item.stroke is not None) \
            or item.blend != "normal":
        return None
    return replace(item, fill=faded(item.fill, opacity), stroke=faded(item.stroke, opacity),
                   blend=blend)


def _bad_number(shape: SVGShape) -> str | None:
    """The display list's one boundary: every number that reaches the drawing
    code is a finite float; else what is not (the element is skipped)."""
    style = shape.stroke_style
    values = (*shape.transform, style["width"], style["miter_limit"], style["dash_offset"],
              *(style["dash"] or ()))
    if all(isinstance(v, float) and math.isfinite(v) for v in values):
        return None
    numbers = [(f"transform[{i}]", v) for i, v in enumerate(shape.transform)]
    numbers += [(f"stroke {key}", style[key]) for key in ("width", "miter_limit", "dash_offset")]
    numbers += [(f"stroke dash[{i}]", v) for i, v in enumerate(style["dash"] or ())]
    return next(f"{what} is {value!r}, not a finite number of px" for what, value in numbers
                if not isinstance(value, float) or not math.isfinite(value))
