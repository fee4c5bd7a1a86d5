"""The two errors a command line reports as one line and exit status 2, never as a traceback.

Everything else that escapes a command is a defect of this package and keeps its traceback.
"""

from __future__ import annotations


class UsageError(ValueError):
    """Bad input found after parsing (a value out of range, a file that is not an FMU, a
    combination of options that cannot run): the message says which input and why. A
    ValueError, as a bad value is to a caller in Python."""


class FmuRefused(Exception):
    """An FMU refused a call: the message is the FMU's own reason (what it logged), with the
    instance and the call, e.g. "wheelset: fmi2SetReal refused: chi must be >= 0 (got -5)"."""


def close_names(name: str, known) -> str:
    """'; close names: a, b' for those of `known` that look like `name` (a typo), else ''."""
    import difflib

    close = difflib.get_close_matches(name, sorted(known), n=4, cutoff=0.6)
    return f"; close names: {', '.join(close)}" if close else ""
