"""A bogie co-simulated with fmpy: two instances of the wheelset FMU (front at +a, rear at -a)
and one of the bogie-frame FMU (build/BogieFrame.fmu, src/model/frame.rs), coupled by a master
loop of our own, against the monolithic Rust reference (`target/release/bogie-reference`,
`src/model/bogie.rs`). This is the script to copy for coupling the wheelset FMU to your own
frame or carbody FMU: `Slave` drives any FMU of this kind, `cosimulate` is the master.

Connections: each wheelset's outputs `frame_force_y`, `frame_moment_z` go to the frame's
inputs `<side>_force_y`, `<side>_moment_z`; the frame's outputs `<side>_y, _yd, _psi, _psid`
(its motion at the wheelset, `y_f +/- a*psi_f`, ...) go to that wheelset's `frame_y, _yd,
_psi, _psid`. The reactions depend directly on the frame motion (the primary springs and
dampers act on the motion relative to the frame); the frame's outputs are states only, so the
loop has no algebraic loop.

Masters (communication step h):
- jacobi: all three advance from t_n with each other's values at t_n, held over the step;
  the new frame motion is sent before the reactions are read, so those are consistent.
- jacobi-outputs-first: Jacobi in libcosim's order: all outputs are read right after the
  steps, before any input is set, so the reactions sent carry the old frame motion.
- jacobi-extrapolated: Jacobi with first-order extrapolation of every input over the step:
  the wheelsets get the frame motion's rates (fmi2SetRealInputDerivatives), the frame gets the
  reactions ramped with their rates (fmi2GetRealOutputDerivatives).
- gauss-seidel: the frame advances first with the reactions at t_n; the wheelsets then advance
  with the frame motion ramped linearly from t_n to t_n+1 (fmi2SetRealInputDerivatives; the
  FMU declares canInterpolateInputs), so they see the frame's new motion.

    .venv/bin/python scripts/bogie_cosim.py          # the error table for h = 1e-4 .. 1e-2

Coupling error: the largest difference over time of front.y, rear.y, frame.y and a*frame.psi
from the reference, over the largest absolute value of the reference signal (each signal its
own scale), at the communication points.
"""

import argparse
import subprocess
from itertools import takewhile
from pathlib import Path

import numpy as np

from couple_fmus import Unit

REPO = Path(__file__).resolve().parents[1]
REFERENCE_BINARY = REPO / "target" / "release" / "bogie-reference"

# The frame of src/model/bogie.rs (FrameParams::default(), assumptions, see the README); passed
# explicitly to the reference so that both sides use these numbers.
FRAME = {"mass": 2600.0, "yaw_inertia": 1400.0, "a": 1.25, "ky2": 1.5e5, "cy2": 2.0e4,
         "kx2": 1.5e5, "cx2": 0.0, "b2": 1.0}
FRAME_FMU = REPO / "build" / "BogieFrame.fmu"
WHEELSET_INPUTS = ["frame_y", "frame_yd", "frame_psi", "frame_psid"]
REACTIONS = ["frame_force_y", "frame_moment_z"]
# The frame FMU's names: inputs <side>_force_y, <side>_moment_z, outputs <side>_y, ... .
REACTIONS_AT_FRAME = ["force_y", "moment_z"]
MOTION = ["y", "yd", "psi", "psid"]


class Slave(Unit):
    """One instance of an FMU of this workspace through fmpy's FMU2Slave (couple_fmus.Unit),
    initialised with `start_values` (parameters and inputs, by name), with the calls the
    masters below make by variable name."""

    def __init__(self, fmu_path, name, start_values, tolerance=1e-10):
        super().__init__(name, fmu_path, start_values, tolerance)

    def get(self, names):
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def set(self, names, values, rates=None):
        """Sets inputs, and with `rates` their slopes over the next step."""
        refs = [self.vr[n] for n in names]
        self.fmu.setReal(refs, list(map(float, values)))
        if rates is not None:
            self.fmu.setRealInputDerivatives(refs, [1] * len(refs), list(map(float, rates)))

    def output_rates(self, names):
        return np.array(self.fmu.getRealOutputDerivatives([self.vr[n] for n in names],
                                                            [1] * len(names)))

    def step(self, t, h):
        # fmpy raises an FMICallException on any status but fmi2OK/fmi2Warning.
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)



class WheelsetSlave(Slave):
    """One instance of the wheelset FMU."""

    def set_frame(self, motion, rates=None):
        self.set(WHEELSET_INPUTS, motion, rates)

    def set_track(self, value, rate):
        """track_y, track_yd at the start of the step and their slopes over it."""
        self.set(["track_y", "track_yd"], value, rate)

    def reactions(self):
        return self.get(REACTIONS)

    def reaction_rates(self):
        return self.output_rates(REACTIONS)


class FrameSlave(Slave):
    """The bogie-frame FMU: the reactions of the wheelset at `side` ("front", "rear") in,
    the frame motion there out."""

    def set_reactions(self, side, reaction, rates=None):
        self.set([f"{side}_{r}" for r in REACTIONS_AT_FRAME], reaction, rates)

    def motion(self, side):
        return self.get([f"{side}_{m}" for m in MOTION])

    def motion_rates(self, side):
        return self.output_rates([f"{side}_{m}" for m in MOTION])


def track_at(track, t):
    """(track_y, track_yd) of a (time, y, yd) sampled track at t, as the Rust reference
    reads it: linear interpolation, zero before the first sample, held after the last."""
    time, y, yd = track
    if t < time[0]:
        return np.zeros(2)
    return np.array([np.interp(t, time, y), np.interp(t, time, yd)])


def cosimulate(fmu_path, method, h, t_end, v=83.33, front_y0=0.005, rear_y0=0.0,
               wheelset=None, frame=None, track=None, frame_fmu=FRAME_FMU, tolerance=1e-10):
    """Runs the co-simulated bogie (two wheelset FMUs, one frame FMU); returns {time,
    front.y, rear.y, frame.y, frame.psi} at the communication points. `track` = (time,
    track_y, track_yd) under the front wheelset; the rear one meets it 2a/v later. The track
    is known in advance, so each step gets its exact chord as a ramp."""
    frame_params = dict(FRAME, **(frame or {}))
    common = dict(wheelset or {}, v=v)
    front = WheelsetSlave(fmu_path, "front", dict(common, y0=front_y0), tolerance)
    rear = WheelsetSlave(fmu_path, "rear", dict(common, y0=rear_y0), tolerance)
    body = FrameSlave(str(frame_fmu), "frame", frame_params, tolerance)
    wheelsets = {"front": front, "rear": rear}
    steps = int(round(t_end / h))
    out = {k: np.empty(steps + 1) for k in ("time", "front.y", "rear.y", "frame.y", "frame.psi")}

    def record(k, t):
        out["time"][k] = t
        out["front.y"][k] = front.get(["y"])[0]
        out["rear.y"][k] = rear.get(["y"])[0]
        out["frame.y"][k], out["frame.psi"][k] = body.get(["y", "psi"])

    def send_motion():
        for side, ws in wheelsets.items():
            ws.set_frame(body.motion(side))

    def send_reactions(rates=None):
        for side, ws in wheelsets.items():
            body.set_reactions(side, ws.reactions(), None if rates is None else rates[side])

    try:
        send_motion()
        send_reactions()
        record(0, 0.0)
        for k in range(steps):
            t = k * h
            if track is not None:
                for ws, delay in ((front, 0.0), (rear, 2 * frame_params["a"] / v)):
                    now, then = track_at(track, t - delay), track_at(track, t + h - delay)
                    ws.set_track(now, (then - now) / h)
            if method == "jacobi":
                # The frame holds the reactions at t_n, consistent with the frame motion at
                # t_n that the wheelsets hold.
                for unit in (front, rear, body):
                    unit.step(t, h)
                send_motion()
                send_reactions()
            elif method == "jacobi-outputs-first":
                # libcosim's order: every output is read right after the steps, before any
                # new input is set, so the reactions carry the frame motion of t_n.
                for unit in (front, rear, body):
                    unit.step(t, h)
                motion = {side: body.motion(side) for side in wheelsets}
                send_reactions()
                for side, ws in wheelsets.items():
                    ws.set_frame(motion[side])
            elif method == "jacobi-extrapolated":
                for side, ws in wheelsets.items():
                    ws.set_frame(body.motion(side), body.motion_rates(side))
                send_reactions({side: ws.reaction_rates() for side, ws in wheelsets.items()})
                for unit in (front, rear, body):
                    unit.step(t, h)
                send_motion()
                send_reactions()
            elif method == "gauss-seidel":
                # The frame first, with the reactions at t_n; the wheelsets then see its
                # motion ramped from t_n to t_n+1 (canInterpolateInputs).
                before = {side: body.motion(side) for side in wheelsets}
                body.step(t, h)
                for side, ws in wheelsets.items():
                    ws.set_frame(before[side], (body.motion(side) - before[side]) / h)
                    ws.step(t, h)  # ends the step with the inputs at the new motion
                send_reactions()
            else:
                raise ValueError(f"unknown method {method!r}")
            record(k + 1, (k + 1) * h)
    finally:
        for unit in (front, rear, body):
            unit.free()
    return out


def reference(t_end, dt, v=83.33, front_y0=0.005, rear_y0=0.0, wheelset=None, frame=None,
              track_csv=None):
    """The monolithic bogie from the Rust binary, sampled every dt."""
    frame_params = dict(FRAME, **(frame or {}))
    args = [str(REFERENCE_BINARY), f"t_end={t_end}", f"dt={dt}", f"v={v}",
            f"front_y0={front_y0}", f"rear_y0={rear_y0}"]
    if track_csv is not None:
        args.append(f"track={track_csv}")
    args += [f"frame.{k}={val}" for k, val in frame_params.items()]
    args += [f"{k}={val}" for k, val in (wheelset or {}).items()]
    text = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    data = np.genfromtxt(text.splitlines(), delimiter=",", names=True, deletechars="")
    return {name: data[name] for name in data.dtype.names}


def coupling_error(cosim, ref, a=FRAME["a"]):
    """Largest normalised deviation of the co-simulation from the reference (see the header)."""
    dt_ref = ref["time"][1] - ref["time"][0]
    idx = np.rint(cosim["time"] / dt_ref).astype(int)
    assert np.allclose(ref["time"][idx], cosim["time"], atol=1e-9), "reference not aligned"
    worst = 0.0
    for name, scale in (("front.y", 1), ("rear.y", 1), ("frame.y", 1), ("frame.psi", a)):
        r = scale * ref[name][idx]
        c = scale * cosim[name]
        worst = max(worst, np.abs(c - r).max() / np.abs(r).max())
    return worst


METHODS = ("jacobi", "jacobi-outputs-first", "jacobi-extrapolated", "gauss-seidel")
STEPS = [1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", default=str(REPO / "build" / "WheelsetHunting.fmu"))
    parser.add_argument("--frame-fmu", default=str(FRAME_FMU))
    parser.add_argument("--v", type=float, default=30.0,
                        help="m/s; the default frame has no yaw damper: linear critical speed 31.5 m/s")
    parser.add_argument("--t-end", type=float, default=2.0)
    args = parser.parse_args()
    ref = reference(args.t_end, 1e-4, v=args.v)
    print(f"v = {args.v} m/s, {args.t_end} s, paper's displacement-dependent dampers, "
          "front y0 = 5 mm")
    print("| h [s] | " + " | ".join(METHODS) + " |")
    print("|---" * (len(METHODS) + 1) + "|")
    table = {method: [] for method in METHODS}
    for h in STEPS:
        for method in METHODS:
            try:
                run = cosimulate(args.fmu, method, h, args.t_end, v=args.v,
                                 frame_fmu=args.frame_fmu)
                error = coupling_error(run, ref)
            except Exception as failure:  # noqa: BLE001 - a diverging master is a result too
                error = float("inf")
                print(f"  {method} at h = {h}: {failure}")
            table[method].append(error)
        print(f"| {h:g} | " + " | ".join(f"{table[m][-1]:.2e}" for m in METHODS) + " |")
    for method in METHODS:
        # The largest step such that it and every smaller tested step stay under 1%.
        under = [h for h, _ in zip(STEPS, takewhile(lambda e: e < 0.01, table[method]))]
        print(f"largest tested step with error < 1%, {method}: {under[-1] if under else 'none'}")

if __name__ == "__main__":
    main()
