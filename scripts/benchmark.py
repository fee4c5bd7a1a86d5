#!/usr/bin/env python3
"""`wheelset-hunting benchmark` under its old name: the same options
(wheelset_hunting.cli.benchmark)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["benchmark", *sys.argv[1:]])
