"""Beyond stepping: Model Exchange with fmpy's CVode against Co-Simulation, and an FMU state
serialized in one process and restored in another."""

import json
import subprocess
import sys

import fmpy
import numpy as np
from fmpy.fmi2 import FMU2Slave

import pytest

OUTPUTS = ["y", "psi", "E_diss"]

# The contact options beyond the paper, all on, for a wheelset that hunts into both of their
# kinks: saturated creep on a low-adhesion rail (mu = 0.03 reaches u = 3), a flange at 2 mm,
# no dampers.
CONTACT = {"creep_law": 1, "mu": 0.03, "flange_stiffness": 1.823e7, "flange_clearance": 2e-3,
           **{f"damper_{s}.{k}": 0.0 for s in "xy" for k in ("a", "c")}}
CASES = {"paper": {}, "contact": CONTACT}


@pytest.mark.parametrize("case", CASES)
def test_model_exchange_with_cvode_matches_co_simulation(fmu_path, case):
    start = CASES[case]
    cs = fmpy.simulate_fmu(fmu_path, stop_time=5.0, output_interval=1e-3, relative_tolerance=1e-10,
                           output=OUTPUTS + ["flange_force"], start_values=start)
    if case == "contact":
        assert (cs["flange_force"] != 0).any() and (cs["flange_force"] == 0).any(), "on and off the flange"
    # On the flange (40 times stiffer than the joints) CVode's global error at rtol 1e-8 grows
    # to about 1.5e-5 of the amplitude; at 1e-10 both cases agree within 1e-6.
    for rtol, bound in [(1e-8, 3e-5 if case == "contact" else 1e-5), (1e-10, 1e-6)]:
        me = fmpy.simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode", stop_time=5.0,
                               output_interval=1e-3, relative_tolerance=rtol, output=OUTPUTS,
                               start_values=start)
        # ME rows include the events at the damper switching points (repeated times).
        assert len(me) > len(cs), "CVode stopped at the event indicators"
        amplitude = np.abs(cs["y"]).max()
        for name in ("y", "psi"):
            deviation = np.abs(np.interp(cs["time"], me["time"], me[name]) - cs[name]).max()
            assert deviation < bound * np.abs(cs[name]).max(), (rtol, name, deviation, amplitude)
        assert abs(me["E_diss"][-1] - cs["E_diss"][-1]) <= bound * cs["E_diss"][-1]  # both 0 undamped


# Runs in a separate Python process: restore a serialized state, continue, print the outputs.
RESTORE = """
import json, sys
from fmpy.fmi2 import FMU2Slave
from fmpy import read_model_description
unzipped, state_file, first, steps = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
md = read_model_description(unzipped)
refs = {v.name: v.valueReference for v in md.modelVariables}
slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="WheelsetHunting", instanceName="other")
slave.instantiate()
state = slave.deSerializeFMUstate(open(state_file, "rb").read())
slave.setFMUstate(state)
slave.freeFMUstate(state)
out = []
for i in range(first, first + steps):
    slave.doStep(i * 1e-3, 1e-3)
    out.append(slave.getReal([refs[n] for n in ("y", "psi", "E_diss")]))
slave.terminate()
slave.freeInstance()
print(json.dumps(out))
"""


@pytest.mark.parametrize("case", CASES)
def test_state_serialized_in_one_process_continues_identically_in_another(unpacked, description, tmp_path, case):
    refs = {v.name: v.valueReference for v in description.modelVariables}
    types = {v.name: v.type for v in description.modelVariables}
    slave = FMU2Slave(guid=description.guid, unzipDirectory=str(unpacked), modelIdentifier="WheelsetHunting",
                      instanceName="first")
    slave.instantiate()
    slave.setupExperiment(tolerance=1e-8, startTime=0.0)
    slave.setReal([refs["chi"]], [250.0])
    for name, value in CASES[case].items():
        if types[name] == "Integer":
            slave.setInteger([refs[name]], [value])
        else:
            slave.setReal([refs[name]], [value])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    for i in range(500):
        slave.doStep(i * 1e-3, 1e-3)
    state = slave.getFMUstate()
    (tmp_path / "state.bin").write_bytes(slave.serializeFMUstate(state))
    slave.freeFMUstate(state)
    here = []
    for i in range(500, 1500):
        slave.doStep(i * 1e-3, 1e-3)
        here.append(slave.getReal([refs[n] for n in OUTPUTS]))
    slave.terminate()
    slave.freeInstance()
    run = subprocess.run([sys.executable, "-c", RESTORE, str(unpacked), str(tmp_path / "state.bin"), "500", "1000"],
                         capture_output=True, text=True, check=True)
    there = json.loads(run.stdout)
    assert there == here, "bit-identical continuation"
