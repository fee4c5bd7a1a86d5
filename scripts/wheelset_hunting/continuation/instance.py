"""One instance of a Co-Simulation FMU as the continuation drives it: reset and initialise
with values, one step, read values, and the analytical Jacobian of the state derivatives
through the directional derivatives. FMI 2.0 through the package's `fmu.Fmu` (its
process-wide instance); FMI 3.0 through fmpy's FMU3Slave, here, since `fmu.Fmu` is FMI 2.0
only. Both turn a refused call into `FmuRefused` with the FMU's own reason."""

from __future__ import annotations

import atexit
import shutil
import tempfile
from pathlib import Path

import numpy as np

from wheelset_hunting.errors import FmuRefused
from wheelset_hunting.fmu import Fmu, model_description, model_from_path

_FMI3: dict[str, "Fmi3Instance"] = {}


def open_instance(fmu_path):
    """The instance for the FMU at `fmu_path`: FMI 2.0 or 3.0, by its modelDescription; or
    an FMI 2.0 model already loaded (`fmu.Fmu`, as a study task on a dask worker has it)."""
    if isinstance(fmu_path, Fmu):
        return Fmi2Instance(fmu_path)
    version = model_description(fmu_path).fmiVersion
    if version.startswith("2."):
        return Fmi2Instance(fmu_path)
    if version.startswith("3."):
        key = str(Path(fmu_path).resolve())
        if key not in _FMI3:
            if not _FMI3:
                atexit.register(_free_fmi3)
            _FMI3[key] = Fmi3Instance(fmu_path)
        return _FMI3[key]
    raise FmuRefused(f"{fmu_path}: FMI {version} is neither 2.0 nor 3.0")


class Fmi2Instance:
    """The package's process-wide FMI 2.0 instance of the FMU (`fmu.model_from_path`), or
    the loaded model given."""

    def __init__(self, fmu_path):
        self.model = fmu_path if isinstance(fmu_path, Fmu) else model_from_path(fmu_path)
        self.description = self.model.description
        self.refs = self.model.refs

    def start(self, values: dict, tolerance: float):
        self.model.start(values, tolerance)

    def step(self, t: float, h: float):
        self.model.step(t, h)

    def get(self, names) -> np.ndarray:
        return self.model.get(names)

    def trajectory(self, T: float, n: int, names) -> np.ndarray:
        """`names` at n + 1 times over [0, T] from the start, rows by time: n steps of T / n
        in bare calls (`fmu.Fmu.advance`; fmpy's wrappers cost more than such a step)."""
        first = self.model.get(names)
        run = self.model.advance(T, T / n, list(names))
        if run["aborted"] or len(run["time"]) != n:
            raise FmuRefused(f"{self.model.name}: fmi2DoStep refused a step of the period "
                             f"at t = {self.model.time:g} s")
        return np.vstack([first, np.column_stack([run[k] for k in names])])

    def jacobian(self, unknowns, knowns) -> np.ndarray:
        """d unknowns / d knowns, one fmi2GetDirectionalDerivative per column."""
        from fmpy.fmi1 import FMICallException

        u = [self.refs[n] for n in unknowns]
        k = [self.refs[n] for n in knowns]
        since = self.model.logged
        columns = []
        try:
            for j in range(len(k)):
                seed = [0.0] * len(k)
                seed[j] = 1.0
                columns.append(self.model.slave.getDirectionalDerivative(u, k, seed))
        except FMICallException as error:
            raise self.model.refusal("fmi2GetDirectionalDerivative", since) from error
        return np.array(columns, dtype=float).T


class Fmi3Instance:
    """An FMI 3.0 Co-Simulation instance (fmpy's FMU3Slave) in a folder of its own, with the
    same five calls as `Fmi2Instance`; freed when the process exits."""

    def __init__(self, fmu_path):
        import fmpy
        from fmpy.fmi3 import FMU3Slave

        self.folder = Path(tempfile.mkdtemp(prefix="wheelset-fmu3-"))
        fmpy.extract(str(fmu_path), unzipdir=str(self.folder))
        self.description = fmpy.read_model_description(str(self.folder))
        variables = self.description.modelVariables
        self.refs = {v.name: v.valueReference for v in variables}
        self.types = {v.name: v.type for v in variables}
        self.messages: list[str] = []
        self.slave = FMU3Slave(guid=self.description.guid, unzipDirectory=str(self.folder),
                               modelIdentifier=self.description.coSimulation.modelIdentifier,
                               instanceName="continuation")
        self.slave.instantiate(logMessage=self._log)
        self._fresh = True

    def _log(self, env, status, category, message):
        self.messages.append((message or b"").decode(errors="replace"))
        del self.messages[:-100]

    def _call(self, name, function, *args):
        from fmpy.fmi1 import FMICallException

        before = len(self.messages)
        try:
            return function(*args)
        except FMICallException as error:
            new = self.messages[before:] or ["the FMU logged no reason"]
            raise FmuRefused(f"continuation: {name} refused: {new[-1]}") from error

    def start(self, values: dict, tolerance: float):
        s = self.slave
        if not self._fresh:
            self._call("fmi3Reset", s.reset)
        self._fresh = False
        floats = [n for n in values if self.types[n] == "Float64"]
        others = [n for n in values if self.types[n] != "Float64"]
        if floats:
            self._call("fmi3SetFloat64", s.setFloat64, [self.refs[n] for n in floats],
                       [float(values[n]) for n in floats])
        for n in others:
            setter = getattr(s, "set" + self.types[n])
            self._call(f"fmi3Set{self.types[n]}", setter, [self.refs[n]], [int(values[n])])
        self._call("fmi3EnterInitializationMode", s.enterInitializationMode, tolerance, 0.0)
        self._call("fmi3ExitInitializationMode", s.exitInitializationMode)

    def step(self, t: float, h: float):
        self._call("fmi3DoStep", self.slave.doStep, t, h)

    def get(self, names) -> np.ndarray:
        return np.array(self._call("fmi3GetFloat64", self.slave.getFloat64,
                                   [self.refs[n] for n in names]))

    def trajectory(self, T: float, n: int, names) -> np.ndarray:
        rows, h = [self.get(names)], T / n
        for k in range(n):
            self.step(k * h, h)
            rows.append(self.get(names))
        return np.array(rows)

    def jacobian(self, unknowns, knowns) -> np.ndarray:
        u = [self.refs[n] for n in unknowns]
        k = [self.refs[n] for n in knowns]
        columns = []
        for j in range(len(k)):
            seed = [0.0] * len(k)
            seed[j] = 1.0
            columns.append(self._call("fmi3GetDirectionalDerivative",
                                      self.slave.getDirectionalDerivative, u, k, seed))
        return np.array(columns, dtype=float).T

    def free(self):
        try:
            self.slave.terminate()
        except Exception:  # an instance in the error state may refuse; free it all the same
            pass
        self.slave.freeInstance()
        shutil.rmtree(self.folder, ignore_errors=True)


def _free_fmi3():
    while _FMI3:
        _, instance = _FMI3.popitem()
        instance.free()
