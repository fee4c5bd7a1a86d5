"""The bifurcation diagram and the limit speeds: quasi-static sweeps of the speed with
continuation, and the lowest speed of a branch over an amplitude or force limit, refined by
bisection with runs started on the limit."""

from __future__ import annotations

import math
from contextlib import closing
from dataclasses import dataclass
from typing import Callable

from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.study.cycles import chunk_amplitude_y, chunk_max_Y
from wheelset_hunting.study.settings import Settings
from wheelset_hunting.study.settling import Point, settle, settled, steady_state
from wheelset_hunting.study.simulator import Simulator, is_linear_law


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


def bisect(lo: float, hi: float, over, go_on) -> tuple[float, float, int, int]:
    """Bisection of the bracket [lo, hi] of a crossing while `go_on(lo, hi, runs)`: each run
    `over(mid)` -> (over, decided) says on which side the midpoint lies (over: it becomes the
    upper end). Returns (lo, hi, runs, undecided), `undecided` the runs not decided."""
    runs = undecided = 0
    while go_on(lo, hi, runs):
        mid = 0.5 * (lo + hi)
        over_mid, decided = over(mid)
        runs += 1
        undecided += not decided
        if over_mid:
            hi = mid
        else:
            lo = mid
    return lo, hi, runs, undecided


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
    cycle over the limit; with `Settings.trend_below_hopf` False, one the trend says is over
    counts only if its run settles on a cycle over the limit.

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
    start = start_on_limit(sim, ordered, i, key, limit, s)
    branch_start = ordered[i].state

    def over(mid):
        if key == "amplitude_y":
            over_mid, decided = exceeds(sim, values, mid, start, limit, s)
            if over_mid and below_hopf(mid) and not s.trend_below_hopf:
                point = steady_state(sim, values, mid, start, s)
                over_mid, decided = point.settled_cycle(limit), True
            if not over_mid and below_hopf(mid) and branch_start:
                point = steady_state(sim, values, mid, branch_start, s)
                over_mid, decided = point.settled_cycle(limit), True
            return over_mid, decided
        # |Y| does not follow the amplitude of y closely enough from a scaled start for the
        # trend test: settle, or go until |Y| is clearly past the limit.
        return steady_force_exceeds(sim, values, mid, start, limit, s)

    lo, hi, runs, undecided = bisect(ordered[below].v, ordered[i].v, over,
                                     lambda lo, hi, runs: hi - lo > s.limit_tol and lo < lowest)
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
