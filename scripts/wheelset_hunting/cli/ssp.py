"""The bogie as an SSP 1.0 file: write it, check it against the schema, compare its masters.

Writes the .ssp of wheelset_hunting.bogie_ssp (two wheelset FMUs and the frame FMU with their
connections and parameter values); --validate checks it against the SSP 1.0 XSD; --compare
runs every master (libcosim, fmpy's SSP runner, Ecos, the fmpy masters, the adaptive master)
against the monolithic reference: the table of `wheelset-hunting compare-masters`.
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting import bogie_ssp as bs
from wheelset_hunting.cli.common import (finite, fmu_argument, keyword_default, number_argument,
                                         positive)


def default(name):
    return keyword_default(bs.write_ssp, name)


def add_arguments(parser):
    parser.add_argument("--out", type=Path, default=default("path"),
                        help="the .ssp file to write (default: %(default)s)")
    fmu_argument(parser, default("wheelset_fmu"), "the wheelset .fmu (front and rear)",
                 aliases=("--wheelset-fmu",))
    fmu_argument(parser, default("frame_fmu"), "the bogie-frame .fmu", flag="--frame-fmu")
    parser.add_argument("--no-frame", action="store_true",
                        help="the two wheelsets alone, unconnected (no frame FMU)")
    number_argument(parser, "--v", default("v"), "speed in m/s", type=finite)
    number_argument(parser, "--front-y0", default("front_y0"),
                    "initial lateral displacement of the front wheelset in m", type=finite)
    number_argument(parser, "--step", default("step"),
                    "communication step of the .ssp's default experiment in s",
                    type=positive)
    number_argument(parser, "--stop-time", default("t_end"),
                    "end of the .ssp's default experiment (and of --compare's runs) in s",
                    type=positive, aliases=("--t-end",))
    parser.add_argument("--ssv", choices=("inline", "files"), default=default("ssv"),
                        help="parameter values inside the .ssd or as .ssv files "
                             "(default: %(default)s)")
    parser.add_argument("--validate", action="store_true",
                        help="check the .ssp against the SSP 1.0 schema")
    parser.add_argument("--compare", action="store_true",
                        help="every master against the monolithic reference: the table of "
                             "`wheelset-hunting compare-masters` (minutes)")


def run(args):
    path = bs.write_ssp(args.out, args.fmu, None if args.no_frame else args.frame_fmu,
                        v=args.v, front_y0=args.front_y0, step=args.step, t_end=args.stop_time,
                        ssv=args.ssv)
    print(f"wrote {path}")
    if args.validate:
        print("valid against the SSP 1.0 schema and its FMUs:", ", ".join(bs.validate(path)))
    if args.compare:
        from wheelset_hunting import master_table

        source, measurements = master_table.measure(
            args.stop_time, v=args.v, front_y0=args.front_y0, wheelset_fmu=args.fmu,
            frame_fmu=args.frame_fmu)
        print(f"reference: {source}\n")
        print(master_table.markdown(measurements))
