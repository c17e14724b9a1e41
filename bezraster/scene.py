"""Scenes: the JSON format of DESIGN.md, drawn onto a Canvas (fills only, for now).

A scene is a dict (or a .json file holding one)::

    {"width": 128, "height": 96, "background": "#ffffff",
     "shapes": [{"path": "M 10 10 L 100 20 L 50 80 Z", "fill": "#1f77b4",
                 "fill_rule": "evenodd", "transform": [1, 0, 0, 1, 0, 4]}]}

`render` checks the whole scene first and builds every Path, and only then
draws: an invalid scene is refused as a whole, with a message naming the
place (``shapes[3].fill: 'blu' is not a color``), and never leaves a half
drawn canvas behind. Strokes are refused here until the stroker lands; a
later version replaces these hand-written checks with the JSON Schema.
"""

from __future__ import annotations

import json
import math
import os
from numbers import Real

from .canvas import Canvas
from .color import parse_color
from .flatten import check_tolerance
from .path import Path

SCENE_KEYS = {"width", "height", "background", "shapes"}
GEOMETRY_KEYS = ("curves", "path")
SHAPE_KEYS = {*GEOMETRY_KEYS, "fill", "fill_rule", "transform"}
STROKE_KEYS = {"stroke", "stroke_width", "line_join", "line_cap", "miter_limit",
               "dash", "dash_offset"}
FILL_RULES = ("nonzero", "evenodd")


def render(scene, tolerance: float | None = None) -> Canvas:
    """Draw a scene (a dict, or the path of a .json file) and return its Canvas.

    ``tolerance``: flattening tolerance in pixels for every shape (None:
    bezraster.DEFAULT_TOLERANCE).
    """
    tolerance = check_tolerance(tolerance)
    scene = _load(scene)
    width, height, background = _check_scene(scene)
    fills = [_prepare_shape(shape, f"shapes[{i}]") for i, shape in enumerate(scene["shapes"])]
    try:
        canvas = Canvas(width, height, background)
    except ValueError as exc:  # size limits
        raise ValueError(f"scene: {exc}") from None
    for path, color, fill_rule in fills:
        if color is not None:
            canvas.fill(path, color, fill_rule=fill_rule, tolerance=tolerance)
    return canvas


def _load(scene) -> dict:
    if isinstance(scene, (str, os.PathLike)):
        filename = os.fspath(scene)
        with open(filename, encoding="utf-8") as fh:
            try:
                scene = json.load(fh)
            except json.JSONDecodeError as exc:
                raise ValueError(f"{filename}: not valid JSON: {exc}") from None
    if not isinstance(scene, dict):
        raise TypeError(f"scene: expected a dict (a JSON object), got {type(scene).__name__}")
    return scene


def _check_scene(scene: dict):
    _refuse_unknown_keys(scene, SCENE_KEYS, "scene")
    for key in ("width", "height", "shapes"):
        if key not in scene:
            raise ValueError(f"scene: missing required key {key!r}")
    for key in ("width", "height"):
        value = scene[key]
        if isinstance(value, bool) or not isinstance(value, int) or value <= 0:
            raise ValueError(f"{key}: must be a positive integer, got {value!r}")
    if not isinstance(scene["shapes"], list):
        raise ValueError(f"shapes: must be a list, got {type(scene['shapes']).__name__}")
    background = scene.get("background")
    if background is not None:
        _check_color(background, "background")
    return scene["width"], scene["height"], background


def _prepare_shape(shape, where: str):
    """Check one shape and build its device-space Path: (path, color or None, fill_rule)."""
    if not isinstance(shape, dict):
        raise ValueError(f"{where}: a shape must be an object, got {type(shape).__name__}")
    strokes = sorted(STROKE_KEYS & shape.keys())
    if strokes:
        raise ValueError(f"{where}.{strokes[0]}: strokes are not supported by this version "
                         "of bezraster.render (fills only)")
    _refuse_unknown_keys(shape, SHAPE_KEYS, where)
    geometry = [key for key in GEOMETRY_KEYS if key in shape]
    if len(geometry) != 1:
        raise ValueError(f"{where}: needs exactly one of 'curves' or 'path', got "
                         f"{', '.join(map(repr, geometry)) or 'neither'}")
    color = shape.get("fill")
    if color is not None:
        _check_color(color, f"{where}.fill")
    fill_rule = shape.get("fill_rule", "nonzero")
    if fill_rule not in FILL_RULES:
        raise ValueError(f"{where}.fill_rule: must be 'nonzero' or 'evenodd', got {fill_rule!r}")
    path = _build_path(shape, geometry[0], f"{where}.{geometry[0]}")
    if "transform" in shape:
        path = path.transformed(_check_transform(shape["transform"], f"{where}.transform"))
    return path, color, fill_rule


def _build_path(shape: dict, key: str, where: str) -> Path:
    value = shape[key]
    if key == "path":
        if not isinstance(value, str):
            raise ValueError(f"{where}: must be SVG path data (a string), got {type(value).__name__}")
        build = Path.from_svg
    else:
        _check_curves(value, where)
        build = Path.from_curves
    try:
        return build(value)
    except ValueError as exc:  # (the parser's own error types need more arguments)
        raise ValueError(f"{where}: {exc}") from exc
    except TypeError as exc:
        raise TypeError(f"{where}: {exc}") from exc


def _check_curves(curves, where: str) -> None:
    if not isinstance(curves, list) or not curves:
        raise ValueError(f"{where}: must be a non-empty list of curves")
    for i, curve in enumerate(curves):
        if not isinstance(curve, list) or len(curve) < 2:
            raise ValueError(f"{where}[{i}]: a curve is a list of at least 2 points, got {curve!r}")
        for j, point in enumerate(curve):
            if not (isinstance(point, list) and len(point) == 2 and all(map(_is_finite, point))):
                raise ValueError(f"{where}[{i}][{j}]: a point is [x, y] with finite numbers, "
                                 f"got {point!r}")


def _check_transform(transform, where: str) -> tuple:
    if not (isinstance(transform, list) and len(transform) == 6 and all(map(_is_finite, transform))):
        raise ValueError(f"{where}: must be 6 finite numbers [a, b, c, d, e, f], got {transform!r}")
    return tuple(float(v) for v in transform)


def _check_color(value, where: str) -> None:
    try:
        parse_color(value)
    except (ValueError, TypeError):
        raise ValueError(f"{where}: {value!r} is not a color") from None


def _refuse_unknown_keys(obj: dict, known: set, where: str) -> None:
    unknown = sorted(set(obj) - known)
    if unknown:
        raise ValueError(f"{where}: unknown key {unknown[0]!r} (known: {', '.join(sorted(known))})")


def _is_finite(v) -> bool:
    return isinstance(v, Real) and not isinstance(v, bool) and math.isfinite(v)
