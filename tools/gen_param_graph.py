#!/usr/bin/env python3
"""Writes a graph with N parameters (and a script setting each once) for timing `sinew graph run`.

  tools/gen_param_graph.py N OUT_DIR   ->  OUT_DIR/params-N.json, OUT_DIR/params-N-script.json

The graph is the robot's idle/walk pair driven by the last parameter; the others are ballast of
every type, so the trace line and the script carry N values.
"""
import json
import os
import sys

n = int(sys.argv[1])
out = sys.argv[2]
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
types = ["float", "int", "bool", "trigger"]
params = [{"name": f"p{i}", "type": types[i % 4]} for i in range(n - 1)]
params.append({"name": "speed", "type": "float", "default": 0.0})
graph = {
    "format": "sinew-graph", "version": 1,
    "asset": os.path.join(root, "assets/RobotExpressive/RobotExpressive.glb"),
    "parameters": params,
    "machines": [{"name": "m", "initial": "idle",
                  "states": [{"name": "idle", "clip": "Idle"}, {"name": "walk", "clip": "Walking"}],
                  "transitions": [{"from": "idle", "to": "walk", "when": "speed > 0.1", "duration": 0.2},
                                  {"from": "walk", "to": "idle", "when": "speed <= 0.1", "duration": 0.2}]}],
    "root": {"machine": "m"},
}
events = []
for i, p in enumerate(params[:-1]):
    if p["type"] == "trigger":
        events.append({"t": 0.5, "fire": p["name"]})
    else:
        events.append({"t": 0.5, "set": {p["name"]: True if p["type"] == "bool" else i}})
events.append({"t": 0.25, "set": {"speed": 1.0}})
with open(os.path.join(out, f"params-{n}.json"), "w") as f:
    json.dump(graph, f)
with open(os.path.join(out, f"params-{n}-script.json"), "w") as f:
    json.dump({"events": events}, f)
