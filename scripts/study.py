#!/usr/bin/env python3
"""`wheelset-hunting study`, `map` and `contact` under their old name:

  study.py --out DIR [...]           wheelset-hunting study --out DIR [...]
  study.py map --out DIR [...]       wheelset-hunting map --out DIR [...]
  study.py contact --out DIR [...]   wheelset-hunting contact --out DIR [...]
"""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    args = sys.argv[1:]
    if args and args[0] in ("map", "contact"):
        main(args)
    else:
        main(["study", *args])
