"""What the study's commands check before any sweep: the values the user gave, set once on
one instance of the FMU (its own ranges decide, `fmu.check_cases`), and what a map can vary.
Light to import (no pandas, no matplotlib), so that a command refuses bad input at once; the
command line runs these checks, the study's functions take checked options."""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting.errors import UsageError, close_names
from wheelset_hunting.fmu import check_cases, physical_parameters, start_values
from wheelset_hunting.laws import LAWS
from wheelset_hunting.study.options import (CONTACT_LAWS, DEFAULT_CHI, MAP_CHI, contact_values,
                                            expand)


def given_cases(args, chis, base=None) -> dict:
    """The creep coefficients and the top speed the user gave, as values for the FMU to
    check before any sweep (`check_cases`), each on `base`."""
    base = base or {}
    cases = {f"--chi {chi:g}": {**base, "chi": chi} for chi in chis}
    cases[f"--top-speed {args.top_speed:g}"] = {**base, "v": args.top_speed}
    return cases


def unmappable(name: str, fmu) -> str | None:
    """Why a map cannot vary the FMU variable `name` (None if it can): every point is a
    `critical` task, which sets some variables itself."""
    inputs = start_values(fmu, ("input",))
    parameters = start_values(fmu, ("parameter",))
    physical = physical_parameters(fmu)
    if name == "chi":
        return "the creep coefficients are --chi (the map has a row per chi)"
    if name == "v":
        return "the map's results are speeds: each point's sweeps and bisections set v themselves"
    if name in inputs:
        return ("is an input of the FMU, held at its start value in every run (no frame motion, "
                "a straight track)")
    if name in parameters and name not in physical:
        return ("is an initial state: each run of a point starts from the state its measurement "
                "needs (a small seed, the paper's 5 mm at 300 km/h, the cycle of the speed before), "
                "so a grid of it would vary nothing")
    if not set(expand(name, 0.0)) <= set(physical):
        dampers = {f"damper.{n.split('.', 1)[1]}" for n in physical if n.startswith("damper_x.")}
        return (f"is not a parameter of {Path(fmu).name}"
                + close_names(name, [*physical, *dampers, *inputs]))
    return None


def map_grid(args) -> tuple[list[str], list[list[float]]]:
    """The names and the values of the map's --param options; a UsageError names one that
    cannot be mapped, one given twice, or more than the heat map's two axes."""
    if len(args.param) > 2:
        raise UsageError(f"--param given {len(args.param)} times: the heat map has two axes, "
                         "give it once or twice")
    mapped = {}
    for name, _ in args.param:
        why = unmappable(name, args.fmu)
        if why:
            raise UsageError(f"--param {name}: {why}")
        for target in expand(name, 0.0):
            if target in mapped:
                raise UsageError(f"--param {name}: {target} is mapped twice "
                                 f"(also by --param {mapped[target]})")
            mapped[target] = name
    return [p[0] for p in args.param], [p[1] for p in args.param]


def check_study(args):
    """`wheelset-hunting study`: the creep coefficients and the top speed."""
    check_cases(args.fmu, given_cases(args, args.chi or DEFAULT_CHI))


def check_map(args):
    """`wheelset-hunting map`: the grid, then each of its values on the base law."""
    names, grids = map_grid(args)
    cases = given_cases(args, args.chi or MAP_CHI, LAWS[args.law])
    cases.update({f"--param {name}={value:g}": {**LAWS[args.law], **expand(name, value)}
                  for name, grid in zip(names, grids) for value in grid})
    check_cases(args.fmu, cases)


def contact_laws(args) -> list[str]:
    """The contact study's damper laws: --laws (known ones, each once), else CONTACT_LAWS."""
    laws = args.laws or CONTACT_LAWS
    for law in laws:
        if law not in LAWS:
            raise UsageError(f"--laws: unknown law {law!r}; the laws are {', '.join(sorted(LAWS))}"
                             + close_names(law, LAWS))
    if len(set(laws)) < len(laws):
        raise UsageError(f"--laws: a law given twice in {','.join(laws)}")
    return laws


def check_contact(args):
    """`wheelset-hunting contact`: the laws, each contact option alone (so that a refusal
    names the option at fault), then the creep coefficients and top speed with the contact."""
    contact_laws(args)
    contact = contact_values(args)
    cases = {f"--{name.replace('_', '-')} {value:g}": {name: value}
             for name, value in contact.items()}
    check_cases(args.fmu, {**cases, **given_cases(args, args.chi or DEFAULT_CHI, contact)})
