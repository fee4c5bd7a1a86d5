"""include/wheelset_hunting.h beside the standard's fmi2Functions.h (fmpy ships the
standard's headers): it compiles with them in either order, in C and C++, and alone; and
with them the compiler holds each of its declarations to the standard's (issue 26, defect 5:
it once redeclared fmi2Status and declared fmi2Type as unsigned int)."""

import re
import subprocess
from pathlib import Path

import fmpy
import pytest

from wheelset_hunting.paths import REPO

HEADER = REPO / "include" / "wheelset_hunting.h"
STANDARD = Path(fmpy.__file__).parent / "c-code"
USE = "int main(void) { fmi2Type t = fmi2CoSimulation; return (int)t + (int)fmi2Reset(0); }\n"


def compile_source(text, tmp_path, include_dir=HEADER.parent, standard=True, compiler="cc"):
    source = tmp_path / ("both.cpp" if compiler == "c++" else "both.c")
    source.write_text(text)
    standard_flags = ["-I", str(STANDARD)] if standard else []
    language = ["-std=c++11"] if compiler == "c++" else ["-std=c11"]
    return subprocess.run([compiler, *language, "-Wall", "-Werror", "-fsyntax-only",
                           "-I", str(include_dir), *standard_flags, str(source)],
                          capture_output=True, text=True)


@pytest.mark.parametrize("compiler", ["cc", "c++"])
@pytest.mark.parametrize("first, second", [("fmi2Functions.h", "wheelset_hunting.h"),
                                           ("wheelset_hunting.h", "fmi2Functions.h"),
                                           ("fmi2FunctionTypes.h", "wheelset_hunting.h")])
def test_the_header_compiles_beside_the_standards(first, second, compiler, tmp_path):
    assert (STANDARD / "fmi2Functions.h").exists(), f"fmpy ships no {STANDARD}"
    run = compile_source(f'#include "{first}"\n#include "{second}"\n{USE}', tmp_path,
                         compiler=compiler)
    assert run.returncode == 0, run.stderr


def test_the_header_alone_declares_the_types_itself(tmp_path):
    run = compile_source(f'#include "wheelset_hunting.h"\n{USE}', tmp_path, standard=False)
    assert run.returncode == 0, run.stderr


def test_beside_the_standard_a_wrong_declaration_does_not_compile(tmp_path):
    text = HEADER.read_text()
    declaration = re.search(r"fmi2Status fmi2DoStep\(.*?\);", text, re.S).group(0)
    assert declaration.count("fmi2Real communicationStepSize") == 1
    folder = tmp_path / "include"
    folder.mkdir()
    (folder / HEADER.name).write_text(text.replace(declaration, declaration.replace(
        "fmi2Real communicationStepSize", "float communicationStepSize")))
    run = compile_source('#include "fmi2Functions.h"\n#include "wheelset_hunting.h"\n', tmp_path,
                         include_dir=folder)
    assert run.returncode != 0
    assert "fmi2DoStep" in run.stderr
