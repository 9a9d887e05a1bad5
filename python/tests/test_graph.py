"""sinew.Graph driven from Python the way `sinew graph run` drives it, compared with the
program's --trace and --pose-times output; errors for bad graphs and parameters."""

import json
import math
import pathlib

import numpy as np
import pytest

import sinew
from conftest import SOURCE_DIR, cli_json, run_cli

GRAPH = SOURCE_DIR / "examples" / "robot-locomotion.json"
SCRIPT = SOURCE_DIR / "examples" / "scripts" / "robot-demo.json"
NESTED_GRAPH = SOURCE_DIR / "examples" / "robot-nested.json"
NESTED_SCRIPT = SOURCE_DIR / "examples" / "scripts" / "robot-nested-demo.json"
FPS = 60.0


def script_events(path):
    """[(t, kind, name, value)] in file order, stable-sorted by time (graph/script.hpp)."""
    events = []
    for e in json.loads(pathlib.Path(path).read_text())["events"]:
        if "fire" in e:
            events.append((e["t"], "fire", e["fire"], True))
        for name, value in e.get("set", {}).items():
            events.append((e["t"], "set", name, value))
    return sorted(events, key=lambda e: e[0])


def run(graph, events, duration_s, on_frame):
    """Frame k at t = k / FPS: events with time <= t applied, then update by the frame step."""
    frames = math.floor(duration_s * FPS + 1e-9)
    next_event, t_before = 0, 0.0
    for frame in range(frames + 1):
        t = frame / FPS
        while next_event < len(events) and events[next_event][0] <= t:
            _, kind, name, value = events[next_event]
            graph.fire(name) if kind == "fire" else graph.set(name, value)
            next_event += 1
        graph.update(t - t_before)
        on_frame(t, graph)
        t_before = t


def compare_trace(mine, theirs):
    assert mine["t"] == pytest.approx(theirs["t"], abs=1e-9)
    for key in ("state", "status", "params"):
        assert mine[key] == theirs[key], (theirs["t"], key)
    if theirs["transition"] is None:
        assert mine["transition"] is None, theirs["t"]
    else:
        assert mine["transition"]["from"] == theirs["transition"]["from"]
        assert mine["transition"]["to"] == theirs["transition"]["to"]
        assert mine["transition"]["weight"] == pytest.approx(theirs["transition"]["weight"], abs=1e-6)


@pytest.mark.parametrize("graph_file,script,duration", [(GRAPH, SCRIPT, 10.0), (NESTED_GRAPH, NESTED_SCRIPT, 8.0)],
                         ids=["locomotion", "nested"])
def test_trace_matches_sinew_graph_run_trace(graph_file, script, duration):
    out = run_cli("graph", "run", graph_file, "--script", script, "--fps", FPS, "--duration", duration, "--trace").stdout
    expected = [json.loads(line) for line in out.splitlines()]
    graph = sinew.Graph(str(graph_file))
    mine = []
    run(graph, script_events(script), duration, lambda t, g: mine.append(g.trace(t)))
    assert len(mine) == len(expected) == math.floor(duration * FPS) + 1
    for a, b in zip(mine, expected):
        compare_trace(a, b)
    # The run went through several states and fades (the comparison is not of idle alone).
    assert len({line["state"] for line in expected}) >= 3
    assert sum(line["transition"] is not None for line in expected) > 20
    assert graph.time == pytest.approx(duration, abs=1e-9)


def test_pose_and_clip_weights_match_sinew_graph_run_pose_times():
    times = [0.5, 1.25, 4.3, 4.5, 7.25]  # frame times at 60 fps; 4.3 and 4.5 inside the jump fade
    expected = cli_json("graph", "run", GRAPH, "--script", SCRIPT, "--fps", FPS, "--duration", max(times),
                        "--pose-times", ",".join(map(repr, times)))
    graph = sinew.Graph(str(GRAPH))
    joints = graph.asset.pose_joints
    assert [graph.asset.joint_names[j] for j in joints] == [j["name"] for j in expected["joints"]]
    samples = {}

    def on_frame(t, g):
        for want in times:
            if abs(t - want) < 1e-9:
                samples[want] = (g.pose(), g.clips, g.frozen_weight, g.trace(t))

    run(graph, script_events(SCRIPT), max(times), on_frame)
    assert sorted(samples) == times
    fading = 0
    for sample in expected["samples"]:
        pose, clips, frozen, trace = samples[sample["time"]]
        want = np.array([np.array(m).reshape(4, 4).T for m in sample["model"]])
        np.testing.assert_allclose(pose[joints], want, rtol=0, atol=1e-6)
        assert [c["clip"] for c in clips] == [c["clip"] for c in sample["graph"]["clips"]]
        for mine, theirs in zip(clips, sample["graph"]["clips"]):
            assert mine["time"] == pytest.approx(theirs["time"], abs=1e-9)
            assert mine["weight"] == pytest.approx(theirs["weight"], abs=1e-6)
        fading += len(clips) > 1
        assert frozen == pytest.approx(sample["graph"]["frozen_weight"], abs=1e-6)
        compare_trace(trace, sample["graph"]["trace"])
    assert fading >= 1  # at least one sample blends two clips


def test_parameters_triggers_machines_and_copies():
    graph = sinew.Graph(str(GRAPH))
    assert graph.parameters == [("speed", "float"), ("jump", "trigger"), ("wave", "trigger"), ("punch", "trigger")]
    assert graph.params == {"speed": 0.0, "jump": False, "wave": False, "punch": False}
    assert graph.state == "idle" and graph.status == "normal" and graph.transition is None
    graph["speed"] = 1.5
    assert graph["speed"] == 1.5
    graph.update(1 / 60)
    assert graph.state == "walk" and graph.status == "transitioning"
    assert graph.transition == {"from": "idle", "to": "walk", "weight": 0.0}
    graph.update(0.1)  # half of the 0.2 s fade, linear curve
    assert graph.transition["weight"] == pytest.approx(0.5, abs=1e-6)
    weights = dict(zip(graph.clip_names, graph.clip_weights))
    assert weights["Walking"] == pytest.approx(0.5, abs=1e-6) and weights["Idle"] == pytest.approx(0.5, abs=1e-6)
    (machine,) = graph.machines
    assert machine["name"] == "locomotion" and machine["state"] == "walk" and machine["from"] == "idle"
    assert machine["fade_elapsed"] == pytest.approx(0.1) and machine["fade_duration"] == pytest.approx(0.2)
    assert graph.clip_times[graph.clip_names.index("Walking")] == pytest.approx(0.1, abs=1e-9)

    ahead = graph.copy()
    ahead.fire("jump")
    ahead.update(1 / 60)
    assert ahead.state == "jump" and graph.state == "walk"  # the copy does not touch the original
    assert graph["jump"] is False
    translations, rotations, scales = graph.local_pose()
    assert translations.shape == (graph.asset.joint_count, 3) and rotations.shape == (graph.asset.joint_count, 4)
    np.testing.assert_allclose(np.linalg.norm(rotations, axis=1), 1.0, atol=1e-5)
    graph.reset()
    assert graph.state == "idle" and graph.time == 0.0 and graph["speed"] == 0.0


def test_graph_bound_to_a_loaded_asset_plays_the_same_pose():
    asset = sinew.load(str(SOURCE_DIR / "assets" / "RobotExpressive" / "RobotExpressive.glb"))
    a, b = sinew.Graph(str(GRAPH), asset=asset), sinew.Graph(str(GRAPH))
    for g in (a, b):
        g["speed"] = 3.0
        for _ in range(30):
            g.update(1 / 30)
    assert a.asset.source == asset.source
    np.testing.assert_array_equal(a.pose(), b.pose())
    # Playing Running alone at its clip time gives the same pose once the fades are over.
    running = a.clip_times[a.clip_names.index("Running")]
    np.testing.assert_allclose(a.pose(), asset.pose("Running", [running])[0], atol=1e-6)


def test_bad_graph_raises_the_message_sinew_graph_check_prints(tmp_path):
    doc = json.loads(GRAPH.read_text())
    doc["asset"] = str(SOURCE_DIR / "assets" / "RobotExpressive" / "RobotExpressive.glb")
    doc["machines"][0]["transitions"][1]["when"] = "sped > 2.0"
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    result = run_cli("graph", "check", bad, check=False)
    assert result.returncode != 0
    cli_message = result.stderr.strip().removeprefix("sinew graph check: ")
    with pytest.raises(sinew.SinewError) as error:
        sinew.Graph(str(bad))
    assert str(error.value) == cli_message
    assert str(bad) in cli_message and "/machines/0/transitions/1/when" in cli_message and "sped" in cli_message


def test_missing_graph_file_unknown_parameter_and_bad_values():
    with pytest.raises(sinew.SinewError, match="no-such-graph.json"):
        sinew.Graph(str(SOURCE_DIR / "no-such-graph.json"))
    graph = sinew.Graph(str(GRAPH))
    with pytest.raises(sinew.SinewError, match=r"robot-locomotion\.json: no parameter named 'sped' \(parameters: speed, jump, wave, punch\)"):
        graph.set("sped", 1.0)
    with pytest.raises(ValueError, match="finite"):
        graph["speed"] = float("inf")
    with pytest.raises(ValueError, match=r"dt must be a number of seconds in \[0, 86400\]"):
        graph.update(-0.1)


PAB_GRAPH = SOURCE_DIR / "examples" / "pab-locomotion.json"
PAB_SCRIPT = SOURCE_DIR / "examples" / "scripts" / "pab-speeds.json"


def test_root_motion_and_actor_match_sinew_graph_run_trace():
    """The PAB biped's blend space extracts root motion: each update's delta and the actor's
    accumulated placement equal the program's, frame by frame."""
    duration = 6.0
    out = run_cli("graph", "run", PAB_GRAPH, "--script", PAB_SCRIPT, "--fps", FPS, "--duration", duration, "--trace").stdout
    expected = [json.loads(line) for line in out.splitlines()]
    graph = sinew.Graph(str(PAB_GRAPH))
    mine = []
    run(graph, script_events(PAB_SCRIPT), duration, lambda t, g: mine.append((g.root_motion, g.actor)))
    assert len(mine) == len(expected)
    for (delta, actor), line in zip(mine, expected):
        np.testing.assert_allclose(delta["translation"], line["root_motion"]["translation"], rtol=0, atol=1e-6)
        assert delta["yaw_deg"] == pytest.approx(line["root_motion"]["yaw_deg"], abs=1e-9)
        np.testing.assert_allclose(actor["position"], line["actor"]["position"], rtol=0, atol=1e-9)
    # It walked: several metres forward (centimetre units), straight on.
    assert mine[-1][1]["position"][2] > 300.0
    assert abs(mine[-1][1]["yaw_deg"]) < 1e-9


def test_events_match_sinew_graph_run_trace():
    """The PAB example's footstep events, frame by frame, as `graph run --trace` lists them."""
    graph_file = SOURCE_DIR / "examples" / "pab-locomotion.json"
    script = SOURCE_DIR / "examples" / "scripts" / "pab-speeds.json"
    out = run_cli("graph", "run", graph_file, "--script", script, "--fps", FPS, "--duration", 8.0, "--trace").stdout
    expected = [json.loads(line)["events"] for line in out.splitlines()]
    graph = sinew.Graph(str(graph_file))
    mine = []
    run(graph, script_events(script), 8.0, lambda t, g: mine.append(g.events))
    assert len(mine) == len(expected)
    for a, b in zip(mine, expected):
        assert [(e["name"], e["clip"], e["time"]) for e in a] == [(e["name"], e["clip"], e["time"]) for e in b]
        for x, y in zip(a, b):
            assert x["weight"] == pytest.approx(y["weight"], abs=1e-6)
            assert x["offset"] == pytest.approx(y["offset"], abs=1e-9)
    fired = [e["name"] for frame in expected for e in frame]
    assert len(fired) >= 10 and {"footstep_l", "footstep_r"} <= set(fired)
    assert graph.dropped_events == 0


def test_vec3_parameters_drive_the_ik_example():
    """graph.set takes three numbers for a vec3 parameter; the hand lands on it (examples/robot-ik.json)."""
    graph = sinew.Graph(str(SOURCE_DIR / "examples" / "robot-ik.json"))
    assert graph.params["hand_target"] == (-0.9, 2.0, 1.2)
    graph.set("hand_target", (-1.0, 2.2, 1.0))
    graph.update(0.1)
    assert graph.params["hand_target"] == (-1.0, 2.2, 1.0)
    palm = graph.asset.joint_names.index("Palm2.R")
    np.testing.assert_allclose(graph.pose()[palm][:3, 3], [-1.0, 2.2, 1.0], atol=1e-4)
    with pytest.raises(ValueError, match="is a vec3"):
        graph.set("hand_target", (1.0, 2.0))


def test_retargeted_clips_from_play_the_pose_sinew_graph_run_gives():
    # examples/robot-pab-clips.json: the PAB biped's clips retargeted onto the robot on load.
    graph_file = SOURCE_DIR / "examples" / "robot-pab-clips.json"
    script = SOURCE_DIR / "examples" / "scripts" / "robot-pab-clips.json"
    times = [2.5, 3.1, 4.5, 6.5]  # walk, the walk -> jog fade, jog, run
    expected = cli_json("graph", "run", graph_file, "--script", script, "--fps", FPS, "--duration", max(times),
                        "--pose-times", ",".join(map(repr, times)))
    graph = sinew.Graph(str(graph_file))
    names = [c.name for c in graph.asset.clips]
    assert names[:14] == [c.name for c in sinew.load(str(SOURCE_DIR / "assets" / "RobotExpressive" / "RobotExpressive.glb")).clips]
    assert names[14:] == ["jog", "run", "walk"]  # the PAB's, after the robot's own
    joints = graph.asset.pose_joints
    samples = {}

    def on_frame(t, g):
        for want in times:
            if abs(t - want) < 1e-9:
                samples[want] = (g.pose(), g.trace(t))

    run(graph, script_events(script), max(times), on_frame)
    states = []
    for sample in expected["samples"]:
        pose, trace = samples[sample["time"]]
        want = np.array([np.array(m).reshape(4, 4).T for m in sample["model"]])
        np.testing.assert_allclose(pose[joints], want, rtol=0, atol=1e-6)
        states.append(trace["state"])
    assert states == ["walk", "jog", "jog", "run"]


def test_curves_are_numpy_arrays_that_follow_the_face_parameters():
    # examples/robot-face.json: the face layer's curves from parameters (docs/graph-format.md, "Curves").
    g = sinew.Graph(str(SOURCE_DIR / "examples" / "robot-face.json"))
    assert g.curve_names == ["Surprised", "Angry", "Sad"]
    g["blink"] = 0.0
    g["angry"] = 0.75
    g["sad"] = 0.25
    g.update(1 / 30)
    curves = g.curves
    assert curves.dtype == np.float32 and curves.shape == (3,)
    np.testing.assert_allclose(curves, [0.0, 0.75, 0.25], atol=1e-6)
    # The Head mesh (asset mesh 2) takes its targets' curves, in its target order Angry, Surprised, Sad.
    np.testing.assert_allclose(g.morph_weights(2), [0.75, 0.0, 0.25], atol=1e-6)
