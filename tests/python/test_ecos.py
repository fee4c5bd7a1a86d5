"""Ecos (PyPI ecospy), a third master beside fmpy and libcosim: the wheelset's default case
must agree with fmpy's, and the bogie, from the same connections as the .ssp, with
libcosim's run of the .ssp at the same step (both are Jacobi masters with held inputs and
the outputs of a step read before the next inputs are set)."""

import numpy as np
from fmpy import simulate_fmu

from wheelset_hunting import bogie_ssp as bs
from wheelset_hunting import ecos, topology

STEP = 1e-3


def test_the_default_case_in_ecos_agrees_with_fmpy(fmu_path):
    run = ecos.simulate({"w": fmu_path}, [], {}, {"y": ("w", "y")}, 20.0, STEP)
    fmpy_run = simulate_fmu(fmu_path, stop_time=20.0, step_size=STEP, output_interval=STEP,
                            output=["y"])
    n = min(len(run["y"]), len(fmpy_run["y"]))
    assert n >= 20000
    assert np.allclose(run["time"][:n], fmpy_run["time"][:n], atol=1e-9)
    difference = np.abs(run["y"][:n] - fmpy_run["y"][:n]).max()
    print(f"Ecos vs fmpy, default case: max |dy| = {difference:.3g} m")
    # The same FMU at the same communication points: only the masters' time arithmetic
    # differs (Ecos sums the steps).
    assert difference < 1e-12


def test_the_bogie_in_ecos_agrees_with_libcosim_at_the_same_step(fmu_path, frame_fmu,
                                                                  tmp_path):
    sets = bs.parameter_sets(v=30.0)
    path = bs.write_ssp(tmp_path / "bogie.ssp", fmu_path, frame_fmu, v=30.0, step=STEP)
    libcosim = bs.run_libcosim(path, 2.0, STEP)
    models = ecos.separate_files(topology.fmu_files(fmu_path, frame_fmu), tmp_path)
    run = ecos.simulate(models, topology.connections(), sets, bs.SIGNALS, 2.0, STEP)
    assert np.abs(run["front.y"]).max() > 1e-3, "the bogie moved"
    difference = bs.relative_difference(run, libcosim)
    print(f"Ecos vs libcosim, bogie at {STEP} s: {difference:.3g} of the peaks")
    assert difference < 1e-6
