"""Bad arguments of the study's commands (simulate, study, map, contact, track, benchmark,
study-benchmark, peak-accuracy), issue 26 defects 6 and 7: each gives one line with its
reason and exit status 2, no traceback, nothing left in the temporary folder, and fails
fast (the FMU checks the values once, before any sweep). Also the mechanism that carries
the FMU's reason: `wheelset_hunting.fmu.Fmu` and refusals from dask workers."""

import pickle
import zipfile

import pytest

from wheelset_hunting.errors import FmuRefused
from wheelset_hunting.fmu import Segment, instantiate, model_from_path
from wheelset_hunting.laws import LAWS
from wheelset_hunting.paths import WHEELSET_FMU

HANG = 60
"""Seconds after which a refusal counts as hung (a guard, not a measurement: a refusal is
parsing, reading the FMU and setting each value once, under half a second on an idle machine;
before the checks, `--workers 0` waited 33 s and `--top-speed 1e6` ran past 5 minutes)."""

STUDY = ["study", "--out", "out", "--scheduler", "serial"]
MAP = ["map", "--out", "out", "--scheduler", "serial"]
CONTACT = ["contact", "--out", "out", "--scheduler", "serial"]

# (argv, what the line must contain, words that the FMU's own reason must contain; None
# where the command line refuses it before asking the FMU)
ROWS = [
    # The FMU's ranges, checked on one instance before the sweep.
    (STUDY + ["--chi", "-5"], "--chi -5: ", ("chi", "-5")),
    (STUDY + ["--chi", "50,-5"], "--chi -5: ", ("chi", "-5")),
    (STUDY + ["--top-speed", "-1"], "argument --top-speed: must be > 0, got -1", None),
    # Once accepted by fmi2SetReal and refused by the first step: now outside chi's range.
    (STUDY + ["--chi", "1e300"], "--chi 1e+300: ", ("chi", "1e300")),
    (CONTACT + ["--mu", "0"], "--mu 0: ", ("mu", "0")),
    (CONTACT + ["--flange-clearance", "-1"], "--flange-clearance -1: ", ("flange_clearance", "-1")),
    (CONTACT + ["--flange-stiffness", "-1"], "--flange-stiffness -1: ", ("flange_stiffness", "-1")),
    (CONTACT + ["--chi", "-5"], "--chi -5: ", ("chi", "-5")),
    (MAP + ["--param", "damper_y.a=-1:1:2"], "--param damper_y.a=-1: ", ("damper_y.a", "-1")),
    (MAP + ["--param", "damper.c=-2:1:2"], "--param damper.c=-2: ", ("c", "-2")),
    (["simulate", "--chi", "-5"], "--chi -5: ", ("chi", "-5")),
    (["simulate", "--v", "-1"], "--v -1: ", ("v", "-1")),
    # Numbers the command line checks itself.
    (STUDY + ["--chi", "nan"], "argument --chi: expected a finite number, got 'nan'", None),
    (STUDY + ["--chi", "50,inf"], "argument --chi: expected a finite number, got 'inf'", None),
    (STUDY + ["--chi", ",,"], "argument --chi: expected comma-separated numbers, got ',,'", None),
    (STUDY + ["--chi", "50,,100"], "argument --chi: expected comma-separated numbers", None),
    # The FMU's range of v (1e6 m/s once ran past 5 minutes for one point).
    (STUDY + ["--top-speed", "1e6"], "--top-speed 1e+06: ", ("v", "<= 300")),
    (STUDY + ["--top-speed", "nan"], "argument --top-speed: expected a finite number", None),
    (STUDY + ["--sweep-step", "0"], "argument --sweep-step: must be > 0, got 0", None),
    (STUDY + ["--sweep-step", "-2"], "argument --sweep-step: must be > 0, got -2", None),
    (STUDY + ["--amplitude-limit", "-1"], "argument --amplitude-limit: must be > 0, got -1", None),
    (STUDY + ["--force-limit", "nan"], "argument --force-limit: expected a finite number", None),
    (STUDY + ["--force-limit", "0"], "argument --force-limit: must be > 0, got 0", None),
    (STUDY + ["--axle-load", "-75000"], "argument --axle-load: must be > 0", None),
    (STUDY + ["--workers", "0"], "argument --workers: must be >= 1, got 0", None),
    (STUDY + ["--workers", "1.5"], "argument --workers: expected a whole number, got '1.5'", None),
    (["study", "--out", "out", "--scheduler", "bogus://x"],
     "--scheduler bogus://x: unknown address scheme 'bogus'", None),
    # Files that are no FMU.
    (STUDY + ["--fmu", "missing.fmu"], "argument --fmu: missing.fmu does not exist", None),
    (STUDY + ["--fmu", "{not_zip}"], "is not an FMU: not a zip archive", None),
    (STUDY + ["--fmu", "{no_description}"], "is not an FMU: the archive has no modelDescription.xml", None),
    (MAP + ["--param", "ky=1:2:2", "--fmu", "{not_zip}"], "is not an FMU: not a zip archive", None),
    (CONTACT + ["--fmu", "{no_description}"], "the archive has no modelDescription.xml", None),
    (["simulate", "--fmu", "{not_zip}"], "is not an FMU: not a zip archive", None),
    (["peak-accuracy", "--fmu", "{not_zip}"], "is not an FMU: not a zip archive", None),
    (["peak-accuracy", "--fmu", "missing.fmu"], "missing.fmu does not exist", None),
    (["benchmark", "--fmu", "{no_description}"], "the archive has no modelDescription.xml", None),
    (["study-benchmark", "--fmu", "{not_zip}"], "is not an FMU: not a zip archive", None),
    (["track", "--fmu", "{not_zip}"], "argument --fmu: ", None),
    # How the critical speeds are found.
    (STUDY + ["--method", "bisection"], "argument --method: invalid choice: 'bisection'", None),
    (MAP + ["--param", "ky=1:2:2", "--method", "eigenvalues"],
     "argument --method: invalid choice: 'eigenvalues'", None),
    # The map: what a grid can vary.
    (MAP + ["--param", "foo=1:2:3"], "--param foo: is not a parameter of WheelsetHunting.fmu", None),
    (MAP + ["--param", "damper_y.alfa=1:2:3"], "close names: damper_y.alpha", None),
    (MAP + ["--param", "y0=0.001:0.01:2"], "--param y0: is an initial state", None),
    (MAP + ["--param", "psid0=0:1:2"], "--param psid0: is an initial state", None),
    (MAP + ["--param", "v=50:100:2"], "--param v: the map's results are speeds", None),
    (MAP + ["--param", "track_y=0:1:2"], "--param track_y: is an input of the FMU", None),
    (MAP + ["--param", "chi=50:100:2"], "--param chi: the creep coefficients are --chi", None),
    (MAP + ["--param", "v_crit_linear=1:2:2"], "is not a parameter of WheelsetHunting.fmu", None),
    (MAP + ["--param", "creep_law=0:1:3"], "creep_law is an Integer variable, got 0.5", None),
    (MAP + ["--param", "ky=1:2:0"], "argument --param: N must be >= 1", None),
    (MAP + ["--param", "ky=1:2:-3"], "argument --param: N must be >= 1", None),
    (MAP + ["--param", "ky=nan:2:3"], "argument --param: LO and HI must be finite", None),
    (MAP + ["--param", "ky=0:2:3:log"], "argument --param: a log grid needs LO, HI > 0", None),
    (MAP + ["--param", "ky=1:2:3:lin"], "argument --param: expected NAME=LO:HI:N[:log]", None),
    (MAP + ["--param", "ky=1:2:2", "--param", "kx=1:2:2", "--param", "m0=1:2:2"],
     "--param given 3 times: the heat map has two axes", None),
    (MAP + ["--param", "ky=1:2:2", "--param", "ky=3:4:2"], "--param ky: ky is mapped twice", None),
    (MAP + ["--param", "damper.c=1:2:2", "--param", "damper_y.c=1:2:2"],
     "--param damper_y.c: damper_y.c is mapped twice (also by --param damper.c)", None),
    (MAP + ["--param", "ky=1:2:2", "--chi", ",,"], "argument --chi: expected comma-separated", None),
    # The contact study's laws.
    (CONTACT + ["--laws", ","], "argument --laws: expected comma-separated names, got ','", None),
    (CONTACT + ["--laws", "linear,"], "argument --laws: expected comma-separated names", None),
    (CONTACT + ["--laws", "linaer"], "--laws: unknown law 'linaer'", None),
    (CONTACT + ["--laws", "none,none"], "--laws: a law given twice", None),
    (CONTACT + ["--mu", "nan"], "argument --mu: expected a finite number", None),
    # simulate, track, the benchmarks.
    (["simulate", "--step", "0"], "argument --step: must be > 0, got 0", None),
    (["simulate", "--stop-time", "nan"], "argument --stop-time: expected a finite number", None),
    (["simulate", "--stop-time", "0.01", "--step", "1"], "--step 1 is longer than the run", None),
    (["track", "--v", "0"], "argument --v: must be > 0, got 0", None),
    (["track", "--step", "0"], "argument --step: must be > 0, got 0", None),
    (["track", "--stop-time", "-1"], "argument --stop-time: must be > 0, got -1", None),
    (["track", "--wavelength-min", "200"], "--wavelength-min 200 must be below --wavelength-max 120", None),
    (["track", "--wavelength-max", "0"], "argument --wavelength-max: must be > 0, got 0", None),
    (["track", "--delay", "inf"], "argument --delay: expected a finite number", None),
    (["benchmark", "--repeat", "0"], "argument --repeat: must be >= 1, got 0", None),
    (["benchmark", "--fuzz-calls", "-1"], "argument --fuzz-calls: must be >= 0, got -1", None),
    (["study-benchmark", "--workers", "0"], "argument --workers: must be >= 1, got 0", None),
    (["study-benchmark", "--repeat", "0"], "argument --repeat: must be >= 1, got 0", None),
    (["study-benchmark", "--skip-paper", "--skip-table", "--skip-map", "--skip-contact",
      "--skip-bogie"],
     "leave nothing to time", None),
    (["study-benchmark", "--methods", "continuation,guess"], "--methods: unknown method 'guess'", None),
    (["study-benchmark", "--baseline", "nowhere"], "--baseline nowhere: no folder paper", None),
    # The whole vehicle.
    (["vehicle", "--chi", "0"], "argument --chi: ", None),
    (["vehicle", "--nonlinear-chi", "nan"], "argument --nonlinear-chi: ", None),
    (["vehicle", "--v", "-1"], "argument --v: must be > 0, got -1", None),
    (["vehicle", "--chi", "2e4", "--no-nonlinear"], "chi must be <= 10000 (got 20000)", None),
    (["vehicle", "--workers", "0"], "argument --workers: ", None),
]


@pytest.fixture(scope="module")
def bad_fmus(tmp_path_factory):
    """A file that is not a zip, and a zip without modelDescription.xml, both named .fmu."""
    folder = tmp_path_factory.mktemp("bad_fmus")
    (folder / "not_zip.fmu").write_text("not an FMU\n")
    with zipfile.ZipFile(folder / "no_description.fmu", "w") as z:
        z.writestr("binaries/linux64/readme.txt", "no model description\n")
    return {"not_zip": folder / "not_zip.fmu", "no_description": folder / "no_description.fmu"}


@pytest.mark.parametrize("argv, reason, fmu_words", ROWS, ids=[" ".join(r[0]) for r in ROWS])
def test_a_bad_argument_is_refused_in_one_line(expect_refusal, bad_fmus, argv, reason, fmu_words):
    argv = [a.format(**bad_fmus) for a in argv]
    line = expect_refusal(argv, reason, timeout=HANG)
    if fmu_words is not None:
        # The FMU's own reason after what the user gave, not fmpy's "status 3 (error)".
        said = line.split(" refused: ", 1)
        assert len(said) == 2 and "status 3" not in line, line
        assert all(word in said[1] for word in fmu_words), line


# --- the mechanism: Fmu turns a refused call into FmuRefused with the FMU's reason ---------

def test_a_refused_set_carries_the_fmus_reason():
    model = model_from_path(WHEELSET_FMU)
    with pytest.raises(FmuRefused, match=r"fmi2SetReal refused: .*chi.*-5"):
        model.start({"chi": -5.0})
    model.start({})  # the instance is usable again


def test_a_loud_instance_prints_and_keeps_the_reason(capfd):
    with pytest.raises(FmuRefused, match=r"mu.*\b0\b"):
        instantiate(WHEELSET_FMU, "loud", {"mu": 0.0}, quiet=False)
    printed = capfd.readouterr().out
    assert "[ERROR]" in printed and "mu" in printed, printed


def test_a_refused_first_step_is_an_error_not_an_abort():
    """From start values the FMU accepted, a first step it refuses is about the case: the
    advance loop raised nothing and returned `aborted` before. Each value is inside its
    range, together they make the creep damping 2*chi*Q/v of the lightest wheelset so stiff
    (1e11 1/s) that the first step needs more than the FMU's 10^6 integrator steps."""
    model = model_from_path(WHEELSET_FMU)
    stiff = {"m0": 1.0, "I0z": 1.0, "chi": 1e4, "Q": 1e7, "v": 1.0}
    with pytest.raises(FmuRefused, match=r"fmi2DoStep refused: more than 1000000 steps"):
        model.run(stiff, [Segment(0.01, 0.01)], ["y"])


def test_a_diverging_run_still_aborts():
    """Above the critical speed the linear laws grow until the FMU refuses a step: the sweeps
    rely on that ending the run (`aborted`), not raising."""
    model = model_from_path(WHEELSET_FMU)
    run = model.run({**LAWS["none"], "chi": 100.0, "v": 140.0}, [Segment(200.0, 0.01)], ["y"])
    assert run["aborted"] and 1.0 < run["time"][-1] < 200.0, run["time"][-1]


def test_a_refusal_survives_pickling():
    refused = pickle.loads(pickle.dumps(FmuRefused("study: fmi2SetReal refused: chi must be >= 0")))
    assert isinstance(refused, FmuRefused) and "chi must be >= 0" in str(refused)


@pytest.mark.parametrize("scheduler", ["local", "dask"])
def test_a_refusal_on_a_worker_reaches_the_client(scheduler):
    """A task refused on a worker (past the checks before the sweep) arrives as FmuRefused
    with the FMU's reason, not as fmpy's exception, which cannot be unpickled."""
    from wheelset_hunting.study.runner import Runner
    from wheelset_hunting.study.settings import Settings

    runner = Runner(WHEELSET_FMU, None, scheduler, workers=1, progress=False)
    try:
        with pytest.raises(FmuRefused, match=r"refused: .*chi.*-5"):
            runner.map("critical", [{"values": {**LAWS["linear"], "chi": -5.0},
                                     "settings": Settings().as_dict()}])
    finally:
        runner.close()


def test_a_mapped_parameter_varies_the_rows_and_the_message_names_the_figure(tmp_path, capsys):
    """What a map can vary it honours (y0 and v wrote identical rows; now refused above), and
    the message lists every file written, the heat map last (it ended "map.parquet and ")."""
    import pandas as pd

    from wheelset_hunting.cli import main

    out = tmp_path / "map"
    main(["map", "--out", str(out), "--law", "linear", "--param", "ky=5e5:2e6:2", "--chi", "100",
          "--scheduler", "serial", "--top-speed", "60", "--sweep-step", "10", "--no-progress"])
    rows = pd.read_csv(out / "map.csv")
    assert list(rows.ky) == [5e5, 2e6] and rows.v_linear.nunique() == 2, rows
    message = capsys.readouterr().out.strip().splitlines()[-1]
    assert message.endswith(f"wrote {out / 'map.csv'}, map.parquet and map_v_limit.png"), message
    assert (out / "map_v_limit.png").stat().st_size > 0
