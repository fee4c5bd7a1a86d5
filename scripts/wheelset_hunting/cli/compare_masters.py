"""Every master of the bogie against the monolithic bogie: error, steps, wall time.

libcosim, fmpy's SSP runner, Ecos, plain, extrapolated and Gauss-Seidel Jacobi and the
adaptive master, each against the monolithic reference, and the largest step of each that
keeps the error under 1% (wheelset_hunting.master_table): the README's table, ~4 min.
Example: wheelset-hunting compare-masters --step 1e-3 --tolerance 1e-4 --masters Jacobi.
With --hunting instead: the adaptive master at 35 m/s over 40 s, the hunting cycle's
amplitude against the reference's.
"""

from __future__ import annotations

from wheelset_hunting import master_table as mt
from wheelset_hunting.bogie_cosim import STEPS
from wheelset_hunting.cli.common import (UsageError, alias, finite, keyword_default, name_list,
                                         number_list, positive)

HUNTING = {name: keyword_default(mt.hunting_cycle, key)
           for name, key in (("v", "v"), ("stop_time", "t_end"), ("tolerance", "tol"))}
"""The defaults of the --hunting run."""
TABLE = {"v": keyword_default(mt.measure, "v"), "stop_time": keyword_default(mt.measure, "t_end"),
         "tolerance": list(keyword_default(mt.measure, "tolerances"))}
"""The defaults of the table."""


def numbers(values) -> str:
    return ",".join(f"{x:g}" for x in values) if isinstance(values, list) else f"{values:g}"


def add_arguments(parser):
    parser.add_argument("--reference", choices=("auto", "fmu", "binary"), default="auto",
                        help="the monolithic reference: build/BogieHunting.fmu, "
                             "target/release/bogie-reference, or auto: the FMU if it is built "
                             "(default: %(default)s)")
    parser.add_argument("--stop-time", type=positive, default=None,
                        help=f"end of every run in s (default: {numbers(TABLE['stop_time'])}; "
                             f"with --hunting {numbers(HUNTING['stop_time'])})")
    parser.add_argument("--v", type=finite, default=None,
                        help=f"speed in m/s (default: {numbers(TABLE['v'])}; with --hunting "
                             f"{numbers(HUNTING['v'])})")
    parser.add_argument("--step", type=number_list(positive), default=None,
                        help="communication steps of the fixed-step masters in s, "
                             f"comma-separated (default: {numbers(list(STEPS))})")
    alias(parser, "--steps", dest="step", type=number_list(positive))
    parser.add_argument("--tolerance", type=number_list(positive), default=None,
                        help="tolerances of the adaptive master, comma-separated (default: "
                             f"{numbers(TABLE['tolerance'])}; with --hunting one, "
                             f"{numbers(HUNTING['tolerance'])})")
    alias(parser, "--tols", "--tol", dest="tolerance", type=number_list(positive))
    parser.add_argument("--masters", type=name_list, default=list(mt.FIXED_STEP_MASTERS),
                        help="fixed-step masters, comma-separated (default: all: "
                             + ", ".join(mt.FIXED_STEP_MASTERS) + ")")
    parser.add_argument("--hunting", action="store_true",
                        help="instead of the table: the adaptive master above the critical "
                             "speed, the hunting cycle's amplitude against the reference's")


def run(args):
    import json

    defaults = HUNTING if args.hunting else TABLE
    for name in ("v", "stop_time", "tolerance"):
        if getattr(args, name) is None:
            setattr(args, name, defaults[name])
    if args.hunting:
        tolerance = args.tolerance
        if isinstance(tolerance, list):
            if len(tolerance) != 1:
                raise UsageError("--hunting takes one --tolerance")
            tolerance = tolerance[0]
        cycle = mt.hunting_cycle(args.v, args.stop_time, tol=tolerance, source=args.reference)
        print(json.dumps(cycle, indent=2))
        return
    if not args.masters:
        raise UsageError("--masters names none")

    def progress(m):
        print(f"  {m.master} at {m.setting:g}: error {m.error:.3g}, {m.steps} steps, "
              f"{m.wall_s:.1f} s", flush=True)

    source, measurements = mt.measure(args.stop_time, v=args.v, steps=args.step,
                                      tolerances=args.tolerance, masters=args.masters,
                                      source=args.reference, progress=progress)
    print(f"\nreference: {source}\n")
    print(mt.markdown(measurements))
