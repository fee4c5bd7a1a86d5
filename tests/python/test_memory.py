"""C masters against the FMU libraries, loaded with dlopen: 10,000 instantiate/step/free cycles
of each (tests/c/cycles.c), and a hostile master with both libraries in one process
(tests/c/hostile.c: foreign and stale FMU states and components, states left for
fmi2FreeInstance), under valgrind and under AddressSanitizer: no leak, no invalid access."""

import shutil
import subprocess
import zipfile

import pytest
from fmpy import read_model_description

from wheelset_hunting.paths import REPO

# Per FMU: an input to set to NaN, a parameter that must be > 0, two outputs, a calculated
# parameter.
PROBES = {
    "WheelsetHunting": ("v", "m0", "y", "E_diss", "v_crit_linear"),
    "BogieFrame": ("front_force_y", "mass", "front_y", "E_diss", "lateral_frequency"),
    "CarBody": ("front_frame_y", "mass", "front_pivot_y", "E_diss", "yaw_frequency"),
    "VehicleHunting": ("v", "carbody.mass", "front.lead.y", "E_diss", "v_crit_linear"),
}


VALGRIND = ["--leak-check=full", "--show-leak-kinds=definite,indirect,possible",
            "--errors-for-leak-kinds=definite,indirect,possible", "--error-exitcode=99"]


def compile_harness(name, directory, sanitize=False):
    path = directory / (name + ("-asan" if sanitize else ""))
    flags = ["-fsanitize=address", "-fno-omit-frame-pointer"] if sanitize else []
    subprocess.run(["cc", "-std=c11", "-O1", "-g", "-Wall", "-Werror", *flags,
                    "-I", str(REPO / "include"), str(REPO / "tests" / "c" / f"{name}.c"),
                    "-o", str(path), "-ldl", "-lm"], check=True)
    return path


@pytest.fixture(scope="module")
def harness(tmp_path_factory):
    return compile_harness("cycles", tmp_path_factory.mktemp("cycles"))


def unpack(fmu, directory):
    """The library and the description of an .fmu, unpacked into `directory`."""
    with zipfile.ZipFile(fmu) as z:
        z.extractall(directory)
    description = read_model_description(str(fmu))
    return directory / "binaries" / "linux64" / f"{description.modelIdentifier}.so", description


@pytest.fixture(scope="module")
def both_libraries(fmu_path, frame_fmu, tmp_path_factory):
    """(library, GUID) of the wheelset and of the frame, as arguments of hostile.c."""
    args = []
    for fmu in (fmu_path, frame_fmu):
        library, description = unpack(fmu, tmp_path_factory.mktemp("unpacked"))
        args += [str(library), description.guid]
    return args


def test_hostile_master_with_both_libraries_under_valgrind(both_libraries, tmp_path):
    valgrind = shutil.which("valgrind")
    assert valgrind, "valgrind is required (apt-get install valgrind)"
    hostile = compile_harness("hostile", tmp_path)
    run = subprocess.run([valgrind, *VALGRIND, str(hostile), *both_libraries, "200"],
                         capture_output=True, text=True, timeout=900)
    report = run.stdout + run.stderr
    assert run.returncode == 0, report
    assert "200 rounds, 0 unexpected results" in run.stdout, report
    assert "ERROR SUMMARY: 0 errors" in run.stderr, report
    assert "definitely lost: 0 bytes" in run.stderr or "All heap blocks were freed" in run.stderr, \
        report


def test_harnesses_under_address_sanitizer(both_libraries, fmu_path, tmp_path):
    """The same masters built with AddressSanitizer (its allocator and LeakSanitizer watch the
    libraries' heap: a double or invalid free, a use of freed memory through the C library,
    a leak at exit). The Rust code itself is instrumented by the fuzzers (tests/fuzz)."""
    hostile = compile_harness("hostile", tmp_path, sanitize=True)
    run = subprocess.run([str(hostile), *both_libraries, "200"], capture_output=True, text=True,
                         timeout=600, env={"ASAN_OPTIONS": "detect_leaks=1:abort_on_error=0"})
    assert run.returncode == 0, run.stdout + run.stderr
    assert "200 rounds, 0 unexpected results" in run.stdout
    assert "AddressSanitizer" not in run.stderr and "LeakSanitizer" not in run.stderr, run.stderr
    cycles = compile_harness("cycles", tmp_path, sanitize=True)
    wheelset, guid = both_libraries[0], both_libraries[1]
    description = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in description.modelVariables}
    states = sum(1 for v in description.modelVariables if v.derivative is not None)
    probes = [str(vr[name]) for name in PROBES["WheelsetHunting"]]
    run = subprocess.run([str(cycles), wheelset, guid, "2000", *probes, str(states),
                          str(description.numberOfEventIndicators)], capture_output=True,
                         text=True, timeout=600, env={"ASAN_OPTIONS": "detect_leaks=1"})
    assert run.returncode == 0, run.stdout + run.stderr
    assert "2000 cycles, 0 unexpected statuses" in run.stdout, run.stdout + run.stderr
    assert "Sanitizer" not in run.stderr, run.stderr


@pytest.mark.parametrize("model", sorted(PROBES))
def test_ten_thousand_cycles_under_valgrind(model, fmu_path, frame_fmu, harness, tmp_path):
    valgrind = shutil.which("valgrind")
    assert valgrind, "valgrind is required (apt-get install valgrind)"
    fmu = {"WheelsetHunting": fmu_path, "BogieFrame": str(frame_fmu)}.get(
        model, str(REPO / "build" / f"{model}.fmu"))
    with zipfile.ZipFile(fmu) as z:
        z.extractall(tmp_path)
    library = tmp_path / "binaries" / "linux64" / f"{model}.so"
    description = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in description.modelVariables}
    states = sum(1 for v in description.modelVariables if v.derivative is not None)
    probes = [str(vr[name]) for name in PROBES[model]]
    run = subprocess.run(
        [valgrind, *VALGRIND, str(harness), str(library), description.guid, "10000", *probes, str(states),
         str(description.numberOfEventIndicators)],
        capture_output=True, text=True, timeout=900)
    report = run.stdout + run.stderr
    assert run.returncode == 0, report
    assert "10000 cycles, 0 unexpected statuses" in run.stdout, report
    assert "ERROR SUMMARY: 0 errors" in run.stderr, report
    assert "definitely lost" not in run.stderr or "definitely lost: 0 bytes" in run.stderr, report
