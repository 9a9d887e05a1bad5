"""Asset.pose and Asset.skinned_vertices against `sinew pose --json` (the golden-pose contract)."""

import numpy as np
import pytest

import sinew
from conftest import asset_path, cli_json

TOLERANCE = 1e-6


def cli_pose(file, clip, times, *flags):
    return cli_json("pose", file, "--clip", clip, "--time", ",".join(map(repr, times)), "--json", *flags)


def cli_matrices(doc):
    # The CLI prints each matrix as 16 numbers, column-major: reshape to (column, row), transpose.
    return np.array([[np.array(m).reshape(4, 4).T for m in s["model"]] for s in doc["samples"]])


@pytest.mark.parametrize(
    "path,clip,times,all_nodes",
    [
        (("Fox", "Fox.glb"), "Run", [0.0, 0.4, 0.77, 1.3, -1.0], False),
        (("CesiumMan", "CesiumMan.glb"), "#0", [0.0, 0.5, 1.25, 2.0], False),
        (("RobotExpressive", "RobotExpressive.glb"), "Walking", [0.1, 0.6], False),
        (("InterpolationTest", "InterpolationTest.glb"), "#3", [0.0, 0.3, 1.1, 2.5], True),
    ],
    ids=lambda p: p[0] if isinstance(p, tuple) else None,
)
def test_pose_matches_sinew_pose(path, clip, times, all_nodes):
    file = asset_path(*path)
    flags = ["--all-nodes"] if all_nodes else []
    expected = cli_pose(file, clip, times, *flags)
    asset = sinew.load(file, all_nodes=all_nodes)
    pose = asset.pose(clip, times)
    assert pose.shape == (len(times), asset.joint_count, 4, 4)
    assert pose.dtype == np.float32
    joints = np.arange(asset.joint_count) if all_nodes else asset.pose_joints
    assert [asset.joint_names[j] for j in joints] == [j["name"] for j in expected["joints"]]
    assert asset.clip(clip).duration == expected["clip"]["duration"]
    np.testing.assert_allclose(pose[:, joints], cli_matrices(expected), rtol=0, atol=TOLERANCE)
    # Row/column convention: the last row is (0, 0, 0, 1), translations in the last column.
    np.testing.assert_array_equal(pose[:, :, 3, :], np.broadcast_to([0, 0, 0, 1], pose[:, :, 3, :].shape))


def test_pose_is_written_once_into_numpy_memory():
    asset = sinew.load(asset_path("Fox", "Fox.glb"))
    pose = asset.pose("Walk", np.linspace(0.0, 0.7, 8))
    # A view of one buffer laid out as glm stores matrices: the transposed view is C-contiguous.
    assert np.swapaxes(pose, -1, -2).flags.c_contiguous
    assert pose.base is not None and pose.base.nbytes == pose.nbytes
    # A single time and a Clip object work as well.
    np.testing.assert_array_equal(asset.clips[1].pose(0.35)[0], asset.pose("Walk", [0.35])[0])


@pytest.mark.parametrize(
    "path,clip,times,morph",
    [
        (("CesiumMan", "CesiumMan.glb"), "#0", [0.0, 0.7, 1.6], False),
        (("Fox", "Fox.glb"), "Survey", [0.25, 3.0], False),
        (("AnimatedMorphCube", "AnimatedMorphCube.glb"), "Square", [0.0, 0.5, 1.2], True),
    ],
    ids=lambda p: p[0] if isinstance(p, tuple) else None,
)
def test_skinned_vertices_match_sinew_pose_vertices(path, clip, times, morph):
    file = asset_path(*path)
    flags = ["--vertices"] + (["--morph-targets"] if morph else [])
    expected = cli_pose(file, clip, times, *flags)
    asset = sinew.load(file)
    vertices = asset.skinned_vertices(clip, times, morph_targets=morph)
    want = np.array([s["vertices"] for s in expected["samples"]])
    assert vertices.shape == want.shape and vertices.dtype == np.float32
    size = np.ptp(want.reshape(-1, 3), axis=0).max()
    np.testing.assert_allclose(vertices, want, rtol=0, atol=TOLERANCE * max(size, 1.0))
    if morph:  # the morph targets move the cube: the morphed vertices differ from the bind positions
        assert np.abs(vertices[1] - asset.meshes[0].positions).max() > 1e-3


def test_long_calls_release_the_gil():
    """The main thread keeps running while another thread is inside skinned_vertices: it runs again
    soon after the call starts (holding the GIL, it would wait until the call ends)."""
    import threading
    import time

    fox = sinew.load(asset_path("Fox", "Fox.glb"))
    times = np.linspace(0.0, 1.1, 6000)
    call, stamps = [], []
    started, done = threading.Event(), threading.Event()

    def work():
        started.wait()
        start = time.perf_counter()
        fox.skinned_vertices("Run", times)
        call.append((start, time.perf_counter()))
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    started.set()
    while not done.is_set():
        stamps.append(time.perf_counter())
    worker.join()
    start, end = call[0]
    after = [t for t in stamps if t > start]
    assert after and after[0] - start < 0.5 * (end - start), (after[:1], start, end)
