"""Compare bezraster's image of a scene or SVG with reference renderers.

``compare(source)`` renders one input (a JSON scene or an SVG document) with
bezraster and with every reference renderer that is installed, measures the
differences, and ``sheet`` draws one figure per reference: the images side by
side, a heat map of the difference with its color scale, and a table of
metrics and render times.  The command line is ``bezraster compare``
(compare/cli.py).

The package, by role:

- core.py: the input (``load_source``), its display list (``drawing``: the
  operations of bezraster/display.py that every renderer draws), a
  ``Rendering`` and how it is timed;
- references/: the reference renderers (skia-python, cairo, aggdraw) and the
  exact-area oracle, each drawing the display list its own way;
- measure.py: premultiplied RGBA8 differences in 1/255 (max, mean, PSNR,
  over_8);
- comparison.py: ``compare``, everything measured; sheets.py: the figure.

Times are medians of ``repeats`` warm runs from parsed input to pixels (for
SVG through Skia: parse and render, as SVGDOM has no other entry point).
"""

from __future__ import annotations

import importlib
import importlib.util  # noqa: F401  (tests patch importlib.util.find_spec through here)

#: Public name -> the submodule that defines it.  Loaded on first use (PEP 562),
#: so that ``bezraster compare --help`` (compare/cli.py) imports no renderer.
_EXPORTS = {
    "Comparison": "comparison", "compare": "comparison", "render_bezraster": "comparison",
    "Drawing": "core", "OracleUnavailable": "core", "Rendering": "core", "Source": "core",
    "drawing": "core", "load_source": "core", "svg_ops": "core", "timed": "core",
    "OVER": "measure", "difference": "measure", "metrics": "measure",
    "premultiplied": "measure", "straight_rgba8": "measure", "unpremultiply": "measure",
    "available_references": "references", "render_reference": "references",
    "aggdraw_drawing": "references.aggdraw", "cairo_drawing": "references.cairo",
    "load_oracle": "references.oracle", "render_oracle": "references.oracle",
    "skia_drawing": "references.skia", "skia_svg": "references.skia",
    "HEAT_STOPS": "sheets", "HEAT_TICKS": "sheets", "heat_colors": "sheets",
    "on_checkerboard": "sheets", "sheet": "sheets",
    # The display list's operations, which a Drawing holds.
    "Fill": "..display", "Layer": "..display", "Stroke": "..display",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module if module.startswith("..") else f".{module}",
                                            __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
