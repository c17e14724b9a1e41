"""``python -m bezraster``: the command line."""

from .cli import main

main()
