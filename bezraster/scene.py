"""Scenes: the JSON scene format (data/scene.schema.json, docs/usage.md) drawn onto a Canvas.

A scene is a dict, or a .json file holding one::

    {"width": 128, "height": 96, "background": "#ffffff", "scale": 2,
     "shapes": [{"path": "M 10 10 L 100 20 L 50 80 Z", "fill": "#1f77b4",
                 "stroke": "black", "stroke_width": 2, "line_join": "round"},
                {"curves": [[[10, 90], [60, 40], [118, 90]]], "closed": true,
                 "fill": "#ff7f0e80", "transform": [1, 0, 0, 1, 0, -4]}]}

Rendering happens in two steps, and only the second touches pixels:

1. ``plan``: load the document, validate it (scene_schema: finite numbers,
   then the JSON Schema), then build every shape's Path and check what needs
   geometry: colors that parse, SVG path syntax, every point inside
   MAX_COORDINATE once mapped to the canvas, the canvas within the Canvas
   limits.  Any problem anywhere refuses the whole scene (SceneError, a
   ValueError, listing each problem by its place).
2. ``paint``: the planned display list (bezraster/display.py), played in
   order on a Canvas: for each shape its
   fill (Canvas.fill, on the path mapped to the canvas), then its stroke
   (Canvas.stroke with the path in shape coordinates and ``transform=``, so
   that the pen is mapped too: a scaled or skewed pen draws a scaled or
   skewed line, as in SVG).

``scale`` multiplies everything: canvas size (rounded up), geometry, pen
widths and dashes.  It is applied as one more transform, outside the
shape's own: canvas = scale x transform x shape coordinates.

Paint beyond flat colour (bezraster/paint.py, bezraster/layers.py): ``fill``
and ``stroke`` may be gradient objects (in shape coordinates); a shape may
have a ``blend`` mode and a ``clip``; an item with ``group`` holds items
drawn together, with its own ``transform``, ``clip``, ``opacity``,
``blend``, ``mask`` and ``isolate``.  A group becomes a display.Layer whose
operations are drawn between Canvas.saved() and its end, or in a
Canvas.layer() when it needs one (opacity < 1, a blend mode, a mask, or
isolate); a clipped shape becomes such a Layer of its own operations.
"""

from __future__ import annotations

import math

import numpy as np

from typing import TYPE_CHECKING

from .bezier import Bezier
from .checks import number
from .color import parse_color
from .scene_schema import SceneError, load, validate
from .display import DEFAULT_STROKE, Clip, Document, Fill, Layer, Mask, Stroke, StrokeStyle, play
from .transforms import IDENTITY, compose

# The drawing pipeline (canvas, path, raster, stroke, paint: numba and the
# kernels with them, 0.5-1 s) is imported where it is first used, after the
# scene has passed its schema: a malformed scene file is refused without it.
if TYPE_CHECKING:
    from .canvas import Canvas
    from .path import Path


#: A planned scene: the display list's Document (bezraster/display.py).
Plan = Document


def render(scene, tolerance: float | None = None, scale: float | None = None,
           background=None) -> Canvas:
    """Draw a scene (a dict, or the path of a .json file) and return its Canvas.

    ``tolerance``: flattening tolerance in canvas pixels (None:
    bezraster.DEFAULT_TOLERANCE).  ``scale``: multiplies the scene's own
    ``scale`` (None: 1).  ``background``: replaces the scene's background
    ("none" for transparent; None keeps the scene's).  An invalid scene
    raises SceneError (a ValueError) before anything is drawn.
    """
    drawing = plan(scene, scale=scale, background=background)  # before numba is imported
    from .canvas import Canvas
    from .flatten import check_tolerance
    tol = check_tolerance(tolerance)
    canvas = Canvas(drawing.width, drawing.height, drawing.background)
    return paint(canvas, drawing, tol)


def paint(canvas, drawing: Document, tolerance: float | None = None):
    """Play the planned operations on ``canvas`` (any object with fill/stroke).

    What the plan cannot know before drawing (a dash pattern that would make
    more than stroke.MAX_DASHES dashes along its path) is refused here, as a
    SceneError naming the shape; the canvas is then half drawn and should
    be thrown away, as render does.
    """
    def refuse(where: str, exc: Exception) -> SceneError:
        return SceneError([f"{where}: {exc}"], drawing.source)
    play(canvas, drawing.ops, tolerance, refuse)
    return canvas


def plan(scene, scale: float | None = None, background=None, *,
         canvas_limits: bool = True) -> Plan:
    """Load, validate and build a scene; SceneError lists every problem.

    ``canvas_limits=False`` skips the Canvas size limits, for a scene that
    is drawn in tiles (bezraster.tools.tiles), each its own Canvas.
    """
    extra_scale = _check_scale(scale)
    override = None if background is None else _override_background(background)
    doc, source = load(scene)
    too_deep = _nesting_problem(doc)
    if too_deep:
        raise SceneError([too_deep], source)
    validate(doc, source)
    s = float(doc.get("scale", 1)) * extra_scale
    problems: list[str] = []
    width, height = _canvas_size(doc, s, problems, canvas_limits)
    if background is None:
        background = _paint(doc.get("background"), "background", problems)
    else:
        background = override
    ops: list = []
    root = (s, 0.0, 0.0, s, 0.0, 0.0)
    for i, item in enumerate(doc["shapes"]):
        ops.extend(_item_ops(item, f"shapes[{i}]", root, problems))
    if problems:
        raise SceneError(problems, source)
    return Document(width, height, background, ops, source)


# ---------------------------------------------------------------- document level
def _check_scale(scale) -> float:
    if scale is None:
        return 1.0
    return number(scale, "scale", "render", low=0.0, low_open=True,
                  rule="a positive finite number")


def _override_background(background):
    if isinstance(background, str) and background.strip().lower() == "none":
        return None
    try:
        parse_color(background)
    except (ValueError, TypeError) as exc:
        raise ValueError(f"render: background {exc}") from None
    return background


def _canvas_size(doc: dict, s: float, problems: list, limits: bool = True) -> tuple[int, int]:
    """Canvas pixels for the scene at scale s, rounded up (so nothing of the
    scene is cut off), checked against the Canvas limits (or, without
    ``limits``, only against MAX_COORDINATE)."""
    from .canvas import MAX_PIXELS, MAX_SIDE
    from .raster import MAX_COORDINATE
    size, oversized = [], False
    max_side = MAX_SIDE if limits else MAX_COORDINATE
    for key in ("width", "height"):
        # round() first: 0.1 * 3 * 10 is 3.0000000000000004, which is 3 pixels
        pixels = round(doc[key] * s, 6)
        if not pixels <= max_side:  # also inf, from a huge scale
            scaled = f" x scale {s:g} = {pixels:g}" if s != 1 else ""
            problems.append(f"{key}: {doc[key]}{scaled} pixels is over the limit of "
                            f"{max_side:g} pixels a side")
            pixels, oversized = max_side, True
        size.append(max(1, math.ceil(pixels)))
    w, h = size
    if limits and not oversized and w * h > MAX_PIXELS:
        problems.append(f"scene: a canvas of {w} x {h} = {w * h} pixels is over the limit "
                        f"of {MAX_PIXELS} pixels (1 GiB of RGBA)")
    return w, h


def _paint(value, where: str, problems: list):
    """A color to paint with, or None for no paint (null, "none")."""
    if value is None or (isinstance(value, str) and value.strip().lower() == "none"):
        return None
    try:
        parse_color(value)
    except (ValueError, TypeError) as exc:
        problems.append(f"{where}: {exc}")
        return None
    return value if isinstance(value, str) else tuple(value)


# ---------------------------------------------------------------------- shapes
def _shape_ops(shape: dict, where: str, parent: tuple, problems: list) -> list:
    """The Fill and Stroke of one shape (none if it has a problem);
    ``parent`` maps the shape's parent coordinates to the canvas."""
    before = len(problems)
    matrix = _compose(parent, shape.get("transform", IDENTITY))
    fill = _shape_paint(shape.get("fill"), f"{where}.fill", problems, matrix)
    stroke = _shape_paint(shape.get("stroke"), f"{where}.stroke", problems, IDENTITY)
    path = _geometry(shape, where, matrix, problems)
    if stroke is not None:
        _check_pen(shape, where, matrix, problems)
    clip = _clip_spec(shape.get("clip"), f"{where}.clip", matrix, problems)
    if len(problems) > before or path is None:
        return []
    blend = shape.get("blend", "normal")
    ops = []
    if fill is not None:
        device = path if matrix == IDENTITY else path.transformed(matrix)
        ops.append(Fill(device, fill, shape.get("fill_rule", "nonzero"), blend=blend,
                        where=where))
    if stroke is not None:
        ops.append(Stroke(path, stroke, StrokeStyle(**_pen_options(shape)),
                          None if matrix == IDENTITY else matrix, blend=blend, where=where))
    if clip is not None and ops:
        return [Layer(tuple(ops), clip=clip, where=where)]
    return ops


def _compose(m: tuple, n) -> tuple:
    """The SVG matrix of m after n (n from the scene: any numbers, made floats)."""
    return compose(m, tuple(float(x) for x in n))


def _pen_options(shape: dict) -> dict:
    """A shape's stroke keys as StrokeStyle's fields (its defaults where absent)."""
    d = DEFAULT_STROKE
    dash = shape.get("dash") or None
    return {
        "width": float(shape.get("stroke_width", d.width)),
        "join": shape.get("line_join", d.join),
        "cap": shape.get("line_cap", d.cap),
        "miter_limit": float(shape.get("miter_limit", d.miter_limit)),
        "dash": None if dash is None else tuple(float(v) for v in dash),
        "dash_offset": float(shape.get("dash_offset", d.dash_offset)),
    }


def _check_pen(shape: dict, where: str, matrix: tuple, problems: list) -> None:
    """The stroker's own checks of the style (a dash pattern of zeros, ...),
    and pen sizes on the canvas within MAX_COORDINATE (bounded by the matrix
    norm |a| + |b| + |c| + |d|, which is at least its largest stretch)."""
    from .raster import MAX_COORDINATE
    from .stroke import stroke_style
    options = _pen_options(shape)
    try:
        stroke_style(**options, where=where)
    except (ValueError, TypeError) as exc:
        problems.append(_in_scene_terms(str(exc), where))
        return
    stretch = sum(abs(v) for v in matrix[:4])
    lengths = [("stroke_width", options["width"]), ("dash_offset", options["dash_offset"])]
    lengths += [(f"dash[{k}]", v) for k, v in enumerate(shape.get("dash") or ())]
    for key, value in lengths:
        if abs(value) * stretch > MAX_COORDINATE:
            problems.append(f"{where}.{key}: {value!r} is {abs(value) * stretch:g} pixels on "
                            f"the canvas, beyond the supported range of {MAX_COORDINATE:g}")


# The stroker's argument names, as the scene calls them.
_SCENE_KEYS = {"width": "stroke_width", "join": "line_join", "cap": "line_cap",
               "miter_limit": "miter_limit", "dash": "dash", "dash_offset": "dash_offset"}


def _in_scene_terms(message: str, where: str) -> str:
    """"shapes[1]: width must be ..." -> "shapes[1].stroke_width: must be ..."."""
    text = message.removeprefix(f"{where}: ")
    name, _, rest = text.partition(" ")
    key = _SCENE_KEYS.get(name.split("[")[0])
    if key is None:
        return message
    return f"{where}.{key}{name[len(name.split('[')[0]):]}: {rest}"


def _geometry(shape: dict, where: str, matrix: tuple, problems: list) -> Path | None:
    """The shape's Path in shape coordinates, its points checked on the canvas."""
    from .path import Path
    if "path" in shape:
        try:
            path = Path.from_svg(shape["path"])
        except ValueError as exc:
            problems.append(f"{where}.path: {exc}")
            return None
        bad = _first_bad_point(path.points, matrix)
        if bad is not None:
            problems.append(f"{where}.path: point {bad} {_out_of_range(path.points[bad], matrix)}")
            return None
        return path
    curves = []
    for j, curve in enumerate(shape["curves"]):
        points = _control_points(curve, f"{where}.curves[{j}]", problems)
        if points is None:
            return None
        bad = _first_bad_point(points, matrix)
        if bad is not None:
            name = f"[{bad}]" if isinstance(curve, list) else f".coefficients (control point {bad})"
            problems.append(f"{where}.curves[{j}]{name}: {_out_of_range(points[bad], matrix)}")
            return None
        curves.append(points)
    return Path.from_curves(curves, closed=bool(shape.get("closed", False)))


def _control_points(curve, where: str, problems: list) -> np.ndarray | None:
    """A curve's control points, (n, 2) float64, from either form."""
    if isinstance(curve, list):
        return np.array(curve, dtype=np.float64)
    xs, ys = curve["coefficients"]["x"], curve["coefficients"]["y"]
    if len(xs) != len(ys):
        problems.append(f"{where}.coefficients: x has {len(xs)} coefficients and y has "
                        f"{len(ys)}; both need one per power of t")
        return None
    with np.errstate(over="ignore", invalid="ignore"):
        points = Bezier.from_coefficients(np.column_stack([xs, ys]).astype(np.float64)) \
            .control_points
    if not np.isfinite(points).all():
        problems.append(f"{where}.coefficients: the control points overflow to infinity")
        return None
    return points


def _device(points: np.ndarray, matrix: tuple) -> np.ndarray:
    a, b, c, d, e, f = matrix
    with np.errstate(over="ignore", invalid="ignore"):
        return points @ np.array([[a, b], [c, d]]) + (e, f)


def _first_bad_point(points: np.ndarray, matrix: tuple) -> int | None:
    """Index of the first point that is not finite, or beyond MAX_COORDINATE,
    on the canvas."""
    from .raster import MAX_COORDINATE
    if len(points) == 0:
        return None
    device = _device(points, matrix)
    bad = ~(np.abs(device) <= MAX_COORDINATE).all(axis=1)  # NaN compares False
    return int(np.argmax(bad)) if bad.any() else None


def _out_of_range(point: np.ndarray, matrix: tuple) -> str:
    from .raster import MAX_COORDINATE
    x, y = (float(v) for v in point)
    dx, dy = (float(v) for v in _device(point[None, :], matrix)[0])
    mapped = "" if (dx, dy) == (x, y) else f", at ({dx:g}, {dy:g}) on the canvas,"
    return f"({x:g}, {y:g}){mapped} is beyond the supported range of ±{MAX_COORDINATE:g}"


# ------------------------------------------------ groups, clips, masks, gradients
#: Deepest nesting of groups (and masks) in a scene.
MAX_DEPTH = 64


def _nesting_problem(doc) -> str | None:
    """A problem line when groups or masks nest deeper than MAX_DEPTH (checked
    before the schema, whose validator recurses), naming the top-level item."""
    shapes = doc.get("shapes") if isinstance(doc, dict) else None
    if not isinstance(shapes, list):
        return None
    for i, top in enumerate(shapes):
        stack = [(top, 0)]
        while stack:
            item, depth = stack.pop()
            if not isinstance(item, dict):
                continue
            if depth > MAX_DEPTH:
                return f"shapes[{i}]: groups and masks nest deeper than {MAX_DEPTH} levels"
            mask = item.get("mask")
            shown = mask.get("shapes") if isinstance(mask, dict) else None
            for inner in (item.get("group"), shown):
                if isinstance(inner, list):
                    stack.extend((child, depth + 1) for child in inner)
    return None


def _item_ops(item: dict, where: str, parent: tuple, problems: list) -> list:
    if "group" in item:
        return _group_ops(item, where, parent, problems)
    return _shape_ops(item, where, parent, problems)


def _group_ops(group: dict, where: str, parent: tuple, problems: list) -> list:
    matrix = _compose(parent, group.get("transform", IDENTITY))
    children: list = []
    for j, item in enumerate(group["group"]):
        children.extend(_item_ops(item, f"{where}.group[{j}]", matrix, problems))
    clip = _clip_spec(group.get("clip"), f"{where}.clip", matrix, problems)
    mask = None
    if "mask" in group:
        mask_ops: list = []
        for j, item in enumerate(group["mask"]["shapes"]):
            mask_ops.extend(_item_ops(item, f"{where}.mask.shapes[{j}]", matrix, problems))
        mask = Mask(tuple(mask_ops), group["mask"].get("mode", "luminance"))
    return [Layer(tuple(children), float(group.get("opacity", 1.0)), group.get("blend", "normal"),
                  clip, mask, bool(group.get("isolate", False)), where)]


def _clip_spec(clip, where: str, matrix: tuple, problems: list):
    """The Clip (path on the canvas, fill rule, antialias) of a clip object, or None."""
    if clip is None:
        return None
    cmatrix = _compose(matrix, clip.get("transform", IDENTITY))
    path = _geometry(clip, where, cmatrix, problems)
    if path is None:
        return None
    device = path if cmatrix == IDENTITY else path.transformed(cmatrix)
    return Clip(device, clip.get("fill_rule", "nonzero"), bool(clip.get("antialias", True)))


def _shape_paint(value, where: str, problems: list, matrix: tuple):
    """A colour (as _paint), or for a gradient object the gradient mapped by
    ``matrix`` (shape coordinates to where the path is drawn)."""
    if not isinstance(value, dict):
        return _paint(value, where, problems)
    own = value.get("transform", IDENTITY)
    transform = None if matrix == IDENTITY and "transform" not in value else \
        _compose(matrix, own)
    from .paint import LinearGradient, RadialGradient
    stops = [tuple(stop) for stop in value["stops"]]
    spread = value.get("spread", "pad")
    try:
        if value["type"] == "linear":
            return LinearGradient(value["start"], value["end"], stops, spread, transform)
        return RadialGradient(value["center"], value["radius"], stops, value.get("focal"),
                              value.get("focal_radius", 0.0), spread, transform)
    except (ValueError, TypeError) as exc:
        message = str(exc).partition(": ")[2] or str(exc)
        problems.append(f"{where}: {message}")
        return None


__all__ = ["Plan", "SceneError", "paint", "plan", "render"]
