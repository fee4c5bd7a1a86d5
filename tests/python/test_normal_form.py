"""The continuation on an FMU that is not ours and has a closed-form branch: the Hopf normal
form with a quintic term (tests/python/normal_form/normal_form.c, built here with the C
compiler into an FMI 2.0 Co-Simulation FMU). Its cycles are circles r^2 = u with
p = u^2 - a u, period 2 pi / omega, non-trivial multiplier exp(2 u (a - 2 u) T); for a > 0 the
Hopf point p = 0 is subcritical and the branch folds at p = -a^2 / 4, u = a / 2. Every number
the continuation gives is held against these formulas."""

import math
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

from wheelset_hunting.continuation import ContinuationSettings, FlowMap, continue_branch

SOURCE = Path(__file__).parent / "normal_form"
OMEGA = 2 * math.pi
SETTINGS = ContinuationSettings(amplitude_unit=0.1, parameter_unit=0.01, max_amplitude=10.0,
                                p_min=-1.0, p_max=1.0)
"""Scales of this system (radius ~1, p ~0.1) instead of the wheelset's (1 mm, 1% of v)."""


@pytest.fixture(scope="module")
def normal_form(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("normal_form")
    library = folder / "normal_form.so"
    compiler = shutil.which("cc") or shutil.which("gcc")
    assert compiler, "a C compiler builds the test FMU"
    subprocess.run([compiler, "-O2", "-shared", "-fPIC", "-Wall", "-Werror",
                    str(SOURCE / "normal_form.c"), "-lm", "-o", str(library)], check=True)
    fmu = folder / "NormalForm.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(SOURCE / "modelDescription.xml", "modelDescription.xml")
        z.write(library, "binaries/linux64/normal_form.so")
    return fmu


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
