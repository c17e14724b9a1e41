"""``compare``: one input drawn by bezraster and the references, each pair measured."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .core import Drawing, OracleUnavailable, Rendering, drawing, load_source, timed
from .measure import metrics
from .references import available_references, render_reference
from .references.oracle import load_oracle, render_oracle


def render_bezraster(d: Drawing, repeats: int = 5) -> Rendering:
    canvas, seconds = timed(d.prepare, repeats)
    return Rendering("bezraster", canvas.to_array(), seconds, repeats,
                     timed="parse + render" if d.kind == "svg" else "drawing")


@dataclass
class Comparison:
    """Everything ``compare`` found: the renderings by name (bezraster first,
    then the references, then "exact" with the oracle) and the metrics of
    each pair that a sheet shows."""
    source: str
    kind: str
    width: int
    height: int
    renderings: dict
    pairs: dict      # (name, name) -> metrics()

    def references(self) -> list[str]:
        return [n for n in self.renderings if n not in ("bezraster", "exact")]

    def to_json(self) -> dict:
        return {"input": self.source, "kind": self.kind, "width": self.width,
                "height": self.height,
                "renderers": {n: {"seconds": r.seconds, "timed": r.timed, "runs": r.runs,
                                  "notes": r.notes}
                              for n, r in self.renderings.items()},
                "comparisons": [{"a": a, "b": b, **{k: (None if v == math.inf else v)
                                                   for k, v in m.items()}}
                                for (a, b), m in self.pairs.items()]}


def compare(filename, scale: float | None = None, tolerance: float | None = None,
            references: list[str] | None = None, oracle: bool = False,
            repeats: int = 5) -> Comparison:
    """Render ``filename`` with bezraster and the references (default: every
    installed one), with the oracle if asked, and measure each pair."""
    source = load_source(filename)
    if oracle:
        load_oracle()  # refuse early, before any rendering
    d = drawing(source, scale, tolerance)
    if oracle and not d.fill_only():
        raise OracleUnavailable("--oracle is for fill-only inputs (the exact-area oracle "
                                "has no strokes), and this input has strokes")
    names = available_references() if references is None else references
    if not names:
        raise OracleUnavailable("no reference renderer is installed: pip install skia-python")
    renderings = {"bezraster": render_bezraster(d, repeats)}
    for name in names:
        renderings[name] = render_reference(name, source, d, scale, repeats)
    if oracle:
        renderings["exact"] = render_oracle(d)
    pairs = {}
    for name in names:
        pairs[("bezraster", name)] = metrics(renderings["bezraster"].image, renderings[name].image)
    if oracle:
        for name in ["bezraster", *names]:
            pairs[(name, "exact")] = metrics(renderings[name].image, renderings["exact"].image)
    return Comparison(source.name, source.kind, d.width, d.height, renderings, pairs)
