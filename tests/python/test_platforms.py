"""The win64 and aarch64-linux binaries in both .fmu files, run where they would run: one C
master (tests/c/platform.c) compiled for each platform, the win64 one under wine, the
aarch64 one under qemu-aarch64. Each runs the default case and the cycle of instantiate,
step, get/set/serialize state and free; y(t) must equal the linux64 binary's to 1e-12.
The toolchains come from scripts/setup_cross.sh; a missing one fails the test, saying so."""

import os
import re
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description

from wheelset_hunting.paths import REPO

SETUP = "run scripts/setup_cross.sh (it installs the cross toolchains, wine and qemu-user)"
# platform folder, compiler of the harness, how to run it, library suffix
PLATFORMS = {
    "linux64": ("cc", [], ".so"),
    "win64": ("x86_64-w64-mingw32-gcc-posix", ["wine"], ".dll"),
    "aarch64-linux": ("aarch64-linux-gnu-gcc", ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu"],
                      ".so"),
}
# What each FMU's default case reads, and a start value that sets it in motion.
CASES = {"WheelsetHunting": ("y", None), "BogieFrame": ("y", ("y0", 0.005))}


def need(tool):
    if shutil.which(tool) is None:
        pytest.fail(f"{tool} is missing: {SETUP}")


@pytest.fixture(scope="module")
def harnesses(tmp_path_factory):
    folder = tmp_path_factory.mktemp("platform")
    built = {}
    for platform, (compiler, runner, _) in PLATFORMS.items():
        need(compiler)
        if runner:
            need(runner[0])
        path = folder / f"platform-{platform}"
        libs = [] if platform == "win64" else ["-ldl"]
        subprocess.run([compiler, "-O2", "-Wall", "-Werror", "-I", str(REPO / "include"),
                        str(REPO / "tests" / "c" / "platform.c"), "-o", str(path), *libs],
                       check=True)
        built[platform] = path if platform != "win64" else path.with_suffix(".exe")
        if platform == "win64" and not built[platform].exists():
            path.rename(built[platform])
    return built


def run(platform, harness, library, guid, output_vr, out, start):
    runner = PLATFORMS[platform][1]
    env = dict(os.environ, WINEDEBUG="-all")
    arguments = [str(library), guid, str(output_vr), str(out)]
    if start:
        arguments += [str(start[0]), repr(start[1])]
    done = subprocess.run([*runner, str(harness), *arguments], capture_output=True, text=True,
                          env=env, timeout=300)
    assert done.returncode == 0, f"{platform}: {done.stdout}{done.stderr}"
    assert "cycles: 3 ok" in done.stdout, done.stdout
    return np.array([float(line) for line in out.read_text().split()])


@pytest.mark.parametrize("model", CASES)
def test_every_platform_gives_the_linux64_results(model, harnesses, tmp_path):
    fmu = REPO / "build" / f"{model}.fmu"
    with zipfile.ZipFile(fmu) as z:
        z.extractall(tmp_path)
    description = read_model_description(str(fmu))
    refs = {v.name: v.valueReference for v in description.modelVariables}
    output, start = CASES[model]
    start = (refs[start[0]], start[1]) if start else None
    results = {}
    for platform, (_, _, suffix) in PLATFORMS.items():
        library = tmp_path / "binaries" / platform / f"{model}{suffix}"
        assert library.exists(), f"{fmu} has no {platform} binary: {SETUP}, then build_fmu.sh"
        results[platform] = run(platform, harnesses[platform], library, description.guid,
                                refs[output], tmp_path / f"{platform}.txt", start)
    reference = results["linux64"]
    assert len(reference) == 20000 and np.ptp(reference) > 1e-3
    for platform, y in results.items():
        difference = np.max(np.abs(y - reference))
        print(f"{model} {platform}: max |y - y_linux64| = {difference:.3g} m, "
              f"bit for bit: {bool(np.array_equal(y, reference))}")
        assert difference <= 1e-12, platform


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
    with zipfile.ZipFile(REPO / "build" / f"{model}.fmu") as z:
        z.extractall(tmp_path)
    found = {platform: exports_and_imports(
                 platform, tmp_path / "binaries" / platform / f"{model}{suffix}")
             for platform, (_, _, suffix) in PLATFORMS.items()}
    functions = found["linux64"][0]
    assert len(functions) == 44 and all(name.startswith("fmi2") for name in functions)
    for platform, (exports, imports) in found.items():
        assert exports == functions, platform
        if platform == "win64":
            # Statically linked: no MinGW runtime DLL has to ship with it.
            system = {"KERNEL32.dll", "msvcrt.dll", "ntdll.dll"}
            assert all(d in system or d.startswith("api-ms-win-") for d in imports), imports
        else:
            assert imports <= {"libc.so.6", "libm.so.6", "libgcc_s.so.1",
                               "ld-linux-aarch64.so.1", "ld-linux-x86-64.so.2"}, imports
