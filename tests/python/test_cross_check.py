"""scripts/cross_check.py's folder in the FMI cross-check layout, for the FMI 2.0 and the
FMI 3.0 edition: fmpy's own validator (fmpy.cross_check.validate_vendor_repo) finds no
problem in it, and its checks of one test FMU and one result, which the validator skips for
FMI 3.0, none in the 3.0 rows; every test FMU folder has its files; the pass marks are what
the cross-check's comparison of the written results says, and the Co-Simulation results of
fmpy, libcosim (2.0 only) and Ecos pass."""

import shutil
import zipfile

from fmpy import read_model_description
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import read_csv, validate_repo
from fmpy.util import read_ref_opt_file

from wheelset_hunting import cross_check


def test_the_cross_check_folder_validates_and_the_masters_pass(fmu_path, frame_fmu, tmp_path):
    models = {"2.0": cross_check.models(fmu_path, frame_fmu), "3.0": cross_check.models3()}
    for model in models["3.0"]:
        assert model.fmu.exists(), f"{model.fmu} is missing: run scripts/build_fmu.sh first"
    out = tmp_path / "xc"
    verdicts = cross_check.write(out, models["2.0"] + models["3.0"])

    fmus, results, problems = validate_repo(str(out))
    assert problems == []
    # validate_repo counts the 3.0 rows but checks 1.0 and 2.0 only; validate checks all.
    assert cross_check.validate(out) == (fmus, results, [])
    platforms = {"2.0": {"linux64", "win64"},
                 "3.0": {"x86_64-linux", "x86_64-windows", "aarch64-linux"}}
    n = len(models["2.0"])
    assert n == len(models["3.0"]) == 4
    assert fmus == n * 2 * (len(platforms["2.0"]) + len(platforms["3.0"]))
    # fmpy CS and ME, libcosim and Ecos CS on 2.0; fmpy CS and ME and Ecos CS on 3.0.
    assert results == len(verdicts) == n * 4 + n * 3
    assert {importer for (fmi, _, importer, _) in verdicts if fmi == "3.0"} == {"fmpy", "Ecos"}

    for fmi, edition in models.items():
        for model in edition:
            folders = sorted((out / "fmus" / fmi).glob(f"*/*/*/*/{model.name}"))
            assert {(f.parts[-5], f.parts[-4]) for f in folders} == \
                {(i, p) for i in ("cs", "me") for p in platforms[fmi]}
            for folder in folders:
                names = {p.name for p in folder.iterdir()}
                assert {f"{model.name}{s}" for s in (".fmu", "_ref.csv", "_ref.opt",
                                                     "_in.csv")} <= names
                assert "ReadMe.md" in names
                fmu = folder / f"{model.name}.fmu"
                assert read_model_description(str(fmu)).fmiVersion == fmi
                if fmi == "3.0":  # the platform tuple names the binary's folder
                    with zipfile.ZipFile(fmu) as z:
                        assert any(n.startswith(f"binaries/{folder.parts[-4]}/")
                                   for n in z.namelist())

    for (fmi, interface, importer, model), passed in verdicts.items():
        if interface == "cs":
            assert passed, (fmi, importer, model)
        marker = "passed" if passed else "failed"
        [folder] = [m.parent for m in out.glob(
            f"results/{fmi}/{interface}/{cross_check.HOST[fmi]}/{importer}/*/*/*/{model}/{marker}")]
        # The mark is the rule's verdict on the files as written (a failed run has no result).
        fmu_folder = next(out.glob(f"fmus/{fmi}/{interface}/*/*/*/{model}"))
        opt = read_ref_opt_file(str(fmu_folder / f"{model}_ref.opt"))
        result_file = folder / f"{model}_out.csv"
        if result_file.exists():
            problem = validate_result(read_csv(str(result_file)),
                                      read_csv(str(fmu_folder / f"{model}_ref.csv")),
                                      opt["StartTime"], opt["StopTime"])
            assert (problem is None) == passed, (fmi, interface, importer, model, problem)
        else:
            assert not passed
    # The same FMU behind the other standard: the same verdicts.
    assert {k[1:]: v for k, v in verdicts.items() if k[0] == "3.0"} == \
        {k[1:]: v for k, v in verdicts.items() if k[0] == "2.0" and k[2] != "libcosim"}

    # The 3.0 checks are live: a wrong variable name in the reference of a 3.0 row (copied
    # alone) is found by validate, not by validate_repo.
    row = next(out.glob("fmus/3.0/cs/x86_64-linux/*/*/WheelsetHunting"))
    broken = tmp_path / "broken"
    shutil.copytree(row, broken / row.relative_to(out))
    reference = next((broken / row.relative_to(out)).glob("*_ref.csv"))
    lines = reference.read_text().split("\n")
    reference.write_text("\n".join([lines[0].replace(",psi,", ",no_such,")] + lines[1:]))
    assert validate_repo(str(broken)) == (1, 0, [])
    [problem] = cross_check.validate(broken)[2]
    assert "'no_such' does not exist" in problem
