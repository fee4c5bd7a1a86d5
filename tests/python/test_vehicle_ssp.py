"""The vehicle from seven FMUs (wheelset_hunting.vehicle): four WheelsetHunting, two
BogieFrame and one CarBody in one .ssp, checked against the SSP 1.0 schema, run by libcosim,
Ecos and fmpy's simulate_ssp, and held against the bogie's own .ssp where the carbody cannot
move."""

import tempfile
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd

from wheelset_hunting import bogie_ssp as bs
from wheelset_hunting import ecos, vehicle

T_END = 2.0
H = 1e-3
V = 30.0
IMMOVABLE = {"mass": 1e14, "roll_inertia": 1e14, "yaw_inertia": 1e14}


@pytest.fixture(scope="module")
def ssp(tmp_path_factory):
    return vehicle.write_ssp(tmp_path_factory.mktemp("vehicle") / "vehicle.ssp", step=H,
                             t_end=T_END, v=V)


@pytest.fixture(scope="module")
def libcosim_run(ssp):
    return bs.run_libcosim(ssp, T_END, H, signals=vehicle.SIGNALS)


def test_the_vehicle_ssp_validates_and_carries_the_masters_annotations(ssp):
    """Against the SSP 1.0 XSDs (pyssp-standard and fmpy); seven components, 40 connections;
    libcosim's fixed-step algorithm and OMSimulator's annotation of a fixed-step (weakly
    coupled) system, which its command line needs to load an .ssp."""
    assert bs.validate(ssp) == ["SystemStructure.ssd"]
    system = read_ssd(str(ssp)).system
    assert sorted(c.name for c in system.elements) == sorted(vehicle.fmu_files())
    assert len(system.connections) == 40 == len(vehicle.connections())
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
        assert {"resources/WheelsetHunting.fmu", "resources/BogieFrame.fmu",
                "resources/CarBody.fmu"} <= set(z.namelist())
    oms = root.find(f".//{{{bs.OMS_NS}}}FixedStepMaster")
    assert oms is not None and float(oms.get("stepSize")) == H
    annotation = root.find(f"{{{bs.NS['ssd']}}}System/{{{bs.NS['ssd']}}}Annotations/"
                           f"{{{bs.NS['ssc']}}}Annotation")
    assert annotation.get("type") == "org.openmodelica"
    assert float(root.find(f".//{{{bs.NS['osp']}}}FixedStepAlgorithm").get("baseStepSize")) == H


def test_libcosim_and_ecos_run_the_seven_fmus_alike(libcosim_run):
    """Two masters written elsewhere, the same fixed-step Jacobi scheme: the same numbers to
    1e-11 of each signal's peak, and a motion that spreads from the front leading wheelset to
    every body (the connections carry it)."""
    with tempfile.TemporaryDirectory() as folder:
        run = ecos.simulate(ecos.separate_files(vehicle.fmu_files(), folder),
                            vehicle.connections(), vehicle.parameter_sets(v=V), vehicle.SIGNALS,
                            T_END, H)
    for key in vehicle.SIGNALS:
        peak = np.abs(libcosim_run[key]).max()
        assert peak > 1e-7, key
        assert np.abs(run[key] - libcosim_run[key]).max() < 1e-11 * peak, key


def test_fmpy_runs_the_vehicle_ssp_close_to_libcosim(ssp, libcosim_run):
    """fmpy's simulate_ssp runs the same file: Jacobi in libcosim's transfer order, but every
    connector starts at 0, so the frames get no reaction over the first step: within 5% of
    each signal's peak after 2 s, as for the bogie's .ssp (test_bogie_ssp)."""
    run = bs.run_fmpy_ssp(ssp, T_END, H, signals=vehicle.SIGNALS)
    assert bs.relative_difference(run, libcosim_run, names=tuple(vehicle.SIGNALS)) < 0.05


def test_with_an_immovable_carbody_each_bogie_is_the_bogies_own_ssp(tmp_path, libcosim_run):
    """Carbody mass and inertias 1e14: its pivots hardly move (~1e-11 m in 2 s under the
    secondary forces), and the front bogie runs as the bogie's own .ssp (a frame on a fixed
    carbody) from the same start, to 1e-10 m; the rear bogie, reached only through the
    carbody, stays within 1e-10 m of rest (1e-7 m and more with the carbody free)."""
    path = vehicle.write_ssp(tmp_path / "fixed.ssp", step=H, t_end=T_END, v=V,
                             carbody=IMMOVABLE)
    run = bs.run_libcosim(path, T_END, H, signals=vehicle.SIGNALS)
    bogie = bs.run_libcosim(bs.write_ssp(tmp_path / "bogie.ssp", v=V, step=H), T_END, H)
    for ours, theirs in (("front_lead.y", "front.y"), ("front_trail.y", "rear.y"),
                         ("front_frame.y", "frame.y")):
        assert np.abs(run[ours] - bogie[theirs]).max() < 1e-10, ours
    for key in ("rear_lead.y", "rear_trail.y", "rear_frame.y", "carbody.y"):
        assert np.abs(run[key]).max() < 1e-10, key
    # And with the carbody free, the same start reaches it and the rear bogie.
    assert np.abs(libcosim_run["carbody.y"]).max() > 1e-5
    assert np.abs(libcosim_run["rear_lead.y"]).max() > 1e-7


def test_the_seven_fmus_converge_to_the_vehicle_as_one_unit(libcosim_run, tmp_path):
    """VehicleHunting.fmu (the same model as one unit, at 1e-10) is what the co-simulations
    converge to: libcosim's error halves with its step (a first-order master: inputs held over
    the step), and the error-controlled master at TOL = 1e-4 is within 1e-3 of it in under a
    thousand steps. The error of each signal over its peak, yaw and roll as the lengths L psi
    and h2 phi."""
    from wheelset_hunting import master_table

    ref = vehicle.reference(T_END, V)
    weights = vehicle.scales()
    coarse = master_table.spline_error(libcosim_run, ref, weights)
    finer = master_table.spline_error(vehicle.run_master("libcosim", H / 2, T_END, tmp_path, V),
                                      ref, weights)
    assert 1.8 < coarse / finer < 2.2, (coarse, finer)
    assert finer < 0.06
    signals, result = vehicle.run_adaptive(1e-4, T_END, V)
    assert master_table.spline_error(signals, ref, weights) < 1e-3
    assert result.steps < 1000
