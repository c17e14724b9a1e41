"""SVG documents to a Canvas: ``render_svg``.

Three stages, each refusing what it cannot handle before the next one runs:

1. A guarded XML parse (pyexpat, here).  SVG files come from strangers, so
   the parse refuses ``<!ENTITY>`` declarations and external entities (the
   "billion laughs" expansion bomb and file disclosure), and stops as soon as
   the document passes MAX_ELEMENTS elements or MAX_DEPTH levels of nesting.
   Then the tree is *sanitized*: what bezraster does not draw (gradients,
   patterns, filters, masks, clip paths, markers, text, images) is removed and
   named in one ``UnsupportedSVGWarning`` per document, paint ``url(...)``
   references fall back to their fallback color (or none), ``<a>`` becomes
   ``<g>``, ``<switch>`` keeps its first child, and every ``use`` is followed
   to count the document as it would be after expansion: a ``use`` cycle, or
   a chain of ``use`` that multiplies (10 uses of 10 uses of ... a path), is
   refused before anything is expanded.
2. svgelements (a dependency) reads the sanitized tree: CSS ``<style>``
   sheets and ``style`` attributes, property inheritance, ``currentColor``,
   transform lists, lengths with units, shapes' geometry attributes and
   ``use`` inlining.  Why svgelements: it is pure Python (no C library to
   install, unlike librsvg/cairosvg), maintained, and it keeps the document
   tree with each element's untransformed geometry and its full transform
   (with ``reify=False``), which is what drawing strokes in user space needs;
   cairosvg and svglib render to their own backends and do not hand the tree
   over, svgpathtools reads path data only.  Its XML reading has no bomb
   guards, hence stage 1.
3. The tree is drawn here: each shape becomes a bezraster ``Path`` in its
   user space (path data through bezraster's own SVG path parser, which
   agrees with Skia's to the bit; rects, circles and ellipses from their
   attributes) and is filled and stroked with ``transform=`` its
   user-to-device matrix, so that a stroke under a non-uniform scale or a
   skew has the shape SVG asks for.  ``opacity`` on a group (or on a shape
   with both fill and stroke) renders the content to a transparent layer the
   size of the canvas and composites the layer with that opacity, as SVG
   specifies and Skia does; on a shape with one paint it is folded into the
   paint's alpha, which is the same picture.

Sizes: the document's size is its ``width``/``height`` (units px, in, cm, mm,
pt, pc at 96 px per inch; em, ex: bezraster/svgunits.py, which resolves
font-relative units everywhere), a missing one taken from the viewBox's
aspect ratio, else the viewBox's size, else 300 x 150 (CSS's default object
size).  ``render_svg(width=, height=)`` replaces the document's viewport
size (one of them alone keeps the aspect ratio), and the viewBox is then
mapped into it with its ``preserveAspectRatio``, as a browser does for an
``<img>`` of that size; a document without a viewBox is scaled as if its
viewBox were ``0 0 width height``.  ``scale`` multiplies the result.
"""

from __future__ import annotations

import io
import math
import os
import re
import warnings
import xml.parsers.expat as expat
from dataclasses import dataclass
from xml.etree import ElementTree as ET

import numpy as np

from .canvas import MAX_PIXELS, MAX_SIDE, Canvas
from .checks import MAX_INPUT_BYTES, number, read_limited
from .flatten import check_tolerance
from .path import CIRCLE_K, Path
from .svgunits import DEFAULT_FONT_SIZE, font_size_px, length_px, resolve_font_units

#: Most elements a document may have, counted after ``use`` expansion.
MAX_ELEMENTS = 50_000
#: Deepest element nesting, counted after ``use`` expansion (real files stay
#: under 30; svgelements walks the tree recursively).
MAX_DEPTH = 128
#: Largest input, in bytes (the same for scenes).
MAX_BYTES = MAX_INPUT_BYTES

SVG_NS = "http://www.w3.org/2000/svg"
XLINK_HREF = "{http://www.w3.org/1999/xlink}href"
#: CSS's default object size, for a document with neither size nor viewBox.
DEFAULT_SIZE = (300.0, 150.0)

SHAPES = {"path", "rect", "circle", "ellipse", "line", "polyline", "polygon"}
CONTAINERS = {"svg", "g", "defs", "use", "symbol"}
#: Definitions bezraster cannot draw: removed; reported only when referenced.
UNSUPPORTED_DEFINITIONS = {"linearGradient", "radialGradient", "pattern", "filter",
                           "mask", "clipPath", "marker"}
#: Content bezraster cannot draw: removed and reported.
UNSUPPORTED_CONTENT = {"text", "image", "foreignObject"}
ANIMATIONS = {"animate", "animateTransform", "animateMotion", "animateColor", "set", "mpath"}
#: Elements that draw nothing: removed silently.
INERT = {"title", "desc", "metadata", "script", "cursor", "view", "color-profile",
         "font", "font-face", "glyph", "missing-glyph", "hkern", "vkern"}
#: Properties whose url(...) names something bezraster does not draw.
REFERENCE_PROPERTIES = {"filter": "filter", "mask": "mask", "clip-path": "clipPath",
                        "marker": "marker", "marker-start": "marker",
                        "marker-mid": "marker", "marker-end": "marker"}
PAINT_PROPERTIES = ("fill", "stroke")
UNSUPPORTED_PROPERTIES = {"paint-order": "normal", "mix-blend-mode": "normal",
                          "isolation": "auto"}

_URL = re.compile(r"""^\s*url\(\s*['"]?\s*#?([^'")\s]*)\s*['"]?\s*\)\s*(.*)$""", re.DOTALL)
_CSS_URL_PAINT = re.compile(r"""((?:^|[;{\s])(?:fill|stroke)\s*:\s*)url\([^)]*\)\s*([^;}!]*)""")
_CSS_REFERENCE = re.compile(r"(?:^|[;{\s])(filter|mask|clip-path|marker(?:-start|-mid|-end)?)\s*:"
                            r"\s*url\(")
_NUMBER_LIST = re.compile(r"[\s,]+")


class UnsupportedSVGWarning(UserWarning):
    """Parts of an SVG document that bezraster does not draw (named in the
    message and in ``features``); the rest of the document is drawn."""

    def __init__(self, message: str, features: tuple[str, ...] = ()):
        super().__init__(message)
        self.features = features


def render_svg(svg, width: int | None = None, height: int | None = None, *,
               tolerance: float | None = None, background=None,
               scale: float | None = None) -> Canvas:
    """Draw an SVG document (text, bytes, or the path of a file) on a new Canvas.

    ``width``/``height`` (pixels) replace the document's viewport size (one
    alone keeps the aspect ratio); ``scale`` multiplies the size;
    ``background`` fills the canvas first (None: transparent); ``tolerance``
    is the flattening tolerance in device pixels.  Bad input raises
    ValueError naming the problem; unsupported features are skipped with one
    UnsupportedSVGWarning.
    """
    tolerance = check_tolerance(tolerance)
    doc = parse_svg(svg, width, height, scale=scale, warn=False)
    _Report.from_document(doc).warn(stacklevel=2)
    canvas = Canvas(doc.width, doc.height, background=background)
    try:
        draw_items(canvas, doc.items, tolerance)
    except ValueError as exc:
        raise ValueError(f"{doc.name}: {exc}") from None
    return canvas


def parse_svg(svg, width: int | None = None, height: int | None = None, *,
              scale: float | None = None, warn: bool = True) -> SVGDocument:
    """The display list of an SVG document (see render_svg for the arguments);
    with ``warn``, unsupported features raise one UnsupportedSVGWarning."""
    data, name = _read_source(svg)
    root = parse_xml(data, name)
    paths = _PathData(root)  # before anything copies the (possibly huge) d strings
    report = _Report(name)
    ids = sanitize(root, report)
    check_expansion(root, ids, name)
    resolve_font_units(root)
    (w, h), viewport, intrinsic, viewport_size = _viewport(root, width, height, scale, name)
    tree = _svgelements_tree(root, name)
    items = [] if viewport is None else _items([tree], viewport, report, paths)
    if warn:
        report.warn(stacklevel=2)
    return SVGDocument(w, h, items, name, tuple(report.features), intrinsic, viewport_size)


# ------------------------------------------------------------------ input

def _read_source(svg) -> tuple[bytes, str]:
    """(document bytes, a name for messages)."""
    if isinstance(svg, (bytes, bytearray, memoryview)):
        data, name = bytes(svg), "SVG document"
    elif isinstance(svg, str) and ("<" in svg or not svg.strip()):  # text, not a file name
        data, name = svg.encode("utf-8"), "SVG document"
    elif isinstance(svg, (str, os.PathLike)):
        name = os.fspath(svg)
        data = read_limited(name, MAX_BYTES)
    else:
        raise TypeError(f"render_svg: expected SVG text, bytes or a file path, "
                        f"got {type(svg).__name__}")
    if len(data) > MAX_BYTES:
        raise ValueError(f"{name}: over the limit of {MAX_BYTES >> 20} MiB")
    if not data.strip():
        raise ValueError(f"{name}: empty document (no XML at all)")
    return data, name


class _Refused(Exception):
    """Raised inside expat handlers to stop the parse."""


def parse_xml(data: bytes, name: str = "SVG document") -> ET.Element:
    """The document as an ElementTree, parsed with the bomb guards above.

    Handlers raising inside pyexpat stop the parse at once, so a refused
    document costs only the bytes read up to the problem.
    """
    builder = ET.TreeBuilder()
    parser = expat.ParserCreate(namespace_separator="}")
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    depth = count = 0

    def start(tag, attrs):
        nonlocal depth, count
        depth += 1
        count += 1
        if depth > MAX_DEPTH:
            raise _Refused(f"elements nested more than {MAX_DEPTH} deep")
        if count > MAX_ELEMENTS:
            raise _Refused(f"more than {MAX_ELEMENTS} elements")
        builder.start(_clark(tag), {_clark(k): v for k, v in attrs.items()})

    def end(tag):
        nonlocal depth
        depth -= 1
        builder.end(_clark(tag))

    def entity_declaration(entity_name, *_):
        raise _Refused(f"XML entity declarations are refused (<!ENTITY {entity_name} ...>: "
                       "entity expansion is how 'billion laughs' bombs work)")

    def external_entity(*_):
        raise _Refused("external XML entities are refused")

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = builder.data
    parser.EntityDeclHandler = entity_declaration
    parser.ExternalEntityRefHandler = external_entity
    try:
        parser.Parse(data, True)
    except _Refused as exc:
        raise ValueError(f"{name}: refused: {exc}") from None
    except expat.ExpatError as exc:
        raise ValueError(f"{name}: not well-formed XML: {expat.ErrorString(exc.code)} "
                         f"(line {exc.lineno}, column {exc.offset + 1})") from None
    root = builder.close()
    if _local(root.tag) is None or _local(root.tag) != "svg":
        raise ValueError(f"{name}: the root element is <{root.tag}>, not <svg>")
    return root


def _clark(name: str) -> str:
    """expat's "ns}local" to ElementTree's "{ns}local"."""
    return "{" + name if "}" in name else name


def _local(tag: str) -> str | None:
    """The SVG element name of a tag, None for another namespace's element."""
    if tag.startswith("{"):
        ns, _, local = tag[1:].partition("}")
        return local if ns == SVG_NS else None
    return tag  # no namespace: read as SVG, as browsers do for .svg files


# ------------------------------------------------------------------ sanitizing

class _Report:
    """The unsupported features of one document, reported once."""

    def __init__(self, name: str):
        self.name = name
        self.features: dict[str, None] = {}  # ordered set

    @classmethod
    def from_document(cls, doc: "SVGDocument") -> "_Report":
        report = cls(doc.name)
        report.features = dict.fromkeys(doc.unsupported)
        return report

    def add(self, feature: str) -> None:
        self.features.setdefault(feature)

    def warn(self, stacklevel: int) -> None:
        if self.features:
            names = tuple(self.features)
            warnings.warn(UnsupportedSVGWarning(
                f"{self.name}: left out (unsupported by bezraster): {', '.join(names)}", names),
                stacklevel=stacklevel + 1)


def sanitize(root: ET.Element, report: _Report) -> dict[str, ET.Element]:
    """Remove and report what bezraster does not draw (see the module docstring);
    returns the id map of what is left (the last element with an id wins, as
    in svgelements)."""
    removed_ids = {el.get("id"): _local(el.tag) for el in root.iter() if el.get("id")}
    symbols: list[ET.Element] = []
    stack = [(root, False)]
    while stack:
        el, in_defs = stack.pop()
        _sanitize_attributes(el, removed_ids, report)
        local = _local(el.tag)
        if local == "style" and el.text:
            el.text = _sanitize_css(el.text, report)
        if local == "switch":
            _keep_first_child(el)
        if local in ("a", "switch"):
            el.tag = f"{{{SVG_NS}}}g"
        keep = []
        for child in list(el):
            child_local = _local(child.tag)
            el.remove(child)
            if not _keep(child_local, report):
                continue
            if child_local == "symbol":
                if child.get("viewBox"):
                    report.add("symbol viewBox (drawn unscaled)")
                if not in_defs:  # svgelements would draw it in place
                    symbols.append(child)
                    stack.append((child, True))
                    continue
            keep.append(child)
            stack.append((child, in_defs or child_local in ("defs", "symbol")))
        el.extend(keep)
    if symbols:
        defs = ET.SubElement(root, f"{{{SVG_NS}}}defs")
        defs.extend(symbols)
    return {el.get("id"): el for el in root.iter() if el.get("id")}


def _keep(local: str | None, report: _Report) -> bool:
    if local is None or local in INERT or local in UNSUPPORTED_DEFINITIONS:
        return False  # foreign-namespace (editor) data; definitions report on use
    if local in UNSUPPORTED_CONTENT:
        report.add(local)
        return False
    if local in ANIMATIONS:
        report.add("animation (drawn as the static document)")
        return False
    if local in SHAPES or local in CONTAINERS or local in ("style", "a", "switch"):
        return True
    report.add(f"<{local}>")
    return False


def _keep_first_child(switch: ET.Element) -> None:
    """<switch> draws its first child whose conditions hold; bezraster supports
    no extensions, so that is the first child without requiredExtensions."""
    chosen = next((c for c in switch if c.get("requiredExtensions") is None), None)
    for child in list(switch):
        if child is not chosen:
            switch.remove(child)


def _sanitize_attributes(el: ET.Element, removed_ids: dict, report: _Report) -> None:
    for key in [k for k in el.attrib if _property_name(k) is not None]:
        value = _sanitize_property(_property_name(key), el.attrib[key], removed_ids, report)
        if value is None:
            del el.attrib[key]
        else:
            el.attrib[key] = value
    style = el.get("style")
    if style:
        decls = []
        for decl in style.split(";"):
            key, colon, value = decl.partition(":")
            if colon and key.strip():
                value = _sanitize_property(key.strip(), value.strip(), removed_ids, report)
                if value is not None:
                    decls.append(f"{key.strip()}:{value}")
        el.attrib["style"] = ";".join(decls)


def _property_name(key: str) -> str | None:
    return key if not key.startswith("{") else None


def _sanitize_property(key: str, value: str, removed_ids: dict, report: _Report) -> str | None:
    """The value to keep for a presentation property (None: drop it)."""
    if value.strip() == "inherit":
        return None  # svgelements copies the parent's values: dropping it inherits
    if key in PAINT_PROPERTIES:
        m = _URL.match(value)
        if m:
            report.add(f"{removed_ids.get(m.group(1)) or 'paint server'} ({key})")
            return m.group(2).strip() or "none"
    elif key in REFERENCE_PROPERTIES:
        if value.strip() != "none":
            report.add(f"{removed_ids.get(_url_id(value)) or REFERENCE_PROPERTIES[key]} ({key})")
        return None
    elif key in UNSUPPORTED_PROPERTIES and value.strip() != UNSUPPORTED_PROPERTIES[key]:
        report.add(key)
    return value


def _url_id(value: str) -> str | None:
    m = _URL.match(value)
    return m.group(1) if m else None


def _sanitize_css(css: str, report: _Report) -> str:
    for m in _CSS_REFERENCE.finditer(css):
        report.add(f"{REFERENCE_PROPERTIES[m.group(1)]} ({m.group(1)}, in CSS)")
    if "url(" in css and _CSS_URL_PAINT.search(css):
        report.add("paint server (in CSS)")
    return _CSS_URL_PAINT.sub(lambda m: m.group(1) + (m.group(2).strip() or "none"), css)


def check_expansion(root: ET.Element, ids: dict[str, ET.Element], name: str) -> None:
    """Refuse documents whose ``use`` expansion is cyclic, too large or too deep.

    size(el) = 1 + sizes of its children + (for a use) size of what it
    references; depth likewise.  Memoized, so the work is linear in the
    document even when the expansion is exponential; sizes saturate at the
    limit.  Recursion stops at MAX_DEPTH, so it cannot overflow the stack.
    """
    memo: dict[int, tuple[int, int]] = {}
    active: set[int] = set()

    def measure(el: ET.Element, level: int) -> tuple[int, int]:
        key = id(el)
        if key in memo:
            return memo[key]
        if key in active:
            raise ValueError(f"{name}: refused: a <use> refers back to an element that "
                             f"contains it (id {el.get('id')!r}): the expansion never ends")
        if level > MAX_DEPTH:
            raise ValueError(f"{name}: refused: elements nested more than {MAX_DEPTH} deep "
                             "once <use> references are expanded")
        active.add(key)
        size, depth = 1, 1
        parts = list(el)
        if _local(el.tag) == "use":
            href = el.get("href") or el.get(XLINK_HREF) or ""
            if href.startswith("#") and href[1:] in ids:
                parts.append(ids[href[1:]])
        for part in parts:
            s, d = measure(part, level + 1)
            size, depth = min(size + s, MAX_ELEMENTS + 1), max(depth, d + 1)
            if level + depth - 1 > MAX_DEPTH:  # also when d came from the memo
                raise ValueError(f"{name}: refused: elements nested more than {MAX_DEPTH} deep "
                                 "once <use> references are expanded")
        active.discard(key)
        if size > MAX_ELEMENTS:
            raise ValueError(f"{name}: refused: more than {MAX_ELEMENTS} elements once <use> "
                             "references are expanded (a 'use' bomb?)")
        memo[key] = (size, depth)
        return size, depth

    measure(root, 1)


# ------------------------------------------------------------------ viewport

def _length(value: str | None, name: str, what: str, font_px: float) -> float | None:
    """A length attribute in px; None when absent, a percentage or 'auto'."""
    if value is None or value.strip() in ("", "auto") or value.strip().endswith("%"):
        return None
    px = length_px(value, font_px)
    if px is None:
        raise ValueError(f"{name}: <svg {what}={value!r}>: not a length")
    if not math.isfinite(px) or px < 0:
        raise ValueError(f"{name}: <svg {what}={value!r}>: must be a finite length >= 0")
    return px


def _view_box(value: str | None, name: str):
    if value is None or not value.strip():
        return None
    try:
        vb = [float(v) for v in _NUMBER_LIST.split(value.strip())]
    except ValueError:
        vb = []
    if len(vb) != 4 or not all(map(math.isfinite, vb)) or vb[2] < 0 or vb[3] < 0:
        raise ValueError(f"{name}: viewBox={value!r}: expected 4 finite numbers "
                         "min-x min-y width height, width and height >= 0")
    return vb


def _viewport(root: ET.Element, width, height, scale, name: str):
    """((canvas width, height), user-to-device matrix, the document's own size,
    the viewport size) of the document, and the
    root rewritten for svgelements: its size set to the user coordinate
    system's (percentages inside resolve against it), viewBox removed (this
    function maps it)."""
    vb = _view_box(root.get("viewBox"), name)
    font = font_size_px(root.get("font-size"), DEFAULT_FONT_SIZE)  # px by now
    w, h = (_length(root.get(key), name, key, font) for key in ("width", "height"))
    if vb is not None and vb[2] > 0 and vb[3] > 0:
        if w is None and h is None:
            w, h = vb[2], vb[3]
        elif w is None:
            w = h * vb[2] / vb[3]
        elif h is None:
            h = w * vb[3] / vb[2]
    w = DEFAULT_SIZE[0] if w is None else w
    h = DEFAULT_SIZE[1] if h is None else h
    (vp_w, vp_h), size = _output_size(w, h, width, height, scale, name)
    par = root.get("preserveAspectRatio", "xMidYMid meet")
    if vb is None:
        vb = [0.0, 0.0, w, h]
    for key in ("viewBox", "preserveAspectRatio", "x", "y"):
        root.attrib.pop(key, None)
    root.set("width", repr(vb[2]))
    root.set("height", repr(vb[3]))
    if vb[2] == 0 or vb[3] == 0 or w == 0 or h == 0:
        return size, None, (w, h), (vp_w, vp_h)  # SVG: a zero size disables rendering
    return size, _fit(vb, vp_w, vp_h, par), (w, h), (vp_w, vp_h)


def _output_size(w, h, width, height, scale, name):
    """((viewport width, height) in px, (canvas width, height)): the canvas is
    the viewport rounded up to whole pixels."""
    for what, value in (("width", width), ("height", height)):
        if value is not None and (number(value, what, "render_svg") <= 0
                                  or not isinstance(value, (int, np.integer))):
            raise ValueError(f"render_svg: {what} must be a positive integer, got {value!r}")
    if width is not None and height is None:
        height = width * h / w if w > 0 else width
    elif height is not None and width is None:
        width = height * w / h if h > 0 else height
    elif width is None:
        width, height = w, h
    if scale is not None:
        scale = number(scale, "scale", "render_svg", low=0.0, low_open=True,
                       rule="a finite number > 0")
        width, height = width * scale, height * scale
    if not (width <= MAX_SIDE and height <= MAX_SIDE and width * height <= MAX_PIXELS):
        raise ValueError(f"{name}: refused: the image would be {width:.6g} x {height:.6g} px, "
                         "over the "
                         f"limit ({MAX_SIDE} px a side, {MAX_PIXELS} px in all); pass a smaller "
                         "width/height or scale")
    return (width, height), (max(1, math.ceil(width - 1e-9)), max(1, math.ceil(height - 1e-9)))


def _fit(vb, out_w: float, out_h: float, par: str) -> tuple[float, ...]:
    """The viewBox-to-viewport matrix of preserveAspectRatio (SVG 1.1, 7.8)."""
    minx, miny, vbw, vbh = vb
    sx, sy = out_w / vbw, out_h / vbh
    words = par.split()
    if words and words[0] == "defer":
        words = words[1:]
    align = words[0] if words else "xMidYMid"
    if align == "none":
        return (sx, 0.0, 0.0, sy, -minx * sx, -miny * sy)
    s = max(sx, sy) if len(words) > 1 and words[1] == "slice" else min(sx, sy)
    fx = {"xMin": 0.0, "xMid": 0.5, "xMax": 1.0}.get(align[:4], 0.5)
    fy = {"YMin": 0.0, "YMid": 0.5, "YMax": 1.0}.get(align[4:], 0.5)
    return (s, 0.0, 0.0, s, -minx * s + (out_w - vbw * s) * fx, -miny * s + (out_h - vbh * s) * fy)


# ------------------------------------------------------------------ display list

@dataclass
class SVGShape:
    """One element's drawing: its outline in user space, the user-to-device
    ``transform``, and its paints (straight RGBA floats, element opacity
    folded in; None: not painted).  ``stroke_style`` holds the keyword
    arguments of Canvas.stroke (width in user units)."""
    path: Path
    transform: tuple[float, ...]
    fill: tuple | None
    fill_rule: str
    stroke: tuple | None
    stroke_style: dict
    non_scaling_stroke: bool
    antialias: bool
    element: str


@dataclass
class SVGGroup:
    """Items drawn into a transparent layer composited with ``opacity``
    (opacity 1: drawn directly)."""
    opacity: float
    items: list


@dataclass
class SVGDocument:
    """A parsed document: canvas size, what to draw, what was left out, the
    document's own size (px) and the viewport it was fitted into (px)."""
    width: int
    height: int
    items: list
    name: str
    unsupported: tuple[str, ...]
    intrinsic_size: tuple[float, float]
    viewport_size: tuple[float, float]

    def shapes(self):
        """Every SVGShape, in drawing order, with the product of its groups'
        opacities: (shape, opacity)."""
        stack = [(iter(self.items), 1.0)]
        while stack:
            items, opacity = stack[-1]
            item = next(items, None)
            if item is None:
                stack.pop()
            elif isinstance(item, SVGGroup):
                stack.append((iter(item.items), opacity * item.opacity))
            else:
                yield item, opacity


def draw_items(canvas: Canvas, items: list, tolerance: float | None = None) -> None:
    """Draw a display list (SVGShape / SVGGroup items) on a canvas."""
    fill_transform = _takes_transform(Canvas.fill)
    for item in items:
        if isinstance(item, SVGGroup):
            if item.opacity >= 1.0:
                draw_items(canvas, item.items, tolerance)
            elif item.opacity > 0.0:
                layer = Canvas(canvas.width, canvas.height)
                draw_items(layer, item.items, tolerance)
                composite_layer(canvas, layer, item.opacity)
            continue
        try:
            if item.fill is not None:
                kw = dict(fill_rule=item.fill_rule, antialias=item.antialias, tolerance=tolerance)
                if fill_transform:
                    canvas.fill(item.path, item.fill, transform=item.transform, **kw)
                else:
                    canvas.fill(item.path.transformed(item.transform), item.fill, **kw)
            if item.stroke is not None:
                kw = dict(item.stroke_style, antialias=item.antialias, tolerance=tolerance)
                if item.non_scaling_stroke:  # the pen is in device pixels
                    canvas.stroke(item.path.transformed(item.transform), item.stroke, **kw)
                else:
                    canvas.stroke(item.path, item.stroke, transform=item.transform, **kw)
        except ValueError as exc:
            raise ValueError(f"{item.element}: {exc}") from None


def composite_layer(dst: Canvas, layer: Canvas, opacity: float) -> None:
    """dst = layer x opacity over dst, on premultiplied RGBA8, in Skia's 8-bit
    arithmetic (saveLayerAlpha, then restore): the layer scaled by
    (alpha + 1) / 256 with alpha = round(255 opacity), then source-over with
    the destination scaled by (256 - source alpha) / 256; measured equal to
    Skia's result where a plain rounded product is off by one."""
    src = layer.to_premultiplied()
    covered = src[..., 3] > 0
    if not covered.any():
        return
    scale = int(round(255 * opacity)) + 1
    s = (src[covered].astype(np.uint32) * scale) >> 8
    out = dst.to_premultiplied()
    d = out[covered].astype(np.uint32)
    out[covered] = np.minimum(s + ((d * (256 - s[:, 3:4])) >> 8), 255).astype(np.uint8)


def _takes_transform(method) -> bool:
    import inspect
    try:
        return "transform" in inspect.signature(method).parameters
    except (TypeError, ValueError):
        return False


# ------------------------------------------------------------------ svgelements tree

def _svgelements_tree(root: ET.Element, name: str):
    import svgelements
    text = ET.tostring(root, encoding="utf-8")
    try:
        return svgelements.SVG.parse(io.BytesIO(text), reify=False, ppi=96.0, color="black")
    except (ValueError, TypeError, ArithmeticError, IndexError, KeyError, RecursionError) as exc:
        raise ValueError(f"{name}: svgelements could not read the document: "
                         f"{type(exc).__name__}: {exc}") from None


def _items(node, viewport: tuple, report: _Report, paths: "_PathData") -> list:
    """The display list of a container's children."""
    import svgelements as se
    items = []
    for child in node:
        if isinstance(child, se.Shape):
            shape = _shape(child, viewport, report, paths)
            if shape is not None:
                items.append(shape)
        elif isinstance(child, (se.Group, se.Use)):
            opacity = _opacity(_own(child).get("opacity"))
            inner = _items(child, viewport, report, paths) if opacity > 0 else []
            if inner:
                items.append(SVGGroup(opacity, inner) if opacity < 1 else inner)
    return [x for item in items for x in (item if isinstance(item, list) else [item])]


def _own(el) -> dict:
    """The element's own attributes and style declarations (svgelements'
    ``values`` also holds everything inherited, opacity included, which SVG
    does not inherit)."""
    return el.values.get("attributes", {}) if hasattr(el, "values") else {}


def _shape(el, viewport: tuple, report: _Report, paths: "_PathData"):
    """An SVGShape (or an SVGGroup around one) for a shape element; None if
    it draws nothing."""
    values, element = el.values, _describe(el)
    if str(values.get("visibility", "visible")).strip() in ("hidden", "collapse"):
        return None
    opacity = _opacity(_own(el).get("opacity"))
    fill = _paint(values, "fill")
    font = font_size_px(values.get("font-size"), DEFAULT_FONT_SIZE)  # em and ex are of this
    width = _px(el.stroke_width, 1.0, font)
    stroke = _paint(values, "stroke") if width > 0 else None  # SVG: width 0 draws no stroke
    if stroke is not None and not hasattr(Canvas, "stroke"):
        report.add("stroke (this bezraster has no stroker yet)")
        stroke = None
    if opacity <= 0 or (fill is None and stroke is None):
        return None
    try:
        path = _shape_path(el, report, font, paths)
        transform = _compose(viewport, _matrix(el.transform, font))
    except ValueError as exc:
        raise ValueError(f"{report.name}: {element}: {exc}") from None
    if path.is_empty():
        return None
    both = fill is not None and stroke is not None
    alpha = 1.0 if both else opacity  # one paint: the same picture as a layer
    rule = _choice(values, "fill-rule", ("nonzero", "evenodd"), "nonzero")
    dash = _dash_array(values.get("stroke-dasharray"), font)
    style = dict(width=width,
                 join=_choice(values, "stroke-linejoin", ("miter", "round", "bevel"), "miter"),
                 cap=_choice(values, "stroke-linecap", ("butt", "round", "square"), "butt"),
                 miter_limit=max(_number(values.get("stroke-miterlimit"), 4.0), 1.0),
                 dash=dash,
                 dash_offset=_px(values.get("stroke-dashoffset"), 0.0, font) if dash else 0.0)
    shape = SVGShape(path, transform, _faded(fill, alpha), rule,
                     _faded(stroke, alpha), style,
                     _choice(values, "vector-effect", ("non-scaling-stroke",), "none") != "none",
                     _choice(values, "shape-rendering", ("crispEdges", "optimizeSpeed"),
                             "auto") == "auto", element)
    _check_numbers(shape, report.name)
    return SVGGroup(opacity, [shape]) if both and opacity < 1 else shape


def _check_numbers(shape: SVGShape, name: str) -> None:
    """The display list's one boundary: every number that reaches the drawing
    code is a finite float, or the element is refused by name (and not with
    a TypeError from deep inside, as an unresolved length once was)."""
    style = shape.stroke_style
    numbers = [(f"transform[{i}]", v) for i, v in enumerate(shape.transform)]
    numbers += [(f"stroke {key}", style[key]) for key in ("width", "miter_limit", "dash_offset")]
    numbers += [(f"stroke dash[{i}]", v) for i, v in enumerate(style["dash"] or ())]
    for what, value in numbers:
        if type(value) is not float or not math.isfinite(value):
            raise ValueError(f"{name}: {shape.element}: {what} is {value!r}, not a finite number "
                             "of px")


def _compose(outer: tuple, inner: tuple) -> tuple[float, ...]:
    """outer after inner, both (a, b, c, d, e, f) tuples."""
    a, b, c, d, e, f = outer
    ma, mb, mc, md, me, mf = inner
    return (a * ma + c * mb, b * ma + d * mb, a * mc + c * md, b * mc + d * md,
            a * me + c * mf + e, b * me + d * mf + f)


def _matrix(m, font: float) -> tuple[float, ...]:
    """An svgelements Matrix as six floats: its translation may still hold
    Lengths (from CSS, say), resolved here or refused."""
    out = []
    for key in "abcdef":
        value = getattr(m, key)
        px = length_px(value, font) if not isinstance(value, (int, float)) else float(value)
        if px is None or isinstance(value, bool):
            raise ValueError(f"transform {key}={value!r} is not a number or a length")
        out.append(px)
    return tuple(out)


def _px(value, default: float, font: float) -> float:
    """A length in px (em, ex against ``font``); ``default`` for what is not
    a length or not finite, as SVG ignores a property's invalid value."""
    px = length_px(value, font)
    return px if px is not None and math.isfinite(px) else default


def _number(value, default: float, percent_ok: bool = False) -> float:
    if value is None:
        return default
    text = str(value).strip()
    try:
        v = float(text[:-1]) / 100.0 if percent_ok and text.endswith("%") else float(text)
    except ValueError:
        return default
    return v if math.isfinite(v) else default


def _opacity(value) -> float:
    return min(max(_number(value, 1.0, percent_ok=True), 0.0), 1.0)


def _describe(el) -> str:
    attrs = _own(el)
    tag = attrs.get("tag", type(el).__name__.lower())
    return f"<{tag} id={attrs['id']!r}>" if "id" in attrs else f"<{tag}>"


def _choice(values, key: str, allowed: tuple, default: str) -> str:
    v = str(values.get(key, default)).strip()
    return v if v in allowed else default


def _paint(values, key: str):
    """(r, g, b, a) floats of the fill or stroke paint, None for none."""
    value = values.get(key)
    if value is None or str(value).strip() in ("none", ""):
        return None
    rgba = _css_color(str(value).strip())
    if rgba is None:
        return None
    alpha = rgba[3] * _opacity(values.get(f"{key}-opacity"))
    if alpha <= 0.0:
        return None
    return (*rgba[:3], alpha)


def _css_color(text: str):
    """(r, g, b, a) floats, or None for no colour.  Names, hex and rgb()/hsl()
    are read by bezraster.color, as for Canvas and scenes (one colour for one
    string everywhere, out-of-range values clamped as CSS does); the rest
    (rgba() and hsla(), whose alpha Pillow would take in 0..255 where CSS
    has 0..1, transparent, CSS 4 syntax) by svgelements, which follows CSS."""
    import svgelements as se
    from .color import parse_color
    if not text[:4].lower() in ("rgba", "hsla", "hsv(", "hsb("):
        try:
            return parse_color(text)
        except ValueError:
            pass
    color = se.Color(text)
    if color.value is None:
        return None
    return (color.red / 255.0, color.green / 255.0, color.blue / 255.0, color.alpha / 255.0)


def _faded(color, alpha: float):
    return color if color is None or alpha >= 1.0 else (*color[:3], color[3] * alpha)


def _dash_array(value, font: float):
    """The dash lengths in px, or None for solid (SVG: none, all zero, any
    negative value or what is not a length means no dashing).  An odd count
    repeats the list."""
    if value is None or str(value).strip() in ("none", ""):
        return None
    dash = [length_px(v, font) for v in _NUMBER_LIST.split(str(value).strip()) if v]
    if not dash or any(v is None or not math.isfinite(v) or v < 0 for v in dash) \
            or sum(dash) <= 0:
        return None
    return dash * 2 if len(dash) % 2 else dash


# ------------------------------------------------------------------ geometry

class _PathData:
    """Path data parsed once, by bezraster.

    svgelements would parse every ``d`` itself (about 10 times slower than
    bezraster's parser: 2 million segments took 29 s as SVG against 2.7 s
    as JSON) only for its result to be thrown away.  So each path's data is
    taken out of the tree before svgelements reads it, leaving ``d=""`` and
    the index of the data in a private attribute, which svgelements copies
    with the element (through ``<use>`` too).  Each index is parsed once,
    however often it is used."""

    KEY = "data-bezraster-d"

    def __init__(self, root: ET.Element):
        self.data: list[str] = []
        self.parsed: dict[int, Path] = {}
        for el in root.iter():
            if _local(el.tag) == "path":
                el.attrib[self.KEY] = str(len(self.data))
                self.data.append(el.attrib.pop("d", ""))  # no d: draws nothing, as in SVG
                el.attrib["d"] = ""

    def path(self, el, report: _Report) -> Path:
        from .svgpath import parse_svg_path
        key = el.values.get("attributes", {}).get(self.KEY)
        if key is None or not key.isdigit() or int(key) >= len(self.data):
            return Path()  # not one of ours (a path svgelements made itself)
        index = int(key)
        if index not in self.parsed:
            d = self.data[index]
            try:
                self.parsed[index] = parse_svg_path(d)
            except ValueError:
                report.add("invalid path data (drawn up to the error)")
                self.parsed[index] = parse_svg_path(d, strict=False)
        return self.parsed[index]


def _shape_path(el, report: _Report, font: float, paths: "_PathData") -> Path:
    """The shape's outline in its user space (SVG 2's equivalent paths: rects
    and ellipses start at their rightmost top point and run clockwise on
    screen, which is where dashes start)."""
    import svgelements as se
    if isinstance(el, se.Path):
        return paths.path(el, report)
    if isinstance(el, se.Rect):
        return _rect_path(*(_px(v, 0.0, font) for v in (el.x, el.y, el.width, el.height,
                                                        el.rx, el.ry)))
    if isinstance(el, (se.Circle, se.Ellipse)):
        rx, ry = _px(el.rx, 0.0, font), _px(el.ry, 0.0, font)
        if rx <= 0 or ry <= 0:
            return Path()
        return Path.ellipse(_px(el.cx, 0.0, font), _px(el.cy, 0.0, font), rx, ry)
    if isinstance(el, se.SimpleLine):
        return Path().move_to(_px(el.x1, 0.0, font), _px(el.y1, 0.0, font)) \
                     .line_to(_px(el.x2, 0.0, font), _px(el.y2, 0.0, font))
    if isinstance(el, (se.Polyline, se.Polygon)):
        path = Path()
        for i, p in enumerate(el.points):
            (path.line_to if i else path.move_to)(float(p.x), float(p.y))
        if isinstance(el, se.Polygon) and len(path):
            path.close()
        return path
    return Path()


def _rect_path(x: float, y: float, w: float, h: float, rx: float, ry: float) -> Path:
    """A rect with corner radii rx, ry (svgelements has applied the auto rules:
    a missing one equals the other); each quarter ellipse as one cubic."""
    if w <= 0 or h <= 0:
        return Path()
    rx, ry = min(max(rx, 0.0), w / 2), min(max(ry, 0.0), h / 2)
    if rx == 0 or ry == 0:
        return Path.rect(x, y, w, h)
    kx, ky = (1 - CIRCLE_K) * rx, (1 - CIRCLE_K) * ry
    r, b = x + w, y + h
    return (Path().move_to(x + rx, y).line_to(r - rx, y)
            .cubic_to(r - kx, y, r, y + ky, r, y + ry).line_to(r, b - ry)
            .cubic_to(r, b - ky, r - kx, b, r - rx, b).line_to(x + rx, b)
            .cubic_to(x + kx, b, x, b - ky, x, b - ry).line_to(x, y + ry)
            .cubic_to(x, y + ky, x + kx, y, x + rx, y).close())
