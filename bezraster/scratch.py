"""The dense sweep's accumulation buffer, pooled per thread: a leaf module.

kernels/scan.py's sweep_dense accumulates into a buffer that it leaves all
zero; the Canvas and its layers reuse it across fills and canvases of one
thread, since fresh memory costs a page fault per 4 KiB on first touch, as
much as the sweep itself.  Buffers over SCRATCH_KEEP_BYTES are not kept.
"""

from __future__ import annotations

import threading

import numpy as np

SCRATCH_KEEP_BYTES = 64 << 20
_scratch_pool = threading.local()


def scratch() -> np.ndarray:
    """This thread's kept buffer (all zero), or an empty one for the kernel to grow."""
    buf = getattr(_scratch_pool, "buffer", None)
    return buf if buf is not None else np.zeros(0)


def keep_scratch(buf: np.ndarray) -> None:
    """Keep the kernel's buffer (returned all zero) for the next fill of this thread."""
    if buf.nbytes <= SCRATCH_KEEP_BYTES:
        _scratch_pool.buffer = buf


def grow_scratch(size: int) -> None:
    """Keep a zeroed buffer of ``size`` float64s for the next fill of this
    thread (the kernels that report the size they wanted instead of
    returning their buffer: kernels/fill.py fill_checked)."""
    if size and size * 8 <= SCRATCH_KEEP_BYTES:
        _scratch_pool.buffer = np.zeros(size)
