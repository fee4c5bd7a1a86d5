#!/usr/bin/env python3
"""`wheelset-hunting cosim` under its old name: the same options
(wheelset_hunting.cli.cosim)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["cosim", *sys.argv[1:]])
