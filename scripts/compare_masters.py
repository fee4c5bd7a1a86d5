#!/usr/bin/env python3
"""`wheelset-hunting compare-masters` under its old name: the same options
(wheelset_hunting.cli.compare_masters)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["compare-masters", *sys.argv[1:]])
