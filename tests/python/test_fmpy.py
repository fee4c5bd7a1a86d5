"""The built .fmu as a new user meets it with fmpy: validation, simulation of the four laws,
the low-level API, independence of the communication step, and bad calls."""

import ctypes
import subprocess
import sys
from pathlib import Path

import fmpy
from fmpy.validation import validate_fmu
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi1 import FMICallException

from wheelset_hunting.fmi_standard import FMI_FUNCTIONS
from wheelset_hunting.laws import LAWS
from wheelset_hunting.signals import amplitude



def test_fmpy_validate_finds_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_fmu_manipulation_toolbox_check_passes(fmu_path):
    fmutool = Path(sys.executable).parent / "fmutool"
    run = subprocess.run([str(fmutool), "-input", fmu_path, "-check"], capture_output=True, text=True)
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    assert "No semantic error" in output, output


def exports_exactly_the_fmi_functions(library):
    """The library resolves every function of both standards, and exports nothing else."""
    assert len(FMI_FUNCTIONS) == 44 + 75
    dll = ctypes.CDLL(str(library))
    assert [name for name in sorted(FMI_FUNCTIONS) if not hasattr(dll, name)] == []
    symbols = subprocess.run(["nm", "-D", "--defined-only", str(library)], capture_output=True,
                             text=True, check=True)
    exported = {line.split()[-1] for line in symbols.stdout.splitlines() if " T " in line}
    assert exported == FMI_FUNCTIONS, exported ^ FMI_FUNCTIONS


def test_binary_exports_every_fmi_function_and_nothing_else(unpacked):
    exports_exactly_the_fmi_functions(unpacked / "binaries" / "linux64" / "WheelsetHunting.so")


def test_description_declares_default_experiment_and_units(description):
    experiment = description.defaultExperiment
    assert (float(experiment.startTime), float(experiment.stopTime)) == (0.0, 20.0)
    assert float(experiment.tolerance) == 1e-8 and float(experiment.stepSize) == 1e-3
    variables = {v.name: v for v in description.modelVariables}
    assert variables["v"].unit == "m/s" and variables["v"].displayUnit == "km/h"
    assert float(variables["Q"].start) == 75e3
    assert description.coSimulation.modelIdentifier == "WheelsetHunting"


def simulate(fmu_path, stop=5.0, step=1e-3, **start):
    return fmpy.simulate_fmu(fmu_path, stop_time=stop, output_interval=step, start_values=start,
                             output=["y", "psi", "Y", "E_diss", "v_crit_linear"])


@pytest.mark.parametrize("law", sorted(LAWS))
def test_simulate_each_damping_law(fmu_path, law):
    result = simulate(fmu_path, **LAWS[law])
    assert np.all(np.isfinite(result["y"]))
    late = amplitude(result["y"][result["time"] >= 4.0])
    v_crit = result["v_crit_linear"][-1]
    if law in ("none", "linear"):
        # Linear laws above their linear critical speed: the hunting grows without bound.
        assert v_crit < 83.33
        assert late > 0.005, late
    if law == "displacement":
        # The paper's claim at 300 km/h: bounded, well under the initial 5 mm.
        assert late < 0.003, late
    if law == "none":
        assert result["E_diss"][-1] == 0.0
    else:
        assert result["E_diss"][-1] > 0.0


def step_with_slave(unpacked, description, step, stop=5.0):
    """Runs the default case with fmpy's low-level FMU2Slave; returns y, psi at the end."""
    slave = FMU2Slave(guid=description.guid, unzipDirectory=str(unpacked),
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName="w")
    refs = {v.name: v.valueReference for v in description.modelVariables}
    slave.instantiate()
    slave.setupExperiment(tolerance=1e-8, startTime=0.0, stopTime=stop)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    n = int(round(stop / step))
    for i in range(n):
        slave.doStep(currentCommunicationPoint=i * step, communicationStepSize=step)
    y, psi = slave.getReal([refs["y"], refs["psi"]])
    slave.terminate()
    slave.freeInstance()
    return np.array([y, psi])


def test_low_level_api_agrees_with_simulate_fmu(fmu_path, unpacked, description):
    end = step_with_slave(unpacked, description, 1e-3)
    result = simulate(fmu_path)
    assert result["time"][-1] == pytest.approx(5.0)
    np.testing.assert_allclose(end, [result["y"][-1], result["psi"][-1]], rtol=1e-12)


def test_result_does_not_depend_on_the_communication_step(unpacked, description):
    fine = step_with_slave(unpacked, description, 1e-3)
    coarse = step_with_slave(unpacked, description, 1e-2)
    # Relative to the size of each signal: the steady amplitudes are about 2 mm and 1.2 mrad.
    scale = np.array([1.9e-3, 1.2e-3])
    assert np.all(np.abs(fine - coarse) <= 1e-6 * scale), (fine, coarse)


def new_slave(unpacked, description, messages):
    slave = FMU2Slave(guid=description.guid, unzipDirectory=str(unpacked),
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName="w")

    def logger(env, instance, status, category, message):
        messages.append(message.decode())

    slave.instantiate(callbacks=None, loggingOn=False)
    return slave, logger


def test_illegal_calls_raise_and_leave_the_instance_usable(unpacked, description, capsys):
    refs = {v.name: v.valueReference for v in description.modelVariables}
    slave = FMU2Slave(guid=description.guid, unzipDirectory=str(unpacked),
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName="w")
    slave.instantiate()
    with pytest.raises(FMICallException):
        slave.doStep(0.0, 1e-3)
    with pytest.raises(FMICallException):
        slave.setReal([refs["v"]], [float("nan")])
    with pytest.raises(FMICallException):
        slave.setReal([refs["v"]], [-10.0])
    with pytest.raises(FMICallException):
        slave.setReal([refs["v"]], [0.0])
    with pytest.raises(FMICallException):
        slave.setReal([refs["m0"]], [0.0])
    with pytest.raises(FMICallException):
        slave.setReal([123456], [1.0])
    slave.setupExperiment(tolerance=1e-8, startTime=0.0)
    slave.enterInitializationMode()
    with pytest.raises(FMICallException):
        slave.enterInitializationMode()
    slave.exitInitializationMode()
    with pytest.raises(FMICallException):
        slave.setReal([refs["m0"]], [1600.0])
    with pytest.raises(FMICallException):
        slave.doStep(0.5, 1e-3)
    slave.doStep(0.0, 1e-3)
    assert slave.getReal([refs["m0"]]) == [1500.0]
    slave.terminate()
    slave.freeInstance()
    # fmpy's logger printed our messages, formatted through "%s".
    printed = capsys.readouterr().out
    assert "illegal call sequence" in printed
    assert "v must be finite (got NaN)" in printed
    assert "v must be >= 1 (got -10)" in printed
    # A master that ignores start values and sends zeros is told what to do.
    assert "v must be >= 1 (got 0): give v a start value" in printed
    assert "m0 must be >= 1 (got 0): give m0 a start value" in printed
    assert "unknown value reference 123456" in printed
    assert "fixed parameter" in printed


def test_wrong_guid_fails_cleanly(unpacked, description):
    slave = FMU2Slave(guid="{not-our-guid}", unzipDirectory=str(unpacked),
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName="w")
    with pytest.raises(Exception):
        slave.instantiate()
