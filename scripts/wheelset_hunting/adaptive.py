"""An error-controlled co-simulation master over the units and connections of `coupling`
(FMU files, start values, "unit.output" -> "unit.input"): a Jacobi master whose
communication step a controller chooses from an estimate of the coupling error, rolling
every unit back and repeating a step shorter when the estimate exceeds the tolerance TOL.

One step from t to t + H:

1. Every input holds its source output's value u(t). Where the source gives output
   derivatives and the receiver can interpolate its inputs, the input also gets a ramp
   (`fmi2SetRealInputDerivatives`) over the step, whose slope comes from the output
   derivatives u'(t) and u'(t_prev) at this and the previous communication point
   (`fmi2GetRealOutputDerivatives`): the quadratic extrapolation
   q(tau) = u + u' tau + c tau^2, c = (u'(t) - u'(t_prev)) / (2 (t - t_prev)), and the ramp
   with the same mean over the step, slope u' + 2/3 c H (an FMI 2.0 ramp is linear). On the
   first step c = 0. Elsewhere the input is held.
2. Every unit's FMU state is saved (`fmi2GetFMUstate`, which keeps the inputs too), and
   every unit advances from t to t + H.
3. The outputs at t + H are handed on, then their derivatives (an output's derivative
   depends on all its unit's inputs, through the state derivatives, even where its value
   does not). Outputs that depend directly on inputs, as the modelDescriptions'
   ModelStructure declares, are handed on again after the inputs they depend on.
4. The local error estimate of each connection is the mean over the step of the difference
   between the source's output and the input the receiver integrated with: the output's
   course over the step is the cubic through its values and derivatives at t and t + H,
   whose mean is (u(t) + u(t+H))/2 + H (u'(t) - u'(t+H))/12; the input's mean is the
   ramp's, u(t) + slope H/2. For a held input the output's course is the line through
   u(t) and u(t + H), and the estimate |u(t+H) - u(t)|/2.
5. The step is accepted if every estimate is at most TOL * scale. A connection's scale is
   the largest |u| it has carried so far (its running peak), and at least the magnitude
   its FMU declares for the variable: its `nominal`, or else one of its display unit (1 mm
   for a variable in m shown in mm, 1 kN for N shown in kN). Otherwise every unit's state
   is restored and the step repeated shorter; so is a step that a unit refuses (any status
   other than fmi2OK or fmi2Warning), four times shorter.
6. The next step is H * min(2, max(0.2, 0.9 r^(-1/p))), with r the largest estimate over
   TOL * scale and p its order in H: 3 with the quadratic ramp, 2 on the first step, 1
   for a held input. It does not grow right after a rejection.

Why this estimate and not step doubling: it costs no extra step (step doubling advances
every unit three times per accepted step), and it measures what the coupling gets wrong,
the input a unit integrated with against the output its source produced. The mean is
what a unit's states integrate (the defect at the end of the step alone would count a
defect that the ramp cancels on average). Why the quadratic ramp: with the first-order
ramp u' alone (`coupling`'s extrapolation) the coupling error is of second order in H;
with the same calls and no extra step it is of third order, so that a given tolerance
needs about half as many steps on the bogie (README).

The running peak makes TOL relative to each signal's size; the declared magnitude keeps
it from being relative to nothing while a signal starts from rest (all the bogie frame's
signals start at exactly 0 and grow like t^2, whose relative extrapolation error stays near
1 however short the step). Declare `nominal` on the connected variables of your own FMU
when its display units are not of the size of its signals.
"""

from __future__ import annotations

import ctypes
import json
import time as clock
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wheelset_hunting import topology, units as checked
from wheelset_hunting.cli.common import checked_number
from wheelset_hunting.coupling import RECORDED, Unit, bogie_units
from wheelset_hunting.errors import UsageError
from wheelset_hunting.fmu import TOLERANCE, Fmu

GROWTH_LIMIT = 2.0
SHRINK_LIMIT = 0.2
SAFETY = 0.9
REFUSED_STEP_SHRINK = 0.25


class UnitRefused(UsageError, ValueError):
    """A unit that the adaptive master cannot run (no FMU state, no variable steps)."""


def check_units(units: dict[str, Unit]):
    """Raises UnitRefused, naming the unit and the capability it lacks, for any unit that
    cannot get and set its FMU state or take variable communication steps. Read from the
    modelDescriptions, before anything is instantiated."""
    import fmpy

    for name, unit in units.items():
        cs = fmpy.read_model_description(str(unit.fmu), validate=False).coSimulation
        if cs is None:
            raise UnitRefused(f"unit {name!r} ({unit.fmu}) has no Co-Simulation interface")
        if not cs.canGetAndSetFMUstate:
            raise UnitRefused(
                f"unit {name!r} ({unit.fmu}) cannot get and set its FMU state (its "
                f"modelDescription does not declare canGetAndSetFMUstate=\"true\"): the "
                f"adaptive master saves every unit's state before a step and restores it to "
                f"repeat a rejected step shorter. Run it with the fixed-step master "
                f"(coupling.cosimulate) instead.")
        if not cs.canHandleVariableCommunicationStepSize:
            raise UnitRefused(
                f"unit {name!r} ({unit.fmu}) cannot take variable communication steps (its "
                f"modelDescription does not declare canHandleVariableCommunicationStepSize="
                f"\"true\"). Run it with the fixed-step master (coupling.cosimulate) instead.")


def declared_scale(description, variable_name: str) -> float:
    """The magnitude an FMU declares for a variable: its `nominal`, or else one of its display
    unit in the variable's unit (1 mm = 1e-3 m), or else 0 (nothing declared)."""
    variable = next(v for v in description.modelVariables if v.name == variable_name)
    if variable.nominal is not None:
        return abs(float(variable.nominal))
    if variable.unit and variable.displayUnit:
        for unit in description.unitDefinitions:
            if unit.name == variable.unit:
                for display in unit.displayUnits:
                    if display.name == variable.displayUnit and display.factor:
                        return 1.0 / abs(float(display.factor))
    return 0.0


def direct_inputs(description, output_name: str) -> set[str] | None:
    """The inputs an output depends on directly, from the modelDescription's ModelStructure
    (None: not declared, so possibly all)."""
    inputs = {v.name for v in description.modelVariables if v.causality == "input"}
    for unknown in description.outputs:
        if unknown.variable.name == output_name:
            if unknown.dependencies is None:
                return None
            return {d.name for d in unknown.dependencies} & inputs
    return None


class FmuStates:
    """One saved FMU state per unit, overwritten in place at every save."""

    def __init__(self, live: dict[str, Fmu]):
        from fmpy.fmi2 import fmi2FMUstate

        self.live = live
        self.states = {name: fmi2FMUstate() for name in live}

    def save(self):
        for name, fmu in self.live.items():
            # A live state of this instance is overwritten in place (NULL: a new one).
            fmu.slave.fmi2GetFMUstate(fmu.slave.component, ctypes.byref(self.states[name]))

    def restore(self):
        for name, fmu in self.live.items():
            fmu.slave.fmi2SetFMUstate(fmu.slave.component, self.states[name])

    def free(self):
        for name, fmu in self.live.items():
            if self.states[name]:
                fmu.slave.fmi2FreeFMUstate(fmu.slave.component, ctypes.byref(self.states[name]))


@dataclass
class Link:
    """A connection resolved to its FMU instances and value references, with what the
    master keeps of it: the value and rate handed on at the last communication point, the
    curvature of its quadratic extrapolation and the running peak."""

    name: str
    source: str
    output: int
    target: str
    input: int
    extrapolated: bool
    declared: float
    depth: int = 0
    """How many outputs with direct feedthrough lie before this one (0: the output does not
    depend on a connected input); the transfer hands it on depth + 1 times."""
    value: float = 0.0
    rate: float = 0.0
    curvature: float | None = None
    peak: float = 0.0


def resolve(live: dict[str, Fmu], connections: list[topology.Connection]) -> list[Link]:
    """The links of the connections, with their transfer depths; raises ValueError on an
    algebraic loop (outputs that depend directly on each other's inputs in a cycle)."""
    links = []
    for c in connections:
        source, target = live[c.source], live[c.target]
        declared = max(declared_scale(source.description, c.output),
                       declared_scale(target.description, c.input))
        links.append(Link(f"{c.source}.{c.output} -> {c.target}.{c.input}", c.source,
                          source.refs[c.output], c.target, target.refs[c.input],
                          source.has_output_derivatives and target.can_interpolate_inputs,
                          declared))
    feeding = {}
    for link, c in zip(links, connections):
        direct = direct_inputs(live[c.source].description, c.output)
        feeding[id(link)] = [other for other, oc in zip(links, connections)
                             if oc.target == c.source and (direct is None or oc.input in direct)]
    done, busy = {}, set()

    def depth(link):
        if id(link) in done:
            return done[id(link)]
        if id(link) in busy:
            raise ValueError(f"algebraic loop through {link.name}")
        busy.add(id(link))
        done[id(link)] = max((1 + depth(f) for f in feeding[id(link)]), default=0)
        busy.discard(id(link))
        return done[id(link)]

    for link in links:
        link.depth = depth(link)
    return links


class Transfer:
    """Hands outputs on to inputs, unit by unit (one getReal and one setReal per unit and
    pass)."""

    def __init__(self, live: dict[str, Fmu], links: list[Link]):
        self.live = live
        self.links = links
        self.passes = 1 + max((link.depth for link in links), default=0)

    def _groups(self, links, end):
        groups = {}
        for link in links:
            groups.setdefault(getattr(link, end), []).append(link)
        return groups

    def __call__(self):
        """Every value, then every extrapolated link's output derivative as its input's rate.
        The values go first: an output's derivative depends on all its unit's inputs
        (through the state derivatives), even where its value does not; an output with
        direct feedthrough also depends on its inputs' rates, hence the passes again."""
        for level in range(self.passes):
            chosen = [link for link in self.links if link.depth >= level]
            for unit, group in self._groups(chosen, "source").items():
                for link, value in zip(group, self.live[unit].slave.getReal(
                        [g.output for g in group])):
                    link.value = value
            for unit, group in self._groups(chosen, "target").items():
                self.live[unit].slave.setReal([g.input for g in group], [g.value for g in group])
        for level in range(self.passes):
            chosen = [link for link in self.links if link.extrapolated and link.depth >= level]
            for unit, group in self._groups(chosen, "source").items():
                rates = self.live[unit].slave.getRealOutputDerivatives(
                    [g.output for g in group], [1] * len(group))
                for link, rate in zip(group, rates):
                    link.rate = rate
            for unit, group in self._groups(chosen, "target").items():
                self.live[unit].slave.setRealInputDerivatives(
                    [g.input for g in group], [1] * len(group), [g.rate for g in group])

    def ramps(self, slopes: dict[int, float]):
        """Sets the ramp slopes {id(link): slope} of the extrapolated links' inputs."""
        chosen = [link for link in self.links if id(link) in slopes]
        for unit, group in self._groups(chosen, "target").items():
            self.live[unit].slave.setRealInputDerivatives(
                [g.input for g in group], [1] * len(group), [slopes[id(g)] for g in group])


@dataclass
class Result:
    """The run at every accepted communication point, and how the controller went."""

    signals: dict[str, np.ndarray]
    rejected: int
    refused: int
    """Rejected steps that a unit refused (fmi2Discard, fmi2Error), counted in `rejected`."""
    wall_s: float
    step_sizes: np.ndarray = field(default_factory=lambda: np.empty(0))

    @property
    def steps(self) -> int:
        return len(self.step_sizes)

    @property
    def mean_step_s(self) -> float:
        return float(self.signals["time"][-1] / self.steps)

    def summary(self) -> dict:
        return {"steps": self.steps, "rejected": self.rejected,
                "mean_step_s": self.mean_step_s, "wall_s": self.wall_s}

    def write(self, folder) -> Path:
        """DIR/result.csv (time and the recorded outputs at every accepted communication
        point) and DIR/summary.json (steps, rejected, mean_step_s, wall_s)."""
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        names = list(self.signals)
        np.savetxt(folder / "result.csv", np.column_stack([self.signals[n] for n in names]),
                   delimiter=",", header=",".join(names), comments="", fmt="%.17g")
        (folder / "summary.json").write_text(json.dumps(self.summary(), indent=2) + "\n")
        return folder


def default_first_step(units: dict[str, Unit]) -> float | None:
    """The smallest DefaultExperiment stepSize the units declare (None if none does)."""
    import fmpy

    sizes = []
    for unit in units.values():
        experiment = fmpy.read_model_description(str(unit.fmu), validate=False).defaultExperiment
        if experiment is not None and experiment.stepSize:
            sizes.append(float(experiment.stepSize))
    return min(sizes) if sizes else None


def cosimulate(units: dict[str, Unit] | None = None,
               connections: list[topology.Connection] | None = None, tol=1e-4, t_end=2.0,
               first_step=None, max_step=None, min_step=None, recorded=None,
               tolerance=TOLERANCE) -> Result:
    """Runs the coupled system with an error-controlled communication step (see the module's
    header); returns the recorded outputs ("unit.variable") at every accepted communication
    point. Units that cannot get and set their FMU state are refused (UnitRefused) before
    any is instantiated. Defaults: the bogie of `topology`, as `coupling.cosimulate`.

    first_step: the first step tried (default: the smallest DefaultExperiment stepSize of
    the units, else t_end / 1000); max_step: no step longer (default t_end); min_step: the
    run fails (RuntimeError) if the controller needs a shorter step (default 1e-9 t_end).
    tolerance: the units' own integration tolerance (fmi2SetupExperiment)."""
    units = bogie_units() if units is None else units
    connections = topology.connections() if connections is None else connections
    recorded = RECORDED if recorded is None else recorded
    connections = [c if isinstance(c, topology.Connection) else topology.Connection.parse(*c)
                   for c in connections]
    tol = checked_number(tol, "the tolerance", positive=True)
    t_end = checked_number(t_end, "the end time", positive=True)
    checked.check(units, connections, recorded)
    check_units(units)
    if first_step is None:
        first_step = default_first_step(units) or t_end / 1000
    max_step = t_end if max_step is None else max_step
    min_step = 1e-9 * t_end if min_step is None else min_step
    for value, what in ((first_step, "the first step"), (max_step, "the largest step"),
                        (min_step, "the smallest step")):
        checked_number(value, what, positive=True)
    with checked.instances(units, tolerance) as live:
        states = FmuStates(live)
        try:
            return _run(live, states, resolve(live, connections), tol, t_end, first_step,
                        max_step, min_step, recorded)
        finally:
            states.free()


def _step_all(live, t, h):
    """Advances every unit from t by h; False if one refused the step."""
    from fmpy.fmi1 import FMICallException

    try:
        for fmu in live.values():
            fmu.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h,
                             noSetFMUStatePriorToCurrentPoint=False)
    except FMICallException:
        return False
    return True


def _estimate(link, start_value, start_rate, slope, h):
    """The mean over the step of (source output - receiver's input), see the header; and its
    order in h."""
    if not link.extrapolated:
        return abs(link.value - start_value) / 2, 1
    output_mean = (start_value + link.value) / 2 + h * (start_rate - link.rate) / 12
    return abs(output_mean - (start_value + slope * h / 2)), 2 if slope == start_rate else 3


def _run(live, states, links, tol, t_end, first_step, max_step, min_step, recorded):
    started = clock.perf_counter()
    transfer = Transfer(live, links)
    watched = {}
    for column, q in enumerate(recorded):
        unit, variable = q.split(".", 1)
        watched.setdefault(unit, []).append((column, live[unit].refs[variable]))
    times, rows, sizes = [], [], []

    def record(t):
        row = [0.0] * len(recorded)
        for unit, pairs in watched.items():
            for (column, _), value in zip(pairs, live[unit].slave.getReal([r for _, r in pairs])):
                row[column] = value
        times.append(t)
        rows.append(row)

    def roll_back(start):
        """Every unit back to its saved state, every link to its values at the start."""
        states.restore()
        for link, (value, rate) in zip(links, start):
            link.value, link.rate = value, rate

    transfer()
    for link in links:
        link.peak = abs(link.value)
    record(0.0)
    t, h = 0.0, min(first_step, max_step, t_end)
    rejected = refused = 0
    grow = True
    while t < t_end * (1 - 1e-12):
        h = min(h, max_step)
        if t + 1.01 * h >= t_end:  # no sliver of a last step
            h = t_end - t
        if h < min_step:
            said = "; ".join(f"{name}: {fmu.messages[-1]}" for name, fmu in live.items()
                             if fmu.messages)
            raise RuntimeError(f"the communication step fell below {min_step:g} s at "
                               f"t = {t:.9g} s (tol {tol:g})"
                               + (f"; the units' last messages: {said}" if said else ""))
        start = [(link.value, link.rate) for link in links]
        slopes = {id(link): link.rate + 2 / 3 * link.curvature * h for link in links
                  if link.extrapolated and link.curvature is not None}
        states.save()
        transfer.ramps(slopes)
        if not _step_all(live, t, h):
            roll_back(start)
            rejected += 1
            refused += 1
            grow = False
            h *= REFUSED_STEP_SHRINK
            continue
        transfer()
        worst, order = 0.0, 3
        for link, (value, rate) in zip(links, start):
            estimate, link_order = _estimate(link, value, rate, slopes.get(id(link), rate), h)
            scale = tol * max(link.peak, abs(link.value), link.declared)
            ratio = estimate / scale if scale > 0 else (0.0 if estimate == 0 else np.inf)
            if ratio > worst or (ratio == worst and link_order < order):
                worst, order = ratio, link_order
        if worst <= 1.0:
            t += h
            sizes.append(h)
            for link, (value, rate) in zip(links, start):
                link.peak = max(link.peak, abs(link.value))
                if link.extrapolated:
                    link.curvature = (link.rate - rate) / (2 * h)
            record(t)
            factor = GROWTH_LIMIT if worst == 0 else SAFETY * worst ** (-1 / order)
            h *= max(SHRINK_LIMIT, min(factor, GROWTH_LIMIT if grow else 1.0))
            grow = True
        else:
            roll_back(start)
            rejected += 1
            grow = False
            h *= max(SHRINK_LIMIT, min(SAFETY * worst ** (-1 / order), 1.0))
    data = np.array(rows)
    signals = {"time": np.array(times), **{q: data[:, i] for i, q in enumerate(recorded)}}
    return Result(signals, rejected, refused, clock.perf_counter() - started, np.array(sizes))
