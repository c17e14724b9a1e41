"""numba kernels: plain loops over numpy arrays, no input checks.

Callers (the modules one level up) validate and clip their inputs first;
see ``_jit.py`` for how kernels are compiled and cached.
"""
