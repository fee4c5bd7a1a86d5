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


@pytest.fixture
def expect_refusal(tmp_path):
    """`expect_refusal(argv, reason)` runs `wheelset-hunting ARGV` as a user would (its own
    process, a clean environment, an empty temporary folder of its own, an empty working
    folder) and asserts what every bad argument must give: exit status 2, exactly one line on
    stderr that contains `reason` (the FMU's own words where the FMU refused), no traceback,
    and nothing left in the temporary folder. Returns that line."""
    import subprocess
    import sys

    entry_point = Path(sys.executable).parent / "wheelset-hunting"
    count = iter(range(1_000_000))

    def run(argv, reason, timeout=120):
        n = next(count)
        scratch, work = tmp_path / f"tmp{n}", tmp_path / f"work{n}"
        scratch.mkdir()
        work.mkdir()
        env = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "TMPDIR": str(scratch),
               "MPLBACKEND": "Agg"}
        done = subprocess.run([str(entry_point), *map(str, argv)], capture_output=True,
                              text=True, env=env, cwd=work, timeout=timeout)
        lines = done.stderr.splitlines()
        assert done.returncode == 2, (argv, done.returncode, done.stderr[-2000:])
        assert "Traceback" not in done.stderr, (argv, done.stderr[-2000:])
        assert len(lines) == 1, (argv, lines)
        assert reason in lines[0], (argv, lines[0])
        assert not list(scratch.iterdir()), (argv, sorted(p.name for p in scratch.iterdir()))
        return lines[0]

    return run
