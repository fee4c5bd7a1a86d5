"""The bogie as an SSP (wheelset_hunting.bogie_ssp): two wheelset FMU instances and the bogie-frame
FMU (build/BogieFrame.fmu) in one .ssp, checked against the SSP 1.0 schema and run by libcosim
and fmpy, against the monolithic Rust reference (target/release/bogie-reference)."""

import zipfile

import numpy as np
import pytest

from wheelset_hunting import bogie_cosim as bc
from wheelset_hunting import bogie_ssp as bs
from wheelset_hunting.errors import UsageError
from wheelset_hunting.paths import REFERENCE_BINARY

T_END = 2.0
V = 30.0


@pytest.fixture(scope="module")
def reference():
    assert REFERENCE_BINARY.exists(), "build it: cargo build --release --bin bogie-reference"
    return bc.reference(T_END, 1e-4, v=V)


@pytest.fixture(scope="module")
def libcosim_runs(fmu_path, frame_fmu, tmp_path_factory):
    """libcosim's results at h = 1e-3 and 1e-4 s, each from its own .ssp."""
    folder = tmp_path_factory.mktemp("ssp")
    runs = {}
    for h in (1e-3, 1e-4):
        path = bs.write_ssp(folder / f"bogie_{h:g}.ssp", fmu_path, frame_fmu, v=V, step=h)
        runs[h] = bs.run_libcosim(path, T_END, h)
    return runs


@pytest.mark.parametrize("ssv", ["inline", "files"])
def test_ssp_validates_against_the_ssp_schema(fmu_path, frame_fmu, tmp_path, ssv):
    """SystemStructure.ssd (and the .ssv files) against the SSP 1.0 XSDs, by pyssp-standard
    (xmlschema) and fmpy (lxml); the archive holds both FMUs; 3 components, 12 connections."""
    from fmpy.ssp.ssd import read_ssd

    path = bs.write_ssp(tmp_path / "bogie.ssp", fmu_path, frame_fmu, ssv=ssv)
    checked = bs.validate(path)
    assert checked[0] == "SystemStructure.ssd"
    assert len(checked) == (4 if ssv == "files" else 1)
    with zipfile.ZipFile(path) as z:
        assert {"SystemStructure.ssd", "resources/WheelsetHunting.fmu",
                "resources/BogieFrame.fmu"} <= set(z.namelist())
    system = read_ssd(str(path)).system
    assert [c.name for c in system.elements] == ["front", "rear", "frame"]
    assert len(system.connections) == 12


def test_a_schema_violation_is_caught(fmu_path, tmp_path):
    """The validation is not vacuous: an unknown connector kind fails it."""
    good = bs.write_ssp(tmp_path / "good.ssp", fmu_path, None)
    bad = tmp_path / "bad.ssp"
    with zipfile.ZipFile(good) as src, zipfile.ZipFile(bad, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "SystemStructure.ssd":
                data = data.replace(b'kind="output"', b'kind="outlet"', 1)
            dst.writestr(item, data)
    with pytest.raises(Exception, match="kind"):
        bs.validate(bad)


@pytest.mark.parametrize("ssv", ["inline", "files"])
def test_libcosim_applies_the_parameter_bindings(fmu_path, tmp_path, ssv):
    """Wheelsets alone (no frame, fixed frame inputs 0): libcosim sets the bound speed v (an
    input) and y0 of each instance before initialisation, so the front wheelset moves as fmpy's
    simulate_fmu with those start values, and the rear one (y0 bound to 0, the FMU's
    default is 5 mm) stays centred."""
    import fmpy

    path = bs.write_ssp(tmp_path / "wheelsets.ssp", fmu_path, None, v=V, front_y0=0.004,
                        ssv=ssv)
    signals = {k: bs.SIGNALS[k] for k in ("front.y", "rear.y")}
    run = bs.run_libcosim(path, 1.0, 1e-3, signals=signals)
    alone = fmpy.simulate_fmu(fmu_path, start_values={"v": V, "y0": 0.004}, stop_time=1.0,
                              output_interval=1e-3, output=["y"])
    assert np.allclose(run["time"], alone["time"], rtol=0, atol=1e-12)
    # Equal but for the last internal step: fmpy's stop time bounds it, libcosim sets none
    # (the FMU's steps may go past a communication point up to the stop time), and those
    # two last steps agree to the integration tolerance (1e-8).
    deviation = np.abs(run["front.y"] - alone["y"])
    assert deviation[:-10].max() < 1e-12 * 0.004
    assert deviation.max() < 1e-8 * 0.004
    assert np.all(run["rear.y"] == 0.0)


def test_libcosim_agrees_with_the_reference(libcosim_runs, reference):
    """libcosim's fixed-step algorithm is a Jacobi master with held inputs: first order. The
    errors are a little above bogie_cosim's Jacobi (6.5e-2 vs 5.3e-2 at 1e-3 s) because it
    hands the frame reactions computed with the frame motion of the start of the step (see
    the next test)."""
    coarse = bc.coupling_error(libcosim_runs[1e-3], reference)
    fine = bc.coupling_error(libcosim_runs[1e-4], reference)
    assert coarse < 0.075, coarse
    assert fine < 0.0075, fine
    assert 8.0 < coarse / fine < 12.0, (coarse, fine)


@pytest.mark.parametrize("h", [1e-3, 1e-4])
def test_libcosim_and_the_fmpy_master_agree_at_the_same_step(libcosim_runs, fmu_path,
                                                             frame_fmu, h):
    """At the same step, libcosim and the fmpy master of bogie_cosim.py with the same FMUs
    and the transfers in libcosim's order (outputs read right after the steps, before the new
    inputs are set) agree to the integrators' accuracy; with the reactions read after the new
    frame motion is set ("jacobi") they differ by a first-order term."""
    same_order = bc.cosimulate(fmu_path, "jacobi-outputs-first", h, T_END, v=V,
                               frame_fmu=frame_fmu, tolerance=1e-8)
    assert bs.relative_difference(libcosim_runs[h], same_order) < 1e-6
    own = bc.cosimulate(fmu_path, "jacobi", h, T_END, v=V, frame_fmu=frame_fmu,
                        tolerance=1e-8)
    assert bs.relative_difference(libcosim_runs[h], own) < 150 * h


def test_fmpy_ssp_runs_the_same_file(fmu_path, frame_fmu, tmp_path, reference, libcosim_runs):
    """fmpy's simulate_ssp runs the same .ssp (its bindings passed as its parameter_set):
    Jacobi in libcosim's transfer order, but every connector starts at 0, so the frame gets no
    reaction over the first step."""
    h = 1e-3
    path = bs.write_ssp(tmp_path / "bogie.ssp", fmu_path, frame_fmu, v=V, step=h)
    run = bs.run_fmpy_ssp(path, T_END, h)
    assert bc.coupling_error(run, reference) < 0.075
    assert bs.relative_difference(run, libcosim_runs[h]) < 0.05


def test_a_binding_the_fmu_does_not_have_is_refused(fmu_path, tmp_path):
    """libcosim would only log a warning for it and run with the FMU's default."""
    with pytest.raises(UsageError, match="front.chii bound"):
        bs.write_ssp(tmp_path / "typo.ssp", fmu_path, None, wheelset={"chii": 200.0})


def test_an_integer_parameter_is_bound_as_an_integer(fmu_path, tmp_path):
    """creep_law is an Integer variable: bound as ssv:Integer, libcosim applies it (the front
    wheelset then moves as fmpy's simulate_fmu with saturated creep, apart from the last
    internal step as above, and not as with linear creep), and a value that is not whole is
    refused."""
    import fmpy

    path = bs.write_ssp(tmp_path / "saturated.ssp", fmu_path, None, v=V, front_y0=0.004,
                        wheelset={"creep_law": 1})
    with zipfile.ZipFile(path) as z:
        ssd = z.read("SystemStructure.ssd").decode()
    assert '<ssv:Parameter name="creep_law">\n' in ssd and '<ssv:Integer value="1"' in ssd
    bs.validate(path)
    run = bs.run_libcosim(path, 1.0, 1e-3, signals={"front.y": bs.SIGNALS["front.y"]})
    runs = {law: fmpy.simulate_fmu(fmu_path, start_values={"v": V, "y0": 0.004, "creep_law": law},
                                   stop_time=1.0, output_interval=1e-3, output=["y"])["y"]
            for law in (0, 1)}
    saturated = np.abs(run["front.y"] - runs[1])[:-10].max()
    assert saturated < 1e-12 * 0.004
    assert np.abs(run["front.y"] - runs[0]).max() > 1e3 * saturated + 1e-9
    with pytest.raises(UsageError, match="front.creep_law is an Integer"):
        bs.write_ssp(tmp_path / "half.ssp", fmu_path, None, wheelset={"creep_law": 1.5})
