"""An SVG display list as the package's display list (bezraster/display.py), and ``play``.

``lower(items)`` turns the SVG tree (svg/display.py: shapes with their user
path and matrix, groups with clip paths and masks) into display operations,
which ``display.play`` draws with the Canvas paint API: gradients become
``bezraster.paint`` paints, blend modes ``blend=`` on a fill or stroke,
groups ``Canvas.layer`` (opacity, blend, a mask canvas read by luminance or
alpha), clips ``Canvas.clip`` inside ``Canvas.saved``.  A chain of clip
paths of one shape each is a sequence of clips (each intersects the last); a
clip path of several shapes (their union) is an alpha mask drawn from them,
applied by a layer.  A group's clip is set before its layer begins, so that
the layer is clipped once, as it is composited.
"""

from __future__ import annotations

from .. import display as d
from ..paint import LinearGradient, RadialGradient
from .display import GRADIENTS, ClipPath, LinearGradientPaint, SVGGroup
from .report import Report


def paint(value):
    """The Canvas paint of an SVG display list paint."""
    if not isinstance(value, GRADIENTS):
        return value
    if isinstance(value, LinearGradientPaint):
        return LinearGradient(value.start, value.end, value.stops, spread=value.spread,
                              transform=value.transform)
    return RadialGradient(value.center, value.radius, value.stops, focal=value.focal,
                          focal_radius=value.focal_radius, spread=value.spread,
                          transform=value.transform)


class Lowering:
    """SVG items to display operations; a shape whose paints the Canvas refuses
    is left out and named in ``report``."""

    def __init__(self, report: Report):
        self.report = report

    def items(self, items) -> list:
        ops: list = []
        for item in items:
            if isinstance(item, SVGGroup):
                ops.extend(self.group(item))
                continue
            try:
                ops.extend(self.shape(item))
            except ValueError as exc:  # a paint the Canvas refuses: skip the element
                self.report.add(f"{item.element} ({exc}; skipped)")
        return ops

    def shape(self, item) -> list:
        common = dict(antialias=item.antialias, blend=item.blend, where=item.element)
        ops = []
        if item.fill is not None:
            ops.append(d.Fill(item.path, paint(item.fill), item.fill_rule,
                              transform=item.transform, **common))
        if item.stroke is not None:
            style = d.StrokeStyle(**item.stroke_style)
            if item.non_scaling_stroke:  # the pen is in device pixels
                ops.append(d.Stroke(item.path.transformed(item.transform), paint(item.stroke),
                                    style, **common))
            else:
                ops.append(d.Stroke(item.path, paint(item.stroke), style, item.transform,
                                    **common))
        return ops

    def group(self, group: SVGGroup) -> list:
        if group.is_plain():
            return self.items(group.items)
        if group.clip is not None and _clips_everything(group.clip):
            return []
        ops = self.items(group.items)
        if group.opacity < 1.0 or group.blend != "normal" or group.mask is not None \
                or group.isolate:
            mask = None if group.mask is None else d.Mask(
                tuple(self.clipped(group.mask.region, self.items(group.mask.items))),
                group.mask.mode)
            ops = [d.Layer(tuple(ops), group.opacity, group.blend, mask=mask,
                           isolate=group.isolate, where=group.element)]
        return self.clipped(group.clip, ops)

    def clipped(self, clip: ClipPath | None, ops: list) -> list:
        """``ops`` drawn clipped by ``clip``."""
        if clip is None:
            return ops
        chain = _single_shape_chain(clip)
        if chain is not None:
            for shape in reversed(chain):  # the outermost clip first, as intersections
                ops = [d.Layer(tuple(ops), clip=d.Clip(shape.path, shape.fill_rule,
                                                       shape.antialias, shape.transform),
                               where=clip.element)]
            return ops
        return [d.Layer(tuple(ops), mask=d.Mask(tuple(self.clip_ops(clip)), "alpha"),
                        where=clip.element)]

    def clip_ops(self, clip: ClipPath) -> list:
        """The coverage of a clip path, as black fills (read by their alpha)."""
        fills = []
        for shape in clip.shapes:
            fill = d.Fill(shape.path, "black", shape.fill_rule, shape.antialias,
                          transform=shape.transform, where=clip.element)
            fills.extend(self.clipped(shape.clip, [fill]))
        return self.clipped(clip.clip, fills)


def _single_shape_chain(clip: ClipPath | None):
    """The shapes of a clip made of one shape at each level (intersected by
    successive Canvas.clip calls), else None."""
    chain = []
    while clip is not None:
        if len(clip.shapes) != 1 or clip.shapes[0].clip is not None:
            return None
        chain.append(clip.shapes[0])
        clip = clip.clip
    return chain


def _clips_everything(clip: ClipPath) -> bool:
    return not clip.shapes or (clip.clip is not None and _clips_everything(clip.clip))


def lower(items, report: Report | None = None) -> list:
    """SVG display list ``items`` as display operations (module docstring)."""
    return Lowering(report if report is not None else Report("SVG document")).items(items)


def play(canvas, items, tolerance=None, report: Report | None = None) -> None:
    """Draw SVG display list ``items`` on ``canvas``; a shape the Canvas refuses
    (coordinates out of its range) is skipped and added to ``report``."""
    report = report if report is not None else Report("SVG document")

    def skip(where: str, exc: Exception) -> None:
        report.add(f"{where} ({exc}; skipped)")

    d.play(canvas, lower(items, report), tolerance, skip)


__all__ = ["lower", "paint", "play"]
