"""The hunting study (issue 3): the four checks of the issue, each against a reference that
does not come from the study's own earlier output."""

import math
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad

from wheelset_hunting.fmu import model_from_path
from wheelset_hunting.laws import LAWS
from wheelset_hunting.signals import energy_per_cycle, energy_per_cycle_eq7, peaks_hermite
from wheelset_hunting.study import analysis as an
from wheelset_hunting.study import compare, paper, tasks
from wheelset_hunting.study.runner import Runner

SETTINGS = an.Settings()


@pytest.fixture(scope="module")
def model(fmu_path):
    return model_from_path(fmu_path)


@pytest.mark.parametrize("law", ["none", "linear"])
@pytest.mark.parametrize("chi", [50.0, 100.0, 200.0, 400.0])
def test_linear_law_critical_speed_by_simulation_matches_eigenvalues(model, law, chi):
    """The paper's simulated critical speed (bisection on the growth rate of y between two
    windows) against the FMU's eigenvalue critical speed, to 0.1%; and the bisection really
    brackets a change of sign of the growth rate."""
    values = {"chi": chi, **LAWS[law]}
    v_linear = model.calculated(values)["v_crit_linear"]
    result = an.critical_speed_bisection(an.WheelsetFmu(model), values, SETTINGS)
    assert abs(result.v_sim - v_linear) / v_linear < 1e-3, (result, v_linear)
    lo, hi = result.bracket
    assert hi - lo <= SETTINGS.bisection_tol
    assert result.sigma_lo < 0 < result.sigma_hi
    # The eigenvalue reference solved a second time, in numpy from eq. (3).
    assert an.python_critical_speed({**model.starts, **values}) == pytest.approx(v_linear, rel=1e-9)


@pytest.mark.parametrize("law, chi", [("none", 100.0), ("linear", 50.0), ("linear", 400.0)])
def test_bisection_guided_by_the_eigenvalues_is_the_same_bisection(model, law, chi):
    """Guided by v_linear, the bisection decides the midpoints far from it without a run and
    verifies the final bracket: the same bracket, v_sim and growth rates as the bisection
    from the whole [20, 150] m/s, in far fewer runs; a wrong guess falls back to it."""
    values = {"chi": chi, **LAWS[law]}
    sim = an.WheelsetFmu(model)
    full = an.critical_speed_bisection(sim, values, SETTINGS)
    guided = an.critical_speed_bisection(sim, values, SETTINGS,
                                         guess=model.calculated(values)["v_crit_linear"])
    wrong = an.critical_speed_bisection(sim, values, SETTINGS, guess=full.v_sim + 1.0)
    for other in (guided, wrong):
        assert replace(other, runs=full.runs) == full
    assert guided.runs <= 6 < full.runs
    assert wrong.runs > full.runs


def test_limit_speeds_need_the_up_branch_only_to_its_limits(model):
    """The limit speeds of a nonlinear law from an up branch stopped past both limits, and
    with the second branch refined only while it can still be the lower one, are those of
    the whole diagram with both branches refined in full."""
    s = an.Settings(sweep_low=56.0, sweep_high=100.0, sweep_step=4.0)
    values = {"chi": 100.0, **LAWS["power_alpha0"]}  # limits at 70.7 and 87.1 m/s
    spec = {"values": values, "settings": s.as_dict()}
    short = tasks.critical(model, spec)
    whole = tasks.critical(model, {**spec, "bifurcation": True})
    assert len(short["up"]) < len(whole["up"])
    assert short["up"] == whole["up"][:len(short["up"])]
    assert short["down"] == whole["down"]
    sim = an.WheelsetFmu(model)
    branches = {d: [an.Point(**p) for p in whole[d]] for d in ("up", "down")}
    for key, limit, name in (("amplitude_y", s.amplitude_limit, "v_amplitude_limit"),
                             ("max_Y", s.force_limit, "v_force_limit")):
        each = [an.limit_speed(sim, values, b, key, limit, s).v for b in branches.values()]
        assert short[name] == whole[name] == min(each) < math.inf, (name, each)
    assert short["at_300"] == whole["at_300"]


@pytest.mark.parametrize("law, chi", [("power", 250.0), ("displacement", 300.0)])
def test_the_study_tolerance_keeps_its_results_within_their_stated_tolerances(model, law, chi):
    """The study integrates at `Settings.tolerance`. Against the same task at 1e-10, a
    reference a hundred times tighter, its critical and limit speeds stay within 0.01 m/s
    and its 300 km/h amplitude and force within 1e-4 (the study's stated tolerances). The
    cases are the map's costliest (power law) and the force limit that 1e-6 moves by 0.03 m/s
    (displacement law, chi = 300)."""
    spec = {"values": paper.law_values(law, chi), "settings": SETTINGS.as_dict()}
    study = tasks.critical(model, spec)
    reference = tasks.critical(model, {**spec, "settings": {**spec["settings"], "tolerance": 1e-10}})
    assert SETTINGS.tolerance > 1e-9
    assert math.isfinite(reference["v_force_limit"])
    for name in ("v_amplitude_limit", "v_force_limit"):  # inf: never over the limit
        assert study[name] == reference[name] or abs(study[name] - reference[name]) <= compare.SPEED_TOL, name
    for name in ("amplitude_y", "max_Y"):
        ref = reference["at_300"][name]
        assert ref > 0 and abs(study["at_300"][name] - ref) <= compare.AMPLITUDE_TOL * ref, name


class CountingSimulator:
    """A simulator that counts the chunks it has run."""

    def __init__(self, sim):
        self.sim, self.chunks_run = sim, 0

    def lateral_start(self, y0):
        return self.sim.lateral_start(y0)

    def chunks(self, *args):
        for chunk in self.sim.chunks(*args):
            self.chunks_run += 1
            yield chunk


def test_the_force_limit_runs_decide_as_a_full_settling_does(model):
    """Around a force-limit crossing (power law, chi = 250, near 61.34 m/s, where the cycles
    settle slowly), from the bisection's start on the limit: `steady_force_exceeds` decides
    every speed as the value of max_Y of a full `steady_state` does, in fewer chunks."""
    s = SETTINGS
    values = paper.law_values("power", 250.0)
    sim = an.WheelsetFmu(model)
    ordered = sorted(an.sweep(sim, values, replace(s, sweep_low=58.0, sweep_high=64.0), "down"),
                     key=lambda p: p.v)
    i = next(k for k, p in enumerate(ordered) if p.max_Y > s.force_limit)
    start = an.start_on_limit(sim, ordered, i, "max_Y", s.force_limit, s)
    early, full = CountingSimulator(sim), CountingSimulator(sim)
    decisions = []
    for v in (61.0, 61.25, 61.3125, 61.375, 61.5, 62.0):
        over, decided = an.steady_force_exceeds(early, values, v, start, s.force_limit, s)
        point = an.steady_state(full, values, v, start, s)
        assert over == (point.value("max_Y") > s.force_limit), (v, point)
        assert decided or point.status == "unconverged", v
        decisions.append(over)
    assert decisions[0] is False and decisions[-1] is True
    assert early.chunks_run < 0.6 * full.chunks_run, (early.chunks_run, full.chunks_run)


CHIS = np.linspace(50, 400, 15)


def steady_amplitude(model, law, chi):
    return an.steady_state(an.WheelsetFmu(model), {"chi": float(chi), **LAWS[law]}, 83.3,
                           an.PAPER_IC, SETTINGS)


@pytest.mark.parametrize("chi", CHIS)
def test_displacement_law_bounded_at_83_3_and_linear_law_not(model, chi):
    """At 300 km/h the displacement-dependent dampers hold the hunting under the 5 mm flange
    clearance for every chi in 50..400; the linear dampers do not (their motion grows)."""
    disp = steady_amplitude(model, "displacement", chi)
    assert disp.status == "steady", disp
    assert disp.amplitude_y < 0.005, disp
    linear = steady_amplitude(model, "linear", chi)
    assert linear.status == "unbounded" or linear.amplitude_y > 0.005, linear


CASES = [
    dict(c=1e4, a=0.0, alpha=0.0, beta=1.0, eps=0.0),
    dict(c=0.0, a=1e5, alpha=0.0, beta=2.0, eps=0.0),
    dict(c=500.0, a=6e8, alpha=1.1, beta=2.0, eps=1.0),
    dict(c=200.0, a=3e6, alpha=0.7, beta=1.5, eps=0.5),
    dict(c=0.0, a=2e4, alpha=0.5, beta=0.5, eps=-0.8),
]


@pytest.mark.parametrize("damper", CASES, ids=lambda d: f"a{d['a']:g}-alpha{d['alpha']}-beta{d['beta']}-eps{d['eps']}")
def test_energy_per_cycle_of_a_harmonic_stroke(model, damper):
    """The FMU's dissipated energy over whole cycles of a harmonic stroke against the closed
    form derived from eq. (4); the closed form itself against a numerical quadrature of
    F*xd; and eq. (7) as printed off by (2 - eps)/2."""
    y0, omega = 0.002, 2 * math.pi * 6.0
    closed = energy_per_cycle(**damper, y0=y0, omega=omega)

    def power(t):
        x, xd = y0 * math.sin(omega * t), y0 * omega * math.cos(omega * t)
        shape = abs(x) ** damper["alpha"] * (1 + damper["eps"] * np.sign(x * xd))
        force = damper["c"] * xd + damper["a"] * shape * abs(xd) ** damper["beta"] * np.sign(xd)
        return force * xd

    period = 2 * math.pi / omega
    quarter_points = [k * period / 4 for k in range(1, 4)]
    numeric, _ = quad(power, 0.0, period, points=quarter_points, limit=200, epsabs=0, epsrel=1e-11)
    assert closed == pytest.approx(numeric, rel=1e-8)

    measured = tasks.harmonic_stroke(model, {"damper": damper, "y0": y0, "omega": omega})["measured"]
    assert measured == pytest.approx(closed, rel=1e-5)

    eq7 = energy_per_cycle_eq7(**damper, y0=y0, omega=omega)
    nonlinear = closed - math.pi * damper["c"] * omega * y0**2
    assert eq7 - math.pi * damper["c"] * omega * y0**2 == pytest.approx(nonlinear * (2 - damper["eps"]) / 2, rel=1e-12)


@pytest.mark.parametrize("scheduler", ["local", "dask"])
def test_a_parallel_sweep_equals_a_serial_run(fmu_path, tmp_path, scheduler):
    """The same points through 2 workers (the local pool of processes, a dask LocalCluster)
    and in this process: equal to the last bit (a linear law's bisection, nonlinear laws'
    sweeps, a time history). Then a serial run on the cache the parallel run left computes
    nothing and returns the same (resume); the workers' extracted FMUs are gone once the
    runner is closed."""
    import tempfile

    settings = an.Settings(sweep_low=56.0, sweep_high=90.0, sweep_step=4.0).as_dict()
    specs = [{"values": {"chi": chi, **LAWS[law]}, "settings": settings}
             for law, chi in (("linear", 100.0), ("power_alpha0", 200.0), ("displacement", 400.0))]
    history = [{"values": {"chi": 100.0, **LAWS["displacement"]}, "v": 80.0, "ic": an.PAPER_IC,
                "t_end": 3.0, "step": 0.01}]
    serial = Runner(fmu_path, None, "serial", progress=False)
    expected = serial.map("critical", specs), serial.map("history", history)
    temporary = Path(tempfile.gettempdir())
    before = set(temporary.glob(f"wheelset-fmu-{serial.digest}-*"))
    parallel = Runner(fmu_path, tmp_path, scheduler, workers=2, progress=False)
    try:
        got = parallel.map("critical", specs), parallel.map("history", history)
        assert len(parallel.worker_peak_memory_mb()) == 2
    finally:
        parallel.close()
    assert_same(got, expected)
    assert parallel.computed == 4
    # Not trivially equal: the points differ from each other.
    assert expected[0][0]["v_sim"] != expected[0][1]["v_amplitude_limit"]
    resumed = Runner(fmu_path, tmp_path, "serial", progress=False)
    assert_same((resumed.map("critical", specs), resumed.map("history", history)), expected)
    assert (resumed.computed, resumed.from_cache) == (0, 4)
    if scheduler == "local":  # (dask's nanny may outlive close by a moment)
        assert set(temporary.glob(f"wheelset-fmu-{serial.digest}-*")) == before


def assert_same(a, b, path="result"):
    if isinstance(a, dict):
        assert set(a) == set(b), path
        for k in a:
            assert_same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]")
    elif isinstance(a, np.ndarray):
        np.testing.assert_array_equal(a, b, err_msg=path)
    elif isinstance(a, float) and math.isnan(a):
        assert isinstance(b, float) and math.isnan(b), path
    else:
        assert a == b, (path, a, b)


@pytest.mark.parametrize("law, chi, v", [("displacement", 100.0, 83.33), ("power_alpha0", 50.0, 120.0),
                                         ("displacement", 400.0, 140.0), ("power", 400.0, 150.0)])
def test_chunk_peaks_agree_with_dense_sampling(model, law, chi, v):
    """The amplitudes of y, psi and Y that decide the study's runs (Hermite peaks of one 1 s
    chunk sampled at `sample_step`, 10 ms, with the rates yd, psid, Y_rate) against the
    largest |y|, |psi| and |Y| of the same second sampled every 0.1 ms with no interpolation
    (off a smooth peak by at most (pi*f*dt)^2/2 = 6e-6 at 11 Hz), within the study's 1e-4;
    Y within 2e-4: where the dampers switch near its peak (displacement law, chi = 400,
    140 m/s) the cubic is 1.1e-4 off. A parabola through the samples of Y alone fails three
    of the four cases (2.4e-2, 2.2e-3 and 2.6e-2 off). The cases span the hunting
    frequencies of the study (5.5 to 11 Hz) and amplitudes from 1 mm to 0.6 m."""
    values, start = {"chi": chi, **LAWS[law]}, an.PAPER_IC
    chunks = an.WheelsetFmu(model).chunks(values, v, start, 6.0, SETTINGS)
    chunk = [c for c in chunks][5]
    amps = an.chunk_amplitudes(chunk, SETTINGS)
    model.start({**values, **start, "v": v})
    model.advance(5.0, 1e-3, ["y"], record=False)
    dense = model.advance(6.0, 1e-4, ["y", "psi", "Y"])
    assert chunk.time[0] == pytest.approx(5.01) and chunk.time[-1] == pytest.approx(6.0)
    assert amps.y == pytest.approx(np.abs(dense["y"]).max(), rel=1e-4)
    assert amps.psi == pytest.approx(np.abs(dense["psi"]).max(), rel=1e-4)
    assert amps.Y == pytest.approx(np.abs(dense["Y"]).max(), rel=2e-4)


def test_the_largest_Y_holds_a_spike_between_two_samples(model):
    """On the settled cycle of the displacement law at chi = 200, 124 m/s, Y spikes between
    two 10 ms samples whose rates have one sign: the Hermite cubic alone misses that peak
    (over 1e-3 low against 0.1 ms sampling), and the chunk's largest |Y| (cubic peaks and
    samples) is within 2e-4."""
    values, v = paper.law_values("displacement", 200.0), 124.0
    sim = an.WheelsetFmu(model)
    point = an.steady_state(sim, values, v, an.PAPER_IC, SETTINGS)
    assert point.status == "steady"
    chunk = next(iter(sim.chunks(values, v, point.state, 1.0, SETTINGS)))
    model.start({**values, **point.state, "v": v})
    dense = np.abs(model.advance(1.0, 1e-4, ["Y"])["Y"]).max()
    cubic = max(peaks_hermite(chunk.time, w["Y"], w["Y_rate"])[1].max() for w in chunk.wheelsets)
    assert cubic < dense * (1 - 1e-3)
    assert an.chunk_max_Y(chunk) == pytest.approx(dense, rel=2e-4)


def test_the_force_limit_speed_splits_plain_runs_at_the_limit(model):
    """The study's force-limit speed against an independent measure: plain runs sampled every
    1 ms (no peak refinement), continued 20 s from the settled cycle, have their largest |Y|
    under 35 kN 0.02 m/s below the limit speed and over it 0.02 m/s above (power law,
    alpha = 0, chi = 100, where |Y| grows by ~1.9 kN per m/s). The parabola's overshoot put
    this speed 0.047 m/s too low."""
    s = SETTINGS
    values = {"chi": 100.0, **LAWS["power_alpha0"]}
    v_limit = tasks.critical(model, {"values": values, "settings": s.as_dict()})["v_force_limit"]
    assert 80.0 < v_limit < 95.0
    sim = an.WheelsetFmu(model)
    for dv in (-0.02, 0.02):
        v = v_limit + dv
        point = an.steady_state(sim, values, v, an.PAPER_IC, s)
        assert point.status == "steady"
        model.start({**values, **point.state, "v": v})
        model.advance(20.0, 1e-3, ["y"], record=False)
        largest = np.abs(model.advance(22.0, 1e-3, ["Y"])["Y"]).max()
        assert (largest > s.force_limit) == (dv > 0), (v, largest)


def test_the_process_wide_model_leaves_no_folder_behind(fmu_path):
    """The study's model of a process (each dask worker's) is extracted into the temporary
    directory on first use; at exit it is freed and its folder removed."""
    code = ("import sys; from wheelset_hunting.fmu import model_from_path; "
            "m = model_from_path(sys.argv[1]); m.start({}); m.advance(0.1, 0.01, ['y']); "
            "print(m.folder)")
    run = subprocess.run([sys.executable, "-c", code, fmu_path], capture_output=True, text=True,
                         check=True)
    folder = Path(run.stdout.strip())
    assert folder.name.startswith("wheelset-fmu-"), run.stdout
    assert not folder.exists(), folder
