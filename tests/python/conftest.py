"""Shared fixtures: the built .fmu files (scripts/build_fmu.sh makes them before pytest runs).
No test imports this file: shared helpers live in the package (wheelset_hunting.paths,
wheelset_hunting.fmi_standard)."""

import os
import zipfile
from pathlib import Path

import pytest

from wheelset_hunting.paths import REPO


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
