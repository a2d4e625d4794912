#!/usr/bin/env python3
"""Checks the layering of sim/'s rooms: a room includes headers of the rooms below it only.

Order, lowest first: model < base < sensors < physics < scenario < clearance < sampling < mapping < world
< mission < flight < report < batch < tune < geo; every source of sim/ lives in a room (none at
sim/'s root). planning/ and control/ include nothing of sim/ (nor of each other's
simulator). core/ (the one validation family, require.h) is the ground of all of them: it includes
nothing of the project, and everything may include it. sim/model/ (the model's plain types) is
header-only and includes only core/, the standard library and Eigen. Also: yaml-cpp is included only in sim/scenario/, assimp only in sim/scenario/ (the
mesh importer) and sim/report/ (the glTF exporter of scene.glb), Bullet and Embree only in
sim/physics/, FCL only in sim/clearance/, OMPL only in sim/sampling/, OctoMap only in sim/mapping/,
COIN-OR Clp only in control/ (the MPC's QP), NLopt and muparser only in sim/tune/, libosmium, PROJ,
GDAL and GEOS only in sim/geo/ (import-osm). Prints every violation; exits 1 if there is one.
Usage: tools/check_rooms.py [ROOT]
       tools/check_rooms.py --self-test   (plants one violation of each kind in a scratch tree)
"""
import pathlib
import re
import sys
import tempfile

ORDER = ["model", "base", "sensors", "physics", "scenario", "clearance", "sampling", "mapping", "world",
         "mission", "flight", "report", "batch", "tune", "geo"]
PRIVATE = {"yaml-cpp/": ("scenario",), "assimp/": ("scenario", "report"),
           "btBulletDynamicsCommon": ("physics",), "Bullet": ("physics",),
           "embree3/": ("physics",), "fcl/": ("clearance",),
           "ompl/": ("sampling",), "octomap/": ("mapping",), "Clp": ("control",),
           "Coin": ("control",), "nlopt": ("tune",), "muParser": ("tune",),
           "osmium/": ("geo",), "proj.h": ("geo",), "geodesic.h": ("geo",), "gdal": ("geo",),
           "ogr_": ("geo",), "cpl_": ("geo",), "geos_c.h": ("geo",)}
INCLUDE = re.compile(r'#include\s*[<"]([^>"]+)[>"]')


def room_of(rel):
    parts = rel.parts
    if parts[0] in ("core", "planning", "control"):
        return parts[0]
    if parts[0] != "sim":
        return None
    return parts[1] if len(parts) > 2 else None


def violations(root):
    problems = []
    for path in sorted(list(root.glob("sim/**/*.[hc]*")) + list(root.glob("planning/**/*.[hc]*"))
                       + list(root.glob("control/**/*.[hc]*"))
                       + list(root.glob("core/**/*.[hc]*"))):
        if path.suffix not in (".h", ".cc"):
            continue
        rel = path.relative_to(root)
        room = room_of(rel)
        if room not in ORDER and room not in ("core", "planning", "control"):
            problems.append(f"{rel}: not in a room of sim/ ({', '.join(ORDER)})")
            continue
        if room == "model" and path.suffix != ".h":
            problems.append(f"{rel}: sim/model/ is header-only")
        for n, line in enumerate(path.read_text().splitlines(), 1):
            m = INCLUDE.match(line.strip())
            if not m:
                continue
            inc = m.group(1)
            where = f"{rel}:{n}: includes {inc}"
            for prefix, owners in PRIVATE.items():
                if inc.startswith(prefix) and room not in owners:
                    allowed = " and ".join(f"{o}/" if o == "control" else f"sim/{o}/"
                                           for o in owners)
                    problems.append(f"{where}: only {allowed} may use it")
            if room == "core" and inc.split("/")[0] in ("core", "planning", "control", "sim", "apps"):
                if not inc.startswith("core/"):
                    problems.append(f"{where}: core/ is the ground: it includes nothing above it")
                continue
            if room == "model" and inc.split("/")[0] in ("planning", "control", "apps"):
                problems.append(f"{where}: sim/model/ includes only core/, the standard library "
                                "and Eigen")
                continue
            if not inc.startswith("sim/"):
                continue
            if room in ("planning", "control"):
                problems.append(f"{where}: {room}/ must not depend on the simulator")
                continue
            target = room_of(pathlib.Path(inc))
            if target not in ORDER:
                problems.append(f"{where}: not a header of a room of sim/")
            elif ORDER.index(target) > ORDER.index(room):
                problems.append(f"{where}: room '{target}' is above room '{room}'")
    return problems


# Each planted file and the words its one violation is reported with.
PLANTED = {
    "core/bad.h": ('#include "control/pid.h"', "core/ is the ground"),
    "control/bad.h": ('#include "sim/base/step_timer.h"', "must not depend on the simulator"),
    "planning/bad.h": ('#include "sim/physics/battery.h"', "must not depend on the simulator"),
    "sim/physics/bad.h": ('#include "sim/scenario/scenario.h"', "is above room 'physics'"),
    "sim/base/bad.cc": ("#include <fcl/fcl.h>", "only sim/clearance/ may use it"),
    "sim/loose.h": ('#include "core/require.h"', "not in a room of sim/"),
    "sim/model/bad.h": ('#include "sim/base/step_timer.h"', "is above room 'model'"),
    "sim/model/bad_control.h": ('#include "control/pid.h"', "sim/model/ includes only core/"),
    "sim/model/bad.cc": ('#include "sim/model/world.h"', "sim/model/ is header-only"),
}
# Files that break nothing: every room may include core/ and the rooms below it.
CLEAN = {"sim/base/ok.h": '#include "core/require.h"', "control/ok.h": '#include "core/require.h"',
         "sim/flight/ok.cc": '#include "sim/scenario/scenario.h"\n#include "control/pid.h"'}


def self_test():
    failed = []
    with tempfile.TemporaryDirectory() as scratch:
        root = pathlib.Path(scratch)
        for rel, text in CLEAN.items():
            (root / rel).parent.mkdir(parents=True, exist_ok=True)
            (root / rel).write_text(text + "\n")
        if violations(root):
            failed.append(f"clean files reported: {violations(root)}")
        for rel, (text, words) in PLANTED.items():
            path = root / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text + "\n")
            found = violations(root)
            if len(found) != 1 or rel not in found[0] or words not in found[0]:
                failed.append(f"{rel}: expected one violation with '{words}', got {found}")
            path.unlink()
    for f in failed:
        print(f)
    print(f"self-test: {len(PLANTED) - len(failed)} of {len(PLANTED)} planted violations found alone")
    return 1 if failed else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    problems = violations(root)
    for p in problems:
        print(p)
    print(f"{len(problems)} layering violations")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
