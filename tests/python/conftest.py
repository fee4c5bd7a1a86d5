"""Shared fixtures: the built .fmu files (scripts/build_fmu.sh makes them before pytest runs)."""

import os
import re
import zipfile
from pathlib import Path

import fmpy
import pytest

from wheelset_hunting.paths import REPO

# The standard's headers, as fmpy ships them.
STANDARD_HEADERS = Path(fmpy.__file__).parent / "c-code"


def standard_functions(version):
    """The functions the standard's `fmi{version}Functions.h` declares (44 for FMI 2.0, 75 for
    FMI 3.0): every one a binary must export, whatever its capability flags say."""
    text = (STANDARD_HEADERS / f"fmi{version}Functions.h").read_text()
    return set(re.findall(rf"^\s*FMI{version}_Export\s+fmi{version}\w+TYPE\s+(fmi{version}\w+);",
                          text, re.M))


# Every function of both standards: what each library of this project exports.
FMI_FUNCTIONS = standard_functions(2) | standard_functions(3)


@pytest.fixture(scope="session")
def fmu_path():
    path = REPO / "build" / "WheelsetHunting.fmu"
    assert path.exists(), f"{path} is missing: run scripts/build_fmu.sh first"
    return str(path)


@pytest.fixture(scope="session")
def unpacked(fmu_path, tmp_path_factory):
    """The .fmu extracted once, for the low-level tests."""
    folder = tmp_path_factory.mktemp("fmu")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(folder)
    return folder


@pytest.fixture(scope="session")
def description(fmu_path):
    from fmpy import read_model_description

    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def frame_fmu():
    """The bogie-frame FMU; BOGIE_FRAME_FMU points the bogie tests at another one."""
    path = Path(os.environ.get("BOGIE_FRAME_FMU", REPO / "build" / "BogieFrame.fmu"))
    assert path.exists(), f"{path} is missing: run scripts/build_fmu.sh first"
    return path
