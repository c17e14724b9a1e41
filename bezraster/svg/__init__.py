"""SVG documents to a Canvas: ``render_svg``.

The stages, each a module of this package:

1. guard.py: the guarded XML parse (no entities, element and nesting
   limits, ``use`` expansion counted before anything is expanded).
2. css.py and values.py: the CSS cascade by tinycss2 and cssselect2 (style
   sheets with real selectors, presentation attributes, ``style``,
   ``!important``), every declaration parsed and invalid ones dropped;
   style.py: inheritance, em and %, ``currentColor`` along the rendered
   tree; units.py and colors.py: lengths and CSS colours.
3. convert.py: the rendered tree to the display list (display.py), with
   geometry.py (shapes), servers.py (paints and gradients), masking.py
   (clip-path, mask, viewport clips) and markers.py, recovering from
   broken and recursive references as browsers do.
4. play.py: the display list lowered to the package's (bezraster/display.py)
   and played on a Canvas.

Sizes are viewport.py's (see there).
"""

from __future__ import annotations

from ..canvas import Canvas
from ..flatten import check_tolerance
from .css import Cascade
from .display import (ClipPath, ClipShape, LinearGradientPaint, Mask, RadialGradientPaint,
                      SVGDocument, SVGGroup, SVGShape)
from .guard import MAX_BYTES, MAX_DEPTH, MAX_ELEMENTS, check_expansion, id_map, parse_xml, \
    read_source
from .play import play
from .report import Report, UnsupportedSVGWarning
from .style import Style
from .units import Viewport
from .viewport import document_size, fit, output_size


def render_svg(svg, width: int | None = None, height: int | None = None, *,
               tolerance: float | None = None, background=None,
               scale: float | None = None) -> Canvas:
    """Draw an SVG document (text, bytes, or the path of a file) on a new Canvas.

    ``width``/``height`` (pixels) replace the document's viewport size (one
    alone keeps the aspect ratio); ``scale`` multiplies the size;
    ``background`` fills the canvas first (None: transparent); ``tolerance``
    is the flattening tolerance in device pixels.  A document that is not
    SVG, or trips a guard, raises ValueError naming the problem; what is
    left out is named in one UnsupportedSVGWarning.
    """
    tolerance = check_tolerance(tolerance)
    doc = parse_svg(svg, width, height, scale=scale, warn=False)
    report = Report(doc.name, doc.unsupported)
    canvas = Canvas(doc.width, doc.height, background=background)
    play(canvas, doc.items, tolerance, report)
    report.warn(stacklevel=2)
    return canvas


def parse_svg(svg, width: int | None = None, height: int | None = None, *,
              scale: float | None = None, warn: bool = True) -> SVGDocument:
    """The display list of an SVG document (see render_svg for the arguments);
    with ``warn``, what is left out raises one UnsupportedSVGWarning."""
    from .convert import Converter
    data, name = read_source(svg)
    root = parse_xml(data, name)
    report = Report(name)
    check_expansion(root, id_map(root), name)
    cascade = Cascade(root, report)
    font = Style(None, cascade.of(root), Viewport(0.0, 0.0)).font_px
    (w, h), vb = document_size(root, font, name)
    (vp_w, vp_h), size = output_size(w, h, width, height, scale, name)
    vb = vb if vb is not None else [0.0, 0.0, w, h]
    items = []
    if vb[2] > 0 and vb[3] > 0 and w > 0 and h > 0:  # SVG: a zero size disables rendering
        matrix = fit(vb, 0.0, 0.0, vp_w, vp_h, root.get("preserveAspectRatio"))
        items = Converter(root, report, cascade).document(matrix, Viewport(vb[2], vb[3]))
    if warn:
        report.warn(stacklevel=2)
    return SVGDocument(size[0], size[1], items, name, tuple(report.features), (w, h),
                       (vp_w, vp_h))


__all__ = ["ClipPath", "ClipShape", "LinearGradientPaint", "MAX_BYTES", "MAX_DEPTH",
           "MAX_ELEMENTS", "Mask", "RadialGradientPaint", "SVGDocument", "SVGGroup", "SVGShape",
           "UnsupportedSVGWarning", "parse_svg", "play", "render_svg"]
