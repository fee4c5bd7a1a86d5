"""The continuation of the hunting branch (wheelset_hunting.continuation), each result held
against a reference it does not compute itself: the FMU's own eigenvalue critical speed, the
linear law's lack of isolated cycles, long simulations through the package's Fmu (decay of a
perturbation, departure from an unstable cycle), the study's simulated nonlinear critical
speed, and the FMI 3.0 edition against the FMI 2.0 one."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from wheelset_hunting.continuation import ContinuationSettings, FlowMap, continue_branch, hopf_point
from wheelset_hunting.fmu import Segment, model_from_path
from wheelset_hunting.laws import LAWS, law_values
from wheelset_hunting.paths import FMI3_WHEELSET_FMU, MONOLITHIC_FMU, WHEELSET_FMU
from wheelset_hunting.signals import peaks_hermite
from wheelset_hunting.study.options import CONTACT

STATES = ["y", "yd", "psi", "psid"]


def contact_case(law, chi):
    return {**law_values(law, chi), **CONTACT}


@pytest.mark.parametrize("chi", [50.0, 400.0])
@pytest.mark.parametrize("law", sorted(LAWS))
def test_hopf_point_is_the_fmus_eigenvalue_critical_speed(law, chi):
    values = law_values(law, chi)
    hopf = hopf_point(FlowMap(WHEELSET_FMU, values), 1.0, 300.0)
    v_crit = model_from_path(WHEELSET_FMU).calculated(values)["v_crit_linear"]
    assert abs(hopf.p - v_crit) < 1e-6, (hopf.p, v_crit)
    assert hopf.omega > 0 and hopf.crossing_rate > 0


@pytest.mark.parametrize("law", ["linear", "none"])
def test_a_linear_law_has_no_branch_of_isolated_cycles(law):
    """Linear creep, no flange, a linear damper: x' = A x, a centre at the Hopf point with
    cycles of every amplitude and none elsewhere."""
    branch = continue_branch(FlowMap(WHEELSET_FMU, law_values(law, 100.0)))
    assert branch.status == "centre", (branch.status, branch.reason)
    assert "no branch of isolated cycles" in branch.reason
    assert branch.nonlinear_critical() == math.inf or branch.status == "centre"
    cycles = [p for p in branch.points if p.kind != "HB"]
    assert len(cycles) == 2  # nothing continued beyond the two probes
    # Both probes lie on the Hopf point and are neutral (a second multiplier 1).
    for p in cycles:
        assert abs(p.p - branch.hopf.p) < 1e-6
        assert abs(abs(p.multipliers[0]) - 1) < 1e-5


def settled_branch(values, high, limits=None):
    flow = FlowMap(WHEELSET_FMU, values)
    return continue_branch(flow, ContinuationSettings(p_max=high), limits)


def simulate(values, point, periods, perturb=1.0, step_fraction=64):
    """The package's Fmu from the cycle's phase point (y scaled by `perturb`), at the
    shooting tolerance: (peak times, |peaks| of y)."""
    start = dict(zip(["y0", "yd0", "psi0", "psid0"], map(float, point.x0)))
    start["y0"] *= perturb
    h = point.T / step_fraction
    run = model_from_path(WHEELSET_FMU).run({**values, **start, "v": point.p},
                                           [Segment(round(periods * step_fraction) * h, h)],
                                           ["y", "yd"], tolerance=1e-10)
    return peaks_hermite(run["time"], run["y"], run["yd"])


def test_floquet_multiplier_is_the_decay_rate_of_a_perturbation():
    values = law_values("displacement", 100.0)
    branch = settled_branch(values, 66.0)
    # A stable cycle whose slowest non-trivial multiplier is real and dominates.
    point = next(p for p in branch.regular if p.stable and 0.85 < abs(p.multipliers[0]) < 0.95
                 and abs(p.multipliers[0].imag) < 1e-9 and abs(p.multipliers[1]) < 0.3)
    assert point.trivial_check < 1e-5
    sigma = math.log(abs(point.multipliers[0])) / point.T
    times, amps = simulate(values, point, 40, perturb=1.01)
    maxima = times[::2], amps[::2]  # one peak of each sign per period: take every other
    excess = np.abs(maxima[1] - point.amplitude_y)
    keep = (maxima[0] > 3 * point.T) & (excess > 1e-4 * point.amplitude_y)
    slope = np.polyfit(maxima[0][keep], np.log(excess[keep]), 1)[0]
    assert keep.sum() >= 10
    assert abs(slope - sigma) < 0.02 * abs(sigma), (slope, sigma)


def test_an_unstable_cycle_started_on_it_stays_then_leaves():
    values = contact_case("none", 100.0)
    branch = settled_branch(values, 70.0)
    point = max((p for p in branch.regular if not p.stable), key=lambda p: abs(p.multipliers[0]))
    mu = abs(point.multipliers[0])
    assert mu > 1.005
    times, amps = simulate(values, point, 5000, step_fraction=32)
    relative = np.abs(amps / point.amplitude_y - 1)
    periods = times / point.T
    assert np.all(relative[periods < 200] < 1e-4), relative[periods < 200].max()
    assert relative[-1] > 0.05
    # It leaves along the unstable multiplier: the excess grows by mu per period.
    grow = (relative > 1e-5) & (relative < 1e-2)
    rate = np.polyfit(times[grow], np.log(relative[grow]), 1)[0]
    assert abs(rate - math.log(mu) / point.T) < 0.1 * math.log(mu) / point.T


@pytest.mark.parametrize("law", ["none", "power", "displacement"])
def test_nonlinear_critical_speed_is_the_simulations(law):
    """The contact study's v_nonlinear (down sweep, bisection on the lowest cycle to its
    limit_tol, 0.05 m/s): the lowest fold, or the Hopf point where it is supercritical. The
    simulation is held to its own tolerance: the bisection's bracket widened by limit_tol."""
    from wheelset_hunting.study import analysis as an
    from wheelset_hunting.study.contact import LARGE_START
    from wheelset_hunting.study.tasks import contact_branches

    values = contact_case(law, 100.0)
    s = an.Settings(sweep_high=70.0, sweep_step=2.0, sample_step=0.005, chunk=1.0, t_max=40.0,
                    sweep_low=30.0, limit_tol=0.05, transient_chunks=1)
    simulated = contact_branches(model_from_path(WHEELSET_FMU),
                                 {"values": values, "settings": s.as_dict(),
                                  "large_start": LARGE_START})["lowest"]
    branch = settled_branch(values, 70.0)
    v_continued = branch.nonlinear_critical()
    assert abs(v_continued - simulated["v"]) <= s.limit_tol, (v_continued, simulated)
    if branch.hopf_type == "subcritical":
        assert branch.folds and v_continued < branch.hopf.p
        assert v_continued <= simulated["v_cycle"] + 1e-9  # the lowest cycle the simulation held


def test_bogie_branch_continues_past_its_hopf_point():
    values = {"chi": 100.0, **LAWS["displacement"]}
    flow = FlowMap(MONOLITHIC_FMU, values)
    assert flow.n == 12 and all("E_diss" in q for q in flow.orbit.quadratures)
    branch = continue_branch(flow, ContinuationSettings(max_points=10))
    cycles = [p for p in branch.points if p.kind != "HB"]
    assert len(cycles) >= 8, (branch.status, branch.reason)
    assert all(p.trivial_check < 1e-4 for p in cycles)
    # The cycles grow away from the Hopf point, on the side where the centre is unstable
    # (supercritical) or stable (subcritical), and their period tends to 2 pi / omega.
    assert cycles[-1].amplitude_y > 10 * cycles[0].amplitude_y
    assert abs(cycles[0].T - branch.hopf.period) < 1e-3 * branch.hopf.period
    # The Hopf point is where the FMU's Jacobian has its critical pair on the axis.
    lam = branch.hopf.equilibrium.eigenvalues
    assert abs(lam.real.max()) < 1e-8 * abs(lam).max()


def test_fmi3_edition_gives_the_same_hopf_point_and_cycles():
    values = law_values("displacement", 100.0)
    settings = ContinuationSettings(max_points=6)
    two = continue_branch(FlowMap(WHEELSET_FMU, values), settings)
    three = continue_branch(FlowMap(FMI3_WHEELSET_FMU, values), settings)
    v_crit = model_from_path(WHEELSET_FMU).calculated(values)["v_crit_linear"]
    assert abs(three.hopf.p - v_crit) < 1e-6
    assert abs(three.hopf.p - two.hopf.p) < 1e-9
    assert len(three.points) == len(two.points)
    for a, b in zip(two.points, three.points):
        assert abs(a.p - b.p) < 1e-9 and abs(a.amplitude_y - b.amplitude_y) < 1e-12


def test_continue_command_writes_the_branch(tmp_path):
    entry = Path(sys.executable).parent / "wheelset-hunting"
    done = subprocess.run([str(entry), "continue", "--law", "none", "--chi", "100", "--contact",
                           "--high", "70", "--out", str(tmp_path)], capture_output=True,
                          text=True, env={"PATH": "/usr/bin:/bin", "MPLBACKEND": "Agg"}, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "subcritical" in done.stdout and "fold: v = 61.22" in done.stdout
    header = (tmp_path / "branch.csv").read_text().splitlines()[0].split(",")
    assert {"v", "amplitude_y", "stable", "kind", "x0.y"} <= set(header)
    assert (tmp_path / "branch.png").stat().st_size > 10_000


@pytest.mark.parametrize("argv, reason", [
    (["continue", "--chi", "-5"], "chi"),
    (["continue", "--parameter", "no_such"], "no_such"),
    (["continue", "--low", "80", "--high", "60"], "--low"),
    (["continue", "--chi", "nan"], "finite"),
])
def test_continue_bad_arguments(expect_refusal, argv, reason):
    expect_refusal(argv, reason)


def test_a_branch_in_chi_meets_the_branch_in_v_at_the_same_cycle():
    """Continuation in another parameter than v. At v = 62 m/s the power law's branch in chi
    starts where the FMU's eigenvalue critical speed is 62 m/s (a Hopf point in chi), and at
    chi = 100 it holds the cycle that the branch in v holds at 62 m/s: one cycle reached
    along two different paths, the same period, amplitude and stability."""
    v, chi = 62.0, 100.0
    along_v = continue_branch(FlowMap(WHEELSET_FMU, law_values("power", chi)),
                              ContinuationSettings(p_max=70.0), marks=(v,))
    values = {**law_values("power", chi), "v": v}
    del values["chi"]
    along_chi = continue_branch(FlowMap(WHEELSET_FMU, values, parameter="chi"),
                                ContinuationSettings(p_min=20.0, p_max=400.0), marks=(chi,))
    assert along_chi.hopf is not None and along_chi.status == "done", along_chi.reason
    v_crit = model_from_path(WHEELSET_FMU).calculated(
        {**law_values("power", along_chi.hopf.p)})["v_crit_linear"]
    assert abs(v_crit - v) < 1e-6, (along_chi.hopf.p, v_crit)
    (a,), (b,) = along_v.at(v), along_chi.at(chi)
    assert abs(a.T - b.T) < 1e-8 * a.T, (a.T, b.T)
    assert abs(a.amplitude_y - b.amplitude_y) < 1e-5 * a.amplitude_y, (a.amplitude_y, b.amplitude_y)
    assert a.stable and b.stable
    assert abs(a.multipliers[0] - b.multipliers[0]) < 1e-6, (a.multipliers, b.multipliers)


def test_a_fold_counts_as_next_to_stable_cycles_by_its_neighbours_alone():
    """The three readings of the branch (the table's crossing, the level on the branch, the
    bogie's hysteresis) share one rule: a fold is next to a stable part when a neighbour is
    stable; its own flag, read with a multiplier at +1, does not count."""
    from types import SimpleNamespace

    from wheelset_hunting.continuation.branch import folds_next_to_stable

    def points(*flags):
        return [SimpleNamespace(kind=kind, stable=stable) for kind, stable in flags]

    opening = points(("", False), ("LP", False), ("", True))
    assert folds_next_to_stable(opening) == [opening[1]]
    between_unstable = points(("", False), ("LP", True), ("", False))
    assert folds_next_to_stable(between_unstable) == []
    at_the_end = points(("", True), ("LP", False))
    assert folds_next_to_stable(at_the_end) == [at_the_end[1]]
    assert folds_next_to_stable(points(("", True), ("", True))) == []
