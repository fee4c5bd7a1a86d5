#!/usr/bin/env python3
"""`wheelset-hunting track` under its old name: the same options
(wheelset_hunting.cli.track)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["track", *sys.argv[1:]])
