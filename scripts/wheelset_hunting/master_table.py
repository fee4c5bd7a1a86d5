"""Every master of the bogie against the monolithic bogie: its coupling error, its number of
communication steps and its wall time, for the README's table (`scripts/compare_masters.py`).

The masters:
- libcosim and fmpy's `simulate_ssp`, running the `.ssp` of `bogie_ssp`;
- Ecos (`ecos`), from the same connections and values;
- fmpy masters of `bogie_cosim`: plain Jacobi (inputs held), extrapolated Jacobi (inputs
  ramped with the output derivatives) and Gauss-Seidel (the frame first, the wheelsets then
  with its motion ramped to its new values);
- the error-controlled master (`adaptive`) at several tolerances.

All FMUs run at their default tolerance 1e-8, the one libcosim runs them at. The
monolithic reference is either the Rust binary `target/release/bogie-reference` or the
monolithic FMU `build/BogieHunting.fmu` (run by fmpy at 1e-4 s), both at tolerance 1e-10,
with the frame FMU's parameters passed explicitly. The error is `bogie_cosim`'s measure:
the largest deviation of front.y, rear.y, frame.y and a*frame.psi at the communication
points, each over the peak of its reference signal; the reference is read at the
communication points through its cubic spline (at its samples: its own values), so that the
adaptive master's irregular points are measured the same way.
"""

from __future__ import annotations

import math
import tempfile
import time as clock
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wheelset_hunting import adaptive, bogie_cosim, bogie_ssp, coupling, ecos, topology
from wheelset_hunting.cli.common import checked_number
from wheelset_hunting.errors import UsageError
from wheelset_hunting.coupling import BOGIE_SPEED
from wheelset_hunting.laws import PAPER_Y0
from wheelset_hunting.paths import FRAME_FMU, MONOLITHIC_FMU, WHEELSET_FMU

REFERENCE_TOLERANCE = 1e-10
REFERENCE_STEP = 1e-4
FMU_TOLERANCE = 1e-8
TOLERANCES = (1e-3, 1e-4, 1e-5)
SIGNALS = ("front.y", "rear.y", "frame.y", "frame.psi")

FIXED_STEP_MASTERS = ("libcosim", "fmpy simulate_ssp", "Ecos", "Jacobi", "extrapolated Jacobi",
                      "Gauss-Seidel")
BOGIE_COSIM_METHODS = {"Jacobi": "jacobi", "extrapolated Jacobi": "jacobi-extrapolated",
                       "Gauss-Seidel": "gauss-seidel"}
ADAPTIVE = "adaptive"


# ---------------------------------------------------------------------------------------------
# The monolithic reference


def reference_source(choice: str = "auto") -> str:
    """"fmu" or "binary": `auto` takes the monolithic FMU once it is built, else the binary."""
    if choice == "auto":
        return "fmu" if MONOLITHIC_FMU.exists() else "binary"
    if choice not in ("fmu", "binary"):
        raise ValueError(f"reference must be auto, fmu or binary, not {choice!r}")
    return choice


def monolithic_start_values(description, v, front_y0, rear_y0, frame) -> dict[str, float]:
    """The start values of the monolithic FMU for the bogie case: each wheelset's speed and
    initial displacement and the frame's parameters, under the FMU's structured names
    (`front.y0`, `frame.mass`, ...; the speed as `v` if the FMU has one, else per wheelset).
    Raises KeyError naming any value the FMU has no variable for."""
    names = {variable.name for variable in description.modelVariables}
    values = {f"frame.{name}": value for name, value in frame.items()}
    values.update({"front.y0": front_y0, "rear.y0": rear_y0})
    if "v" in names:
        values["v"] = v
    else:
        values.update({f"{side}.v": v for side in topology.SIDES})
    missing = sorted(set(values) - names)
    if missing:
        raise KeyError(f"{MONOLITHIC_FMU.name} has no variable {', '.join(missing)}")
    return values


def reference(t_end=2.0, *, v=BOGIE_SPEED, front_y0=PAPER_Y0, rear_y0=0.0, source="auto",
              dt=REFERENCE_STEP) -> dict[str, np.ndarray]:
    """The monolithic bogie {time, front.y, rear.y, frame.y, frame.psi} every dt, from the
    binary or the monolithic FMU (`reference_source`)."""
    frame = bogie_cosim.frame_parameters()
    if reference_source(source) == "binary":
        run = bogie_cosim.reference(t_end, dt, v=v, front_y0=front_y0, rear_y0=rear_y0)
        return {name: run[name] for name in ("time", *SIGNALS)}
    import fmpy

    description = fmpy.read_model_description(str(MONOLITHIC_FMU), validate=False)
    values = monolithic_start_values(description, v, front_y0, rear_y0, frame)
    run = fmpy.simulate_fmu(str(MONOLITHIC_FMU), fmi_type="CoSimulation", stop_time=t_end,
                            step_size=dt, output_interval=dt,
                            relative_tolerance=REFERENCE_TOLERANCE, start_values=values,
                            output=list(SIGNALS))
    return {name: np.asarray(run[name], dtype=float) for name in ("time", *SIGNALS)}


def coupling_error(run, ref, a=None) -> float:
    """`bogie_cosim.coupling_error` at any communication points: the reference is read there
    through its cubic spline (each signal over its peak at those points, as there); points
    beyond the reference are an error."""
    a = bogie_cosim.frame_parameters()["a"] if a is None else a
    return spline_error(run, ref, {name: a if name == "frame.psi" else 1.0 for name in SIGNALS})


def spline_error(run, ref, scales: dict[str, float]) -> float:
    """The largest deviation of each signal of `scales` (times its scale: a length for an
    angle) at the run's communication points from the reference read there through its cubic
    spline, over the peak of the reference there; points beyond the reference are an error."""
    from scipy.interpolate import CubicSpline

    times = np.asarray(run["time"])
    if times.min() < ref["time"][0] - 1e-12 or times.max() > ref["time"][-1] + 1e-12:
        raise ValueError("the run reaches beyond the reference")
    worst = 0.0
    for name, scale in scales.items():
        exact = CubicSpline(ref["time"], scale * ref[name])(times)
        worst = max(worst, np.abs(scale * np.asarray(run[name]) - exact).max()
                    / np.abs(exact).max())
    return float(worst)


# ---------------------------------------------------------------------------------------------
# The masters


@dataclass
class Measurement:
    """One master at one step (fixed-step masters) or one tolerance (the adaptive master)."""

    master: str
    setting: float
    """The communication step [s], or TOL for the adaptive master."""
    error: float
    """inf: the run failed (diverged)."""
    steps: int
    wall_s: float
    rejected: int | None = None
    mean_step_s: float | None = None


def _fixed_step_run(master, h, t_end, v, front_y0, wheelset_fmu, frame_fmu, folder):
    if master in ("libcosim", "fmpy simulate_ssp"):
        path = bogie_ssp.write_ssp(Path(folder) / "bogie.ssp", wheelset_fmu, frame_fmu, v=v,
                                   front_y0=front_y0, step=h, t_end=t_end)
        if master == "libcosim":
            return bogie_ssp.run_libcosim(path, t_end, h)
        return bogie_ssp.run_fmpy_ssp(path, t_end, h)
    if master == "Ecos":
        models = ecos.separate_files(topology.fmu_files(wheelset_fmu, frame_fmu), folder)
        values = bogie_ssp.parameter_sets(v=v, front_y0=front_y0, frame_fmu=frame_fmu)
        return ecos.simulate(models, topology.connections(), values, bogie_ssp.SIGNALS, t_end, h)
    return bogie_cosim.cosimulate(str(wheelset_fmu), BOGIE_COSIM_METHODS[master], h, t_end, v=v,
                                  front_y0=front_y0, frame_fmu=frame_fmu,
                                  tolerance=FMU_TOLERANCE)


def timed_fixed_step(master, h, t_end, run, error) -> Measurement:
    """A fixed-step master's run, `run(folder)` in a temporary folder, timed (with its
    scoring) and scored by `error(result)`; a failing run, or an error that is not finite,
    counts as error inf: a diverging master is a result too."""
    with tempfile.TemporaryDirectory() as folder:
        started = clock.perf_counter()
        try:
            found = error(run(folder))
            if not math.isfinite(found):
                found = math.inf
        except Exception:  # noqa: BLE001
            found = math.inf
        wall = clock.perf_counter() - started
    return Measurement(master, h, found, int(round(t_end / h)), wall)


def timed_adaptive(tol, run, error) -> Measurement:
    """The adaptive master's run, `run()` -> (signals, `adaptive` result), timed and scored
    by `error(signals)`; a failing run counts as error inf."""
    started = clock.perf_counter()
    try:
        signals, result = run()
    except Exception:  # noqa: BLE001
        return Measurement(ADAPTIVE, tol, math.inf, 0, clock.perf_counter() - started)
    wall = clock.perf_counter() - started
    return Measurement(ADAPTIVE, tol, error(signals), result.steps, wall, result.rejected,
                       result.mean_step_s)


def measure_fixed_step(master, h, ref, *, t_end=2.0, v=BOGIE_SPEED, front_y0=PAPER_Y0,
                       wheelset_fmu=WHEELSET_FMU, frame_fmu=FRAME_FMU) -> Measurement:
    """One fixed-step master at step h against the reference."""
    return timed_fixed_step(
        master, h, t_end,
        lambda folder: _fixed_step_run(master, h, t_end, v, front_y0, wheelset_fmu, frame_fmu,
                                       folder),
        lambda run: coupling_error(run, ref))


def measure_adaptive(tol, ref, *, t_end=2.0, v=BOGIE_SPEED, front_y0=PAPER_Y0,
                     wheelset_fmu=WHEELSET_FMU, frame_fmu=FRAME_FMU) -> Measurement:
    """The adaptive master at tolerance tol against the reference."""
    units = coupling.bogie_units(wheelset_fmu, frame_fmu, v=v, front_y0=front_y0)
    def run():
        result = adaptive.cosimulate(units, tol=tol, t_end=t_end, tolerance=FMU_TOLERANCE)
        return result.signals, result

    return timed_adaptive(tol, run, lambda signals: coupling_error(signals, ref))


def check(t_end, v, front_y0, wheelset_fmu, frame_fmu, tolerances=()):
    """Before the reference and the masters run: a table of runs that each fail on the same
    bad input would only say "diverges" everywhere (the runs count a failure as a result)."""
    checked_number(t_end, "the end time", positive=True)
    for tol in tolerances:
        checked_number(tol, "a tolerance", positive=True)
    bogie_cosim.check(str(wheelset_fmu), v=v, front_y0=front_y0, frame_fmu=frame_fmu,
                      tolerance=FMU_TOLERANCE)


def measure(t_end=2.0, *, v=BOGIE_SPEED, front_y0=PAPER_Y0, steps=None, tolerances=TOLERANCES,
            masters=FIXED_STEP_MASTERS, source="auto", wheelset_fmu=WHEELSET_FMU,
            frame_fmu=FRAME_FMU, progress=None) -> tuple[str, list[Measurement]]:
    """Every master at every step of `steps` (default bogie_cosim.STEPS) and the adaptive
    master at every tolerance; returns the reference used and the measurements."""
    steps = bogie_cosim.STEPS if steps is None else steps
    check(t_end, v, front_y0, wheelset_fmu, frame_fmu, tolerances)
    for h in steps:
        checked_number(h, "a step", positive=True)
        if {"libcosim", "fmpy simulate_ssp"} & set(masters):
            bogie_ssp.whole_steps(t_end, h)
    unknown = sorted(set(masters) - set(FIXED_STEP_MASTERS))
    if unknown:
        raise UsageError(f"unknown masters {unknown} (masters: {', '.join(FIXED_STEP_MASTERS)})")
    source = reference_source(source)
    ref = reference(t_end, v=v, front_y0=front_y0, source=source)
    common = dict(t_end=t_end, v=v, front_y0=front_y0, wheelset_fmu=wheelset_fmu,
                  frame_fmu=frame_fmu)
    results = []
    for h in steps:
        for master in masters:
            results.append(measure_fixed_step(master, h, ref, **common))
            if progress:
                progress(results[-1])
    for tol in tolerances:
        results.append(measure_adaptive(tol, ref, **common))
        if progress:
            progress(results[-1])
    return source, results


def largest_step_under(measurements, master, limit=0.01) -> Measurement | None:
    """The measurement of `master` at the largest step (for the adaptive master: the largest
    tolerance) such that it and every smaller one stay under `limit`."""
    best = None
    for m in sorted((m for m in measurements if m.master == master), key=lambda m: m.setting):
        if not m.error < limit:
            break
        best = m
    return best


# ---------------------------------------------------------------------------------------------
# Past the linear critical speed


def peak(time, signal) -> float:
    """The largest |signal|, refined by the parabola through the largest sample and its two
    neighbours (sampled every millisecond, the crest of a 3 Hz cycle is otherwise low by up
    to 4e-5 of the amplitude)."""
    values = np.abs(np.asarray(signal))
    i = int(np.argmax(values))
    if 0 < i < len(values) - 1:
        a, b, c = np.polyfit(time[i - 1:i + 2] - time[i], values[i - 1:i + 2], 2)
        if a < 0:
            return float(max(values[i], c - b * b / (4 * a)))
    return float(values[i])


def amplitudes(run, since) -> dict[str, float]:
    """The peak |y| of each wheelset from time `since` on."""
    time = np.asarray(run["time"])
    late = time >= since
    return {name: peak(time[late], np.asarray(run[name])[late]) for name in ("front.y", "rear.y")}


def hunting_cycle(v=35.0, t_end=40.0, window=5.0, tol=1e-4, source="auto",
                  wheelset_fmu=WHEELSET_FMU, frame_fmu=FRAME_FMU) -> dict:
    """The adaptive master above the bogie's linear critical speed: the amplitude of the
    hunting cycle (the larger peak |y| of the two wheelsets, as `bogie_critical`) over the
    last `window` seconds of `t_end`, against the reference's; and each wheelset's."""
    check(t_end, v, PAPER_Y0, wheelset_fmu, frame_fmu, [tol])
    checked_number(window, "the window", positive=True)
    source = reference_source(source)
    ref = reference(t_end, v=v, source=source, dt=1e-3)
    units = coupling.bogie_units(wheelset_fmu, frame_fmu, v=v)
    result = adaptive.cosimulate(units, tol=tol, t_end=t_end, tolerance=FMU_TOLERANCE)
    since = t_end - window
    expected, got = amplitudes(ref, since), amplitudes(result.signals, since)
    cycle = {"v": v, "t_end": t_end, "window": window, "tol": tol, "reference": source,
             "reference_amplitude_m": max(expected.values()),
             "adaptive_amplitude_m": max(got.values())}
    cycle["relative_difference"] = (cycle["adaptive_amplitude_m"]
                                    / cycle["reference_amplitude_m"] - 1)
    for name in expected:
        cycle[f"relative_difference {name}"] = got[name] / expected[name] - 1
    return {**cycle, **result.summary()}


# ---------------------------------------------------------------------------------------------
# The tables


DIVERGED = 1.0
"""An error over 100% of the peak: the run diverged (or the FMU stopped it)."""


def _error_text(error):
    return "diverges" if not error < DIVERGED else f"{error:.1e}"


def markdown(measurements: list[Measurement]) -> str:
    """The fixed-step table (error and wall time per master and step), the adaptive table and
    the largest step of each master that keeps the error under 1%."""
    fixed = [m for m in measurements if m.master != ADAPTIVE]
    masters = list(dict.fromkeys(m.master for m in fixed))
    cells = {(m.master, m.setting): m for m in fixed}
    lines = ["| h [s] | steps | " + " | ".join(masters) + " |",
             "|---" * (len(masters) + 2) + "|"]
    for h in sorted({m.setting for m in fixed}):
        row = [cells.get((master, h)) for master in masters]
        steps = next(m.steps for m in row if m is not None)
        lines.append(f"| {h:g} | {steps} | " + " | ".join(
            "" if m is None else f"{_error_text(m.error)} ({m.wall_s:.1f} s)" for m in row)
            + " |")
    lines += ["", "| TOL | error | steps | rejected | mean step [ms] | wall [s] |",
              "|---|---|---|---|---|---|"]
    for m in sorted((m for m in measurements if m.master == ADAPTIVE), key=lambda m: -m.setting):
        mean = "" if m.mean_step_s is None else f"{1e3 * m.mean_step_s:.2f}"
        lines.append(f"| {m.setting:g} | {_error_text(m.error)} | {m.steps} | "
                     f"{'' if m.rejected is None else m.rejected} | {mean} | {m.wall_s:.1f} |")
    lines += ["", "| master | largest step with error < 1% | its error | steps | wall [s] |",
              "|---|---|---|---|---|"]
    for master in masters + ([ADAPTIVE] if any(m.master == ADAPTIVE for m in measurements)
                             else []):
        best = largest_step_under(measurements, master)
        if best is None:
            lines.append(f"| {master} | none tested | | | |")
        elif master == ADAPTIVE:
            lines.append(f"| {master} | TOL {best.setting:g}: mean {1e3 * best.mean_step_s:.2f}"
                         f" ms | {_error_text(best.error)} | {best.steps} | {best.wall_s:.1f} |")
        else:
            lines.append(f"| {master} | {best.setting:g} s | {_error_text(best.error)} | "
                         f"{best.steps} | {best.wall_s:.1f} |")
    return "\n".join(lines)
