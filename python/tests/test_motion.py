"""sinew.MotionDatabase: built from a schema and the O3DE clips of assets/, read back as NumPy,
rebuilt from those NumPy features (the same means, scales and normalised features), saved and
loaded, searched (the same pick as brute force and as NumPy's own argmin), and its errors."""

import numpy as np
import pytest

from conftest import SOURCE_DIR, asset_path

SCHEMA = str(SOURCE_DIR / "examples" / "motion-matching-schema.json")


@pytest.fixture(scope="module")
def run_clips(sinew_module):
    return sinew_module.load(asset_path("O3DEMotionMatching", "RunPivotTurn1.fbx"))


@pytest.fixture(scope="module")
def database(sinew_module, run_clips):
    return sinew_module.MotionDatabase.build(SCHEMA, run_clips)


def test_features_read_back(database):
    raw, features, frames = database.raw_features, database.features, database.frames
    assert raw.dtype == np.float32 and raw.shape == (database.frame_count, 27)
    assert features.shape == raw.shape and frames.shape == (database.frame_count, 3)
    assert frames[0].tolist() == [0, 2, 0]  # key 0 skipped, one key before for the differences
    assert not raw.flags.writeable
    mean = np.array(database.mean, dtype=np.float32)
    scale = np.array(database.scale, dtype=np.float32)
    # The documented rule, in float32: normalised = (raw - mean) * scale.
    assert np.array_equal(features, (raw - mean) * scale)
    # Means and deviations by the rule, recomputed in float64 here.
    assert np.allclose(mean, raw.astype(np.float64).mean(axis=0), rtol=1e-6, atol=1e-4)
    deviation = raw.astype(np.float64).std(axis=0)
    channels = database.channels
    assert [c["name"] for c in channels][:2] == ["left_foot_position", "right_foot_position"]
    feet = deviation[0:6].mean()  # the group foot_position: both feet's positions
    assert scale[0] == pytest.approx(0.75 / feet, rel=1e-5)
    direction = deviation[21:27].mean()
    assert scale[21] == pytest.approx(1.5 / direction, rel=1e-5)


def test_from_numpy_gives_the_same_database(sinew_module, database, run_clips):
    rebuilt = sinew_module.MotionDatabase.from_features(
        channels=database.channels,
        raw_features=np.array(database.raw_features),
        frames=np.array(database.frames),
        clips=database.clips,
        skeleton_of=run_clips,
        sample_rate_hz=60,
    )
    assert rebuilt.mean == database.mean and rebuilt.scale == database.scale
    assert np.array_equal(rebuilt.features, database.features)


def test_save_load_and_search(sinew_module, database, run_clips, tmp_path):
    path = str(tmp_path / "run.mmdb")
    assert database.save(path, run_clips) > 0
    loaded = sinew_module.MotionDatabase.load(path, run_clips)
    assert np.array_equal(loaded.raw_features, database.raw_features)
    rng = np.random.default_rng(7)
    features = database.features
    for i in range(50):
        pose, other = rng.integers(database.frame_count, size=2)
        query = features[pose].copy()
        query[15:] = features[other][15:]  # another frame's trajectory
        frame, cost = loaded.search(query, continuing_frame=int(pose) + 1, transition_cost=0.25)
        assert (frame, cost) == loaded.search(query, continuing_frame=int(pose) + 1, transition_cost=0.25, brute_force=True)
        # NumPy's own: float32 distances (summation order aside), the bias, the lowest index first.
        costs = ((features - query) ** 2).sum(axis=1, dtype=np.float32) + np.float32(0.25)
        costs[pose + 1] -= np.float32(0.25)
        assert costs[frame] == pytest.approx(cost, rel=1e-5)
        assert cost <= costs.min() * (1 + 1e-5)


def test_errors(sinew_module, database, run_clips, tmp_path):
    query = np.zeros(27, dtype=np.float32)
    query[3] = np.nan
    with pytest.raises(sinew_module.SinewError, match="channel 'right_foot_position' component 0 is not finite"):
        database.normalise(query)
    with pytest.raises(ValueError, match="query component 3 is not finite"):
        database.search(query)
    with pytest.raises(ValueError, match="a query is a 1-D array of 27"):
        database.search(np.zeros(5))
    fox = sinew_module.load(asset_path("Fox", "Fox.glb"))
    path = str(tmp_path / "run.mmdb")
    database.save(path, run_clips)
    with pytest.raises(sinew_module.SinewError, match="made for another skeleton"):
        sinew_module.MotionDatabase.load(path, fox)
    still = [{"name": "root_position", "type": "bone_position", "joint": "root"}]
    with pytest.raises(sinew_module.SinewError, match="channel 0: channel 'root_position' .* has no variance"):
        sinew_module.MotionDatabase.from_features(
            channels=still, raw_features=np.zeros((4, 3)), frames=[[0, 2], [0, 3], [0, 4], [0, 5]],
            clips=[{"name": "a", "duration_s": 1.0, "keys": 61}], skeleton_of=run_clips)


def test_motion_matcher_follows_a_goal_and_picks_as_brute_force(sinew_module, database, run_clips):
    matcher = sinew_module.MotionMatcher(database, run_clips)
    matcher.set_goal((0.0, 300.0), 0.0)  # run along +Z at 3 m/s (centimetres)
    searches = 0
    for _ in range(120):
        if matcher.update(1.0 / 60.0):
            searches += 1
            s = matcher.last_search
            query = database.normalise(np.array(s["query"], dtype=np.float32))
            continuing = -1 if s["continuing_frame"] is None else s["continuing_frame"]
            frame, cost = database.search(query, continuing_frame=continuing, transition_cost=0.5, brute_force=True)
            assert (frame, cost) == (s["frame"], s["cost"])
            bias = 0.0 if s["frame"] == s["continuing_frame"] else 0.5  # the default transition cost
            assert sum(s["channel_costs"].values()) + bias == pytest.approx(s["cost"], rel=1e-4, abs=1e-4)
    assert searches >= 20 and matcher.search_count == searches
    x, z = matcher.placement["position"]
    assert z > 150.0 and abs(x) < 0.5 * z  # 2 s later well ahead along +Z
    pose = matcher.pose
    assert pose.shape == (182, 10) and np.isfinite(pose).all()
    ahead = matcher.trajectory_at(1.0)["position"]
    assert ahead[1] > z  # the prediction leads along +Z


def test_motion_matcher_errors(sinew_module, database, run_clips):
    matcher = sinew_module.MotionMatcher(database, run_clips)
    with pytest.raises(sinew_module.SinewError, match="motion matcher goal: velocity.x: not a finite number"):
        matcher.set_goal((float("nan"), 0.0), 0.0)
    with pytest.raises(sinew_module.SinewError, match="motion matcher update: dt"):
        matcher.update(0.0)
    with pytest.raises(sinew_module.SinewError, match="search_interval_s"):
        sinew_module.MotionMatcher(database, run_clips, search_interval_s=-1.0)
