#!/usr/bin/env python3
"""`wheelset-hunting ssp` under its old name: the same options
(wheelset_hunting.cli.ssp)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["ssp", *sys.argv[1:]])
