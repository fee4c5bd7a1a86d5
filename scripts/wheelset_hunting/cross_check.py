"""The FMI cross-check layout ("compatibility information", github.com/modelica/fmi-cross-check)
for both FMUs, in both editions (FMI 2.0 and 3.0): the test FMUs with reference results and
inputs under `fmus/<2.0|3.0>/<cs|me>/<platform>/wheelset_hunting/<version>/<Model>/`, and the
results of the importers (fmpy, libcosim, Ecos; libcosim on FMI 2.0 only) under
`results/<2.0|3.0>/<cs|me>/<host>/<importer>/<version>/wheelset_hunting/<version>/<Model>/`,
each marked `passed` only where it meets the cross-check's rule
(fmpy.cross_check.validate_result).

The reference is fmpy's Co-Simulation run of the same edition at 1 ms steps (the FMU's own
integrator at tolerance 1e-8), sampled every 10 ms; the importers run at 10 ms communication
steps with the same inputs (the track alignment under the wheelset, a lateral force on the
frame).

Platforms ([`PLATFORMS`]): FMI 2.0's names linux64 and win64 (the aarch64-linux binary is in
the same .fmu, but the 2.0 layout has no name for it); for FMI 3.0 its platform tuples, the
names of the .fmu's `binaries/` folders: x86_64-linux, x86_64-windows, aarch64-linux.

`python -m fmpy.cross_check.validate_vendor_repo DIR` checks the folder, but fmpy 0.3.32's
validator (like the cross-check rules 4.1) knows FMI 1.0 and 2.0 only: it counts the 3.0 rows
and skips them. [`validate`] runs the same checks (`validate_test_fmu`,
`validate_cross_check_result`) on the 3.0 rows too.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from functools import cached_property
from importlib.metadata import version
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import (validate_cross_check_result, validate_repo,
                                                   validate_test_fmu)

from wheelset_hunting import ecos, track
from wheelset_hunting.errors import UsageError
from wheelset_hunting.fmu import start_values
from wheelset_hunting.paths import (CARBODY_FMU, FMI3_CARBODY_FMU, FMI3_FRAME_FMU,
                                    FMI3_VEHICLE_FMU, FMI3_WHEELSET_FMU, FRAME_FMU,
                                    VEHICLE_FMU, WHEELSET_FMU)

TOOL = "wheelset_hunting"
START, STOP, STEP, REFERENCE_STEP = 0.0, 10.0, 0.01, 0.001
TOLERANCE = 1e-8
NANOSECONDS = 1_000_000_000
PLATFORMS = {"2.0": ("linux64", "win64"),
             "3.0": ("x86_64-linux", "x86_64-windows", "aarch64-linux")}
"""The platforms of the test FMUs, in each FMI version's names (every one a binary in the
.fmu: `binaries/linux64`, ... for 2.0, the folder named by the platform itself for 3.0)."""
HOST = {"2.0": "linux64", "3.0": "x86_64-linux"}
"""The platform the importers run on, in each FMI version's names."""


@dataclass(frozen=True)
class TestModel:
    """A test FMU of the cross-check: its file, the inputs it is driven with, and the
    outputs compared."""

    fmu: Path
    outputs: tuple[str, ...]

    @property
    def name(self) -> str:
        return self.fmu.stem

    @property
    def fmi_version(self) -> str:
        return read_model_description(str(self.fmu)).fmiVersion

    def inputs(self) -> np.ndarray:
        """Time and input values at every 10 ms, as fmpy's `input=` takes them (a copy of
        the table, which is made once per model)."""
        return self._inputs.copy()

    @cached_property
    def _inputs(self) -> np.ndarray:
        t = np.arange(START, STOP + 0.5 * STEP, STEP)
        inputs = start_values(self.fmu, causalities=("input",))
        # Every input, at its start value unless driven (a master may treat a missing one as
        # zero: fmpy's Model Exchange does).
        columns = {name: np.full_like(t, value) for name, value in inputs.items()}
        if self.name == "WheelsetHunting":
            _, columns["track_y"], columns["track_yd"] = track.time_signal(inputs["v"], STOP, STEP)
        elif self.name == "VehicleHunting":
            # The track under the front bogie's leading wheelset (the others straight).
            _, columns["front.lead.track_y"], columns["front.lead.track_yd"] = \
                track.time_signal(inputs["v"], STOP, STEP)
        elif self.name == "CarBody":
            # The front frame swaying 2 mm near the carbody's lower sway mode (0.52 Hz).
            w = 2 * np.pi * 0.5
            columns["front_frame_y"] = 0.002 * np.sin(w * t)
            columns["front_frame_yd"] = 0.002 * w * np.cos(w * t)
        else:
            # A lateral push of the front wheelset near the frame's lateral mode (1.7 Hz).
            columns["front_force_y"] = 2000.0 * np.sin(2 * np.pi * 1.5 * t)
        dtype = [("time", float)] + [(name, float) for name in columns]
        return np.array(list(zip(t, *columns.values())), dtype=dtype)


def models(wheelset_fmu=WHEELSET_FMU, frame_fmu=FRAME_FMU, carbody_fmu=CARBODY_FMU,
           vehicle_fmu=VEHICLE_FMU) -> list[TestModel]:
    """The four test models of one edition (the FMI 2.0 one unless given other files): the
    wheelset, the frame, the carbody and the vehicle as one unit."""
    return [TestModel(Path(wheelset_fmu), ("y", "psi", "Y")),
            TestModel(Path(frame_fmu), ("y", "psi", "front_y")),
            TestModel(Path(carbody_fmu), ("y", "psi", "phi")),
            TestModel(Path(vehicle_fmu), ("front.lead.y", "front.frame.y", "carbody.y"))]


def models3(wheelset_fmu=FMI3_WHEELSET_FMU, frame_fmu=FMI3_FRAME_FMU,
            carbody_fmu=FMI3_CARBODY_FMU, vehicle_fmu=FMI3_VEHICLE_FMU) -> list[TestModel]:
    """The four test models of the FMI 3.0 edition."""
    return models(wheelset_fmu, frame_fmu, carbody_fmu, vehicle_fmu)


def write_csv(path: Path, data: np.ndarray):
    names = data.dtype.names
    rows = np.column_stack([data[n] for n in names])
    np.savetxt(path, rows, delimiter=",", header=",".join(names), comments="", fmt="%.12g")


def run_fmpy(model: TestModel, interface: str, step: float) -> np.ndarray:
    return simulate_fmu(str(model.fmu), start_time=START, stop_time=STOP, step_size=step,
                        output_interval=STEP, relative_tolerance=TOLERANCE,
                        fmi_type="CoSimulation" if interface == "cs" else "ModelExchange",
                        input=model.inputs(), output=list(model.outputs))


def held_inputs(model: TestModel) -> tuple[list[str], np.ndarray]:
    """Input names, and their values at each communication point (held over the step)."""
    data = model.inputs()
    names = list(data.dtype.names[1:])
    return names, np.column_stack([data[n] for n in names])


def as_result(time, rows, outputs) -> np.ndarray:
    dtype = [("time", float)] + [(name, float) for name in outputs]
    return np.array([(t, *row) for t, row in zip(time, rows)], dtype=dtype)


def run_libcosim(model: TestModel) -> np.ndarray:
    """libcosim at 10 ms, the inputs set before each step by an override manipulator."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    from wheelset_hunting.bogie_ssp import libcosim_samples

    refs = {v.name: v.valueReference
            for v in read_model_description(str(model.fmu)).modelVariables}
    names, values = held_inputs(model)
    steps = len(values) - 1
    execution = CosimExecution.from_step_size(step_size=int(round(STEP * NANOSECONDS)))
    slave = CosimLocalSlave(fmu_path=str(model.fmu), instance_name="model")
    assert bool(slave.ptr()), "libcosim could not load the FMU"
    index = execution.add_local_slave(local_slave=slave)
    observer = CosimObserver.create_time_series(buffer_size=steps + 2)
    execution.add_observer(observer=observer)
    for name in model.outputs:
        assert observer.start_time_series(index, refs[name], CosimVariableType.REAL)
    manipulator = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=manipulator)
    for k in range(steps):
        manipulator.slave_real_values(index, [refs[n] for n in names], list(values[k]))
        assert execution.step(step_count=1), "libcosim failed to step"
    columns = [libcosim_samples(observer, index, refs[name], steps) for name in model.outputs]
    return as_result(columns[0][0], np.column_stack([c[1] for c in columns]), model.outputs)


def run_ecos(model: TestModel) -> np.ndarray:
    """Ecos at 10 ms, the inputs set at each communication point."""
    names, values = held_inputs(model)
    signals = {name: ("model", name) for name in model.outputs}
    run = ecos.simulate({"model": model.fmu}, [], {}, signals, STOP - START, STEP,
                        inputs=lambda k: {f"model::{n}": v for n, v in zip(names, values[k])})
    return as_result(run["time"], np.column_stack([run[o] for o in model.outputs]),
                     model.outputs)


IMPORTERS = {
    "fmpy": (("cs", "me"), ("2.0", "3.0"),
             lambda model, interface: run_fmpy(model, interface, STEP)),
    # libcosimpy crashes on an FMI 3.0 FMU (not run there): FMI 2.0 only.
    "libcosim": (("cs",), ("2.0",), lambda model, interface: run_libcosim(model)),
    "Ecos": (("cs",), ("2.0", "3.0"), lambda model, interface: run_ecos(model)),
}
"""{importer: (interfaces, FMI versions, run)}."""
IMPORTER_VERSIONS = {"fmpy": "fmpy", "libcosim": "libcosimpy", "Ecos": "ecospy"}


def write(out: Path, test_models: list[TestModel]) -> dict[tuple, bool]:
    """Writes the folder for the test models (of either FMI version); returns
    {(fmi_version, interface, importer, model): passed}."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"{out} is a file, not a folder for the cross-check layout")
    if out.is_dir() and any(out.iterdir()) and not {"fmus", "results"} & {
            p.name for p in out.iterdir()}:
        # The folder is replaced as a whole: never one that holds anything else.
        raise UsageError(f"{out} is not empty and holds no cross-check layout (fmus/, "
                         "results/): not deleting it")
    shutil.rmtree(out, ignore_errors=True)
    verdicts = {}
    for model in test_models:
        fmi_version = model.fmi_version
        tool_version = read_model_description(str(model.fmu)).version
        reference = run_fmpy(model, "cs", REFERENCE_STEP)
        for interface in ("cs", "me"):
            for platform in PLATFORMS[fmi_version]:
                folder = (out / "fmus" / fmi_version / interface / platform / TOOL
                          / tool_version / model.name)
                folder.mkdir(parents=True)
                shutil.copyfile(model.fmu, folder / f"{model.name}.fmu")
                write_csv(folder / f"{model.name}_ref.csv", reference)
                write_csv(folder / f"{model.name}_in.csv", model.inputs())
                (folder / f"{model.name}_ref.opt").write_text(
                    f"StartTime,{START}\nStopTime,{STOP}\nStepSize,{STEP}\nRelTol,{TOLERANCE}\n")
                (folder / "ReadMe.md").write_text(
                    f"# {model.name}\n\nExported by {TOOL} {tool_version} (FMI {fmi_version}). "
                    f"The reference is the FMU's Co-Simulation run in fmpy at {REFERENCE_STEP} s "
                    f"steps, sampled every {STEP} s, with the inputs of `{model.name}_in.csv`.\n")
        for importer, (interfaces, fmi_versions, run) in IMPORTERS.items():
            if fmi_version not in fmi_versions:
                continue
            for interface in interfaces:
                folder = (out / "results" / fmi_version / interface / HOST[fmi_version]
                          / importer / version(IMPORTER_VERSIONS[importer]) / TOOL
                          / tool_version / model.name)
                folder.mkdir(parents=True)
                try:
                    result = run(model, interface)
                except Exception as error:  # the importer's failure is the result
                    problem = f"{importer} failed: {error}"
                else:
                    write_csv(folder / f"{model.name}_out.csv", result)
                    problem = validate_result(result, reference, START, STOP)
                passed = problem is None
                (folder / ("passed" if passed else "failed")).write_text(problem or "")
                verdicts[(fmi_version, interface, importer, model.name)] = passed
    return verdicts


def _rows(out: Path, kind: str, depth: int) -> list[Path]:
    """The folders of test FMUs (`kind` "fmus", depth 6) or results ("results", depth 8)."""
    return sorted(p for p in Path(out, kind).glob("/".join(["*"] * depth)) if p.is_dir())


def validate(out: Path) -> tuple[int, int, list[str]]:
    """fmpy's `validate_repo` on the folder, and its checks of one test FMU and one result on
    every FMI 3.0 row, which `validate_repo` counts but skips. Returns (test FMUs, results,
    problems)."""
    fmus, results, problems = validate_repo(str(out))
    for folder in _rows(out, "fmus", 6):
        if folder.relative_to(Path(out, "fmus")).parts[0] == "3.0":
            problems += validate_test_fmu(str(folder))
    for folder in _rows(out, "results", 8):
        if folder.relative_to(Path(out, "results")).parts[0] == "3.0":
            problems += validate_cross_check_result(str(folder))
    return fmus, results, problems
