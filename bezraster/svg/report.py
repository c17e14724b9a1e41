"""What a document asked for and did not get: one warning per document."""

from __future__ import annotations

import warnings


class UnsupportedSVGWarning(UserWarning):
    """Parts of an SVG document that bezraster does not draw, or skipped
    because they are in error (a broken or recursive reference, an invalid
    value): named in the message and in ``features``; the rest of the
    document is drawn."""

    def __init__(self, message: str, features: tuple[str, ...] = ()):
        super().__init__(message)
        self.features = features


class Report:
    """The left-out features of one document, in the order met, each once."""

    def __init__(self, name: str, features=()):
        self.name = name
        self.features: dict[str, None] = dict.fromkeys(features)  # an ordered set

    def add(self, feature: str) -> None:
        self.features.setdefault(feature)

    def warn(self, stacklevel: int) -> None:
        if self.features:
            names = tuple(self.features)
            warnings.warn(UnsupportedSVGWarning(
                f"{self.name}: left out: {', '.join(names)}", names),
                stacklevel=stacklevel + 1)
