#!/usr/bin/env python3
"""Writes the FMI cross-check layout for both FMUs (test FMUs, references, inputs, and the
results of fmpy, libcosim and Ecos, marked passed where they meet the rule):
scripts/cross_check.py --out out/cross-check; then
python -m fmpy.cross_check.validate_vendor_repo out/cross-check."""

import argparse

from wheelset_hunting import cross_check


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default="out/cross-check")
    args = parser.parse_args()
    verdicts = cross_check.write(args.out, cross_check.models())
    for (interface, importer, model), passed in sorted(verdicts.items()):
        print(f"{model:16s} {interface} {importer:9s} {'passed' if passed else 'FAILED'}")


if __name__ == "__main__":
    main()
