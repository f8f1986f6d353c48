"""`python -m runner` is the `shelfbot` command."""

from runner.entry_point import main

main()
