"""The tools around the pipeline: the ``bezraster`` command and what only it uses.

- ``cli.py``: the command line (click); ``compare`` and ``figure`` load
  their commands from ``bezraster.compare.cli`` and ``bezraster.figures.cli``.
- Many inputs: ``many.py`` (``render_many``, also ``bezraster.render_many``),
  ``batch.py`` (plan, render and store jobs), ``workers.py`` (processes and
  signals), ``storage.py`` (paths and fsspec URLs), ``planning.py`` (job
  planning for URLs), ``dask_backend.py``, ``tiles.py`` and ``tile_run.py``
  (huge scenes as map tiles).
- ``warmup.py``: compiling the kernels ahead (``bezraster warm-up``, and the
  wheel build).
- ``example.py``: the built-in example scene; ``errors.py``: ``UsageError``.
- The benchmark: ``bench.py`` (runner and cold start), ``bench_scenes.py``,
  ``bench_paint.py``, ``bench_batch.py``.

Nothing in the pipeline (the package root, ``svg/``, ``kernels/``) imports
from here; ``import bezraster`` loads none of it (tests/test_imports.py).
"""
