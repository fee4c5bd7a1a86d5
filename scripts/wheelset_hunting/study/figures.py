"""The figures of the study, as PNG files. Each function takes results already computed and
returns the file name it wrote, so that the report can link it."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from wheelset_hunting.study import analysis as an  # noqa: E402
from wheelset_hunting.study.paper import FIGURE_CHI, LABELS, LAW_ORDER  # noqa: E402

COLORS = {"none": "tab:gray", "linear": "tab:blue", "power": "tab:orange",
          "power_alpha0": "tab:red", "displacement": "tab:green"}


def _save(fig, out, name):
    fig.tight_layout()
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name


def time_histories(out, number, law, runs, specs):
    """Figs. 4-6: y and psi at 0.95, 1 and 1.05 times the law's critical speed, chi = 100."""
    fig, axes = plt.subplots(3, 2, figsize=(11, 7.5), sharex=True)
    for row, name in enumerate(("below", "at", "above")):
        h, spec = runs[name], specs[name]
        for col, (signal, unit) in enumerate((("y", "mm"), ("psi", "mrad"))):
            ax = axes[row, col]
            ax.plot(h["time"], h[signal] * 1e3, lw=0.8, color=COLORS[law])
            title = f"{signal}, v = {spec['v']:.2f} m/s ({name} critical)"
            if h["aborted"]:
                title += ", stopped at |y| > 100 mm"
            ax.set_title(title, fontsize=9)
            ax.set_ylabel(f"{signal} [{unit}]")
            ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle(f"Fig. {number}: {LABELS[law]}, chi = 100, y(0) = 5 mm")
    return _save(fig, out, f"fig{number}_time_{law}.png")


def displacement_at_300(out, runs):
    """Fig. 7: the displacement-dependent law at 300 km/h for chi = 50, 100, 400."""
    fig, axes = plt.subplots(len(runs), 2, figsize=(11, 7.5), sharex=True)
    for row, (chi, h) in enumerate(runs.items()):
        for col, (signal, unit) in enumerate((("y", "mm"), ("psi", "mrad"))):
            ax = axes[row, col]
            ax.plot(h["time"], h[signal] * 1e3, lw=0.8, color=COLORS["displacement"])
            ax.set_title(f"{signal}, chi = {chi:g}", fontsize=9)
            ax.set_ylabel(f"{signal} [{unit}]")
            ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle("Fig. 7: displacement-dependent dampers at v = 83.33 m/s (300 km/h)")
    return _save(fig, out, "fig7_time_displacement_300kmh.png")


def spectra(out, number, law, runs, specs):
    """Figs. 8-11: amplitude spectra of y (steady part, t >= 10 s) for chi = 50, 100, 400."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for chi in FIGURE_CHI:
        h = runs[chi]
        if h["aborted"]:
            continue
        steady = h["time"] >= 10.0
        f, spec, f_peak = an.spectrum(h["time"][steady], h["y"][steady])
        ax.plot(f, spec * 1e3, lw=1,
                label=f"chi = {chi:g}, v = {specs[chi]['v']:.2f} m/s, peak {f_peak:.3f} Hz")
    ax.set_xlim(0, 15)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("amplitude of y [mm]")
    ax.set_title(f"Fig. {number}: amplitude spectra, {LABELS[law]}")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, out, f"fig{number}_spectrum_{law}.png")


def phase_planes(out, runs):
    """Fig. 12: orbits (y, yd) and (psi, psid) from y = 5 mm, yd = 0.05 m/s, psi = 5 mrad,
    psid = 0.05 rad/s, at 300 km/h and chi = 100."""
    fig, axes = plt.subplots(len(runs), 2, figsize=(10, 3.4 * len(runs)))
    for row, (law, h) in enumerate(runs.items()):
        for col, (x, xd, unit) in enumerate((("y", "yd", "mm"), ("psi", "psid", "mrad"))):
            ax = axes[row, col]
            ax.plot(h[x] * 1e3, h[xd] * 1e3, lw=0.6, color=COLORS[law])
            ax.set_xlabel(f"{x} [{unit}]")
            ax.set_ylabel(f"{xd} [{unit}/s]")
            note = " (unbounded, stopped at |y| > 50 mm)" if h["aborted"] else ""
            ax.set_title(f"{LABELS[law]}{note}", fontsize=9)
            ax.grid(alpha=0.3)
    fig.suptitle("Fig. 12: phase-plane orbits, v = 83.33 m/s, chi = 100")
    return _save(fig, out, "fig12_phase_planes.png")


def _panel_per_law(laws, draw, xlabel, ylabel, legend_size, title):
    """A row of panels, one per law, each drawn by `draw(ax, law)`, labelled and titled by
    its law; the figure, titled `title`."""
    fig, axes = plt.subplots(1, len(laws), figsize=(4.2 * len(laws), 4))
    for ax, law in zip(axes, laws):
        draw(ax, law)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(LABELS[law], fontsize=9)
        ax.legend(fontsize=legend_size)
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    return fig


def loops(out, cycles, laws):
    """Fig. 13: force-stroke loops of the lateral damper in the stable regime, chi = 50,
    100, 400."""
    def draw(ax, law):
        for chi in FIGURE_CHI:
            c = cycles[(law, chi)]
            if "loop" not in c:
                continue
            ax.plot(c["loop"]["y"] * 1e3, c["loop"]["Fy"] / 1e3, lw=1, label=f"chi = {chi:g}")

    fig = _panel_per_law(laws, draw, "stroke y [mm]", "Fy [kN]", 8,
                         "Fig. 13: force-displacement loops of the lateral damper (stable regimes)")
    return _save(fig, out, "fig13_loops.png")


def energy(out, table):
    """Fig. 14a: energy per cycle of one lateral damper vs chi: measured loop area, closed
    form and eq. (7) at the measured amplitude and frequency."""
    def draw(ax, law):
        t = table[table.law == law]
        ax.plot(t.chi, t.energy_lateral_J, "o-", color=COLORS[law], label="measured (loop area)")
        ax.plot(t.chi, t.energy_closed_form_J, "k--", label="closed form (harmonic)")
        ax.plot(t.chi, t.energy_eq7_J, "k:", label="eq. (7) as printed")

    laws = [law for law in LAW_ORDER if law != "none"]
    fig = _panel_per_law(laws, draw, "chi", "energy per cycle [J]", 7,
                         "Fig. 14a: dissipated energy per cycle (one lateral damper, stable "
                         "regimes)")
    return _save(fig, out, "fig14a_energy.png")


def critical_speeds(out, table):
    """Fig. 14b: critical speed vs chi for every law, by every method."""
    fig, ax = plt.subplots(figsize=(9, 5.5))
    for law in LAW_ORDER:
        t = table[table.law == law]
        col = COLORS[law]
        if t.v_sim.notna().any():
            ax.plot(t.chi, t.v_sim, "o-", color=col, label=f"{LABELS[law]}: v_sim")
        else:
            ax.plot(t.chi, t.v_amplitude_limit.replace(math.inf, np.nan), "s-", color=col,
                    label=f"{LABELS[law]}: amplitude limit")
            ax.plot(t.chi, t.v_force_limit.replace(math.inf, np.nan), "^--", color=col,
                    label=f"{LABELS[law]}: force limit")
        ax.plot(t.chi, t.v_linear, ":", color=col, lw=1)
    t = table[table.law == "none"]
    ax.plot(t.chi, t.v_formula8, "k-.", lw=1, label="eq. (8), full form")
    ax.axhline(t.v_formula8_approx.iloc[0], color="k", lw=0.8, ls=(0, (1, 4)),
               label="eq. (8), approximate")
    ax.axhline(300 / 3.6, color="k", lw=0.8, label="300 km/h")
    ax.set_xlabel("chi")
    ax.set_ylabel("critical speed [m/s]")
    ax.set_title("Fig. 14b: critical speed vs chi (dotted: eigenvalues of the linearisation)")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    return _save(fig, out, "fig14b_critical_speed.png")


def forces(out, cycles_table, margins):
    """Fig. 15: largest |Y| vs chi in the stable regimes, and at 300 km/h."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    for law in LAW_ORDER:
        t = cycles_table[cycles_table.law == law]
        if len(t):
            a1.plot(t.chi, t.max_Y_kN, "o-", color=COLORS[law], label=LABELS[law])
        m = margins[(margins.law == law) & np.isfinite(margins.max_Y_300_kN)]
        if len(m):
            a2.plot(m.chi, m.max_Y_300_kN, "o-", color=COLORS[law], label=LABELS[law])
    for ax, title in ((a1, "stable regimes (see report)"), (a2, "at 300 km/h (bounded cases)")):
        ax.set_xlabel("chi")
        ax.set_ylabel("max |Y| [kN]")
        ax.set_title(title, fontsize=9)
        ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle("Fig. 15: maximum amplitude of the transversal force Y = 2 Ty")
    return _save(fig, out, "fig15_force.png")


def _runs(points):
    """The branch's cycles cut into runs of one stability, each run joined to the next."""
    runs, run = [], []
    for p in points:
        if run and p["stable"] != run[-1]["stable"]:
            runs.append(run + [p])
            run = []
        run.append(p)
    if run:
        runs.append(run)
    return runs


def continued_bifurcation(out, crit, law, settings):
    """The continued branches of one law, chi = 50, 100, 400: amplitude of y and largest |Y|
    on log axes from the smallest value shown, stable cycles solid, unstable dashed, folds
    marked, the centred equilibrium on the speed axis (solid where stable, dashed beyond the
    Hopf point), the limits drawn."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    panels = (("amplitude_y", 1e3, "amplitude of y [mm]", settings.amplitude_limit),
              ("max_Y", 1e-3, "largest |Y| [kN]", settings.force_limit))
    for ax, (key, unit, label, limit) in zip(axes, panels):
        shown = []
        for chi, colour in zip(FIGURE_CHI, ("tab:blue", "tab:orange", "tab:green")):
            r = crit[(law, chi)]
            cycles = [p for p in r["branch"] if p["kind"] != "HB" and p[key] > 0
                      and math.isfinite(p[key])]
            for run in _runs(cycles):
                ax.plot([p["v"] for p in run], [p[key] * unit for p in run], color=colour,
                        ls="-" if run[0]["stable"] else "--", lw=1.4)
            shown += [p[key] * unit for p in cycles]
            ax.plot([], [], color=colour, label=f"chi = {chi:g}, Hopf {r['v_linear']:.2f} m/s")
            for f in r["folds"]:
                ax.plot(f["v"], f[key] * unit, "v", color=colour, ms=7)
        ax.set_yscale("log")
        bottom = (min(shown) if shown else limit * unit) / 2
        ax.set_ylim(bottom, max(shown + [limit * unit]) * 2)
        lo, hi = ax.get_xlim()
        for chi, colour in zip(FIGURE_CHI, ("tab:blue", "tab:orange", "tab:green")):
            v_h = crit[(law, chi)]["v_linear"]
            ax.plot([lo, v_h], [bottom] * 2, color=colour, lw=4, clip_on=False, alpha=0.6)
            ax.plot([v_h, hi], [bottom] * 2, color=colour, lw=4, ls="--", clip_on=False,
                    alpha=0.6)
        ax.set_xlim(lo, hi)
        ax.axhline(limit * unit, color="k", lw=0.8, label=f"limit {limit * unit:g}")
        ax.plot([], [], "k-", label="stable cycles")
        ax.plot([], [], "k--", label="unstable cycles")
        ax.plot([], [], "kv", label="fold")
        ax.plot([], [], color="0.5", lw=4, label="equilibrium (dashed: unstable)")
        ax.set_xlabel("v [m/s]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle(f"Bifurcation diagram by continuation: {LABELS[law]}")
    return _save(fig, out, f"bifurcation_{law}.png")


def bifurcation(out, crit, law, settings):
    """Steady amplitude of y and largest |Y| vs speed, swept up and down, chi = 50, 100, 400;
    the continued branches where the study ran by continuation."""
    if "branch" in crit[(law, FIGURE_CHI[0])]:
        return continued_bifurcation(out, crit, law, settings)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    for chi, marker in zip(FIGURE_CHI, "os^"):
        r = crit[(law, chi)]
        for direction, style in (("up", "-"), ("down", "--")):
            # A log axis: the centre (amplitude 0) is the speed axis, not a point.
            pts = [p for p in r[direction] if math.isfinite(p["amplitude_y"])
                   and p["amplitude_y"] > 0]
            v = [p["v"] for p in pts]
            a1.plot(v, [p["amplitude_y"] * 1e3 for p in pts], style, marker=marker, ms=3,
                    label=f"chi = {chi:g}, {direction}")
            a2.plot(v, [p["max_Y"] / 1e3 for p in pts], style, marker=marker, ms=3,
                    label=f"chi = {chi:g}, {direction}")
    a1.axhline(settings.amplitude_limit * 1e3, color="k", lw=0.8)
    a2.axhline(settings.force_limit / 1e3, color="k", lw=0.8)
    a1.set_ylabel("steady amplitude of y [mm]")
    a2.set_ylabel("max |Y| [kN]")
    for ax in (a1, a2):
        ax.set_xlabel("v [m/s]")
        ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle(f"Bifurcation diagram by simulation: {LABELS[law]} (black: limits)")
    return _save(fig, out, f"bifurcation_{law}.png")


def heat_map(out, table, x, y, value, title, name):
    """The critical speed over a grid of two damper parameters."""
    pivot = table.pivot_table(index=y, columns=x, values=value, aggfunc="first")
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    data = pivot.to_numpy(dtype=float)
    top = np.nanmax(np.where(np.isfinite(data), data, np.nan)) if np.isfinite(data).any() else 1.0
    shown = np.where(np.isinf(data), top, data)
    mesh = ax.imshow(shown, origin="lower", aspect="auto", cmap="viridis")
    ax.set_xticks(range(len(pivot.columns)), [f"{c:.3g}" for c in pivot.columns], rotation=45)
    ax.set_yticks(range(len(pivot.index)), [f"{c:.3g}" for c in pivot.index])
    for (i, j), v in np.ndenumerate(data):
        ax.text(j, i, "inf" if np.isinf(v) else f"{v:.1f}", ha="center", va="center",
                fontsize=7, color="w")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    fig.colorbar(mesh, label=f"{value} [m/s] (inf shown at the top colour)")
    ax.set_title(title, fontsize=9)
    return _save(fig, out, name)


def contact_bifurcation(out, chi, laws, branches, unstable, contact):
    """The contact study's bifurcation diagrams at one chi, a panel per law: the amplitude of
    y against speed, stable branches solid (continued up from a small disturbance and down
    from a large cycle), the unstable cycle dashed, the flange clearance as a line and the
    cycles that touch the flange marked. A subcritical range narrower than a few grid steps
    is shown again, enlarged, in an inset."""
    clearance_mm = contact["flange_clearance"] * 1e3
    cols = 2 if len(laws) > 1 else 1
    rows = math.ceil(len(laws) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.2 * cols, 4.2 * rows), squeeze=False)
    for ax, law in zip(axes.flat, laws):
        r = branches[(law, chi)]
        found = {v: u for (name, c, v), u in unstable.items() if name == law and c == chi}
        lowest = r["lowest"]
        _contact_panel(ax, law, r, found, clearance_mm, legend=True)
        ax.set_title(LABELS[law], fontsize=9)
        gap = r["v_linear"] - lowest["v"]
        if math.isfinite(gap) and 0.1 < gap < 4 * abs(r["down"][0]["v"] - r["down"][1]["v"]):
            inset = ax.inset_axes([0.6, 0.1, 0.37, 0.4])
            _contact_panel(inset, law, r, found, clearance_mm, legend=False)
            inset.set_xlim(lowest["v"] - gap, r["v_linear"] + gap)
            top = max([u["cycle_amplitude"] for u in found.values()] + [lowest["amplitude_y"]])
            inset.set_ylim(-0.05 * top * 1e3, 1.15 * top * 1e3)
            inset.tick_params(labelsize=6)
            inset.set_title("subcritical range, enlarged", fontsize=6)
    for ax in list(axes.flat)[len(laws):]:
        ax.set_visible(False)
    creep = "saturated (Johnson-Vermeulen)" if contact["creep_law"] == 1 else "linear"
    fig.suptitle(f"Bifurcation diagrams with contact, chi = {chi:g}: {creep} creep, mu = "
                 f"{contact['mu']:g}, flange k0 = {contact['flange_stiffness']:g} N/m")
    return _save(fig, out, f"bifurcation_contact_chi{chi:g}.png")


def _contact_panel(ax, law, r, unstable, clearance_mm, legend):
    """One law's branches on `ax`; `unstable` maps speed to the unstable-cycle result, which
    also holds the stable cycle settled at that speed."""
    up = [(p["v"], p["amplitude_y"]) for p in r["up"] if p["status"] != "unbounded"]
    stable = {p["v"]: p["amplitude_y"] for p in r["down"] if p["cycle"]}
    stable.update({v: u["cycle_amplitude"] for v, u in unstable.items()})
    lowest = r["lowest"]
    if lowest["state"] is not None:
        stable[lowest["v_cycle"]] = lowest["amplitude_y"]
    down = sorted(stable.items())
    # Above v_linear a run that has not settled is a small cycle still drifting, not a collapse.
    drifting = [(p["v"], p["amplitude_y"]) for p in r["down"] if not p["cycle"]
                and p["v"] > r["v_linear"] and p["status"] == "unconverged"]
    gone = [p["v"] for p in r["down"] if not p["cycle"] and (p["v"], p["amplitude_y"]) not in drifting]
    mm = 1e3
    ax.plot([v for v, _ in down], [a * mm for _, a in down], "-s", ms=4, lw=2.2,
            color=COLORS[law], label="stable, continued down from a large cycle")
    ax.plot([v for v, _ in up], [a * mm for _, a in up], "-o" if legend else "o", ms=2, lw=0.8,
            color="k", label="stable, continued up from a small disturbance")
    if gone:
        ax.plot(gone, [0.0] * len(gone), "s", ms=4, mfc="none", color=COLORS[law],
                label="down: cycle collapsed")
    if drifting:
        ax.plot([v for v, _ in drifting], [a * mm for _, a in drifting], "o", ms=5, mfc="none",
                color=COLORS[law], label="down: still drifting at t_max")
    if unstable:
        points = sorted((v, u["amplitude_y"]) for v, u in unstable.items())
        ax.plot([v for v, _ in points], [a * mm for _, a in points], "--x", ms=4, lw=1.2,
                color="tab:purple", label="unstable cycle (bisection on the start)")
    touched = [(v, a * mm) for v, a in up + down if math.isfinite(a) and a * mm > clearance_mm]
    if touched:
        ax.plot(*zip(*touched), "^", ms=5, color="tab:red", label="flange touched (|y| > δ)")
    ax.axhline(clearance_mm, color="tab:red", lw=0.8, ls=":", label=f"flange clearance δ = {clearance_mm:g} mm")
    if math.isfinite(r["v_linear"]):
        ax.axvline(r["v_linear"], color="0.4", lw=0.8, ls=":", label=f"v_linear = {r['v_linear']:.2f} m/s")
    if math.isfinite(lowest["v"]):
        ax.axvline(lowest["v"], color="k", lw=0.8, ls="-.", label=f"v_nonlinear = {lowest['v']:.2f} m/s")
    ax.grid(alpha=0.3)
    if legend:
        ax.set_xlabel("v [m/s]")
        ax.set_ylabel("steady amplitude of y [mm]")
        ax.legend(fontsize=6.5, loc="upper left")
