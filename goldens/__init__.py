"""The golden scenes (goldens/cases/<kind>/, layout.py) and the tools that make their references.

Run the tools from the repository root as modules, e.g.
``python -m goldens.generate --exact-stale``: nothing here imports bezraster's
geometry (Skia draws the references, ``bezraster.testing.oracle`` computes
the exact ones).
"""
