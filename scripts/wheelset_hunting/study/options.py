"""What the study's commands take (`wheelset-hunting study`, `map`, `contact`): `Options`,
the one place of their defaults, and the study's case choices (the creep coefficients, the
contact of the contact study), light to import so that the command line's help shows them."""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wheelset_hunting.errors import UsageError
from wheelset_hunting.fmu import start_values
from wheelset_hunting.paths import WHEELSET_FMU
from wheelset_hunting.study.settings import Settings

DEFAULT_CHI = [float(c) for c in np.linspace(50, 400, 15)]
"""The creep coefficients of the reproduction and of the contact study."""
MAP_CHI = [100.0]
"""The creep coefficient of the map unless told otherwise."""

CONTACT = {"creep_law": 1, "mu": 0.3, "flange_stiffness": 1.823e7, "flange_clearance": 9.1e-3}
"""The contact of the study unless told otherwise (issue 12): saturated Johnson-Vermeulen
creep (creep_law = 1) with friction mu = 0.3, and the classic single-wheelset flange,
k0 = 1.823e7 N/m beyond a clearance delta = 9.1 mm. Settings of this study, not the FMU's
defaults (those are the paper's model: linear creep, no flange)."""
METHODS = {"continuation": "continuation of the hunting branch on the FMU (issue 27)",
           "simulation": "simulation until the motion settles, and bisection on the speed"}
"""How a study finds its critical speeds (`--method`); the first is the default."""
CONTACT_LAWS = ["none", "linear", "power_alpha0", "displacement"]
"""The damper laws of the contact study unless told otherwise."""


@dataclass
class Options:
    """What the study's commands take (the same names as their options)."""

    out: Path
    chi: list | None = None
    """None: DEFAULT_CHI (the map: MAP_CHI)."""
    fmu: Path = WHEELSET_FMU
    amplitude_limit: float = Settings.amplitude_limit * 1e3
    """mm"""
    axle_load: float | None = None
    """N; None: the FMU's Q"""
    force_limit: float | None = None
    """N; None: Prud'homme, 10 kN + P/3"""
    top_speed: float = Settings.sweep_high
    """m/s"""
    sweep_step: float = Settings.sweep_step
    """m/s"""
    method: str = next(iter(METHODS))
    """One of METHODS."""
    scheduler: str = "local"
    workers: int = 2
    cache: Path | None = None
    no_progress: bool = False
    law: str = "displacement"
    param: list = field(default_factory=list)
    criterion: str = "v_limit"
    laws: list | None = None
    """The contact study's laws (None: CONTACT_LAWS)."""
    creep_law: int | None = None
    """The contact study's contact; None: CONTACT."""
    mu: float | None = None
    flange_stiffness: float | None = None
    flange_clearance: float | None = None


def parse_param(text):
    """NAME=LO:HI:N[:log] -> (NAME, values): N >= 1 values from LO to HI, evenly or (log)
    geometrically spaced. NAME is any FMU parameter, or damper.K for both damper_x.K and
    damper_y.K; which of them a map can vary, the map decides (checks.map_grid)."""
    name, _, grid = text.partition("=")
    parts = grid.split(":")
    usage = f"expected NAME=LO:HI:N[:log], got {text!r}"
    if len(parts) not in (3, 4) or not name or (len(parts) == 4 and parts[3] != "log"):
        raise argparse.ArgumentTypeError(usage)
    try:
        lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
    except ValueError:
        raise argparse.ArgumentTypeError(usage) from None
    if not (np.isfinite(lo) and np.isfinite(hi)):
        raise argparse.ArgumentTypeError(f"LO and HI must be finite numbers, got {text!r}")
    if n < 1:
        raise argparse.ArgumentTypeError(f"N must be >= 1 (the number of values), got {text!r}")
    log = len(parts) == 4
    if log and not (lo > 0 and hi > 0):
        raise argparse.ArgumentTypeError(f"a log grid needs LO, HI > 0, got {text!r}")
    values = np.geomspace(lo, hi, n) if log else np.linspace(lo, hi, n)
    return name, [float(v) for v in values]


def expand(name, value) -> dict:
    """The FMU parameters a map's NAME sets: damper.K sets damper_x.K and damper_y.K."""
    if name.startswith("damper."):
        key = name.split(".", 1)[1]
        return {f"damper_x.{key}": value, f"damper_y.{key}": value}
    return {name: value}


def contact_values(args) -> dict:
    """The contact parameters of the run: the options given, else `CONTACT`; refused if the
    FMU lacks one of them (an FMU built before the contact options)."""
    chosen = {name: (default if getattr(args, name, None) is None else getattr(args, name))
              for name, default in CONTACT.items()}
    chosen["creep_law"] = int(chosen["creep_law"])
    missing = sorted(set(chosen) - set(start_values(args.fmu)))
    if missing:
        raise UsageError(f"{args.fmu} has no parameter {', '.join(missing)}: rebuild it "
                         "(scripts/build_fmu.sh)")
    return chosen


SCHEDULERS = {"local": "a pool of worker processes on this machine",
              "dask": "a dask.distributed LocalCluster on this machine",
              "serial": "in this process"}
"""The schedulers by name; any other --scheduler is the address of a running dask scheduler."""


def describe(scheduler: str, workers: int) -> str:
    """Where the tasks run, for the reports."""
    if scheduler == "local":
        return f"{workers} worker processes"
    if scheduler == "dask":
        return f"{workers} dask workers (LocalCluster)"
    return scheduler
