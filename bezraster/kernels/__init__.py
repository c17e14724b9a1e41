"""numba kernels: plain loops over numpy arrays, no input checks.

Callers (the modules one level up) validate and clip their inputs first;
see ``_jit.py`` for how kernels are compiled and cached.
"""

#: numba's options for every kernel (with "inline" per kernel: _jit.kernel).
#: Here, not in the loaders, because this file counts in the digest of the
#: kernel sources (_aot.source_digest): changed options, fresh caches.
OPTIONS = {"nopython": True, "nogil": True}
