"""Exceptions the tools share: a leaf module."""


class UsageError(Exception):
    """Bad options or inputs, found before anything is rendered (exit status 2)."""
