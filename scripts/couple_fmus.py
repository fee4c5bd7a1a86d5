#!/usr/bin/env python3
"""`wheelset-hunting couple` under its old name: the same options
(wheelset_hunting.cli.couple)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["couple", *sys.argv[1:]])
