#!/usr/bin/env python3
"""The hunting study: reproduces the paper's Figs. 4-15 from the wheelset FMU, computes the
critical speeds by every method, and maps the critical speed over damper parameters.

  study.py --out DIR [--chi 50,75,...]     reproduce the paper: DIR/report.md, PNG figures,
                                           DIR/critical_speed.csv and Parquet/CSV tables
  study.py map --out DIR --param NAME=LO:HI:N[:log] --param ...
                                           critical speed over a grid of your parameters,
                                           with a heat map (study.py map --help)
  study.py contact --out DIR [--chi 100]   saturated creep and flange (issue 12): linear and
                                           nonlinear critical speeds, bifurcation diagrams
                                           with unstable cycles (study.py contact --help)

Runs go to a dask.distributed LocalCluster (--workers processes) unless --scheduler gives the
address of an existing cluster, or 'serial' runs them in this process. Every finished task is
cached in DIR/cache: an interrupted run resumes where it stopped.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from wheelset_hunting.laws import LAWS
from wheelset_hunting.paths import WHEELSET_FMU
from wheelset_hunting.study import reproduction as study
from wheelset_hunting.study.contact import CONTACT, CONTACT_LAWS, contact_study
from wheelset_hunting.study.reproduction import DEFAULT_CHI


def float_list(text):
    return [float(x) for x in text.split(",") if x.strip()]


def common_options(parser, limits=True):
    """Options shared by the reproduction, the map and (without the limits) the contact study."""
    parser.add_argument("--out", type=Path, required=True, help="output folder")
    parser.add_argument("--chi", type=float_list, default=None,
                        help="creep coefficients, comma-separated (default: 15 values "
                             + ",".join(f"{c:g}" for c in DEFAULT_CHI) + ")")
    parser.add_argument("--fmu", type=Path, default=WHEELSET_FMU, help="the .fmu (default: %(default)s)")
    if limits:
        limit_options(parser)
    parser.add_argument("--top-speed", type=float, default=150.0,
                        help="top speed of every sweep in m/s; 'inf' means no limit up to it (default: %(default)s)")
    parser.add_argument("--sweep-step", type=float, default=2.0,
                        help="speed step of the bifurcation sweeps in m/s (default: %(default)s)")
    parser.add_argument("--scheduler", default="local",
                        help="'local' (a LocalCluster, default), 'serial' (no dask), or the address of a running dask scheduler (tcp://host:8786)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default: %(default)s)")
    parser.add_argument("--cache", type=Path, default=None, help="cache folder (default: OUT/cache)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def limit_options(parser):
    """The amplitude and force limits of the reproduction and the map."""
    parser.add_argument("--amplitude-limit", type=float, default=5.0,
                        help="limit of the steady amplitude of y in mm (default: %(default)s, flange clearance)")
    parser.add_argument("--axle-load", type=float, default=None,
                        help="axle load P in N for Prud'homme's limit 10 kN + P/3 (default: the FMU's Q)")
    parser.add_argument("--force-limit", type=float, default=None,
                        help="limit of |Y| in N (default: Prud'homme, 10 kN + P/3 = 35 kN for P = 75 kN)")


def map_main(argv):
    parser = argparse.ArgumentParser(
        prog="study.py map",
        description="Critical speed over a grid of damper (or any FMU) parameters, with a heat "
                    "map. Example: study.py map --out out/map --law displacement --chi 100 "
                    "--param damper_y.a=1e8:1e9:5:log --param damper_y.alpha=0.8:1.4:4")
    common_options(parser)
    parser.add_argument("--law", choices=sorted(LAWS), default="displacement",
                        help="the base law whose parameters --param overrides (default: %(default)s)")
    parser.add_argument("--param", type=study.parse_param, action="append", required=True,
                        help="NAME=LO:HI:N[:log]; NAME an FMU parameter (damper_y.a, damper_x.c, ky, ...) "
                             "or damper.K for both dampers; give it once or twice")
    parser.add_argument("--criterion", default="v_limit",
                        choices=["v_limit", "v_amplitude_limit", "v_force_limit", "v_linear", "v_sim"],
                        help="what the heat map shows; v_limit = min(amplitude, force) (default)")
    args = parser.parse_args(argv)
    return study.parameter_map(study.Options(**vars(args)))


def contact_main(argv):
    parser = argparse.ArgumentParser(
        prog="study.py contact",
        description="Hunting beyond the paper's small motions (issue 12): saturated creep and a "
                    "flange. Writes critical_speed_contact.csv (v_linear, and v_nonlinear, the "
                    "lowest speed of a stable hunting cycle), bifurcation diagrams with stable and "
                    "unstable branches, and report_contact.md. Example: study.py contact --out "
                    "out/contact --chi 100")
    common_options(parser, limits=False)
    parser.add_argument("--laws", type=lambda t: [x for x in t.split(",") if x], default=None,
                        help="damper laws, comma-separated (default: " + ",".join(CONTACT_LAWS) + ")")
    parser.add_argument("--creep-law", type=int, choices=[0, 1], default=None,
                        help=f"0: linear creep (eq. 1), 1: saturated, Johnson-Vermeulen (default: {CONTACT['creep_law']})")
    parser.add_argument("--mu", type=float, default=None,
                        help=f"friction coefficient of the saturated creep (default: {CONTACT['mu']:g})")
    parser.add_argument("--flange-stiffness", type=float, default=None,
                        help=f"flange stiffness k0 in N/m, 0: no flange (default: {CONTACT['flange_stiffness']:g})")
    parser.add_argument("--flange-clearance", type=float, default=None,
                        help=f"flange clearance delta in m (default: {CONTACT['flange_clearance']:g})")
    args = parser.parse_args(argv)
    return contact_study(study.Options(**vars(args)))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] == "map":
        return map_main(argv[1:])
    if argv and argv[0] == "contact":
        return contact_main(argv[1:])
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    common_options(parser)
    return study.reproduce(study.Options(**vars(parser.parse_args(argv))))


if __name__ == "__main__":
    main()
