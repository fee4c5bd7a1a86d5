"""The hunting branch of periodic orbits by numerical continuation on the FMU (issue 27).

From the Hopf point of the centred position (the eigenvalues of the FMU's Jacobian), the
branch of cycles is followed by pseudo-arclength continuation in a parameter (the speed v
unless told otherwise), each cycle found by shooting with one DoStep per period, its
stability from the Floquet multipliers. Prints the Hopf point and its type, the folds, the
nonlinear critical speed (the lowest stable cycle) and where the stable branch crosses the
amplitude and force limits; writes OUT/branch.csv and OUT/branch.png.

Example: wheelset-hunting continue --law none --chi 100 --contact --out out/continuation
"""

from __future__ import annotations

import math
from pathlib import Path

from wheelset_hunting.cli.common import (UsageError, field_default, finite, fmu_argument,
                                         positive)
from wheelset_hunting.laws import LAWS
from wheelset_hunting.paths import OUT, WHEELSET_FMU
from wheelset_hunting.study.settings import Settings


def add_arguments(parser):
    fmu_argument(parser, WHEELSET_FMU, "the FMU (ours: WheelsetHunting, BogieHunting, in "
                 "either edition)")
    parser.add_argument("--out", type=Path, default=OUT / "continuation",
                        help="folder of branch.csv and branch.png (default: %(default)s)")
    parser.add_argument("--law", choices=sorted(LAWS), default="displacement",
                        help="damper law of the paper (default: %(default)s)")
    parser.add_argument("--chi", type=finite, default=None,
                        help="creep coefficient (default: the FMU's)")
    parser.add_argument("--contact", action="store_true",
                        help="the contact study's contact (saturated creep, flange) instead of "
                             "the FMU's (the paper's linear creep)")
    parser.add_argument("--parameter", default="v",
                        help="the continuation parameter: an FMU parameter or input (v, chi, mu, "
                             "damper_y.c, ...), or damper.K for both dampers (default: %(default)s)")
    parser.add_argument("--low", type=finite, default=None,
                        help="lowest value of the parameter (default: the FMU's minimum)")
    parser.add_argument("--high", type=finite, default=None,
                        help="highest value of the parameter (default: the FMU's maximum)")
    parser.add_argument("--speed", type=finite, default=None,
                        help="v [m/s] when the parameter is not v (default: the FMU's)")
    parser.add_argument("--amplitude-limit", type=positive,
                        default=Settings.amplitude_limit * 1e3,
                        help="limit of the amplitude of y [mm] (default: %(default)s)")
    parser.add_argument("--force-limit", type=positive, default=Settings.force_limit,
                        help="limit of the largest |Y| [N] (default: %(default)s)")


def case_values(args, description) -> dict:
    """The law, chi and contact of the run by short name (the FMU's names follow)."""
    from wheelset_hunting.laws import law_values
    from wheelset_hunting.study.options import CONTACT

    values = law_values(args.law, 0.0)
    if args.chi is None:
        del values["chi"]
    else:
        values["chi"] = args.chi
    if args.contact:
        values.update(CONTACT)
    if args.speed is not None:
        values["v"] = args.speed
    return values


def parameter_variables(description, name: str) -> list[str]:
    from wheelset_hunting.continuation import variables_named
    from wheelset_hunting.study.options import expand

    names = []
    for short in expand(name, 0.0):
        names += variables_named(description, short)
    return names


def run(args):
    from wheelset_hunting.continuation import ContinuationSettings, FlowMap, continue_branch
    from wheelset_hunting.fmu import model_description

    if args.low is not None and args.high is not None and args.low >= args.high:
        raise UsageError(f"--low {args.low:g} must be below --high {args.high:g}")
    description = model_description(args.fmu)
    parameter = parameter_variables(description, args.parameter)
    flow = FlowMap(args.fmu, case_values(args, description), parameter)
    flow.parameter_name = args.parameter
    settings = ContinuationSettings(p_min=args.low, p_max=args.high)
    limits = {"amplitude_y": args.amplitude_limit * 1e-3, "max_Y": args.force_limit}
    branch = continue_branch(flow, settings, limits)
    args.out.mkdir(parents=True, exist_ok=True)
    branch.to_csv(args.out / "branch.csv")
    print(summary(branch, args))
    if branch.hopf is not None:
        plot(branch, args, args.out / "branch.png",
             flange=contact_clearance() if args.contact else None)
    print(f"wrote {args.out / 'branch.csv'}" + (f" and {args.out / 'branch.png'}"
                                               if branch.hopf is not None else ""))
    return branch


def contact_clearance():
    from wheelset_hunting.study.options import CONTACT

    return CONTACT["flange_clearance"]


def _speed(x) -> str:
    return f"{x:.4f}" if math.isfinite(x) else "not reached"


def summary(branch, args) -> str:
    p = branch.parameter
    lines = [f"{args.fmu.name}, law {args.law}, chi {args.chi if args.chi is not None else 'FMU default'}"
             f"{', contact' if args.contact else ''}: continuation in {p}"]
    if branch.hopf is None:
        return "\n".join(lines + [f"  {branch.reason}"])
    lines.append(f"  Hopf point: {p} = {branch.hopf.p:.6f}, {branch.hopf.omega / (2 * math.pi):.4f} Hz, "
                 f"{branch.hopf_type}")
    if branch.status == "centre":
        lines.append(f"  {branch.reason}")
    for fold in branch.folds:
        lines.append(f"  fold: {p} = {fold.p:.6f}, amplitude of y {fold.amplitude_y * 1e3:.4f} mm")
    for kind in ("BP", "PD", "NS"):
        for pt in branch.points:
            if pt.kind == kind:
                lines.append(f"  {kind}: {p} = {pt.p:.6f}, amplitude of y {pt.amplitude_y * 1e3:.4f} mm")
    if branch.status != "centre":
        lines.append(f"  nonlinear critical {p} (lowest stable cycle): {_speed(branch.nonlinear_critical())}")
        lines.append(f"  stable branch over {args.amplitude_limit:g} mm from {p} = "
                     f"{_speed(branch.lowest_stable_crossing('amplitude_y', args.amplitude_limit * 1e-3))}")
        lines.append(f"  stable branch over {args.force_limit:g} N from {p} = "
                     f"{_speed(branch.lowest_stable_crossing('max_Y', args.force_limit))}")
    newton = [pt.iterations for pt in branch.points if pt.iterations]
    lines.append(f"  {len(branch.points)} points ({branch.status}: {branch.reason}); "
                 f"{branch.evaluations} flow evaluations, Newton iterations per point "
                 f"{sum(newton) / max(len(newton), 1):.2f} (max {max(newton, default=0)}), "
                 f"{branch.seconds:.2f} s")
    return "\n".join(lines)


def plot(branch, args, path, flange=None):
    """Amplitude of y on a log axis from the smallest amplitude shown; stable solid,
    unstable dashed, folds marked, the equilibrium on the speed axis."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cycles = [pt for pt in branch.points if pt.kind != "HB" and pt.amplitude_y > 0]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    p_hopf = branch.hopf.p
    if cycles:
        bottom = min(pt.amplitude_y for pt in cycles) * 1e3 / 2
        top = max(pt.amplitude_y for pt in cycles) * 1e3 * 1.5
        run = [cycles[0]]
        for pt in cycles[1:] + [None]:
            if pt is not None and pt.stable == run[-1].stable:
                run.append(pt)
                continue
            if pt is not None:
                run.append(pt)  # join the segments
            ax.plot([q.p for q in run], [q.amplitude_y * 1e3 for q in run], "k",
                    ls="-" if run[0].stable else "--", lw=1.4)
            run = [pt] if pt is not None else []
        ax.plot([], [], "k-", label="stable cycles")
        ax.plot([], [], "k--", label="unstable cycles")
        folds = branch.folds
        if folds:
            ax.plot([f.p for f in folds], [f.amplitude_y * 1e3 for f in folds], "rv", ms=7,
                    label="fold " + ", ".join(f"{f.p:.3f}" for f in folds))
        ax.set_yscale("log")
        ax.set_ylim(bottom, top)
    else:
        bottom = 1e-3
        ax.set_yscale("log")
    lo, hi = ax.get_xlim()
    lo, hi = min(lo, p_hopf), max(hi, p_hopf)
    eq_y = ax.get_ylim()[0]
    ax.plot([lo, p_hopf], [eq_y, eq_y], "b-", lw=4, clip_on=False, label="equilibrium stable")
    ax.plot([p_hopf, hi], [eq_y, eq_y], "b--", lw=4, clip_on=False, label="equilibrium unstable")
    ax.plot([p_hopf], [eq_y], "bo", ms=7, clip_on=False, label=f"Hopf {p_hopf:.3f}")
    ax.axhline(args.amplitude_limit, color="g", lw=0.8, ls=":", label=f"{args.amplitude_limit:g} mm limit")
    if flange is not None:
        ax.axhline(flange * 1e3, color="m", lw=0.8, ls="-.", label="flange clearance")
    ax.set_xlim(lo, hi)
    ax.set_xlabel(f"{branch.parameter}" + (" [m/s]" if branch.parameter == "v" else ""))
    ax.set_ylabel("amplitude of y [mm]")
    ax.set_title(f"{args.law}, chi = {args.chi if args.chi is not None else 'FMU default'}"
                 f"{', contact' if args.contact else ''}: {branch.status}")
    ax.legend(fontsize=7, loc="best")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
