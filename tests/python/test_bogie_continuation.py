"""The bogie's critical speeds by continuation (`wheelset-hunting bogie`, default `--method
continuation`) on BogieHunting.fmu, held against the Rust reference `bogie-reference`, which
integrates the same model without the FMU: its eigenvalue critical speed, and plain runs read
without any measurement machinery on either side of the limit speed found."""

import math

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


def test_a_torus_on_the_branch_leaves_the_speeds_it_cannot_decide_empty():
    """Secondary yaw dampers (frame.cx2 = 2e5), chi = 100: the branch from the Hopf point
    loses its stability at a torus bifurcation, and the reference, from the paper's 5 mm
    start, hunts over 5 mm at 55 m/s, below v_linear, on a cycle of another branch. So an
    amplitude-limit speed of inf (never over 5 mm) would be wrong: the row leaves it empty
    and says why."""
    s = bc.SETTINGS
    row = bk.critical_speeds("displacement", 100.0, "bogie", {"frame.cx2": 2e5}, s)
    assert "NS" in row.note
    assert math.isnan(row.v_amplitude_limit) and math.isnan(row.v_nonlinear)
    assert row.status_300kmh == "off the branch"
    values = bc.law_values("displacement", 100.0)
    # The start's keywords come last in plain_run: they set the yaw dampers over its frame.
    t, y, _, _ = plain_run(values, 55.0, 30.0, front_y0=0.005, **{"frame.cx2": 2e5})
    assert 55.0 < row.v_linear
    assert 0.005 < window_max(t, y, 25.0, 30.0) < 0.05  # a bounded cycle, not a divergence
    assert window_max(t, y, 20.0, 25.0) == pytest.approx(window_max(t, y, 25.0, 30.0), rel=0.02)
