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

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wheelset_hunting import topology
from wheelset_hunting.fmu import instantiate
from wheelset_hunting.laws import PAPER_Y0

BOGIE_SPEED = 30.0
"""The bogie case [m/s]: just under the bogie's linear critical speed (31.5 m/s) with the
paper's dampers and the frame FMU's defaults (no secondary yaw damper)."""


@dataclass
class Unit:
    """One FMU to instantiate: its file and the start values it gets (by name)."""

    fmu: Path
    start_values: dict = field(default_factory=dict)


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


def cosimulate(units: dict[str, Unit] | None = None,
               connections: list[topology.Connection] | None = None, h=1e-3, t_end=2.0,
               extrapolate=True, recorded=None, tolerance=1e-8):
    """Runs the coupled system; returns {"time": ..., "unit.variable": ...} at every
    communication point for the `recorded` outputs. A connection is a
    `topology.Connection` or a pair ("unit.output", "unit.input")."""
    units = bogie_units() if units is None else units
    connections = topology.connections() if connections is None else connections
    recorded = RECORDED if recorded is None else recorded
    links = [c if isinstance(c, topology.Connection) else topology.Connection.parse(*c)
             for c in connections]
    live = {}
    try:
        for name, unit in units.items():
            live[name] = instantiate(unit.fmu, name, unit.start_values, tolerance)
        return _run(live, links, h, t_end, extrapolate, recorded)
    finally:
        for fmu in live.values():
            fmu.free()


def _run(live, links, h, t_end, extrapolate, recorded):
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

    steps = int(round(t_end / h))
    result = {"time": h * np.arange(steps + 1)}
    result.update({q: np.empty(steps + 1) for q in recorded})

    def record(k):
        for q, (unit, ref) in zip(recorded, watched):
            result[q][k] = unit.slave.getReal([ref])[0]

    transfer()
    record(0)
    for k in range(steps):
        for unit in live.values():
            unit.step(k * h, h)
        transfer()
        record(k + 1)
    return result
