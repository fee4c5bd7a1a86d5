"""Bad input to the masters (couple, cosim, ssp, bogie, compare-masters, cross-check and their
Python functions): a one-line reason and exit status 2 on the command line, UsageError or
FmuRefused (the FMU's own reason) in Python; never a traceback, a leftover extracted folder,
an instance left unfreed, or a process that libcosim aborts.

Where the FMU decides a range (v = 0 passes its declared min 0 but the FMU refuses it), the
rows assert the variable and the value, not the FMU's sentence."""

import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np
import pytest

from wheelset_hunting import adaptive, bogie_cosim, bogie_ssp, coupling, cross_check, ecos
from wheelset_hunting import master_table, units
from wheelset_hunting.errors import FmuRefused, UsageError
from wheelset_hunting.paths import FMI3_FRAME_FMU, FMI3_WHEELSET_FMU, FRAME_FMU, REPO, WHEELSET_FMU

NOT_A_ZIP = REPO / "README.md"
MISSING = REPO / "build" / "Missing.fmu"


@pytest.fixture(scope="module")
def no_description(tmp_path_factory):
    """A zip without modelDescription.xml."""
    path = tmp_path_factory.mktemp("bad") / "NoDescription.fmu"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("binaries/readme.txt", "no model here")
    return path


@pytest.fixture
def kept_folder(tmp_path):
    """A folder with a file of its own, which no command may delete."""
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("keep me")
    return folder


# --- The command lines ---------------------------------------------------------------------

FMI3 = "is an FMI 3.0 FMU"
ROWS = [
    # couple (the generic masters on the bogie)
    (["couple", "--h", "0"], "argument --h: must be > 0"),
    (["couple", "--h", "nan"], "argument --h: expected a finite number"),
    (["couple", "--step", "inf"], "argument --step: expected a finite number"),
    (["couple", "--t-end", "-1"], "argument --t-end: must be > 0"),
    (["couple", "--stop-time", "0"], "argument --stop-time: must be > 0"),
    (["couple", "--h", "1ms"], "argument --h: expected a number, got '1ms'"),
    (["couple", "--adaptive", "--tolerance", "0"], "argument --tolerance: must be > 0"),
    (["couple", "--adaptive", "--tol", "nan"], "argument --tol: expected a finite number"),
    # cosim (bogie_cosim's masters against the reference)
    (["cosim", "--v", "-1"], ("v", "-1")),
    (["cosim", "--v", "0"], ("v", "0")),
    (["cosim", "--v", "nan"], "argument --v: expected a finite number"),
    (["cosim", "--stop-time", "0"], "argument --stop-time: must be > 0"),
    (["cosim", "--t-end", "0.00015"], "not a multiple of the reference's step"),
    (["cosim", "--fmu", FMI3_WHEELSET_FMU], (FMI3, "FMI 2.0")),
    (["cosim", "--frame-fmu", FMI3_FRAME_FMU], (FMI3, "FMI 2.0")),
    (["cosim", "--fmu", NOT_A_ZIP], "is not an FMU: not a zip archive"),
    (["cosim", "--fmu", "{no_description}"], "is not an FMU: the archive has no modelDescription.xml"),
    (["cosim", "--frame-fmu", MISSING], "does not exist"),
    # ssp (the .ssp for libcosim and fmpy's simulate_ssp)
    (["ssp", "--v", "-1"], ("v", "-1")),
    (["ssp", "--v", "0"], ("v", "0")),
    (["ssp", "--v", "0", "--validate"], ("v", "0")),
    (["ssp", "--step", "0", "--t-end", "-1"], "argument --step: must be > 0"),
    (["ssp", "--t-end", "-1"], "argument --t-end: must be > 0"),
    (["ssp", "--step", "nan"], "argument --step: expected a finite number"),
    (["ssp", "--front-y0", "inf"], "argument --front-y0: expected a finite number"),
    (["ssp", "--fmu", FMI3_WHEELSET_FMU], (FMI3, "libcosim")),
    (["ssp", "--frame-fmu", FMI3_FRAME_FMU], (FMI3, "libcosim")),
    (["ssp", "--wheelset-fmu", NOT_A_ZIP], "is not an FMU: not a zip archive"),
    (["ssp", "--fmu", "{no_description}"], "is not an FMU: the archive has no modelDescription.xml"),
    # bogie (critical speeds of the Rust reference)
    (["bogie", "--chi", ",,"], "argument --chi: expected comma-separated numbers"),
    (["bogie", "--chi", "100,nan"], "argument --chi: expected a finite number"),
    (["bogie", "--chi", "-5"], ("chi", "-5")),
    (["bogie", "--frame", "foo=1"], "the frame has no parameter foo"),
    (["bogie", "--frame", "mass=-1"], ("mass", "-1")),
    (["bogie", "--frame", "mass=nan"], "argument --frame: expected a finite number"),
    (["bogie", "--frame", "mass"], "argument --frame: expected NAME=VALUE"),
    (["bogie", "--quick", "--out", NOT_A_ZIP], "is a file, not a folder"),
    # compare-masters
    (["compare-masters", "--v", "-1"], ("v", "-1")),
    (["compare-masters", "--v", "0"], ("v", "0")),
    (["compare-masters", "--v", "nan"], "argument --v: expected a finite number"),
    (["compare-masters", "--stop-time", "0"], "argument --stop-time: must be > 0"),
    (["compare-masters", "--step", "0"], "argument --step: must be > 0"),
    (["compare-masters", "--steps", ","], "argument --steps: expected comma-separated numbers"),
    (["compare-masters", "--step", "0.0013"], "the step 0.0013 s does not divide the end time"),
    (["compare-masters", "--tolerance", "-1"], "argument --tolerance: must be > 0"),
    (["compare-masters", "--tol", "nan"], "argument --tols/--tol: expected a finite number"),
    (["compare-masters", "--masters", ","], "argument --masters: expected comma-separated names"),
    (["compare-masters", "--masters", "Jacobi,bogus"], "unknown masters ['bogus']"),
    (["compare-masters", "--hunting", "--tolerance", "1e-3,1e-4"], "--hunting takes one"),
    (["compare-masters", "--hunting", "--v", "0"], ("v", "0")),
    # cross-check (replaces its folder as a whole)
    (["cross-check", "--out", NOT_A_ZIP], "is a file, not a folder"),
    (["cross-check", "--out", "{kept_folder}"], "not deleting it"),
]


@pytest.mark.parametrize("argv, reason", ROWS, ids=[" ".join(map(str, a)) for a, _ in ROWS])
def test_a_bad_argument_is_refused_with_its_reason(expect_refusal, argv, reason,
                                                   no_description, kept_folder):
    files = {"no_description": no_description, "kept_folder": kept_folder}
    argv = [str(a).format(**files) for a in argv]
    if argv[0] == "ssp":
        argv += ["--out", "refused.ssp"]  # in the run's own working folder, not out/
    parts = (reason,) if isinstance(reason, str) else reason
    line = expect_refusal(argv, parts[0])
    assert all(part in line for part in parts), (argv, line)
    assert (kept_folder / "notes.txt").exists()


def test_couple_reports_the_time_it_reached(tmp_path):
    """Defect 8: a step that does not divide the end time gives a shorter last step, and the
    printed time, the last row of result.csv and the end time asked for are the same."""
    entry_point = Path(sys.executable).parent / "wheelset-hunting"
    done = subprocess.run([str(entry_point), "couple", "--h", "0.0013", "--t-end", "0.01",
                           "--out", str(tmp_path)], capture_output=True, text=True, check=True)
    rows = np.genfromtxt(tmp_path / "result.csv", delimiter=",", names=True)
    assert rows["time"][-1] == 0.01
    assert np.allclose(np.diff(rows["time"]), [0.0013] * 7 + [0.01 - 7 * 0.0013])
    assert "front.y    at 0.01 s:" in done.stdout


# --- The masters in Python: nothing left behind ---------------------------------------------


@pytest.fixture
def scratch(tmp_path, monkeypatch):
    """The temporary folder fmpy extracts into (tempfile.mkdtemp), empty at the start; and the
    count of FMU instances made and freed."""
    from fmpy.fmi2 import FMU2Slave

    folder = tmp_path / "tmp"
    folder.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(folder))
    count = {"made": 0, "freed": 0}
    instantiate, free = FMU2Slave.instantiate, FMU2Slave.freeInstance

    def counted_instantiate(self, *args, **kwargs):
        instantiate(self, *args, **kwargs)
        count["made"] += 1

    def counted_free(self):
        free(self)
        count["freed"] += 1

    monkeypatch.setattr(FMU2Slave, "instantiate", counted_instantiate)
    monkeypatch.setattr(FMU2Slave, "freeInstance", counted_free)

    def left():
        return sorted(p.name for p in folder.iterdir()), count["made"] - count["freed"]

    return left


def bogie_with(**changes):
    units = coupling.bogie_units()
    units.update(changes)
    return units


BAD_UNITS = {
    "start value below its min": (dict(rear=coupling.Unit(WHEELSET_FMU, {"v": 0.0})),
                                  UsageError, ("rear.v", "0")),
    "value below its min": (dict(front=coupling.Unit(WHEELSET_FMU, {"v": -30.0})), UsageError,
                            ("front.v", "-30")),
    "unknown name": (dict(front=coupling.Unit(WHEELSET_FMU, {"vv": 30.0})), UsageError,
                     ("front", "no variable 'vv'")),
    "an output set": (dict(front=coupling.Unit(WHEELSET_FMU, {"y": 0.01})), UsageError,
                      ("front.y is an output",)),
    "FMI 3.0": (dict(frame=coupling.Unit(FMI3_FRAME_FMU)), UsageError,
                ("frame", "FMI 3.0", "only FMI 2.0")),
    "missing file": (dict(frame=coupling.Unit(MISSING)), UsageError, ("does not exist",)),
    "not a zip": (dict(frame=coupling.Unit(NOT_A_ZIP)), UsageError, ("not a zip archive",)),
}


def _check(error, words):
    assert all(word in str(error.value) for word in words), (str(error.value), words)


@pytest.mark.parametrize("case", BAD_UNITS)
@pytest.mark.parametrize("master", ["fixed step", "adaptive"])
def test_a_master_leaves_nothing_behind(scratch, case, master):
    """Defect 9: each error says what is wrong, and leaves no extracted folder and no
    instance."""
    changes, kind, words = BAD_UNITS[case]
    with pytest.raises(kind) as error:
        if master == "adaptive":
            adaptive.cosimulate(bogie_with(**changes), t_end=0.01)
        else:
            coupling.cosimulate(bogie_with(**changes), t_end=0.01)
    _check(error, words)
    assert scratch() == ([], 0)


@pytest.mark.parametrize("master", ["fixed step", "adaptive"])
def test_a_refusal_of_the_fmu_itself_frees_the_instances_made_before(scratch, master,
                                                                     monkeypatch):
    """Defect 9's first case: the FMU refuses fmi2SetReal after two units are initialised.
    The description's ranges now catch v = 0 first, so that check is skipped here to reach
    the FMU's own refusal."""
    monkeypatch.setattr(units, "check_values", lambda *args, **kwargs: None)
    with pytest.raises(FmuRefused) as error:
        run = adaptive.cosimulate if master == "adaptive" else coupling.cosimulate
        run(bogie_with(rear=coupling.Unit(WHEELSET_FMU, {"v": 0.0})), t_end=0.01)
    _check(error, ("rear", "v", "0"))
    assert scratch() == ([], 0)


def test_a_zip_without_a_description_is_no_fmu(scratch, no_description):
    with pytest.raises(UsageError, match="no modelDescription.xml"):
        coupling.cosimulate(bogie_with(frame=coupling.Unit(no_description)), t_end=0.01)
    assert scratch() == ([], 0)


@pytest.mark.parametrize("source, target, words", [
    ("front.y", "frame.front_force_y", "the output is in m, the input in N"),
    ("front.frame_y", "rear.frame_y", "front.frame_y is an input, not an output"),
    ("front.y", "carbody.y", "no unit 'carbody'"),
    ("front.yy", "frame.front_y", "front (WheelsetHunting) has no variable 'yy'"),
])
def test_a_connection_must_join_an_output_to_an_input_in_the_same_unit(scratch, source, target,
                                                                       words):
    with pytest.raises(UsageError) as error:
        coupling.cosimulate(connections=[(source, target)], t_end=0.01)
    _check(error, (words,))
    assert scratch() == ([], 0)


@pytest.mark.parametrize("h, t_end, words", [(0, 2.0, "the communication step"),
                                             (float("nan"), 2.0, "finite"),
                                             (1e-3, -1.0, "the end time")])
def test_a_step_or_end_that_cannot_run_is_refused(scratch, h, t_end, words):
    with pytest.raises(UsageError, match=words):
        coupling.cosimulate(h=h, t_end=t_end)
    assert scratch() == ([], 0)


@pytest.mark.parametrize("h, points", [(0.0013, [0.0013 * k for k in range(8)] + [0.01]),
                                       (3.0, [0.0, 0.01]), (0.001, np.arange(11) * 0.001)])
def test_the_run_ends_at_the_end_time(scratch, h, points):
    """Defect 8: the last point is t_end, with a shorter last step where h does not divide
    it (the FMUs take any step size)."""
    run = coupling.cosimulate(h=h, t_end=0.01)
    assert np.allclose(run["time"], points, rtol=0, atol=1e-15)
    assert run["time"][-1] == 0.01
    assert scratch() == ([], 0)


def test_bogie_cosim_leaves_nothing_behind(scratch):
    for kwargs, kind, words in [(dict(v=0.0), UsageError, ("front", "v", "0")),
                                (dict(v=30.0, frame_fmu=FMI3_FRAME_FMU), UsageError, ("FMI 3.0",)),
                                (dict(v=30.0, wheelset={"chii": 1.0}), UsageError, ("chii",))]:
        with pytest.raises(kind) as error:
            bogie_cosim.cosimulate(str(WHEELSET_FMU), "jacobi", 1e-3, 0.01, **kwargs)
        _check(error, words)
    with pytest.raises(UsageError, match="unknown method"):
        bogie_cosim.cosimulate(str(WHEELSET_FMU), "jacobbi", 1e-3, 0.01, v=30.0)
    assert scratch() == ([], 0)


def test_ecos_does_not_run_past_a_refused_value(scratch):
    """Ecos keeps the FMU's default where the FMU refuses a value or has no such name."""
    signals = {"y": ("m", "y")}
    with pytest.raises(UsageError) as error:
        ecos.simulate({"m": WHEELSET_FMU}, [], {"m": {"v": 0.0}}, signals, 0.01, 1e-3)
    _check(error, ("m", "v", "0"))
    with pytest.raises(UsageError, match="no variable 'vv'"):
        ecos.simulate({"m": WHEELSET_FMU}, [], {"m": {"vv": 1.0}}, signals, 0.01, 1e-3)
    assert scratch() == ([], 0)


def test_the_table_of_masters_checks_before_it_runs(scratch):
    """Every master of the table counts a failure as "diverges": a bad value must stop it
    before the reference runs, not fill the table with failures."""
    with pytest.raises(UsageError) as error:
        master_table.measure(0.01, v=0.0, steps=[1e-3], tolerances=[])
    _check(error, ("v", "0"))
    assert scratch() == ([], 0)


def test_cross_check_never_deletes_a_folder_that_is_not_its_own(kept_folder):
    with pytest.raises(UsageError, match="not deleting it"):
        cross_check.write(kept_folder, [])
    assert (kept_folder / "notes.txt").read_text() == "keep me"


# --- The .ssp ----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def good_ssp(tmp_path_factory):
    folder = tmp_path_factory.mktemp("ssp")
    return {ssv: bogie_ssp.write_ssp(folder / f"bogie-{ssv}.ssp", WHEELSET_FMU, FRAME_FMU,
                                     ssv=ssv) for ssv in ("inline", "files")}


def variant(good, path, ssd=lambda text: text, drop=(), add=None):
    """A copy of the .ssp `good` with its SSD changed, members dropped or added."""
    with zipfile.ZipFile(good) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            if item.filename in drop:
                continue
            data = src.read(item)
            if item.filename == "SystemStructure.ssd":
                data = ssd(data.decode()).encode()
            dst.writestr(item, data)
        for name, data in (add or {}).items():
            dst.writestr(name, data)
    return path


def speed(value):
    return lambda text: text.replace('<ssv:Real value="30.0"', f'<ssv:Real value="{value}"')


MALFORMED = {
    "not a zip": (None, "not a zip archive"),
    "no SSD": (dict(drop=["SystemStructure.ssd"]), "no SystemStructure.ssd"),
    "truncated SSD": (dict(ssd=lambda t: t[: len(t) // 2]), "not well-formed XML"),
    "unknown connector": (dict(ssd=lambda t: t.replace('name="frame_psid"', 'name="frame_psi_d"')),
                          "connector front.frame_psi_d"),
    "connection to nothing": (dict(ssd=lambda t: t.replace('endConnector="frame_y"',
                                                           'endConnector="frame_q"', 1)),
                              "front.frame_q, which is no connector"),
    "connector of the wrong kind": (dict(ssd=lambda t: t.replace(
        '<ssd:Connector name="frame_y" kind="input"',
        '<ssd:Connector name="frame_y" kind="output"', 1)),
        "connector front.frame_y is of kind output"),
    "connector in another unit": (dict(ssd=lambda t: t.replace(
        '<ssd:Connector name="frame_y" kind="input">\n            <ssc:Real />',
        '<ssd:Connector name="frame_y" kind="input">\n            <ssc:Real unit="mm" />', 1)),
        "connector front.frame_y is in mm, the variable in m"),
    "missing FMU": (dict(drop=["resources/BogieFrame.fmu"]), "resources/BogieFrame.fmu is not in"),
    "FMI 3.0 FMU": (dict(drop=["resources/BogieFrame.fmu"],
                         add={"resources/BogieFrame.fmu": FMI3_FRAME_FMU.read_bytes()}),
                    "is an FMI 3.0 FMU: libcosim"),
    "v below its min": (dict(ssd=speed(-1.0)), "front.v = -1.0"),
    "v just below its min": (dict(ssd=speed(0.0)), "front.v = 0.0 is below its minimum"),
    "bound to text": (dict(ssd=speed("fast")), "'fast', not a number"),
}


@pytest.mark.parametrize("case", MALFORMED)
@pytest.mark.parametrize("master", ["validate", "run_libcosim", "run_fmpy_ssp"])
def test_a_malformed_ssp_is_refused_with_its_reason(scratch, good_ssp, tmp_path, case, master):
    """Defect 10: what the schema cannot see is refused before a master gets the file."""
    change, words = MALFORMED[case]
    path = tmp_path / "case.ssp"
    if change is None:
        path.write_text("not an archive")
    else:
        variant(good_ssp["inline"], path, **change)
    with pytest.raises((UsageError, FmuRefused)) as error:
        if master == "validate":
            bogie_ssp.validate(path)
        else:
            getattr(bogie_ssp, master)(path, 0.01, 1e-3)
    assert words in str(error.value)
    assert scratch() == ([], 0)


def test_a_default_experiment_that_cannot_run_fails_validation(scratch, good_ssp, tmp_path):
    path = variant(good_ssp["inline"], tmp_path / "case.ssp",
                   ssd=lambda t: t.replace('stopTime="2.0"', 'stopTime="-1.0"'))
    with pytest.raises(UsageError, match="the end time: must be > 0"):
        bogie_ssp.validate(path)
    assert scratch() == ([], 0)


def test_a_missing_ssv_is_refused(scratch, good_ssp, tmp_path):
    path = variant(good_ssp["files"], tmp_path / "case.ssp", drop=["resources/front.ssv"])
    with pytest.raises(UsageError, match="resources/front.ssv is not in the archive"):
        bogie_ssp.run_libcosim(path, 0.01, 1e-3)
    assert scratch() == ([], 0)


@pytest.mark.parametrize("value", [-1.0, 0.0])
def test_libcosim_never_gets_a_value_that_aborts_it(good_ssp, tmp_path, value):
    """Defect 10: libcosim aborts the process (SIGABRT) when an FMU refuses a bound value;
    run_libcosim refuses the file first, so the process ends with an error, not a signal."""
    path = variant(good_ssp["inline"], tmp_path / "v.ssp", ssd=speed(value))
    code = ("import sys; from wheelset_hunting import bogie_ssp\n"
            "try:\n    bogie_ssp.run_libcosim(sys.argv[1], 0.01, 1e-3)\n"
            "except Exception as error:\n    print(type(error).__name__, error); sys.exit(3)\n")
    done = subprocess.run([sys.executable, "-c", code, str(path)], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 3, (done.returncode, done.stderr[-2000:])
    assert "v" in done.stdout and f"{value:g}" in done.stdout, done.stdout


@pytest.mark.parametrize("kwargs, kind, words", [
    (dict(v=-1.0), UsageError, ("front.v", "-1")),
    (dict(v=0.0), UsageError, ("v", "0")),
    (dict(step=0.0, t_end=-1.0), UsageError, ("the step",)),
    (dict(t_end=float("inf")), UsageError, ("the end time", "finite")),
    (dict(wheelset_fmu=FMI3_WHEELSET_FMU), UsageError, ("FMI 3.0", "libcosim")),
    (dict(frame={"mass": -1.0}), UsageError, ("frame.mass", "-1")),
])
def test_write_ssp_refuses_what_cannot_run(scratch, tmp_path, kwargs, kind, words):
    """Defect 10: such a file used to be written and reported valid against the schema."""
    with pytest.raises(kind) as error:
        bogie_ssp.write_ssp(tmp_path / "bogie.ssp", **{"wheelset_fmu": WHEELSET_FMU, **kwargs})
    _check(error, words)
    assert not (tmp_path / "bogie.ssp").exists()
    assert scratch() == ([], 0)
