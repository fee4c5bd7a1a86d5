"""The simulation-based critical speed of linear laws: the growth rate of y between two
windows of a run, and the bisection on its sign."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.signals import peaks_hermite
from wheelset_hunting.study.settings import Settings
from wheelset_hunting.study.simulator import Simulator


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
