"""Couple FMUs by the names of their variables: the master to copy when you connect the
wheelset FMU to your own frame or carbody FMU. Edit UNITS and CONNECTIONS (or pass your own
to `cosimulate`); nothing below them knows what the FMUs are.

The master is Jacobi at a fixed communication step h: every unit advances from t_n to
t_n + h with the inputs it got at t_n. With `extrapolate` (the default) an input also gets the
first time derivative of the output it comes from, when the source provides output
derivatives (`maxOutputDerivativeOrder` >= 1) and the receiver can ramp its inputs
(`canInterpolateInputs`): the coupling error falls from first to second order in h. Outputs
can depend directly on inputs (the wheelset's reactions on the frame motion), so the transfers
are repeated until each unit has seen the others' outputs for the inputs just set (one pass
per unit, which settles any chain without an algebraic loop).

    .venv/bin/python scripts/couple_fmus.py            # the bogie of UNITS, 2 s at h = 1 ms
    .venv/bin/python scripts/couple_fmus.py --h 2e-3 --no-extrapolate
"""

import argparse
import shutil
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = Path(__file__).resolve().parents[1]

# name: (FMU file, start values). Here one bogie: two wheelsets at 30 m/s, the front one
# displaced 5 mm, on the bogie-frame FMU of this workspace.
UNITS = {
    "front": (REPO / "build" / "WheelsetHunting.fmu", {"v": 30.0, "y0": 0.005}),
    "rear": (REPO / "build" / "WheelsetHunting.fmu", {"v": 30.0, "y0": 0.0}),
    "frame": (REPO / "build" / "BogieFrame.fmu", {}),
}

# (from "unit.output", to "unit.input"). For your own frame: its motion at each wheelset to
# the wheelset's frame_y, frame_yd, frame_psi, frame_psid; the wheelset's frame_force_y and
# frame_moment_z to the forces on your frame at that wheelset.
CONNECTIONS = [
    *[(f"frame.{side}_{m}", f"{side}.frame_{m}")
      for side in ("front", "rear") for m in ("y", "yd", "psi", "psid")],
    *[(f"{side}.frame_{r}", f"frame.{side}_{r}")
      for side in ("front", "rear") for r in ("force_y", "moment_z")],
]

RECORDED = ["front.y", "rear.y", "frame.y", "frame.psi"]


class Unit:
    """One FMU instance, Co-Simulation, initialised with its start values."""

    def __init__(self, name, fmu_path, start_values, tolerance):
        md = read_model_description(str(fmu_path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.can_ramp = bool(md.coSimulation.canInterpolateInputs)
        self.has_output_rates = (md.coSimulation.maxOutputDerivativeOrder or 0) >= 1
        self.folder = extract(str(fmu_path))
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.folder,
                             modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(tolerance=tolerance, startTime=0.0)
        self.fmu.enterInitializationMode()
        for variable, value in start_values.items():
            self.fmu.setReal([self.vr[variable]], [float(value)])
        self.fmu.exitInitializationMode()

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.folder, ignore_errors=True)


def cosimulate(units=None, connections=None, h=1e-3, t_end=2.0, extrapolate=True,
               recorded=None, tolerance=1e-8):
    """Runs the coupled system; returns {"time": ..., "unit.variable": ...} at every
    communication point for the `recorded` outputs."""
    units = UNITS if units is None else units
    connections = CONNECTIONS if connections is None else connections
    recorded = RECORDED if recorded is None else recorded
    live = {name: Unit(name, path, start, tolerance) for name, (path, start) in units.items()}

    def split(qualified):
        unit, variable = qualified.split(".", 1)
        return live[unit], live[unit].vr[variable]

    links = [(*split(a), *split(b)) for a, b in connections]
    watched = [split(q) for q in recorded]

    def transfer():
        for _ in range(len(live)):
            for source, out_ref, target, in_ref in links:
                (value,) = source.fmu.getReal([out_ref])
                target.fmu.setReal([in_ref], [value])
                if extrapolate and source.has_output_rates and target.can_ramp:
                    (rate,) = source.fmu.getRealOutputDerivatives([out_ref], [1])
                    target.fmu.setRealInputDerivatives([in_ref], [1], [rate])

    steps = int(round(t_end / h))
    result = {"time": h * np.arange(steps + 1)}
    result.update({q: np.empty(steps + 1) for q in recorded})

    def record(k):
        for q, (unit, ref) in zip(recorded, watched):
            result[q][k] = unit.fmu.getReal([ref])[0]

    try:
        transfer()
        record(0)
        for k in range(steps):
            for unit in live.values():
                unit.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            transfer()
            record(k + 1)
    finally:
        for unit in live.values():
            unit.free()
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--h", type=float, default=1e-3, help="communication step [s]")
    parser.add_argument("--t-end", type=float, default=2.0)
    parser.add_argument("--no-extrapolate", action="store_true")
    args = parser.parse_args()
    result = cosimulate(h=args.h, t_end=args.t_end, extrapolate=not args.no_extrapolate)
    for q in RECORDED:
        signal = result[q]
        print(f"{q:10s} at {args.t_end:g} s: {signal[-1]: .4e}, peak |.| {np.abs(signal).max():.4e}")


if __name__ == "__main__":
    main()
