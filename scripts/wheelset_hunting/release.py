"""What a released .fmu must carry, checked against the sources of truth: the crates its
binaries link (from `cargo metadata`, that is Cargo.lock), the allow-list of licenses
(`about.toml`, declared once), our LICENSE, and the workspace version.

    python -m wheelset_hunting.release FMU...     prints every problem; exit 1 if any
"""

from __future__ import annotations

import html
import json
import re
import subprocess
import sys
import tomllib
import zipfile
from functools import cache
from pathlib import Path

from wheelset_hunting.paths import REPO

FMU_CRATES = ("wheelset_hunting_fmu", "bogie_frame_fmu", "bogie_hunting_fmu", "carbody_fmu",
              "vehicle_hunting_fmu")
"""The cdylib crates whose libraries go into the .fmu files."""
TARGETS = tomllib.loads((REPO / "about.toml").read_text())["targets"]
NOTICES = "documentation/licenses/third-party.html"
OWN_LICENSE = "documentation/licenses/LICENSE.txt"


@cache
def _metadata(target: str) -> dict:
    run = subprocess.run(["cargo", "metadata", "--format-version", "1", "--locked",
                          "--filter-platform", target],
                         cwd=REPO, capture_output=True, text=True, check=True)
    return json.loads(run.stdout)


def workspace_version() -> str:
    packages = _metadata(TARGETS[0])["packages"]
    return next(p["version"] for p in packages if p["name"] == "wheelset_hunting")


def linked_crates() -> dict[tuple[str, str], str]:
    """`(name, version) -> license expression` of every crate linked into an FMU library on
    any target, as Cargo's feature resolver sees them (`cargo tree`): normal dependencies of
    the FMU crates, without procedural macros (they run in the compiler and are not linked)
    and without our own crates (their license is LICENSE)."""
    crates = {}
    for target in TARGETS:
        packages = sum((["-p", crate] for crate in FMU_CRATES), [])
        run = subprocess.run(["cargo", "tree", "--locked", *packages, "-e", "normal,no-proc-macro",
                              "--target", target, "--prefix", "none", "--format", "{p}|{l}"],
                             cwd=REPO, capture_output=True, text=True, check=True)
        for line in run.stdout.splitlines():
            if not line.strip():
                continue
            package, expression = line.split("|", 1)
            name, version, *folder = package.split()
            if folder:  # a path crate, ours: cargo tree shows its folder
                continue
            crates[(name, version.lstrip("v"))] = expression.removesuffix(" (*)").strip()
    return crates


def accepted_licenses() -> list[str]:
    return tomllib.loads((REPO / "about.toml").read_text())["accepted"]


def license_is_accepted(expression: str, accepted) -> bool:
    """Whether an SPDX expression (`A OR B`, `A AND B`, parentheses, the old `A/B`) can be
    met with accepted licenses alone."""
    tokens = re.findall(r"\(|\)|[^\s()]+", expression.replace("/", " OR "))

    # The operators, the loosest first: each joins operands of the next level, atoms last.
    levels = (("OR", any), ("AND", all))

    def parse(i, level=0):
        if level == len(levels):
            return atom(i)
        word, combine = levels[level]
        value, i = parse(i, level + 1)
        while i < len(tokens) and tokens[i] == word:
            right, i = parse(i + 1, level + 1)
            value = combine((value, right))
        return value, i

    def atom(i):
        if tokens[i] == "(":
            value, i = parse(i + 1)
            return value, i + 1
        return tokens[i] in accepted, i + 1

    value, end = parse(0)
    return value and end == len(tokens)


def notices_listed(page: str) -> dict[tuple[str, str], set[str]]:
    """`(name, version) -> {SPDX id}` of every crate the notices page lists, by the license
    sections (`<h3 id=...>`) it appears under (a crate under `A AND B` is under both)."""
    listed = {}
    for section in re.split(r"<h3 ", page)[1:]:
        license = re.match(r'id="([^"]+)"', section).group(1)
        for crate, version in re.findall(r'<li class="crate"><a [^>]*>([^ <]+) ([^ <]+)</a>', section):
            listed.setdefault((crate, version), set()).add(html.unescape(license))
    return listed


def problems(fmu: Path) -> list[str]:
    """Everything missing from `fmu`'s notices, its license and its version."""
    found = []
    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
        for needed in (NOTICES, OWN_LICENSE, "documentation/index.html"):
            if needed not in names:
                found.append(f"{fmu.name}: no {needed}")
        if found:
            return found
        if z.read(OWN_LICENSE) != (REPO / "LICENSE").read_bytes():
            found.append(f"{fmu.name}: {OWN_LICENSE} is not LICENSE")
        index = z.read("documentation/index.html").decode()
        for link in ("licenses/third-party.html", "licenses/LICENSE.txt"):
            if f'href="{link}"' not in index:
                found.append(f"{fmu.name}: documentation/index.html does not link {link}")
        listed = notices_listed(z.read(NOTICES).decode())
        description = z.read("modelDescription.xml").decode()
    accepted = accepted_licenses()
    for (crate, version), expression in sorted(linked_crates().items()):
        if not license_is_accepted(expression, accepted):
            found.append(f"{crate} {version}: license {expression!r} is not on about.toml's allow-list")
        licenses = listed.get((crate, version))
        if licenses is None:
            found.append(f"{fmu.name}: the notices miss {crate} {version} ({expression})")
        elif not license_is_accepted(expression, licenses):
            found.append(f"{fmu.name}: {crate} {version} is listed under {sorted(licenses)}, "
                         f"which do not meet its license {expression!r}")
    for crate, licenses in sorted(listed.items()):
        if not licenses <= set(accepted):
            found.append(f"{fmu.name}: {crate} is listed under {sorted(licenses)}, beyond the allow-list")
    version = re.search(r'<fmiModelDescription[^>]* version="([^"]*)"', description).group(1)
    if version != workspace_version():
        found.append(f"{fmu.name}: version {version}, the workspace's is {workspace_version()}")
    return found


def main(argv=None):
    paths = [Path(p) for p in (sys.argv[1:] if argv is None else argv)]
    found = [p for fmu in paths for p in problems(fmu)]
    for problem in found:
        print(problem)
    print(f"{len(paths)} .fmu checked: " + (f"{len(found)} problem(s)" if found else "notices, license and version complete"))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
