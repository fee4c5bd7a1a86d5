#!/usr/bin/env python3
"""`wheelset-hunting cross-check` under its old name: the same options
(wheelset_hunting.cli.cross_check)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["cross-check", *sys.argv[1:]])
