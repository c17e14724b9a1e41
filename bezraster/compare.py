"""Compare bezraster's image of a scene or SVG with reference renderers.

``compare(source)`` renders one input (a JSON scene or an SVG document) with
bezraster and with every reference renderer that is installed, measures the
differences, and ``sheet`` draws one figure per reference: the images side by
side, a heat map of the difference with its color scale, and a table of
metrics and render times.  The command line is ``bezraster compare``
(compare_cli.py).

What each reference draws:

* skia-python (always; the ``compare`` extra): a scene's shapes as bezraster
  parsed them (``scene.plan``), converted to skia.Path (bench.skia_path) and
  drawn with Skia's paints; an SVG document through Skia's own SVG renderer
  (skia.SVGDOM), which parses it independently.
* cairo (cairocffi or pycairo) and aggdraw, when importable: the same drawing
  operations as bezraster (for SVG, bezraster's parse of the document).
  aggdraw cannot do everything: it has no even-odd rule, and its pens have
  fixed joins and caps and no dashes; what it cannot draw is named in the
  sheet's notes (``Rendering.notes``).
* the exact-area oracle (``oracle=True``, fill-only inputs): the true area of
  every shape in every pixel (bezraster.testing.oracle, which needs shapely),
  composited in floating point: which renderer is closer to the truth.

Metrics compare premultiplied RGBA8 (what blending uses; straight color is
meaningless where alpha is small), in 1/255 units.  Per pixel, the
difference is its largest channel difference.  ``max`` and ``mean`` are over
pixels, ``over_8`` is the fraction of pixels whose difference exceeds 8,
``psnr`` is 10 log10(255^2 / MSE) over all channels (inf when identical).
Times are medians of ``repeats`` warm runs from parsed input to pixels (for
SVG through Skia: parse and render, as SVGDOM has no other entry point).
"""

from __future__ import annotations

import importlib.util
import json
import math
import os
import statistics
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from .canvas import Canvas
from .color import parse_color
from .path import CLOSE, CUBIC, LINE, MOVE, QUAD, Path

#: Pixels whose difference exceeds this count in ``over_8``.
OVER = 8


# ------------------------------------------------------------------ inputs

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


# ------------------------------------------------------------------ drawing operations

@dataclass
class Fill:
    """A fill of a device-space path."""
    path: Path
    color: tuple
    fill_rule: str = "nonzero"
    antialias: bool = True


@dataclass
class Stroke:
    """A stroke of a user-space path; ``style`` holds Canvas.stroke's keywords
    (width, join, cap, miter_limit, dash, dash_offset); ``transform`` maps
    path and pen to device pixels (None: identity)."""
    path: Path
    color: tuple
    style: dict
    transform: tuple | None = None
    antialias: bool = True


@dataclass
class Layer:
    """Operations drawn into a transparent layer composited with ``opacity``."""
    opacity: float
    ops: list


@dataclass
class Drawing:
    """What an input draws, as renderer-neutral operations."""
    width: int
    height: int
    background: tuple | None
    ops: list
    prepare: object = None   # bezraster's own fast path: a callable returning a Canvas
    kind: str = "scene"

    def fill_only(self) -> bool:
        return all(isinstance(op, Fill) or (isinstance(op, Layer) and
                                            Drawing(0, 0, None, op.ops).fill_only())
                   for op in self.ops)


def drawing(source: Source, scale: float | None = None, tolerance: float | None = None) -> Drawing:
    """The input as operations (scenes through scene.plan, SVG through svg.parse_svg)."""
    if source.kind == "scene":
        from .scene import paint, plan
        planned = plan(source.data, scale=scale)
        ops = [_scene_op(call) for call in planned.calls]
        background = None if planned.background is None else parse_color(planned.background)

        def prepare():
            canvas = Canvas(planned.width, planned.height, planned.background)
            return paint(canvas, planned, tolerance)
        return Drawing(planned.width, planned.height, background, ops, prepare)
    from .svg import SVGGroup, parse_svg, render_svg
    doc = parse_svg(source.data, scale=scale)

    def convert(items):
        out = []
        for item in items:
            if isinstance(item, SVGGroup):
                out.append(Layer(item.opacity, convert(item.items)))
                continue
            if item.fill is not None:
                out.append(Fill(item.path.transformed(item.transform), item.fill,
                                item.fill_rule, item.antialias))
            if item.stroke is not None:
                if item.non_scaling_stroke:
                    out.append(Stroke(item.path.transformed(item.transform), item.stroke,
                                      dict(item.stroke_style), None, item.antialias))
                else:
                    out.append(Stroke(item.path, item.stroke, dict(item.stroke_style),
                                      item.transform, item.antialias))
        return out

    def prepare():  # document to pixels, as skia.SVGDOM is timed
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return render_svg(source.data, scale=scale, tolerance=tolerance)
    return Drawing(doc.width, doc.height, None, convert(doc.items), prepare, "svg")


def _scene_op(call):
    if call.method == "group":
        options = call.options
        if options["clip"] is not None or options["mask"] is not None \
                or options["blend"] != "normal":
            raise ValueError(f"{call.where}: compare's reference renderers draw groups with "
                             "opacity only (no clip, mask or blend mode yet)")
        return Layer(options["opacity"], [_scene_op(child) for child in call.children])
    if not isinstance(call.color, (str, tuple, list)) or "blend" in call.options:
        raise ValueError(f"{call.where}: compare's reference renderers draw flat colours "
                         "with normal blending only (no gradients or blend modes yet)")
    color = parse_color(call.color)
    options = dict(call.options)
    if call.method == "fill":
        return Fill(call.path, color, options.get("fill_rule", "nonzero"),
                    options.get("antialias", True))
    transform = options.pop("transform", None)
    antialias = options.pop("antialias", True)
    return Stroke(call.path, color, options, transform, antialias)


# ------------------------------------------------------------------ renderers

@dataclass
class Rendering:
    """One renderer's image (straight RGBA8, (H, W, 4)) and how long it took."""
    renderer: str
    image: np.ndarray
    seconds: float | None = None
    runs: int = 0
    notes: list = field(default_factory=list)
    timed: str = "drawing"   # what the time covers: "drawing" or "parse + render"


def _timed(render, repeats: int):
    """(last result, median seconds) of ``repeats`` runs after one warm-up run
    (numba loads or compiles kernels on first use)."""
    result = render()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = render()
        times.append(time.perf_counter() - t0)
    return result, (statistics.median(times) if times else None)


def render_bezraster(d: Drawing, repeats: int = 5) -> Rendering:
    canvas, seconds = _timed(d.prepare, repeats)
    return Rendering("bezraster", canvas.to_array(), seconds, repeats,
                     timed="parse + render" if d.kind == "svg" else "drawing")


def available_references() -> list[str]:
    """The reference renderers importable here, skia first."""
    names = []
    if importlib.util.find_spec("skia") is not None:
        names.append("skia")
    if _cairo() is not None:
        names.append("cairo")
    if importlib.util.find_spec("aggdraw") is not None:
        names.append("aggdraw")
    return names


def render_reference(name: str, source: Source, d: Drawing, scale: float | None = None,
                     repeats: int = 5) -> Rendering:
    """One reference renderer's image of the input (see the module docstring)."""
    notes: list[str] = []
    if name == "skia" and source.kind == "svg":
        render = lambda: skia_svg(source.data, scale=scale)  # noqa: E731
        notes.append("SVG drawn by skia.SVGDOM from the document itself")
    elif name == "skia":
        render = skia_drawing(d)
    elif name == "cairo":
        render = cairo_drawing(d)
    elif name == "aggdraw":
        render = aggdraw_drawing(d, notes)
    else:
        raise ValueError(f"unknown reference renderer {name!r} (known: skia, cairo, aggdraw)")
    image, seconds = _timed(render, repeats)
    timed = "parse + render" if name == "skia" and source.kind == "svg" else "drawing"
    return Rendering(name, image, seconds, repeats, notes, timed)


def _cairo():
    for module in ("cairocffi", "cairo"):
        if importlib.util.find_spec(module) is not None:
            return module
    return None


# ------------------------------------------------------------------ skia

def skia_svg(data: bytes, width: int | None = None, height: int | None = None,
             scale: float | None = None) -> np.ndarray:
    """An SVG document drawn by skia.SVGDOM, framed as ``render_svg(data,
    width, height, scale=scale)`` frames it: the canvas size and viewport
    come from bezraster.svg's reading of the document's width, height and
    viewBox; Skia gets the document's own size as its container and a scale
    to the viewport, and does everything else itself."""
    import skia
    from .svg import parse_svg
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        doc = parse_svg(data, width, height, scale=scale, warn=False)
    dom = skia.SVGDOM.MakeFromStream(skia.MemoryStream(data))
    if dom is None:
        raise ValueError("skia.SVGDOM could not read the document")
    (iw, ih), (vw, vh) = doc.intrinsic_size, doc.viewport_size
    surface = skia.Surface(doc.width, doc.height)
    canvas = surface.getCanvas()
    canvas.clear(skia.Color4f(0, 0, 0, 0))
    if iw > 0 and ih > 0:
        dom.setContainerSize(skia.Size(iw, ih))
        canvas.scale(vw / iw, vh / ih)
        dom.render(canvas)
    return _skia_pixels(surface)


def _skia_pixels(surface) -> np.ndarray:
    import skia
    image = surface.makeImageSnapshot()
    return np.ascontiguousarray(image.toarray(colorType=skia.ColorType.kRGBA_8888_ColorType,
                                              alphaType=skia.AlphaType.kUnpremul_AlphaType))


def skia_drawing(d: Drawing):
    """A function drawing ``d`` with Skia (paths and paints built once)."""
    import skia
    from .bench import skia_path
    joins = {"miter": skia.Paint.kMiter_Join, "round": skia.Paint.kRound_Join,
             "bevel": skia.Paint.kBevel_Join}
    caps = {"butt": skia.Paint.kButt_Cap, "round": skia.Paint.kRound_Cap,
            "square": skia.Paint.kSquare_Cap}

    def build(ops):
        out = []
        for op in ops:
            if isinstance(op, Layer):
                out.append(("layer", round(op.opacity * 255), build(op.ops)))
                continue
            paint = skia.Paint(AntiAlias=op.antialias, Color4f=skia.Color4f(*op.color))
            if isinstance(op, Fill):
                out.append(("draw", None, skia_path(op.path.verbs, op.path.points, op.fill_rule),
                            paint))
                continue
            s = op.style
            paint.setStyle(skia.Paint.kStroke_Style)
            paint.setStrokeWidth(float(s.get("width", 1.0)))
            paint.setStrokeJoin(joins[s.get("join", "miter")])
            paint.setStrokeCap(caps[s.get("cap", "butt")])
            paint.setStrokeMiter(float(s.get("miter_limit", 4.0)))
            if s.get("dash"):
                dash = [float(v) for v in s["dash"]]
                paint.setPathEffect(skia.DashPathEffect.Make(
                    dash * 2 if len(dash) % 2 else dash, float(s.get("dash_offset", 0.0))))
            matrix = None
            if op.transform is not None:
                a, b, c, dd, e, f = op.transform
                matrix = skia.Matrix.MakeAll(a, c, e, b, dd, f, 0, 0, 1)
            out.append(("draw", matrix, skia_path(op.path.verbs, op.path.points), paint))
        return out

    built = build(d.ops)

    def play(canvas, items):
        for kind, a, b, *rest in items:
            if kind == "layer":
                canvas.saveLayerAlpha(None, a)
                play(canvas, b)
                canvas.restore()
            elif a is not None:
                canvas.save()
                canvas.concat(a)
                canvas.drawPath(b, rest[0])
                canvas.restore()
            else:
                canvas.drawPath(b, rest[0])

    def render():
        surface = skia.Surface(d.width, d.height)
        canvas = surface.getCanvas()
        canvas.clear(skia.Color4f(*(d.background or (0, 0, 0, 0))))
        play(canvas, built)
        return _skia_pixels(surface)
    return render


# ------------------------------------------------------------------ cairo and aggdraw

def _segments(path: Path):
    """(verb, points) per segment with quadratics raised to cubics (cairo and
    aggdraw have no quadratics); higher degrees refused."""
    pts = path.points
    i, last, start = 0, None, None
    for verb in path.verbs.tolist():
        if verb == MOVE:
            last = start = pts[i]
            yield MOVE, [pts[i]]
            i += 1
        elif verb == LINE:
            last = pts[i]
            yield LINE, [pts[i]]
            i += 1
        elif verb == QUAD:
            c, e = pts[i], pts[i + 1]
            yield CUBIC, [last + 2 / 3 * (c - last), e + 2 / 3 * (c - e), e]
            last, i = e, i + 2
        elif verb == CUBIC:
            last = pts[i + 2]
            yield CUBIC, [pts[i], pts[i + 1], pts[i + 2]]
            i += 3
        elif verb == CLOSE:
            last = start
            yield CLOSE, []
        else:
            raise ValueError(f"this reference renderer has no Bezier of degree {verb}")


def cairo_drawing(d: Drawing):
    """A function drawing ``d`` with cairo (cairocffi, else pycairo)."""
    cairo = importlib.import_module(_cairo() or "cairocffi")
    joins = {"miter": cairo.LINE_JOIN_MITER, "round": cairo.LINE_JOIN_ROUND,
             "bevel": cairo.LINE_JOIN_BEVEL}
    caps = {"butt": cairo.LINE_CAP_BUTT, "round": cairo.LINE_CAP_ROUND,
            "square": cairo.LINE_CAP_SQUARE}

    def trace(ctx, path):
        ctx.new_path()
        for verb, p in _segments(path):
            if verb == MOVE:
                ctx.move_to(*p[0])
            elif verb == LINE:
                ctx.line_to(*p[0])
            elif verb == CUBIC:
                ctx.curve_to(*p[0], *p[1], *p[2])
            else:
                ctx.close_path()

    def play(ctx, ops):
        for op in ops:
            if isinstance(op, Layer):
                ctx.push_group()
                play(ctx, op.ops)
                ctx.pop_group_to_source()
                ctx.paint_with_alpha(op.opacity)
                continue
            ctx.set_antialias(cairo.ANTIALIAS_GRAY if op.antialias else cairo.ANTIALIAS_NONE)
            ctx.set_source_rgba(*op.color)
            if isinstance(op, Fill):
                trace(ctx, op.path)
                ctx.set_fill_rule(cairo.FILL_RULE_EVEN_ODD if op.fill_rule == "evenodd"
                                  else cairo.FILL_RULE_WINDING)
                ctx.fill()
                continue
            s = op.style
            ctx.save()
            if op.transform is not None:
                ctx.transform(cairo.Matrix(*op.transform))
            trace(ctx, op.path)
            ctx.set_line_width(float(s.get("width", 1.0)))
            ctx.set_line_join(joins[s.get("join", "miter")])
            ctx.set_line_cap(caps[s.get("cap", "butt")])
            ctx.set_miter_limit(float(s.get("miter_limit", 4.0)))
            ctx.set_dash([float(v) for v in s.get("dash") or []], float(s.get("dash_offset", 0.0)))
            ctx.stroke()
            ctx.restore()

    def render():
        surface = cairo.ImageSurface(cairo.FORMAT_ARGB32, d.width, d.height)
        ctx = cairo.Context(surface)
        if d.background is not None:
            ctx.set_source_rgba(*d.background)
            ctx.paint()
        play(ctx, d.ops)
        surface.flush()
        stride = surface.get_stride()
        bgra = np.frombuffer(surface.get_data(), np.uint8).reshape(d.height, stride)
        bgra = bgra[:, :4 * d.width].reshape(d.height, d.width, 4)  # little-endian ARGB32
        return unpremultiply(bgra[..., [2, 1, 0, 3]])
    return render


def aggdraw_drawing(d: Drawing, notes: list):
    """A function drawing ``d`` with aggdraw; what aggdraw cannot draw as asked
    is appended to ``notes`` (it is drawn the nearest way aggdraw can)."""
    import aggdraw
    from PIL import Image

    def note(text):
        if text not in notes:
            notes.append(text)

    def agg_path(path):
        p = aggdraw.Path()
        for verb, pts in _segments(path):
            if verb == MOVE:
                p.moveto(*pts[0])
            elif verb == LINE:
                p.lineto(*pts[0])
            elif verb == CUBIC:
                p.curveto(*pts[0], *pts[1], *pts[2])
            else:
                p.close()
        return p

    def rgba8(color):
        return tuple(int(round(c * 255)) for c in color)

    def play(image, ops):
        draw = aggdraw.Draw(image)
        for op in ops:
            if isinstance(op, Layer):
                draw.flush()
                layer = Image.new("RGBA", image.size, (0, 0, 0, 0))
                play(layer, op.ops)
                alpha = layer.getchannel("A").point(lambda v: round(v * op.opacity))
                layer.putalpha(alpha)
                image.alpha_composite(layer)
                draw = aggdraw.Draw(image)
                continue
            r, g, b, a = rgba8(op.color)
            if not op.antialias:
                note("aliased shapes drawn anti-aliased")
            if isinstance(op, Fill):
                if op.fill_rule == "evenodd":
                    note("even-odd fills drawn nonzero (aggdraw has no fill rule)")
                draw.path(agg_path(op.path), None, aggdraw.Brush((r, g, b), a))
                continue
            s, m = op.style, op.transform or (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
            stretch = math.sqrt(abs(m[0] * m[3] - m[1] * m[2]))
            if not (math.isclose(abs(m[0]), abs(m[3])) and math.isclose(m[1], -m[2])
                    or math.isclose(m[1], m[2]) and math.isclose(m[0], -m[3])):
                note("non-uniformly transformed pens drawn round (aggdraw pens are circular)")
            if s.get("join", "miter") != "miter" or s.get("cap", "butt") != "butt":
                note("joins and caps drawn with aggdraw's fixed ones")
            if s.get("dash"):
                note("dashed strokes drawn solid (aggdraw has no dashes)")
            pen = aggdraw.Pen((r, g, b), float(s.get("width", 1.0)) * stretch, a)
            draw.path(agg_path(op.path.transformed(m)), pen, None)
        draw.flush()

    def render():
        image = Image.new("RGBA", (d.width, d.height),
                          rgba8(d.background) if d.background else (0, 0, 0, 0))
        if d.background is None or d.background[3] < 1:
            note("blending on transparency is aggdraw's own (not premultiplied source-over)")
        play(image, d.ops)
        return np.asarray(image).copy()
    return render


def unpremultiply(premul: np.ndarray) -> np.ndarray:
    """Premultiplied RGBA8 to straight RGBA8, rounded (as Canvas.to_array)."""
    out = premul.copy()
    a = premul[..., 3:4].astype(np.uint32)
    partial = (a[..., 0] > 0) & (a[..., 0] < 255)
    c = premul[..., :3].astype(np.uint32)
    out[..., :3] = np.where(partial[..., None],
                            np.minimum((c * 255 + a // 2) // np.maximum(a, 1), 255), c)
    out[a[..., 0] == 0] = 0
    return out.astype(np.uint8)


# ------------------------------------------------------------------ the oracle

class OracleUnavailable(Exception):
    """--oracle cannot run here (the message says why)."""


def load_oracle():
    """bezraster.testing.oracle (exact area coverage by shapely)."""
    if importlib.util.find_spec("shapely") is None:
        raise OracleUnavailable("the exact-area oracle needs shapely: "
                                "pip install 'bezraster[compare]' (or pip install shapely)")
    from .testing import oracle
    return oracle


def render_oracle(d: Drawing) -> Rendering:
    """The exact-area image of a fill-only drawing, composited in floating point."""
    if not d.fill_only():
        raise OracleUnavailable("the oracle draws fills only, and this input has strokes")
    oracle = load_oracle()
    t0 = time.perf_counter()
    out = np.zeros((d.height, d.width, 4))
    if d.background is not None:
        out[:] = _premul_float(d.background)
    out = _oracle_ops(oracle, d, d.ops, out)
    image = straight_rgba8(out * 255.0)
    notes = ["exact area of every shape in every pixel (bezraster.testing.oracle, shapely), "
             "composited in floating point"]
    return Rendering("exact", image, time.perf_counter() - t0, 1, notes, "exact area")


def _oracle_ops(oracle, d: Drawing, ops, out: np.ndarray) -> np.ndarray:
    for op in ops:
        if isinstance(op, Layer):
            layer = _oracle_ops(oracle, d, op.ops, np.zeros_like(out)) * op.opacity
            out = layer + out * (1.0 - layer[..., 3:4])
            continue
        case = oracle.Case("", op.path.verbs, op.path.points, d.width, d.height, op.fill_rule)
        cov = oracle.truth(case).exact[..., None]
        src = _premul_float(op.color)
        out = src * cov + out * (1.0 - src[3] * cov)
    return out


def _premul_float(color) -> np.ndarray:
    r, g, b, a = color
    return np.array([r * a, g * a, b * a, a])


def straight_rgba8(premul: np.ndarray) -> np.ndarray:
    """Premultiplied RGBA floats in 0..255 to straight RGBA8 (rounded)."""
    alpha = premul[..., 3:]
    color = np.where(alpha > 0, premul[..., :3] * 255.0 / np.maximum(alpha, 1e-12), 0.0)
    return np.clip(np.rint(np.concatenate([color, alpha], axis=-1)), 0, 255).astype(np.uint8)


# ------------------------------------------------------------------ metrics

def premultiplied(rgba: np.ndarray) -> np.ndarray:
    """Straight RGBA8 to premultiplied int 0..255, round(c a / 255) (undoes the
    rounding of Canvas.to_array and of Skia's unpremultiply exactly)."""
    rgba = rgba.astype(np.int64)
    alpha = rgba[..., 3:]
    return np.concatenate([(rgba[..., :3] * alpha + 127) // 255, alpha], axis=-1)


def difference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per pixel, the largest premultiplied channel difference, (H, W) int."""
    if a.shape != b.shape:
        raise ValueError(f"image shapes differ: {a.shape} and {b.shape}")
    return np.abs(premultiplied(a) - premultiplied(b)).max(axis=-1)


def metrics(a: np.ndarray, b: np.ndarray) -> dict:
    """max, mean, psnr and over_8 of two straight RGBA8 images (module docstring)."""
    diff = difference(a, b)
    mse = float(np.mean((premultiplied(a) - premultiplied(b)).astype(np.float64) ** 2))
    return {"max": int(diff.max()), "mean": float(diff.mean()),
            "psnr": math.inf if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse),
            "over_8": float((diff > OVER).mean())}


# ------------------------------------------------------------------ comparing

@dataclass
class Comparison:
    """Everything ``compare`` found: the renderings by name (bezraster first,
    then the references, then "exact" with the oracle) and the metrics of
    each pair that a sheet shows."""
    source: str
    kind: str
    width: int
    height: int
    renderings: dict
    pairs: dict      # (name, name) -> metrics()

    def references(self) -> list[str]:
        return [n for n in self.renderings if n not in ("bezraster", "exact")]

    def to_json(self) -> dict:
        return {"input": self.source, "kind": self.kind, "width": self.width,
                "height": self.height,
                "renderers": {n: {"seconds": r.seconds, "timed": r.timed, "runs": r.runs,
                                  "notes": r.notes}
                              for n, r in self.renderings.items()},
                "comparisons": [{"a": a, "b": b, **{k: (None if v == math.inf else v)
                                                   for k, v in m.items()}}
                                for (a, b), m in self.pairs.items()]}


def compare(filename, scale: float | None = None, tolerance: float | None = None,
            references: list[str] | None = None, oracle: bool = False,
            repeats: int = 5) -> Comparison:
    """Render ``filename`` with bezraster and the references (default: every
    installed one), with the oracle if asked, and measure each pair."""
    source = load_source(filename)
    if oracle:
        load_oracle()  # refuse early, before any rendering
    d = drawing(source, scale, tolerance)
    if oracle and not d.fill_only():
        raise OracleUnavailable("--oracle is for fill-only inputs (the exact-area oracle "
                                "has no strokes), and this input has strokes")
    names = available_references() if references is None else references
    if not names:
        raise OracleUnavailable("no reference renderer is installed: pip install skia-python")
    renderings = {"bezraster": render_bezraster(d, repeats)}
    for name in names:
        renderings[name] = render_reference(name, source, d, scale, repeats)
    if oracle:
        renderings["exact"] = render_oracle(d)
    pairs = {}
    for name in names:
        pairs[("bezraster", name)] = metrics(renderings["bezraster"].image, renderings[name].image)
    if oracle:
        for name in ["bezraster", *names]:
            pairs[(name, "exact")] = metrics(renderings[name].image, renderings["exact"].image)
    return Comparison(source.name, source.kind, d.width, d.height, renderings, pairs)


# ------------------------------------------------------------------ the sheet

#: Heat map colors (inferno, sampled at 9 stops) over log2(1 + diff) / 8:
#: every doubling of the difference is one equal step, 0 is black.
HEAT_STOPS = np.array([[0, 0, 0], [31, 12, 72], [85, 15, 109], [136, 34, 106], [186, 54, 85],
                       [227, 89, 51], [249, 140, 10], [249, 201, 50], [252, 255, 164]], float)
HEAT_TICKS = (0, 1, 2, 4, 8, 16, 32, 64, 128, 255)
INK, GREY, RULE = (0.1, 0.1, 0.12, 1.0), (0.38, 0.38, 0.42, 1.0), (0.82, 0.82, 0.85, 1.0)


def heat_colors(diff: np.ndarray) -> np.ndarray:
    """Differences (0..255) to RGB8 on the HEAT_STOPS scale."""
    t = np.log2(1.0 + np.clip(diff, 0, 255)) / 8.0 * (len(HEAT_STOPS) - 1)
    return np.stack([np.interp(t, np.arange(len(HEAT_STOPS)), HEAT_STOPS[:, c])
                     for c in range(3)], axis=-1).round().astype(np.uint8)


def on_checkerboard(rgba: np.ndarray, cell: int) -> np.ndarray:
    """Straight RGBA8 over a light checkerboard (transparency stays visible), RGB8."""
    h, w, _ = rgba.shape
    yy, xx = np.mgrid[0:h, 0:w]
    board = np.where((((yy // cell) + (xx // cell)) % 2)[..., None] == 0, 236.0, 206.0)
    a = rgba[..., 3:] / 255.0
    return (rgba[..., :3] * a + board * (1 - a)).round().astype(np.uint8)


class _Sheet:
    """A white bezraster Canvas with helpers to paste images and set text."""

    def __init__(self, width: int, height: int):
        self.canvas = Canvas(width, height, background="#ffffff")

    def text(self, s: str, x: float, y: float, size: float = 13, color=INK,
             anchor: str = "start") -> float:
        from .text import measure_text, text_path
        self.canvas.fill(text_path(s, size, x, y, anchor=anchor), color)
        return measure_text(s, size).advance

    def rect(self, x, y, w, h, color) -> None:
        self.canvas.fill(Path.rect(x, y, w, h), color)

    def frame(self, x, y, w, h) -> None:
        self.canvas.stroke(Path.rect(x - 0.5, y - 0.5, w + 1, h + 1), RULE, width=1.0)

    def paste(self, rgb: np.ndarray, x: int, y: int) -> None:
        h, w, _ = rgb.shape
        view = self.canvas.to_premultiplied()
        view[y:y + h, x:x + w, :3] = rgb
        view[y:y + h, x:x + w, 3] = 255


def _enlarge(rgb: np.ndarray, k: int) -> np.ndarray:
    return rgb.repeat(k, axis=0).repeat(k, axis=1) if k > 1 else rgb


def _ms(seconds) -> str:
    if seconds is None:
        return "-"
    return f"{seconds * 1e3:.3g} ms" if seconds < 10 else f"{seconds:.1f} s"


def _version(name: str) -> str:
    try:
        if name == "skia":
            import skia
            return f"skia-python {skia.__version__}"
        if name == "cairo":
            cairo = importlib.import_module(_cairo())
            return f"cairo {cairo.cairo_version_string()}"
        if name == "aggdraw":
            import aggdraw
            return f"aggdraw {aggdraw.VERSION}"
        if name == "bezraster":
            from . import __version__
            return f"bezraster {__version__}"
    except Exception:  # a version string is decoration, never a failure
        pass
    return name


def sheet(c: Comparison, reference: str) -> Canvas:
    """The comparison figure of bezraster against one reference (module docstring)."""
    r = c.renderings
    exact = "exact" in r
    w, h = c.width, c.height
    k = max(1, min(8, 400 // max(w, h)))
    pw, ph = w * k, h * k
    images = [("bezraster", r["bezraster"].image), (reference, r[reference].image)]
    heats = [(f"|bezraster \u2212 {reference}|", difference(r["bezraster"].image,
                                                           r[reference].image))]
    if exact:
        images.append(("exact (oracle)", r["exact"].image))
        heats += [("|bezraster \u2212 exact|", difference(r["bezraster"].image, r["exact"].image)),
                  (f"|{reference} \u2212 exact|", difference(r[reference].image, r["exact"].image))]
    columns = 3
    rows = [images + heats[:1]] if not exact else [images, heats]
    gap, margin, label = 24, 28, 40
    notes = [n for name in r for n in r[name].notes if name == reference]
    table_rows = 1 + (3 if exact else 1)
    sheet_w = max(2 * margin + columns * pw + (columns - 1) * gap, 760)
    top = margin + 58 + 18 * len(notes)
    panels_h = len(rows) * (ph + label + 30)
    bar_h, table_h = 64, 22 * table_rows + 44 + (20 if exact else 0)
    s = _Sheet(sheet_w, top + panels_h + bar_h + table_h + margin)

    s.text(f"bezraster vs {reference}", margin, margin + 18, size=22)
    s.text(f"{os.path.basename(c.source)}   {w} \u00d7 {h} px   "
           f"{_version('bezraster')}, {_version(reference)}", margin, margin + 44, 13, GREY)
    for i, n in enumerate(notes):
        s.text(f"{reference}: {n}", margin, margin + 64 + 18 * i, 12, GREY)

    y = top
    for row in rows:
        for col, (title, content) in enumerate(row):
            x = margin + col * (pw + gap)
            s.text(title, x, y + 18, 14)
            if content.ndim == 3:
                rgb = on_checkerboard(_enlarge(content, k), max(4, 2 * k))
                name = title.split(" ")[0]
                caption = (f"{_ms(r[name].seconds)}  {r[name].timed}, median of {r[name].runs}"
                           if name in r and name != "exact" else
                           ("exact area per pixel" if name == "exact" else ""))
            else:
                rgb = _enlarge(heat_colors(content), k)
                caption = f"max {int(content.max())}, mean {content.mean():.3g}"
            s.paste(rgb, x, y + label - 12)
            s.frame(x, y + label - 12, pw, ph)
            s.text(caption, x, y + label - 12 + ph + 18, 12, GREY)
        y += ph + label + 30

    _color_bar(s, margin, y + 6, min(sheet_w - 2 * margin, 520))
    _table(s, c, reference, margin, y + bar_h + 20)
    return s.canvas


def _color_bar(s: _Sheet, x: float, y: float, width: float) -> None:
    """The heat map's scale: a gradient with the tick values under it."""
    ticks = np.array(HEAT_TICKS, float)
    pos = np.log2(1.0 + ticks) / 8.0
    t = np.linspace(0.0, 1.0, int(width))
    diff = 2.0 ** (t * 8.0) - 1.0
    bar = np.repeat(heat_colors(diff)[None, :, :], 14, axis=0)
    s.text("difference per pixel: largest premultiplied channel difference, 1/255 "
           "(log scale)", x, y + 4, 12, GREY)
    s.paste(bar, int(x), int(y + 12))
    s.frame(int(x), int(y + 12), bar.shape[1], bar.shape[0])
    for value, p in zip(HEAT_TICKS, pos):
        px = x + p * (width - 1)
        s.rect(px - 0.5, y + 26, 1, 4, GREY)
        s.text(str(value), px, y + 42, 11, GREY, anchor="middle")


def _table(s: _Sheet, c: Comparison, reference: str, x: float, y: float) -> None:
    headers = ["images compared", "max", "mean", "PSNR", f"pixels > {OVER}"]
    stops = [x, x + 230, x + 290, x + 360, x + 440]
    pairs = [("bezraster", reference)]
    if "exact" in c.renderings:
        pairs += [("bezraster", "exact"), (reference, "exact")]
    for stop, head in zip(stops, headers):
        s.text(head, stop, y, 12, GREY)
    s.rect(x, y + 6, stops[-1] + 90 - x, 1, RULE)
    for i, (a, b) in enumerate(pairs):
        m = c.pairs[(a, b)]
        row_y = y + 24 + 22 * i
        psnr = "identical" if m["psnr"] == math.inf else f"{m['psnr']:.1f} dB"
        cells = [f"{a} vs {b}", str(m["max"]), f"{m['mean']:.3g}", psnr,
                 f"{100 * m['over_8']:.2f} %"]
        for stop, cell in zip(stops, cells):
            s.text(cell, stop, row_y, 13)
    below = y + 24 + 22 * len(pairs) + 4
    if "exact" in c.renderings:
        mb, mr = c.pairs[("bezraster", "exact")]["mean"], c.pairs[(reference, "exact")]["mean"]
        closer = "bezraster" if mb < mr else reference if mr < mb else "neither"
        s.text(f"closer to the exact image (mean difference): {closer}", x, below, 13)
        below += 20
    s.text("times: median of warm runs; drawing = from parsed paths to pixels, parse + render "
           "= from the document's bytes", x, below, 12, GREY)
