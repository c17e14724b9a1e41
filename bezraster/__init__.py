"""bezraster: exact-area anti-aliased rasterizer for Bezier curves.

This module only re-exports; each pipeline stage lives in its own module.
"""

__version__ = "0.1.0"

from .canvas import Canvas
from .color import parse_color
from .flatten import DEFAULT_TOLERANCE
from .raster import coverage_mask
from .path import Path
from .pen import PathPen
from .text import measure_text, text_path, text_width
from .scene import render
from .bezier import Bezier
from .shapes import classify_cubic
from . import timing
