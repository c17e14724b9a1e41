"""Drawing a display list on a Canvas: ``play``.

Gradients, clips, layers and blend modes are drawn with the Canvas's own
paint API where this bezraster has it (``bezraster.paint`` gradients,
``Canvas.clip`` with ``Canvas.saved``, ``Canvas.layer``, ``blend=``);
where it does not, what cannot be drawn is reported in the document's one
warning and left out (a gradient paints nothing, a clip or mask is not
applied, a blend mode is normal), and group opacity is composited here,
in Skia's 8-bit arithmetic (``composite_layer``).

Clips: a chain of clip paths of one shape each is a sequence of
``Canvas.clip`` calls (each intersects the last); a clip path of several
shapes (their union) is an alpha mask drawn from them, applied by a layer.
"""

from __future__ import annotations

import inspect
from contextlib import ExitStack, contextmanager

import numpy as np

from ..canvas import Canvas
from .display import GRADIENTS, ClipPath, LinearGradientPaint, SVGGroup
from .report import Report


def _capabilities() -> dict:
    try:
        from .. import paint
        gradients = hasattr(paint, "LinearGradient") and hasattr(paint, "RadialGradient")
    except ImportError:
        paint, gradients = None, False
    return {"gradients": paint if gradients else None,
            "clip": hasattr(Canvas, "clip") and hasattr(Canvas, "saved"),
            "layer": hasattr(Canvas, "layer"),
            "blend": "blend" in inspect.signature(Canvas.fill).parameters}


class Player:
    """Draws display lists on canvases of one size (see the module docstring)."""

    def __init__(self, width: int, height: int, tolerance, report: Report):
        self.width, self.height = width, height
        self.tolerance = tolerance
        self.report = report
        self.can = _capabilities()

    def items(self, canvas: Canvas, items) -> None:
        for item in items:
            if isinstance(item, SVGGroup):
                self.group(canvas, item)
            else:
                try:
                    self.shape(canvas, item)
                except ValueError as exc:  # coordinates the Canvas refuses: skip the element
                    self.report.add(f"{item.element} ({exc}; skipped)")

    # ------------------------------------------------------------ shapes

    def shape(self, canvas: Canvas, item) -> None:
        blend = {}
        if item.blend != "normal":
            if self.can["blend"]:
                blend = {"blend": item.blend}
            else:
                self.report.add(f"mix-blend-mode: {item.blend}")
        aa = dict(antialias=item.antialias, tolerance=self.tolerance)
        fill = self.paint(item.fill, "fill")
        if fill is not None:
            canvas.fill(item.path, fill, fill_rule=item.fill_rule, transform=item.transform,
                        **aa, **blend)
        stroke = self.paint(item.stroke, "stroke")
        if stroke is not None:
            style = dict(item.stroke_style, **aa, **blend)
            if item.non_scaling_stroke:  # the pen is in device pixels
                canvas.stroke(item.path.transformed(item.transform), stroke, **style)
            else:
                canvas.stroke(item.path, stroke, transform=item.transform, **style)

    def paint(self, paint, what: str):
        """The Canvas paint of a display list paint (None: nothing to draw)."""
        if paint is None or not isinstance(paint, GRADIENTS):
            return paint
        kind = "linearGradient" if isinstance(paint, LinearGradientPaint) else "radialGradient"
        module = self.can["gradients"]
        if module is None:
            self.report.add(f"{kind} ({what})")
            return None
        if kind == "linearGradient":
            return module.LinearGradient(paint.start, paint.end, paint.stops,
                                         spread=paint.spread, transform=paint.transform)
        return module.RadialGradient(paint.center, paint.radius, paint.stops,
                                     focal=paint.focal, focal_radius=paint.focal_radius,
                                     spread=paint.spread, transform=paint.transform)

    # ------------------------------------------------------------ groups

    def group(self, canvas: Canvas, group: SVGGroup) -> None:
        if group.is_plain():
            self.items(canvas, group.items)
            return
        if group.clip is not None and _clips_everything(group.clip):
            return
        if group.clip_required and not (self.can["clip"] and self.can["layer"]):
            self.report.add(f"{group.element} (needs Canvas clips)")
            return
        with ExitStack() as stack:
            stack.enter_context(self.clipped(canvas, group.clip))
            mask = mode = None
            if group.mask is not None:
                if self.can["layer"]:
                    mask, mode = self.mask_canvas(group.mask), group.mask.mode
                else:
                    self.report.add("mask (mask)")
            blend = group.blend
            if blend != "normal" and not self.can["layer"]:
                self.report.add(f"mix-blend-mode: {blend}")
                blend = "normal"
            layered = group.opacity < 1.0 or blend != "normal" or mask is not None \
                or group.isolate
            if layered and self.can["layer"]:
                kw = {} if mask is None else {"mask": mask, "mask_mode": mode}
                with canvas.layer(opacity=group.opacity, blend=blend, **kw):
                    self.items(canvas, group.items)
            elif group.opacity < 1.0:
                layer = Canvas(canvas.width, canvas.height)
                self.items(layer, group.items)
                composite_layer(canvas, layer, group.opacity)
            else:
                self.items(canvas, group.items)

    @contextmanager
    def clipped(self, canvas: Canvas, clip: ClipPath | None):
        """Everything drawn inside is clipped by ``clip``."""
        if clip is None:
            yield
            return
        if not self.can["clip"] or not self.can["layer"]:
            self.report.add("clipPath (clip-path)")
            yield
            return
        chain = _single_shape_chain(clip)
        if chain is not None:
            with canvas.saved():
                for shape in chain:
                    canvas.clip(shape.path, fill_rule=shape.fill_rule, antialias=shape.antialias,
                                tolerance=self.tolerance, transform=shape.transform)
                yield
            return
        with canvas.layer(mask=self.clip_canvas(clip), mask_mode="alpha"):
            yield

    def clip_canvas(self, clip: ClipPath) -> Canvas:
        """The coverage of a clip path, as the alpha of a canvas."""
        out = Canvas(self.width, self.height)
        with self.clipped(out, clip.clip):
            for shape in clip.shapes:
                with self.clipped(out, shape.clip):
                    out.fill(shape.path, "black", fill_rule=shape.fill_rule,
                             antialias=shape.antialias, tolerance=self.tolerance,
                             transform=shape.transform)
        return out

    def mask_canvas(self, mask) -> Canvas:
        out = Canvas(self.width, self.height)
        with self.clipped(out, mask.region):
            self.items(out, mask.items)
        return out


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


def play(canvas: Canvas, items, tolerance=None, report: Report | None = None) -> None:
    """Draw display list ``items`` on ``canvas``; what this Canvas cannot draw
    is added to ``report``."""
    report = report if report is not None else Report("SVG document")
    Player(canvas.width, canvas.height, tolerance, report).items(canvas, items)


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


__all__ = ["Player", "composite_layer", "play"]
