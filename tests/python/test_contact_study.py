"""The contact study (issue 12): saturated creep and a flange. The Integer parameter
`creep_law` through the FMU wrapper, and `study.py contact` run serially for one chi and two
laws on a coarse grid, its results checked against plain runs of the FMU and the Python
eigenvalues of eq. (3)."""

import math
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from wheelset_hunting.fmu import Segment, model_from_path, start_values
from wheelset_hunting.study import analysis as an
from wheelset_hunting.study.contact import CSV_HEADER, case_values, contact_study
from wheelset_hunting.study.options import CONTACT, Options
from wheelset_hunting.study.report import contact_answer

CHI = 300.0
LAWS = ["none", "displacement"]
GRID = dict(sweep_step=4.0, top_speed=100.0)
"""A coarse grid: 4 m/s steps up to 100 m/s (the study's default is 2 m/s up to 150)."""


@pytest.fixture(scope="module")
def model(fmu_path):
    return model_from_path(fmu_path)


@pytest.fixture(scope="module")
def study(fmu_path, tmp_path_factory):
    """The contact study by simulation with its default contact (CONTACT: saturated creep,
    flange); test_contact_continuation.py holds `--method continuation` against it."""
    out = tmp_path_factory.mktemp("contact")
    options = Options(out=out, chi=[CHI], laws=LAWS, fmu=Path(fmu_path), scheduler="serial",
                      no_progress=True, method="simulation", **GRID)
    table, branches, unstable = contact_study(options)
    return {"out": out, "table": table, "branches": branches, "unstable": unstable,
            "csv": pd.read_csv(out / "critical_speed_contact.csv"),
            "bifurcation": pd.read_csv(out / "bifurcation_contact.csv")}


# --- creep_law, an FMI Integer --------------------------------------------------------------

def test_creep_law_is_an_integer_read_and_set_as_one(fmu_path, model):
    """The modelDescription (read here with xml.etree) declares creep_law an Integer; the
    wrapper's start values give it as an int, and the value set through fmi2SetInteger is
    the one fmi2GetInteger returns; a fraction is refused."""
    with zipfile.ZipFile(fmu_path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    (variable,) = [v for v in root.iter("ScalarVariable") if v.get("name") == "creep_law"]
    integer = variable.find("Integer")
    assert integer is not None
    starts = start_values(fmu_path)
    assert starts["creep_law"] == int(integer.get("start")) and type(starts["creep_law"]) is int
    for law in (1, 0):
        model.start({"creep_law": law, "chi": CHI})
        got = model.get(["creep_law", "chi"])
        assert list(got) == [law, CHI]
    with pytest.raises(ValueError, match="Integer"):
        model.start({"creep_law": 0.5})


def test_saturated_creep_respects_the_friction_limit(model):
    """With creep_law = 1 the creep force on a wheel stays within mu*N, N = Q/2 (Coulomb's
    limit, the physics the Johnson-Vermeulen law saturates to); with linear creep the same
    large creepage gives a force far beyond it. So the Integer reached the model."""
    q, mu = model.starts["Q"], 0.3
    start = {"chi": CHI, "mu": mu, "v": 30.0, "y0": 0.0, "yd0": 0.5, "psi0": 0.01, "psid0": 0.0}
    forces = {}
    for law in (0, 1):
        model.start({**start, "creep_law": law})
        tx, ty = model.get(["Tx", "Ty"])
        forces[law] = math.hypot(tx, ty)
    limit = mu * q / 2
    assert forces[1] <= limit * (1 + 1e-9)
    assert forces[1] > 0.9 * limit, "saturated, not zero"
    assert forces[0] > 3 * limit


# --- the study --------------------------------------------------------------------------------

def test_csv_has_the_issue_header_and_a_row_per_law(study, model):
    """The header of the issue, one row per law; the contact of the study's defaults; v_linear
    equal to the eigenvalues of eq. (3) solved in Python (saturation and a flange with
    clearance do not act at the centre), v_nonlinear at most v_linear."""
    csv = study["csv"]
    assert list(csv.columns) == CSV_HEADER
    assert list(csv.law) == LAWS and list(csv.chi) == [CHI, CHI]
    assert set(csv.creep_law) == {CONTACT["creep_law"]}
    assert set(csv.flange) == {CONTACT["flange_stiffness"]}
    for row in csv.itertuples():
        values = {**model.starts, **case_values(row.law, CHI, CONTACT)}
        assert row.v_linear == pytest.approx(an.python_critical_speed(values), rel=1e-5)
        assert math.isfinite(row.v_nonlinear), row
        assert row.v_nonlinear <= row.v_linear + 1e-9
        assert row.amplitude_at_v_nonlinear_mm > 0


def windows(model, law, v, y0, t_end=40.0, width=2.0):
    """A plain run from y(0) = y0 (everything else at rest) with the study's contact: the
    largest |y| in each `width` window, and the windows' start times."""
    run = model.run({**case_values(law, CHI, CONTACT), "v": v, "y0": y0},
                    [Segment(t_end, 0.005)], ["y"])
    starts = np.arange(0.0, t_end - width / 2, width)
    amplitudes = [float(np.abs(run["y"][(run["time"] > a) & (run["time"] <= a + width)]).max())
                  for a in starts]
    return starts, np.array(amplitudes)


def test_no_damper_v_nonlinear_agrees_with_plain_runs(study, model):
    """Without dampers the study finds a subcritical range. 0.3 m/s above v_nonlinear a 12 mm
    start keeps hunting on the flange (over 1 mm, past the clearance, after 40 s); 0.3 m/s
    below it the same start collapses (under half the cycle's amplitude after 40 s, and
    still falling)."""
    row = study["csv"].set_index("law").loc["none"]
    assert row.v_nonlinear < row.v_linear - 0.1, "a subcritical range"
    _, above = windows(model, "none", row.v_nonlinear + 0.3, 0.012)
    assert above[-1] > max(1e-3, CONTACT["flange_clearance"])
    _, below = windows(model, "none", row.v_nonlinear - 0.3, 0.012)
    assert below[-1] < 0.5 * row.amplitude_at_v_nonlinear_mm * 1e-3
    assert below[-1] < below[-2]


def test_displacement_law_cycle_is_born_at_v_linear(study, model):
    """With the displacement-dependent dampers the cycle is born at v_linear (no subcritical
    range): v_nonlinear = v_linear, and at the lowest grid speed of the branch the cycle a
    plain 12 mm start and a plain 0.5 mm start settle on is the cycle of the continuation
    (one attractor, no coexistence)."""
    row = study["csv"].set_index("law").loc["displacement"]
    assert row.v_nonlinear == row.v_linear
    branch = [p for p in study["branches"][("displacement", CHI)]["down"] if p["cycle"]]
    lowest = min(branch, key=lambda p: p["v"])
    assert lowest["amplitude_y"] < 2e-3
    sim = an.WheelsetFmu(model)
    values = case_values("displacement", CHI, CONTACT)
    settings = an.Settings(sample_step=0.005)
    for y0 in (0.012, 0.0005):
        plain = an.steady_state(sim, values, lowest["v"], an.seed_ic(y0), settings)
        assert plain.status == "steady", plain
        assert plain.amplitude_y == pytest.approx(lowest["amplitude_y"], rel=0.02)


def test_coexistence_in_the_subcritical_range(study, model):
    """Halfway between v_nonlinear and v_linear (no dampers) plain runs show coexistence: a
    0.5 mm start dies out, at the rate of the least-damped eigenvalue of eq. (3) solved in
    Python (to 15%: saturation acts a little even at 0.5 mm), while a 12 mm start keeps
    hunting on the flange."""
    row = study["csv"].set_index("law").loc["none"]
    v = 0.5 * (row.v_nonlinear + row.v_linear)
    t, small = windows(model, "none", v, 0.0005)
    sigma, _ = an.hunting_mode({**model.starts, **case_values("none", CHI, CONTACT)}, v)
    assert sigma < 0
    measured = math.log(small[-1] / small[2]) / (t[-1] - t[2])
    assert measured == pytest.approx(sigma, rel=0.15)
    _, large = windows(model, "none", v, 0.012)
    assert large[-1] > max(1e-3, CONTACT["flange_clearance"])
    assert large[-1] == pytest.approx(large[-2], rel=1e-3), "settled on its cycle"


def test_unstable_cycle_lies_between_a_decaying_and_a_growing_start(study, model):
    """The unstable cycle (no dampers) shrinks from the fold towards v_linear, a subcritical
    Hopf point. At the first speed inside the subcritical range a start on the stable cycle
    scaled to 1.1 times the bracket's growing end settles on the stable cycle, and one scaled
    to 0.9 times its decaying end falls all the time: plain runs, not the trend the study
    reads (the motion is slow there: the starts are 10% from the unstable cycle)."""
    row = study["csv"].set_index("law").loc["none"]
    found = {v: u for (law, _, v), u in study["unstable"].items()
             if law == "none" and row.v_nonlinear <= v < row.v_linear}
    speeds = sorted(found)
    assert len(speeds) >= 3
    amplitudes = [found[v]["amplitude_y"] for v in speeds]
    assert all(a > b for a, b in zip(amplitudes, amplitudes[1:])), amplitudes
    u = found[speeds[1]]
    assert u["decays_from"] < u["amplitude_y"] < u["grows_from"] < u["cycle_amplitude"]
    values = case_values("none", CHI, CONTACT)

    def scaled(a):
        return {name: x * a / u["cycle_amplitude"] for name, x in u["cycle_state"].items()}

    sim = an.WheelsetFmu(model)
    settings = an.Settings(sample_step=0.005, t_max=60.0)
    high = an.steady_state(sim, values, u["v"], scaled(1.1 * u["grows_from"]), settings)
    assert high.status == "steady", high
    assert high.amplitude_y == pytest.approx(u["cycle_amplitude"], rel=0.02)
    run = model.run({**values, **scaled(0.9 * u["decays_from"]), "v": u["v"]},
                    [Segment(40.0, 0.005)], ["y"])
    peaks = [np.abs(run["y"][(run["time"] > t) & (run["time"] <= t + 2.0)]).max()
             for t in (0.0, 10.0, 20.0, 30.0, 38.0)]
    assert all(a > b for a, b in zip(peaks, peaks[1:])), peaks
    assert peaks[-1] < 0.9 * peaks[0]


def test_report_draws_the_diagram_and_marks_the_flange(study):
    text = (study["out"] / "report_contact.md").read_text()
    name = f"bifurcation_contact_chi{CHI:g}.png"
    assert f"![{name}]({name})" in text
    assert (study["out"] / name).stat().st_size > 10_000
    assert "## The paper's question, asked again" in text
    bif = study["bifurcation"]
    assert set(bif.branch) == {"up", "down", "unstable"}
    assert (bif.flange_touched == (bif.amplitude_y_mm > CONTACT["flange_clearance"] * 1e3)).all()
    assert bif[(bif.law == "none") & (bif.branch == "down") & (bif.v > 70)].flange_touched.all()


def answer_for(v_displacement, v_linear):
    """The answer paragraph for a made-up table, one chi per pair of speeds."""
    rows = []
    for chi, (d, lin) in enumerate(zip(v_displacement, v_linear), start=1):
        chi *= 100.0
        rows += [{"law": "displacement", "chi": chi, "v_linear": 60.0, "v_nonlinear": d},
                 {"law": "linear", "chi": chi, "v_linear": 70.0, "v_nonlinear": lin}]
    empty = pd.DataFrame(columns=["law", "chi", "branch", "v", "amplitude_y_mm", "cycle"])
    return contact_answer(pd.DataFrame(rows), empty, 0.1, 83.33)


def test_the_answer_follows_the_numbers():
    """The verdict of the paragraph from the table alone: higher for every chi, for none, or
    for some, each chi put where its two speeds say."""
    assert answer_for([65.0, 66.0], [60.0, 61.0]).startswith("**Yes, for every χ of the run (100, 200).**")
    assert answer_for([55.0, 56.0], [60.0, 61.0]).startswith("**No, for none of the χ of the run (100, 200).**")
    mixed = answer_for([65.0, 56.0, 60.05], [60.0, 61.0, 60.0])
    assert mixed.startswith("**Yes for χ = 100; no for χ = 200, 300.**")
    assert "lower at χ = 200: 56.00 m/s against 61.00 m/s" in mixed
    assert "equal within 0.1 m/s at χ = 300" in mixed
    assert answer_for([math.inf], [60.0]).startswith("**Yes, for every χ")
