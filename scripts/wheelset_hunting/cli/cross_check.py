"""Write and validate the FMI cross-check layout for both FMUs, FMI 2.0 and 3.0 editions.

Writes the test FMUs, references, inputs, and the results of fmpy, libcosim (2.0 only) and
Ecos, marked passed where they meet the rule, then validates the folder with fmpy's checks
(the 3.0 rows included). fmpy's own `python -m fmpy.cross_check.validate_vendor_repo OUT`
checks the 2.0 rows only.
"""

from __future__ import annotations

from pathlib import Path


def add_arguments(parser):
    parser.add_argument("--out", type=Path, default=Path("out/cross-check"),
                        help="folder of the cross-check layout (default: %(default)s)")


def run(args):
    from wheelset_hunting import cross_check

    verdicts = cross_check.write(args.out, cross_check.models() + cross_check.models3())
    for (fmi, interface, importer, model), passed in sorted(verdicts.items()):
        print(f"FMI {fmi} {model:16s} {interface} {importer:9s} "
              f"{'passed' if passed else 'FAILED'}")
    fmus, results, problems = cross_check.validate(args.out)
    print(f"{fmus} test FMUs, {results} results, {len(problems)} problems")
    for problem in problems:
        print(problem)
