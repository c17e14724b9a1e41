"""The display list: what an SVG document draws, independent of a renderer.

Everything is in device pixels by the time it is here: each shape carries
its user-to-device ``transform`` (strokes are drawn in user space through
it, so a non-uniform scale makes them thicker one way), gradients carry
theirs, clip shapes theirs.  So the list can be lowered to bezraster.display
and drawn (play.py), compared with other renderers (bezraster.compare), or
inspected, with no state.

- ``SVGShape``: one path, filled then stroked (either may be None).  Paint
  order other than fill-then-stroke is two shapes.
- ``SVGGroup``: items composited as one layer with ``opacity``, ``blend``
  (W3C Compositing), ``clip`` and ``mask``; ``isolate`` asks for a layer
  even when none of them does.
- Paints are flat colours, (r, g, b, a) floats, or ``LinearGradientPaint``
  and ``RadialGradientPaint``, named after the Canvas paints
  (bezraster.paint) they become.
- ``ClipPath``: the union of its shapes (each with its fill rule and its own
  ``clip``), intersected with its own ``clip``.
- ``Mask``: items drawn into a mask layer, inside ``region`` (a clip), read
  by luminance or alpha.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

from ..path import Path

Matrix = tuple  # (a, b, c, d, e, f), SVG order


@dataclass(frozen=True)
class LinearGradientPaint:
    """t = 0 at ``start``, 1 at ``end`` in gradient coordinates, mapped to
    the shape's user space by ``transform``; ``stops``: ((offset, rgba), ...)."""
    start: tuple[float, float]
    end: tuple[float, float]
    stops: tuple
    spread: str = "pad"
    transform: Matrix | None = None


@dataclass(frozen=True)
class RadialGradientPaint:
    """SVG's two-point radial gradient, from the focal circle (t = 0) to
    the circle (t = 1)."""
    center: tuple[float, float]
    radius: float
    stops: tuple
    focal: tuple[float, float] | None = None
    focal_radius: float = 0.0
    spread: str = "pad"
    transform: Matrix | None = None


GRADIENTS = (LinearGradientPaint, RadialGradientPaint)


@dataclass(frozen=True)
class SVGShape:
    """One element's drawing: its outline in user space, the user-to-device
    ``transform``, and its paints (None: not painted).  ``stroke_style``
    holds the keyword arguments of Canvas.stroke (width in user units)."""
    path: Path
    transform: Matrix
    fill: object
    fill_rule: str
    stroke: object
    stroke_style: MappingProxyType
    non_scaling_stroke: bool
    antialias: bool
    element: str
    blend: str = "normal"


@dataclass(frozen=True)
class ClipShape:
    """One shape of a clip path, in device space by ``transform``."""
    path: Path
    transform: Matrix
    fill_rule: str
    antialias: bool = True
    clip: "ClipPath | None" = None


@dataclass(frozen=True)
class ClipPath:
    """The union of ``shapes``, intersected with ``clip``; no shapes: clips
    everything away."""
    shapes: tuple
    clip: "ClipPath | None" = None
    element: str = ""


@dataclass(frozen=True)
class Mask:
    """``items`` drawn into a layer clipped to ``region``; its luminance
    (``mode`` "luminance") or alpha ("alpha") multiplies what it masks."""
    items: tuple
    region: ClipPath
    mode: str = "luminance"
    element: str = ""


@dataclass(frozen=True)
class SVGGroup:
    """Items drawn into one layer composited with ``opacity`` and ``blend``,
    clipped by ``clip`` and masked by ``mask``."""
    opacity: float
    items: tuple
    blend: str = "normal"
    clip: ClipPath | None = None
    mask: Mask | None = None
    isolate: bool = False
    element: str = ""

    def is_plain(self) -> bool:
        """True when drawing the items directly gives the same picture."""
        return (self.opacity >= 1.0 and self.blend == "normal" and self.clip is None
                and self.mask is None and not self.isolate)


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
        opacities: (shape, opacity).  Clip and mask contents are not listed."""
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
