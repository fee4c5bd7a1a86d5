"""`wheelset-hunting`: the one command line of the Python tools, a subcommand per job.

Each subcommand is a module of this package with a docstring (its description; the first
line is its summary in `wheelset-hunting --help`), `add_arguments(parser)` and `run(args)`.
Building the parser imports no heavy module (fmpy, dask, matplotlib, scipy, pandas) and reads
no FMU: `run` imports what it needs, and defaults that are the FMU's start values are read
there. The scripts/*.py files are shims that call `main` with their subcommand.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from wheelset_hunting.errors import FmuRefused, UsageError


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line, `PROG: error: MESSAGE`, and exit status
    2 (argparse's own print the usage first; `--help` still shows it)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")

COMMANDS = {
    "simulate": "simulate",
    "study": "study",
    "map": "study_map",
    "contact": "contact",
    "bogie": "bogie",
    "cosim": "cosim",
    "couple": "couple",
    "ssp": "ssp",
    "compare-masters": "compare_masters",
    "cross-check": "cross_check",
    "track": "track",
    "benchmark": "benchmark",
    "study-benchmark": "study_benchmark",
    "peak-accuracy": "peak_accuracy",
    "continue": "continuation",
    "vehicle": "vehicle",
}
"""Subcommand: its module in wheelset_hunting.cli."""


def build_parser() -> argparse.ArgumentParser:
    """The parser of `wheelset-hunting` with every subcommand."""
    parser = Parser(
        prog="wheelset-hunting", description=__doc__.split("\n\n")[0],
        epilog="`wheelset-hunting COMMAND --help` describes each command and its options.")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                     parser_class=Parser)
    for name, module_name in COMMANDS.items():
        module = importlib.import_module(f"wheelset_hunting.cli.{module_name}")
        summary = module.__doc__.strip().split("\n\n")[0].replace("\n", " ")
        sub = commands.add_parser(name, help=summary, description=module.__doc__,
                                  formatter_class=argparse.RawDescriptionHelpFormatter)
        module.add_arguments(sub)
        sub.set_defaults(_run=module.run, _parser=sub)
    return parser


def main(argv=None) -> None:
    """Parses `argv` (default: the command line) and runs the subcommand. Returns None, so that
    the console script exits 0 (what a subcommand's `run` returns is for callers in Python)."""
    args = build_parser().parse_args(sys.argv[1:] if argv is None else argv)
    run, parser = args._run, args._parser
    del args._run, args._parser, args.command
    try:
        run(args)
    except (UsageError, FmuRefused) as error:
        parser.error(str(error))
