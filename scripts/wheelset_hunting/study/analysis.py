"""Measurements on simulated hunting motion: growth rates, the simulation-based critical
speed, steady limit cycles, bifurcation sweeps, limit speeds, spectra and hysteresis loops.

Everything here takes a `Model` (a wheelset_hunting.fmu.Fmu) and plain dicts, and returns plain dicts
and numpy arrays, so that the same code runs serially and on dask workers.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from wheelset_hunting.fmu import Fmu as Model
from wheelset_hunting.fmu import Segment
from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.signals import frequency, peaks, peaks_hermite

PAPER_IC = {"y0": PAPER_Y0, "yd0": 0.0, "psi0": 0.0, "psid0": 0.0}
"""Section 3: y(0) = 5 mm, everything else at rest."""
SECOND_IC = {"y0": 0.005, "yd0": 0.05, "psi0": 0.005, "psid0": 0.05}
"""The initial conditions of Fig. 12."""
STATE = ["y", "yd", "psi", "psid"]
STEADY_OUTPUTS = ["y", "yd", "psi", "psid", "Y"]


@dataclass(frozen=True)
class Settings:
    """Numerical settings of every measurement. They are part of each cache key, so that a
    changed setting never returns a stale result."""

    sample_step: float = 0.01
    """Communication step where y is recorded [s]: ~17 samples per hunting cycle, enough
    with the parabolic peak refinement; results do not depend on it beyond the tolerance."""
    window_a: tuple = (2.0, 4.0)
    """First window of the growth-rate measurement [s] (the other modes, damped at more
    than 70 1/s, are gone by then)."""
    window_b: tuple = (12.0, 14.0)
    """Second window [s]."""
    bisection_low: float = 20.0
    bisection_high: float = 150.0
    bisection_tol: float = 0.01
    """Width of the final speed bracket of the bisection [m/s]."""
    chunk: float = 1.0
    """Length of the chunks whose amplitudes decide that the motion is steady [s]."""
    rtol: float = 1e-3
    """Relative change of amplitude (and extrapolated remaining change) called steady."""
    t_max: float = 60.0
    """Longest settling run [s]; a run still drifting then is marked `unconverged`."""
    floor: float = 1e-6
    """Amplitudes below this [m] are the centred equilibrium."""
    cap: float = 1.0
    """Amplitudes above this [m] are unbounded (the linear creep model means nothing there)."""
    seed: float = 1e-4
    """Small disturbance [m] that starts the upward sweep and restarts it after a decay."""
    sweep_low: float = 50.0
    sweep_high: float = 150.0
    """Top speed of every sweep [m/s]: `inf` in the results means 'not reached up to here'."""
    sweep_step: float = 2.0
    limit_tol: float = 0.02
    """Width of the bracket to which each limit-speed crossing is refined [m/s]."""
    amplitude_limit: float = 0.005
    force_limit: float = 35e3

    def as_dict(self):
        return asdict(self)

    @classmethod
    def from_dict(cls, data):
        data = dict(data)
        for key in ("window_a", "window_b"):
            if key in data:
                data[key] = tuple(data[key])
        return cls(**data)


def is_linear_law(values: dict) -> bool:
    """Both dampers without a nonlinear term: then the motion is that of a linear system."""
    return all(float(values.get(f"damper_{s}.a", 1.0)) == 0.0 for s in "xy")


def state_ic(state) -> dict:
    """Start values that continue from a recorded state [y, yd, psi, psid]."""
    return dict(zip(["y0", "yd0", "psi0", "psid0"], map(float, state)))


def seed_ic(seed: float) -> dict:
    return {"y0": seed, "yd0": 0.0, "psi0": 0.0, "psid0": 0.0}


# --- the simulation-based critical speed of linear laws -------------------------------------

def window_amplitude(time, y, yd, window):
    """Geometric mean of the |y| peaks in `window` and the mean time of those peaks: for
    y = A*exp(sigma*t)*sin(...) the ratio of two such means is exactly exp(sigma*dt)."""
    inside = (time >= window[0] - 1e-9) & (time <= window[1] + 1e-9)
    t_peak, a_peak = peaks_hermite(time[inside], y[inside], yd[inside])
    if len(a_peak) == 0:
        return float("nan"), float("nan")
    with np.errstate(divide="ignore"):
        return float(np.mean(np.log(a_peak))), float(np.mean(t_peak))


def growth_rate(model: Model, values: dict, v: float, s: Settings) -> float:
    """Growth rate [1/s] of the y amplitude between two windows of a run from the paper's
    initial condition; +inf if y passed `cap` first (far above the critical speed)."""
    (a0, a1), (b0, b1) = s.window_a, s.window_b
    h = s.sample_step
    segments = [Segment(a0, a0, False), Segment(a1, h), Segment(b0, b0 - a1, False), Segment(b1, h)]
    run = model.run({**values, **PAPER_IC, "v": v}, segments, ["y", "yd"], abort_above=s.cap)
    if run["aborted"]:
        return math.inf
    log_a, t_a = window_amplitude(run["time"], run["y"], run["yd"], s.window_a)
    log_b, t_b = window_amplitude(run["time"], run["y"], run["yd"], s.window_b)
    if np.isneginf(log_b):
        return -math.inf
    return (log_b - log_a) / (t_b - t_a)


def critical_speed_bisection(model: Model, values: dict, s: Settings) -> dict:
    """The paper's critical speed: the speed at which the amplitude of y neither grows nor
    decays, by bisection on the sign of the growth rate to a bracket of `bisection_tol`.

    Returns v_sim = inf if the motion still decays at `bisection_high`, nan if it grows
    already at `bisection_low`.
    """
    lo, hi = s.bisection_low, s.bisection_high
    sigma_lo, sigma_hi = growth_rate(model, values, lo, s), growth_rate(model, values, hi, s)
    runs = 2
    if sigma_hi < 0:
        return {"v_sim": math.inf, "bracket": [lo, hi], "runs": runs, "sigma_hi": sigma_hi}
    if sigma_lo > 0:
        return {"v_sim": math.nan, "bracket": [lo, hi], "runs": runs, "sigma_lo": sigma_lo}
    while hi - lo > s.bisection_tol:
        mid = 0.5 * (lo + hi)
        sigma = growth_rate(model, values, mid, s)
        runs += 1
        if sigma > 0:
            hi, sigma_hi = mid, sigma
        else:
            lo, sigma_lo = mid, sigma
    # Also the zero of sigma interpolated in the final bracket (finer than the bisection).
    interpolated = lo - sigma_lo * (hi - lo) / (sigma_hi - sigma_lo)
    return {"v_sim": 0.5 * (lo + hi), "bracket": [lo, hi], "runs": runs,
            "sigma_lo": sigma_lo, "sigma_hi": sigma_hi, "v_sim_interpolated": interpolated}


# --- steady limit cycles ---------------------------------------------------------------------

def chunk_amplitudes(part):
    """Largest |peak| of y, psi (Hermite, with their rates) and Y (parabola) in one recorded
    chunk (the extreme sample if there is no peak, as in a monotonic decay)."""
    result = {}
    for name, rate in (("y", "yd"), ("psi", "psid"), ("Y", None)):
        if rate:
            _, a = peaks_hermite(part["time"], part[name], part[rate])
        else:
            _, a = peaks(part["time"], part[name])
        result[name] = float(a.max()) if len(a) else float(np.abs(part[name]).max())
    return result


def classify(history, linear_law: bool, s: Settings):
    """Decides from the chunk amplitudes of y so far whether the run can stop, and why.

    With three chunks the changes d0, d1 give a ratio q = d1/d0; for a geometric approach
    the remaining change is d1*q/(1-q) (Aitken). Returns None to go on, or a status:
    `steady`, `equilibrium` (decays to the centred position), `unbounded`.
    """
    a = history[-1]
    if a > s.cap:
        return "unbounded"
    if a < s.floor:
        return "equilibrium"
    if len(history) < 3:
        return None
    d0, d1 = history[-2] - history[-3], history[-1] - history[-2]
    q = d1 / d0 if d0 != 0 else 0.0
    if d1 < 0 and d0 < 0 and 0 < q < 1:
        limit = a + d1 * q / (1 - q)
        if limit < 0.02 * a:  # heading for zero, not for a small limit cycle
            return "equilibrium"
    if linear_law and d1 > 0 and d0 > 0 and q >= 1 - s.rtol:
        return "unbounded"  # a linear system that grows, grows without end
    if settled(history, s.rtol):
        return "steady"
    # q >= 1 with small changes: a slow drift that has not started to settle; go on.
    return None


def settled(history, rtol):
    """The last change is below rtol (relative) and so is the remaining change extrapolated
    from the last three (Aitken), or the changes alternate in sign (noise about a level)."""
    if len(history) < 3:
        return False
    a = history[-1]
    d0, d1 = history[-2] - history[-3], history[-1] - history[-2]
    if abs(d1) > rtol * a:
        return False
    q = d1 / d0 if d0 != 0 else 0.0
    if 0 < q < 1:
        return abs(d1) * q / (1 - q) <= rtol * a
    return q <= 0


def steady_state(model: Model, values: dict, v: float, ic: dict, s: Settings,
                 linear_law: bool | None = None) -> dict:
    """Runs at speed v from `ic` in chunks until the amplitude of y settles, decays or
    diverges. Returns the steady amplitudes of y and psi, the largest |Y|, the frequency,
    the status and the final state (to continue a sweep from)."""
    if linear_law is None:
        linear_law = is_linear_law(values)
    model.start({**values, **ic, "v": v})
    history, last = [], None
    status = "unconverged"
    while model.time < s.t_max - 1e-9:
        part = model.advance(model.time + s.chunk, s.sample_step, STEADY_OUTPUTS, True, s.cap)
        if part["aborted"]:
            status = "unbounded"
            break
        amps = chunk_amplitudes(part)
        history.append(amps["y"])
        last = (part, amps)
        verdict = classify(history, linear_law, s)
        if verdict:
            status = verdict
            break
    result = {"v": v, "status": status, "t": model.time, "chunks": len(history)}
    if status == "unbounded":
        result.update(amplitude_y=math.inf, amplitude_psi=math.inf, max_Y=math.inf,
                      frequency=math.nan, state=None)
    elif status == "equilibrium":
        result.update(amplitude_y=0.0, amplitude_psi=0.0, max_Y=0.0, frequency=math.nan,
                      state=None)
    else:
        part, amps = last
        result.update(amplitude_y=amps["y"], amplitude_psi=amps["psi"], max_Y=amps["Y"],
                      frequency=frequency(part["time"], part["y"]),
                      state=[float(part[n][-1]) for n in STATE])
        if status == "unconverged":
            # Still drifting at t_max: where the chunk amplitudes are heading (Aitken).
            ratio = aitken_ratio(history)
            result["heading"] = ratio * amps["y"] if ratio is not None else amps["y"]
    return result


def aitken_ratio(history):
    """Extrapolated limit of a geometric sequence over its last value (None if the last three
    values are not geometric-convergent); for a slow algebraic decay it lands below."""
    if len(history) < 3:
        return None
    d0, d1 = history[-2] - history[-3], history[-1] - history[-2]
    q = d1 / d0 if d0 else 0.0
    if not 0 < q < 1:
        return None
    return max(history[-1] + d1 * q / (1 - q), 0.0) / history[-1]


# --- bifurcation diagram and limit speeds ----------------------------------------------------

def sweep_speeds(s: Settings):
    n = int(round((s.sweep_high - s.sweep_low) / s.sweep_step))
    return [s.sweep_low + i * s.sweep_step for i in range(n + 1)]


def sweep(model: Model, values: dict, s: Settings, direction: str) -> list[dict]:
    """Quasi-static sweep of the speed, each point starting from the previous point's final
    state (continuation), to follow one branch of limit cycles.

    Upward: from a small disturbance (`seed`), restarted from it wherever the motion decayed
    or diverged: the branch that small disturbances reach. Downward: from the paper's 5 mm at
    the top speed, restarted from 5 mm after a decay or divergence: the branch that large
    disturbances reach. Where the two differ there is hysteresis.
    """
    speeds = sweep_speeds(s)
    restart = seed_ic(s.seed) if direction == "up" else dict(PAPER_IC)
    if direction == "down":
        speeds = speeds[::-1]
    ic, points = restart, []
    linear_law = is_linear_law(values)
    for v in speeds:
        point = steady_state(model, values, v, ic, s, linear_law)
        point["start"] = ic
        points.append(point)
        ic = state_ic(point["state"]) if point["state"] else restart
    return points


def _exceeds(point, key, limit):
    """A sweep point over the limit; an unconverged one is judged by where it is heading."""
    value = point[key]
    if point["status"] == "unconverged" and point.get("heading") is not None:
        value *= point["heading"] / point["amplitude_y"]
    return value > limit


CHUNK_KEY = {"amplitude_y": "y", "max_Y": "Y"}


def exceeds(model: Model, values: dict, v: float, ic: dict, key: str, limit: float,
            s: Settings) -> tuple[bool, bool]:
    """Whether the steady value of `key` at speed v exceeds `limit`, from a start on the
    limit: the slow amplitude dynamics is one-dimensional, so the steady value lies above the
    limit if and only if the amplitude grows there. Decided as soon as the trend between
    chunks is clear (or the motion has settled). Returns (exceeds, decided); undecided at
    `t_max`: the side of the last value."""
    model.start({**values, **ic, "v": v})
    history, values_of_key = [], []
    while model.time < s.t_max - 1e-9:
        part = model.advance(model.time + s.chunk, s.sample_step, STEADY_OUTPUTS, True, s.cap)
        if part["aborted"]:
            return True, True
        amps = chunk_amplitudes(part)
        # The trend is read on y (Hermite peaks, ~5e-5 accurate) also for the force limit:
        # along the slow dynamics |Y| grows and decays with the amplitude of y.
        history.append(amps["y"])
        values_of_key.append(amps[CHUNK_KEY[key]])
        if len(history) < 3:
            continue  # the first chunk holds the transient from the initial state
        a, d = history[-1], history[-1] - history[-2]
        if abs(d) > TREND * a:
            return d > 0, True
        if settled(history, s.rtol):
            return values_of_key[-1] > limit, True
    return values_of_key[-1] > limit, False


def start_on_limit(ordered, i, key, limit, s: Settings) -> dict:
    """A start state on the limit: the state of the grid point below the limit (or, if it has
    none, the one over it) scaled so that its `key` equals the limit, the nearest cycle shape;
    the paper's 5 mm start scaled to the amplitude limit if neither has a state."""
    for point in (ordered[i - 1], ordered[i]):
        if point["state"] and point[key] > 0 and math.isfinite(point[key]):
            return state_ic(np.asarray(point["state"]) * (limit / point[key]))
    return seed_ic(s.amplitude_limit)


TREND = 1e-4
"""Relative change between chunks taken as a trend (peaks are measured to ~5e-5)."""


def limit_speed(model: Model, values: dict, branch: list[dict], direction: str, key: str,
                limit: float, s: Settings) -> dict:
    """Lowest speed of a branch where `key` (amplitude_y or max_Y) exceeds `limit`: the first
    grid point over the limit, then a bisection between it and the grid point below, each run
    starting on the limit (`start_on_limit`), decided by `exceeds` for the amplitude and by a
    full settling for the force. inf if never exceeded."""
    ordered = sorted(branch, key=lambda p: p["v"])
    over = [i for i, p in enumerate(ordered) if _exceeds(p, key, limit)]
    if not over:
        return {"v": math.inf, "how": f"not exceeded up to {s.sweep_high:g} m/s", "runs": 0}
    i = over[0]
    if i == 0:
        return {"v": ordered[0]["v"], "runs": 0,
                "how": f"exceeded already at the lowest speed {ordered[0]['v']:g} m/s"}
    # Below: the highest grid point reliably under the limit (settled or at the centre); an
    # unconverged point just below may still be on its way up.
    below = max(j for j in range(i) if ordered[j]["status"] != "unconverged") if any(
        ordered[j]["status"] != "unconverged" for j in range(i)) else i - 1
    lo, hi = ordered[below]["v"], ordered[i]["v"]
    start = start_on_limit(ordered, i, key, limit, s)
    runs = undecided = 0
    while hi - lo > s.limit_tol:
        mid = 0.5 * (lo + hi)
        if key == "amplitude_y":
            over_mid, decided = exceeds(model, values, mid, start, key, limit, s)
        else:
            # |Y| does not follow the amplitude of y closely enough from a scaled start for
            # the trend test: settle fully (quick, the start is near the final cycle).
            point = steady_state(model, values, mid, start, s)
            over_mid, decided = _exceeds(point, key, limit), point["status"] != "unconverged"
        runs += 1
        undecided += not decided
        if over_mid:
            hi = mid
        else:
            lo = mid
    how = f"grid {s.sweep_step:g} m/s, bisection to {s.limit_tol:g} m/s ({runs} runs"
    how += f", {undecided} decided by extrapolation at {s.t_max:g} s)" if undecided else ")"
    return {"v": 0.5 * (lo + hi), "how": how, "runs": runs, "undecided": undecided}


# --- linearised model in Python: an independent reference -----------------------------------

def linear_eigenvalues(params: dict, v: float) -> np.ndarray:
    """Eigenvalues of eq. (3) linearised about the centred position, written here from the
    paper's equations (independent of the FMU's Rust code). Dampers enter with their slope at
    rest: c, plus a when alpha = 0 and beta = 1."""
    p = params
    two_chi_q = 2.0 * p["chi"] * p["Q"]
    m, inertia, b, e = p["m0"], p["I0z"], p["b"], p["e"]

    def slope(side):
        c, a = p[f"damper_{side}.c"], p[f"damper_{side}.a"]
        return c + a if (p[f"damper_{side}.alpha"] == 0 and p[f"damper_{side}.beta"] == 1) else c

    cy, cx = slope("y"), slope("x")
    a = np.array([
        [0.0, 1.0, 0.0, 0.0],
        [-2 * p["ky"] / m, -(two_chi_q / v + 2 * cy) / m, two_chi_q / m, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-two_chi_q * e * p["lambda"] / (p["r"] * inertia), 0.0, -2 * b * b * p["kx"] / inertia,
         -(two_chi_q * e * e / v + 2 * b * b * cx) / inertia],
    ])
    return np.linalg.eigvals(a)


def hunting_mode(params: dict, v: float):
    """The least-damped eigenvalue: (growth rate [1/s], frequency [Hz])."""
    lam = linear_eigenvalues(params, v)
    k = int(np.argmax(lam.real))
    return float(lam[k].real), float(abs(lam[k].imag) / (2 * np.pi))


def python_critical_speed(params: dict, lo=1.0, hi=2000.0) -> float:
    """The linear critical speed from the Python eigenvalues (bisection on the sign of the
    largest real part); inf if stable up to `hi`."""
    if hunting_mode(params, hi)[0] < 0:
        return math.inf
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if hunting_mode(params, mid)[0] > 0:
            hi = mid
        else:
            lo = mid
        if hi - lo < 1e-12 * hi:
            break
    return 0.5 * (lo + hi)


# --- spectra and loops -----------------------------------------------------------------------

def spectrum(time, signal):
    """One-sided amplitude spectrum of a uniformly sampled signal (Hann window, amplitude
    corrected) and the dominant frequency refined by a parabola through the log-magnitudes."""
    x = np.asarray(signal) - np.mean(signal)
    n = len(x)
    dt = float(time[1] - time[0])
    window = np.hanning(n)
    spec = np.abs(np.fft.rfft(x * window)) * 2.0 / window.sum()
    freqs = np.fft.rfftfreq(n, dt)
    k = int(np.argmax(spec[1:]) + 1)
    f_peak = freqs[k]
    if 1 <= k < len(spec) - 1 and spec[k - 1] > 0 and spec[k + 1] > 0:
        l, c, r = np.log(spec[k - 1:k + 2])
        f_peak = freqs[k] + 0.5 * (l - r) / (l - 2 * c + r) * (freqs[1] - freqs[0])
    return freqs, spec, float(f_peak)


def whole_cycles(time, y):
    """Start and end times of the whole cycles of y (upward zero crossings, interpolated)."""
    t = np.asarray(time)
    s = np.asarray(y)
    k = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
    return t[k] - s[k] * (t[k + 1] - t[k]) / (s[k + 1] - s[k])


def loop_area(x, force):
    """Area of the force-stroke loop, the integral of F dx along the recorded path
    (trapezoidal rule), i.e. the energy one damper dissipates over it."""
    x = np.asarray(x)
    f = np.asarray(force)
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(x)))
