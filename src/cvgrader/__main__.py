"""`python -m cvgrader` runs the cvgrade command."""

from cvgrader.cli import main

main()
