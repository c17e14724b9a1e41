"""Shared pytest set-up: the --regen-goldens option (see golden_support)."""

from golden_support import add_options as pytest_addoption  # noqa: F401
