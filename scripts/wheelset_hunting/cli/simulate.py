"""Simulate the wheelset FMU from fmpy and summarise the hunting motion.

With no options: the paper's default case (displacement-dependent dampers, the FMU's start
values of v and chi, y(0) = 5 mm, 20 s at 1 ms communication steps). Prints the steady
hunting amplitude and frequency over the last quarter of the run and writes a plot of y and
psi to OUT/LAW_vV_chiCHI.png.
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting.cli.common import alias, finite, fmu_argument, positive
from wheelset_hunting.laws import LAWS
from wheelset_hunting.paths import WHEELSET_FMU


def add_arguments(parser):
    fmu_argument(parser, WHEELSET_FMU, "the wheelset .fmu")
    parser.add_argument("--out", type=Path, default=Path("out"),
                        help="folder for the plot (default: %(default)s)")
    parser.add_argument("--law", choices=sorted(LAWS), default="displacement",
                        help="damper law of section 3 (default: %(default)s)")
    parser.add_argument("--v", type=finite, default=None,
                        help="speed in m/s (default: the FMU's start value of v)")
    parser.add_argument("--chi", type=finite, default=None,
                        help="creep coefficient (default: the FMU's start value of chi)")
    parser.add_argument("--stop-time", type=positive, default=20.0,
                        help="end of the run in s (default: %(default)s)")
    alias(parser, "--t-end", dest="stop_time", type=positive)
    parser.add_argument("--step", type=positive, default=1e-3,
                        help="communication (output) step in s (default: %(default)s)")


def run(args):
    import fmpy
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from wheelset_hunting.cli.common import UsageError
    from wheelset_hunting.fmu import check_cases
    from wheelset_hunting.fmu import start_values as fmu_defaults
    from wheelset_hunting.signals import amplitude, frequency, steady_window

    defaults = fmu_defaults(args.fmu)
    args.v = defaults["v"] if args.v is None else args.v
    args.chi = defaults["chi"] if args.chi is None else args.chi

    if args.step > args.stop_time:
        raise UsageError(f"--step {args.step:g} is longer than the run, --stop-time {args.stop_time:g}")
    start_values = {"v": args.v, "chi": args.chi, **LAWS[args.law]}
    # The FMU's own ranges decide; fmpy's simulate_fmu would only say "status 3 (error)".
    check_cases(args.fmu, {f"--v {args.v:g}": {**LAWS[args.law], "v": args.v},
                           f"--chi {args.chi:g}": {**LAWS[args.law], "chi": args.chi}})
    result = fmpy.simulate_fmu(
        str(args.fmu),
        start_values=start_values,
        stop_time=args.stop_time,
        output_interval=args.step,
        output=["y", "psi", "Y", "E_diss", "v_crit_linear", "v_c_formula8"],
    )
    t = result["time"]
    steady = steady_window(t, 0.75 * args.stop_time)
    amp_y = amplitude(result["y"][steady])
    amp_psi = amplitude(result["psi"][steady])
    freq = frequency(t[steady], result["y"][steady])
    print(f"law={args.law} v={args.v} m/s ({args.v * 3.6:.1f} km/h) chi={args.chi}")
    print(f"linear critical speed (eigenvalues): {result['v_crit_linear'][-1]:.3f} m/s; eq. (8): {result['v_c_formula8'][-1]:.3f} m/s")
    print(f"steady hunting (t >= {0.75 * args.stop_time:g} s): amplitude y = {amp_y * 1e3:.4f} mm, "
          f"psi = {amp_psi * 1e3:.4f} mrad, frequency = {freq:.4f} Hz")
    print(f"max |Y| = {abs(result['Y'][steady]).max() / 1e3:.3f} kN, dissipated energy E_diss = {result['E_diss'][-1]:.2f} J")

    args.out.mkdir(parents=True, exist_ok=True)
    fig, (ax_y, ax_psi) = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
    ax_y.plot(t, result["y"] * 1e3)
    ax_y.set_ylabel("y [mm]")
    ax_psi.plot(t, result["psi"] * 1e3, color="tab:red")
    ax_psi.set_ylabel("psi [mrad]")
    ax_psi.set_xlabel("t [s]")
    ax_y.set_title(f"Wheelset hunting, {args.law} dampers, v = {args.v} m/s, chi = {args.chi}")
    for ax in (ax_y, ax_psi):
        ax.grid(True, alpha=0.3)
    path = args.out / f"{args.law}_v{args.v:g}_chi{args.chi:g}.png"
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"plot written to {path}")
