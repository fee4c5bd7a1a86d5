"""Coexisting motions: the branch of large cycles followed downward, the nonlinear critical
speed (the lowest speed of a stable hunting cycle) and the unstable cycle between two stable
motions."""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

from wheelset_hunting.study.limits import bisect, exceeds
from wheelset_hunting.study.settings import Settings
from wheelset_hunting.study.settling import Point, settle
from wheelset_hunting.study.simulator import Simulator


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

    def holds(mid):
        nonlocal found
        point, history = settle(sim, values, mid, found[0], s)
        if holds_cycle(point, history, s):
            found = (point.state, point.amplitude_y, mid)
            return True, True
        return False, True

    lo, hi, runs, _ = bisect(lo, hi, holds, lambda lo, hi, runs: hi - lo > s.limit_tol)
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
    def grows(mid):
        start = {name: x * (mid / cycle_amplitude) for name, x in cycle_state.items()}
        return exceeds(sim, values, v, start, mid, s)

    lo, hi, runs, undecided = bisect(lower_amplitude, cycle_amplitude, grows,
                                     lambda lo, hi, runs: hi - lo > rel_tol * hi and runs < 40)
    return UnstableCycle(v, 0.5 * (lo + hi), lo, hi, runs, undecided)
