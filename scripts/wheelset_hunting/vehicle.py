"""The whole vehicle, stated once: a carbody (`CarBody.fmu`) on two bogies (`front` at +L,
`rear` at -L), each a `BogieFrame.fmu` (`front_frame`, `rear_frame`) with two
`WheelsetHunting.fmu` (`front_lead` at +a of its frame, `front_trail` at -a; `rear_lead`,
`rear_trail`): seven FMUs and their 40 connections, an `.ssp` of them, and the masters that
run it (libcosim and fmpy's simulate_ssp through `bogie_ssp`'s runners).

Per bogie, the connections of `topology` (the frame motion at each wheelset to it, the
wheelset's reactions to the frame), and between frame and carbody only motions (the coupling
of `CarBody`'s documentation): the frame's own `y, yd, psi, psid` to the carbody's
`<bogie>_frame_*`, the carbody's pivot motion `<bogie>_pivot_*` to the frame's `carbody_*`.
Both sides compute the same secondary spring and damper from both motions (the FMUs' default
`ky2, cy2, kx2, cx2, b2` are the same). The frame's reactions depend directly on the pivot
motion, the carbody's outputs are states only: no algebraic loop.

The track: straight here (every `track_*` input at its start value 0); a master that runs the
vehicle over an alignment feeds the rear bogie's wheelsets the front's track delayed by
2L/v and each trailing wheelset its leading one's delayed by 2a/v.
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting import bogie_cosim, bogie_ssp, topology
from wheelset_hunting.coupling import BOGIE_SPEED
from wheelset_hunting.fmu import model_description
from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.paths import CARBODY_FMU, FRAME_FMU, OUT, WHEELSET_FMU
from wheelset_hunting.units import Unit

BOGIES = {"front": 1.0, "rear": -1.0}
"""The bogies and the sign of their pivot's place +/-L along the carbody."""
AXLES = {"lead": "front", "trail": "rear"}
"""A bogie's wheelsets, by the side of its frame they sit on (`topology.SIDES`)."""
CARBODY = "carbody"
SECONDARY = ("ky2", "cy2", "kx2", "cx2", "b2")
"""The secondary suspension's parameters that the frames and the carbody both compute with:
the carbody is given its frames' (front and rear alike), so that both sides of each spring
and damper are the same numbers."""
DEFAULT_SSP = OUT / "vehicle" / "vehicle.ssp"
SIGNALS = {f"{b}_{w}.y": (f"{b}_{w}", "y") for b in BOGIES for w in AXLES}
SIGNALS.update({f"{b}_frame.y": (f"{b}_frame", "y") for b in BOGIES})
SIGNALS.update({f"carbody.{s}": (CARBODY, s) for s in ("y", "psi", "phi")})
"""What the masters record of a run: each wheelset's and frame's y, the carbody's y, psi and
phi."""


def wheelset(bogie: str, axle: str) -> str:
    return f"{bogie}_{axle}"


def frame(bogie: str) -> str:
    return f"{bogie}_frame"


def connections() -> list[topology.Connection]:
    """The 40 connections: per bogie the 12 of `topology` between its frame and wheelsets,
    the frame's motion to the carbody and the carbody's pivot motion to the frame."""
    links = []
    for b in BOGIES:
        rename = {topology.FRAME: frame(b), **{side: wheelset(b, axle)
                                               for axle, side in AXLES.items()}}
        links += [topology.Connection(rename[c.source], c.output, rename[c.target], c.input)
                  for c in topology.connections()]
        links += [topology.Connection(frame(b), m, CARBODY, f"{b}_frame_{m}")
                  for m in topology.FRAME_STATES]
        links += [topology.Connection(CARBODY, f"{b}_pivot_{m}", frame(b), f"carbody_{m}")
                  for m in topology.MOTION]
    return links


def fmu_files(wheelset_fmu=WHEELSET_FMU, frame_fmu=FRAME_FMU, carbody_fmu=CARBODY_FMU) -> dict:
    """The FMU of each of the seven components."""
    files = {wheelset(b, w): wheelset_fmu for b in BOGIES for w in AXLES}
    files.update({frame(b): frame_fmu for b in BOGIES})
    files[CARBODY] = carbody_fmu
    return files


def parameter_sets(v=BOGIE_SPEED, y0=PAPER_Y0, wheelsets=None, frames=None, carbody=None,
                   frame_fmu=FRAME_FMU) -> dict[str, dict]:
    """{component: {name: value}}: every wheelset at speed v (an input, held), the front
    bogie's leading wheelset started at y0 and the others centred, the frames' parameters
    (the frame FMU's start values with `frames` over them), the carbody's `carbody` over its
    defaults with the frames' secondary suspension."""
    common = dict(wheelsets or {}, v=v)
    sets = {wheelset(b, w): dict(common, y0=y0 if (b, w) == ("front", "lead") else 0.0)
            for b in BOGIES for w in AXLES}
    frame_values = bogie_cosim.frame_parameters(frames, frame_fmu)
    sets.update({frame(b): dict(frame_values) for b in BOGIES})
    sets[CARBODY] = {**{k: frame_values[k] for k in SECONDARY}, **(carbody or {})}
    return sets


def units(**values) -> dict[str, Unit]:
    """The seven units of the Python masters (`coupling`, `adaptive`, `ecos`)."""
    sets = parameter_sets(**values)
    return {name: Unit(fmu, sets[name]) for name, fmu in fmu_files().items()}


def ssp_system(sets, integers=None) -> bogie_ssp.SspSystem:
    """The vehicle as an SSD states it: each component with the connectors its connections
    and the recorded signals use."""
    connectors: dict[str, dict[str, str]] = {name: {} for name in fmu_files()}
    for c in connections():
        connectors[c.source][c.output] = "output"
        connectors[c.target][c.input] = "input"
    for comp, var in SIGNALS.values():
        connectors[comp].setdefault(var, "output")
    sources = {wheelset(b, w): "resources/WheelsetHunting.fmu" for b in BOGIES for w in AXLES}
    sources.update({frame(b): "resources/BogieFrame.fmu" for b in BOGIES})
    sources[CARBODY] = "resources/CarBody.fmu"
    components = {name: (sources[name], list(connectors[name].items())) for name in sources}
    return bogie_ssp.SspSystem(
        "Vehicle", "A carbody on two bogies of two wheelsets each: seven FMUs", components,
        connections(), sets, integers or {})


def write_ssp(path=DEFAULT_SSP, step=1e-3, t_end=2.0, ssv="inline", **values) -> Path:
    """Writes the vehicle's .ssp and checks it against its FMUs (`bogie_ssp.check_ssp`: every
    connector, connection and bound value, each FMU instantiated with its values); returns
    its path. A check that fails removes the file."""
    files = fmu_files()
    for name, fmu in files.items():
        bogie_ssp.checked.description(fmu, name, master=bogie_ssp.MASTERS)
    sets = parameter_sets(**values)
    integers = bogie_ssp.integer_variables(
        {name: {v.name: v for v in model_description(fmu).modelVariables}
         for name, fmu in files.items()})
    ssd, ssv_files = bogie_ssp.ssd_bytes(ssp_system(sets, integers), step, t_end, ssv)
    archived = {"resources/WheelsetHunting.fmu": WHEELSET_FMU,
                "resources/BogieFrame.fmu": FRAME_FMU, "resources/CarBody.fmu": CARBODY_FMU}
    path = bogie_ssp.write_archive(path, ssd, ssv_files, archived)
    try:
        bogie_ssp.check_ssp(path, t_end, step)
    except Exception:
        path.unlink(missing_ok=True)
        raise
    return path


# ---------------------------------------------------------------------------------------------
# Against the vehicle as one unit


MASTERS = ("libcosim", "fmpy simulate_ssp", "Ecos")
"""The fixed-step masters of the seven FMUs; with them the error-controlled one (`adaptive`)."""
REFERENCE_STEP = 1e-4
REFERENCE_TOLERANCE = 1e-10
FMU_TOLERANCE = 1e-8


def monolithic_name(key: str) -> str:
    """The VehicleHunting variable of a signal of `SIGNALS`: `front_lead.y` is `front.lead.y`,
    `front_frame.y` is `front.frame.y`, `carbody.y` itself."""
    component, variable = key.split(".", 1)
    return f"{component.replace('_', '.')}.{variable}"


def monolithic_values(v=BOGIE_SPEED, y0=PAPER_Y0) -> dict[str, float]:
    """The start values of VehicleHunting.fmu for the case of `parameter_sets`: its speed and
    each wheelset's start (its own parameters are the defaults the seven FMUs also have)."""
    values = {"v": v}
    values.update({f"{b}.{w}.y0": (y0 if (b, w) == ("front", "lead") else 0.0)
                   for b in BOGIES for w in AXLES})
    return values


def reference(t_end=2.0, v=BOGIE_SPEED, y0=PAPER_Y0, dt=REFERENCE_STEP, fmu=None):
    """VehicleHunting.fmu run by fmpy every dt at the tolerance 1e-10: {time, key of
    `SIGNALS`: ...}."""
    import fmpy
    import numpy as np

    from wheelset_hunting.paths import VEHICLE_FMU

    fmu = VEHICLE_FMU if fmu is None else fmu
    names = {key: monolithic_name(key) for key in SIGNALS}
    run = fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=t_end, step_size=dt,
                            output_interval=dt, relative_tolerance=REFERENCE_TOLERANCE,
                            start_values=monolithic_values(v, y0), output=list(names.values()))
    out = {key: np.asarray(run[name], dtype=float) for key, name in names.items()}
    out["time"] = np.asarray(run["time"], dtype=float)
    return out


def scales() -> dict[str, float]:
    """Each signal's weight in the error: 1 for a displacement, the pivot's lever L (the
    carbody's default) for its yaw and its height h2 for its roll, so each is a length."""
    from wheelset_hunting.fmu import physical_parameters

    carbody = physical_parameters(CARBODY_FMU)
    return {key: carbody["L"] if key == "carbody.psi" else carbody["h2"] if key == "carbody.phi"
            else 1.0 for key in SIGNALS}


def run_master(master: str, h: float, t_end: float, folder, v=BOGIE_SPEED, y0=PAPER_Y0):
    """One fixed-step master's run of the seven FMUs at step h: {time, key: ...}."""
    from wheelset_hunting import ecos

    if master == "Ecos":
        return ecos.simulate(ecos.separate_files(fmu_files(), folder), connections(),
                             parameter_sets(v=v, y0=y0), SIGNALS, t_end, h)
    path = write_ssp(Path(folder) / "vehicle.ssp", step=h, t_end=t_end, v=v, y0=y0)
    if master == "libcosim":
        return bogie_ssp.run_libcosim(path, t_end, h, signals=SIGNALS)
    return bogie_ssp.run_fmpy_ssp(path, t_end, h, signals=SIGNALS)


def run_adaptive(tol: float, t_end: float, v=BOGIE_SPEED, y0=PAPER_Y0):
    """The error-controlled master (`adaptive`) on the seven FMUs: ({time, key of `SIGNALS`:
    ...} at its accepted points, its `adaptive.Result`)."""
    from wheelset_hunting import adaptive

    recorded = [f"{c}.{var}" for c, var in SIGNALS.values()]
    result = adaptive.cosimulate(units(v=v, y0=y0), connections(), tol=tol, t_end=t_end,
                                 recorded=recorded, tolerance=FMU_TOLERANCE)
    signals = {"time": result.signals["time"],
               **{key: result.signals[f"{c}.{var}"] for key, (c, var) in SIGNALS.items()}}
    return signals, result


def measure(t_end=2.0, steps=(1e-3, 5e-4, 2e-4, 1e-4), tolerances=(1e-3, 1e-4, 1e-5),
            v=BOGIE_SPEED, y0=PAPER_Y0, masters=MASTERS, progress=None):
    """Every master against VehicleHunting.fmu: the error (`master_table.spline_error` over
    `scales`), the communication steps and the wall time of each run, as
    `master_table.Measurement`s."""
    from wheelset_hunting import master_table

    ref = reference(t_end, v, y0)
    weights = scales()

    def error(signals):
        return master_table.spline_error(signals, ref, weights)

    results = []
    for h in steps:
        bogie_ssp.whole_steps(t_end, h)
        for master in masters:
            results.append(master_table.timed_fixed_step(
                master, h, t_end, lambda folder: run_master(master, h, t_end, folder, v, y0),
                error))
            if progress:
                progress(results[-1])
    for tol in tolerances:
        results.append(master_table.timed_adaptive(
            tol, lambda: run_adaptive(tol, t_end, v, y0), error))
        if progress:
            progress(results[-1])
    return results
