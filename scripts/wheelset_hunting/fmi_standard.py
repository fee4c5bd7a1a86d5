"""The functions the FMI standards declare, read from the standard's headers that fmpy ships:
every one a binary of this project must export, whatever its capability flags say."""

from __future__ import annotations

import re
from pathlib import Path

import fmpy

STANDARD_HEADERS = Path(fmpy.__file__).parent / "c-code"
"""The standard's headers, as fmpy ships them."""


def standard_functions(version: int) -> set[str]:
    """The functions the standard's `fmi{version}Functions.h` declares (44 for FMI 2.0, 75 for
    FMI 3.0)."""
    text = (STANDARD_HEADERS / f"fmi{version}Functions.h").read_text()
    return set(re.findall(rf"^\s*FMI{version}_Export\s+fmi{version}\w+TYPE\s+(fmi{version}\w+);",
                          text, re.M))


FMI_FUNCTIONS = frozenset(standard_functions(2) | standard_functions(3))
"""Every function of both standards: what each library of this project exports."""
