"""bezraster: exact-area anti-aliased rasterizer for Bezier curves.

This module only re-exports; each pipeline stage lives in its own module.

The names are loaded on first use (PEP 562): ``import bezraster`` costs a
few milliseconds and imports neither numba nor the figure, SVG or scene
modules.  ``bezraster.Canvas`` imports the drawing pipeline (and numba) the
first time it is touched; see docs/first-use.md for the start-up figures.
"""

from __future__ import annotations

import importlib
import importlib.util
from typing import TYPE_CHECKING

def _version() -> str:
    """The installed distribution's version (pyproject.toml is the one source)."""
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version("bezraster")
    except PackageNotFoundError:  # a source tree that was never installed
        return "0+unknown"


#: Public name -> the module that defines it (a module's own name: the module).
_EXPORTS = {
    # Geometry: curves, paths, their sources.
    "Bezier": "bezier", "Path": "path", "PathPen": "pen", "classify_cubic": "shapes",
    "measure_text": "text", "text_path": "text", "text_width": "text", "timing": "timing",
    # Drawing.
    "Canvas": "canvas", "parse_color": "color", "DEFAULT_TOLERANCE": "flatten",
    "coverage_mask": "raster", "render": "scene", "UnsupportedSVGWarning": "svg",
    "render_svg": "svg",
    # Paint beyond flat colour.
    "BLEND_MODES": "paint", "LinearGradient": "paint", "RadialGradient": "paint",
    # Many inputs, on this machine or a Dask cluster (dask is imported only then).
    "render_many": "tools.many",
    # Explanatory figures (br.figures.anatomy(...), ...).
    "figures": "figures",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name == "__version__":  # looked up on first use: importlib.metadata costs ~20 ms
        globals()[name] = _version()
        return globals()[name]
    module_name = _EXPORTS.get(name)
    if module_name is None:
        # Submodules (br.shapes, br.svg, ...) stay reachable as attributes, as
        # they were when this module imported them all.
        if importlib.util.find_spec(f"{__name__}.{name}") is None:
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
        module_name = name
    module = importlib.import_module(f"{__name__}.{module_name}")
    value = module if module_name == name else getattr(module, name)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS) | {"__version__"})


if TYPE_CHECKING:  # what static checkers and IDEs see; nothing is imported at run time
    from . import figures, timing
    from .bezier import Bezier
    from .canvas import Canvas
    from .color import parse_color
    from .flatten import DEFAULT_TOLERANCE
    from .tools.many import render_many
    from .paint import BLEND_MODES, LinearGradient, RadialGradient
    from .path import Path
    from .pen import PathPen
    from .raster import coverage_mask
    from .scene import render
    from .shapes import classify_cubic
    from .svg import UnsupportedSVGWarning, render_svg
    from .text import measure_text, text_path, text_width
