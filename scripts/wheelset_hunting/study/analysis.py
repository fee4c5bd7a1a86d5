"""Measurements on simulated hunting motion: growth rates, the simulation-based critical
speed, steady limit cycles, bifurcation sweeps, limit speeds, spectra and hysteresis loops.

Every measurement takes a `Simulator`: the wheelset FMU (`WheelsetFmu`, the paper study) or
the monolithic bogie (`wheelset_hunting.bogie_critical.BogieReference`), with one `Settings`
and plain dicts of start values, and returns dataclasses (the study's tasks store them as
dicts, so that the same code runs serially and on dask workers).
"""

from __future__ import annotations

import itertools
import math
from contextlib import closing
from dataclasses import asdict, dataclass
from typing import Callable, Iterator, Protocol

import numpy as np

from wheelset_hunting.fmu import TOLERANCE
from wheelset_hunting.fmu import Fmu as Model
from wheelset_hunting.fmu import Segment
from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.signals import frequency, peaks, peaks_hermite

PAPER_IC = {"y0": PAPER_Y0, "yd0": 0.0, "psi0": 0.0, "psid0": 0.0}
"""Section 3: y(0) = 5 mm, everything else at rest."""
SECOND_IC = {"y0": 0.005, "yd0": 0.05, "psi0": 0.005, "psid0": 0.05}
"""The initial conditions of Fig. 12."""
STATE = ["y", "yd", "psi", "psid"]
STEADY_OUTPUTS = ["y", "yd", "psi", "psid", "Y", "Y_rate"]


@dataclass(frozen=True)
class Settings:
    """Numerical settings of every measurement, for the wheelset study by default (the bogie's
    are `bogie_critical.SETTINGS`). They are part of each cache key of the study, so that a
    changed setting never returns a stale result."""

    sample_step: float = 0.01
    """Communication step where y is recorded [s]: ~9 to 18 samples per hunting cycle (5.5 to
    11 Hz). The Hermite peaks of y, psi and Y (with their rates yd, psid, Y_rate) are then
    within 1e-4 of 0.1 ms sampling on the cycles of tests/python/test_study.py (2e-4 on a
    0.4 m cycle of the power law, chi = 400, at 100 m/s); a parabola through the samples of
    Y alone would overshoot its sharp peaks by up to 2.6% (Y bends where the dampers
    switch). A coarser step would save little: the FMU's own integration is ~70% of a run's
    time (1.8 of 2.55 ms per simulated second, displacement law, chi = 250, 80 m/s; the rest
    is the two ctypes calls of each step, ~2.5 us each), and a run takes 16% less at 20 ms."""
    tolerance: float = TOLERANCE
    """Relative tolerance of the integrator in every run (fmi2SetupExperiment), the FMU's
    default 1e-8. 1e-7 was measured and not taken: on the 60-point map of
    scripts/study_benchmark.py every speed stayed the same and the 300 km/h amplitudes and
    forces within 1.4e-6 of a run at 1e-10, in 0.86 of the serial time; but the paper's
    energy-per-cycle table lost a row (the linear law's neutral cycle at chi = 325), and the
    whole paper was no faster in the one pair of runs made (the machine's speed varied by
    half within the hour). 1e-6 moves a force limit by 0.03 m/s, over the study's 0.01 m/s."""
    window_a: tuple = (2.0, 4.0)
    """First window of the growth-rate measurement [s] (the other modes, damped at more
    than 70 1/s, are gone by then)."""
    window_b: tuple = (12.0, 14.0)
    """Second window [s]."""
    bisection_low: float = 20.0
    bisection_high: float = 150.0
    bisection_tol: float = 0.01
    """Width of the final speed bracket of the bisection [m/s]."""
    bisection_margin: float = 0.05
    """Around an estimate of the critical speed, the half-width [m/s] within which the
    bisection runs its midpoints (`critical_speed_bisection`'s guess); the simulated and the
    eigenvalue critical speeds of the paper's linear laws differ by at most 0.004 m/s."""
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
    sweep_directions: tuple = ("up", "down")
    """Branches swept by bogie_critical (`--quick`: down only); the study sweeps both."""
    limit_tol: float = 0.02
    """Width of the bracket to which each limit-speed crossing is refined [m/s]."""
    amplitude_limit: float = 0.005
    force_limit: float = 35e3
    force_margin: float = 0.02
    """How far (relative) beyond the force limit a chunk's largest |Y| must lie, with the
    amplitude of y still moving away from the limit, for a run of the force-limit bisection
    to be decided before it settles (`steady_force_exceeds`). On settled cycles the chunks'
    largest |Y| spread by 2.2e-4 (Hermite peaks; 3.0e-3 for a parabola through the samples;
    power law, chi = 250, 70 m/s)."""
    cycle_amplitude: float = 1e-4
    """Smallest amplitude [m] that counts as a hunting limit cycle (v_cycle of the bogie)."""
    trend: float = 1e-4
    """Relative change between chunks taken as a trend (peaks are measured to ~5e-5)."""
    transient_chunks: int = 0
    """Chunks at the start of a run held to be transient, beyond those a decision needs."""
    aitken_spacing: int = 1
    """Chunks between the three amplitudes of the Aitken extrapolation (and of `settled`)."""
    envelope: bool = False
    """A chunk's amplitude of y: its largest peak, or (True) the geometric mean of its peaks,
    the envelope at the peaks' mean time."""

    def as_dict(self):
        return asdict(self)

    @classmethod
    def from_dict(cls, data):
        data = dict(data)
        for key in ("window_a", "window_b", "sweep_directions"):
            if key in data:
                data[key] = tuple(data[key])
        return cls(**data)


# --- the simulators ----------------------------------------------------------------------------

@dataclass
class Chunk:
    """One stretch of a run: the time, each wheelset's y, yd, psi, psid and Y sampled over it,
    and the start values that continue from its end."""

    t: float
    """Simulated time at the end [s]."""
    time: np.ndarray
    wheelsets: list
    """Per wheelset, a dict of arrays y, yd, psi, psid, Y (the first is the front one)."""
    state: dict | None
    aborted: bool = False
    """|y| passed `Settings.cap` (or the state stopped being finite): the run stopped."""


@dataclass
class Record:
    """The (front) wheelset's y and yd over the growth-rate windows."""

    time: np.ndarray
    y: np.ndarray
    yd: np.ndarray


class Simulator(Protocol):
    """A vehicle run at constant speed v from given start values."""

    def lateral_start(self, y0: float) -> dict:
        """Start values: the (front) wheelset displaced by y0, everything else at rest."""

    def chunks(self, values: dict, v: float, start: dict, t_end: float,
               s: Settings) -> Iterator[Chunk]:
        """The run to t_end in chunks of `s.chunk`; it ends after an aborted chunk, and
        stops (freeing its resources) when the iterator is closed."""

    def windows(self, values: dict, v: float, start: dict, s: Settings) -> Record | None:
        """y and yd recorded over `s.window_a` and `s.window_b` (None if |y| passed `s.cap`)."""


def state_ic(state) -> dict:
    """Start values of the wheelset FMU that continue from a state [y, yd, psi, psid]."""
    return dict(zip(["y0", "yd0", "psi0", "psid0"], map(float, state)))


def seed_ic(seed: float) -> dict:
    return {"y0": seed, "yd0": 0.0, "psi0": 0.0, "psid0": 0.0}


class WheelsetFmu:
    """The single wheelset of the paper: the wheelset FMU, as a `Simulator`."""

    def __init__(self, model: Model):
        self.model = model

    def lateral_start(self, y0: float) -> dict:
        return seed_ic(y0)

    def chunks(self, values, v, start, t_end, s):
        model = self.model
        model.start({**values, **start, "v": v}, s.tolerance)
        while model.time < t_end - 1e-9:
            part = model.advance(model.time + s.chunk, s.sample_step, STEADY_OUTPUTS, True, s.cap)
            if part["aborted"]:
                yield Chunk(model.time, part["time"], [part], None, aborted=True)
                return
            yield Chunk(model.time, part["time"], [part], state_ic([part[n][-1] for n in STATE]))

    def windows(self, values, v, start, s):
        (a0, a1), (b0, b1) = s.window_a, s.window_b
        h = s.sample_step
        segments = [Segment(a0, a0, False), Segment(a1, h), Segment(b0, b0 - a1, False),
                    Segment(b1, h)]
        run = self.model.run({**values, **start, "v": v}, segments, ["y", "yd"],
                             abort_above=s.cap, tolerance=s.tolerance)
        return None if run["aborted"] else Record(run["time"], run["y"], run["yd"])


def is_linear_law(values: dict) -> bool:
    """Both dampers without a nonlinear term, and the contact of the paper (linear creep, no
    flange: the FMU's model unless `creep_law` or `flange_stiffness` say otherwise): then the
    motion is that of a linear system."""
    contact_is_linear = (float(values.get("flange_stiffness", 0.0)) == 0.0
                         and int(values.get("creep_law", 0)) == 0)
    return contact_is_linear and all(float(values.get(f"damper_{s}.a", 1.0)) == 0.0 for s in "xy")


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


NOISE_FLOOR = 1e-8
"""An amplitude of y [m] below which a run has decayed: a thousand times the integrator's
absolute tolerance on y (nominal 1 mm times `Settings.tolerance`, 1e-8). Below it the integration
error sets the amplitude, not the motion, and its growth rate means nothing: an integrator
whose steps are no longer bounded by the communication points takes, at such amplitudes,
steps up to its stability limit, and its noise stays at the tolerance instead of decaying."""


def growth_rate(sim: Simulator, values: dict, v: float, s: Settings) -> float:
    """Growth rate [1/s] of the y amplitude between two windows of a run from the paper's
    initial condition; +inf if y passed `cap` first (far above the critical speed), -inf if
    it decayed below the NOISE_FLOOR."""
    run = sim.windows(values, v, sim.lateral_start(PAPER_Y0), s)
    if run is None:
        return math.inf
    log_a, t_a = window_amplitude(run.time, run.y, run.yd, s.window_a)
    log_b, t_b = window_amplitude(run.time, run.y, run.yd, s.window_b)
    if np.isneginf(log_b) or log_b < math.log(NOISE_FLOOR):
        return -math.inf
    return (log_b - log_a) / (t_b - t_a)


@dataclass
class Bisection:
    """The simulated critical speed and how it was bracketed."""

    v_sim: float
    bracket: list
    runs: int
    sigma_lo: float | None = None
    sigma_hi: float | None = None
    v_sim_interpolated: float | None = None
    """The zero of sigma interpolated in the final bracket (finer than the bisection)."""


def critical_speed_bisection(sim: Simulator, values: dict, s: Settings,
                              guess: float | None = None) -> Bisection:
    """The paper's critical speed: the speed at which the amplitude of y neither grows nor
    decays, by bisection on the sign of the growth rate to a bracket of `bisection_tol`.

    Returns v_sim = inf if the motion still decays at `bisection_high`, nan if it grows
    already at `bisection_low`.

    `guess`: an estimate of the zero of the growth rate (the eigenvalue critical speed, for a
    law whose small-motion growth rate is the linear one). Midpoints farther than
    `s.bisection_margin` from it are decided by the guess without a run; the ends of the
    final bracket are then run (if they were not), and if their signs do not bracket the zero
    the bisection starts again without the guess. The growth rate changes sign once, so a
    verified bracket holds the same decisions as the bisection without the guess: the same
    bracket, v_sim and sigmas, in a third of the runs.
    """
    lo, hi = s.bisection_low, s.bisection_high
    guided = guess is not None and lo < guess < hi
    known = {}  # speed -> growth rate, of the runs made

    def sigma(v):
        if v not in known:
            known[v] = growth_rate(sim, values, v, s)
        return known[v]

    if not guided:
        if sigma(hi) < 0:
            return Bisection(math.inf, [lo, hi], len(known), sigma_hi=known[hi])
        if sigma(lo) > 0:
            return Bisection(math.nan, [lo, hi], len(known), sigma_lo=known[lo])
    while hi - lo > s.bisection_tol:
        mid = 0.5 * (lo + hi)
        if guided and abs(mid - guess) > s.bisection_margin:
            grows = mid > guess
        else:
            grows = sigma(mid) > 0
        if grows:
            hi = mid
        else:
            lo = mid
    sigma_lo, sigma_hi = sigma(lo), sigma(hi)
    if guided and not sigma_lo <= 0 < sigma_hi:
        again = critical_speed_bisection(sim, values, s)
        again.runs += len(known)
        return again
    interpolated = lo - sigma_lo * (hi - lo) / (sigma_hi - sigma_lo)
    return Bisection(0.5 * (lo + hi), [lo, hi], len(known), sigma_lo, sigma_hi, interpolated)


# --- steady limit cycles ---------------------------------------------------------------------

@dataclass
class Amplitudes:
    """A chunk's amplitudes, each the largest over the wheelsets."""

    y: float
    psi: float
    Y: float


def _amplitude(time, signal, rate, mean_of_peaks: bool) -> float:
    if rate is not None:
        _, a = peaks_hermite(time, signal, rate)
    else:
        _, a = peaks(time, signal)
    if mean_of_peaks:
        a = a[a > 0]
    if len(a) == 0:
        return float(np.abs(signal).max())
    return float(np.exp(np.mean(np.log(a)))) if mean_of_peaks else float(a.max())


def chunk_amplitudes(chunk: Chunk, s: Settings) -> Amplitudes:
    """|peak| of y, psi and Y (Hermite, with their rates) in one chunk, the largest
    over the wheelsets (the extreme sample if there is no peak, as in a monotonic decay). Of
    psi and Y the largest peak; of y the largest or, with `s.envelope`, the geometric mean."""
    return Amplitudes(chunk_amplitude_y(chunk, s),
                      max(_amplitude(chunk.time, w["psi"], w["psid"], False) for w in chunk.wheelsets),
                      chunk_max_Y(chunk))


def chunk_max_Y(chunk: Chunk) -> float:
    """The largest |Y| of `chunk_amplitudes` alone (what the force-limit runs read on every
    chunk): the larger of the Hermite peaks (with `Y_rate`) and the samples. At high speed Y
    can spike between two samples whose rates have one sign, a peak the cubic misses but
    the samples bound from below (displacement law, chi = 200, 124 m/s: the cubic alone
    1.5e-3 low, with the samples 1.5e-4). A simulator that records no `Y_rate` (the bogie
    reference of bogie_critical) gets the parabola through the samples."""
    def largest(w):
        rate = w.get("Y_rate")
        refined = _amplitude(chunk.time, w["Y"], rate, False)
        return refined if rate is None else max(refined, float(np.abs(w["Y"]).max()))
    return max(largest(w) for w in chunk.wheelsets)


def chunk_amplitude_y(chunk: Chunk, s: Settings) -> float:
    """The amplitude of y of `chunk_amplitudes` alone: what the decisions read on every
    chunk (psi and Y are wanted of the last chunk only)."""
    return max(_amplitude(chunk.time, w["y"], w["yd"], s.envelope) for w in chunk.wheelsets)


def _changes(history, spacing):
    """The last two changes of the chunk amplitudes `spacing` chunks apart."""
    k = spacing
    return history[-1 - k] - history[-1 - 2 * k], history[-1] - history[-1 - k]


def classify(history, linear_law: bool, s: Settings):
    """Decides from the chunk amplitudes of y so far whether the run can stop, and why.

    With three amplitudes `aitken_spacing` chunks apart the changes d0, d1 give a ratio
    q = d1/d0; for a geometric approach the remaining change is d1*q/(1-q) (Aitken). Returns
    None to go on, or a status: `steady`, `equilibrium` (decays to the centred position),
    `unbounded`.
    """
    a = history[-1]
    if a > s.cap:
        return "unbounded"
    if a < s.floor:
        return "equilibrium"
    if len(history) < s.transient_chunks + 2 * s.aitken_spacing + 1:
        return None
    d0, d1 = _changes(history, s.aitken_spacing)
    q = d1 / d0 if d0 != 0 else 0.0
    if d1 < 0 and d0 < 0 and 0 < q < 1:
        limit = a + d1 * q / (1 - q)
        if limit < 0.02 * a:  # heading for zero, not for a small limit cycle
            return "equilibrium"
    if linear_law and d1 > 0 and d0 > 0 and q >= 1 - s.rtol:
        return "unbounded"  # a linear system that grows, grows without end
    if settled(history, s):
        return "steady"
    # q >= 1 with small changes: a slow drift that has not started to settle; go on.
    return None


def settled(history, s: Settings):
    """The last change (over `aitken_spacing` chunks) is below rtol per chunk (relative) and
    so is the remaining change extrapolated from the last three (Aitken), or the changes
    alternate in sign (noise about a level)."""
    k = s.aitken_spacing
    if len(history) < 2 * k + 1:
        return False
    a = history[-1]
    d0, d1 = _changes(history, k)
    if abs(d1) > k * s.rtol * a:
        return False
    q = d1 / d0 if d0 != 0 else 0.0
    if 0 < q < 1:
        return abs(d1) * q / (1 - q) <= k * s.rtol * a
    return q <= 0


def aitken_ratio(history, spacing: int = 1):
    """Extrapolated limit of a geometric sequence over its last value (None if the last three
    values, `spacing` apart, are not geometric-convergent); for a slow algebraic decay it
    lands below."""
    if len(history) < 2 * spacing + 1:
        return None
    d0, d1 = _changes(history, spacing)
    q = d1 / d0 if d0 else 0.0
    if not 0 < q < 1:
        return None
    return max(history[-1] + d1 * q / (1 - q), 0.0) / history[-1]


@dataclass
class Point:
    """The motion at one speed: settled (`steady`), decayed to the centre (`equilibrium`),
    diverged (`unbounded`), still drifting at t_max (`unconverged`), or stopped by the
    caller's test of `settle` (`clear`)."""

    v: float
    status: str
    t: float
    """Simulated time when it was decided [s]."""
    chunks: int
    amplitude_y: float
    amplitude_psi: float
    max_Y: float
    frequency: float
    state: dict | None
    """Start values that continue from the end (None after a decay or a divergence)."""
    heading: float | None = None
    """Unconverged: where the amplitude of y is heading (Aitken)."""
    start: dict | None = None
    """In a sweep: the start values it ran from."""
    cycle: bool | None = None
    """In a continuation of large cycles (`continue_down`): whether the run ended on a stable
    hunting cycle (`holds_cycle`)."""

    def value(self, key: str) -> float:
        """`amplitude_y` or `max_Y`; an unconverged point judged by where it is heading."""
        value = getattr(self, key)
        if self.status == "unconverged" and self.heading is not None and self.amplitude_y > 0:
            value *= self.heading / self.amplitude_y
        return value

    def settled_cycle(self, level: float) -> bool:
        """Settled on a cycle over `level` within t_max, or diverged: a slow decay still going
        at t_max does not count."""
        return self.status == "unbounded" or (self.status == "steady" and self.amplitude_y > level)


def steady_state(sim: Simulator, values: dict, v: float, ic: dict, s: Settings,
                 linear_law: bool | None = None) -> Point:
    """Runs at speed v from `ic` in chunks until the amplitude of y settles, decays or
    diverges: the steady amplitudes of y and psi, the largest |Y|, the frequency, the status
    and the final state (to continue a sweep from)."""
    return settle(sim, values, v, ic, s, linear_law)[0]


def settle(sim: Simulator, values: dict, v: float, ic: dict, s: Settings,
           linear_law: bool | None = None,
           clear: Callable[[list, Chunk], bool] | None = None) -> tuple[Point, list]:
    """`steady_state`, and the chunk amplitudes of y it was decided on.

    `clear(history, chunk)`, asked after each chunk that `classify` leaves open: True stops
    the run there with status `clear` (the caller's question is answered by that chunk)."""
    if linear_law is None:
        linear_law = is_linear_law(values)
    history, last = [], None
    status, t = "unconverged", 0.0
    with closing(sim.chunks(values, v, ic, s.t_max, s)) as chunks:
        for chunk in chunks:
            t = chunk.t
            if chunk.aborted:
                status = "unbounded"
                break
            history.append(chunk_amplitude_y(chunk, s))
            last = chunk
            verdict = classify(history, linear_law, s)
            if verdict is None and clear is not None and clear(history, chunk):
                verdict = "clear"
            if verdict:
                status = verdict
                break
    if status == "unbounded":
        return Point(v, status, t, len(history), math.inf, math.inf, math.inf, math.nan, None), history
    if status == "equilibrium" or last is None:
        return Point(v, status, t, len(history), 0.0, 0.0, 0.0, math.nan, None), history
    chunk, amps = last, chunk_amplitudes(last, s)
    point = Point(v, status, t, len(history), amps.y, amps.psi, amps.Y,
                  frequency(chunk.time, chunk.wheelsets[0]["y"]), chunk.state)
    if status == "unconverged":
        ratio = aitken_ratio(history, s.aitken_spacing)
        point.heading = ratio * amps.y if ratio is not None else amps.y
    return point, history


# --- bifurcation diagram and limit speeds ----------------------------------------------------

def sweep_speeds(s: Settings):
    n = int(round((s.sweep_high - s.sweep_low) / s.sweep_step))
    return [s.sweep_low + i * s.sweep_step for i in range(n + 1)]


def sweep(sim: Simulator, values: dict, s: Settings, direction: str,
          until: Callable[[list[Point]], bool] | None = None) -> list[Point]:
    """Quasi-static sweep of the speed, each point starting from the previous point's final
    state (continuation), to follow one branch of limit cycles.

    Upward: from a small disturbance (`seed`), restarted from it wherever the motion decayed
    or diverged: the branch that small disturbances reach. Downward: from the paper's 5 mm at
    the top speed, restarted from 5 mm after a decay or divergence: the branch that large
    disturbances reach. Where the two differ there is hysteresis.

    `until`: the sweep stops once it holds for the points so far (the limit speeds need a
    branch only up to its first point over both limits, `crossed_limits`).
    """
    speeds = sweep_speeds(s)
    restart = sim.lateral_start(s.seed if direction == "up" else PAPER_Y0)
    if direction == "down":
        speeds = speeds[::-1]
    ic, points = restart, []
    linear_law = is_linear_law(values)
    for v in speeds:
        point = steady_state(sim, values, v, ic, s, linear_law)
        point.start = ic
        points.append(point)
        if until is not None and until(points):
            break
        ic = point.state if point.state else restart
    return points


def crossed_limits(s: Settings):
    """For `sweep(until=...)`: a branch has passed both limits, the amplitude and the force
    (as `limit_speed` reads its grid points), so its limit speeds need no higher speed."""
    def crossed(points):
        return (any(p.value("amplitude_y") > s.amplitude_limit for p in points)
                and any(p.value("max_Y") > s.force_limit for p in points))
    return crossed


def past_transient(history, s: Settings) -> bool:
    """Whether a run from a start on a limit has chunks enough, past those held as transient,
    for its trend to be read (`exceeds`, `steady_force_exceeds`)."""
    return len(history) >= s.transient_chunks + 3


def exceeds(sim: Simulator, values: dict, v: float, ic: dict, limit: float,
            s: Settings) -> tuple[bool, bool]:
    """Whether the steady amplitude of y at speed v exceeds `limit`, from a start on the
    limit: the slow amplitude dynamics is one-dimensional, so the steady amplitude lies above
    the limit if and only if the amplitude grows there. Decided as soon as the trend between
    chunks is clear (or the motion has settled). Returns (exceeds, decided); undecided at
    `t_max`: the side of the last value. (The force limit has `steady_force_exceeds`.)"""
    history = []
    with closing(sim.chunks(values, v, ic, s.t_max, s)) as chunks:
        for chunk in chunks:
            if chunk.aborted:
                return True, True
            history.append(chunk_amplitude_y(chunk, s))
            if not past_transient(history, s):
                continue  # the first chunk holds the transient from the start
            a, d = history[-1], history[-1] - history[-2]
            if abs(d) > s.trend * a:
                return d > 0, True
            if settled(history, s):
                return history[-1] > limit, True
    return history[-1] > limit, False


def steady_force_exceeds(sim: Simulator, values: dict, v: float, ic: dict, limit: float,
                         s: Settings) -> tuple[bool, bool]:
    """Whether the steady largest |Y| at speed v from `ic` exceeds `limit`: (exceeds,
    decided), the decision of `steady_state(...).value("max_Y") > limit` (decided unless
    unconverged at `t_max`), made sooner where it is clear. Past the first chunks (held as
    transient, as in `exceeds`), a chunk whose |Y| lies `s.force_margin` beyond the limit
    while the amplitude of y still moves away from it decides: along the one-dimensional
    slow dynamics |Y| goes on away from the limit to its steady value. A run near the
    crossing stays within the margin and settles as before."""
    def clear(history, chunk):
        if not past_transient(history, s):
            return False
        away, max_Y = history[-1] - history[-2], chunk_max_Y(chunk)
        return ((max_Y > limit * (1 + s.force_margin) and away > 0)
                or (max_Y < limit * (1 - s.force_margin) and away < 0))

    point, _ = settle(sim, values, v, ic, s, clear=clear)
    return point.value("max_Y") > limit, point.status != "unconverged"


def start_on_limit(sim: Simulator, ordered, i, key, limit, s: Settings) -> dict:
    """A start state on the limit: the state of the grid point below the limit (or, if it has
    none, the one over it) scaled so that its `key` equals the limit, the nearest cycle shape;
    the paper's start scaled to the limit (an amplitude) or to the amplitude limit if neither
    has a state."""
    for point in (ordered[i - 1], ordered[i]):
        value = getattr(point, key)
        if point.state and value > 0 and math.isfinite(value):
            return {name: x * (limit / value) for name, x in point.state.items()}
    return sim.lateral_start(limit if key == "amplitude_y" else s.amplitude_limit)


@dataclass
class LimitSpeed:
    """The lowest speed of a branch over a limit, and how it was found."""

    v: float
    how: str
    runs: int = 0
    undecided: int = 0


def _below(hopf_speed: float | None):
    """Whether a speed is below the Hopf point (never, if there is none)."""
    return lambda v: hopf_speed is not None and v < hopf_speed


def _limit_bracket(ordered: list[Point], key: str, limit: float, below_hopf):
    """(i, below): the first grid point of a branch (sorted by speed) over the limit and the
    grid point below it that brackets the crossing; None if none is over."""
    over = [i for i, p in enumerate(ordered)
            if (p.settled_cycle(limit) if below_hopf(p.v) else p.value(key) > limit)]
    if not over:
        return None
    i = over[0]
    # Below: the highest grid point reliably under the limit (settled or at the centre); an
    # unconverged point just below may still be on its way up.
    settled_below = [j for j in range(i) if ordered[j].status != "unconverged"]
    return i, (max(settled_below) if settled_below else i - 1)


def limit_speed(sim: Simulator, values: dict, branch: list[Point], key: str, limit: float,
                s: Settings, hopf_speed: float | None = None,
                lowest: float = math.inf) -> LimitSpeed:
    """Lowest speed of a branch where `key` (amplitude_y or max_Y) exceeds `limit`: the first
    grid point over the limit, then a bisection between it and the grid point below, each run
    starting on the limit (`start_on_limit`), decided by `exceeds` for the amplitude and by a
    full settling for the force. inf if never exceeded.

    `hopf_speed` (for the existence of a cycle, `limit` = `cycle_amplitude`): below it, where
    the centre is stable and only a subcritical branch could hold a cycle, a grid point counts
    only if it settled on a cycle over the limit (`Point.settled_cycle`), and a bisection
    speed the trend says is under the limit is tried once more, continued from the branch's
    cycle over the limit.

    `lowest`: a limit speed already found on another branch. Once the bracket lies at or above
    it this branch's speed cannot be the lower one: the bisection stops there and `v` is the
    bracket's lower end, a lower bound (`lowest_limit_speed`).
    """
    ordered = sorted(branch, key=lambda p: p.v)
    below_hopf = _below(hopf_speed)
    bracket = _limit_bracket(ordered, key, limit, below_hopf)
    if bracket is None:
        return LimitSpeed(math.inf, f"not exceeded up to {s.sweep_high:g} m/s")
    i, below = bracket
    if i == 0:
        return LimitSpeed(ordered[0].v, f"exceeded already at the lowest speed {ordered[0].v:g} m/s")
    lo, hi = ordered[below].v, ordered[i].v
    start = start_on_limit(sim, ordered, i, key, limit, s)
    branch_start = ordered[i].state
    runs = undecided = 0
    while hi - lo > s.limit_tol and lo < lowest:
        mid = 0.5 * (lo + hi)
        if key == "amplitude_y":
            over_mid, decided = exceeds(sim, values, mid, start, limit, s)
            if not over_mid and below_hopf(mid) and branch_start:
                point = steady_state(sim, values, mid, branch_start, s)
                over_mid, decided = point.settled_cycle(limit), True
        else:
            # |Y| does not follow the amplitude of y closely enough from a scaled start for
            # the trend test: settle, or go until |Y| is clearly past the limit.
            over_mid, decided = steady_force_exceeds(sim, values, mid, start, limit, s)
        runs += 1
        undecided += not decided
        if over_mid:
            hi = mid
        else:
            lo = mid
    how = f"grid {s.sweep_step:g} m/s, bisection to {s.limit_tol:g} m/s ({runs} runs"
    how += f", {undecided} decided by extrapolation at {s.t_max:g} s)" if undecided else ")"
    if hi - lo > s.limit_tol:
        return LimitSpeed(lo, f"at least {lo:g} m/s, not below the other branch's {lowest:g} m/s; "
                          + how, runs, undecided)
    return LimitSpeed(0.5 * (lo + hi), how, runs, undecided)


def lowest_limit_speed(sim: Simulator, values: dict, branches: dict[str, list[Point]], key: str,
                       limit: float, s: Settings,
                       hopf_speed: float | None = None) -> tuple[float, dict[str, LimitSpeed]]:
    """The lowest speed over the limit on any of the branches (`limit_speed` on each), and
    each branch's. The branch whose grid bracket is lowest goes first; the others are refined
    only while they can still be lower: the same lowest speed, in fewer runs where the
    branches differ (a bracket above the first branch's speed costs no run, a bisection that
    passes above it stops there); branches that agree are both refined in full."""
    def grid_low(name):
        ordered = sorted(branches[name], key=lambda p: p.v)
        found = _limit_bracket(ordered, key, limit, _below(hopf_speed))
        return math.inf if found is None else ordered[found[1] if found[0] else 0].v

    found, lowest = {}, math.inf
    for name in sorted(branches, key=grid_low):
        found[name] = limit_speed(sim, values, branches[name], key, limit, s, hopf_speed, lowest)
        lowest = min(lowest, found[name].v)
    return lowest, {name: found[name] for name in branches}


# --- coexisting motions: the nonlinear critical speed and the unstable cycle ---------------

def holds_cycle(point: Point, history: list, s: Settings) -> bool:
    """Whether a run ended on a stable, bounded hunting cycle of more than `s.cycle_amplitude`.

    Settled: its amplitude decides. Still drifting at `t_max`: a run still falling is taken
    to collapse (near a bifurcation the decay is slow, algebraic next to a Hopf point and a
    slow passage just below a fold, and no extrapolation tells it from a slow approach to a
    cycle; this errs towards a higher v_nonlinear, by at most the speeds at which a cycle
    takes longer than `t_max` to settle); one still rising holds its cycle. A divergence is
    no stable cycle."""
    if point.status in ("unbounded", "equilibrium"):
        return False
    if point.status == "unconverged" and len(history) >= 2 and history[-1] < history[-2]:
        return False
    return point.amplitude_y > s.cycle_amplitude


def continue_down(sim: Simulator, values: dict, s: Settings, large_start: float) -> list[Point]:
    """The branch of large hunting cycles, followed downward in speed in steps of
    `s.sweep_step` from `s.sweep_high` by continuation: each speed starts from the previous
    speed's final state, and from a lateral displacement `large_start` (everything else at
    rest) at the top and wherever the previous speed held no cycle. Below `s.sweep_low` it
    goes on for as long as the cycle holds (down to the last step above 0), so that the
    branch always ends where its cycle collapses. Each point says whether it held a cycle
    (`Point.cycle`)."""
    restart = sim.lateral_start(large_start)
    ic, points = restart, []
    for k in itertools.count():
        v = s.sweep_high - k * s.sweep_step
        if v <= 1e-9 or (v < s.sweep_low - 1e-9 and points and not points[-1].cycle):
            break
        point, history = settle(sim, values, v, ic, s)
        point.start = ic
        point.cycle = holds_cycle(point, history, s)
        points.append(point)
        ic = point.state if point.cycle else restart
    return points


@dataclass
class LowestCycle:
    """The nonlinear critical speed: the lowest speed of a stable hunting cycle."""

    v: float
    """inf: no stable cycle up to the top speed."""
    amplitude_y: float
    """Amplitude of y of the lowest cycle found [m] (nan if none)."""
    v_cycle: float
    """The speed of that cycle: within `limit_tol` above `v`, or the lowest grid speed that
    held one when the cycle is born at the linear critical speed."""
    state: dict | None
    """Start values on that cycle."""
    bracket: list
    runs: int
    how: str


def lowest_cycle_speed(sim: Simulator, values: dict, branch: list[Point], v_linear: float,
                       s: Settings) -> LowestCycle:
    """The lowest speed at which the branch of `continue_down` holds a stable cycle, refined
    by bisection to `s.limit_tol` between the lowest grid speed that held one and the grid
    speed below, where it collapsed. Each bisection run continues from the lowest cycle found
    so far.

    Above the linear critical speed `v_linear` the centred position is unstable, so a motion
    that stays bounded there never comes to rest: every bounded grid point above `v_linear`
    counts as a cycle, however small or slow to settle, and the bracket's upper end is at
    most `v_linear`. If no speed below it holds a cycle, the cycle is born at `v_linear` (a
    supercritical Hopf point, or a linear growth caught by the flange) and `v` = `v_linear`.
    """
    ordered = sorted(branch, key=lambda p: p.v)
    cycles = [p for p in ordered if p.cycle]
    if not cycles:
        return LowestCycle(math.inf, math.nan, math.nan, None, [], 0,
                           f"no stable cycle up to {s.sweep_high:g} m/s")
    held = [i for i, p in enumerate(ordered)
            if p.cycle or (p.v > v_linear and p.status != "unbounded")]
    i = held[0]
    found = (cycles[0].state, cycles[0].amplitude_y, cycles[0].v)
    if i == 0:
        return LowestCycle(ordered[0].v, found[1], found[2], found[0], [0.0, ordered[0].v], 0,
                           f"a cycle still at the lowest speed run, {ordered[0].v:g} m/s")
    lo, hi = ordered[i - 1].v, ordered[i].v
    capped = lo < v_linear < hi
    if capped:
        hi = v_linear
    runs = 0
    while hi - lo > s.limit_tol:
        mid = 0.5 * (lo + hi)
        point, history = settle(sim, values, mid, found[0], s)
        runs += 1
        if holds_cycle(point, history, s):
            hi, found = mid, (point.state, point.amplitude_y, mid)
        else:
            lo = mid
    state, amplitude, v_cycle = found
    how = f"grid {s.sweep_step:g} m/s, bisection to {s.limit_tol:g} m/s ({runs} runs)"
    if capped and v_cycle > v_linear:
        return LowestCycle(v_linear, amplitude, v_cycle, state, [lo, hi], runs,
                           how + "; no cycle below v_linear: born there")
    return LowestCycle(0.5 * (lo + hi), amplitude, v_cycle, state, [lo, hi], runs, how)


@dataclass
class UnstableCycle:
    """The unstable cycle at one speed, between two stable motions."""

    v: float
    amplitude_y: float
    """Midpoint of the final bracket of start amplitudes [m]."""
    decays_from: float
    """The largest start amplitude found to fall back to the lower motion [m]."""
    grows_from: float
    """The smallest start amplitude found to grow to the stable cycle [m]."""
    runs: int
    undecided: int
    """Runs decided at `t_max` by the side of their last amplitude."""


def unstable_cycle(sim: Simulator, values: dict, v: float, cycle_state: dict,
                   cycle_amplitude: float, lower_amplitude: float, s: Settings,
                   rel_tol: float = 0.02) -> UnstableCycle:
    """The unstable cycle between a stable motion of amplitude `lower_amplitude` (0: the
    centred position; or a small cycle) and the stable cycle of `cycle_amplitude`, by
    bisection on the starting amplitude: each start is the stable cycle's state scaled to that
    amplitude (the nearest cycle shape), and whether it grows or decays is read from the
    trend of the amplitude of y (`exceeds`). The slow amplitude dynamics is one-dimensional,
    so the starts that grow and those that decay are separated by the unstable cycle; the
    bracket is refined until its width is `rel_tol` of its upper end."""
    lo, hi = lower_amplitude, cycle_amplitude
    runs = undecided = 0
    while hi - lo > rel_tol * hi and runs < 40:
        mid = 0.5 * (lo + hi)
        start = {name: x * (mid / cycle_amplitude) for name, x in cycle_state.items()}
        grows, decided = exceeds(sim, values, v, start, mid, s)
        runs += 1
        undecided += not decided
        if grows:
            hi = mid
        else:
            lo = mid
    return UnstableCycle(v, 0.5 * (lo + hi), lo, hi, runs, undecided)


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
