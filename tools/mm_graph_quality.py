#!/usr/bin/env python3
"""Motion matching through the graph node, on scripted paths (docs/motion-matching.md, "Quality
through the graph node"): runs `sinew graph run GRAPH --trace --foot-skate FEET` on the built-in
paths of `sinew mm run` (straight, turns, stop, strafe at --speed) and prints, per path, the rules
of "Scripted paths and quality" computed from the trace: the placement's error against the
prediction made 1 s earlier (mean, p95 nearest rank, cm) over the windows whose goal does not
change, the facing error, transitions per second, the longest run with no valid match, and the
foot-skate meter's figure.

  mm_graph_quality.py SINEW GRAPH [--speed 3.5] [--fps 60] [--feet L_foot_JNT,R_foot_JNT] [--node NAME]
The graph needs a vec3 parameter "velocity" and a float "strafe" (examples/motion-matching.json)."""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile


def paths(s):
    # (name, duration, [(t, heading_deg, speed, strafe)]): the facing follows the heading unless strafing.
    return [
        ("straight", 8.0, [(0.0, 0.0, s, 0)]),
        ("turns", 12.0, [(0.0, 0.0, s, 0), (2.5, 90.0, s, 0), (5.0, 0.0, s, 0), (7.5, -90.0, s, 0), (10.0, 0.0, s, 0)]),
        ("stop", 9.0, [(0.0, 0.0, s, 0), (3.0, 0.0, 0.0, 0), (6.0, 0.0, s, 0)]),
        ("strafe", 8.0, [(0.0, 90.0, s / 2, 1), (4.0, -90.0, s / 2, 1)]),
    ]


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sinew")
    ap.add_argument("graph")
    ap.add_argument("--speed", type=float, default=3.5)
    ap.add_argument("--fps", type=int, default=60)
    ap.add_argument("--feet", default="L_foot_JNT,R_foot_JNT")
    ap.add_argument("--node", default=None)
    a = ap.parse_args()
    print("| path, speed | position error 1 s ahead, mean / p95 | facing error mean / p95 | transitions/s | longest without a valid match | foot skate, planted (L / R pairs) |")
    print("|---|---|---|---|---|---|")
    for name, duration, goals in paths(a.speed):
        events = []
        for t, h, sp, strafe in goals:
            r = math.radians(h)
            events.append({"t": t, "set": {"velocity": [round(sp * math.sin(r), 9), 0.0, round(sp * math.cos(r), 9)], "strafe": strafe}})
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
            json.dump({"events": events}, f)
            script = f.name
        out = subprocess.run([a.sinew, "graph", "run", a.graph, "--script", script, "--fps", str(a.fps), "--duration", str(duration),
                              "--trace", "--foot-skate", a.feet], check=True, capture_output=True, text=True).stdout.splitlines()
        os.unlink(script)
        lines = [json.loads(l) for l in out if l.startswith("{")]
        summary = lines[-1]
        trace = [l for l in lines if "motion_matchers" in l]
        node = a.node or next(iter(trace[0]["motion_matchers"]))
        mm = [l["motion_matchers"][node] for l in trace]
        goals_seen = [tuple(l["params"]["velocity"]) + (l["params"].get("strafe", 0),) for l in trace]
        cm = 1.0  # the O3DE clips are in centimetres
        pos, fac = [], []
        for i in range(len(mm) - a.fps):
            if any(goals_seen[k] != goals_seen[i] for k in range(i + 1, i + a.fps + 1)):
                continue
            p, q = mm[i]["predicted_1s"], mm[i + a.fps]["placement"]
            pos.append(math.hypot(q[0] - p[0], q[1] - p[1]) * cm)
            fac.append(abs(wrap_deg(q[2] - p[2])))
        transitions = sum(1 for m in mm if m.get("search", {}).get("switched"))
        longest = run = 0
        for m in mm:
            run = run + 1 if m["frame"] is None else 0
            longest = max(longest, run)

        def stats(v):
            if not v:
                return "none"
            s = sorted(v)
            return f"{sum(v) / len(v):.1f} / {s[int(0.95 * (len(s) - 1) + 0.5)]:.1f}"
        feet = summary.get("foot_skate", {})
        pairs = " / ".join(str(f["planted_pairs"]) for f in feet.get("feet", []))
        skate = f"{feet['mean_cm_s']:.1f} cm/s ({pairs})" if feet else "n/a"
        speed = a.speed / 2 if name == "strafe" else a.speed
        print(f"| {name}, {speed:g} m/s | {stats(pos)} cm | {stats(fac)} deg | {transitions / duration:.2f} | "
              f"{longest / a.fps:.2f} s | {skate} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
