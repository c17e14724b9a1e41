"""One palette, one line-weight scale, one type scale for every figure.

Every figure is laid out in *logical* pixels (the 1x size); ``scale``
multiplies all of it at drawing time, so a 2x figure is the same drawing
with twice the pixels, never a different layout.

Colors are chosen to stay distinct for the common color-vision
deficiencies (blue / orange / purple / green families, never red against
green alone) and dark enough on white to read as thin lines.
"""

from __future__ import annotations

# --------------------------------------------------------------- palette
BACKGROUND = "#ffffff"
INK = "#1f2328"          # text, end points
MUTED = "#57606a"        # secondary text, axes, tick labels
FAINT = "#afb8c1"        # grid lines, reference curves
PANEL = "#f6f8fa"        # panel backgrounds
PANEL_EDGE = "#d0d7de"

CURVE = "#0a5bd3"        # the curve a figure is about
CURVE_ALT = "#e8590c"    # the second curve a figure compares against
CONTROL = "#d6336c"      # control points (off the curve)
HANDLE = "#8c959f"       # handles / control polygon
HULL = "#0a5bd31a"       # convex hull shading (curve blue, 10% alpha)
HULL_EDGE = "#0a5bd340"
BOUNDS = "#1a7f37"       # tight bounding box
TANGENT = "#8250df"      # end tangents
HIGHLIGHT = "#e8590c"    # a point of interest on the curve (B(t), maxima)
ERROR = "#cf222e"        # error plots

# de Casteljau levels, first to last, then the point on the curve.
LEVELS = ("#1a7f37", "#bf8700", "#8250df", "#0a7ea4", "#57606a")

# ---------------------------------------------------------- line weights
# One scale; every stroke in every figure is one of these (logical px).
# HAIR is a little over 1 px: a stroke of at most 1 device pixel is drawn as
# a Skia-style hairline, which looks different from a true stroke, and a
# width of exactly 1 would sit on that switch (the 1x figure a hairline,
# the 2x one a stroke; and any rounding flips it, measured as up to 54/255
# in tests/test_figures.py).  1.1 is a true stroke at every scale >= 1.
HAIR = 1.1
THIN = 1.25
REGULAR = 1.75
MEDIUM = 2.25
BOLD = 3.0

DASHED = (5.0, 4.0)      # dashed reference lines
DOTTED = (0.5, 3.5)      # dotted construction lines (round caps make the dots)

# --------------------------------------------------------------- markers
# Radii (logical px).
DOT_SMALL = 2.5
DOT_MEDIUM = 4.0
DOT_LARGE = 5.5

# ------------------------------------------------------------- type scale
TITLE = 17.0
LABEL = 13.5
SMALL = 12.0
TINY = 10.5

#: Outer margin of every figure, logical px.
MARGIN = 20.0
