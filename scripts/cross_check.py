#!/usr/bin/env python3
"""Writes the FMI cross-check layout for both FMUs, FMI 2.0 and FMI 3.0 editions (test FMUs,
references, inputs, and the results of fmpy, libcosim (2.0 only) and Ecos, marked passed
where they meet the rule), then validates it with fmpy's checks (the 3.0 rows included):
scripts/cross_check.py --out out/cross-check. fmpy's own
python -m fmpy.cross_check.validate_vendor_repo out/cross-check checks the 2.0 rows only."""

import argparse

from wheelset_hunting import cross_check


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default="out/cross-check")
    args = parser.parse_args()
    verdicts = cross_check.write(args.out, cross_check.models() + cross_check.models3())
    for (fmi, interface, importer, model), passed in sorted(verdicts.items()):
        print(f"FMI {fmi} {model:16s} {interface} {importer:9s} "
              f"{'passed' if passed else 'FAILED'}")
    fmus, results, problems = cross_check.validate(args.out)
    print(f"{fmus} test FMUs, {results} results, {len(problems)} problems")
    for problem in problems:
        print(problem)


if __name__ == "__main__":
    main()
