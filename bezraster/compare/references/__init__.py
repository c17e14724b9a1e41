"""The reference renderers of ``bezraster compare``, each drawing the display list.

* skia-python (always; the ``compare`` extra): a scene's operations as
  bezraster planned them, converted by bezraster.interop.skia; an SVG
  document through Skia's own SVG renderer (skia.SVGDOM), which parses it
  independently (skia.py).
* cairo (cairocffi or pycairo) and aggdraw, when importable: the same
  operations (for SVG, bezraster's parse of the document).  aggdraw cannot
  do everything: it has no even-odd rule, and its pens have fixed joins and
  caps and no dashes; what it cannot draw is named in the sheet's notes
  (``Rendering.notes``).
* the exact-area oracle (oracle.py, fill-only inputs).
"""

from __future__ import annotations

import importlib.util

from ..core import Drawing, Rendering, Source, timed
from .aggdraw import aggdraw_drawing
from .cairo import cairo_drawing, cairo_module
from .skia import skia_drawing, skia_svg


def available_references() -> list[str]:
    """The reference renderers importable here, skia first."""
    names = []
    if importlib.util.find_spec("skia") is not None:
        names.append("skia")
    if cairo_module() is not None:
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
    image, seconds = timed(render, repeats)
    what = "parse + render" if name == "skia" and source.kind == "svg" else "drawing"
    return Rendering(name, image, seconds, repeats, notes, what)
