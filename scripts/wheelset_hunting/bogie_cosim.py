"""A bogie co-simulated with fmpy: two instances of the wheelset FMU (front at +a, rear at -a)
and one of the bogie-frame FMU (build/BogieFrame.fmu, src/model/frame.rs), coupled by a master
loop of our own, against the monolithic Rust reference (`target/release/bogie-reference`,
`src/model/bogie.rs`). The connections are those of `topology`; every FMU instance is a
`fmu.Fmu`.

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

Coupling error: the largest difference over time of front.y, rear.y, frame.y and a*frame.psi
from the reference, over the largest absolute value of the reference signal (each signal its
own scale), at the communication points.
"""

from __future__ import annotations

import subprocess

import numpy as np

from wheelset_hunting import topology, units as checked
from wheelset_hunting.coupling import communication_points
from wheelset_hunting.errors import UsageError
from wheelset_hunting.fmu import Fmu, physical_parameters
from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.paths import FRAME_FMU, REFERENCE_BINARY


def frame_parameters(frame=None, frame_fmu=FRAME_FMU) -> dict[str, float]:
    """The frame's parameters: the frame FMU's start values (its defaults, the assumed frame
    of the README, FrameParams::default() in src/model/frame.rs) with `frame` over them.
    Passed explicitly to the reference so that both sides use the same numbers."""
    return {**physical_parameters(frame_fmu), **(frame or {})}


class Wheelset:
    """A wheelset FMU instance, by what the bogie connects."""

    def __init__(self, fmu: Fmu):
        self.fmu = fmu

    def set_frame(self, motion, rates=None):
        self.fmu.set(topology.wheelset_inputs(), motion, rates)

    def set_track(self, value, rate):
        """track_y, track_yd at the start of the step and their slopes over it."""
        self.fmu.set(["track_y", "track_yd"], value, rate)

    def reactions(self):
        return self.fmu.get(topology.wheelset_reactions())

    def reaction_rates(self):
        return self.fmu.output_rates(topology.wheelset_reactions())


class Frame:
    """The bogie-frame FMU instance: the reactions of the wheelset at `side` in, the frame
    motion there out."""

    def __init__(self, fmu: Fmu):
        self.fmu = fmu

    def set_reactions(self, side, reaction, rates=None):
        self.fmu.set(topology.frame_reactions_at(side), reaction, rates)

    def motion(self, side):
        return self.fmu.get(topology.frame_motion_at(side))

    def motion_rates(self, side):
        return self.fmu.output_rates(topology.frame_motion_at(side))


def track_at(track, t):
    """(track_y, track_yd) of a (time, y, yd) sampled track at t, as the Rust reference
    reads it: linear interpolation, zero before the first sample, held after the last."""
    time, y, yd = track
    if t < time[0]:
        return np.zeros(2)
    return np.array([np.interp(t, time, y), np.interp(t, time, yd)])


def units(fmu_path, *, v, front_y0=PAPER_Y0, rear_y0=0.0, wheelset=None, frame=None,
          frame_fmu=FRAME_FMU) -> dict[str, checked.Unit]:
    """The three units of the bogie with their start values."""
    checked.description(frame_fmu, topology.FRAME)  # before its start values are read
    common = dict(wheelset or {}, v=v)
    y0 = {"front": front_y0, "rear": rear_y0}
    bogie = {side: checked.Unit(fmu_path, dict(common, y0=y0[side])) for side in topology.SIDES}
    bogie[topology.FRAME] = checked.Unit(frame_fmu, frame_parameters(frame, frame_fmu))
    return bogie


def check(fmu_path, *, frame_fmu=FRAME_FMU, tolerance=1e-10, **values):
    """Before anything else runs (the reference, a table of masters): the FMUs, names and
    values of the bogie checked, and each value set on an instance of its FMU. UsageError or
    FmuRefused (the FMU's own reason) if one does not fit."""
    checked.probe(units(fmu_path, frame_fmu=frame_fmu, **values), topology.connections(),
                  tolerance=tolerance)


def cosimulate(fmu_path, method, h, t_end, *, v, front_y0=PAPER_Y0, rear_y0=0.0,
               wheelset=None, frame=None, track=None, frame_fmu=FRAME_FMU, tolerance=1e-10):
    """Runs the co-simulated bogie (two wheelset FMUs, one frame FMU) at speed v; returns
    {time, front.y, rear.y, frame.y, frame.psi} at the communication points
    (`coupling.communication_points`). `track` = (time, track_y, track_yd) under the front
    wheelset; the rear one meets it 2a/v later. The track is known in advance, so each step
    gets its exact chord as a ramp."""
    if method not in METHODS:
        raise UsageError(f"unknown method {method!r} (methods: {', '.join(METHODS)})")
    times = communication_points(h, t_end)
    bogie = units(fmu_path, v=v, front_y0=front_y0, rear_y0=rear_y0, wheelset=wheelset,
                  frame=frame, frame_fmu=frame_fmu)
    checked.check(bogie, topology.connections())
    a = bogie[topology.FRAME].start_values["a"]
    with checked.instances(bogie, tolerance) as live:
        return _master(method, times, v, track, a, *live.values())


def _master(method, times, v, track, a, front_fmu, rear_fmu, frame_fmu):
    front, rear, body = Wheelset(front_fmu), Wheelset(rear_fmu), Frame(frame_fmu)
    wheelsets = {"front": front, "rear": rear}
    units = (front_fmu, rear_fmu, frame_fmu)
    out = {k: np.empty(len(times)) for k in ("time", "front.y", "rear.y", "frame.y", "frame.psi")}

    def record(k, t):
        out["time"][k] = t
        out["front.y"][k] = front_fmu.get(["y"])[0]
        out["rear.y"][k] = rear_fmu.get(["y"])[0]
        out["frame.y"][k], out["frame.psi"][k] = frame_fmu.get(["y", "psi"])

    def send_motion():
        for side, ws in wheelsets.items():
            ws.set_frame(body.motion(side))

    def send_reactions(rates=None):
        for side, ws in wheelsets.items():
            body.set_reactions(side, ws.reactions(), None if rates is None else rates[side])

    send_motion()
    send_reactions()
    record(0, 0.0)
    for k, (t, h) in enumerate(zip(times[:-1], np.diff(times))):
        if track is not None:
            for ws, delay in ((front, 0.0), (rear, 2 * a / v)):
                now, then = track_at(track, t - delay), track_at(track, t + h - delay)
                ws.set_track(now, (then - now) / h)
        if method == "jacobi":
            # The frame holds the reactions at t_n, consistent with the frame motion at
            # t_n that the wheelsets hold.
            for unit in units:
                unit.step(t, h)
            send_motion()
            send_reactions()
        elif method == "jacobi-outputs-first":
            # libcosim's order: every output is read right after the steps, before any
            # new input is set, so the reactions carry the frame motion of t_n.
            for unit in units:
                unit.step(t, h)
            motion = {side: body.motion(side) for side in wheelsets}
            send_reactions()
            for side, ws in wheelsets.items():
                ws.set_frame(motion[side])
        elif method == "jacobi-extrapolated":
            for side, ws in wheelsets.items():
                ws.set_frame(body.motion(side), body.motion_rates(side))
            send_reactions({side: ws.reaction_rates() for side, ws in wheelsets.items()})
            for unit in units:
                unit.step(t, h)
            send_motion()
            send_reactions()
        elif method == "gauss-seidel":
            # The frame first, with the reactions at t_n; the wheelsets then see its
            # motion ramped from t_n to t_n+1 (canInterpolateInputs).
            before = {side: body.motion(side) for side in wheelsets}
            frame_fmu.step(t, h)
            for side, ws in wheelsets.items():
                ws.set_frame(before[side], (body.motion(side) - before[side]) / h)
                ws.fmu.step(t, h)  # ends the step with the inputs at the new motion
            send_reactions()
        record(k + 1, times[k + 1])
    return out


def reference(t_end, dt, *, v, front_y0=PAPER_Y0, rear_y0=0.0, wheelset=None, frame=None,
              track_csv=None):
    """The monolithic bogie from the Rust binary at speed v, sampled every dt."""
    frame_params = frame_parameters(frame)
    args = [str(REFERENCE_BINARY), f"t_end={t_end}", f"dt={dt}", f"v={v}",
            f"front_y0={front_y0}", f"rear_y0={rear_y0}"]
    if track_csv is not None:
        args.append(f"track={track_csv}")
    args += [f"frame.{k}={val}" for k, val in frame_params.items()]
    args += [f"{k}={val}" for k, val in (wheelset or {}).items()]
    text = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    data = np.genfromtxt(text.splitlines(), delimiter=",", names=True, deletechars="")
    return {name: data[name] for name in data.dtype.names}


def coupling_error(cosim, ref, a=None):
    """Largest normalised deviation of the co-simulation from the reference (see the header);
    `a`: the semi-wheelbase that scales frame.psi (default: the frame FMU's)."""
    a = frame_parameters()["a"] if a is None else a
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
