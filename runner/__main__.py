"""`python -m runner` is the `shelfbot` command."""

from runner.cli import main

main()
