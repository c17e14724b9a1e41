"""Figures that explain Bezier curves, drawn entirely by bezraster."""

from .anatomy import anatomy
from .motion import motion, motion_frames, motion_ticks
from .output import save
from .shape_grid import shapes
from .easing import easing, easing_frames

__all__ = ["anatomy", "motion", "motion_frames", "motion_ticks", "save", "shapes"]
