#!/usr/bin/env python3
"""`wheelset-hunting study-benchmark` under its old name: the same options
(wheelset_hunting.cli.study_benchmark)."""

import sys

from wheelset_hunting.cli import main

if __name__ == "__main__":
    main(["study-benchmark", *sys.argv[1:]])
