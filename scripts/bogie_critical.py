#!/usr/bin/env python3
"""Critical speeds of the monolithic bogie against the single wheelset of the paper, for the
linear viscous and the displacement-dependent primary dampers (wheelset_hunting.bogie_critical,
which states the definitions). Prints the table; writes out/bogie_critical/bogie_critical.csv
and bogie_critical.png.

    .venv/bin/python scripts/bogie_critical.py [--quick] [--chi 50,100] [--out DIR]
    .venv/bin/python scripts/bogie_critical.py --frame cx2=2e5 --no-wheelset
"""

import argparse
import time
from pathlib import Path

from wheelset_hunting import bogie_critical as bc


def frame_value(text):
    name, _, value = text.partition("=")
    return name, float(value)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=bc.OUT / "bogie_critical")
    parser.add_argument("--quick", action="store_true",
                        help="coarse sweeps (5 m/s, downward only), looser bisections, chi = 100")
    parser.add_argument("--chi", type=lambda t: [float(x) for x in t.split(",")], default=None)
    parser.add_argument("--frame", action="append", type=frame_value, default=[],
                        metavar="NAME=VALUE",
                        help="a frame parameter of the bogie (mass, yaw_inertia, a, ky2, cy2, "
                             "kx2, cx2, b2), e.g. --frame cx2=2e5 for secondary yaw dampers")
    parser.add_argument("--no-wheelset", action="store_true",
                        help="the bogie only, without the single wheelset beside it")
    args = parser.parse_args(argv)
    settings = bc.QUICK if args.quick else bc.SETTINGS
    chis = args.chi or ([100.0] if args.quick else list(bc.CHIS))
    started = time.perf_counter()
    rows = bc.run(settings, chis, bc.vehicles(dict(args.frame), not args.no_wheelset), args.out)
    print(bc.markdown_table(rows))
    print(f"\nbogie / single wheelset, m/s; {time.perf_counter() - started:.0f} s; "
          f"{args.out / 'bogie_critical.csv'}")


if __name__ == "__main__":
    main()
