"""The one place that decides how kernels are compiled.

Kernels are compiled with ``numba.njit(cache=True)`` so that a second process
loads machine code from disk instead of compiling again (seconds saved on
every cold start).  Caching needs a writable location: numba tries the
package's ``__pycache__`` and then a per-user cache directory, and honours
``NUMBA_CACHE_DIR``.  When none of them is writable (a read-only install with
a read-only home), ``njit(cache=True)`` raises at decoration time, which would
make ``import bezraster`` fail; in that case we compile without a cache.

Under ``NUMBA_DISABLE_JIT=1`` numba returns the plain Python functions, which
is how CI keeps the kernels honest as ordinary Python.
"""

from __future__ import annotations

import numba


def kernel(fn):
    """Compile ``fn`` as a numba kernel, cached on disk where possible."""
    try:
        return numba.njit(cache=True, nogil=True)(fn)
    except RuntimeError:  # "cannot cache function ...: no locator available"
        return numba.njit(cache=False, nogil=True)(fn)
