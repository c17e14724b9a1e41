"""``python -m bezraster``: the command line."""

from .tools.cli import run

run()
