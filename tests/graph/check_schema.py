"""Checks docs/graph.schema.json: it is a valid 2020-12 schema, accepts the given graphs and
rejects shape errors the loader rejects too. Usage: check_schema.py SCHEMA GRAPH..."""
import copy
import json
import sys

import jsonschema


def main() -> int:
    schema = json.load(open(sys.argv[1]))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failures = 0
    for path in sys.argv[2:]:
        graph = json.load(open(path))
        for error in validator.iter_errors(graph):
            print(f"{path}: /{'/'.join(map(str, error.absolute_path))}: {error.message}")
            failures += 1
        bad_cases = {
            "unknown key": lambda g: g["machines"][0]["transitions"][0].update({"durration": 0.2}),
            "bad curve": lambda g: g["machines"][0]["transitions"][0].update({"curve": "cubic"}),
            "two motions": lambda g: g["machines"][0]["states"][0].update({"machine": "x"}),
            "negative duration": lambda g: g["machines"][0]["transitions"][0].update({"duration": -1}),
            "bool default for float": lambda g: g["parameters"][0].update({"type": "float", "default": True}),
            "mode on a machine": lambda g: g["machines"][0]["states"][0].update(
                {"clip": None, "machine": "x", "mode": "once"}),
        }
        if graph.get("version", 1) >= 2 and "machines" in graph:
            bad_cases.update({
                "unknown transition blend": lambda g: g["machines"][0]["transitions"][0].update({"blend": "morph"}),
                "curve on an inertialized transition": lambda g: g["machines"][0]["transitions"][0].update(
                    {"blend": "inertialize", "curve": "smoothstep"}),
                "sync group on a machine state": lambda g: g["machines"][0]["states"][0].update(
                    {"clip": None, "machine": "x", "sync_group": "feet"}),
            })
        if "machines" not in graph:
            bad_cases = {}
        if "blend_spaces" in graph:
            bad_cases.update({
                "unknown sample key": lambda g: g["blend_spaces"][0]["samples"][0].update({"weight": 1}),
                "three parameters": lambda g: g["blend_spaces"][0].update({"parameters": ["a", "b", "c"]}),
                "unknown derived position": lambda g: g["blend_spaces"][0]["samples"][0].update({"position": "fast"}),
                "version 3": lambda g: g.update({"version": 3}),
            })
        if "layers" in graph:
            bad_cases.update({
                "unknown layer key": lambda g: g["layers"][0]["layers"][0].update({"blend": "x"}),
                "bad rotation space": lambda g: g["layers"][0]["layers"][0].update({"rotation_space": "mesh"}),
                "boolean layer weight": lambda g: g["layers"][0]["layers"][0].update({"weight": True}),
                "no layers": lambda g: g["layers"][0].update({"layers": []}),
                "layer and clip": lambda g: g.update({"root": {"layer": "x", "clip": "y"}}),
                "negative blend depth": lambda g: g["masks"][0].update({"blend_depth": -1}),
                "mask weight above 1": lambda g: g["masks"][0].update({"joints": [{"joint": "Head", "weight": 1.5}]}),
                "empty mask": lambda g: g["masks"].append({"name": "nothing"}),
            })
        if "additives" in graph:
            bad_cases.update({
                "additive without a clip": lambda g: g["additives"][0].pop("clip"),
                "bad reference": lambda g: g["additives"][0].update({"reference": "last_frame"}),
                "bad additive space": lambda g: g["additives"][0].update({"rotation_space": "world"}),
                "negative reference time": lambda g: g["additives"][0].update({"reference": {"clip": "Idle", "time": -1}}),
            })
        if any(p.get("type") == "vec3" for p in graph.get("parameters", [])):
            bad_cases["vec3 default of two numbers"] = lambda g: next(
                p for p in g["parameters"] if p["type"] == "vec3").update({"default": [1, 2]})
        if "two_bone_iks" in graph:
            bad_cases.update({
                "unknown two-bone key": lambda g: g["two_bone_iks"][0].update({"reach": 1}),
                "bad bend": lambda g: g["two_bone_iks"][0].update({"bend": "twist"}),
                "pole with a hinge": lambda g: g["two_bone_iks"][0].update({"bend": "hinge"}),
                "target of four numbers": lambda g: g["two_bone_iks"][0].update({"target": [1, 2, 3, 4]}),
            })
        if "aims" in graph:
            bad_cases["empty aim chain"] = lambda g: g["aims"][0].update({"chain": []})
            bad_cases["mode on an aim motion"] = lambda g: g["aims"][0]["input"].update({"aim": "x", "mode": "once"})
        if "foot_placements" in graph:
            bad_cases["five legs"] = lambda g: g["foot_placements"][0].update({"legs": g["foot_placements"][0]["legs"] * 5})
        if "clips_from" in graph:
            bad_cases.update({
                "empty clips_from path": lambda g: g["clips_from"].append(""),
                "clips_from entry without a file": lambda g: g["clips_from"].append({"retarget": "humanoid"}),
                "unknown clips_from key": lambda g: g["clips_from"].append({"file": "a.fbx", "scale": 2}),
                "empty retarget": lambda g: g["clips_from"].append({"file": "a.fbx", "retarget": ""}),
                "clips_from entry of a number": lambda g: g["clips_from"].append(3),
            })
        if "clips" in graph:
            bad_cases["unknown root motion mode"] = lambda g: g["clips"][0].update({"root_motion": "fly"})
            bad_cases["unknown event key"] = lambda g: g["clips"][0].update({"events": [{"name": "e", "time": 0.1, "weight": 1}]})
            bad_cases["negative event time"] = lambda g: g["clips"][0].update({"events": [{"name": "e", "time": -0.1}]})
            bad_cases["event without a name"] = lambda g: g["clips"][0].update({"events": [{"time": 0.1}]})
            bad_cases["negative event threshold"] = lambda g: g.update({"event_min_weight": -1})
        for name, spoil in bad_cases.items():
            bad = copy.deepcopy(graph)
            spoil(bad)
            if "machines" in bad:
                state = bad["machines"][0]["states"][0]
                if state.get("clip") is None and "clip" in state:
                    del state["clip"]
            if validator.is_valid(bad):
                print(f"{path}: schema accepts a graph with {name}")
                failures += 1
    print("schema check:", "FAIL" if failures else "PASS")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
