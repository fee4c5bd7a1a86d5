"""Ecos (PyPI ecospy), a third master beside fmpy and libcosim: the wheelset's default case
must agree with fmpy's, and the bogie, from the same connections as the .ssp, with
libcosim's run of the .ssp at the same step (both are Jacobi masters with held inputs and
the outputs of a step read before the next inputs are set). The FMI 3.0 edition runs in Ecos
from the same calls: its default case against fmpy's FMI 3.0 run, its bogie against the
FMI 2.0 edition's bogie in Ecos (libcosimpy cannot load FMI 3.0)."""

import numpy as np
from fmpy import simulate_fmu

from wheelset_hunting import bogie_ssp as bs
from wheelset_hunting import ecos, topology
from wheelset_hunting.paths import FMI3_FRAME_FMU, FMI3_WHEELSET_FMU

STEP = 1e-3


def fmi3_files():
    """The FMI 3.0 edition's wheelset and frame (build/fmi3/)."""
    paths = [FMI3_WHEELSET_FMU, FMI3_FRAME_FMU]
    for path in paths:
        assert path.exists(), f"{path} is missing: run scripts/build_fmu.sh first"
    return tuple(str(p) for p in paths)


def default_case_against_fmpy(fmu):
    """max |y_Ecos - y_fmpy| over the default case (20 s at 1 ms) of the wheelset `fmu`."""
    run = ecos.simulate({"w": fmu}, [], {}, {"y": ("w", "y")}, 20.0, STEP)
    fmpy_run = simulate_fmu(fmu, stop_time=20.0, step_size=STEP, output_interval=STEP,
                            output=["y"])
    n = min(len(run["y"]), len(fmpy_run["y"]))
    assert n >= 20000
    assert np.allclose(run["time"][:n], fmpy_run["time"][:n], atol=1e-9)
    return np.abs(run["y"][:n] - fmpy_run["y"][:n]).max()


def ecos_bogie(wheelset_fmu, frame_fmu, folder):
    models = ecos.separate_files(topology.fmu_files(wheelset_fmu, frame_fmu), folder)
    return ecos.simulate(models, topology.connections(), bs.parameter_sets(v=30.0),
                         bs.SIGNALS, 2.0, STEP)


def test_the_default_case_in_ecos_agrees_with_fmpy(fmu_path):
    difference = default_case_against_fmpy(fmu_path)
    print(f"Ecos vs fmpy, default case: max |dy| = {difference:.3g} m")
    # The same FMU at the same communication points: only the masters' time arithmetic
    # differs (Ecos sums the steps).
    assert difference < 1e-12


def test_the_fmi3_default_case_in_ecos_agrees_with_fmpy():
    wheelset, _ = fmi3_files()
    difference = default_case_against_fmpy(wheelset)
    print(f"Ecos vs fmpy, FMI 3.0 default case: max |dy| = {difference:.3g} m")
    # The bound of the FMI 2.0 edition (measured: the same 3.3e-13 m).
    assert difference < 1e-12


def test_the_bogie_in_ecos_agrees_with_libcosim_at_the_same_step(fmu_path, frame_fmu,
                                                                  tmp_path):
    path = bs.write_ssp(tmp_path / "bogie.ssp", fmu_path, frame_fmu, v=30.0, step=STEP)
    libcosim = bs.run_libcosim(path, 2.0, STEP)
    run = ecos_bogie(fmu_path, frame_fmu, tmp_path)
    assert np.abs(run["front.y"]).max() > 1e-3, "the bogie moved"
    difference = bs.relative_difference(run, libcosim)
    print(f"Ecos vs libcosim, bogie at {STEP} s: {difference:.3g} of the peaks")
    assert difference < 1e-6


def test_the_fmi3_bogie_in_ecos_equals_the_fmi2_bogie(fmu_path, frame_fmu, tmp_path):
    """Two FMI 3.0 wheelsets on the FMI 3.0 frame, from the same connections and values, in
    the same master: the same binaries behind the other standard's calls, so the same
    numbers, bit for bit."""
    wheelset3, frame3 = fmi3_files()
    (tmp_path / "fmi2").mkdir()
    (tmp_path / "fmi3").mkdir()
    fmi2 = ecos_bogie(fmu_path, frame_fmu, tmp_path / "fmi2")
    fmi3 = ecos_bogie(wheelset3, frame3, tmp_path / "fmi3")
    assert np.abs(fmi3["front.y"]).max() > 1e-3, "the bogie moved"
    difference = bs.relative_difference(fmi3, fmi2)
    print(f"Ecos, FMI 3.0 vs FMI 2.0 bogie at {STEP} s: {difference:.3g} of the peaks")
    for key in ("time", *bs.SIGNALS):
        assert fmi3[key].tobytes() == fmi2[key].tobytes(), key
