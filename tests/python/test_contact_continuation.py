"""The contact study by continuation (`wheelset-hunting contact`, default `--method
continuation`) and the power law of the amplitude next to the Hopf point, each held against a
reference computed another way: the FMU's and Python's eigenvalue critical speeds, plain runs
of the FMU started on both sides of a continued cycle (which bracket the cycle they settle
on), and the exponent that the damper law's degree implies."""

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from wheelset_hunting.continuation import Continuation, ContinuationSettings, FlowMap
from wheelset_hunting.continuation.on_branch import cycle_at, hopf_exponent, segments
from wheelset_hunting.fmu import Segment, model_from_path
from wheelset_hunting.laws import LAWS, law_values
from wheelset_hunting.paths import WHEELSET_FMU
from wheelset_hunting.signals import peaks_hermite
from wheelset_hunting.study.contact import CSV_HEADER, contact_study
from wheelset_hunting.study.options import CONTACT, CONTACT_LAWS, Options

CHI = 100.0
STATES = ["y", "yd", "psi", "psid"]


@pytest.fixture(scope="module")
def study(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("contact_continued")
    options = Options(out=out, chi=[CHI], fmu=Path(fmu_path), scheduler="serial",
                      no_progress=True)
    assert options.method == "continuation", "the default"
    table, results = contact_study(options)
    return {"out": out, "table": table.set_index("law"), "results": results,
            "csv": pd.read_csv(out / "critical_speed_contact.csv").set_index("law")}


def settled_peaks(values, v, x0, periods, period):
    """|peaks| of y of a plain run of the FMU from the state x0 at the shooting tolerance."""
    start = dict(zip(["y0", "yd0", "psi0", "psid0"], map(float, x0)))
    h = period / 32
    run = model_from_path(WHEELSET_FMU).run({**values, **start, "v": v},
                                           [Segment(round(periods * 32) * h, h)], ["y", "yd"],
                                           tolerance=1e-10)
    return peaks_hermite(run["time"], run["y"], run["yd"])


def bracket(values, v, x0, amplitude, period, periods=300, spread=0.1):
    """The last peak of runs started on the cycle's state scaled by 1 -/+ spread: the motion
    between two cycles approaches the stable one monotonically from either side (a real
    dominant multiplier), so the two runs bracket it."""
    low = settled_peaks(values, v, np.asarray(x0) * (1 - spread), periods, period)[1][-1]
    high = settled_peaks(values, v, np.asarray(x0) * (1 + spread), periods, period)[1][-1]
    return low, high


PEAK_TOL = 1e-5
"""Relative error of a peak from 32 samples a period and the Hermite interpolant: a bracket
that has closed on the cycle holds the branch's amplitude to this."""


def inside(amplitude, low, high) -> bool:
    return min(low, high) * (1 - PEAK_TOL) <= amplitude <= max(low, high) * (1 + PEAK_TOL)


def x0_of(row):
    return [row[f"x0.{s}"] for s in STATES]


def test_csv_header_and_the_linear_critical_speed(study):
    """The issue's header, a row per law of the study; v_linear the FMU's v_crit_linear and
    the Python eigenvalues of eq. (3) (saturation and flange do not act at the centre); the
    continuation's Hopf point the same speed from the FMU's directional derivatives."""
    csv, table = study["csv"], study["table"]
    assert list(csv.reset_index().columns) == CSV_HEADER
    assert list(csv.index) == CONTACT_LAWS
    for law in CONTACT_LAWS:
        row = table.loc[law]
        assert row.v_linear == pytest.approx(row.v_python, rel=1e-5), law
        assert abs(row.v_hopf - row.v_linear) < 1e-6, law
        assert row.v_nonlinear <= row.v_linear + 1e-9


def test_supercritical_branch_starts_from_zero_at_v_linear(study):
    """The linear dampers: the cycle is born at v_linear with zero amplitude (today's
    simulation reports 6.23 mm there, the cycle of the next grid speed). 0.3 m/s above it
    plain runs from 0.9 and 1.1 times the continued cycle bracket a cycle of the branch's
    amplitude, well under 6 mm."""
    row = study["csv"].loc["linear"]
    assert row.v_nonlinear == pytest.approx(row.v_linear, abs=1e-9)
    assert row.amplitude_at_v_nonlinear_mm == 0.0
    result = study["results"][("linear", CHI)]
    points = [p for p in result["points"] if p["kind"] == "" and p["stable"]]
    near = min(points, key=lambda p: abs(p["v"] - (row.v_linear + 0.3)))
    assert 0.1 < near["v"] - row.v_linear < 0.5, near["v"]
    low, high = bracket(case("linear"), near["v"], x0_of(near), near["amplitude_y"],
                        near["period"])
    assert inside(near["amplitude_y"], low, high), (low, near["amplitude_y"], high)
    assert high - low < 0.01 * near["amplitude_y"]
    assert near["amplitude_y"] < 3e-3


def case(law):
    return {**law_values(law, CHI), **CONTACT}


def test_the_fold_is_where_hunting_on_the_flange_ends(study):
    """No dampers: a subcritical Hopf point, the branch turns at a fold where the cycle
    grazes the flange. A plain run started on the fold's cycle 0.02 m/s above the fold
    keeps hunting on the flange (within 2% of the fold's amplitude after 40 s); 0.05 m/s
    below it the same start collapses below the clearance."""
    row = study["csv"].loc["none"]
    result = study["results"][("none", CHI)]
    assert result["how"] == "fold" and result["hopf_type"] == "subcritical"
    fold = next(p for p in result["points"] if p["kind"] == "LP")
    assert row.v_nonlinear == pytest.approx(fold["v"], abs=1e-4)
    assert row.amplitude_at_v_nonlinear_mm == pytest.approx(fold["amplitude_y"] * 1e3, rel=1e-5)
    assert abs(fold["amplitude_y"] - CONTACT["flange_clearance"]) < 1e-5, "grazing"
    periods = 40.0 / fold["period"]
    _, above = settled_peaks(case("none"), fold["v"] + 0.02, x0_of(fold), periods, fold["period"])
    assert above[-1] == pytest.approx(fold["amplitude_y"], rel=0.02)
    _, below = settled_peaks(case("none"), fold["v"] - 0.05, x0_of(fold), periods, fold["period"])
    assert below[-1] < 0.9 * CONTACT["flange_clearance"]


@pytest.mark.parametrize("law, theory", [("power", 0.5), ("power_alpha0", 1.0),
                                         ("displacement", 1 / 2.1)])
def test_amplitude_follows_the_power_the_damper_law_implies(law, theory):
    """The paper's model (linear creep, no flange): the damper force of eq. (4) is of degree
    k = alpha + beta in the motion, its energy per cycle ~ A^(k+1) against the creep's
    (v - v_H) A^2, so A ~ (v - v_H)^(1/(k-1)): 1/2 only for the cubic power law (k = 3),
    1 for alpha = 0 (k = 2), 1/2.1 for the displacement-dependent law (k = 3.1). Measured
    from the branch's cycles of 0.2 mm and the next (~0.5 mm), v_H the Hopf point."""
    flow = FlowMap(WHEELSET_FMU, law_values(law, CHI))
    branch = Continuation(flow, ContinuationSettings(max_points=4)).run()
    assert branch.hopf_type == "supercritical"
    assert hopf_exponent(branch) == pytest.approx(theory, rel=0.02)


def test_the_exponent_against_a_tight_simulation():
    """The displacement-dependent law, paper's model: at v_H + 0.2 and v_H + 0.8 m/s (v_H
    the FMU's v_crit_linear) plain runs at the shooting tolerance from 0.9 and 1.1 times the
    continued cycle bracket the cycle they settle on to 0.5%; the branch's amplitude lies in
    each bracket, and the exponent of the simulated amplitudes is the branch's to 1% and
    1/2.1 to 3% (the local exponent drifts as the amplitude grows)."""
    values = law_values("displacement", CHI)
    v_h = model_from_path(WHEELSET_FMU).calculated(values)["v_crit_linear"]
    cont = Continuation(FlowMap(WHEELSET_FMU, values), ContinuationSettings(p_max=v_h + 1.0))
    branch = cont.run()
    simulated, continued = [], []
    for dv in (0.2, 0.8):
        a, b = next((a, b) for a, b in segments(branch) if a.p <= v_h + dv <= b.p)
        cycle = cycle_at(cont, a, b, v_h + dv)
        low, high = bracket(values, cycle.p, cycle.x0, cycle.amplitude_y, cycle.T)
        assert inside(cycle.amplitude_y, low, high), (dv, low, cycle.amplitude_y, high)
        assert high - low < 5e-3 * cycle.amplitude_y, (dv, low, high)
        simulated.append(0.5 * (low + high))
        continued.append(cycle.amplitude_y)
    ratio = math.log(0.8 / 0.2)
    beta_sim = math.log(simulated[1] / simulated[0]) / ratio
    beta_branch = math.log(continued[1] / continued[0]) / ratio
    assert beta_sim == pytest.approx(beta_branch, rel=0.01)
    assert beta_sim == pytest.approx(1 / (LAWS["displacement"]["damper_y.alpha"]
                                          + LAWS["displacement"]["damper_y.beta"] - 1), rel=0.03)


def test_contact_method_is_a_choice(expect_refusal):
    expect_refusal(["contact", "--method", "shooting"], "invalid choice")
