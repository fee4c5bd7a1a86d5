"""The bogie co-simulated by wheelset_hunting.bogie_cosim (two wheelset FMU instances and the
bogie-frame FMU) against the monolithic Rust reference (target/release/bogie-reference, built by
`cargo test --release` before pytest runs)."""

import pytest

from wheelset_hunting import bogie_cosim as bc
from wheelset_hunting import track as ti
from wheelset_hunting.paths import REFERENCE_BINARY

T_END = 2.0


@pytest.fixture(scope="module")
def reference():
    assert REFERENCE_BINARY.exists(), "build it: cargo build --release --bin bogie-reference"
    return bc.reference(T_END, 1e-4, v=30.0)


@pytest.fixture(scope="module")
def error(fmu_path, frame_fmu, reference):
    """The coupling error of `method` at step h."""
    def measure(method, h):
        run = bc.cosimulate(fmu_path, method, h, T_END, v=30.0, frame_fmu=frame_fmu)
        return bc.coupling_error(run, reference)
    return measure


def test_gauss_seidel_agrees_with_the_reference_at_the_reported_step(error):
    """README: Gauss-Seidel at h = 2e-4 s stays under 1% (measured 0.40%), and the error is of
    first order in h (the frame sees the wheelset reactions held over the step)."""
    fine = error("gauss-seidel", 2e-4)
    coarse = error("gauss-seidel", 4e-4)
    assert fine < 0.005, fine
    assert 1.6 < coarse / fine < 2.4, (fine, coarse)


def test_jacobi_agrees_with_the_reference_at_the_reported_step(error):
    """README: Jacobi at h = 1e-4 s stays under 1% (measured 0.53%)."""
    assert error("jacobi", 1e-4) < 0.006


def test_extrapolated_jacobi_is_of_second_order(error):
    """README: Jacobi with input extrapolation at h = 1e-3 s: 5.7e-4 (under 0.1%); doubling the
    step multiplies the error by about four."""
    fine = error("jacobi-extrapolated", 1e-3)
    coarse = error("jacobi-extrapolated", 2e-3)
    assert fine < 1e-3, fine
    assert 3.0 < coarse / fine < 5.0, (fine, coarse)


def test_bogie_on_the_b176_track_agrees_with_the_reference(fmu_path, frame_fmu, tmp_path):
    """The bogie starting centred on the high-level ORE/ERRI B176 alignment at 30 m/s, driven
    only by the track inputs of the two FMU instances (the rear one 2a/v later). README:
    extrapolated Jacobi at h = 1e-3 s: 1.7e-4; Gauss-Seidel at 1e-3 s: 3.4e-3."""
    import numpy as np

    v = 30.0
    t, y, yd = ti.time_signal(v, T_END, 1e-4, level="high", seed=5)
    csv = tmp_path / "track.csv"
    np.savetxt(csv, np.column_stack([t, y, yd]), delimiter=",",
               header="time,track_y,track_yd", comments="", fmt="%.17g")
    ref = bc.reference(T_END, 1e-4, v=v, front_y0=0.0, track_csv=csv)
    assert np.abs(ref["front.y"]).max() > np.abs(y).max(), "the track drives the bogie"

    def run(method):
        cosim = bc.cosimulate(fmu_path, method, 1e-3, T_END, v=v, front_y0=0.0,
                              frame_fmu=frame_fmu, track=(t, y, yd))
        return bc.coupling_error(cosim, ref)

    assert run("jacobi-extrapolated") < 3e-4
    assert run("gauss-seidel") < 5e-3
