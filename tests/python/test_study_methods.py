"""The study's critical speeds by continuation (the default method) against the simulation
study (`--method simulation`), the same FMU: each speed to 0.01 m/s and the motion at
300 km/h to 1e-4 relative, or, where they differ, a settling run from the continued cycle at
that speed (an independent simulation through the package's Fmu) bears the continuation out."""

import math

import pytest

from wheelset_hunting.fmu import model_from_path
from wheelset_hunting.laws import law_values
from wheelset_hunting.study import tasks
from wheelset_hunting.study.compare import AMPLITUDE_TOL, SPEED_TOL
from wheelset_hunting.study.methods import arbitrate
from wheelset_hunting.study.settings import Settings

SPEEDS = ["v_linear", "v_sim", "v_amplitude_limit", "v_force_limit"]


@pytest.fixture(scope="module")
def model(fmu_path):
    return model_from_path(fmu_path)


def _same_kind(a, b):
    """Both absent, both not reached (inf), or both finite."""
    if a is None or b is None:
        return a is None and b is None
    return math.isinf(a) == math.isinf(b)


@pytest.mark.parametrize("chi", [50.0, 400.0])
@pytest.mark.parametrize("law", ["none", "linear", "power_alpha0", "displacement"])
def test_continuation_gives_the_simulation_studys_numbers(model, law, chi):
    spec = {"values": law_values(law, chi), "settings": Settings().as_dict()}
    sim = tasks.critical(model, spec)
    cont = tasks.critical_by_continuation(model, spec)
    assert cont["method"] == "continuation" and sim["method"] == "simulation"
    differ = []
    for key in SPEEDS:
        a, b = sim[key], cont[key]
        assert _same_kind(a, b), (key, a, b)
        if a is not None and math.isfinite(a) and abs(a - b) > SPEED_TOL:
            differ.append({"column": key, "simulation": a, "continuation": b})
    assert sim["at_300"]["status"] == cont["at_300"]["status"]
    for key, column, unit in (("amplitude_y", "amplitude_y_300_mm", 1e3),
                              ("max_Y", "max_Y_300_kN", 1e-3)):
        a, b = sim["at_300"][key], cont["at_300"][key]
        if math.isinf(a):
            assert math.isinf(b)
        elif abs(a - b) > AMPLITUDE_TOL * abs(a):
            differ.append({"column": column, "simulation": a * unit, "continuation": b * unit})
    for row in differ:
        verdict = arbitrate(model, {"law": law, "chi": chi, **row}, t_end=20.0)
        assert verdict.endswith("-> continuation"), (row, verdict)
