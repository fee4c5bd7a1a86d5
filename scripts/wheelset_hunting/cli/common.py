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
    """An input file that must exist (an FMU, a binary): a clear error naming it if not."""
    path = Path(text)
    if not path.is_file():
        raise argparse.ArgumentTypeError(
            f"{path} does not exist (scripts/build_fmu.sh builds the FMUs)")
    return path


def float_list(text: str) -> list[float]:
    """Comma-separated numbers: '50,100' -> [50.0, 100.0]."""
    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}") from None


def number_problem(value: float, positive: bool = False) -> str | None:
    """What is wrong with a number given as input, or None: NaN and infinity never describe a
    speed, a step or a time, and a step or an end time of 0 or less cannot run."""
    if not math.isfinite(value):
        return f"expected a finite number, got {value!r}"
    if positive and not value > 0:
        return f"expected a number > 0, got {value!r}"
    return None


def checked_number(value, what: str, positive: bool = False) -> float:
    """`value` as a float, or a UsageError naming `what` (for callers in Python, the same
    limits as the command line's `Number`)."""
    value = float(value)
    problem = number_problem(value, positive)
    if problem:
        raise UsageError(f"{what}: {problem}")
    return value


class Number:
    """An option type: a finite number (> 0 if `positive`); with `many`, a non-empty
    comma-separated list of them."""

    def __init__(self, positive: bool = False, many: bool = False):
        self.positive, self.many = positive, many
        self.__name__ = "number list" if many else "number"  # argparse names the type by it

    def __call__(self, text: str):
        parts = text.split(",") if self.many else [text]
        if self.many and not all(p.strip() for p in parts):
            raise argparse.ArgumentTypeError(
                f"expected comma-separated numbers, got {text!r} (an empty item)")
        numbers = []
        for part in parts:
            try:
                value = float(part)
            except ValueError:
                raise argparse.ArgumentTypeError(f"expected a number, got {part!r}") from None
            problem = number_problem(value, self.positive)
            if problem:
                raise argparse.ArgumentTypeError(problem)
            numbers.append(value)
        return numbers if self.many else numbers[0]


def name_list(text: str) -> list[str]:
    """Comma-separated names: 'a,b' -> ['a', 'b']."""
    return [x for x in text.split(",") if x]


def fmu_argument(parser, default: Path, what: str, flag: str = "--fmu", aliases=()):
    """An FMU (or other input file) option: checked to exist when the command runs (its
    default too), never when only the help is asked for."""
    parser.add_argument(flag, type=existing_file, default=str(default), metavar="FILE",
                        help=f"{what} (default: %(default)s)")
    alias(parser, *aliases, dest=flag.lstrip("-").replace("-", "_"), type=existing_file)


def number_argument(parser, flag: str, default, what: str, type=float, aliases=()):
    """A number option whose help ends with its default."""
    parser.add_argument(flag, type=type, default=default, help=f"{what} (default: %(default)s)")
    alias(parser, *aliases, dest=flag.lstrip("-").replace("-", "_"), type=type)


def alias(parser, *flags, dest: str, **kwargs):
    """Old spellings of an option, still accepted but not shown in the help."""
    if flags:
        parser.add_argument(*flags, dest=dest, default=argparse.SUPPRESS, help=argparse.SUPPRESS,
                            **kwargs)


def field_default(cls, name: str):
    """The default of a dataclass field (so that a command states no default twice)."""
    field = next(f for f in dataclasses.fields(cls) if f.name == name)
    if field.default is not dataclasses.MISSING:
        return field.default
    return field.default_factory()


def keyword_default(function, name: str):
    """The default of a function's keyword argument."""
    return inspect.signature(function).parameters[name].default
