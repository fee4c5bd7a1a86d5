"""A generic fixed-step master that couples FMUs by the names of their variables: the one to
start from when you connect the wheelset FMU to your own frame or carbody FMU. Give
`cosimulate` your units (FMU file and start values) and connections; nothing here knows what
the FMUs are. Its default is the bogie of `topology`.

The master is Jacobi at a fixed communication step h: every unit advances from t_n to
t_n + h with the inputs it got at t_n. With `extrapolate` (the default) an input also gets the
first time derivative of the output it comes from, when the source provides output
derivatives (`maxOutputDerivativeOrder` >= 1) and the receiver can ramp its inputs
(`canInterpolateInputs`): the coupling error falls from first to second order in h. Outputs
can depend directly on inputs (the wheelset's reactions on the frame motion), so the transfers
are repeated until each unit has seen the others' outputs for the inputs just set (one pass
per unit, which settles any chain without an algebraic loop).
"""

from __future__ import annotations

import math

import numpy as np

from wheelset_hunting import topology, units as checked
from wheelset_hunting.cli.common import checked_number
from wheelset_hunting.errors import UsageError
from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.units import Unit  # noqa: F401 (a unit of this master, as before)

BOGIE_SPEED = 30.0
"""The bogie case [m/s]: just under the bogie's linear critical speed (31.5 m/s) with the
paper's dampers and the frame FMU's defaults (no secondary yaw damper)."""


def bogie_units(wheelset_fmu=topology.WHEELSET_FMU, frame_fmu=topology.FRAME_FMU,
                v=BOGIE_SPEED, front_y0=PAPER_Y0) -> dict[str, Unit]:
    """The bogie of `topology`: two wheelsets at v, the front one displaced by front_y0, the
    rear one centred, on the frame FMU with its defaults."""
    files = topology.fmu_files(wheelset_fmu, frame_fmu)
    y0 = {"front": front_y0, "rear": 0.0}
    units = {side: Unit(files[side], {"v": v, "y0": y0[side]}) for side in topology.SIDES}
    units[topology.FRAME] = Unit(files[topology.FRAME])
    return units


RECORDED = ["front.y", "rear.y", "frame.y", "frame.psi"]

SAME_TIME = 1e-9
"""Relative to a step: an end time this close to a multiple of the step is that multiple."""


def communication_points(h, t_end) -> np.ndarray:
    """0, h, 2h, ... up to t_end, and t_end itself: where h does not divide t_end the last
    step is shorter than h. Shorter rather than refused because the FMUs take any step size
    (canHandleVariableCommunicationStepSize) and the run then ends where it was asked to;
    the points are k h, not sums of h, so that they carry no rounding drift."""
    h = checked_number(h, "the communication step", positive=True)
    t_end = checked_number(t_end, "the end time", positive=True)
    n = round(t_end / h)
    if n < 1 or abs(n * h - t_end) > SAME_TIME * h:
        n = math.floor(t_end / h) + 1
    return np.append(h * np.arange(n), t_end)


def check_variable_steps(descriptions, times):
    """A UsageError if the steps differ (a shorter last step) and a unit cannot take that."""
    steps = np.diff(times)
    if steps.max() - steps.min() <= SAME_TIME * steps.max():
        return
    for name, md in descriptions.items():
        if not md.coSimulation.canHandleVariableCommunicationStepSize:
            raise UsageError(
                f"the step {steps[0]:g} s does not divide the end time {times[-1]:g} s, and "
                f"{name} cannot take the shorter last step (its modelDescription does not "
                "declare canHandleVariableCommunicationStepSize)")


def cosimulate(units: dict[str, Unit] | None = None,
               connections: list[topology.Connection] | None = None, h=1e-3, t_end=2.0,
               extrapolate=True, recorded=None, tolerance=1e-8):
    """Runs the coupled system; returns {"time": ..., "unit.variable": ...} at every
    communication point (`communication_points`: the last is t_end) for the `recorded`
    outputs. A connection is a `topology.Connection` or a pair ("unit.output",
    "unit.input"). Bad units, names or values are a UsageError before anything is
    instantiated; a refusal of an FMU is FmuRefused with its reason."""
    units = bogie_units() if units is None else units
    connections = topology.connections() if connections is None else connections
    recorded = RECORDED if recorded is None else recorded
    links = [c if isinstance(c, topology.Connection) else topology.Connection.parse(*c)
             for c in connections]
    times = communication_points(h, t_end)
    check_variable_steps(checked.check(units, links, recorded), times)
    with checked.instances(units, tolerance) as live:
        return _run(live, links, times, extrapolate, recorded)


def _run(live, links, times, extrapolate, recorded):
    def ref(unit, variable):
        return live[unit], live[unit].refs[variable]

    links = [(*ref(c.source, c.output), *ref(c.target, c.input)) for c in links]
    watched = [ref(*q.split(".", 1)) for q in recorded]

    def transfer():
        for _ in range(len(live)):
            for source, out_ref, target, in_ref in links:
                (value,) = source.slave.getReal([out_ref])
                target.slave.setReal([in_ref], [value])
                if extrapolate and source.has_output_derivatives and target.can_interpolate_inputs:
                    (rate,) = source.slave.getRealOutputDerivatives([out_ref], [1])
                    target.slave.setRealInputDerivatives([in_ref], [1], [rate])

    result = {"time": times}
    result.update({q: np.empty(len(times)) for q in recorded})

    def record(k):
        for q, (unit, ref) in zip(recorded, watched):
            result[q][k] = unit.slave.getReal([ref])[0]

    transfer()
    record(0)
    for k, (t, h) in enumerate(zip(times[:-1], np.diff(times))):
        for unit in live.values():
            unit.step(t, h)
        transfer()
        record(k + 1)
    return result
