"""`python -m wheelset_hunting.cli COMMAND ...`, the same as `wheelset-hunting COMMAND ...`."""

from wheelset_hunting.cli import main

main()
