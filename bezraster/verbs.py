"""Verb codes of the path format: a leaf module (no imports of bezraster).

A path is two arrays: ``verbs`` (uint8) and ``points`` (float64, (n, 2)).
A drawing verb's code is its degree (LINE=1, QUAD=2, CUBIC=3, degree d -> d)
and consumes that many points after the current point; MOVE consumes one;
CLOSE none.
"""

MOVE = 0
LINE = 1
QUAD = 2
CUBIC = 3
CLOSE = 255
MAX_DEGREE = 254  # degree d is stored as verb code d; 255 is CLOSE


def points_per_verb(verb: int) -> int:
    """Number of points the verb consumes from ``points``."""
    if verb == CLOSE:
        return 0
    if verb == MOVE:
        return 1
    return verb  # LINE=1, QUAD=2, CUBIC=3, degree d -> d
