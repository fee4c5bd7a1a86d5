"""A cycle to start a branch from, found by simulation: the motion a start settles on at one
parameter value, where it is periodic. This reaches the branches that do not pass through
the Hopf point of the equilibrium (the large cycles of a subcritical bogie, beyond a torus
or period doubling of the branch from the Hopf point); `Continuation.run_from_cycle` then
follows the branch through it both ways."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wheelset_hunting.continuation.flow import FlowMap


class NotPeriodic(Exception):
    """The settled motion is not one cycle (quasi-periodic, chaotic, or still settling)."""


@dataclass
class SettledCycle:
    x0: np.ndarray
    """The state where the reference state crosses its mean upwards."""
    T: float
    shape: np.ndarray
    """Each state's half range over the window relative to the reference state's."""
    spread: float
    """How far apart the periods and the per-period ranges of the reference state are
    (relative): 0 for an exact cycle."""


def settled_cycle(flow: FlowMap, x_start, p: float, reference: int = 0,
                  settle: float = 40.0, window: float = 4.0, samples: int = 4000,
                  tol: float = 1e-3) -> SettledCycle:
    """The cycle the motion from `x_start` at parameter `p` settles on: one flow of `settle`
    seconds (the FMU's own integrator), then `window` seconds sampled; the period is the
    spacing of the upward crossings of the reference state through its mean. NotPeriodic
    if there are fewer than three crossings, or the periods or the ranges between them
    differ by more than `tol` relative."""
    x = flow(np.asarray(x_start, dtype=float), settle, p)
    rows = flow.sample(x, window, p, flow.orbit.states, samples)
    h = window / samples
    s = rows[:, reference] - rows[:, reference].mean()
    k = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
    if len(k) < 3:
        raise NotPeriodic(f"{len(k)} upward crossings of {flow.orbit.states[reference]} in "
                          f"{window:g} s: no cycle to start from")
    times = (k + s[k] / (s[k] - s[k + 1])) * h
    periods = np.diff(times)
    ranges = np.array([np.ptp(s[a:b + 1]) for a, b in zip(k, k[1:])])
    spread = max(np.ptp(periods) / periods.mean(), np.ptp(ranges) / ranges.mean())
    if spread > tol:
        raise NotPeriodic(f"the settled motion is not one cycle: its periods and ranges "
                          f"differ by {spread:.2g} relative (over {tol:g})")
    half_range = 0.5 * np.ptp(rows[k[0]:k[-1] + 1], axis=0)
    shape = half_range / half_range[reference]
    return SettledCycle(rows[k[0] + 1].copy(), float(periods.mean()), shape, float(spread))
