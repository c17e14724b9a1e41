"""What ``bezraster compare`` compares: an input, its display list, a rendering.

``drawing(source)`` turns a JSON scene (through scene.plan) or an SVG
document (through svg.parse_svg) into a ``Drawing``: the display list of
bezraster/display.py that every reference renderer draws, with colours as
(r, g, b, a) floats, and bezraster's own way from the input to a Canvas
(``prepare``), which is what bezraster's time covers.
"""

from __future__ import annotations

import json
import os
import statistics
import time
import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from ..color import parse_color
from ..display import Document, Fill, Layer, Stroke, StrokeStyle


class OracleUnavailable(Exception):
    """--oracle cannot run here (the message says why)."""


@dataclass
class Source:
    """One input: ``kind`` "scene" (data: the JSON document) or "svg" (bytes)."""
    kind: str
    name: str
    data: object


def load_source(filename) -> Source:
    """Read a .json scene or an .svg document (by extension, else by content)."""
    filename = os.fspath(filename)
    with open(filename, "rb") as fh:
        raw = fh.read()
    ext = os.path.splitext(filename)[1].lower()
    looks_svg = raw.lstrip()[:1] == b"<"
    if ext == ".svg" or (ext != ".json" and looks_svg):
        return Source("svg", filename, raw)
    try:
        doc = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"{filename}: not a JSON scene: {exc}") from None
    return Source("scene", filename, doc)


# ------------------------------------------------------------------ the display list

@dataclass
class Drawing(Document):
    """An input's display list, and bezraster's own way to draw it: ``prepare``,
    a callable returning the Canvas (for SVG, from the document's bytes)."""
    prepare: object = None
    kind: str = "scene"


def drawing(source: Source, scale: float | None = None, tolerance: float | None = None) -> Drawing:
    """The input as display operations (scenes through scene.plan, SVG through
    svg.parse_svg); ValueError for what the reference renderers cannot draw."""
    if source.kind == "scene":
        from ..canvas import Canvas
        from ..scene import paint, plan
        planned = plan(source.data, scale=scale)
        ops = [_flat_colours(op) for op in planned.ops]
        background = None if planned.background is None else parse_color(planned.background)

        def prepare():
            canvas = Canvas(planned.width, planned.height, planned.background)
            return paint(canvas, planned, tolerance)
        return Drawing(planned.width, planned.height, background, ops, source.name, prepare)
    from ..svg import parse_svg, render_svg
    doc = parse_svg(source.data, scale=scale)

    def prepare():  # document to pixels, as skia.SVGDOM is timed
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return render_svg(source.data, scale=scale, tolerance=tolerance)
    return Drawing(doc.width, doc.height, None, svg_ops(doc.items), source.name, prepare, "svg")


def svg_ops(items) -> list:
    """An SVG document's items (svg.SVGShape, svg.SVGGroup) as display operations:
    groups as layers with their opacity (their clips, masks and blend modes are
    left out), each shape as its fill, then its stroke."""
    from ..svg import SVGGroup
    out = []
    for item in items:
        if isinstance(item, SVGGroup):
            out.append(Layer(tuple(svg_ops(item.items)), item.opacity))
            continue
        if item.fill is not None:
            out.append(Fill(item.path.transformed(item.transform), item.fill, item.fill_rule,
                            item.antialias))
        if item.stroke is not None:
            style = StrokeStyle(**item.stroke_style)
            if item.non_scaling_stroke:
                out.append(Stroke(item.path.transformed(item.transform), item.stroke, style,
                                  None, item.antialias))
            else:
                out.append(Stroke(item.path, item.stroke, style, item.transform, item.antialias))
    return out


def _flat_colours(op):
    """A scene operation with its colour as rgba floats; ValueError for what the
    reference renderers cannot draw yet (gradients, blend modes, clips, masks)."""
    if isinstance(op, Layer):
        if op.clip is not None or op.mask is not None or op.blend != "normal":
            raise ValueError(f"{op.where}: compare's reference renderers draw groups with "
                             "opacity only (no clip, mask or blend mode yet)")
        return replace(op, ops=tuple(_flat_colours(child) for child in op.ops))
    if not isinstance(op.paint, (str, tuple, list)) or op.blend != "normal":
        raise ValueError(f"{op.where}: compare's reference renderers draw flat colours "
                         "with normal blending only (no gradients or blend modes yet)")
    return replace(op, paint=parse_color(op.paint))


# ------------------------------------------------------------------ renderings

@dataclass
class Rendering:
    """One renderer's image (straight RGBA8, (H, W, 4)) and how long it took."""
    renderer: str
    image: np.ndarray
    seconds: float | None = None
    runs: int = 0
    notes: list = field(default_factory=list)
    timed: str = "drawing"   # what the time covers: "drawing" or "parse + render"


def timed(render, repeats: int):
    """(last result, median seconds) of ``repeats`` runs after one warm-up run
    (numba loads or compiles kernels on first use)."""
    result = render()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = render()
        times.append(time.perf_counter() - t0)
    return result, (statistics.median(times) if times else None)
