"""The FMUs a master runs, checked before any is instantiated, and instances that are freed on
every path.

Every master of the package (coupling, adaptive, bogie_cosim, and before they hand the FMUs
to libcosim, Ecos or the Rust reference: bogie_ssp, master_table) asks here first: is each
file an FMI 2.0 Co-Simulation FMU with a binary for this machine, has it every variable
named in the start values and the connections, with the causality the use needs, and are
the values inside the ranges its modelDescription declares. The FMU itself is the one
authority on its ranges (its rules may span several values), so `probe` also sets the
values on an instance and initialises it; its refusal comes back as FmuRefused with what
the FMU logged.

`instances` is the one way the masters instantiate: every instance is freed and every
extracted folder removed on every path, also when an FMU refuses a start value or a step.
"""

from __future__ import annotations

import math
import shutil
import zipfile
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from wheelset_hunting.errors import FmuRefused, UsageError
from wheelset_hunting.fmu import INTEGER_TYPES, TOLERANCE, Fmu

FMI_VERSION = "2.0"
"""The edition fmpy's FMU2Slave, libcosim and fmpy's simulate_ssp run; the FMI 3.0 edition
(build/fmi3/) runs in fmpy's simulate_fmu and Ecos only."""


@dataclass
class Unit:
    """One FMU to instantiate: its file and the start values it gets (by name)."""

    fmu: Path
    start_values: dict = field(default_factory=dict)


def article(word: str) -> str:
    """A causality in a sentence: "an output", "a parameter"."""
    return f"{'an' if word[:1] in 'aeiou' else 'a'} {word}"


def description(fmu, unit: str, editions=(FMI_VERSION,), master: str = "this master"):
    """The modelDescription of the FMU that `unit` runs, or a UsageError saying why that file
    cannot run here (missing, not an FMU, an FMI edition not in `editions`, no binary for this
    machine)."""
    import fmpy

    from wheelset_hunting.fmu import fmu_problem

    path = Path(fmu)
    where = f"{unit}: {path}"
    problem = fmu_problem(path)
    if problem:
        raise UsageError(f"{unit}: {problem}")
    with zipfile.ZipFile(path) as archive:
        names = set(archive.namelist())
    try:
        md = fmpy.read_model_description(str(path), validate=False)
    except (SyntaxError, ValueError, KeyError) as error:  # lxml's XMLSyntaxError is a SyntaxError
        raise UsageError(f"{where}: its modelDescription.xml cannot be read ({error})") from None
    if md.fmiVersion not in editions:
        raise UsageError(f"{where} is an FMI {md.fmiVersion} FMU: {master} can run only FMI "
                         f"{' and '.join(editions)} FMUs")
    if md.coSimulation is None:
        raise UsageError(f"{where} has no Co-Simulation interface")
    platform = fmpy.platform if md.fmiVersion == "2.0" else fmpy.platform_tuple
    binary = (f"binaries/{platform}/{md.coSimulation.modelIdentifier}"
              f"{fmpy.sharedLibraryExtension}")
    if binary not in names:
        raise UsageError(f"{where} has no binary for this machine ({binary})")
    return md


def check_values(md, unit: str, values: dict):
    """A UsageError unless every name is a parameter or an input of the FMU and every value a
    finite number inside the min/max the modelDescription declares (a whole number for an
    Integer)."""
    variables = {v.name: v for v in md.modelVariables}
    for name, value in values.items():
        variable = variables.get(name)
        if variable is None:
            raise UsageError(f"{unit}: {md.modelName} has no variable {name!r}")
        if variable.causality not in ("parameter", "input"):
            raise UsageError(f"{unit}.{name} is {article(variable.causality)} of {md.modelName}: "
                             "only a parameter or an input takes a start value")
        number = float(value)
        if not math.isfinite(number):
            raise UsageError(f"{unit}.{name} = {value!r}: expected a finite number")
        if variable.type in INTEGER_TYPES and number != int(number):
            raise UsageError(f"{unit}.{name} is an Integer variable, got {value!r}")
        if variable.min is not None and number < float(variable.min):
            raise UsageError(f"{unit}.{name} = {value!r} is below its minimum {variable.min} "
                             f"({md.modelName}'s modelDescription)")
        if variable.max is not None and number > float(variable.max):
            raise UsageError(f"{unit}.{name} = {value!r} is above its maximum {variable.max} "
                             f"({md.modelName}'s modelDescription)")


def check_connections(descriptions: dict, connections, recorded=()):
    """A UsageError unless each connection runs from an output of a unit to an input of
    another in the same physical unit, and each recorded "unit.variable" names a variable of
    a unit."""

    def variable(unit, name, context):
        if unit not in descriptions:
            raise UsageError(f"{context}: no unit {unit!r} (units: {', '.join(descriptions)})")
        md = descriptions[unit]
        found = next((v for v in md.modelVariables if v.name == name), None)
        if found is None:
            raise UsageError(f"{context}: {unit} ({md.modelName}) has no variable {name!r}")
        return found

    for c in connections:
        context = f"connection {c.source}.{c.output} -> {c.target}.{c.input}"
        ends = []
        for unit, name, wanted in ((c.source, c.output, "output"), (c.target, c.input, "input")):
            ends.append(variable(unit, name, context))
            if ends[-1].causality != wanted:
                raise UsageError(f"{context}: {unit}.{name} is {article(ends[-1].causality)}, "
                                 f"not {article(wanted)}")
        # A master hands the number on as it is: both ends must mean the same unit.
        if ends[0].unit and ends[1].unit and ends[0].unit != ends[1].unit:
            raise UsageError(f"{context}: the output is in {ends[0].unit}, the input in "
                             f"{ends[1].unit}")
    for q in recorded:
        unit, _, name = q.partition(".")
        variable(unit, name, f"recorded {q!r}")


def check(units: dict[str, Unit], connections=(), recorded=(), editions=(FMI_VERSION,),
          master: str = "this master") -> dict:
    """Every check of this module that needs no instance, over all units; returns their
    modelDescriptions by unit."""
    descriptions = {name: description(unit.fmu, name, editions, master)
                    for name, unit in units.items()}
    for name, unit in units.items():
        check_values(descriptions[name], name, unit.start_values)
    check_connections(descriptions, connections, recorded)
    return descriptions


@contextmanager
def refusals(live: dict[str, Fmu]):
    """fmpy's FMICallException (an FMU returned fmi2Error or worse) as FmuRefused, with what
    the refusing FMU logged: the FMUs prefix each message with the call it is about."""
    from fmpy.fmi1 import FMICallException

    try:
        yield
    except FMICallException as error:
        said = [(name, fmu.messages[-1]) for name, fmu in live.items() if fmu.messages]
        ours = [(name, text) for name, text in said if text.startswith(error.function)]
        name, text = (ours or said or [(", ".join(live), str(error))])[-1]
        reason = text.removeprefix(f"{error.function}: ")
        raise FmuRefused(f"{name}: {error.function} refused: {reason}") from None


def free(instance: Fmu):
    """Frees the instance and removes its folder, also after fmi2Error, when the FMU refuses
    fmi2Terminate (the standard allows only fmi2FreeInstance then)."""
    from fmpy.fmi1 import FMICallException

    try:
        instance.free()
    except FMICallException:
        instance.slave.freeInstance()
        shutil.rmtree(instance.folder, ignore_errors=True)


def instantiate(fmu, name: str, values: dict, tolerance: float = TOLERANCE) -> Fmu:
    """An initialised instance of `fmu` (its start values set), in a folder of its own; on any
    failure nothing is left behind. Messages go to `messages`, not to the console."""
    import fmpy

    folder = fmpy.extract(str(fmu))
    try:
        instance = Fmu(folder, name, quiet=True, owns_folder=True)
    except BaseException:
        shutil.rmtree(folder, ignore_errors=True)
        raise
    try:
        with refusals({name: instance}):
            instance.start(values, tolerance)
    except BaseException:
        free(instance)
        raise
    instance.messages.clear()
    return instance


@contextmanager
def instances(units: dict[str, Unit], tolerance: float = TOLERANCE):
    """{name: initialised Fmu} of the units (checked with `check` first by the caller); every
    instance freed and its folder removed when the block ends, however it ends. A refusal
    of an FMU inside the block is raised as FmuRefused."""
    live = {}
    try:
        for name, unit in units.items():
            live[name] = instantiate(unit.fmu, name, unit.start_values, tolerance)
        with refusals(live):
            yield live
    finally:
        for instance in live.values():
            free(instance)


def probe(units: dict[str, Unit], connections=(), recorded=(), tolerance: float = TOLERANCE):
    """`check`, then each unit instantiated with its start values and initialised, and freed:
    FmuRefused if an FMU refuses a value. For what another program runs (libcosim aborts
    the whole process on a refused start value)."""
    descriptions = check(units, connections, recorded)
    for name, unit in units.items():
        free(instantiate(unit.fmu, name, unit.start_values, tolerance))
    return descriptions
