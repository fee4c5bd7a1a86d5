"""The bogie's critical speeds by continuation (`wheelset-hunting bogie`, default `--method
continuation`) on BogieHunting.fmu, held against the Rust reference `bogie-reference`, which
integrates the same model without the FMU: its eigenvalue critical speed, and plain runs read
without any measurement machinery on either side of the limit speed found."""

import math

import numpy as np

import pytest

from test_bogie_critical import plain_run, window_max
from wheelset_hunting import bogie_continuation as bk
from wheelset_hunting import bogie_critical as bc


@pytest.fixture(scope="module")
def rows():
    """chi = 100, both laws, the bogie only (one process: the rows are run here)."""
    found = bk.run(bc.SETTINGS, [100.0], bc.vehicles(with_wheelset=False), _out(), workers=1)
    return {r.law: r for r in found}


def _out():
    import tempfile
    from pathlib import Path

    return Path(tempfile.mkdtemp(prefix="bogie-continued-"))


def test_linear_law_is_a_centre_at_the_references_critical_speed(rows):
    """Linear dampers and creep: a linear system, cycles of any amplitude at the Hopf point
    and none elsewhere, so every column is the Hopf point: the reference's eigenvalue
    critical speed (Rust linear algebra, not the FMU's directional derivatives)."""
    r = rows["linear"]
    v_reference, _ = bc.linear_critical(bc.law_values("linear", 100.0))
    assert r.v_linear == pytest.approx(v_reference, abs=1e-6)
    assert r.v_cycle == r.v_amplitude_limit == r.v_force_limit == r.v_nonlinear == r.v_linear
    assert r.status_300kmh == "unbounded" and not r.hysteresis


def test_amplitude_limit_speed_splits_plain_runs_of_the_reference(rows):
    """0.03 m/s on either side of the continued v_amplitude_limit, 60 s runs of the
    reference from the paper's 5 mm start settle under and over 5 mm (by 1.5%, the settling
    to 1e-3 over the last 10 s). The simulation's value, 33.58 m/s, fails this: at 33.55 m/s
    the reference settles at 5.06 mm."""
    r = rows["displacement"]
    assert r.v_linear < r.v_cycle < r.v_amplitude_limit < r.v_force_limit
    values = bc.law_values("displacement", 100.0)
    for dv, above in ((-0.03, False), (0.03, True)):
        t, y, _, _ = plain_run(values, r.v_amplitude_limit + dv, 60.0, front_y0=0.005)
        steady = window_max(t, y, 55.0, 60.0)
        assert (steady > 0.005) == above, (dv, steady)
        assert window_max(t, y, 50.0, 55.0) == pytest.approx(steady, rel=1e-3), "settled"


def test_force_limit_speed_splits_plain_runs_of_the_reference(rows):
    r = rows["displacement"]
    assert math.isfinite(r.v_force_limit)
    values = bc.law_values("displacement", 100.0)
    for dv, above in ((-0.05, False), (0.05, True)):
        t, _, force, _ = plain_run(values, r.v_force_limit + dv, 60.0, front_y0=0.005)
        assert (window_max(t, force, 55.0, 60.0) > 35e3) == above, dv


def test_bogie_method_is_a_choice(expect_refusal):
    expect_refusal(["bogie", "--method", "bisection"], "invalid choice")


YAW_DAMPERS = {"frame.cx2": 2e5}


def hopf_branch(chi):
    from wheelset_hunting.continuation import Continuation, FlowMap

    fmu, values = bk.case("displacement", chi, "bogie", YAW_DAMPERS)
    flow = FlowMap(fmu, values, tolerance=bk.SHOOTING_TOLERANCE)
    return flow, Continuation(flow, bk.branch_settings(bc.SETTINGS)).run()


def fmu_run(flow, cycle, v, t_end=60.0):
    """The bogie FMU from the continued cycle's state at speed v: time, max |y| of the two
    wheelsets (a plain run, no measurement machinery)."""
    from wheelset_hunting.fmu import Segment, model_from_path

    starts = dict(zip([s + "0" for s in flow.orbit.states], map(float, cycle.x0)))
    run = model_from_path(bk.MONOLITHIC_FMU).run({**flow.values, **starts, "v": v},
                                                 [Segment(t_end, 0.005)], ["front.y", "rear.y"])
    return run["time"], np.maximum(np.abs(run["front.y"]), np.abs(run["rear.y"]))


def test_a_torus_on_the_branch_leaves_the_speeds_it_cannot_decide_empty():
    """Secondary yaw dampers (frame.cx2 = 2e5), chi = 50: the branch from the Hopf point
    loses its stability at a torus bifurcation with its cycles under 5 mm, and above it the
    reference diverges from the paper's 5 mm start, so no cycle of another branch is there
    to start from. An amplitude-limit speed of inf (never over 5 mm) would be wrong: the row
    leaves it empty and says why."""
    from wheelset_hunting.continuation.on_branch import stable_end

    row = bk.critical_speeds("displacement", 50.0, "bogie", YAW_DAMPERS, bc.SETTINGS)
    assert "NS" in row.note and "left empty" in row.note
    assert math.isnan(row.v_amplitude_limit) and math.isnan(row.v_force_limit)
    assert row.v_linear < row.v_cycle < row.v_linear + 1.0  # supercritical, small cycles
    _, branch = hopf_branch(50.0)
    end = stable_end(branch)
    assert end.kind == "NS" and end.amplitude_y < 0.005
    values = bc.law_values("displacement", 50.0)
    # The start's keywords come last in plain_run: they set the yaw dampers over its frame.
    t, y, _, _ = plain_run(values, end.p + 2.0, 5.0, front_y0=0.005, **YAW_DAMPERS)
    assert window_max(t, y, 4.0, 5.0) > 0.02  # growing past 5 mm, not settling


def test_the_branch_through_a_simulated_cycle_answers_the_yaw_damper_bogie():
    """chi = 100: the branch from the Hopf point ends at a torus at 65.9 m/s, where the
    paper's 5 mm start settles on a large cycle. The branch through that cycle folds far
    below v_linear (a subcritical bogie: hysteresis) and its stable part crosses 5 mm just
    above the fold. Plain runs of the FMU from the continued cycles: from the fold's cycle
    the hunting persists 0.05 m/s above the fold and dies out 0.05 m/s below it; from the
    5 mm cycle it settles under 5 mm 0.03 m/s below the crossing and over it 0.03 m/s above."""
    from wheelset_hunting.continuation.branch import folds_next_to_stable
    from wheelset_hunting.continuation.on_branch import lowest_stable_level, stable_end

    row = bk.critical_speeds("displacement", 100.0, "bogie", YAW_DAMPERS, bc.SETTINGS)
    assert "a run from 5 mm settles on" in row.note
    assert row.hysteresis and row.v_cycle < row.v_linear - 5.0
    flow, branch = hopf_branch(100.0)
    cont, other = bk.branch_from_run(flow, bc.SETTINGS, stable_end(branch).p)
    fold = min(folds_next_to_stable(other.points), key=lambda f: f.p)
    assert row.v_cycle == pytest.approx(fold.p, abs=1e-6)
    for dv, persists in ((0.05, True), (-0.05, False)):
        t, y = fmu_run(flow, fold, fold.p + dv)
        assert (window_max(t, y, 55.0, 60.0) > 0.003) == persists, dv
    crossing = lowest_stable_level(cont, other, "amplitude_y", bc.SETTINGS.amplitude_limit)
    assert row.v_amplitude_limit == pytest.approx(crossing.p, abs=1e-6)
    for dv, above in ((0.03, True), (-0.03, False)):
        t, y = fmu_run(flow, crossing, crossing.p + dv)
        assert (window_max(t, y, 55.0, 60.0) > 0.005) == above, dv
