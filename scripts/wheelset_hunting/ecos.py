"""A third master: the Ecos co-simulation engine (PyPI `ecospy`), on one FMU or on the bogie
built from the same connections as every other master (`topology`). Ecos reads the FMI
version from the file, so the FMI 2.0 and the FMI 3.0 edition (`build/fmi3/`) run through
the same calls. (For each FMI 3.0 model Ecos prints `Function "fmi3GetVersion" is not
provided by this FMU.`: it asks fmi4c for the version before the library is loaded, and
takes "3.0" instead.)

ecospy's library needs `libtbb.so.12`; the `tbb` wheel installs it into the venv's `lib/`,
where the dynamic loader does not look, so it is loaded here first.

Ecos 0.7.2 mixes up two instances of one `.fmu` file: a value set on the second instance
is not what it reads back (the rear wheelset's `v` reads as the front's `y0`). Run from the
`.ssp` of `bogie_ssp`, it binds the parameter values to the wrong variables the same way.
So the bogie is assembled through Ecos's structure API, from `topology.connections()` and
the same bound values, with each instance given its own copy of the file
([`separate_files`]).
"""

from __future__ import annotations

import ctypes
import shutil
import sys
from pathlib import Path
from typing import Callable

import numpy as np

from wheelset_hunting import topology
from wheelset_hunting.errors import UsageError


def load():
    """The ecospy module, with the tbb wheel's libtbb.so.12 loaded first."""
    library = Path(sys.prefix) / "lib" / "libtbb.so.12"
    if not library.exists():
        raise RuntimeError(f"{library} is missing: install the tbb wheel (requirements.txt)")
    ctypes.CDLL(str(library), mode=ctypes.RTLD_GLOBAL)
    import ecospy

    return ecospy


def separate_files(models: dict[str, Path], folder: Path) -> dict[str, Path]:
    """{instance: .fmu} with a copy of the file per instance (see the module's note)."""
    copies = {}
    for instance, fmu in models.items():
        copies[instance] = Path(folder) / f"{instance}-{Path(fmu).name}"
        shutil.copyfile(fmu, copies[instance])
    return copies


def simulate(models: dict[str, Path], connections: list[topology.Connection],
             values: dict[str, dict[str, float]], signals: dict[str, tuple[str, str]],
             t_end: float, step: float,
             inputs: Callable[[int], dict[str, float]] | None = None) -> dict[str, np.ndarray]:
    """Runs `models` ({instance: .fmu}) joined by `connections`, with `values` ({instance:
    {name: value}}) set before initialization, with Ecos's fixed step `step`. `inputs(k)`,
    if given, is {"instance::name": value} set at communication point k, held over the step
    after it. Returns {"time", key: ...} for each of `signals` ({key: (instance, variable)})
    at every communication point from 0 to t_end."""
    from wheelset_hunting import units
    from wheelset_hunting.coupling import communication_points

    steps = len(communication_points(step, t_end)) - 1
    if not np.isclose(steps * step, t_end, rtol=0, atol=1e-9 * step):
        raise UsageError(f"the step {step:g} s does not divide the end time {t_end:g} s: Ecos "
                         "runs whole steps only")
    # Ecos runs on when an FMU refuses a start value or has no variable of that name (the
    # instance keeps its default): both are refused here first, the values of an FMI 2.0
    # FMU also on an instance of it (FMI 3.0 ones: their declared ranges only).
    bogie = {name: units.Unit(fmu, values.get(name, {})) for name, fmu in models.items()}
    descriptions = units.check(bogie, connections, [".".join(s) for s in signals.values()],
                               editions=("2.0", "3.0"), master="Ecos")
    units.probe({name: unit for name, unit in bogie.items()
                 if descriptions[name].fmiVersion == units.FMI_VERSION})
    ecospy = load()
    with ecospy.EcosSimulationStructure() as structure:
        for instance, fmu in models.items():
            structure.add_model(instance, str(fmu))
        for c in connections:
            structure.make_real_connection(f"{c.source}::{c.output}", f"{c.target}::{c.input}")
        structure.add_parameter_set("start", {f"{instance}::{name}": value
                                              for instance, named in values.items()
                                              for name, value in named.items()})
        with ecospy.EcosSimulation(structure=structure, step_size=step) as simulation:
            simulation.init(parameter_set="start")

            def sample(k):
                for name, value in (inputs(k) if inputs else {}).items():
                    simulation.set_real(name, float(value))
                return [simulation.get_real(f"{i}::{v}") for i, v in signals.values()]

            rows = [sample(0)]
            for k in range(1, steps + 1):
                simulation.step()
                rows.append(sample(k))
            simulation.terminate()
    out = {"time": np.arange(steps + 1) * step}
    for k, key in enumerate(signals):
        out[key] = np.array([row[k] for row in rows])
    return out
