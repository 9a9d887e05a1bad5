#!/usr/bin/env python3
"""Writes the editor's 500-node test graph (tests/editor/generated_graph.hpp: 100 machines, 400
blends) to stdout, playing ASSET, for measuring `sinew edit` on it:
    tools/editor_large_graph.py ../assets/RobotExpressive/RobotExpressive.glb > /tmp/big.json
    sinew edit /tmp/big.json --frames 120      # prints the median editor and frame times
ASSET is written as given (a relative path is relative to the output file's folder)."""
import json
import sys


def graph(asset):
    blends = [{"name": f"blend_{i}", "parameter": "speed", "range": [1.0, 3.0],
               "from": {"clip": "Walking"}, "to": {"clip": "Running"}} for i in range(400)]
    machines, top_states, top_transitions, next_blend = [], [], [], 0
    for m in range(1, 100):
        states, transitions = [], []
        for s in range(4):
            states.append({"name": f"s{s}", "blend": f"blend_{next_blend}"})
            next_blend += 1
            transitions.append({"from": f"s{s}", "to": f"s{(s + 1) % 4}", "when": f"speed > {s}", "duration": 0.2})
        machines.append({"name": f"m{m}", "states": states, "transitions": transitions})
        top_states.append({"name": f"t{m}", "machine": f"m{m}"})
        top_transitions.append({"from": "*", "to": f"t{m}", "when": f"choice == {m}"})
    for s in range(4):
        top_states.append({"name": f"b{s}", "blend": f"blend_{next_blend}"})
        next_blend += 1
        top_transitions.append({"from": "*", "to": f"b{s}", "when": f"choice == {200 + s}"})
    machines.insert(0, {"name": "top", "states": top_states, "transitions": top_transitions})
    return {"format": "sinew-graph", "version": 1, "asset": asset,
            "parameters": [{"name": "speed", "type": "float"}, {"name": "choice", "type": "int"}],
            "blends": blends, "machines": machines, "root": {"machine": "top"}}


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: editor_large_graph.py ASSET > GRAPH.json")
    print(json.dumps(graph(sys.argv[1])))
