"""sinew.Graph.motion_matchers: what a motion-matching node plays and chose, read from Python,
against `sinew graph run --trace` for the same script (docs/python.md)."""

import json
import math
import pathlib

import pytest

import sinew
from conftest import SOURCE_DIR, run_cli

GRAPH = SOURCE_DIR / "examples" / "motion-matching-locked.json"
SCRIPT = SOURCE_DIR / "examples" / "scripts" / "mm-path.json"
FPS = 60.0
DURATION = 6.0


def script_events(path):
    events = []
    for e in json.loads(pathlib.Path(path).read_text())["events"]:
        for name, value in e.get("set", {}).items():
            events.append((e["t"], name, value))
    return sorted(events, key=lambda e: e[0])


def test_motion_matcher_state_matches_the_trace():
    out = run_cli("graph", "run", GRAPH, "--script", SCRIPT, "--fps", FPS, "--duration", DURATION, "--trace").stdout
    expected = [json.loads(line)["motion_matchers"]["locomotion"] for line in out.splitlines()]
    graph = sinew.Graph(str(GRAPH))
    events = script_events(SCRIPT)
    mine = []
    next_event, t_before = 0, 0.0
    for frame in range(math.floor(DURATION * FPS + 1e-9) + 1):
        t = frame / FPS
        while next_event < len(events) and events[next_event][0] <= t:
            graph.set(events[next_event][1], events[next_event][2])
            next_event += 1
        graph.update(t - t_before)
        mine.append(graph.motion_matchers["locomotion"])
        t_before = t
    assert len(mine) == len(expected)
    searches = switches = 0
    last_search_frame = None
    for frame, (state, line) in enumerate(zip(mine, expected)):
        for key in ("clip", "clip_time_s", "frame", "placement", "goal", "predicted_1s"):
            assert state[key] == line[key], (frame, key)
        assert state["searched"] == ("search" in line), frame
        if "search" in line:
            last_search_frame = frame
            searches += 1
            search = line["search"]
            switches += search["switched"]
            for key in ("reason", "frame", "clip", "clip_time_s", "cost", "channel_costs", "continuing_frame",
                        "continuing_cost", "switched"):
                assert state["last_search"][key] == search[key], (frame, key)
            # The cost is the sum of its per-channel parts, plus transition_cost (0.5) unless it continues.
            parts = sum(search["channel_costs"].values())
            bias = 0.0 if search["frame"] == search["continuing_frame"] else 0.5
            assert search["cost"] == pytest.approx(parts + bias, rel=1e-5, abs=1e-5)
        if last_search_frame is None:
            assert state["last_search"] is None and state["since_search_s"] is None
        else:
            # Seconds since the last search: the frames since the trace line that showed it.
            assert state["since_search_s"] == pytest.approx((frame - last_search_frame) / FPS, abs=1e-6), frame
            assert state["updates_since_search"] == frame - last_search_frame, frame
        assert state["searches"] == searches and state["transitions"] == switches, frame
    # The run searched at least every 0.1 s and switched clips.
    assert searches >= 59 and switches >= 5
    assert mine[-1]["time_s"] == pytest.approx(DURATION, abs=1e-5)


def test_graph_without_motion_matchers_has_none():
    graph = sinew.Graph(str(SOURCE_DIR / "examples" / "robot-locomotion.json"))
    assert graph.motion_matchers == {}
