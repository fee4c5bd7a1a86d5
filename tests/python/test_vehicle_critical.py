"""The whole vehicle's nonlinear critical speeds by simulation (issue 28, part 5):
`vehicle_critical.VehicleFmu` as a simulator of the study's measurements, and the
displacement-dependent law's row at chi = 100 checked by long plain runs of
VehicleHunting.fmu, which decide on which side of each limit the motion settles without the
study's settling rules."""

import math

import numpy as np
import pytest

from wheelset_hunting import vehicle_critical as vc

LONG_RUN = 150.0
"""Simulated seconds of the plain runs that check the row: the vehicle's two bogies trade
their energy over tens of seconds, so the 40 s of the study's runs are not enough to see
where the motion goes from outside its rules."""


def amplitudes(v, y0, ends=(LONG_RUN,), law="displacement", yaw_dampers=False):
    """The largest |y| of the four wheelsets over the 10 s before each of `ends` [s], of a
    plain run from the front leading wheelset at y0, everything else at rest."""
    from wheelset_hunting.continuation.flow import spread
    from wheelset_hunting.fmu import model_description, model_from_path
    from wheelset_hunting.paths import VEHICLE_FMU

    model = model_from_path(VEHICLE_FMU)
    case = spread(model_description(VEHICLE_FMU), vc.values(law, 100.0, yaw_dampers))
    model.start({**case, "front.lead.y0": y0, "v": v}, 1e-8)
    names = [f"{w}.y" for w in vc.WHEELSETS]
    found = []
    for end in ends:
        model.advance(end - 10.0, end - 10.0 - model.time, names, record=False)
        tail = model.advance(end, 0.005, names)
        found.append(max(float(np.max(np.abs(tail[n]))) for n in names))
    return found


def settled_amplitude(v, y0):
    return amplitudes(v, y0)[0]


def test_the_simulator_continues_a_run_from_the_state_it_gives():
    """A run in chunks hands on all 30 states: a new run started from the state at the end
    of the first chunk follows the original's second chunk (to the integrator's tolerance:
    the restart begins a new step sequence)."""
    sim, s = vc.VehicleFmu(), vc.settings()
    case = vc.values("displacement", 100.0, False)
    first = list(sim.chunks(case, 40.0, sim.lateral_start(0.005), 2.0, s))
    assert len(first) == 2 and len(first[0].state) == 30
    again = next(iter(sim.chunks(case, 40.0, first[0].state, 1.0, s)))
    for a, b in zip(first[1].wheelsets, again.wheelsets):
        assert set(a) == {"y", "yd", "psi", "psid", "Y"}
        np.testing.assert_allclose(b["y"], a["y"], rtol=0, atol=1e-8)
        np.testing.assert_allclose(b["Y"], a["Y"], rtol=0, atol=1e-5 * np.max(np.abs(a["Y"])))
    # Four wheelsets, the front bogie's leading one first, each moving differently.
    assert len({float(w["y"][-1]) for w in first[1].wheelsets}) == 4


@pytest.fixture(scope="module")
def displacement_row():
    return vc.simulated_row("displacement", 100.0, False)


def test_the_displacement_laws_amplitude_limit_is_where_long_runs_cross_5_mm(displacement_row):
    """0.15 m/s below the simulated v_amplitude_limit a long run from 5 mm settles under
    5 mm, 0.15 m/s above it over 5 mm; and the hunting is bounded there (the 5 mm limit is
    below the force limit, which comes later)."""
    row = displacement_row
    assert row.v_linear < row.v_amplitude_limit < row.v_force_limit < 60.0
    assert row.v_nonlinear == row.v_amplitude_limit
    below = settled_amplitude(row.v_amplitude_limit - 0.15, 0.005)
    above = settled_amplitude(row.v_amplitude_limit + 0.15, 0.005)
    assert 0.004 < below < 0.005 < above < 0.006, (below, above)


def test_the_displacement_laws_hopf_point_is_supercritical_on_the_vehicle(displacement_row):
    """v_cycle (0.1 mm) lies within the bisection's tolerance of the eigenvalue critical speed
    or above it, no hysteresis: just below the Hopf point a long run from 2 mm dies out, slowly
    (the
    study's 40 s runs, trusting the trend, once read a cycle there: the two bogies' energy
    exchange made the largest amplitude rise for a while)."""
    row, s = displacement_row, vc.settings()
    assert row.v_cycle > row.v_linear - s.limit_tol
    assert row.v_cycle < row.v_linear + 1.0
    assert row.hysteresis is False
    early, middle, late = amplitudes(row.v_linear - 0.05, 0.002, (50.0, 100.0, LONG_RUN))
    assert late < middle < early < 0.001, (early, middle, late)


def test_a_linear_law_is_answered_by_its_eigenvalues_and_checked_by_growth_rates():
    """The linear law's columns are its eigenvalue critical speed; at chi = 100 without yaw
    dampers the growth-rate bisection lands a little above it, within 0.1 m/s (the second
    bogie's mode, still decaying there, slows the measured growth)."""
    row = vc.simulated_row("linear", 100.0, False)
    assert row.v_cycle == row.v_amplitude_limit == row.v_force_limit == row.v_linear
    assert row.v_linear - 0.01 < row.v_sim < row.v_linear + 0.1
    assert math.isinf(row.amplitude_300kmh_mm) and row.status_300kmh == "unbounded"


def test_the_nonlinear_table_is_taken_at_the_bogies_creep_coefficients():
    from wheelset_hunting import bogie_critical
    from wheelset_hunting.cli import build_parser

    args = build_parser().parse_args(["vehicle"])
    assert tuple(args.nonlinear_chi) == bogie_critical.CHIS


def test_the_table_on_two_workers_holds_each_row_once_in_order():
    """`simulated_table` on two worker processes: one row per law, chi and yaw damper case, in
    the order asked, each the row `simulated_row` computes in this process."""
    rows = vc.simulated_table([100.0, 200.0], laws=("linear",), workers=2)
    assert [(r["chi"], r["yaw_dampers"]) for r in rows] == [(100.0, 0), (100.0, 1),
                                                            (200.0, 0), (200.0, 1)]
    alone = vc.simulated_row("linear", 200.0, True)
    assert rows[3]["v_nonlinear"] == alone.v_nonlinear and rows[3]["v_sim"] == alone.v_sim
