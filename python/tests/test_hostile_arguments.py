"""Hostile arguments to every public call of the sinew module (issue 25, class 10).

The named cases are the campaign's: pybind11's bare `RuntimeError: Unable to cast Python instance
to C++ type` came out of Graph.set, Graph.trace('x'), Asset.pose(2**63, ...) and Graph(path, 'x'),
and trace(nan) was accepted. docs/python.md promises TypeError for a wrong type, ValueError for a
wrong value and SinewError for what Sinew's readers refuse. The property test then calls every
public call with seeded random arguments of every kind: each call must return or raise one of
those three, never anything else (a bare RuntimeError, SystemError, a crash), and finish quickly.
"""

import math
import random
import time

import numpy as np
import pytest

import sinew
from conftest import SOURCE_DIR, asset_path

GRAPH = SOURCE_DIR / "examples" / "robot-locomotion.json"

# What a hostile call may raise: the documented three (SinewError is a RuntimeError subclass, so
# it is checked by type, not by catching RuntimeError).
DOCUMENTED = (TypeError, ValueError, sinew.SinewError)


def raises_documented(call):
    """Runs call(); returns the exception it raised (one of DOCUMENTED) or None."""
    try:
        call()
    except DOCUMENTED as e:
        assert type(e) is not RuntimeError, e
        assert "Unable to cast" not in str(e) or isinstance(e, TypeError), e
        return e
    return None


@pytest.fixture(scope="module")
def fox():
    return sinew.load(asset_path("Fox", "Fox.glb"))


@pytest.fixture(scope="module")
def graph():
    return sinew.Graph(str(GRAPH))


def test_graph_set_with_a_wrong_type_is_a_type_error(graph):
    with pytest.raises(TypeError, match="parameter 'speed' must be a number, got str"):
        graph.set("speed", "fast")
    with pytest.raises(TypeError, match="must be a number, got NoneType"):
        graph.set("speed", None)
    with pytest.raises(TypeError, match="must be a number, got list"):
        graph["speed"] = [1.0]
    with pytest.raises(ValueError, match="must be a finite number"):
        graph.set("speed", float("nan"))
    with pytest.raises(ValueError, match="integer too large for a double"):
        graph.set("speed", 10**400)
    with pytest.raises(TypeError):
        graph.set(3, 1.0)  # the name: pybind11's own TypeError (no overload matches)


def test_graph_trace_checks_its_time(graph):
    with pytest.raises(TypeError, match="trace: t must be a number, got str"):
        graph.trace("x")
    for bad in (float("nan"), float("inf"), -float("inf")):
        with pytest.raises(ValueError, match="trace: t must be a finite number"):
            graph.trace(bad)
    assert graph.trace(1.5)["t"] == 1.5


def test_graph_update_bounds_its_step(graph):
    for bad in (-1.0, float("nan"), float("inf"), 86400.5, 1e300):
        with pytest.raises(ValueError, match=r"update: dt must be a number of seconds in \[0, 86400\]"):
            graph.update(bad)
    with pytest.raises(TypeError):
        graph.update("0.1")
    start = time.monotonic()
    graph.update(86400.0)  # the largest step: bounded work (graph-format.md, "Bounds on time")
    assert time.monotonic() - start < 5.0


def test_graph_asset_argument_must_be_an_asset():
    with pytest.raises(TypeError, match="Graph: asset must be a sinew.Asset or None, got str"):
        sinew.Graph(str(GRAPH), "x")
    with pytest.raises(TypeError, match="got int"):
        sinew.Graph(str(GRAPH), 3)


def test_asset_pose_with_a_huge_clip_index_names_the_clip(fox):
    with pytest.raises(sinew.SinewError, match="no clip named '#9223372036854775808'"):
        fox.pose(2**63, [0.0])
    with pytest.raises(sinew.SinewError, match="no clip named '#-1'"):
        fox.pose(-1, [0.0])
    with pytest.raises(TypeError, match="clip must be a sinew.Clip, a clip name or a clip index, got float"):
        fox.pose(1.5, [0.0])
    with pytest.raises(TypeError, match="got bool"):
        fox.pose(True, [0.0])
    assert fox.pose(0, [0.0]).shape[0] == 1


def test_paths_that_are_not_regular_files(tmp_path):
    import os

    fifo = tmp_path / "fifo.sinew"
    os.mkfifo(fifo)
    with pytest.raises(sinew.SinewError, match="fifo.sinew: is a FIFO"):
        sinew.load(str(fifo))
    zero = tmp_path / "zero.glb"
    zero.symlink_to("/dev/zero")
    with pytest.raises(sinew.SinewError, match="is a symbolic link to '/dev/zero', a device"):
        sinew.load(str(zero))
    graph_fifo = tmp_path / "g.json"
    os.mkfifo(graph_fifo)
    with pytest.raises(sinew.SinewError, match="g.json: is a FIFO"):
        sinew.Graph(str(graph_fifo))


# Values of every kind the property test draws arguments from.
def hostile_values(rng):
    pool = [
        None, True, False, 0, 1, -1, 2, 2**31, 2**63, -(2**63) - 1, 10**400, 0.0, -0.0, 0.5, 1e300, -1e300,
        float("nan"), float("inf"), -float("inf"), 1e-320, "", "x", "#0", "#-1", "#99999999999999999999", "Run",
        "speed", "\x00", "\udcff" if False else "\u00ff", b"bytes", [], [0.0], [0.0, 1.0], [[0.0]], [float("nan")],
        (1, 2, 3), ("a",), {}, {"a": 1}, object(), np.zeros(3), np.zeros((2, 2)), np.array([np.nan]),
        np.array(["a"]), np.float32(0.5), np.int64(3), rng.random(), rng.randint(-5, 5),
    ]
    return pool


def call_and_check(name, call):
    start = time.monotonic()
    try:
        call()
    except DOCUMENTED as e:
        if type(e) is RuntimeError:
            pytest.fail(f"{name}: a bare RuntimeError: {e}")
        if "Unable to cast" in str(e) and not isinstance(e, TypeError):
            pytest.fail(f"{name}: pybind11's cast error escaped as {type(e).__name__}: {e}")
    except Exception as e:  # anything else is a defect: name the call and the arguments
        pytest.fail(f"{name}: raised {type(e).__name__}: {e}")
    elapsed = time.monotonic() - start
    assert elapsed < 5.0, f"{name} took {elapsed:.1f} s"


def test_every_public_call_returns_or_raises_a_documented_error(fox):
    """Seeded and bounded: 40 rounds of every call below with random arguments from the pool."""
    rng = random.Random(25)
    pool = hostile_values(rng)
    graph = sinew.Graph(str(GRAPH))
    clip = fox.clips[0]

    def pick():
        return rng.choice(pool)

    calls = {
        "sinew.load": lambda: sinew.load(pick()),
        "sinew.load(all_nodes)": lambda: sinew.load(asset_path("Fox", "Fox.glb"), all_nodes=pick()),
        "Asset.clip": lambda: fox.clip(pick()),
        "Asset.find_joint": lambda: fox.find_joint(pick()),
        "Asset.pose": lambda: fox.pose(pick(), pick()),
        "Asset.skinned_vertices": lambda: fox.skinned_vertices(pick(), pick()),
        "Asset.skinned_vertices(morph)": lambda: fox.skinned_vertices(0, [0.0], morph_targets=pick()),
        "Clip.pose": lambda: clip.pose(pick()),
        "Clip.skinned_vertices": lambda: clip.skinned_vertices(pick()),
        "Graph": lambda: sinew.Graph(pick(), pick()),
        "Graph.set": lambda: graph.set(pick(), pick()),
        "Graph.set(speed)": lambda: graph.set("speed", pick()),
        "Graph.__setitem__": lambda: graph.__setitem__(pick(), pick()),
        "Graph.__getitem__": lambda: graph[pick()],
        "Graph.fire": lambda: graph.fire(pick()),
        "Graph.update": lambda: graph.update(pick()),
        "Graph.trace": lambda: graph.trace(pick()),
    }
    for _ in range(40):
        for name, call in calls.items():
            call_and_check(name, call)
    # The graph still plays after all of it.
    graph.reset()
    graph.update(0.1)
    assert np.isfinite(graph.pose()).all()
