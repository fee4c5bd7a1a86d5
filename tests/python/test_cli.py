"""The command line `wheelset-hunting` (wheelset_hunting.cli): every subcommand is there,
its help works instantly without a built FMU and without importing the heavy modules, every
option is documented, the same ideas have the same option names, the defaults come from the
code that owns them, and a real run prints the summary."""

import argparse
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from wheelset_hunting.cli import COMMANDS, build_parser, main
from wheelset_hunting.paths import REPO, WHEELSET_FMU

EXPECTED = ["simulate", "study", "map", "contact", "bogie", "cosim", "couple", "ssp",
            "compare-masters", "cross-check", "track", "benchmark", "study-benchmark",
            "peak-accuracy", "continue", "vehicle"]
"""The subcommands of issue 25, one per script, the continuation of issue 27 and the whole
vehicle of issue 28."""
HEAVY = ["fmpy", "dask", "distributed", "matplotlib", "scipy", "pandas", "pyarrow", "libcosimpy"]
"""Modules that building the parser and printing a help must not import."""
ENTRY_POINT = Path(sys.executable).parent / "wheelset-hunting"
CLEAN_ENV = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8"}

HELP_PROBE = """
import json, sys
from pathlib import Path
import wheelset_hunting.paths as paths
# No built FMU, no reference binary: every file the commands could read is elsewhere.
for name in ("WHEELSET_FMU", "FRAME_FMU", "MONOLITHIC_FMU", "FMI3_WHEELSET_FMU",
             "FMI3_FRAME_FMU", "REFERENCE_BINARY"):
    setattr(paths, name, Path("/nonexistent") / getattr(paths, name).name)
from wheelset_hunting.cli import main
try:
    main(json.loads(sys.argv[1]))
    code = None
except SystemExit as exit:
    code = exit.code
print(json.dumps({"code": code, "heavy": sorted(set(sys.argv[2:]) & set(sys.modules))}))
"""


def subcommands():
    """{name: the subcommand's parser}."""
    action = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return dict(action.choices)


def options(parser):
    """The visible options of a parser (not --help, not the hidden aliases)."""
    return [a for a in parser._actions
            if a.option_strings and a.help != argparse.SUPPRESS and not isinstance(a, argparse._HelpAction)]


def test_the_help_lists_every_subcommand():
    assert list(COMMANDS) == EXPECTED
    run = subprocess.run([str(ENTRY_POINT), "--help"], capture_output=True, text=True, env=CLEAN_ENV)
    assert run.returncode == 0, run.stderr
    listed = re.findall(r"^    (\S+)", run.stdout, re.M)
    assert listed == EXPECTED


@pytest.mark.parametrize("command", EXPECTED)
def test_each_help_works_without_an_fmu_and_imports_nothing_heavy(command, tmp_path):
    """`wheelset-hunting COMMAND --help` in a clean environment, every FMU path pointed at a
    file that does not exist: exit 0, a usage line, none of the heavy modules imported."""
    run = subprocess.run([sys.executable, "-c", HELP_PROBE, json.dumps([command, "--help"]), *HEAVY],
                         capture_output=True, text=True, env=CLEAN_ENV, cwd=tmp_path, timeout=60)
    assert run.returncode == 0, run.stderr
    *help_text, verdict = run.stdout.splitlines()
    assert json.loads(verdict) == {"code": 0, "heavy": []}, run.stdout
    assert help_text[0].startswith(f"usage: wheelset-hunting {command}")


def test_the_probe_sees_what_a_run_imports(tmp_path):
    """Not vacuous: the probe sees the heavy modules a command imports when it runs, and the
    FMU paths it patched away (a run needs --fmu then)."""
    argv = ["simulate", "--stop-time", "0.01", "--out", str(tmp_path)]
    missing = subprocess.run([sys.executable, "-c", HELP_PROBE, json.dumps(argv), *HEAVY],
                             capture_output=True, text=True, env=CLEAN_ENV, cwd=tmp_path, timeout=60)
    assert json.loads(missing.stdout.splitlines()[-1]) == {"code": 2, "heavy": []}
    assert "argument --fmu: /nonexistent/WheelsetHunting.fmu does not exist" in missing.stderr
    argv += ["--fmu", str(WHEELSET_FMU)]
    run = subprocess.run([sys.executable, "-c", HELP_PROBE, json.dumps(argv), *HEAVY],
                         capture_output=True, text=True, env=CLEAN_ENV, cwd=tmp_path, timeout=60)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout.splitlines()[-1]) == {"code": None, "heavy": ["fmpy", "matplotlib"]}


def test_the_entry_point_and_the_shims_give_the_same_help():
    """The console script, `python -m wheelset_hunting.cli` and scripts/*.py are one CLI."""
    def help_of(*command):
        run = subprocess.run([*command, "--help"], capture_output=True, text=True, env=CLEAN_ENV)
        assert run.returncode == 0, run.stderr
        return run.stdout

    simulate = help_of(str(ENTRY_POINT), "simulate")
    assert help_of(sys.executable, "-m", "wheelset_hunting.cli", "simulate") == simulate
    assert help_of(sys.executable, str(REPO / "scripts" / "simulate.py")) == simulate
    study = REPO / "scripts" / "study.py"
    assert help_of(sys.executable, str(study)) == help_of(str(ENTRY_POINT), "study")
    assert help_of(sys.executable, str(study), "map") == help_of(str(ENTRY_POINT), "map")
    assert help_of(sys.executable, str(study), "contact") == help_of(str(ENTRY_POINT), "contact")


def test_every_option_has_a_help_with_its_default():
    """A non-empty help for every option; every option that takes a value states its default
    (or that it is required)."""
    missing, no_default = [], []
    for name, parser in subcommands().items():
        for action in options(parser):
            flag = f"{name} {action.option_strings[0]}"
            if not (action.help or "").strip():
                missing.append(flag)
            elif action.nargs != 0 and not re.search(r"default|required", action.help):
                no_default.append(flag)
    assert missing == [] and no_default == []


def test_end_time_step_and_tolerance_have_one_name_each():
    """--stop-time, --step, --tolerance and nothing else (--sweep-step is a speed step in
    m/s); the old spellings are at most hidden aliases."""
    names = {flag for parser in subcommands().values() for a in options(parser)
             for flag in a.option_strings}
    timing = {n for n in names if re.search(r"time|end|step|tol|dur|^--dt$|^--h$", n)}
    assert timing == {"--stop-time", "--step", "--tolerance", "--sweep-step"}
    assert "--fmu" in names and "--out" in names


def test_old_spellings_are_hidden_aliases():
    parser = build_parser()
    args = parser.parse_args(["couple", "--t-end", "0.5", "--h", "2e-3", "--tol", "1e-3"])
    assert (args.stop_time, args.step, args.tolerance) == (0.5, 2e-3, 1e-3)
    args = parser.parse_args(["track", "--duration", "3", "--dt", "0.01"])
    assert (args.stop_time, args.step) == (3.0, 0.01)
    assert parser.parse_args(["couple"]).stop_time == 2.0  # the alias leaves the default alone


def test_the_study_defaults_are_stated_once():
    """The study's command defaults are Options' fields, and Options' limits and sweep are
    the Settings' defaults."""
    from dataclasses import fields

    from wheelset_hunting.study.options import Options
    from wheelset_hunting.study.settings import Settings

    study = subcommands()["study"]
    defaults = {f.name: f.default for f in fields(Options) if f.name not in ("out", "param")}
    for action in study._actions:
        if action.dest in defaults and action.dest != "fmu":
            assert action.default == defaults[action.dest], action.dest
    assert study.get_default("fmu") == str(Options.fmu)
    assert Options.top_speed == Settings.sweep_high
    assert Options.sweep_step == Settings.sweep_step
    assert Options.amplitude_limit * 1e-3 == Settings.amplitude_limit
    assert study.get_default("top_speed") == Settings.sweep_high


def test_a_missing_fmu_is_one_error_line(tmp_path):
    missing = tmp_path / "missing.fmu"
    run = subprocess.run([str(ENTRY_POINT), "simulate", "--fmu", str(missing)],
                         capture_output=True, text=True, env=CLEAN_ENV)
    assert run.returncode == 2
    assert "Traceback" not in run.stderr
    assert run.stderr.splitlines()[-1] == (f"wheelset-hunting simulate: error: argument --fmu: "
                                           f"{missing} does not exist (scripts/build_fmu.sh builds the FMUs)")


def test_bad_values_are_argparse_errors(capsys):
    for argv in (["study", "--out", "x", "--chi", "50,abc"], ["map", "--out", "x", "--param", "ky=1:2"],
                 ["bogie", "--frame", "cx2=big"]):
        with pytest.raises(SystemExit) as exit:
            main(argv)
        assert exit.value.code == 2, argv
        assert "error: argument" in capsys.readouterr().err


def test_simulate_prints_the_summary(tmp_path):
    """One real run against the built FMU: the summary of scripts/run.sh, 2 s long."""
    from wheelset_hunting.fmu import start_values

    assert WHEELSET_FMU.exists(), f"{WHEELSET_FMU} is missing: run scripts/build_fmu.sh first"
    run = subprocess.run([str(ENTRY_POINT), "simulate", "--stop-time", "2", "--out", str(tmp_path)],
                         capture_output=True, text=True, env={**CLEAN_ENV, "HOME": str(tmp_path)},
                         cwd=REPO, timeout=120)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    starts = start_values(WHEELSET_FMU)
    v, chi = starts["v"], starts["chi"]
    plot = tmp_path / f"displacement_v{v:g}_chi{chi:g}.png"
    assert lines[0] == f"law=displacement v={v} m/s ({v * 3.6:.1f} km/h) chi={chi}"
    assert lines[1].startswith("linear critical speed (eigenvalues): ")
    assert re.fullmatch(r"steady hunting \(t >= 1\.5 s\): amplitude y = \d+\.\d{4} mm, "
                        r"psi = \d+\.\d{4} mrad, frequency = \d+\.\d{4} Hz", lines[2]), lines[2]
    assert lines[3].startswith("max |Y| = ")
    assert lines[4] == f"plot written to {plot}" and plot.stat().st_size > 0
    assert len(lines) == 5


def test_the_cli_has_no_old_script_bodies():
    """The scripts are shims: each calls the CLI and holds no options of its own."""
    for script in sorted((REPO / "scripts").glob("*.py")):
        text = script.read_text()
        assert "from wheelset_hunting.cli import main" in text, script.name
        assert "add_argument" not in text, script.name
    assert os.access(ENTRY_POINT, os.X_OK)


def test_main_returns_none_so_the_console_script_exits_0(monkeypatch):
    """A command's `run` may return its results (the study returns them); `main` does not, or
    the console script's sys.exit(main()) would print them and exit 1."""
    import wheelset_hunting.cli.cross_check as command

    monkeypatch.setattr(command, "run", lambda args: {"results": 1})
    assert main(["cross-check", "--out", "unused"]) is None
