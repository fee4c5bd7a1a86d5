"""wheelset_hunting.adaptive, the error-controlled master: its rollback restores every unit bit
for bit, it refuses a unit without FMU states before any step, it meets the closed-form
solution of a linear two-mass system within a bound derived from TOL, and on the bogie it
meets the README's figures against the monolithic reference."""

import json
import subprocess
import sys
import zipfile

import numpy as np
import pytest
import scipy.linalg

from wheelset_hunting import adaptive, coupling, master_table, topology
from wheelset_hunting import units as checked_units
from wheelset_hunting.fmu import instantiate, start_values
from wheelset_hunting.laws import damper
from wheelset_hunting.paths import REPO


def all_outputs(fmu):
    """Every output of an instance, as float64 bits."""
    names = [v.name for v in fmu.description.modelVariables if v.causality == "output"]
    return np.array(fmu.slave.getReal([fmu.refs[n] for n in names]), dtype=np.float64)


def test_rollback_restores_every_unit_bit_for_bit(fmu_path, frame_fmu):
    """The bogie's three units in motion, with inputs ramped as the master sets them: save every
    unit's state, step, restore, step again: every output of every unit is the same to the
    bit. The first step moved them, so a restore that did nothing would fail."""
    units = coupling.bogie_units(fmu_path, frame_fmu, v=30.0)
    live = {name: instantiate(u.fmu, name, u.start_values, quiet=True)
            for name, u in units.items()}
    states = adaptive.FmuStates(live)
    try:
        transfer = adaptive.Transfer(live, adaptive.resolve(live, topology.connections()))
        h, t = 1e-3, 0.0
        for _ in range(100):  # 0.1 s: every unit moving
            transfer()
            for fmu in live.values():
                fmu.slave.doStep(t, h, False)
            t += h
        transfer()
        before = {name: all_outputs(fmu) for name, fmu in live.items()}
        states.save()
        for fmu in live.values():
            fmu.slave.doStep(t, h, False)
        first = {name: all_outputs(fmu) for name, fmu in live.items()}
        states.restore()
        assert all(np.array_equal(all_outputs(fmu), before[name]) for name, fmu in live.items())
        for fmu in live.values():
            fmu.slave.doStep(t, h, False)
        for name, fmu in live.items():
            again = all_outputs(fmu)
            assert not np.array_equal(first[name], before[name]), f"{name} did not move"
            assert again.tobytes() == first[name].tobytes(), name
    finally:
        states.free()
        for fmu in live.values():
            fmu.free()


def without_state_support(fmu, folder):
    """A copy of the FMU whose modelDescription says canGetAndSetFMUstate="false"."""
    copy = folder / "NoStates.fmu"
    with zipfile.ZipFile(fmu) as source, zipfile.ZipFile(copy, "w", zipfile.ZIP_DEFLATED) as out:
        for item in source.infolist():
            data = source.read(item)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                assert 'canGetAndSetFMUstate="true"' in text
                data = text.replace('canGetAndSetFMUstate="true"',
                                    'canGetAndSetFMUstate="false"').encode()
            out.writestr(item, data)
    return copy


def test_a_unit_without_state_support_is_refused(fmu_path, frame_fmu, tmp_path, monkeypatch):
    """The rear wheelset from a copy of the FMU that declares no FMU states: refused by name and
    capability before any unit is instantiated (so before any step). The copy itself works:
    the fixed-step master runs it."""
    copy = without_state_support(fmu_path, tmp_path)
    units = coupling.bogie_units(fmu_path, frame_fmu, v=30.0)
    units["rear"] = coupling.Unit(copy, units["rear"].start_values)
    run = coupling.cosimulate(units, h=1e-3, t_end=0.01)
    assert np.isfinite(run["rear.y"]).all()

    def no_instance(*args, **kwargs):
        raise AssertionError("a unit was instantiated before the refusal")

    monkeypatch.setattr(checked_units, "instantiate", no_instance)
    with pytest.raises(adaptive.UnitRefused,
                       match=r"unit 'rear' .*NoStates\.fmu.* canGetAndSetFMUstate"):
        adaptive.cosimulate(units, tol=1e-4, t_end=0.01)


class TwoMasses:
    """The front wheelset with creep off (chi = 0) and no primary dampers, on the frame FMU
    without secondary dampers: wheelset (y, psi) and frame (y_f, psi_f) on springs, a linear
    undamped system M q'' + K q = 0 whose solution from rest at q0 is
    q(t) = sum_i phi_i cos(w_i t) phi_i^T M q0 (phi_i the M-normalised eigenvectors of
    K phi = w^2 M phi). M and K from the FMUs' start values and the equations of the README
    (src/model/wheelset.rs, frame.rs):
        m0 y''      = -2 ky (y - y_f - a psi_f)
        I0z psi''   = -2 kx b^2 (psi - psi_f)
        m_f y_f''   =  2 ky (y - y_f - a psi_f) - 2 ky2 y_f
        I_f psi_f'' =  2 kx b^2 (psi - psi_f) + 2 a ky (y - y_f - a psi_f) - 2 kx2 b2^2 psi_f
    """

    NAMES = ["front.y", "front.psi", "frame.y", "frame.psi"]

    def __init__(self, wheelset_fmu, frame_fmu):
        self.units = {"front": coupling.Unit(wheelset_fmu, {"chi": 0.0, **damper()}),
                      "frame": coupling.Unit(frame_fmu, {"cy2": 0.0, "cx2": 0.0})}
        self.connections = [c for c in topology.connections() if "front" in (c.source, c.target)]
        w, f = start_values(wheelset_fmu), start_values(frame_fmu)
        ky, kx, b, a = w["ky"], w["kx"], w["b"], f["a"]
        kpsi, ky2, kpsi2 = 2 * kx * b * b, 2 * f["ky2"], 2 * f["kx2"] * f["b2"] ** 2
        self.mass = np.diag([w["m0"], w["I0z"], f["mass"], f["yaw_inertia"]])
        self.stiffness = np.array([
            [2 * ky, 0, -2 * ky, -2 * ky * a],
            [0, kpsi, 0, -kpsi],
            [-2 * ky, 0, 2 * ky + ky2, 2 * ky * a],
            [-2 * ky * a, -kpsi, 2 * ky * a, kpsi + 2 * ky * a * a + kpsi2]])
        squares, self.modes = scipy.linalg.eigh(self.stiffness, self.mass)
        self.omega = np.sqrt(squares)
        self.q0 = np.array([w["y0"], w["psi0"], f["y0"], f["psi0"]])

    def exact(self, t):
        weights = self.modes.T @ self.mass @ self.q0
        return (self.modes * weights) @ np.cos(np.outer(self.omega, t))

    def errors(self, run):
        """Each signal's largest deviation over its peak (the README's measure)."""
        exact = self.exact(run["time"])
        return np.array([np.abs(run[n] - exact[i]).max() / np.abs(exact[i]).max()
                         for i, n in enumerate(self.NAMES)])


def test_adaptive_master_on_two_masses_against_the_closed_form(fmu_path, frame_fmu):
    """Bound: each step keeps the mean defect of every input under TOL times its scale. In an
    undamped linear system the response to the defects of N = T/H steps adds up at worst
    coherently: each step's defect (a fraction TOL of the input over a time H) moves a mode
    by at most w H TOL of its amplitude, so after T the error is at most w_max T TOL of the
    peak. And with the quadratic ramp the coupling error is of third order in H, so that ten
    times less TOL takes 10^(1/3) = 2.15 times as many steps for ten times less error."""
    system = TwoMasses(fmu_path, frame_fmu)
    t_end = 1.0
    assert np.allclose(system.exact(np.zeros(1))[:, 0], system.q0, rtol=0, atol=1e-15)
    errors, steps = {}, {}
    for tol in (1e-4, 1e-5):
        result = adaptive.cosimulate(system.units, system.connections, tol=tol, t_end=t_end,
                                     recorded=system.NAMES)
        errors[tol], steps[tol] = system.errors(result.signals), result.steps
        bound = system.omega.max() * t_end * tol
        print(f"TOL {tol:g}: errors {errors[tol]} (bound {bound:.2g}), {result.steps} steps, "
              f"{result.rejected} rejected")
        assert (errors[tol] < bound).all(), (errors[tol], bound)
    ratio = errors[1e-4] / errors[1e-5]
    assert ((5 < ratio) & (ratio < 20)).all(), ratio
    assert 1.8 < steps[1e-5] / steps[1e-4] < 2.6, steps


def test_the_table_measures_as_bogie_cosim_does():
    """master_table.coupling_error, which reads the reference through its spline at any point,
    is bogie_cosim.coupling_error at the reference's own samples: a run equal to the
    reference every 1 ms but for a known offset in one signal gets that offset over its
    peak from both."""
    from wheelset_hunting import bogie_cosim

    ref = master_table.reference(0.5, v=30.0, source="binary")
    run = {name: values[::10].copy() for name, values in ref.items()}
    run["rear.y"][20] += 1e-6
    expected = 1e-6 / np.abs(ref["rear.y"][::10]).max()
    assert bogie_cosim.coupling_error(run, ref) == pytest.approx(expected, rel=1e-9)
    assert master_table.coupling_error(run, ref) == pytest.approx(expected, rel=1e-9)
    # Between its samples the spline is the reference to far below any master's error: the
    # reference every 2e-4 s read halfway, against the reference's own samples there.
    coarse = {name: values[::2] for name, values in ref.items()}
    halfway = {name: values[1::2] for name, values in ref.items()}
    spline_error = master_table.coupling_error(halfway, coarse)
    print(f"spline between samples 2e-4 s apart: {spline_error:.2g}")
    assert spline_error < 1e-7


def test_adaptive_master_on_the_bogie_meets_the_readme(fmu_path, frame_fmu):
    """README: at TOL = 1e-4 over 2 s at 30 m/s, an error against the monolithic reference
    below 1e-3 (measured 1.4e-4) with a mean communication step of at least 1 ms (2.2 ms)."""
    source = master_table.reference_source("auto")
    ref = master_table.reference(2.0, v=30.0, source=source)
    measured = master_table.measure_adaptive(1e-4, ref, wheelset_fmu=fmu_path,
                                             frame_fmu=frame_fmu)
    print(f"against {source}: {measured}")
    assert measured.error < 1e-3
    assert measured.mean_step_s >= 1e-3
    assert measured.rejected > 0, "the rollback was exercised"


def test_adaptive_master_past_the_linear_critical_speed(fmu_path, frame_fmu):
    """At 35 m/s, above the bogie's linear critical speed (31.5 m/s), the motion grows towards
    its hunting cycle; over its first 3 s the master at TOL = 1e-4 stays within 1e-3 of the
    reference (measured 6.8e-5). (The settled cycle's amplitude over 40 s, within 2e-5 of the
    reference's, is `wheelset-hunting compare-masters --hunting`: 30 s, too long for here.)"""
    ref = master_table.reference(3.0, v=35.0)
    early, late = (np.abs(ref["rear.y"][(ref["time"] > t0) & (ref["time"] < t0 + 1)]).max()
                   for t0 in (1.0, 2.0))
    assert late > 1.05 * early, "the motion grows"
    measured = master_table.measure_adaptive(1e-4, ref, t_end=3.0, v=35.0,
                                             wheelset_fmu=fmu_path, frame_fmu=frame_fmu)
    print(measured)
    assert measured.error < 1e-3


def test_couple_fmus_writes_the_result_and_the_summary(tmp_path):
    """wheelset-hunting couple --adaptive --out DIR (scripts/couple_fmus.py): result.csv with time,front.y,rear.y,frame.y,
    frame.psi at every accepted point, summary.json with steps, rejected, mean_step_s,
    wall_s that agree with it."""
    subprocess.run([sys.executable, str(REPO / "scripts" / "couple_fmus.py"), "--adaptive",
                    "--tolerance", "1e-3", "--stop-time", "0.1", "--out", str(tmp_path)],
                   check=True, capture_output=True)
    header = (tmp_path / "result.csv").read_text().splitlines()[0]
    assert header == "time,front.y,rear.y,frame.y,frame.psi"
    rows = np.loadtxt(tmp_path / "result.csv", delimiter=",", skiprows=1)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert set(summary) == {"steps", "rejected", "mean_step_s", "wall_s"}
    assert len(rows) == summary["steps"] + 1
    assert rows[0, 0] == 0.0 and rows[-1, 0] == pytest.approx(0.1, abs=1e-15)
    assert (np.diff(rows[:, 0]) > 0).all()
    assert summary["mean_step_s"] == pytest.approx(0.1 / summary["steps"])
