"""Steady limit cycles: a run in chunks until the amplitude of y settles, decays or diverges
(`settle`, `steady_state`), the decisions on the chunk amplitudes (`classify`, `settled`,
Aitken's extrapolation) and the resulting `Point`."""

from __future__ import annotations

import math
from contextlib import closing
from dataclasses import dataclass
from typing import Callable

from wheelset_hunting.signals import frequency
from wheelset_hunting.study.cycles import chunk_amplitude_y, chunk_amplitudes
from wheelset_hunting.study.settings import Settings
from wheelset_hunting.study.simulator import Chunk, Simulator, is_linear_law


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
