#!/usr/bin/env python3
"""The bogie as an SSP 1.0 file (wheelset_hunting.bogie_ssp): write it, check it against the
schema, and run it with libcosim, fmpy's SSP runner and the fmpy masters.

    .venv/bin/python scripts/bogie_ssp.py                 # write out/bogie/bogie.ssp
    .venv/bin/python scripts/bogie_ssp.py --validate      # ... and check it against the XSD
    .venv/bin/python scripts/bogie_ssp.py --compare       # ... and every master's error table

--compare runs scripts/compare_masters.py's table (wheelset_hunting.master_table) with the
FMUs and speed given here.
"""

import argparse
from pathlib import Path

from wheelset_hunting import bogie_ssp as bs
from wheelset_hunting import master_table
from wheelset_hunting.coupling import BOGIE_SPEED
from wheelset_hunting.laws import PAPER_Y0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=bs.DEFAULT_SSP)
    parser.add_argument("--wheelset-fmu", type=Path, default=bs.DEFAULT_WHEELSET)
    parser.add_argument("--frame-fmu", type=Path, default=bs.DEFAULT_FRAME)
    parser.add_argument("--no-frame", action="store_true",
                        help="the two wheelsets alone, unconnected (no frame FMU)")
    parser.add_argument("--v", type=float, default=BOGIE_SPEED)
    parser.add_argument("--front-y0", type=float, default=PAPER_Y0)
    parser.add_argument("--step", type=float, default=1e-3)
    parser.add_argument("--t-end", type=float, default=2.0)
    parser.add_argument("--ssv", choices=("inline", "files"), default="inline")
    parser.add_argument("--validate", action="store_true")
    parser.add_argument("--compare", action="store_true",
                        help="every master (libcosim, fmpy.ssp, Ecos, the fmpy masters, the "
                             "adaptive master) against the monolithic reference: "
                             "scripts/compare_masters.py's table")
    args = parser.parse_args(argv)
    path = bs.write_ssp(args.out, args.wheelset_fmu, None if args.no_frame else args.frame_fmu,
                        v=args.v, front_y0=args.front_y0, step=args.step, t_end=args.t_end,
                        ssv=args.ssv)
    print(f"wrote {path}")
    if args.validate:
        print("valid against the SSP 1.0 schema:", ", ".join(bs.validate(path)))
    if args.compare:
        source, measurements = master_table.measure(
            args.t_end, v=args.v, front_y0=args.front_y0, wheelset_fmu=args.wheelset_fmu,
            frame_fmu=args.frame_fmu)
        print(f"reference: {source}\n")
        print(master_table.markdown(measurements))


if __name__ == "__main__":
    main()
