"""Write the documentation figures: ``python -m bezraster.figures.make_docs [DIR]``
(default docs/figures), the same as ``bezraster figure all -o DIR``.

Each file is the figure's default except where noted; the README shows them.
"""

from __future__ import annotations

import os
import sys

#: (file name, figure, keyword arguments); animations are lists of frames.
DOCS = (
    ("anatomy.png", "anatomy", {}),
    ("anatomy-casteljau.png", "anatomy", {"t": 0.4, "ticks": 10}),
    ("shapes.png", "shapes", {}),
    ("motion.png", "motion", {}),
    ("motion.gif", "motion_frames", {}),
    ("easing.png", "easing", {}),
    ("easing.gif", "easing_frames", {}),
    ("circle.png", "circle", {}),
)


def make_docs(folder: str = os.path.join("docs", "figures"), scale: float = 1.0) -> list[str]:
    """Draw every figure of ``DOCS`` into ``folder`` (created if missing);
    returns the paths written.  All are drawn before the first is written."""
    from . import output
    import bezraster.figures as figures
    drawn = [(name, getattr(figures, fn)(scale=scale, **kw)) for name, fn, kw in DOCS]
    os.makedirs(folder, exist_ok=True)
    paths = []
    for name, fig in drawn:
        path = os.path.join(folder, name)
        output.save(fig, path, duration=3.0)
        paths.append(path)
    return paths


if __name__ == "__main__":
    for p in make_docs(*sys.argv[1:2]):
        print("wrote", p)
