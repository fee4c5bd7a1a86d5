"""What the subcommands share: option types, the FMU options, defaults taken from the code
that owns them (a dataclass field, a function's keyword), hidden aliases of old spellings."""

from __future__ import annotations

import argparse
import dataclasses
import inspect
import math
from pathlib import Path


from wheelset_hunting.errors import FmuRefused, UsageError  # noqa: F401 (the commands' errors)


def existing_file(text: str) -> Path:
    """An input file that must exist (a binary, a CSV): a clear error naming it if not."""
    path = Path(text)
    if not path.is_file():
        raise argparse.ArgumentTypeError(
            f"{path} does not exist (scripts/build_fmu.sh builds the FMUs)")
    return path


def fmu_file(text: str) -> Path:
    """An FMU that must exist and be one (a zip with a modelDescription.xml)."""
    from wheelset_hunting.fmu import fmu_problem

    problem = fmu_problem(text)
    if problem:
        raise argparse.ArgumentTypeError(problem)
    return Path(text)


def number(kind=float, *, above=None, at_least=None, at_most=None, why: str = ""):
    """An option type: a finite number of `kind` (NaN and inf never mean a setting), within
    the bounds given; `why` ends the message of a value out of them. The one place of the
    command line's checks of numbers; ranges of FMU variables are the FMU's to check."""

    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected {'a whole number' if kind is int else 'a number'}, got {text!r}") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
        for bound, sign, outside in ((above, ">", lambda b: value <= b),
                                     (at_least, ">=", lambda b: value < b),
                                     (at_most, "<=", lambda b: value > b)):
            if bound is not None and outside(bound):
                raise argparse.ArgumentTypeError(
                    f"must be {sign} {bound:g}, got {text}" + (f" ({why})" if why else ""))
        return value

    parse.__name__ = kind.__name__  # what argparse names in its own messages
    return parse


finite = number()
positive = number(above=0)
count = number(int, at_least=1)


def number_list(item=finite):
    """Comma-separated numbers of the type `item`: '50,100' -> [50.0, 100.0]; an empty list
    or an empty entry ('--chi ,,') is an error, never the default."""

    def parse(text: str) -> list:
        parts = [x.strip() for x in text.split(",")]
        if not any(parts) or not all(parts):
            raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}")
        try:
            return [item(x) for x in parts]
        except argparse.ArgumentTypeError as error:
            raise argparse.ArgumentTypeError(
                f"{error} in {text!r}" if len(parts) > 1 else str(error)) from None

    return parse


float_list = number_list()


def checked_number(value, what: str, positive: bool = False) -> float:
    """`value` as a float under the command line's checks of `finite` or `positive`, or a
    UsageError naming `what`: the same limits for callers in Python."""
    parse = globals()["positive" if positive else "finite"]
    try:
        return parse(repr(float(value)))
    except argparse.ArgumentTypeError as error:
        raise UsageError(f"{what}: {error}") from None


def name_list(text: str) -> list[str]:
    """Comma-separated names: 'a,b' -> ['a', 'b']; empty ones ('--laws ,') are an error."""
    names = [x.strip() for x in text.split(",")]
    if not all(names):
        raise argparse.ArgumentTypeError(f"expected comma-separated names, got {text!r}")
    return names


def fmu_argument(parser, default: Path, what: str, flag: str = "--fmu", aliases=()):
    """An FMU option: checked to be an FMU when the command runs (its default too), never
    when only the help is asked for."""
    parser.add_argument(flag, type=fmu_file, default=str(default), metavar="FILE",
                        help=f"{what} (default: %(default)s)")
    alias(parser, *aliases, dest=flag.lstrip("-").replace("-", "_"), type=fmu_file)


def number_argument(parser, flag: str, default, what: str, type=float, aliases=()):
    """A number option whose help ends with its default."""
    parser.add_argument(flag, type=type, default=default, help=f"{what} (default: %(default)s)")
    alias(parser, *aliases, dest=flag.lstrip("-").replace("-", "_"), type=type)


def alias(parser, *flags, dest: str, **kwargs):
    """Old spellings of an option, still accepted but not shown in the help."""
    if flags:
        parser.add_argument(*flags, dest=dest, default=argparse.SUPPRESS, help=argparse.SUPPRESS,
                            **kwargs)


def method_argument(parser):
    """`--method` of the studies (`study.options.METHODS`, the default first): the hunting
    branch continued on the FMU, or settling simulations and bisection, the cross-check."""
    from wheelset_hunting.study.options import METHODS

    parser.add_argument("--method", choices=list(METHODS), default=next(iter(METHODS)),
                        help="; ".join(f"{k}: {v}" for k, v in METHODS.items())
                        + " (default: %(default)s)")


def field_default(cls, name: str):
    """The default of a dataclass field (so that a command states no default twice)."""
    field = next(f for f in dataclasses.fields(cls) if f.name == name)
    if field.default is not dataclasses.MISSING:
        return field.default
    return field.default_factory()


def keyword_default(function, name: str):
    """The default of a function's keyword argument."""
    return inspect.signature(function).parameters[name].default
