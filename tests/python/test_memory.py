"""10,000 instantiate/step/free cycles of each FMU's library, loaded with dlopen by a C master
(tests/c/cycles.c), under valgrind: no leak, no invalid access."""

import shutil
import subprocess
import zipfile

import pytest
from fmpy import read_model_description

from conftest import REPO

# Per FMU: an input to set to NaN, a parameter that must be > 0, two outputs, a calculated
# parameter.
PROBES = {
    "WheelsetHunting": ("v", "m0", "y", "E_diss", "v_crit_linear"),
    "BogieFrame": ("front_force_y", "mass", "front_y", "E_diss", "lateral_frequency"),
}


@pytest.fixture(scope="module")
def harness(tmp_path_factory):
    path = tmp_path_factory.mktemp("cycles") / "cycles"
    subprocess.run(["cc", "-std=c11", "-O1", "-g", "-Wall", "-Werror", "-I", str(REPO / "include"),
                    str(REPO / "tests" / "c" / "cycles.c"), "-o", str(path), "-ldl", "-lm"],
                   check=True)
    return path


@pytest.mark.parametrize("model", sorted(PROBES))
def test_ten_thousand_cycles_under_valgrind(model, fmu_path, frame_fmu, harness, tmp_path):
    valgrind = shutil.which("valgrind")
    assert valgrind, "valgrind is required (apt-get install valgrind)"
    fmu = fmu_path if model == "WheelsetHunting" else str(frame_fmu)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(tmp_path)
    library = tmp_path / "binaries" / "linux64" / f"{model}.so"
    description = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in description.modelVariables}
    states = sum(1 for v in description.modelVariables if v.derivative is not None)
    probes = [str(vr[name]) for name in PROBES[model]]
    run = subprocess.run(
        [valgrind, "--leak-check=full", "--show-leak-kinds=definite,indirect,possible",
         "--errors-for-leak-kinds=definite,indirect,possible", "--error-exitcode=99",
         str(harness), str(library), description.guid, "10000", *probes, str(states),
         str(description.numberOfEventIndicators)],
        capture_output=True, text=True, timeout=900)
    report = run.stdout + run.stderr
    assert run.returncode == 0, report
    assert "10000 cycles, 0 unexpected statuses" in run.stdout, report
    assert "ERROR SUMMARY: 0 errors" in run.stderr, report
    assert "definitely lost" not in run.stderr or "definitely lost: 0 bytes" in run.stderr, report
