"""The carbody FMU (build/CarBody.fmu) as a user meets it with fmpy: validation, the exported
symbols, its connections to the BogieFrame FMU, its static response against the closed form
of a body on springs, and Model Exchange against Co-Simulation."""

import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from test_fmpy import exports_exactly_the_fmi_functions
from wheelset_hunting.paths import CARBODY_FMU


@pytest.fixture(scope="module")
def carbody_fmu():
    assert CARBODY_FMU.exists(), f"{CARBODY_FMU} is missing: run scripts/build_fmu.sh first"
    return CARBODY_FMU


def test_fmpy_validate_finds_no_problem(carbody_fmu):
    assert validate_fmu(str(carbody_fmu)) == []


def test_fmu_manipulation_toolbox_check_passes(carbody_fmu):
    fmutool = Path(sys.executable).parent / "fmutool"
    run = subprocess.run([str(fmutool), "-input", str(carbody_fmu), "-check"],
                         capture_output=True, text=True)
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    assert "No semantic error" in output, output


def test_binary_exports_every_fmi_function_and_nothing_else(carbody_fmu, tmp_path):
    with zipfile.ZipFile(carbody_fmu) as z:
        z.extractall(tmp_path)
    exports_exactly_the_fmi_functions(tmp_path / "binaries" / "linux64" / "CarBody.so")


def test_description_connects_to_both_frames(carbody_fmu, frame_fmu):
    """Each frame's motion is a carbody input of the same unit, each pivot's motion a frame
    input; the secondary parameters that both sides compute with have the same names, units
    and defaults."""
    carbody = {v.name: v for v in read_model_description(str(carbody_fmu)).modelVariables}
    frame = {v.name: v for v in read_model_description(str(frame_fmu)).modelVariables}
    for side in ("front", "rear"):
        for motion in ("y", "yd", "psi", "psid"):
            a, b = carbody[f"{side}_frame_{motion}"], frame[motion]
            assert (a.causality, b.causality) == ("input", "output")
            assert a.unit == b.unit
            a, b = carbody[f"{side}_pivot_{motion}"], frame[f"carbody_{motion}"]
            assert (a.causality, b.causality) == ("output", "input")
            assert a.unit == b.unit
        for force in ("force_y", "moment_z"):
            a, b = carbody[f"{side}_frame_{force}"], frame[f"carbody_{force}"]
            assert (a.causality, b.causality, a.unit) == ("output", "output", b.unit)
    for name in ("ky2", "cy2", "kx2", "cx2", "b2"):
        a, b = carbody[name], frame[name]
        assert (a.unit, a.start, a.causality) == (b.unit, b.start, b.causality), name


def test_static_response_to_offset_frames(carbody_fmu):
    """Frames held at lateral offsets d_f, d_r: the damped body settles at y = (d_f + d_r)/2,
    psi = 2 ky2 L (d_f - d_r) / (4 ky2 L^2 + 4 b2^2 kx2) and no roll (the lateral forces
    cancel, so nothing rolls it)."""
    d_f, d_r = 0.004, -0.001
    p = {"ky2": 2e5, "kx2": 1.2e5, "b2": 1.1, "L": 9.0, "cx2": 2e4}
    result = simulate_fmu(str(carbody_fmu), stop_time=30.0, output_interval=1e-2,
                          start_values={**p, "front_frame_y": d_f, "rear_frame_y": d_r},
                          output=["y", "psi", "phi", "front_pivot_y"], relative_tolerance=1e-10)
    last = result[-1]
    psi = 2 * p["ky2"] * p["L"] * (d_f - d_r) / (4 * p["ky2"] * p["L"] ** 2
                                                + 4 * p["b2"] ** 2 * p["kx2"])
    assert last["y"] == pytest.approx((d_f + d_r) / 2, rel=1e-6)
    assert last["psi"] == pytest.approx(psi, rel=1e-6)
    assert abs(last["phi"]) < 1e-9
    assert last["front_pivot_y"] == pytest.approx((d_f + d_r) / 2 + p["L"] * psi, rel=1e-6)
    assert np.max(np.abs(result["phi"])) > 1e-5, "it rolled on the way"


def test_model_exchange_with_cvode_agrees_with_co_simulation(carbody_fmu):
    start = {"y0": 0.01, "psi0": 0.001, "phi0": 0.002, "cx2": 1e4, "front_frame_y": 0.002,
             "rear_frame_psi": -5e-4}
    common = dict(stop_time=5.0, output_interval=1e-3, start_values=start,
                  output=["y", "psi", "phi", "E_diss"], relative_tolerance=1e-10)
    me = simulate_fmu(str(carbody_fmu), fmi_type="ModelExchange", solver="CVode", **common)
    cs = simulate_fmu(str(carbody_fmu), fmi_type="CoSimulation", **common)
    for name, scale in (("y", 1e-2), ("psi", 1e-3), ("phi", 2e-3)):
        assert np.abs(me[name] - cs[name]).max() < 1e-7 * scale, name
    assert me["E_diss"][-1] == pytest.approx(cs["E_diss"][-1], rel=1e-6)
