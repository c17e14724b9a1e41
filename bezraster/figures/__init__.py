"""Figures that explain Bezier curves, drawn entirely by bezraster (text too).

Each figure is a function returning a Canvas (``anatomy``, ``shapes``,
``motion``, ``easing``, ``circle``); the animations return lists of Canvas
frames (``motion_frames``, ``easing_frames``); ``save`` writes either, PNG,
GIF or APNG by extension.  ``bezraster figure NAME -o FILE`` is the same
from the shell (``bezraster.figures.cli.figure``).  All sizes are logical
pixels; ``scale=2`` draws the same figure with twice the pixels.
"""

from .anatomy import anatomy
from .circle import circle, error_caption, radial_error
from .easing import easing, easing_frames, parse_timing
from .motion import motion, motion_frames, motion_ticks
from .output import save
from .shape_grid import describe, shapes

__all__ = ["anatomy", "circle", "describe", "easing", "easing_frames", "error_caption",
           "motion", "motion_frames", "motion_ticks", "parse_timing", "radial_error", "save",
           "shapes"]
