"""Shared pytest set-up.

- The --regen-goldens option (see golden_support).
- Under CI (CI=true), hypothesis runs derandomized: the same examples on
  every run, so a submission's result does not depend on luck.  Local runs
  stay random and keep exploring; a failure found there is replayed from
  the example database and fixed, not hidden.
"""

import os

from hypothesis import settings

from golden_support import add_options as pytest_addoption  # noqa: F401

settings.register_profile("ci", derandomize=True)
if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
    settings.load_profile("ci")
