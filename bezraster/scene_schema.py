"""Checking a scene document: its JSON Schema and what a schema cannot say.

The schema (data/scene.schema.json, Draft 2020-12) is the definition of the
format; the jsonschema library applies it.  Around it:

- every number must be finite.  Python's json reads NaN and Infinity, and a
  schema lets NaN through ("minimum": 0 asks NaN < 0, which is false), so
  this is checked first, by walking the document;
- errors become one line each, named by their place in the document
  (``shapes[3].stroke_width: -2 is less than the minimum of 0``), unknown
  keys with a guess at the key that was meant;
- curve lists are the bulk of big scenes, and jsonschema spends about 18 us
  per number on them (4 s for 25000 cubics; 0.04 s with this shortcut).
  A curve that is plainly a list of 2 to 255 [x, y] pairs of JSON numbers
  is therefore checked by a direct type test and not shown to the
  validator; anything else goes to the validator as it is (error places
  mapped back to the document), so the errors are the schema's own.
  tests/test_scene.py checks that this shortcut accepts nothing the schema
  refuses and changes no message.

The checks that need geometry (coordinate range after transform and scale,
SVG path syntax, canvas size) are made in scene.py while building paths,
still before anything is drawn.
"""

from __future__ import annotations

import difflib
import json
import math
import os
from functools import lru_cache
from importlib import resources
from numbers import Real

from .checks import read_limited

#: Problems listed in one SceneError message; the rest are counted.
MAX_LISTED = 8
#: Validation stops collecting after this many problems.
MAX_COLLECTED = 100


class SceneError(ValueError):
    """A scene refused as a whole: ``problems`` are "place: what" lines."""

    def __init__(self, problems: list[str], source: str | None = None):
        self.problems = list(problems)
        self.source = source
        super().__init__(self.describe(with_source=True))

    def describe(self, with_source: bool = False) -> str:
        head = f"{self.source}: " if with_source and self.source else ""
        if len(self.problems) == 1:
            return head + self.problems[0]
        listed = self.problems[:MAX_LISTED]
        more = len(self.problems) - len(listed)
        tail = f"\n  ... and {more} more" if more else ""
        if len(self.problems) >= MAX_COLLECTED:
            tail = f"\n  ... and more (stopped after {MAX_COLLECTED})"
        return (f"{head}scene refused, {len(self.problems)} problems:\n  "
                + "\n  ".join(listed) + tail)


# ------------------------------------------------------------------ the schema
def schema_text() -> str:
    """The schema file as shipped (``bezraster schema`` prints it)."""
    return resources.files("bezraster").joinpath("data/scene.schema.json").read_text("utf-8")


@lru_cache(maxsize=1)
def schema() -> dict:
    return json.loads(schema_text())


@lru_cache(maxsize=1)
def _validator():
    from jsonschema import Draft202012Validator
    # (that the schema itself is valid is checked by tests/test_scene.py, not at each start)
    return Draft202012Validator(schema())


# ------------------------------------------------------------------- loading
def load(scene) -> tuple[dict, str | None]:
    """(document, source name): a dict as it is, or a .json file parsed.

    A file that is empty, not UTF-8 or not JSON raises SceneError naming the
    line and column, and so does one over checks.MAX_INPUT_BYTES (64 MiB, as
    for SVG), refused from its size before it is read; a value that is
    neither a dict nor a file name is a TypeError (a programming error, not
    bad input).
    """
    if isinstance(scene, (str, os.PathLike)):
        source = os.fspath(scene)
        try:
            data = read_limited(source)
        except ValueError as exc:
            raise SceneError([f"not a scene: {str(exc).removeprefix(source + ': ')}"],
                             source) from None
        return parse_json(data, source), source
    if not isinstance(scene, dict):
        raise TypeError(f"scene: expected a dict or the path of a .json file, "
                        f"got {type(scene).__name__}")
    return scene, None


def parse_json(data: bytes, source: str | None = None):
    """The JSON value in ``data``, or SceneError saying why there is none."""
    def refuse(why: str):
        return SceneError([f"not a scene: {why}"], source)
    if not data.strip():
        raise refuse("the file is empty" if source else "no JSON text")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise refuse(f"not UTF-8 text (byte {exc.start})") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise refuse(f"invalid JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}") from None
    except RecursionError:
        raise refuse("JSON nested too deeply") from None


# ---------------------------------------------------------------- validation
def validate(doc, source: str | None = None) -> None:
    """Raise SceneError listing every problem the two passes find."""
    problems = non_finite_numbers(doc)
    if not problems:
        problems = schema_problems(doc)
    if problems:
        raise SceneError(problems, source)


def place(path) -> str:
    """A document path (keys and indices) as ``shapes[3].stroke_width``."""
    out = ""
    for key in path:
        out += f"[{key}]" if isinstance(key, int) else (f".{key}" if out else str(key))
    return out or "scene"


def non_finite_numbers(doc) -> list[str]:
    """Places of NaN and infinite numbers, iteratively (no recursion limit)."""
    if _all_finite(doc):  # the common case, 10 times faster than the walk below
        return []
    problems: list[str] = []
    stack = [(doc, ())]
    while stack and len(problems) < MAX_COLLECTED:
        value, path = stack.pop()
        if _is_number(value):
            if not math.isfinite(value):
                problems.append(f"{place(path)}: {value!r} is not a finite number "
                                "(JSON has no NaN or infinity)")
        elif isinstance(value, dict):
            stack.extend((v, (*path, k)) for k, v in reversed(value.items()))
        elif isinstance(value, (list, tuple)):
            stack.extend((v, (*path, i)) for i, v in reversed(list(enumerate(value))))
    return problems


_CONTAINERS = (list, tuple, dict)


def _is_number(value) -> bool:
    return isinstance(value, Real) and not isinstance(value, bool)


def _all_finite(doc) -> bool:
    """True when no number in ``doc`` is NaN or infinite (no places kept)."""
    if not isinstance(doc, _CONTAINERS):
        return not _is_number(doc) or math.isfinite(doc)
    stack = [doc]
    while stack:
        container = stack.pop()
        for value in (container.values() if isinstance(container, dict) else container):
            kind = type(value)
            if kind is float:
                if not math.isfinite(value):
                    return False
            elif kind is int or kind is str or kind is bool or value is None:
                continue
            elif isinstance(value, _CONTAINERS):
                stack.append(value)
            elif _is_number(value) and not math.isfinite(value):  # numpy scalars, ...
                return False
    return True


def schema_problems(doc, shortcut: bool = True) -> list[str]:
    """The schema's errors as "place: message" lines, in document order."""
    shown, remap = _with_stand_ins(doc) if shortcut else (doc, {})
    errors = []
    for error in _validator().iter_errors(shown):
        errors.extend((_original_path(path, remap), message) for path, message in _describe(error))
        if len(errors) >= MAX_COLLECTED:
            break
    errors.sort(key=lambda e: _document_order(doc, e[0]))
    seen, problems = set(), []
    for path, message in errors:
        line = f"{place(path)}: {message}"
        if line not in seen:
            seen.add(line)
            problems.append(line)
    return problems


def _document_order(doc, path) -> tuple:
    """Sort key: the position of each step of ``path`` in its container."""
    key = []
    for step in path:
        if isinstance(doc, dict):
            key.append(list(doc).index(step) if step in doc else len(doc))
        else:
            key.append(step if isinstance(step, int) else 0)
        try:
            doc = doc[step]
        except (KeyError, IndexError, TypeError):
            doc = None
    return tuple(key)


def _describe(error) -> list[tuple[tuple, str]]:
    """One error as (path, message) pairs: unknown keys split one per key,
    messages from the schema's "x-error" annotations, number hints."""
    path = tuple(error.absolute_path)
    custom = error.schema.get("x-error", {}) if isinstance(error.schema, dict) else {}
    if error.validator in custom:
        return [(path, custom[error.validator].format(instance=_short(error.instance)))]
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        known = sorted(error.schema.get("properties", {}))
        return [((*path, key), _unknown_key(key, known))
                for key in error.instance if key not in known]
    message = error.message
    if error.validator == "type" and isinstance(error.instance, str) and _looks_numeric(error.instance):
        message += " (write numbers without quotes; JSON has no NaN or infinity)"
    return [(path, message)]


def _unknown_key(key, known: list[str]) -> str:
    guess = difflib.get_close_matches(str(key), known, n=1)
    hint = f"did you mean {guess[0]!r}?" if guess else f"known keys: {', '.join(known)}"
    return f"unknown key ({hint})"


def _looks_numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _short(value, limit: int = 60) -> str:
    text = json.dumps(value) if not isinstance(value, float) or math.isfinite(value) else repr(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


# ---------------------------------------------------------------- the shortcut
_NUMBER_TYPES = (int, float)  # exact types: bool is a subclass of int, and not a JSON number
_STAND_IN = [[0, 0], [0, 0]]
_MAX_POINTS = 255


def plain_control_points(curve) -> bool:
    """True when ``curve`` is a list of 2 to 255 [x, y] lists of JSON numbers,
    which the schema's "control_points" accepts (see the module docstring)."""
    if type(curve) is not list or not 2 <= len(curve) <= _MAX_POINTS:
        return False
    for p in curve:
        if type(p) is not list or len(p) != 2 or type(p[0]) not in _NUMBER_TYPES \
                or type(p[1]) not in _NUMBER_TYPES:
            return False
    return True


def _with_stand_ins(doc) -> tuple[object, dict]:
    """(what the validator sees, index maps): ``doc`` with the plain curves
    of each shape left out (one stand-in if all are plain), and for each
    shape so treated, the original index of every curve shown."""
    shapes = doc.get("shapes") if isinstance(doc, dict) else None
    if type(shapes) is not list:
        return doc, {}
    new_shapes, remap = [], {}
    for i, shape in enumerate(shapes):
        curves = shape.get("curves") if isinstance(shape, dict) else None
        if type(curves) is list and curves:
            kept = [j for j, c in enumerate(curves) if not plain_control_points(c)]
            if len(kept) < len(curves):
                remap[i] = kept
                shape = {**shape, "curves": [curves[j] for j in kept] or [_STAND_IN]}
        new_shapes.append(shape)
    return {**doc, "shapes": new_shapes}, remap


def _original_path(path: tuple, remap: dict) -> tuple:
    """An error's path in the validator's view mapped back to the document."""
    if len(path) >= 4 and path[0] == "shapes" and path[2] == "curves" and path[1] in remap:
        return (*path[:3], remap[path[1]][path[3]], *path[4:])
    return path
