"""The vehicle FMU (build/VehicleHunting.fmu) as a user meets it with fmpy: validation, the
exported symbols, its bogies below an immovable carbody against BogieHunting.fmu run alone
on the same start, and Model Exchange against Co-Simulation."""

import subprocess
import sys
import zipfile
from pathlib import Path

import fmpy
import numpy as np
from fmpy.validation import validate_fmu

from test_fmpy import exports_exactly_the_fmi_functions
from wheelset_hunting.paths import MONOLITHIC_FMU, VEHICLE_FMU

IMMOVABLE_CARBODY = {"carbody.mass": 1e16, "carbody.roll_inertia": 1e16,
                     "carbody.yaw_inertia": 1e16, "carbody.g": 0.0}


def test_fmpy_validate_finds_no_problem():
    assert validate_fmu(str(VEHICLE_FMU)) == []
    names = {v.name for v in fmpy.read_model_description(str(VEHICLE_FMU)).modelVariables}
    assert {"front.lead.chi", "rear.trail.y", "front.frame.mass", "carbody.ky2", "carbody.phi",
            "rear.lead.track_y", "v", "v_crit_linear", "E_diss"} <= names


def test_fmu_manipulation_toolbox_check_passes():
    fmutool = Path(sys.executable).parent / "fmutool"
    run = subprocess.run([str(fmutool), "-input", str(VEHICLE_FMU), "-check"],
                         capture_output=True, text=True)
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    assert "No semantic error" in output, output


def test_binary_exports_every_fmi_function_and_nothing_else(tmp_path):
    with zipfile.ZipFile(VEHICLE_FMU) as z:
        z.extractall(tmp_path)
    exports_exactly_the_fmi_functions(tmp_path / "binaries" / "linux64" / "VehicleHunting.so")


def test_an_immovable_carbody_leaves_each_bogie_a_bogie_hunting_unit():
    """5 s at 40 m/s (above the bogie's critical speed), tolerance 1e-10: each bogie of the
    vehicle against a BogieHunting unit from the same start, to 1e-8 m."""
    common = dict(stop_time=5.0, output_interval=1e-2, relative_tolerance=1e-10)
    vehicle = fmpy.simulate_fmu(
        str(VEHICLE_FMU), **common,
        start_values={"v": 40.0, "front.lead.y0": 0.005, "rear.trail.y0": -0.003,
                      **IMMOVABLE_CARBODY},
        output=["front.lead.y", "front.trail.y", "front.frame.y", "rear.lead.y",
                "rear.trail.y", "rear.frame.y"])
    for bogie, start in (("front", {"front.y0": 0.005}),
                         ("rear", {"front.y0": 0.0, "rear.y0": -0.003})):
        alone = fmpy.simulate_fmu(str(MONOLITHIC_FMU), **common,
                                  start_values={"v": 40.0, **start},
                                  output=["front.y", "rear.y", "frame.y"])
        for mine, theirs in (("lead.y", "front.y"), ("trail.y", "rear.y"),
                             ("frame.y", "frame.y")):
            difference = np.max(np.abs(vehicle[f"{bogie}.{mine}"] - alone[theirs]))
            print(f"{bogie}.{mine}: {difference:.3e} m from BogieHunting's {theirs}")
            assert difference < 1e-8
        assert np.ptp(alone["front.y"]) > 1e-3


def test_model_exchange_agrees_with_co_simulation():
    """fmpy's CVode on the Model Exchange interface (which adds output rows at the state
    events of the dampers' switching functions: read at the Co-Simulation's times) against
    the FMU's own integrator, both at 1e-10."""
    common = dict(stop_time=2.0, output_interval=1e-3, relative_tolerance=1e-10,
                  output=["front.lead.y", "rear.trail.y", "carbody.y", "carbody.phi"])
    cs = fmpy.simulate_fmu(str(VEHICLE_FMU), fmi_type="CoSimulation", **common)
    me = fmpy.simulate_fmu(str(VEHICLE_FMU), fmi_type="ModelExchange", solver="CVode", **common)
    for name in common["output"]:
        scale = np.max(np.abs(cs[name]))
        assert scale > 0, name
        deviation = np.abs(np.interp(cs["time"], me["time"], me[name]) - cs[name]).max()
        assert deviation < 1e-6 * scale, (name, deviation / scale)


def test_the_mode_shape_is_taken_at_the_fmus_linear_critical_speed():
    """The mode shape's Hopf point (the continuation's eigenvalues, from the FMU's
    directional derivatives, Python's linear algebra) is the FMU's own `v_crit_linear`
    (nalgebra's Schur form of the model's state matrix), and its amplitudes are normalised:
    the largest is 1, every one in (0, 1]."""
    from wheelset_hunting import vehicle_critical as vc

    shape = vc.mode_shape("displacement", 100.0)
    assert abs(shape["speed"] - vc.linear_critical("displacement", 100.0, False)) < 1e-6
    # With yaw dampers too, where nalgebra's Schur iteration stalls at some speeds of the
    # FMU's scan and the FMU falls back on its own Francis iteration (it read NaN before).
    with_yaw_dampers = vc.mode_shape("displacement", 100.0, True)["speed"]
    assert abs(with_yaw_dampers - vc.linear_critical("displacement", 100.0, True)) < 1e-6
    amplitudes = [a for _, a, _ in shape["coordinates"]]
    assert max(amplitudes) == 1.0 and min(amplitudes) > 0.0
    assert 1.0 < shape["frequency_hz"] < 10.0
