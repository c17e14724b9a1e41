"""Shared pytest set-up.

- The --regen-goldens option (see goldens/support.py), and --regen-figures
  (rewrites docs/figures/*.png, see test_figures.py).
- Under CI (CI=true), hypothesis runs derandomized: the same examples on
  every run, so a submission's result does not depend on luck.  Local runs
  stay random and keep exploring; a failure found there is replayed from
  the example database and fixed, not hidden.
"""

import os

from hypothesis import settings

from goldens.support import add_options as _golden_options


def pytest_addoption(parser):
    _golden_options(parser)
    parser.addoption("--regen-figures", action="store_true", default=False,
                     help="rewrite docs/figures/*.png from the current figures")


settings.register_profile("ci", derandomize=True)
if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
    settings.load_profile("ci")
