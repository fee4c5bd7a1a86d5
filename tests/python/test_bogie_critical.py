"""The bogie's critical speeds of scripts/bogie_critical.py, each checked against something
computed another way: the linearisation written here in numpy from the equations of the
README (not the Rust code), plain runs of the reference read without the script's
measurement machinery, and the single wheelset of the paper study.

The reference binary (target/release/bogie-reference) is built by `cargo test --release`
before pytest runs, or by `cargo build --release --bin bogie-reference`."""

import math

import numpy as np
import pytest

from wheelset_hunting import bogie_critical as bc
from wheelset_hunting.bogie_cosim import frame_parameters
from wheelset_hunting.fmu import start_values
from wheelset_hunting.paths import WHEELSET_FMU
from wheelset_hunting.study import analysis as an

WHEELSET = start_values(WHEELSET_FMU)
"""Section 3 of the paper: the wheelset FMU's defaults, which are the reference's."""
FRAME = frame_parameters()
"""The frame of the README's bogie section: the frame FMU's defaults (passed explicitly to the
reference below)."""
FRAME_ARGS = {f"frame.{k}": v for k, v in FRAME.items()}


@pytest.fixture(scope="module")
def binary():
    assert bc.BINARY.exists(), "build it: cargo build --release --bin bogie-reference"
    return bc.BINARY


@pytest.fixture(scope="module")
def quick(binary, tmp_path_factory):
    """The --quick run of scripts/bogie_critical.py (chi = 100, both laws, bogie and single wheelset)."""
    out = tmp_path_factory.mktemp("bogie_critical")
    rows = bc.run(bc.QUICK, [100.0], bc.vehicles(), out)
    return {(r.law, r.vehicle): r for r in rows}, out


def bogie_matrix(chi, c, v, p=WHEELSET, f=FRAME):
    """State matrix of the bogie with linear primary dampers c (both directions), written from
    eq. (3) with springs and dampers on the motion relative to the frame, and the frame
    equations of the README. States: front y, yd, psi, psid; rear the same; frame y_f, yd_f,
    psi_f, psid_f."""
    two_chi_q = 2 * chi * p["Q"]
    a = np.zeros((12, 12))
    frame = 8
    for w, sign in ((0, 1.0), (4, -1.0)):
        arm = sign * f["a"]
        # Frame motion at the wheelset, as a row over the frame states (y, yd, psi, psid).
        y_f = np.zeros(12)
        y_f[frame], y_f[frame + 2] = 1.0, arm
        yd_f = np.zeros(12)
        yd_f[frame + 1], yd_f[frame + 3] = 1.0, arm
        psi_f, psid_f = np.eye(12)[frame + 2], np.eye(12)[frame + 3]
        e_ = np.eye(12)
        lateral, lateral_rate = e_[w] - y_f, e_[w + 1] - yd_f
        yaw, yaw_rate = p["b"] * (e_[w + 2] - psi_f), p["b"] * (e_[w + 3] - psid_f)
        ty2 = two_chi_q * (e_[w + 1] / v - e_[w + 2])  # 2*Ty
        tx2 = two_chi_q * (p["lambda"] / p["r"] * e_[w] + p["e"] / v * e_[w + 3])  # 2*Tx
        force = 2 * p["ky"] * lateral + 2 * c * lateral_rate  # on the frame
        moment = 2 * p["b"] * (p["kx"] * yaw + c * yaw_rate)
        a[w] = e_[w + 1]
        a[w + 1] = -(ty2 + force) / p["m0"]
        a[w + 2] = e_[w + 3]
        a[w + 3] = -(p["e"] * tx2 + moment) / p["I0z"]
        a[frame + 1] += force / f["mass"]
        a[frame + 3] += (moment + arm * force) / f["yaw_inertia"]
    a[frame] = np.eye(12)[frame + 1]
    a[frame + 2] = np.eye(12)[frame + 3]
    a[frame + 1, frame] -= 2 * f["ky2"] / f["mass"]
    a[frame + 1, frame + 1] -= 2 * f["cy2"] / f["mass"]
    b2sq = f["b2"] ** 2
    a[frame + 3, frame + 2] -= 2 * b2sq * f["kx2"] / f["yaw_inertia"]
    a[frame + 3, frame + 3] -= 2 * b2sq * f["cx2"] / f["yaw_inertia"]
    return a


def numpy_critical_speed(chi, c):
    """Lowest speed where an eigenvalue of `bogie_matrix` crosses into the right half-plane:
    a scan in 0.25 m/s steps from 2 m/s, then bisection."""
    def abscissa(v):
        return np.linalg.eigvals(bogie_matrix(chi, c, v)).real.max()

    grid = np.arange(2.0, 200.0, 0.25)
    k = next(i for i, v in enumerate(grid) if abscissa(v) > 0)
    lo, hi = grid[k - 1], grid[k]
    while hi - lo > 1e-9:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if abscissa(mid) > 0 else (mid, hi)
    return 0.5 * (lo + hi)


def plain_run(values, v, t_end, **start):
    """A run of the reference read in one piece: time, |y| of both wheelsets, |Y| of both."""
    import subprocess

    args = {**values, **FRAME_ARGS, "v": v, "t_end": t_end, "dt": 0.005, "tol": 1e-8,
            "front_y0": 0.0, **start}
    text = subprocess.run([str(bc.BINARY), *(f"{k}={x}" for k, x in args.items())],
                          capture_output=True, text=True, check=True).stdout
    data = np.genfromtxt(text.splitlines(), delimiter=",", names=True, deletechars="")
    y = np.maximum(np.abs(data["front.y"]), np.abs(data["rear.y"]))
    force = [2 * values["chi"] * WHEELSET["Q"] * (data[f"{w}.yd"] / v - data[f"{w}.psi"])
             for w in ("front", "rear")]
    return data["time"], y, np.maximum(np.abs(force[0]), np.abs(force[1])), data


def window_max(t, signal, lo, hi):
    return float(signal[(t >= lo) & (t <= hi)].max())


@pytest.mark.parametrize("law, c", [("linear", 1e4), ("displacement", 500.0)])
@pytest.mark.parametrize("chi", [50.0, 400.0])
def test_reference_critical_speeds_match_a_numpy_linearisation(binary, law, c, chi):
    """`bogie-reference critical` (the script's v_linear) against the eigenvalues of the
    linearisation written here; the displacement law linearises to its viscous c = 500.
    The single-wheelset column against the study's own Python eigenvalues of eq. (3)."""
    bogie, wheelset = bc.linear_critical({**bc.law_values(law, chi), **FRAME_ARGS})
    assert bogie == pytest.approx(numpy_critical_speed(chi, c), rel=1e-6)
    params = {**WHEELSET, **bc.law_values(law, chi)}
    assert wheelset == pytest.approx(an.python_critical_speed(params), rel=1e-6)
    # And the immovable frame of the script is the single wheelset.
    fixed, _ = bc.linear_critical({**bc.law_values(law, chi), **bc.IMMOVABLE_FRAME})
    assert fixed == pytest.approx(wheelset, rel=1e-6)


@pytest.mark.parametrize("law, seed", [("linear", 0.005), ("displacement", 1e-4)])
def test_simulation_decays_below_and_grows_above_the_linear_critical_speed(binary, law, seed):
    """0.97 v_linear decays, 1.03 v_linear grows: plain runs of the nonlinear bogie, read by
    the largest |y| in two windows (the displacement law from a 0.1 mm start, where its
    nonlinear term is negligible)."""
    values = bc.law_values(law, 100.0)
    v_linear, _ = bc.linear_critical({**values, **FRAME_ARGS})
    for factor, grows in ((0.97, False), (1.03, True)):
        t, y, _, _ = plain_run(values, factor * v_linear, 16.0, front_y0=seed)
        early, late = window_max(t, y, 4.0, 6.0), window_max(t, y, 14.0, 16.0)
        assert (late > 1.3 * early) if grows else (late < early / 1.3), (factor, early, late)


def test_a_continued_run_repeats_the_uninterrupted_one(binary):
    """The initial-state arguments (what the sweeps' continuation relies on): a run to 1.5 s
    continued from its last CSV row for 1.5 s ends where the run to 3 s ends."""
    values = {**bc.law_values("displacement", 100.0), **FRAME_ARGS}
    whole = plain_run(values, 40.0, 3.0, front_y0=0.005)[3]
    first = plain_run(values, 40.0, 1.5, front_y0=0.005)[3]
    start = {n: float(first[c][-1]) for n, c in zip(bc.START_NAMES, bc.STATE_COLUMNS)}
    second = plain_run(values, 40.0, 1.5, **start)[3]
    assert abs(start["frame_psi0"]) > 1e-4 and abs(start["rear_yd0"]) > 1e-3, "all states move"
    for column in bc.STATE_COLUMNS:
        scale = np.abs(whole[column]).max()
        assert abs(second[column][-1] - whole[column][-1]) < 1e-6 * scale, column


def test_the_linear_law_simulated_critical_speed_is_the_eigenvalue_one(quick):
    rows, _ = quick
    for vehicle in ("bogie", "wheelset"):
        r = rows[("linear", vehicle)]
        assert r.v_sim == pytest.approx(r.v_linear, rel=5e-3), vehicle
        assert r.v_nonlinear == r.v_sim


def test_the_amplitude_limit_speed_brackets_a_5_mm_cycle(quick):
    """Plain runs from the paper's 5 mm start, 0.4 m/s on either side of the reported
    v_amplitude_limit: the steady largest |y| (last 5 s of 45 s) is under 5 mm below it and
    over 5 mm above it."""
    v = quick[0][("displacement", "bogie")].v_amplitude_limit
    values = bc.law_values("displacement", 100.0)
    for dv, above in ((-0.4, False), (0.4, True)):
        t, y, _, _ = plain_run(values, v + dv, 45.0, front_y0=0.005)
        steady = window_max(t, y, 40.0, 45.0)
        assert (steady > 0.005) == above, (v + dv, steady)
        assert window_max(t, y, 35.0, 40.0) == pytest.approx(steady, rel=0.02), "settled"


def test_the_force_limit_speed_brackets_a_35_kn_cycle(quick):
    v = quick[0][("displacement", "bogie")].v_force_limit
    assert math.isfinite(v)
    values = bc.law_values("displacement", 100.0)
    for dv, above in ((-0.5, False), (0.5, True)):
        t, _, force, _ = plain_run(values, v + dv, 30.0, front_y0=0.005)
        assert (window_max(t, force, 25.0, 30.0) > 35e3) == above, v + dv


def test_no_hunting_cycle_below_v_cycle_and_one_above(quick):
    """0.5 m/s under v_cycle the motion from the 5 mm start dies out; 1 m/s over it a 0.1 mm
    seed grows (slowly: the growth rate there is ~0.08 1/s) into a bounded cycle of more than
    A_MIN."""
    rows, _ = quick
    r = rows[("displacement", "bogie")]
    values = bc.law_values("displacement", 100.0)
    t, y, _, _ = plain_run(values, r.v_cycle - 0.5, 40.0, front_y0=0.005)
    assert window_max(t, y, 35.0, 40.0) < 0.5 * window_max(t, y, 15.0, 20.0)
    t, y, _, _ = plain_run(values, r.v_cycle + 1.0, 100.0, front_y0=1e-4)
    late = window_max(t, y, 95.0, 100.0)
    assert 5 * bc.QUICK.cycle_amplitude < late < bc.QUICK.amplitude_limit
    assert late == pytest.approx(window_max(t, y, 90.0, 95.0), rel=0.02), "bounded, settled"


def test_bogie_against_the_single_wheelset(quick):
    """The free frame lowers every critical speed; the single wheelset reproduces the paper
    study: the displacement-dependent law stays under 5 mm at 300 km/h (the study's Fig. 7,
    test_study.py) and reaches no amplitude limit up to the top speed, the linear law is
    unstable there."""
    rows, out = quick
    for law in bc.STUDY_LAWS:
        bogie, wheelset = rows[(law, "bogie")], rows[(law, "wheelset")]
        assert bogie.v_linear < 0.6 * wheelset.v_linear, law
        assert bogie.v_nonlinear < wheelset.v_nonlinear, law
    disp = rows[("displacement", "wheelset")]
    assert disp.status_300kmh == "steady" and disp.amplitude_300kmh_mm < 5.0
    assert math.isinf(disp.v_amplitude_limit)
    assert rows[("linear", "wheelset")].status_300kmh == "unbounded"
    # The displacement law's nonlinear margin over its Hopf point exists on the bogie too.
    disp_bogie = rows[("displacement", "bogie")]
    assert disp_bogie.v_amplitude_limit > disp_bogie.v_linear
    csv = (out / "bogie_critical.csv").read_text().splitlines()
    assert csv[0].split(",")[:4] == ["law", "chi", "vehicle", "v_linear"]
    assert len(csv) == 1 + 4 and (out / "bogie_critical.png").stat().st_size > 10_000


def test_with_yaw_dampers_hunting_coexists_with_stable_running_below_v_linear(binary):
    """README, bogie with secondary yaw dampers (frame.cx2 = 2e5), displacement law, chi =
    200: the bifurcation is subcritical. At 55 m/s, below the eigenvalue critical speed, a
    0.1 mm start decays while a 5 mm start settles on a cycle over 5 mm: two attractors."""
    from wheelset_hunting import bogie_cosim

    law = bc.law_values("displacement", 200.0)
    v_linear, _ = bc.linear_critical({**law, **FRAME_ARGS, "frame.cx2": 2e5})
    assert v_linear > 58.0, v_linear

    def late_peak(y0):
        run = bogie_cosim.reference(30.0, 0.01, v=55.0, front_y0=y0, wheelset=law,
                                    frame={**FRAME, "cx2": 2e5})
        late = run["time"] > 25.0
        return max(np.abs(run["front.y"][late]).max(), np.abs(run["rear.y"][late]).max())

    assert late_peak(1e-4) < 1e-6
    assert late_peak(5e-3) > 5e-3
