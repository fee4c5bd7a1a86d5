"""The computations behind the reproduction of the paper: which runs are needed for which
figure, in two stages (the critical speeds first, since the regimes of Figs. 4-6 and 8-15
are taken at them), and the tables that come out.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from wheelset_hunting.laws import LAWS, V_300, law_values
from wheelset_hunting.study import analysis as an

LAW_ORDER = ["none", "linear", "power", "power_alpha0", "displacement"]
LABELS = {
    "none": "no damper",
    "linear": "linear viscous (eq. 5)",
    "power": "power law, alpha = 1 (parameter list)",
    "power_alpha0": "power law, alpha = 0 (eq. 6)",
    "displacement": "displacement-dependent (eps = 1)",
}
FIGURE_CHI = [50.0, 100.0, 400.0]
HISTORY_CHI = 100.0
CSV_HEADER = ["law", "chi", "v_linear", "v_formula8", "v_formula8_approx", "v_sim",
              "v_amplitude_limit", "v_force_limit", "method", "v_nonlinear", "branch_points",
              "flow_evaluations", "newton_per_point"]
"""The issue's header, then how the row was found: the method (study.options.METHODS) and,
by continuation, the nonlinear critical speed and the branch's cost (points, flow maps, mean
Newton iterations per point; empty by simulation)."""
TASK_OF_METHOD = {"continuation": "branch", "simulation": "critical"}
"""The study task (study.tasks.TASKS) of each method's critical speeds."""
HARMONIC_CASES = {
    "linear, c = 1e4": dict(c=1e4, a=0.0, alpha=0.0, beta=1.0, eps=0.0),
    "power, alpha = 0, beta = 2": dict(c=0.0, a=1e5, alpha=0.0, beta=2.0, eps=0.0),
    "power, alpha = 1, beta = 2": dict(c=0.0, a=1e5, alpha=1.0, beta=2.0, eps=0.0),
    "displacement (paper), eps = 1": dict(c=500.0, a=6e8, alpha=1.1, beta=2.0, eps=1.0),
    "asymmetric, eps = 0.5, beta = 1.5": dict(c=200.0, a=3e6, alpha=0.7, beta=1.5, eps=0.5),
}
HARMONIC_STROKE = {"y0": 0.002, "omega": 2 * math.pi * 6.0}


def critical_specs(chis, settings: an.Settings):
    """One `critical` task per law and chi, with the whole bifurcation diagram."""
    keys = [(law, float(chi)) for law in LAW_ORDER for chi in chis]
    specs = [{"values": law_values(law, chi), "settings": settings.as_dict(), "bifurcation": True}
             for law, chi in keys]
    return keys, specs


def regime_speed(law: str, result: dict) -> tuple[float, str]:
    """The speed of the 'stable regime' of a law, where Figs. 8-11 and 13-15 look at it:
    linear laws at their critical speed v_sim (the only speed with a steady amplitude, set by
    the initial 5 mm); power laws at their amplitude-limit speed (steady amplitude = the
    limit); the displacement-dependent law at 300 km/h, the paper's speed (no limit reached)."""
    if result["linear_law"] and math.isfinite(result["v_sim"] or math.nan):
        return result["v_sim"], "v_sim"
    if law != "displacement" and math.isfinite(result["v_amplitude_limit"]):
        return result["v_amplitude_limit"], "v_amplitude_limit"
    return V_300, "300 km/h"


def history_speed(law: str, result: dict) -> float:
    """The critical speed around which Figs. 4-6 show time histories."""
    if result["linear_law"]:
        return result["v_sim"]
    v = result["v_amplitude_limit"]
    return v if math.isfinite(v) else result["v_linear"]


def stage_two_specs(crit: dict, chis, settings: an.Settings):
    """The runs of the figures, once the critical speeds are known."""
    s = settings.as_dict()
    histories, cycles = {}, {}
    for law in ["none", "linear", "power", "power_alpha0"]:
        vc = history_speed(law, crit[(law, HISTORY_CHI)])
        for name, factor in (("below", 0.95), ("at", 1.0), ("above", 1.05)):
            histories[("time", law, name)] = {
                "values": law_values(law, HISTORY_CHI), "v": vc * factor, "ic": an.PAPER_IC,
                "t_end": 20.0, "step": 0.01, "abort_above": 0.1}
    for chi in FIGURE_CHI:
        histories[("time", "displacement", chi)] = {
            "values": law_values("displacement", chi), "v": V_300, "ic": an.PAPER_IC,
            "t_end": 20.0, "step": 0.01}
        for law in LAW_ORDER:
            v, _ = regime_speed(law, crit[(law, chi)])
            histories[("spectrum", law, chi)] = {
                "values": law_values(law, chi), "v": v, "ic": an.PAPER_IC,
                "t_end": 40.0, "step": 0.01, "abort_above": 1.0, "outputs": ["y", "psi"]}
    for law in ["linear", "power_alpha0", "displacement"]:
        histories[("phase", law, HISTORY_CHI)] = {
            "values": law_values(law, HISTORY_CHI), "v": V_300, "ic": an.SECOND_IC,
            "t_end": 10.0, "step": 0.002, "abort_above": 0.05}
    for law in LAW_ORDER:
        for chi in sorted(set(map(float, chis)) | set(FIGURE_CHI)):
            v, _ = regime_speed(law, crit[(law, chi)])
            cycles[(law, chi)] = {"values": law_values(law, chi), "v": v, "ic": an.PAPER_IC,
                                  "settings": s}
    return histories, cycles


def harmonic_specs():
    return {name: {"damper": d, **HARMONIC_STROKE} for name, d in HARMONIC_CASES.items()}


def csv_cell(x):
    """CSV cell: '' where a method does not apply, 'inf' where no limit is reached."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    return f"{x:.6g}" if abs(x) < 1e3 else f"{x:.6g}"


def critical_table(crit: dict, chis) -> pd.DataFrame:
    """The machine-readable critical speeds, one row per law and chi, in m/s."""
    rows = []
    for law in LAW_ORDER:
        for chi in chis:
            r = crit[(law, float(chi))]
            rows.append({
                "law": law, "chi": float(chi), "v_linear": r["v_linear"],
                "v_formula8": r["v_formula8"] if r["eq8_applies"] else None,
                "v_formula8_approx": r["v_formula8_approx"] if r["eq8_applies"] else None,
                "v_sim": r["v_sim"], "v_amplitude_limit": r["v_amplitude_limit"],
                "v_force_limit": r["v_force_limit"],
                "method": r.get("method", "simulation"), "v_nonlinear": r.get("v_nonlinear"),
                "branch_points": r.get("points"), "flow_evaluations": r.get("evaluations"),
                "newton_per_point": r.get("newton_mean"),
            })
    return pd.DataFrame(rows, columns=CSV_HEADER)


def write_critical_csv(table: pd.DataFrame, path):
    """Exactly the header of the issue; speeds with 6 significant digits (0.01 m/s and
    better), '' for 'does not apply', 'inf' for 'not reached up to the top speed'."""
    lines = [",".join(CSV_HEADER)]
    for row in table.itertuples(index=False):
        cells = [row.law, f"{row.chi:g}"] + [
            str(getattr(row, c)) if c == "method" else
            (f"{getattr(row, c):.0f}" if c in ("branch_points", "flow_evaluations")
             and pd.notna(getattr(row, c)) else csv_cell(getattr(row, c)))
            for c in CSV_HEADER[2:]]
        lines.append(",".join(cells))
    path.write_text("\n".join(lines) + "\n")


def bifurcation_table(crit: dict) -> pd.DataFrame:
    rows = []
    for (law, chi), r in crit.items():
        for p in r.get("branch") or []:
            if p["kind"] == "HB":
                continue
            rows.append({"law": law, "chi": chi, "direction": "continuation", "v": p["v"],
                         "amplitude_y": p["amplitude_y"], "amplitude_psi": p["amplitude_psi"],
                         "max_Y": p["max_Y"], "frequency": p["frequency"],
                         "status": ("stable" if p["stable"] else "unstable")
                         + (f" {p['kind']}" if p["kind"] else ""), "t_settle": math.nan})
        for direction in ("up", "down"):
            for p in r.get(direction) or []:
                rows.append({"law": law, "chi": chi, "direction": direction, "v": p["v"],
                             "amplitude_y": p["amplitude_y"], "amplitude_psi": p["amplitude_psi"],
                             "max_Y": p["max_Y"], "frequency": p["frequency"],
                             "status": p["status"], "t_settle": p["t"]})
    return pd.DataFrame(rows)


def margins_table(crit: dict, chis) -> pd.DataFrame:
    """The steady motion at 300 km/h and the distance of each limit speed from it."""
    rows = []
    for law in LAW_ORDER:
        for chi in chis:
            r = crit[(law, float(chi))]
            a = r["at_300"]
            rows.append({
                "law": law, "chi": float(chi), "status_300": a["status"],
                "amplitude_y_300_mm": a["amplitude_y"] * 1e3, "max_Y_300_kN": a["max_Y"] / 1e3,
                "v_amplitude_limit": r["v_amplitude_limit"], "v_force_limit": r["v_force_limit"],
                "margin_amplitude_kmh": (r["v_amplitude_limit"] - V_300) * 3.6,
                "margin_force_kmh": (r["v_force_limit"] - V_300) * 3.6,
            })
    return pd.DataFrame(rows)


def cycles_table(cycles: dict, crit: dict) -> pd.DataFrame:
    """Energy per cycle of one lateral damper: measured loop area, and the closed form and eq.
    (7) evaluated at the measured amplitude and frequency of y."""
    from wheelset_hunting.signals import energy_per_cycle, energy_per_cycle_eq7

    rows = []
    for (law, chi), c in cycles.items():
        if "energy_lateral" not in c:
            continue
        d = {k: LAWS[law][f"damper_y.{k}"] for k in ("c", "a", "alpha", "beta", "eps")}
        omega = 2 * math.pi * c["frequency"]
        y0 = c["amplitude_y"]
        eq7 = energy_per_cycle_eq7(**d, y0=y0, omega=omega) if d["beta"] > 0 else math.nan
        speed, how = regime_speed(law, crit[(law, chi)])
        rows.append({
            "law": law, "chi": chi, "v": speed, "regime": how, "amplitude_y_mm": y0 * 1e3,
            "frequency_hz": c["frequency"], "max_Y_kN": c["max_Y"] / 1e3,
            "energy_lateral_J": c["energy_lateral"], "energy_longitudinal_J": c["energy_longitudinal"],
            "energy_closed_form_J": energy_per_cycle(**d, y0=y0, omega=omega),
            "energy_eq7_J": eq7,
            "energy_fmu_all_J": c["energy_fmu_all"],
            "energy_loops_all_J": 2 * (c["energy_lateral"] + c["energy_longitudinal"]),
        })
    return pd.DataFrame(rows).sort_values(["law", "chi"]).reset_index(drop=True)


def spectra_table(histories: dict, results: dict, starts: dict) -> pd.DataFrame:
    """Dominant frequency of y by FFT of the steady part (t >= 10 s), by zero crossings, and
    the frequency of the hunting eigenvalue of the linearisation at the same speed."""
    from wheelset_hunting.signals import frequency

    rows = []
    for key, spec in histories.items():
        if key[0] != "spectrum":
            continue
        _, law, chi = key
        h = results[key]
        steady = h["time"] >= 10.0
        row = {"law": law, "chi": chi, "v": spec["v"], "f_fft_hz": math.nan,
               "f_zero_crossings_hz": math.nan,
               "f_linear_hz": an.hunting_mode({**starts, **spec["values"]}, spec["v"])[1],
               "aborted": h["aborted"]}
        if not h["aborted"] and steady.sum() > 100:
            _, _, f_peak = an.spectrum(h["time"][steady], h["y"][steady])
            row["f_fft_hz"] = f_peak
            row["f_zero_crossings_hz"] = frequency(h["time"][steady], h["y"][steady])
        rows.append(row)
    return pd.DataFrame(rows)


def summary_numbers(crit, chis):
    """A few numbers the report quotes in its text."""
    def col(law, key):
        return np.array([crit[(law, float(c))][key] for c in chis], dtype=float)

    return {law: {k: col(law, k) for k in ("v_linear", "v_amplitude_limit", "v_force_limit")}
            for law in LAW_ORDER}
