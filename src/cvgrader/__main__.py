"""`python -m cvgrader` runs the cvgrade command."""

from .cli import main

main()
