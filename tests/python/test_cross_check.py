"""scripts/cross_check.py's folder in the FMI cross-check layout: fmpy's own validator
(fmpy.cross_check.validate_vendor_repo) finds no problem in it, every test FMU folder has
its files, and the Co-Simulation results of fmpy, libcosim and Ecos meet the rule."""

from fmpy.cross_check.validate_vendor_repo import validate_repo

from wheelset_hunting import cross_check


def test_the_cross_check_folder_validates_and_the_masters_pass(fmu_path, frame_fmu, tmp_path):
    models = cross_check.models(fmu_path, frame_fmu)
    verdicts = cross_check.write(tmp_path, models)
    fmus, results, problems = validate_repo(str(tmp_path))
    assert problems == []
    assert fmus == 2 * 2 * 2 and results == len(verdicts) == 2 * 4
    for model in models:
        for folder in (tmp_path / "fmus" / "2.0").glob(f"*/*/*/*/{model.name}"):
            names = {p.name for p in folder.iterdir()}
            assert {f"{model.name}{s}" for s in (".fmu", "_ref.csv", "_ref.opt", "_in.csv")} <= names
            assert "ReadMe.md" in names
    for (interface, importer, model), passed in verdicts.items():
        if interface == "cs":
            assert passed, (importer, model)
        marker = "passed" if passed else "failed"
        assert list(tmp_path.glob(f"results/2.0/{interface}/linux64/{importer}/*/*/*/{model}/{marker}"))
