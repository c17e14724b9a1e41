"""The one place that decides how kernels are compiled and cached.

Kernels are compiled with ``numba.njit(cache=True)`` so that a second process
loads machine code from disk instead of compiling again (seconds saved on
every cold start).

Where the cache lives, and why not numba's default
-------------------------------------------------
numba validates a cached function against a hash of *its own* source file
only.  The fill pipeline (fill.py) calls kernels in scan.py, flatten.py and
composite.py, whose machine code is linked into it; after an edit of
scan.py, numba would happily load a stale fill kernel.  So the cache
directory is named after a digest of all kernel sources: any change to any
kernel means a fresh directory, and nothing stale can be loaded.

The base directory is ``NUMBA_CACHE_DIR`` when set, else the package's own
``kernels/__pycache__`` when writable, else a per-user cache directory.
When none is writable (a read-only install with a read-only home),
compiling without a cache is the fallback: slower starts, but import never
fails.

Under ``NUMBA_DISABLE_JIT=1`` numba returns the plain Python functions, which
is how CI keeps the kernels honest as ordinary Python.
"""

from __future__ import annotations

import hashlib
import os
import shutil
from pathlib import Path

import numba
import numba.core.config

_HERE = Path(__file__).parent
_PREFIX = "bezraster-kernels-"


def _writable(folder: Path) -> bool:
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".probe-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
        return True
    except OSError:
        return False


def _cache_dir() -> str | None:
    """This source version's cache directory, or None when none is writable."""
    sources = sorted(_HERE.glob("*.py"))
    digest = hashlib.sha1(b"".join(p.read_bytes() for p in sources)).hexdigest()[:16]
    bases = []
    if os.environ.get("NUMBA_CACHE_DIR"):
        bases.append(Path(os.environ["NUMBA_CACHE_DIR"]))
    bases.append(_HERE / "__pycache__")
    bases.append(Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "bezraster")
    for base in bases:
        if _writable(base):
            for old in base.glob(_PREFIX + "*"):  # other source versions
                if old.name != _PREFIX + digest:
                    shutil.rmtree(old, ignore_errors=True)
            return str(base / (_PREFIX + digest))
    return None


_CACHE_DIR = None if numba.core.config.DISABLE_JIT else _cache_dir()


def kernel(fn=None, *, inline: bool = False):
    """Compile ``fn`` as a numba kernel, cached on disk where possible.

    ``inline=True`` (as ``@kernel(inline=True)``) inlines the function into
    its callers at numba's level: no call, and above all no reference
    counting of the array arguments, which costs more than the arithmetic
    in the per-cell helpers of the scan converter.
    """
    if fn is None:
        return lambda f: kernel(f, inline=inline)
    options = {"nogil": True, "inline": "always" if inline else "never"}
    if _CACHE_DIR is None:
        return numba.njit(cache=False, **options)(fn)
    # numba picks a function's cache location when it is decorated, from
    # config.CACHE_DIR; set it for our kernels only and put it back.
    saved = numba.core.config.CACHE_DIR
    numba.core.config.CACHE_DIR = _CACHE_DIR
    try:
        return numba.njit(cache=True, **options)(fn)
    except Exception:  # no usable cache locator after all
        return numba.njit(cache=False, **options)(fn)
    finally:
        numba.core.config.CACHE_DIR = saved
