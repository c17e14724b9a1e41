"""bezraster: exact-area anti-aliased rasterizer for Bezier curves.

This module only re-exports; each pipeline stage lives in its own module.
"""

__version__ = "0.1.0"
