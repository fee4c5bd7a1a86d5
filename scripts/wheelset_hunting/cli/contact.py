"""Hunting beyond the paper's small motions (issue 12): saturated creep and a flange.

Writes OUT/critical_speed_contact.csv (v_linear, and v_nonlinear, the lowest speed of a
stable hunting cycle), bifurcation diagrams with stable and unstable branches, and
OUT/report_contact.md. By default the hunting branch is continued on the FMU (folds and
unstable cycles exact, `--method continuation`); `--method simulation` finds the same speeds
by settling runs and bisection, the cross-check.
Example: wheelset-hunting contact --out out/contact --chi 100
"""

from __future__ import annotations

from wheelset_hunting.cli.common import finite, method_argument, name_list
from wheelset_hunting.cli.study import common_options, default, options
from wheelset_hunting.study.options import CONTACT, CONTACT_LAWS


def add_arguments(parser):
    # The contact's values are checked by the FMU (their ranges are its own) before any run.
    common_options(parser, limits=False)
    method_argument(parser)
    parser.add_argument("--laws", type=name_list, default=default("laws"),
                        help="damper laws, comma-separated (default: " + ",".join(CONTACT_LAWS) + ")")
    parser.add_argument("--creep-law", type=int, choices=[0, 1], default=default("creep_law"),
                        help="0: linear creep (eq. 1), 1: saturated, Johnson-Vermeulen "
                             f"(default: {CONTACT['creep_law']})")
    parser.add_argument("--mu", type=finite, default=default("mu"),
                        help=f"friction coefficient of the saturated creep (default: {CONTACT['mu']:g})")
    parser.add_argument("--flange-stiffness", type=finite, default=default("flange_stiffness"),
                        help="flange stiffness k0 in N/m, 0: no flange "
                             f"(default: {CONTACT['flange_stiffness']:g})")
    parser.add_argument("--flange-clearance", type=finite, default=default("flange_clearance"),
                        help=f"flange clearance delta in m (default: {CONTACT['flange_clearance']:g})")


def run(args):
    from wheelset_hunting.study.checks import check_contact

    check_contact(args)  # before the heavy imports: a refusal comes at once
    from wheelset_hunting.study.contact import contact_study

    return contact_study(options(args))
