"""Drawing a display list on a Canvas: ``play``.

Everything is drawn with the Canvas paint API: gradients are
``bezraster.paint`` paints, blend modes ``blend=`` on a fill or stroke,
groups ``Canvas.layer`` (opacity, blend, a mask canvas read by luminance or
alpha), clips ``Canvas.clip`` inside ``Canvas.saved``.  A chain of clip
paths of one shape each is a sequence of ``Canvas.clip`` calls (each
intersects the last); a clip path of several shapes (their union) is an
alpha mask drawn from them, applied by a layer.  A group's clip is set
before its layer begins, so that the layer is clipped once, as it is
composited.
"""

from __future__ import annotations

from contextlib import ExitStack, contextmanager

from ..canvas import Canvas
from ..paint import LinearGradient, RadialGradient
from .display import GRADIENTS, ClipPath, LinearGradientPaint, SVGGroup
from .report import Report


class Player:
    """Draws display lists on canvases of one size (see the module docstring)."""

    def __init__(self, width: int, height: int, tolerance, report: Report):
        self.width, self.height = width, height
        self.tolerance = tolerance
        self.report = report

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
        common = dict(antialias=item.antialias, tolerance=self.tolerance, blend=item.blend)
        if item.fill is not None:
            canvas.fill(item.path, self.paint(item.fill), fill_rule=item.fill_rule,
                        transform=item.transform, **common)
        if item.stroke is not None:
            style = dict(item.stroke_style, **common)
            if item.non_scaling_stroke:  # the pen is in device pixels
                canvas.stroke(item.path.transformed(item.transform), self.paint(item.stroke),
                              **style)
            else:
                canvas.stroke(item.path, self.paint(item.stroke), transform=item.transform,
                              **style)

    @staticmethod
    def paint(paint):
        """The Canvas paint of a display list paint."""
        if not isinstance(paint, GRADIENTS):
            return paint
        if isinstance(paint, LinearGradientPaint):
            return LinearGradient(paint.start, paint.end, paint.stops, spread=paint.spread,
                                  transform=paint.transform)
        return RadialGradient(paint.center, paint.radius, paint.stops, focal=paint.focal,
                              focal_radius=paint.focal_radius, spread=paint.spread,
                              transform=paint.transform)

    # ------------------------------------------------------------ groups

    def group(self, canvas: Canvas, group: SVGGroup) -> None:
        if group.is_plain():
            self.items(canvas, group.items)
            return
        if group.clip is not None and _clips_everything(group.clip):
            return
        with ExitStack() as stack:
            stack.enter_context(self.clipped(canvas, group.clip))
            if group.opacity < 1.0 or group.blend != "normal" or group.mask is not None \
                    or group.isolate:
                mask = {} if group.mask is None else {"mask": self.mask_canvas(group.mask),
                                                      "mask_mode": group.mask.mode}
                stack.enter_context(canvas.layer(opacity=group.opacity, blend=group.blend,
                                                 **mask))
            self.items(canvas, group.items)

    @contextmanager
    def clipped(self, canvas: Canvas, clip: ClipPath | None):
        """Everything drawn inside is clipped by ``clip``."""
        if clip is None:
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
    """Draw display list ``items`` on ``canvas``; a shape the Canvas refuses
    (coordinates out of its range) is skipped and added to ``report``."""
    report = report if report is not None else Report("SVG document")
    Player(canvas.width, canvas.height, tolerance, report).items(canvas, items)


__all__ = ["Player", "play"]
