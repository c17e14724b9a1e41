"""One policy for numbers at the API, and for the size of input files.

A number is an int or a float, numpy's integer and floating scalars
included: anything ``numbers.Real`` except a bool.  Everything else is
refused with a TypeError that names the argument and its place, in
particular

- bools: ``tolerance=True`` is not 1.0 (it once read as 1.0);
- strings: ``width="3"`` is not 3 (Python's ``float()`` converts it, so
  entry points that used it accepted "3" while others refused it).

NaN and infinity are refused with a ValueError, and so are values outside
a given range.  The messages::

    Path.line_to: x='3' is not a number (a string; write numbers without quotes)
    Path.move_to: y=inf is not finite
    tolerance must be between 0.0001 and 10 (device pixels), got 16001

Arrays of numbers (points) follow the same policy by dtype: booleans,
strings and objects are refused.

Input files (scenes, SVG documents) are read with ``read_limited``: at most
MAX_INPUT_BYTES, refused before anything is read when the file says it is
larger, so that a huge file costs neither the time nor the memory of
reading it.
"""

from __future__ import annotations

import math
import os
from numbers import Real

import numpy as np

#: Largest scene or SVG file, in bytes.
MAX_INPUT_BYTES = 64 << 20


def is_number(value) -> bool:
    """True for an int or a float (numpy's too), False for bools and the rest."""
    return isinstance(value, Real) and not isinstance(value, (bool, np.bool_))


def _not_a_number(where: str, name: str, value) -> TypeError:
    hint = ""
    if isinstance(value, (str, bytes)):
        hint = " (a string; write numbers without quotes)"
    elif isinstance(value, (bool, np.bool_)):
        hint = " (a bool)"
    return TypeError(f"{_at(where)}{name}={value!r} is not a number{hint}")


def _at(where: str) -> str:
    return f"{where}: " if where else ""


def number(value, name: str, where: str = "", *, low: float | None = None,
           high: float | None = None, low_open: bool = False,
           rule: str | None = None) -> float:
    """``value`` as a finite float, or TypeError / ValueError naming ``where``
    and ``name``.  ``low``..``high`` is the accepted range (``low_open``:
    above ``low``, not equal); ``rule`` words the range for the message."""
    kind = type(value)
    if kind is not float and kind is not int and not is_number(value):  # the common cases first
        raise _not_a_number(where, name, value)
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{_at(where)}{name}={value!r} is not finite")
    if low is None and high is None:
        return v
    below = low is not None and (v <= low if low_open else v < low)
    above = high is not None and v > high
    if below or above:
        raise ValueError(f"{_at(where)}{name} must be {rule or _range(low, high, low_open)}, "
                         f"got {value!r}")
    return v


def _range(low, high, low_open: bool) -> str:
    if low is not None and high is not None:
        return f"between {low:g} and {high:g}" if not low_open else f"> {low:g} and <= {high:g}"
    if low is not None:
        return f"> {low:g}" if low_open else f">= {low:g}"
    return f"<= {high:g}"


def check_numbers(where: str, **values) -> None:
    """Refuse, by the policy above, any of ``values`` that is not a number or
    None; a list, tuple or array is checked element by element (dash
    patterns).  Only the type: ranges are the caller's."""
    for name, value in values.items():
        if value is None or is_number(value):
            continue
        if isinstance(value, (list, tuple)):
            for i, v in enumerate(value):
                if not is_number(v):
                    raise _not_a_number(where, f"{name}[{i}]", v)
        elif isinstance(value, np.ndarray):
            number_array(value, name, where)
        else:
            raise _not_a_number(where, name, value)


def number_array(values, name: str, where: str = "") -> np.ndarray:
    """``values`` as a float64 array, refusing what is not numbers: booleans,
    strings, None and other objects (numpy would read "1" and True as 1.0)."""
    arr = np.asarray(values)
    if arr.dtype.kind not in "iuf" and arr.size:
        if arr.dtype.kind == "O":  # mixed lists: say which element
            for v in arr.reshape(-1):
                if not is_number(v):
                    raise _not_a_number(where, f"an element of {name}", v)
        else:
            raise TypeError(f"{_at(where)}{name} must be numbers, got an array of {arr.dtype}")
    return arr.astype(np.float64)


def check_length(value, n: int, where: str, not_a_sequence: str, wrong_length: str) -> None:
    """TypeError ``where: not_a_sequence`` when ``value`` has no length, ValueError
    ``where: wrong_length`` (its ``{n}`` the length found) when it is not ``n``."""
    try:
        found = len(value)
    except TypeError:
        raise TypeError(f"{where}: {not_a_sequence}") from None
    if found != n:
        raise ValueError(f"{where}: {wrong_length.format(n=found)}")


def read_limited(filename, limit: int = MAX_INPUT_BYTES) -> bytes:
    """The bytes of an input file, or ValueError when it is over ``limit``:
    refused from its size before reading when the file system knows it, and
    otherwise (a pipe, a device) as soon as ``limit`` bytes have been read."""
    name = os.fspath(filename)
    with open(name, "rb") as fh:
        size = os.fstat(fh.fileno()).st_size
        if size > limit:
            raise ValueError(f"{name}: the file is {size / (1 << 20):.1f} MiB, over the limit "
                             f"of {limit >> 20} MiB")
        data = fh.read(limit + 1)
    if len(data) > limit:
        raise ValueError(f"{name}: over the limit of {limit >> 20} MiB")
    return data
