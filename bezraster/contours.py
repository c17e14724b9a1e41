"""The contour rules of a path being built: a leaf module (no imports of bezraster
beyond the verb codes).

``Contours`` holds the verbs and the flat coordinates (x0, y0, x1, y1, ...) of
a path under construction, with the rules every builder of the format keeps:

- a MOVE right after a MOVE replaces it (an empty contour is dropped);
- a drawing verb after a CLOSE re-emits the contour's MOVE first;
- closing twice closes once, and closing returns to the contour's start.

``Path`` is one (its public methods check their arguments, then call these);
the SVG path parser's builder (svgpath, below path.py in the import graph) is
the other.  The members are for these subclasses, hence the underscores.
"""

from __future__ import annotations

from .verbs import CLOSE, MOVE


class Contours:
    """Verbs and flat coordinates under the contour rules (trusted input)."""

    __slots__ = ("_verbs", "_coords", "_start", "_current", "_needs_move")

    def __init__(self) -> None:
        self._verbs: list[int] = []
        self._coords: list[float] = []
        self._start: tuple[float, float] | None = None    # current contour's MOVE point
        self._current: tuple[float, float] | None = None  # current point (None: no contour)
        self._needs_move = False  # True after a close: the next drawing verb re-emits MOVE

    def _changed(self) -> None:
        """Called after every change (Path drops the arrays it caches)."""

    def _move(self, x: float, y: float) -> None:
        if self._verbs and self._verbs[-1] == MOVE:  # collapse an empty contour
            self._coords[-2:] = (x, y)
        else:
            self._verbs.append(MOVE)
            self._coords.extend((x, y))
        self._start = self._current = (x, y)
        self._needs_move = False
        self._changed()

    def _append(self, verb: int, coords) -> None:
        """One drawing verb and its flat coordinates (already floats)."""
        if self._needs_move:
            self._verbs.append(MOVE)
            self._coords.extend(self._start)
            self._needs_move = False
        self._verbs.append(verb)
        self._coords.extend(coords)
        self._current = (coords[-2], coords[-1])
        self._changed()

    def _close(self) -> None:
        if self._current is None:
            return
        if self._verbs[-1] != CLOSE:
            self._verbs.append(CLOSE)
            self._changed()
        self._current = self._start
        self._needs_move = True
