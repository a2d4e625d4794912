#!/usr/bin/env python3
"""LICENSE is BSD-3-Clause, CITATION.cff carries the project's version and cites the two
studies, THIRD_PARTY.md names every library the build finds, and CHANGELOG.md keeps an
Unreleased section. Usage: metadata_test.py SOURCE_DIR VERSION"""
import pathlib
import re
import sys

import yaml


def main():
    root, version = pathlib.Path(sys.argv[1]), sys.argv[2]
    failures = []
    licence = (root / "LICENSE").read_text()
    if not licence.startswith("BSD 3-Clause License") or "Neither the name" not in licence:
        failures.append("LICENSE is not the BSD 3-Clause text")
    cff = yaml.safe_load((root / "CITATION.cff").read_text())
    if str(cff.get("version")) != version:
        failures.append(f"CITATION.cff says version {cff.get('version')}, CMakeLists.txt {version}")
    if cff.get("license") != "BSD-3-Clause":
        failures.append("CITATION.cff's licence is not BSD-3-Clause")
    titles = [r["title"] for r in cff.get("references", [])]
    for study in ("Obstacle Avoidance Path Control for UAV Drones in Transmission Line Inspection",
                  "Intelligent Landing and Obstacle Avoidance for UAV Drones"):
        if study not in titles:
            failures.append(f"CITATION.cff does not cite '{study}'")
    # Every package the build finds (CMakeLists.txt) has its row in THIRD_PARTY.md.
    third = (root / "THIRD_PARTY.md").read_text()
    cmake = (root / "CMakeLists.txt").read_text()
    found = re.findall(r"find_package\((\w[\w-]*)", cmake) + re.findall(
        r"pkg_check_modules\(\w+ REQUIRED IMPORTED_TARGET ([\w-]+)", cmake)
    names = {"Eigen3": "Eigen", "ccd": "libccd", "fcl": "FCL", "assimp": "assimp",
             "yaml-cpp": "yaml-cpp", "nlohmann_json": "nlohmann/json", "CLI11": "CLI11",
             "ompl": "OMPL", "octomap": "OctoMap", "nanoflann": "nanoflann",
             "bullet-float64": "Bullet", "clp": "Clp", "GTest": "GoogleTest",
             "benchmark": "Google Benchmark", "nlopt_cxx": "NLopt"}
    for package in found:
        if package in ("PkgConfig", "Threads", "Python3", "Python", "pybind11", "ZLIB", "Boost"):
            continue
        if names.get(package, package) not in third:
            failures.append(f"THIRD_PARTY.md does not list {package}")
    if not re.search(r"^## \[Unreleased\]$", (root / "CHANGELOG.md").read_text(), re.M):
        failures.append("CHANGELOG.md has no '## [Unreleased]' section")
    for f in failures:
        print(f)
    print(f"metadata: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
