"""bezraster: exact-area anti-aliased rasterizer for Bezier curves.

This module only re-exports; each pipeline stage lives in its own module.
"""

__version__ = "0.1.0"

# Geometry: curves, paths, their sources.
from .bezier import Bezier
from .path import Path
from .pen import PathPen
from .shapes import classify_cubic
from .text import measure_text, text_path, text_width
from . import timing

# Drawing.
from .canvas import Canvas
from .color import parse_color
from .flatten import DEFAULT_TOLERANCE
from .paint import BLEND_MODES, LinearGradient, RadialGradient
from .raster import coverage_mask
from .scene import render
from .svg import UnsupportedSVGWarning, render_svg

# Explanatory figures (br.figures.anatomy(...), ...).
from . import figures

__all__ = [
    "BLEND_MODES", "Bezier", "Canvas", "DEFAULT_TOLERANCE", "LinearGradient", "Path",
    "PathPen", "RadialGradient", "UnsupportedSVGWarning",
    "classify_cubic", "coverage_mask", "figures", "measure_text", "parse_color", "render",
    "render_svg", "text_path", "text_width", "timing",
]
