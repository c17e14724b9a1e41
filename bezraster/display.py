"""The display list: what a scene draws, renderer-neutral, and ``play`` onto a canvas.

A scene (scene.plan) becomes a ``Document`` of operations, and an SVG
document's tree is lowered to them (svg/play.py); ``play(canvas, ops)``
draws them with the Canvas methods, and the reference renderers of
``bezraster.compare`` (Skia, cairo, aggdraw) and the exact-area oracle draw
the same operations their own way.  Nothing here draws pixels itself.

- ``Fill``: a path in canvas pixels (or mapped to them by ``transform``),
  its paint (a colour or a bezraster.paint gradient), fill rule,
  anti-aliasing and blend mode.
- ``Stroke``: a path in its own coordinates, drawn through ``transform``
  (None: identity) so that the pen is mapped too, with a ``StrokeStyle``.
- ``Clip``: a path (in canvas pixels, or through ``transform``) that clips
  what its Layer draws.
- ``Layer``: operations drawn together; composited through a layer of their
  own (``needs_layer``: opacity, a blend mode, a mask or ``isolate``), or
  else drawn directly between ``Canvas.saved()`` and its end.
- ``StrokeStyle``: the pen (string names, user units), checked once when
  made, with the defaults of bezraster/stroke_defaults.py (``DEFAULT_STROKE``).

Every operation carries ``where``, the place of its source (a scene's
"shapes[3]"), for error messages.
"""

from __future__ import annotations

from dataclasses import InitVar, dataclass, field

from . import stroke_defaults as pen


_DEFAULTS = (pen.WIDTH, pen.JOIN, pen.CAP, pen.MITER_LIMIT, pen.DASH, pen.DASH_OFFSET)


@dataclass(frozen=True)
class StrokeStyle:
    """A pen: width and dashes in user units, SVG's joins, caps and miter limit.

    Checked when made (ValueError or TypeError naming the field).  ``dash``
    is kept as given (an odd list is repeated to an even one when drawn, as
    SVG says: ``dash_pattern``); an empty one means a solid line.
    """
    width: float = pen.WIDTH
    join: str = pen.JOIN
    cap: str = pen.CAP
    miter_limit: float = pen.MITER_LIMIT
    dash: tuple[float, ...] | None = pen.DASH
    dash_offset: float = pen.DASH_OFFSET
    where: InitVar[str] = "StrokeStyle"  # who made it, for the messages (not a field)

    def __post_init__(self, where):
        dash = None if self.dash is None or len(self.dash) == 0 else tuple(self.dash)
        object.__setattr__(self, "dash", dash)
        fields = (self.width, self.join, self.cap, self.miter_limit, dash, self.dash_offset)
        if all(type(v) is type(d) and v == d for v, d in zip(fields, _DEFAULTS)):
            return  # known good, and importing display.py loads no kernels
        from .stroke import stroke_style  # the stroker's checks (imports the kernels)
        stroke_style(self.width, self.join, self.cap, self.miter_limit, dash, self.dash_offset,
                     where=where)

    def keywords(self) -> dict:
        """The keyword arguments of Canvas.stroke for this pen."""
        return {"width": self.width, "join": self.join, "cap": self.cap,
                "miter_limit": self.miter_limit,
                "dash": None if self.dash is None else list(self.dash),
                "dash_offset": self.dash_offset}

    def dash_pattern(self) -> tuple[float, ...]:
        """The dash lengths of even count (an odd list twice), () when solid."""
        if self.dash is None:
            return ()
        return self.dash * 2 if len(self.dash) % 2 else self.dash


#: The pen of Canvas.stroke, Path.stroked, scenes and SVG when nothing is said.
DEFAULT_STROKE = StrokeStyle()


@dataclass(frozen=True)
class Fill:
    """A fill of a path in canvas pixels (or mapped to them by ``transform``)."""
    path: object
    paint: object
    fill_rule: str = "nonzero"
    antialias: bool = True
    blend: str = "normal"
    where: str = ""
    transform: tuple | None = None


@dataclass(frozen=True)
class Stroke:
    """A stroke of a path in its own coordinates, drawn through ``transform``."""
    path: object
    paint: object
    style: StrokeStyle = DEFAULT_STROKE
    transform: tuple | None = None
    antialias: bool = True
    blend: str = "normal"
    where: str = ""


@dataclass(frozen=True)
class Clip:
    """A clip path in canvas pixels (or mapped to them by ``transform``)."""
    path: object
    fill_rule: str = "nonzero"
    antialias: bool = True
    transform: tuple | None = None


@dataclass(frozen=True)
class Mask:
    """Operations drawn into a mask canvas, read by ``mode`` ("luminance" or "alpha")."""
    ops: tuple
    mode: str = "luminance"


@dataclass(frozen=True)
class Layer:
    """Operations drawn together, clipped by ``clip``, composited with ``opacity``,
    ``blend`` and ``mask``."""
    ops: tuple
    opacity: float = 1.0
    blend: str = "normal"
    clip: Clip | None = None
    mask: Mask | None = None
    isolate: bool = False
    where: str = ""

    @property
    def needs_layer(self) -> bool:
        """Whether it must be composited as a layer (else drawn directly)."""
        return (self.opacity < 1.0 or self.blend != "normal" or self.isolate
                or self.mask is not None)


@dataclass
class Document:
    """A checked drawing: canvas size, background (None: transparent), operations."""
    width: int
    height: int
    background: object
    ops: list = field(default_factory=list)
    source: str | None = None

    def fill_only(self) -> bool:
        """True when every operation is a Fill, or a plain Layer of them."""
        return _fill_only(self.ops)


def _fill_only(ops) -> bool:
    return all((isinstance(op, Fill) and op.transform is None)
               or (isinstance(op, Layer) and op.clip is None and op.mask is None
                   and _fill_only(op.ops))
               for op in ops)


def _extra(op) -> dict:
    """Keywords only a non-default value sends (a plain fill's call stays plain)."""
    extra = {} if op.blend == "normal" else {"blend": op.blend}
    if not op.antialias:
        extra["antialias"] = False
    if isinstance(op, Fill) and op.transform is not None:
        extra["transform"] = op.transform
    return extra


def play(canvas, ops, tolerance: float | None = None, refuse=None) -> None:
    """Draw ``ops`` with ``canvas``'s fill, stroke, clip, saved and layer methods.

    ``refuse(where, error)``, when given, turns a ValueError of the canvas in a
    Fill or Stroke into the exception to raise (a scene names the shape), or
    returns None to skip that operation (an SVG document reports it and goes
    on); without it the error propagates.  Runs of flat-colour fills are
    drawn with one ``Canvas.fill_many`` (bezraster/fills.py: the same pixels).
    """
    ops = list(ops)
    # A bezraster Canvas draws runs of fills at once (fills.play_run); any
    # other canvas-like target (the reference adapters) draws one at a time.
    play_fills = getattr(canvas, "_play_fills", None)
    if play_fills is None:
        for op in ops:
            _play_op(canvas, op, tolerance, refuse)
        return
    i = 0
    while i < len(ops):
        j = i
        while j < len(ops) and _plain_fill(ops[j]) and ops[j].antialias == ops[i].antialias:
            j += 1
        if j - i > 1:
            play_fills(ops[i:j], tolerance, lambda op: _play_op(canvas, op, tolerance, refuse))
            i = j
        else:
            _play_op(canvas, ops[i], tolerance, refuse)
            i += 1


def _plain_fill(op) -> bool:
    """A fill that Canvas.fill_many draws in one call with its neighbours."""
    return isinstance(op, Fill) and op.blend == "normal" and type(op.paint) in (str, tuple)


def _play_op(canvas, op, tolerance, refuse) -> None:
    try:
        if isinstance(op, Fill):
            canvas.fill(op.path, op.paint, fill_rule=op.fill_rule, tolerance=tolerance,
                        **_extra(op))
        elif isinstance(op, Stroke):
            canvas.stroke(op.path, op.paint, **op.style.keywords(), tolerance=tolerance,
                          transform=op.transform, **_extra(op))
        elif isinstance(op, Layer):
            _play_layer(canvas, op, tolerance, refuse)
        else:
            raise TypeError(f"display.play: not an operation: {op!r}")
    except ValueError as exc:
        if refuse is None or not isinstance(op, (Fill, Stroke)):
            raise
        error = refuse(op.where, exc)
        if error is not None:
            raise error from exc


def _play_layer(canvas, layer: Layer, tolerance, refuse) -> None:
    mask = None
    if layer.mask is not None:
        mask = type(canvas)(canvas.width, canvas.height)
        play(mask, layer.mask.ops, tolerance, refuse)
    if layer.needs_layer:
        scope = canvas.layer(layer.opacity, layer.blend, mask,
                             layer.mask.mode if layer.mask else "luminance")
    else:
        scope = canvas.saved()
    with scope:
        if layer.clip is not None:
            clip = layer.clip
            extra = {} if clip.transform is None else {"transform": clip.transform}
            try:
                canvas.clip(clip.path, fill_rule=clip.fill_rule, antialias=clip.antialias,
                            tolerance=tolerance, **extra)
            except ValueError as exc:
                if refuse is None:
                    raise
                error = refuse(f"{layer.where}.clip", exc)
                if error is not None:
                    raise error from exc
                return  # a clip is never dropped alone (what it hides would show): skip it all
        play(canvas, layer.ops, tolerance, refuse)
