"""The pen when nothing is said: a leaf module, the one place the defaults are written.

Canvas.stroke, Path.stroked, display.StrokeStyle, scenes and SVG documents
take their defaults from here (bezraster/stroke.py, the stroker, still
restates them in ``stroke_style``'s signature until its rework).
"""

WIDTH = 1.0            # user units
JOIN = "miter"
CAP = "butt"
MITER_LIMIT = 4.0      # SVG's default stroke-miterlimit
DASH = None            # solid
DASH_OFFSET = 0.0
