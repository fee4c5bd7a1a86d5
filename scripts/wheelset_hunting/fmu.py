"""The one FMU wrapper: an instance of an FMU of this workspace (Co-Simulation, through fmpy's
FMU2Slave) with calls by variable name for the masters, and a lean stepping loop for the
study's sweeps; and the start values the FMUs declare.

fmpy.simulate_fmu unzips and loads the FMU on every call; a sweep of thousands of runs would
spend more time there than integrating. `model_from_bytes` extracts an FMU once per process
(keyed by the hash of its bytes, so that dask workers on other machines can receive it as
bytes) and keeps one instance, which each run only resets. The masters `instantiate` their
own instances, each in its own extracted folder, removed again by `free`.

Every instance keeps what its FMU logs, so that a refused call raises `FmuRefused` with the
FMU's own reason ("chi must be >= 0 (got -5)") instead of fmpy's "status 3 (error)".

fmpy is imported where it is first needed, so that importing this module (for `TOLERANCE`,
`start_values`, ...) stays light, as the command line's help needs.
"""

from __future__ import annotations

import atexit
import collections
import ctypes
import functools
import hashlib
import multiprocessing.util
import os
import shutil
import tempfile
import zipfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from wheelset_hunting.errors import FmuRefused, UsageError

TOLERANCE = 1e-8
"""Relative tolerance handed to fmi2SetupExperiment (the FMUs' default experiment)."""

_MODELS: dict[str, "Fmu"] = {}
_MODELS_PID: int | None = None
"""The process whose models `_MODELS` holds: a forked child inherits its parent's."""


def _own_models() -> dict[str, "Fmu"]:
    """This process's loaded models. A forked child (a worker of a process pool) leaves its
    parent's to the parent, whose folders they are, loads its own and frees them when it
    ends: at exit, and by multiprocessing's finaliser too, since multiprocessing ends a
    forked worker by os._exit, past atexit."""
    global _MODELS_PID
    if _MODELS_PID != os.getpid():
        _MODELS.clear()
        _MODELS_PID = os.getpid()
        atexit.register(_free_models)
        multiprocessing.util.Finalize(None, _free_models, exitpriority=10)
    return _MODELS


def fmu_problem(path) -> str | None:
    """Why the file at `path` is not an FMU one can open (None if it is)."""
    path = Path(path)
    if not path.is_file():
        return f"{path} does not exist (scripts/build_fmu.sh builds the FMUs)"
    if not zipfile.is_zipfile(path):
        return f"{path} is not an FMU: not a zip archive"
    with zipfile.ZipFile(path) as archive:
        if "modelDescription.xml" not in archive.namelist():
            return f"{path} is not an FMU: the archive has no modelDescription.xml"
    return None


@lru_cache(maxsize=None)
def _description(path: str):
    import fmpy

    return fmpy.read_model_description(path, validate=False)


def model_description(path):
    """The FMU's modelDescription (fmpy's reading, unvalidated), read once per path."""
    return _description(str(path))


INTEGER_TYPES = ("Integer", "Enumeration")
"""modelDescription types read and written through fmi2GetInteger/fmi2SetInteger."""


def typed_start(variable):
    """A variable's start value in its modelDescription type: an int for an Integer (such as
    the wheelset's `creep_law`), a float for a Real."""
    return int(variable.start) if variable.type in INTEGER_TYPES else float(variable.start)


def start_values(fmu_path, causalities=("parameter", "input")) -> dict[str, float | int]:
    """The start values the FMU's modelDescription declares, by name, for the variables of
    these causalities: the FMU's own defaults, never restated in Python (Integer variables
    as ints)."""
    return {v.name: typed_start(v) for v in model_description(fmu_path).modelVariables
            if v.start is not None and v.causality in causalities}


def physical_parameters(fmu_path) -> dict[str, float]:
    """The FMU's parameters with their start values, less the initial states (`y0` for the
    state output `y`, ...), which a run sets as its case."""
    md = model_description(fmu_path)
    states = {v.name for v in md.modelVariables if v.causality == "output"}
    return {name: value for name, value in start_values(fmu_path, ("parameter",)).items()
            if not (name.endswith("0") and name[:-1] in states)}


def fmu_digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()[:16]


def model_from_bytes(data: bytes) -> "Fmu":
    """The process-wide instance for these FMU bytes: extracted and loaded on first use only,
    freed and its folder removed when the process exits (`_free_models`)."""
    key = fmu_digest(data)
    models = _own_models()
    if key not in models:
        folder = Path(tempfile.gettempdir()) / f"wheelset-fmu-{key}-{os.getpid()}"
        if not (folder / "modelDescription.xml").exists():
            archive = folder.with_suffix(".fmu")
            folder.mkdir(parents=True, exist_ok=True)
            archive.write_bytes(data)
            import fmpy

            fmpy.extract(str(archive), unzipdir=str(folder))
            archive.unlink()
        models[key] = Fmu(folder, None, quiet=True, owns_folder=True)
    return models[key]


def _free_models():
    """Frees this process's instances and removes their folders (a process killed outright
    leaves its folder in the temporary directory); a forked child's inherited handler leaves
    the parent's alone."""
    if _MODELS_PID != os.getpid():
        return
    while _MODELS:
        _, model = _MODELS.popitem()
        try:
            model.free()
        except Exception:  # at exit: never mask the process's own status
            shutil.rmtree(model.folder, ignore_errors=True)


def model_from_path(path) -> "Fmu":
    return model_from_bytes(Path(path).read_bytes())


CHECK_STEP = 0.01
"""The one step [s] that `check_cases` takes: some values pass fmi2SetReal and
initialisation and are refused by the first step."""


def check_cases(fmu_path, cases: dict[str, dict]):
    """Sets each case's values on one instance of the FMU, initialises it and takes one
    step, so that the FMU's own ranges decide, once, before a sweep. `cases`: what the user
    gave ("--chi -5") -> the values it means; a refusal starts with it."""
    model = model_from_path(fmu_path)
    for given, values in cases.items():
        try:
            model.start(values)
            model.step(0.0, CHECK_STEP)
        except (FmuRefused, UsageError) as refused:
            raise type(refused)(f"{given}: {refused}") from None


def instantiate(fmu_path, name: str, values: dict | None = None, tolerance: float = TOLERANCE,
                quiet: bool = False) -> "Fmu":
    """A new instance of the FMU at `fmu_path`, in its own extracted folder, initialised with
    `values` (parameters and inputs, by name); `free` it when done."""
    import fmpy

    folder = fmpy.extract(str(fmu_path))
    fmu = Fmu(folder, name, quiet=quiet, owns_folder=True)
    try:
        fmu.start(values or {}, tolerance)
    except FmuRefused:
        fmu.free()  # nobody else holds it yet
        raise
    return fmu


def _refusals(method):
    """Runs an `Fmu` method, turning fmpy's FMICallException (a call that returned a status
    above fmi2Warning) into FmuRefused with the reason the FMU logged during that call."""

    @functools.wraps(method)
    def call(self, *args, **kwargs):
        from fmpy.fmi1 import FMICallException

        since = self.logged
        try:
            return method(self, *args, **kwargs)
        except FMICallException as error:
            raise self.refusal(error.function, since) from error

    return call


STATUS_LABELS = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"]
"""fmi2Status by number, as fmpy prints them."""


@dataclass
class Segment:
    """Integrate until `t_end` in communication steps `step`; record outputs if `record`."""

    t_end: float
    step: float
    record: bool = True


class Fmu:
    """One FMU2Slave instance of an extracted FMU.

    The FMU's messages are kept (the last 100 in `log`, as (status, text)) for the reason of
    a refusal; `quiet`: not printed as well (a sweep runs into overflow above the critical
    speed on purpose). `owns_folder`: remove the extracted folder in `free`.
    """

    def __init__(self, folder, name: str | None = "fmu", quiet: bool = True,
                 owns_folder: bool = False):
        import fmpy
        from fmpy.fmi2 import FMU2Slave

        self.folder = Path(folder)
        self.owns_folder = owns_folder
        self.description = fmpy.read_model_description(str(self.folder))
        self.name = name or self.description.modelName
        """The instance name; None: the model's (refusals start with it)."""
        self.refs = {v.name: v.valueReference for v in self.description.modelVariables}
        self.integers = {v.name for v in self.description.modelVariables
                         if v.type in INTEGER_TYPES}
        """Names of the variables that go through fmi2SetInteger/fmi2GetInteger (their
        modelDescription type); all others are Real."""
        self.starts = {v.name: typed_start(v) for v in self.description.modelVariables
                       if v.start is not None and v.causality in ("parameter", "input")}
        cs = self.description.coSimulation
        self.can_interpolate_inputs = bool(cs.canInterpolateInputs)
        self.has_output_derivatives = (cs.maxOutputDerivativeOrder or 0) >= 1
        self.slave = FMU2Slave(guid=self.description.guid, unzipDirectory=str(self.folder),
                               modelIdentifier=cs.modelIdentifier, instanceName=self.name)
        self.log = collections.deque(maxlen=100)
        self.logged = 0
        """Messages logged since instantiation (the log keeps only the last ones)."""
        self.quiet = quiet
        self._callbacks = self._logging_callbacks()
        try:
            self.slave.instantiate(callbacks=self._callbacks, loggingOn=False)
        except Exception as error:  # fmpy's bare words for a NULL instance: say the FMU's
            if str(error) != "Failed to instantiate model":
                raise
            self.slave.freeLibrary()
            if owns_folder:
                shutil.rmtree(self.folder, ignore_errors=True)
            raise self.refusal("fmi2Instantiate", 0) from None
        self._fresh = True
        self._initialised = False
        self.time = 0.0

    @property
    def messages(self) -> list[str]:
        """The texts of the last messages the FMU logged."""
        return [text for _, text in self.log]

    def refusal(self, call: str, since: int) -> FmuRefused:
        """FmuRefused for `call`, with the FMU's last error (or, failing that, its last
        message) of those logged after the first `since`."""
        kept = list(self.log)
        new = kept[max(len(kept) - (self.logged - since), 0):]
        errors = [text for status, text in new if status >= 3]
        reason = (errors or [text for _, text in new] or ["the FMU logged no reason"])[-1]
        return FmuRefused(f"{self.name}: {call} refused: {reason.removeprefix(call + ': ')}")

    def _logging_callbacks(self):
        """Callbacks that keep the FMU's messages in `log` (and print them unless quiet).

        The FMU calls the (variadic) logger with the format "%s" and the message as its one
        argument, so a logger of six fixed arguments reads it: on x86-64 and 64-bit ARM
        Linux those travel in the same registers either way. (fmpy's addLoggerProxy would
        format in C instead, but it keeps one process-wide logger, which a later instance
        would call after this one's Python callback is gone.)
        """
        from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, \
            fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, calloc, free

        fixed = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int,
                                 ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p)

        def logger(env, instance, status, category, format, text):
            message = ((text if format == b"%s" else format) or b"").decode(errors="replace")
            self.log.append((status, message))
            self.logged += 1
            if not self.quiet:
                label = STATUS_LABELS[status] if 0 <= status < len(STATUS_LABELS) else status
                print(f"[{label}] {message}")

        self._logger = fixed(logger)  # kept alive as long as the instance
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = ctypes.cast(self._logger, fmi2CallbackLoggerTYPE)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        return callbacks

    # -- set-up ---------------------------------------------------------------------------
    @_refusals
    def start(self, values: dict[str, float], tolerance: float = TOLERANCE):
        """Resets the instance to the FMU defaults, applies `values` and initialises.

        Every run starts from the FMU's own defaults, so a run never inherits a parameter
        from the previous one. fmi2Reset is legal in every state, also after a failed step.
        """
        s = self.slave
        if not self._fresh:
            s.reset()
        self._fresh = False
        s.setupExperiment(tolerance=tolerance, startTime=0.0)
        self._set_values(values)
        s.enterInitializationMode()
        s.exitInitializationMode()
        self._initialised = True
        self.time = 0.0

    def free(self):
        """Terminates and frees the instance (and its folder if it owns it). An instance in
        the Error state may refuse fmi2Terminate; it is freed all the same."""
        from fmpy.fmi1 import FMICallException

        try:
            if self._initialised:
                self.slave.terminate()
        except FMICallException:
            pass
        finally:
            self.slave.freeInstance()
            if self.owns_folder:
                shutil.rmtree(self.folder, ignore_errors=True)

    # -- calls by name, for the masters ---------------------------------------------------
    def _set_values(self, values: dict):
        """fmi2SetInteger for the Integer variables, fmi2SetReal for the others. An Integer
        must be given a whole number (1 or 1.0, not 1.5)."""
        reals = [n for n in values if n not in self.integers]
        integers = [n for n in values if n in self.integers]
        if reals:
            self.slave.setReal([self.refs[n] for n in reals], [float(values[n]) for n in reals])
        if integers:
            as_int = []
            for n in integers:
                if float(values[n]) != int(values[n]):
                    raise UsageError(f"{n} is an Integer variable, got {values[n]!r}")
                as_int.append(int(values[n]))
            self.slave.setInteger([self.refs[n] for n in integers], as_int)

    @_refusals
    def get(self, names) -> np.ndarray:
        """The values of `names`, in order: Integer variables through fmi2GetInteger (as
        whole numbers in the array; an array of Integers alone is of integer dtype)."""
        names = list(names)
        reals = [n for n in names if n not in self.integers]
        integers = [n for n in names if n in self.integers]
        if not integers:
            return np.array(self.slave.getReal([self.refs[n] for n in names]))
        got = dict(zip(integers, self.slave.getInteger([self.refs[n] for n in integers])))
        if reals:
            got.update(zip(reals, self.slave.getReal([self.refs[n] for n in reals])))
        return np.array([got[n] for n in names])

    @_refusals
    def set(self, names, values, rates=None):
        """Sets inputs (or tunable parameters), and with `rates` the slopes of Real inputs
        over the next step."""
        names = list(names)
        self._set_values(dict(zip(names, values)))
        if rates is not None:
            refs = [self.refs[n] for n in names]
            self.slave.setRealInputDerivatives(refs, [1] * len(refs), [float(r) for r in rates])

    @_refusals
    def output_rates(self, names) -> np.ndarray:
        """First time derivatives of outputs (fmi2GetRealOutputDerivatives)."""
        return np.array(self.slave.getRealOutputDerivatives([self.refs[n] for n in names],
                                                            [1] * len(names)))

    @_refusals
    def step(self, t: float, h: float):
        """One communication step from t; FmuRefused on any status but fmi2OK/fmi2Warning."""
        self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        self.time = t + h

    # -- runs, for the study --------------------------------------------------------------
    @_refusals
    def run(self, values: dict[str, float], segments: list[Segment], outputs: list[str],
            abort_above: float | None = None,
            tolerance: float = TOLERANCE, abort_on: str = "y") -> dict[str, np.ndarray]:
        """Simulates from t = 0 through `segments`; returns the recorded outputs and `time`.

        `abort_above`: stop early once |y| (the output `abort_on`) exceeds it (an unbounded
        linear motion would otherwise overflow); the result then has `aborted` = True.
        """
        self.start(values, tolerance)
        parts = [self.sample(outputs)]
        aborted = False
        for seg in segments:
            part = self.advance(seg.t_end, seg.step, outputs, seg.record, abort_above, abort_on)
            parts.append(part)
            if part["aborted"]:
                aborted = True
                break
        result = {k: np.concatenate([p[k] for p in parts]) for k in ["time", *outputs]}
        result["aborted"] = aborted
        return result

    def sample(self, outputs):
        """The outputs now, as one-sample arrays."""
        values = self.get(outputs)
        return {"time": np.array([self.time]), **{n: np.array([x]) for n, x in zip(outputs, values)}}

    def _raw_functions(self):
        """fmi2DoStep and fmi2GetReal as bare ctypes function pointers of their own (fmpy's
        attributes go through a Python wrapper that checks and logs every call), taking the
        output buffer as an address so that the values land in a numpy array in place."""
        if not hasattr(self, "_raw"):
            dll = self.slave.dll
            do_step = dll._FuncPtr(("fmi2DoStep", dll))
            do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
            do_step.restype = ctypes.c_int
            get_real = dll._FuncPtr(("fmi2GetReal", dll))
            get_real.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
            get_real.restype = ctypes.c_int
            self._raw = do_step, get_real
        return self._raw

    @_refusals
    def advance(self, t_end: float, step: float, outputs: list[str], record: bool = True,
                abort_above: float | None = None, abort_on: str = "y") -> dict:
        """Steps from the current time to `t_end` with bare ctypes calls (no per-call checks
        of fmpy's wrappers); returns the outputs after each step (or only at `t_end` if not
        `record`), and `aborted` if |y| (the output `abort_on`, recorded) passed
        `abort_above` or the FMU refused a step after
        the first of the run (the state stopped being finite: a status above fmi2Warning).
        A refusal of the first step, from the start values the FMU accepted, is about the
        case (its values, the step), not a motion grown out of bounds: FmuRefused. (It is
        no overflow: from the study's seeds that takes a growth rate over 350 1/s in its
        longest first step, 2 s; the hunting modes grow at most ~250 1/s even at chi = 4000
        and 2000 m/s.)

        `outputs` may name any Real variable, also locals such as `der(yd)`. The values go
        straight from fmi2GetReal into the rows of a preallocated array; per step Python only
        calls the FMU and, with `abort_above`, compares |y| with it."""
        do_step, get_real = self._raw_functions()
        component = self.slave.component
        n_out = len(outputs)
        refs = (ctypes.c_uint * n_out)(*[self.refs[n] for n in outputs])
        n_steps = int(round((t_end - self.time) / step))
        data = np.empty((max(n_steps, 1) if record else 1, n_out))
        address, row = data.ctypes.data, 8 * n_out
        flat = memoryview(data).cast("B").cast("d")
        y_at = outputs.index(abort_on) if abort_above is not None else -1
        t0, t, done, aborted = self.time, self.time, 0, False
        for k in range(n_steps):
            since = self.logged
            if do_step(component, t, step, 1) > 1:
                if t == 0.0:
                    raise self.refusal("fmi2DoStep", since)
                aborted = True
                break
            t += step
            done = k + 1
            if record:
                get_real(component, refs, n_out, address + k * row)
                if y_at >= 0 and abs(flat[k * n_out + y_at]) > abort_above:
                    aborted = True
                    break
        self.time = t
        if record:
            data = data[:done]
            # The same sums as the stepping loop's, one after the other (cumsum is sequential).
            times = np.cumsum(np.concatenate([[t0], np.full(done, step)]))[1:]
        elif not aborted:
            get_real(component, refs, n_out, address)
            times = np.array([t])
        else:
            data, times = data[:0], np.empty(0)
        result = {name: data[:, i] for i, name in enumerate(outputs)}
        result["time"] = times
        result["aborted"] = aborted
        return result

    @_refusals
    def calculated(self, values: dict[str, float]) -> dict[str, float]:
        """The calculated parameters (eigenvalue and eq. 8 critical speeds) for `values`."""
        self.start(values)
        names = ["v_crit_linear", "omega_c", "v_c_formula8", "v_c_formula8_approx"]
        return {n: float(x) for n, x in zip(names, self.get(names))}
