"""The bogie-frame FMU (build/BogieFrame.fmu) as a user meets it with fmpy: validation, the
exported symbols, and its static response and natural frequencies against the closed forms of
its equations (src/model/frame.rs, README "bogie")."""

import math
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from test_fmpy import exports_exactly_the_fmi_functions


def test_fmpy_validate_finds_no_problem(frame_fmu):
    assert validate_fmu(str(frame_fmu)) == []


def test_fmu_manipulation_toolbox_check_passes(frame_fmu):
    fmutool = Path(sys.executable).parent / "fmutool"
    run = subprocess.run([str(fmutool), "-input", str(frame_fmu), "-check"],
                         capture_output=True, text=True)
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    assert "No semantic error" in output, output


def test_binary_exports_every_fmi_function_and_nothing_else(frame_fmu, tmp_path):
    with zipfile.ZipFile(frame_fmu) as z:
        z.extractall(tmp_path)
    exports_exactly_the_fmi_functions(tmp_path / "binaries" / "linux64" / "BogieFrame.so")


def test_description_connects_to_the_wheelset(frame_fmu, fmu_path):
    """Every frame input has a wheelset output of the same unit to come from, every wheelset
    frame input a frame output: the connections of bogie_ssp.py and bogie_cosim.py."""
    frame = {v.name: v for v in read_model_description(str(frame_fmu)).modelVariables}
    wheelset = {v.name: v for v in read_model_description(fmu_path).modelVariables}
    for side in ("front", "rear"):
        for frame_input, reaction in (("force_y", "frame_force_y"),
                                      ("moment_z", "frame_moment_z")):
            a, b = frame[f"{side}_{frame_input}"], wheelset[reaction]
            assert (a.causality, b.causality) == ("input", "output")
            assert a.unit == b.unit
        for motion in ("y", "yd", "psi", "psid"):
            a, b = frame[f"{side}_{motion}"], wheelset[f"frame_{motion}"]
            assert (a.causality, b.causality) == ("output", "input")
            assert a.unit == b.unit


@pytest.mark.parametrize("cx2", [5e3, 2e4])
def test_static_deflection_and_natural_frequencies(frame_fmu, cx2):
    """Under constant reactions the damped frame settles on the static deflection
    y = (F_f + F_r) / (2 ky2), psi = (M_f + M_r + a (F_f - F_r)) / (2 b2^2 kx2); its
    undamped natural frequencies are sqrt(k/m)/(2 pi) of each mode."""
    params = {"mass": 2200.0, "yaw_inertia": 1700.0, "a": 1.3, "ky2": 2e5, "cy2": 1e4,
              "kx2": 1.2e5, "cx2": cx2, "b2": 0.9}
    loads = {"front_force_y": 1500.0, "rear_force_y": 700.0, "front_moment_z": -200.0,
             "rear_moment_z": 80.0}
    result = simulate_fmu(str(frame_fmu), stop_time=8.0, output_interval=1e-3,
                          start_values={**params, **loads},
                          output=["y", "psi", "front_y", "rear_y", "lateral_frequency",
                                  "yaw_frequency"])
    p, f = params, loads
    y_static = (f["front_force_y"] + f["rear_force_y"]) / (2 * p["ky2"])
    psi_static = ((f["front_moment_z"] + f["rear_moment_z"]
                   + p["a"] * (f["front_force_y"] - f["rear_force_y"]))
                  / (2 * p["b2"] ** 2 * p["kx2"]))
    last = result[-1]
    assert last["y"] == pytest.approx(y_static, rel=1e-6)
    assert last["psi"] == pytest.approx(psi_static, rel=1e-6)
    assert last["front_y"] == pytest.approx(y_static + p["a"] * psi_static, rel=1e-6)
    assert last["rear_y"] == pytest.approx(y_static - p["a"] * psi_static, rel=1e-6)
    assert last["lateral_frequency"] == pytest.approx(
        math.sqrt(2 * p["ky2"] / p["mass"]) / (2 * math.pi), rel=1e-12)
    assert last["yaw_frequency"] == pytest.approx(
        math.sqrt(2 * p["b2"] ** 2 * p["kx2"] / p["yaw_inertia"]) / (2 * math.pi), rel=1e-12)
    # On the way there the lateral mode overshoots by exp(-pi zeta / sqrt(1 - zeta^2)).
    zeta = 2 * p["cy2"] / (2 * math.sqrt(2 * p["ky2"] * p["mass"]))
    overshoot = math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2))
    assert np.max(result["y"]) == pytest.approx(y_static * (1 + overshoot), rel=1e-3)


def test_model_exchange_with_cvode_agrees_with_co_simulation(frame_fmu):
    """The same frame from a 2 mm, 1 mrad start under constant reactions, integrated by fmpy's
    CVode through Model Exchange and by the FMU itself in Co-Simulation."""
    start = {"y0": 0.002, "psi0": 0.001, "cx2": 1e4, "front_force_y": 900.0,
             "rear_moment_z": -150.0}
    common = dict(stop_time=3.0, output_interval=1e-3, start_values=start,
                  output=["y", "psi", "E_diss"], relative_tolerance=1e-10)
    me = simulate_fmu(str(frame_fmu), fmi_type="ModelExchange", solver="CVode", **common)
    cs = simulate_fmu(str(frame_fmu), fmi_type="CoSimulation", **common)
    for name, scale in (("y", 2e-3), ("psi", 1e-3)):
        assert np.abs(me[name] - cs[name]).max() < 1e-7 * scale, name
    assert me["E_diss"][-1] == pytest.approx(cs["E_diss"][-1], rel=1e-6)
