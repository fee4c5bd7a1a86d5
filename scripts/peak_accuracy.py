#!/usr/bin/env python3
"""`wheelset-hunting peak-accuracy` under its old name: the same options
(wheelset_hunting.cli.peak_accuracy)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["peak-accuracy", *sys.argv[1:]])
