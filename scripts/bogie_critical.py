#!/usr/bin/env python3
"""`wheelset-hunting bogie` under its old name: the same options
(wheelset_hunting.cli.bogie)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["bogie", *sys.argv[1:]])
