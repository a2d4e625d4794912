#!/usr/bin/env python3
"""Every shipped scenario and world validates against docs/uavsim.schema.json (Debian's
python3-jsonschema), begins with the yaml-language-server line that points editors at it, and
the schema refuses what the loader refuses for unknown keys, a second shape, a key of another
mission type, a value below its limit and a wrong type (so that this test can fail).

Usage: schema_test.py [SOURCE_DIR]
"""
import copy
import json
import pathlib
import re
import sys

import jsonschema
import yaml

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[2])
MODELINE = "# yaml-language-server: $schema=../docs/uavsim.schema.json"


class Yaml12Loader(yaml.SafeLoader):
    """YAML 1.2's numbers, as yaml-cpp and the language server read them (PyYAML's YAML 1.1
    takes 1e-5, without a dot, for text)."""


Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$"),
    list("-+0123456789."))


def load(path):
    return yaml.load(path.read_text(), Loader=Yaml12Loader)


def errors(validator, document):
    return sorted(f"{'.'.join(str(p) for p in e.absolute_path) or '(top)'}: {e.message}"
                  for e in validator.iter_errors(document))


def main():
    schema = json.loads((ROOT / "docs" / "uavsim.schema.json").read_text())
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)
    failures = []
    files = sorted((ROOT / "scenarios").glob("*.yaml")) + sorted((ROOT / "worlds").glob("*.yaml"))
    if len(files) < 10:
        failures.append(f"only {len(files)} shipped files found under {ROOT}")
    for f in files:
        rel = f.relative_to(ROOT)
        if f.read_text().splitlines()[0] != MODELINE:
            failures.append(f"{rel}: the first line is not '{MODELINE}'")
        for e in errors(validator, load(f)):
            failures.append(f"{rel}: {e}")

    # What the schema must refuse, each a change to a shipped file that the loader refuses too.
    scenario = load(ROOT / "scenarios" / "corridor_goto.yaml")
    world = load(ROOT / "worlds" / "inspection_area.yaml")
    land = load(ROOT / "scenarios" / "landing_apf_aco.yaml")

    def changed(document, change):
        d = copy.deepcopy(document)
        change(d)
        return d

    refused = {
        "an unknown key": changed(scenario, lambda d: d["scenario"].setdefault(
            "sim", {}).update(physics_hzz=1000)),
        "an unknown section": changed(scenario, lambda d: d["scenario"].update(simulation={})),
        "a missing mission": changed(scenario, lambda d: d["scenario"].pop("mission")),
        "a goal on a land mission": changed(land, lambda d: d["scenario"]["mission"].update(
            goal=[1, 2, 3])),
        "a land mission without its pad": changed(land, lambda d: d["scenario"]["mission"].pop(
            "pad")),
        "a resolution of 0": changed(scenario, lambda d: d["scenario"].setdefault(
            "planner", {}).update(resolution=0)),
        "an unknown planner": changed(scenario, lambda d: d["scenario"].setdefault(
            "planner", {}).update(type="dijkstra")),
        "a start of two numbers": changed(scenario, lambda d: d["scenario"]["mission"].update(
            start=[1, 2])),
        "controller.mpc without the mpc preset": changed(scenario, lambda d: d["scenario"].update(
            controller={"preset": "cascade", "mpc": {"step": 0.1}})),
        "an object of two shapes": changed(world, lambda d: d["world"]["objects"][0].update(
            sphere={"radius": 1})),
        "an object without a shape": changed(world, lambda d: [
            d["world"]["objects"][0].pop(k, None) for k in ("mesh", "box", "sphere", "cylinder")]),
        "a world key in a scenario": changed(scenario, lambda d: d["scenario"].update(bounds={})),
        "a file of both kinds": dict(scenario, **world),
    }
    stretch = load(ROOT / "scenarios" / "vaduz_220kv_inspection.yaml")
    refused["sortie 0"] = changed(stretch, lambda d: d["scenario"]["mission"].update(sortie=0))
    refused["sortie: every"] = changed(stretch, lambda d: d["scenario"]["mission"].update(
        sortie="every"))
    for what, document in refused.items():
        if not errors(validator, document):
            failures.append(f"the schema accepts {what}")
    # What the loader takes and the schema must too.
    for sortie in (3, "all"):
        document = changed(stretch, lambda d: d["scenario"]["mission"].update(sortie=sortie))
        for e in errors(validator, document):
            failures.append(f"sortie: {sortie} is refused: {e}")

    for f in failures:
        print(f)
    print(f"schema: {len(files)} shipped files, {len(refused)} refusals checked; "
          f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
