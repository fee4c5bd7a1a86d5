"""The vehicles the measurements run: the `Simulator` protocol, the chunks and records it
yields, the wheelset FMU as one (`WheelsetFmu`), and the paper's initial conditions."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator, Protocol

import numpy as np

from wheelset_hunting.fmu import Fmu as Model
from wheelset_hunting.fmu import Segment
from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.study.settings import Settings

PAPER_IC = {"y0": PAPER_Y0, "yd0": 0.0, "psi0": 0.0, "psid0": 0.0}
"""Section 3: y(0) = 5 mm, everything else at rest."""
SECOND_IC = {"y0": 0.005, "yd0": 0.05, "psi0": 0.005, "psid0": 0.05}
"""The initial conditions of Fig. 12."""
STATE = ["y", "yd", "psi", "psid"]
STEADY_OUTPUTS = ["y", "yd", "psi", "psid", "Y", "Y_rate"]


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
