"""The hunting study: reproduce the paper's Figs. 4-15 from the wheelset FMU.

Computes the critical speeds by every method and writes OUT/report.md, the PNG figures,
OUT/critical_speed.csv and the Parquet/CSV tables. Its relatives: `wheelset-hunting map`
(the critical speed over a grid of parameters, with a heat map) and `wheelset-hunting contact`
(saturated creep and a flange, issue 12).

Runs go to a pool of --workers processes on this machine unless --scheduler says 'dask' (a
dask.distributed LocalCluster, with its dashboard), gives the address of an existing dask
cluster, or says 'serial' (in this process). Every finished task is
cached in OUT/cache: an interrupted run resumes where it stopped.
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting.cli.common import (count, field_default, float_list, fmu_argument,
                                         method_argument, number_argument, positive)
from wheelset_hunting.study.options import DEFAULT_CHI, Options


def default(name):
    return field_default(Options, name)


def chi_text(chis) -> str:
    return ",".join(f"{c:g}" for c in chis)


def common_options(parser, limits=True, chi_default=DEFAULT_CHI):
    """Options shared by the reproduction, the map and (without the limits) the contact study."""
    parser.add_argument("--out", type=Path, required=True, help="output folder (required)")
    parser.add_argument("--chi", type=float_list, default=default("chi"),
                        help="creep coefficients, comma-separated (default: "
                             f"{chi_text(chi_default)})")
    fmu_argument(parser, default("fmu"), "the wheelset .fmu")
    if limits:
        limit_options(parser)
    # The FMU decides what a speed may be (its range of v, checked before any sweep); the
    # study, how high it sweeps.
    number_argument(parser, "--top-speed", default("top_speed"),
                    "top speed of every sweep in m/s, within the FMU's range of v; 'inf' in the "
                    "results means not reached up to it", type=positive)
    number_argument(parser, "--sweep-step", default("sweep_step"),
                    "speed step of the bifurcation sweeps in m/s", type=positive)
    parser.add_argument("--scheduler", default=default("scheduler"),
                        help="'local' (a pool of worker processes), 'dask' (a dask LocalCluster), "
                             "'serial' (in this process), or the address of a running dask "
                             "scheduler, tcp://host:8786 (default: %(default)s)")
    number_argument(parser, "--workers", default("workers"), "local worker processes",
                    type=count)
    parser.add_argument("--cache", type=Path, default=default("cache"),
                        help="cache folder (default: OUT/cache)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def limit_options(parser):
    """The amplitude and force limits of the reproduction and the map."""
    number_argument(parser, "--amplitude-limit", default("amplitude_limit"),
                    "limit of the steady amplitude of y in mm, the flange clearance",
                    type=positive)
    parser.add_argument("--axle-load", type=positive, default=default("axle_load"),
                        help="axle load P in N for Prud'homme's limit 10 kN + P/3 (default: "
                             "the FMU's start value of Q)")
    parser.add_argument("--force-limit", type=positive, default=default("force_limit"),
                        help="limit of |Y| in N (default: Prud'homme's 10 kN + P/3)")


def options(args) -> Options:
    """The parsed arguments as the study's Options."""
    return Options(**vars(args))


def add_arguments(parser):
    common_options(parser)
    method_argument(parser)


def run(args):
    from wheelset_hunting.study.checks import check_study

    check_study(args)  # before the heavy imports: a refusal comes at once
    from wheelset_hunting.study import reproduction

    return reproduction.reproduce(options(args))
