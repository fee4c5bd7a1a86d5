#!/usr/bin/env python3
"""`wheelset-hunting simulate` under its old name: the same options
(wheelset_hunting.cli.simulate)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["simulate", *sys.argv[1:]])
