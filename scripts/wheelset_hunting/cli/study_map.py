"""The critical speed over a grid of damper (or any FMU) parameters, with a heat map.

Example: wheelset-hunting map --out out/map --law displacement --chi 100
--param damper_y.a=1e8:1e9:5:log --param damper_y.alpha=0.8:1.4:4
"""

from __future__ import annotations

from wheelset_hunting.cli.common import method_argument
from wheelset_hunting.cli.study import common_options, default, options
from wheelset_hunting.laws import LAWS
from wheelset_hunting.study.options import MAP_CHI, parse_param

CRITERIA = ["v_limit", "v_amplitude_limit", "v_force_limit", "v_linear", "v_sim"]


def add_arguments(parser):
    common_options(parser, chi_default=MAP_CHI)
    method_argument(parser)
    parser.add_argument("--law", choices=sorted(LAWS), default=default("law"),
                        help="the base law whose parameters --param overrides (default: %(default)s)")
    parser.add_argument("--param", type=parse_param, action="append", required=True,
                        metavar="NAME=LO:HI:N[:log]",
                        help="a grid of an FMU parameter (damper_y.a, damper_x.c, ky, ...) or of "
                             "damper.K for both dampers, N values from LO to HI (log: geometric); "
                             "give it once or twice (required)")
    parser.add_argument("--criterion", default=default("criterion"), choices=CRITERIA,
                        help="what the heat map shows; v_limit = min(v_amplitude_limit, "
                             "v_force_limit) (default: %(default)s)")


def run(args):
    from wheelset_hunting.study.checks import check_map

    check_map(args)  # before the heavy imports: a refusal comes at once
    from wheelset_hunting.study import reproduction

    return reproduction.parameter_map(options(args))
