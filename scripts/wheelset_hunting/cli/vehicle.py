"""The whole vehicle: its critical speeds, its unstable mode and its .ssp of seven FMUs.

On build/VehicleHunting.fmu (a carbody on two bogies of two wheelsets each): the linear
critical speed (the FMU's eigenvalues) for every chi and damper law of the paper, without and
with secondary yaw dampers; the nonlinear ones at --nonlinear-chi for the paper's four laws by
the study's simulation (the continuation cannot follow the vehicle's hunting: its two bogies
make a nearly double Hopf point), and with --continuation also what the continuation finds
(the linear and displacement-dependent laws); a picture of the unstable mode at the linear
critical speed (each body's amplitude and phase); and the vehicle's .ssp (four wheelset, two
frame and one carbody FMU), with --masters run by libcosim, fmpy's simulate_ssp, Ecos and the
adaptive master against VehicleHunting.fmu. Writes OUT/vehicle_linear.csv,
vehicle_nonlinear.csv (vehicle_continuation.csv), mode_*.png, vehicle.ssp (and masters.md).
Example: wheelset-hunting vehicle --chi 50,100,400 --nonlinear-chi 100
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting import bogie_critical as bc
from wheelset_hunting.cli.common import count, number_list, positive
from wheelset_hunting.paths import OUT

DEFAULT_CHI = [50.0 + 25.0 * k for k in range(15)]


def add_arguments(parser):
    parser.add_argument("--out", type=Path, default=OUT / "vehicle",
                        help="output folder (default: %(default)s)")
    parser.add_argument("--chi", type=number_list(positive), default=DEFAULT_CHI,
                        help="creep coefficients of the linear table, comma-separated "
                             "(default: 50 to 400 by 25)")
    parser.add_argument("--nonlinear-chi", type=number_list(positive),
                        default=list(bc.CHIS),
                        help="creep coefficients of the nonlinear critical speeds, "
                             "comma-separated (default: the bogie's table's, "
                             + ",".join(f"{c:g}" for c in bc.CHIS) + ")")
    parser.add_argument("--no-nonlinear", action="store_true",
                        help="no nonlinear critical speeds (the linear table, the modes and "
                             "the .ssp only)")
    parser.add_argument("--continuation", action="store_true",
                        help="also continue the hunting branch of the linear and "
                             "displacement-dependent laws (vehicle_continuation.csv)")
    parser.add_argument("--workers", type=count, default=2,
                        help="processes for the nonlinear rows (default: %(default)s)")
    parser.add_argument("--masters", action="store_true",
                        help="also run the .ssp in every master against VehicleHunting.fmu "
                             "(~40 s)")
    parser.add_argument("--v", type=positive, default=None,
                        help="speed of the masters' runs in m/s (default: the bogie's 30)")


def run(args):
    import pandas as pd

    from wheelset_hunting import master_table, vehicle
    from wheelset_hunting import vehicle_critical as vc
    from wheelset_hunting.coupling import BOGIE_SPEED

    v = BOGIE_SPEED if args.v is None else args.v
    args.out.mkdir(parents=True, exist_ok=True)
    linear = vc.linear_table(args.chi)
    pd.DataFrame(linear).to_csv(args.out / "vehicle_linear.csv", index=False)
    print("law           chi   v_linear  with yaw dampers [m/s]")
    for row in linear:
        print(f"{row['law']:12s} {row['chi']:5g} {row['v_linear']:9.3f} "
              f"{row['v_linear_yaw_dampers']:9.3f}")
    if not args.no_nonlinear:
        rows = vc.simulated_table(args.nonlinear_chi, workers=args.workers)
        pd.DataFrame(rows).to_csv(args.out / "vehicle_nonlinear.csv", index=False)
        print("nonlinear, by simulation: law  chi  yaw dampers  v_linear  v_cycle  "
              "v_amplitude_limit  v_force_limit  v_nonlinear [m/s]")
        for r in rows:
            print(f"{r['law']:12s} {r['chi']:5g} {'yes' if r['yaw_dampers'] else 'no ':3s} "
                  + " ".join(f"{r[k]:8.3f}" for k in ("v_linear", "v_cycle", "v_amplitude_limit",
                                                       "v_force_limit", "v_nonlinear")))
    continued = []
    for chi in args.nonlinear_chi if args.continuation else []:
        for law in vc.NONLINEAR_LAWS:
            for yaw in (False, True):
                r = vc.nonlinear_row(law, chi, yaw, bc.SETTINGS)
                continued.append({"law": law, "chi": chi, "yaw_dampers": int(yaw),
                                  **{k: getattr(r, k) for k in
                                     ("v_linear", "v_cycle", "v_amplitude_limit",
                                      "v_force_limit", "v_nonlinear", "status_300kmh")},
                                  "note": getattr(r, "note", "")})
                print(f"continuation, {law} chi {chi:g}{', yaw dampers' if yaw else ''}: "
                      f"v_linear {r.v_linear:.3f}, v_nonlinear {r.v_nonlinear:.3f} m/s"
                      + (f" ({r.note})" if getattr(r, "note", "") else ""))
    if continued:
        pd.DataFrame(continued).to_csv(args.out / "vehicle_continuation.csv", index=False)
    for yaw in (False, True):
        shape = vc.mode_shape("displacement", 100.0, yaw)
        name = "mode_yaw_dampers.png" if yaw else "mode.png"
        vc.plot_mode(shape, "Displacement-dependent dampers, chi = 100"
                     + (", yaw dampers" if yaw else ""), args.out / name)
    ssp = vehicle.write_ssp(args.out / "vehicle.ssp", v=v)
    print(f"wrote {args.out / 'vehicle_linear.csv'}, mode.png, mode_yaw_dampers.png and {ssp}")
    if args.masters:
        table = master_table.markdown(vehicle.measure(v=v))
        (args.out / "masters.md").write_text(table)
        print(table)

