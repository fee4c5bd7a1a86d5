"""The bogie's critical speeds against the single wheelset of the paper.

For the linear viscous and the displacement-dependent primary dampers: by default by
continuation of the hunting branch of BogieHunting.fmu and WheelsetHunting.fmu
(wheelset_hunting.bogie_continuation); with --method simulation by sweeps and bisections of
the Rust reference target/release/bogie-reference (wheelset_hunting.bogie_critical states the
definitions). Prints the table; writes OUT/bogie_critical.csv and OUT/bogie_critical.png.
Examples: wheelset-hunting bogie --quick; wheelset-hunting bogie --frame cx2=2e5 --no-wheelset
"""

from __future__ import annotations

import argparse
from pathlib import Path

from wheelset_hunting import bogie_critical as bc
from wheelset_hunting.cli.common import UsageError, count, finite, float_list, method_argument
from wheelset_hunting.paths import FRAME_FMU, MONOLITHIC_FMU, WHEELSET_FMU


def frame_value(text):
    """NAME=VALUE -> (NAME, float)."""
    name, equals, value = text.partition("=")
    if not (name and equals):
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    return name, finite(value)


def check_values(chis, frame):
    """The Rust reference takes any number: the FMUs of the same models say which values the
    models accept (their declared ranges, then an instance of each)."""
    from wheelset_hunting import units
    from wheelset_hunting.fmu import physical_parameters

    units.description(FRAME_FMU, "frame")
    known = physical_parameters(FRAME_FMU)
    unknown = sorted(set(frame) - set(known))
    if unknown:
        raise UsageError(f"--frame: the frame has no parameter {', '.join(unknown)} "
                         f"(parameters: {', '.join(known)})")
    units.probe({"frame": units.Unit(FRAME_FMU, frame)})
    for chi in chis:
        units.probe({"wheelset": units.Unit(WHEELSET_FMU, {"chi": chi})})


def add_arguments(parser):
    parser.add_argument("--out", type=Path, default=bc.DEFAULT_OUT,
                        help="output folder (default: %(default)s)")
    parser.add_argument("--quick", action="store_true",
                        help="coarse sweeps (5 m/s, downward only), looser bisections, chi = "
                             + ",".join(f"{c:g}" for c in bc.QUICK_CHIS))
    parser.add_argument("--chi", type=float_list, default=None,
                        help="creep coefficients, comma-separated (default: "
                             + ",".join(f"{c:g}" for c in bc.CHIS) + "; with --quick "
                             + ",".join(f"{c:g}" for c in bc.QUICK_CHIS) + ")")
    parser.add_argument("--frame", action="append", type=frame_value, default=[],
                        metavar="NAME=VALUE",
                        help="a frame parameter of the bogie (mass, yaw_inertia, a, ky2, cy2, "
                             "kx2, cx2, b2) over the frame FMU's start value, e.g. --frame "
                             "cx2=2e5 for secondary yaw dampers; repeatable (default: the frame "
                             "FMU's start values)")
    parser.add_argument("--no-wheelset", action="store_true",
                        help="the bogie only, without the single wheelset beside it")
    method_argument(parser)
    parser.add_argument("--workers", type=count, default=2,
                        help="processes of --method continuation, one row each at a time "
                             "(default: %(default)s)")


def run(args):
    import time

    needed_files = ((WHEELSET_FMU, FRAME_FMU, MONOLITHIC_FMU) if args.method == "continuation"
                    else (WHEELSET_FMU, FRAME_FMU, bc.BINARY))
    for needed in needed_files:
        if not needed.is_file():
            raise UsageError(f"{needed} does not exist (scripts/build_fmu.sh and cargo build "
                             "--release --bin bogie-reference build it)")
    settings = bc.QUICK if args.quick else bc.SETTINGS
    chis = args.chi or list(bc.QUICK_CHIS if args.quick else bc.CHIS)
    check_values(chis, dict(args.frame))
    if args.out.exists() and not args.out.is_dir():
        raise UsageError(f"--out {args.out} is a file, not a folder")
    started = time.perf_counter()
    vehicles = bc.vehicles(dict(args.frame), not args.no_wheelset)
    if args.method == "continuation":
        from wheelset_hunting import bogie_continuation

        rows = bogie_continuation.run(settings, chis, vehicles, args.out, args.workers)
    else:
        rows = bc.run(settings, chis, vehicles, args.out)
    print(bc.markdown_table(rows))
    print(f"\nbogie / single wheelset, m/s, by {args.method}; {time.perf_counter() - started:.1f} s; "
          f"{args.out / 'bogie_critical.csv'}")
    return rows
