"""Release: every .fmu carries our license and the notices of every crate its binaries link,
under licenses on the allow-list; the version agrees everywhere; the generation date is the
commit's; a rebuild in another folder gives the same bytes."""

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import fmpy
import pytest

from wheelset_hunting import release
from wheelset_hunting.paths import REPO

FMUS = sorted((REPO / "build").glob("*.fmu")) + sorted((REPO / "build" / "fmi3").glob("*.fmu"))


def test_every_fmu_is_built():
    names = {str(p.relative_to(REPO / "build")) for p in FMUS}
    models = ("WheelsetHunting", "BogieFrame", "BogieHunting", "CarBody", "VehicleHunting")
    assert {f"{edition}{m}.fmu" for m in models for edition in ("", "fmi3/")} == names


def test_our_license_is_mit_as_cargo_says():
    assert (REPO / "LICENSE").read_text().startswith("MIT License\n")
    packages = release._metadata(release.TARGETS[0])["packages"]
    ours = [p for p in packages if p["source"] is None]
    assert len(ours) >= 3 and all(p["license"] == "MIT" for p in ours)


def test_the_linked_crates_are_the_runtime_dependencies():
    linked = {name for name, _ in release.linked_crates()}
    # What Cargo.toml asks for at run time is there, and so is what it pulls in...
    assert {"nalgebra", "serde", "postcard", "quick-xml", "memchr", "num-traits"} <= linked
    # ...but not the test tools, the procedural macros or our own crates.
    assert not linked & {"cbindgen", "serde_derive", "syn", "proc-macro2", "wheelset_hunting"}


@pytest.mark.parametrize("expression, accepted", [
    ("MIT", True), ("MIT OR Apache-2.0", True), ("MIT/Apache-2.0", True), ("GPL-3.0", False),
    ("GPL-3.0 OR MIT", True), ("(MIT OR Apache-2.0) AND Unicode-3.0", True),
    ("(MIT OR Apache-2.0) AND GPL-3.0", False), ("Zlib OR Apache-2.0 OR MIT", True),
])
def test_license_expressions_are_evaluated(expression, accepted):
    assert release.license_is_accepted(expression, ["MIT", "Apache-2.0", "Unicode-3.0", "Zlib"]) is accepted


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: str(p.relative_to(REPO / "build")))
def test_each_fmu_carries_complete_notices_our_license_and_the_version(fmu):
    assert release.problems(fmu) == []


def test_an_fmu_that_lost_its_notices_or_one_crate_fails(tmp_path):
    source = REPO / "build" / "WheelsetHunting.fmu"
    with zipfile.ZipFile(source) as z:
        entries = {name: z.read(name) for name in z.namelist()}

    def rebuilt(name, change):
        path = tmp_path / name
        with zipfile.ZipFile(path, "w") as z:
            for entry, data in entries.items():
                data = change(entry, data)
                if data is not None:
                    z.writestr(entry, data)
        return path

    lost = rebuilt("lost.fmu", lambda e, d: None if e.startswith("documentation/licenses/") else d)
    assert any("no documentation/licenses/third-party.html" in p for p in release.problems(lost))
    page = entries[release.NOTICES].decode()
    victim = re.search(r'<li class="crate">.*?</li>\n', page).group(0)
    crate = re.search(r">([^ <]+) ([^ <]+)</a>", victim).group(1)
    one_less = rebuilt("one_less.fmu",
                       lambda e, d: page.replace(victim, "").encode() if e == release.NOTICES else d)
    assert any(f"the notices miss {crate}" in p for p in release.problems(one_less))


def test_the_version_is_the_workspace_version_and_the_changelog_top_entry():
    version = release.workspace_version()
    top = re.search(r"^## \[([^\]]+)\]", (REPO / "CHANGELOG.md").read_text(), re.M).group(1)
    assert top == version
    for fmu in FMUS:
        assert fmpy.read_model_description(str(fmu)).version == version, fmu


def commit_date():
    seconds = os.environ.get("SOURCE_DATE_EPOCH") or subprocess.run(
        ["git", "log", "-1", "--format=%ct"], cwd=REPO, capture_output=True, text=True, check=True).stdout
    return subprocess.run(["date", "-u", "-d", f"@{seconds.strip()}", "+%Y-%m-%dT%H:%M:%SZ"],
                          capture_output=True, text=True, check=True).stdout.strip()


def test_the_generation_date_is_the_commits():
    date = commit_date()
    for fmu in FMUS:
        with zipfile.ZipFile(fmu) as z:
            text = z.read("modelDescription.xml").decode()
            assert f'generationDateAndTime="{date}"' in text, fmu
            # Every entry is stamped with the same time, the commit's (to the zip's 2 s).
            stamps = {info.date_time for info in z.infolist()}
            assert len(stamps) == 1, (fmu, stamps)


def digests(folder: Path) -> dict[str, str]:
    lines = (folder / "build" / "SHA256SUMS").read_text().split("\n")
    return {name: digest for digest, name in (line.split() for line in lines if line)}


SAMPLE = "WheelsetHunting"
"""The FMU that the second build makes (both editions, three platforms): the others are built
by the same script from the same flags, and each more costs a minute of linking."""


def build_clone(folder: Path) -> dict[str, str]:
    """The commit, cloned into `folder` and built there (the SAMPLE FMU) with the compiled
    dependencies of this checkout (as a second checkout on one machine would; our own
    crates are compiled again, from the other folder): the digests of its .fmu files."""
    subprocess.run(["git", "clone", "-q", str(REPO), str(folder)], check=True)
    env = {**os.environ, "CARGO_TARGET_DIR": str(REPO / "target"), "FMUS": SAMPLE}
    subprocess.run(["scripts/build_fmu.sh"], cwd=folder, env=env, check=True, capture_output=True)
    return digests(folder)


def test_a_build_in_another_folder_gives_the_same_bytes(tmp_path):
    """Two builds of the commit in two folders give the same sha256 for the SAMPLE FMU in
    both editions. The first is this checkout's own build when it was made from exactly the
    commit (as in CI: build/COMMIT), otherwise a second clone's."""
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True, text=True,
                          check=True).stdout.strip()
    built = (REPO / "build" / "COMMIT").read_text().strip() if (REPO / "build" / "COMMIT").exists() else ""
    first = digests(REPO) if built == head else build_clone(tmp_path / "first")
    second = build_clone(tmp_path / "second")
    assert sorted(second) == [f"{SAMPLE}.fmu", f"fmi3/{SAMPLE}.fmu"]
    assert {name: first[name] for name in second} == second
    shutil.rmtree(tmp_path / "second")
