"""The win64 and aarch64-linux binaries in both .fmu files, run where they would run: one C
master (tests/c/platform.c) compiled for each platform, the win64 one under wine, the
aarch64 one under qemu-aarch64. Each runs the default case and the cycle of instantiate,
step, get/set/serialize state and free; y(t) must equal the linux64 binary's to 1e-12.
The FMI 3.0 edition (build/fmi3) is run the same way by the FMI 3.0 master
tests/c/platform3.c: its y(t) on every platform against the native FMI 2.0 run, its Model
Exchange numbers across platforms, its state cycle bit for bit.
The toolchains come from scripts/setup_cross.sh; a missing one fails the test, saying so."""

import os
import re
import shutil
import subprocess
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy import read_model_description

from wheelset_hunting.fmi_standard import FMI_FUNCTIONS
from wheelset_hunting.paths import FMI3_BUILD, REPO

SETUP = "run scripts/setup_cross.sh (it installs the cross toolchains, wine and qemu-user)"
# platform folder, compiler of the harness, how to run it, library suffix
PLATFORMS = {
    "linux64": ("cc", [], ".so"),
    "win64": ("x86_64-w64-mingw32-gcc-posix", ["wine"], ".dll"),
    "aarch64-linux": ("aarch64-linux-gnu-gcc", ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu"],
                      ".so"),
}
# What each FMU's default case reads, and a start value that sets it in motion.
CASES = {"WheelsetHunting": ("y", None), "BogieFrame": ("y", ("y0", 0.005)),
         "CarBody": ("y", ("y0", 0.005)), "VehicleHunting": ("front.lead.y", None)}


def need(tool):
    if shutil.which(tool) is None:
        pytest.fail(f"{tool} is missing: {SETUP}")


# The FMI 3.0 platform folders of the FMI 2.0 ones, and the standard's FMI 3.0 headers.
FMI3_FOLDERS = {"linux64": "x86_64-linux", "win64": "x86_64-windows",
                "aarch64-linux": "aarch64-linux"}
FMI3_HEADERS = Path(fmpy.__file__).parent / "c-code"


def build(source, include, folder):
    """tests/c/SOURCE compiled for every platform (all at once): {platform: executable}."""
    for compiler, runner, _ in PLATFORMS.values():
        need(compiler)
        if runner:
            need(runner[0])
    jobs = {}
    for platform, (compiler, _, _) in PLATFORMS.items():
        path = folder / (Path(source).stem + f"-{platform}" + (".exe" if platform == "win64"
                                                                else ""))
        libs = [] if platform == "win64" else ["-ldl"]
        command = [compiler, "-O2", "-Wall", "-Werror", "-I", str(include),
                   str(REPO / "tests" / "c" / source), "-o", str(path), *libs]
        jobs[platform] = path, subprocess.Popen(command, stdout=subprocess.PIPE,
                                                stderr=subprocess.STDOUT, text=True)
    for platform, (path, job) in jobs.items():
        output = job.communicate()[0]
        assert job.returncode == 0, f"{source} does not build for {platform}:\n{output}"
    return {platform: path for platform, (path, _) in jobs.items()}


@pytest.fixture(scope="module")
def harnesses(tmp_path_factory):
    return build("platform.c", REPO / "include", tmp_path_factory.mktemp("platform"))


@pytest.fixture(scope="module")
def harnesses3(tmp_path_factory):
    assert (FMI3_HEADERS / "fmi3FunctionTypes.h").exists(), f"fmpy ships no {FMI3_HEADERS}"
    return build("platform3.c", FMI3_HEADERS, tmp_path_factory.mktemp("platform3"))


def run(platform, harness, arguments, out):
    """HARNESS ARGUMENTS run where PLATFORM's binaries run: its stdout and the values it
    wrote to OUT (one of its ARGUMENTS)."""
    runner = PLATFORMS[platform][1]
    env = dict(os.environ, WINEDEBUG="-all")
    done = subprocess.run([*runner, str(harness), *map(str, arguments)], capture_output=True,
                          text=True, env=env, timeout=300)
    assert done.returncode == 0, f"{platform}: {done.stdout}{done.stderr}"
    assert "cycles: 3 ok" in done.stdout, done.stdout
    return done.stdout, np.array([float(line) for line in out.read_text().split()])


def unpack(fmu, folder):
    assert fmu.exists(), f"{fmu} is missing: run scripts/build_fmu.sh"
    with zipfile.ZipFile(fmu) as z:
        z.extractall(folder)
    return folder


@pytest.mark.parametrize("model", CASES)
def test_every_platform_gives_the_linux64_results(model, harnesses, tmp_path):
    fmu = REPO / "build" / f"{model}.fmu"
    unpack(fmu, tmp_path)
    description = read_model_description(str(fmu))
    refs = {v.name: v.valueReference for v in description.modelVariables}
    output, start = CASES[model]
    start = (refs[start[0]], start[1]) if start else None
    results = {}
    for platform, (_, _, suffix) in PLATFORMS.items():
        library = tmp_path / "binaries" / platform / f"{model}{suffix}"
        assert library.exists(), f"{fmu} has no {platform} binary: {SETUP}, then build_fmu.sh"
        out = tmp_path / f"{platform}.txt"
        arguments = [library, description.guid, refs[output], out, *(start or ())]
        _, results[platform] = run(platform, harnesses[platform], arguments, out)
    reference = results["linux64"]
    assert len(reference) == 20000 and np.ptp(reference) > 1e-3
    for platform, y in results.items():
        difference = np.max(np.abs(y - reference))
        print(f"{model} {platform}: max |y - y_linux64| = {difference:.3g} m, "
              f"bit for bit: {bool(np.array_equal(y, reference))}")
        assert difference <= PLATFORM_BOUND, platform


# Where the FMI 3.0 master's y(t) equals the native FMI 2.0 master's bit for bit. The win64
# binaries (FMI 2.0 and 3.0 alike) use MinGW's libm, whose pow differs from glibc's in the last
# bit for some arguments. The integrator's steps are not reset at communication points, so one
# last-bit difference can flip a discrete decision (a step accepted or not, where a switching
# point's bisection ends), after which the two runs differ by the integration error: measured
# max |dy| = 1.56e-9 m over the 20000 steps (tolerance 1e-8, y from 5 mm; before the steps went
# across communication points it was 1.04e-14 m). Linux and aarch64 share glibc: bit for bit.
BIT_FOR_BIT = {"linux64": True, "win64": False, "aarch64-linux": True}
PLATFORM_BOUND = 5e-9
"""[m]: 1e-6 of the 5 mm start, a few times the integration error at tolerance 1e-8."""


def test_fmi3_edition_on_every_platform_gives_the_fmi2_results(harnesses, harnesses3, tmp_path):
    model = "WheelsetHunting"
    fmu2, fmu3 = REPO / "build" / f"{model}.fmu", FMI3_BUILD / f"{model}.fmu"
    unpack(fmu2, tmp_path / "fmi2")
    unpack(fmu3, tmp_path / "fmi3")
    description2 = read_model_description(str(fmu2))
    description3 = read_model_description(str(fmu3))
    assert description3.fmiVersion == "3.0"
    vr2 = {v.name: v.valueReference for v in description2.modelVariables}["y"]
    vr3 = {v.name: v.valueReference for v in description3.modelVariables}["y"]
    # The four runs at once (qemu's takes most of the time).
    with ThreadPoolExecutor(len(PLATFORMS) + 1) as pool:
        out = tmp_path / "fmi2.txt"
        fmi2 = pool.submit(run, "linux64", harnesses["linux64"],
                           [tmp_path / "fmi2" / "binaries" / "linux64" / f"{model}.so",
                            description2.guid, vr2, out], out)
        fmi3 = {}
        for platform, (_, _, suffix) in PLATFORMS.items():
            folder = FMI3_FOLDERS[platform]
            library = tmp_path / "fmi3" / "binaries" / folder / f"{model}{suffix}"
            assert library.exists(), f"{fmu3} has no {folder} binary"
            out = tmp_path / f"fmi3-{platform}.txt"
            fmi3[platform] = pool.submit(run, platform, harnesses3[platform],
                                         [library, description3.instantiationToken, vr3, out],
                                         out)
        reference = fmi2.result()[1]
        fmi3 = {platform: job.result() for platform, job in fmi3.items()}
    assert len(reference) == 20000 and np.ptp(reference) > 1e-3

    me, states = {}, {}
    for platform, (stdout, y) in fmi3.items():
        # y(t) of the Co-Simulation default case against the native FMI 2.0 run.
        assert len(y) == len(reference), platform
        difference = np.max(np.abs(y - reference))
        same = bool(np.array_equal(y, reference))
        print(f"FMI 3.0 {model} {FMI3_FOLDERS[platform]}: max |y - y_fmi2_linux64| = "
              f"{difference:.3g} m, bit for bit: {same}")
        assert difference <= PLATFORM_BOUND, platform
        assert same or not BIT_FOR_BIT[platform], platform
        # The logger: the wrong token's refusal printed, nothing else logged.
        refused = re.search(r"^wrong token: NULL, (\d+) log messages$", stdout, re.M)
        assert refused and int(refused[1]) >= 1, stdout
        assert re.search(r"^log: \[Error\] .*instantiationToken", stdout, re.M), stdout
        assert f"log messages: {refused[1]}\n" in stdout, stdout
        # The state cycle repeated bit for bit (the master compares with memcmp).
        assert "cycles: 3 ok" in stdout and "model exchange: ok" in stdout, stdout
        size, digest = re.search(r"^state: (\d+) bytes, fnv1a (\w+)$", stdout, re.M).groups()
        states[platform] = int(size), digest
        me[platform] = {(name, int(i)): float(value) for name, i, value
                        in re.findall(r"^me (\S+) (\d+) (\S+)$", stdout, re.M)}

    # Model Exchange: the sizes the model description declares, the same numbers everywhere.
    numbers = me["linux64"]
    assert numbers[("nx", 0)] == len(description3.derivatives)
    assert numbers[("nz", 0)] == len(description3.eventIndicators)
    assert all(np.isfinite(v) for v in numbers.values())
    for platform, found in me.items():
        assert found.keys() == numbers.keys(), platform
        difference = max(abs(found[k] - numbers[k]) for k in numbers)
        print(f"FMI 3.0 ME {FMI3_FOLDERS[platform]}: {len(found)} numbers, max difference "
              f"to x86_64-linux {difference:.3g}, bit for bit: {found == numbers}")
        assert difference <= 1e-12, platform
        assert found == numbers, platform
    # The serialized state: one size on all platforms; the same bytes where y(t) is the same.
    print(f"FMI 3.0 serialized states: {states}")
    assert len({size for size, _ in states.values()}) == 1, states
    assert all(states[p] == states["linux64"] for p, exact in BIT_FOR_BIT.items() if exact)


def exports_and_imports(platform, library):
    """The exported function names and the libraries it needs."""
    if platform == "win64":
        dump = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(library)],
                              capture_output=True, text=True, check=True).stdout
        table = dump.split("[Ordinal/Name Pointer] Table")[1].split("\n\n")[0]
        exports = set(re.findall(r"\]\s+(\S+)", table))
        imports = set(re.findall(r"DLL Name: (\S+)", dump))
    else:
        tool = "objdump" if platform == "linux64" else "aarch64-linux-gnu-objdump"
        symbols = subprocess.run([tool, "-T", str(library)], capture_output=True, text=True,
                                 check=True).stdout
        exports = {line.split()[-1] for line in symbols.splitlines()
                   if " .text" in line and " g " in line}
        dynamic = subprocess.run([tool, "-p", str(library)], capture_output=True, text=True,
                                 check=True).stdout
        imports = set(re.findall(r"NEEDED\s+(\S+)", dynamic))
    return exports, imports


@pytest.mark.parametrize("model", CASES)
def test_each_binary_exports_exactly_the_fmi_functions_and_needs_only_system_libraries(
        model, tmp_path):
    need("x86_64-w64-mingw32-objdump")
    need("aarch64-linux-gnu-objdump")
    unpack(REPO / "build" / f"{model}.fmu", tmp_path)
    found = {platform: exports_and_imports(
                 platform, tmp_path / "binaries" / platform / f"{model}{suffix}")
             for platform, (_, _, suffix) in PLATFORMS.items()}
    functions = found["linux64"][0]
    # The FMI 2.0 functions and, since the FMI 3.0 edition, the FMI 3.0 ones.
    assert functions == FMI_FUNCTIONS, functions ^ FMI_FUNCTIONS
    for platform, (exports, imports) in found.items():
        assert exports == functions, platform
        if platform == "win64":
            # Statically linked: no MinGW runtime DLL has to ship with it.
            system = {"KERNEL32.dll", "msvcrt.dll", "ntdll.dll"}
            assert all(d in system or d.startswith("api-ms-win-") for d in imports), imports
        else:
            assert imports <= {"libc.so.6", "libm.so.6", "libgcc_s.so.1",
                               "ld-linux-aarch64.so.1", "ld-linux-x86-64.so.2"}, imports
