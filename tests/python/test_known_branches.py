"""The continuation on FMUs that are not ours, of systems whose branches are known
(tests/python/test_systems/test_systems.c, built here with the C compiler into FMI 2.0
Co-Simulation FMUs):

- the Hopf normal form with a quintic term: its cycles are circles r^2 = u with
  p = u^2 - a u, period 2 pi / omega, non-trivial multiplier exp(2 u (a - 2 u) T); for a > 0
  the Hopf point p = 0 is subcritical and the branch folds at p = -a^2 / 4, u = a / 2. Every
  number the continuation gives is held against these formulas.
- Rossler's system (b = 2, c = 4, continued in a): the Hopf point against numpy's eigenvalues
  of its Jacobian written here, and the period doubling located on the branch against plain
  runs on either side of it (one cycle below, two alternating peaks above)."""

import math
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from wheelset_hunting.continuation import ContinuationSettings, FlowMap, continue_branch
from wheelset_hunting.fmu import Segment, model_from_path
from wheelset_hunting.signals import peaks_hermite

SOURCE = Path(__file__).parent / "test_systems"
OMEGA = 2 * math.pi
SETTINGS = ContinuationSettings(amplitude_unit=0.1, parameter_unit=0.01, max_amplitude=10.0,
                                p_min=-1.0, p_max=1.0)
"""Scales of these systems (amplitudes ~1, parameters ~0.1) instead of the wheelset's (1 mm,
1% of v)."""


@pytest.fixture(scope="module")
def systems(tmp_path_factory) -> dict[str, Path]:
    """{'normal_form': FMU, 'rossler': FMU}, each built from the one C source."""
    folder = tmp_path_factory.mktemp("test_systems")
    compiler = shutil.which("cc") or shutil.which("gcc")
    assert compiler, "a C compiler builds the test FMUs"
    fmus = {}
    for name in ("normal_form", "rossler"):
        library = folder / f"{name}.so"
        subprocess.run([compiler, "-O2", "-shared", "-fPIC", "-Wall", "-Werror",
                        f"-D{name.upper()}", str(SOURCE / "test_systems.c"), "-lm", "-o",
                        str(library)], check=True)
        fmus[name] = folder / f"{name}.fmu"
        with zipfile.ZipFile(fmus[name], "w") as z:
            z.write(SOURCE / f"{name}.xml", "modelDescription.xml")
            z.write(library, f"binaries/linux64/{name}.so")
    return fmus


@pytest.fixture(scope="module")
def normal_form(systems) -> Path:
    return systems["normal_form"]


def branch_of(fmu, a):
    return continue_branch(FlowMap(fmu, {"a": a, "omega": OMEGA}, parameter="p"), SETTINGS)


def cycles(branch):
    return [q for q in branch.points if q.kind != "HB"]


@pytest.mark.parametrize("a", [1.0, -1.0])
def test_every_cycle_is_the_closed_forms(normal_form, a):
    branch = branch_of(normal_form, a)
    assert branch.status == "done", branch.reason
    assert abs(branch.hopf.p) < 1e-9 and abs(branch.hopf.omega - OMEGA) < 1e-9
    assert branch.hopf_type == ("subcritical" if a > 0 else "supercritical")
    found = cycles(branch)
    assert len(found) > 10
    for q in found:
        u = q.amplitude_y ** 2  # the largest |x| over the circle is its radius
        assert abs(q.p - (u * u - a * u)) < 1e-10, (q.p, u)
        assert abs(q.T - 2 * math.pi / OMEGA) < 1e-9
        multiplier = math.exp(2 * u * (a - 2 * u) * q.T)
        assert abs(q.multipliers[0] - multiplier) < 1e-7 * max(multiplier, 1.0), (q.p, q.multipliers, multiplier)
        assert q.stable == (a - 2 * u < 0) or abs(a - 2 * u) < 1e-3
    # The branch reaches the end of the range on the large cycles.
    assert found[-1].p == pytest.approx(1.0, abs=1e-9)
    assert found[-1].amplitude_y ** 2 == pytest.approx((a + math.sqrt(a * a + 4)) / 2, rel=1e-9)


def test_the_fold_is_located_where_the_closed_form_puts_it(normal_form):
    a = 1.0
    branch = branch_of(normal_form, a)
    (fold,) = branch.folds
    assert abs(fold.p + a * a / 4) < 1e-10, fold.p
    assert abs(fold.amplitude_y - math.sqrt(a / 2)) < 1e-7, fold.amplitude_y
    assert abs(abs(fold.multipliers[0]) - 1) < 1e-3  # the second multiplier through +1
    assert branch.nonlinear_critical() == fold.p  # the lowest stable cycle


def test_no_fold_on_the_supercritical_branch(normal_form):
    branch = branch_of(normal_form, -1.0)
    assert not branch.folds
    assert branch.nonlinear_critical() == branch.hopf.p
    assert all(q.stable for q in cycles(branch))
    assert np.all(np.diff([q.p for q in cycles(branch)]) > 0)


ROSSLER = {"b": 2.0, "c": 4.0}


def rossler_growth(a, b=2.0, c=4.0):
    """The largest real part of the complex eigenvalues of Rossler's Jacobian at its inner
    equilibrium, written here."""
    x = (c - math.sqrt(c * c - 4 * a * b)) / 2
    jac = np.array([[0.0, -1.0, -1.0], [1.0, a, 0.0], [x / a, 0.0, x - c]])
    lam = np.linalg.eigvals(jac)
    return float(lam[np.abs(lam.imag) > 1e-9].real.max())


def spikes_of_z(fmu, a, cycle, t_end, perturb=1e-4):
    """The maxima of z (one spike a loop) over z = 1 of a plain run from the continued
    cycle's state (x scaled by 1 + perturb) at parameter a, after half the run."""
    starts = dict(zip(["x0", "y0", "z0"], map(float, cycle.x0)))
    starts["x0"] *= 1 + perturb
    h = 0.01
    run = model_from_path(fmu).run({**ROSSLER, **starts, "a": a}, [Segment(t_end, h)],
                                   ["z", "der(z)"])
    times, peaks = peaks_hermite(run["time"], run["z"], run["der(z)"])
    keep = (times > t_end / 2) & (peaks > 1.0)
    return peaks[keep]


def test_rossler_period_doubling_is_located_where_the_motion_doubles(systems):
    fmu = systems["rossler"]
    branch = continue_branch(
        FlowMap(fmu, ROSSLER, parameter="a"),
        ContinuationSettings(amplitude_unit=0.1, parameter_unit=0.01, max_amplitude=100.0,
                             p_min=0.05, p_max=0.42))
    assert branch.status == "done", branch.reason
    assert abs(branch.hopf.p - brentq(rossler_growth, 0.1, 0.2, xtol=1e-15)) < 1e-10
    (pd,) = [q for q in branch.points if q.kind == "PD"]
    assert abs(pd.multipliers[0] + 1) < 1e-6, pd.multipliers
    assert all(q.stable for q in branch.points[1:] if q.kind != "PD" and q.p < pd.p)
    assert not any(q.stable for q in branch.points if q.p > pd.p)
    below = spikes_of_z(fmu, pd.p - 0.02, pd, 600.0)
    above = spikes_of_z(fmu, pd.p + 0.02, pd, 600.0)
    assert np.ptp(below) < 1e-6 * below.max(), below  # one cycle
    # Two cycles' worth: the peaks alternate between two values.
    assert np.ptp(above[::2]) < 1e-6 * above.max() and np.ptp(above[1::2]) < 1e-6 * above.max()
    assert abs(above[0] - above[1]) > 1e-2, above
