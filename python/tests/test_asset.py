"""sinew.load and sinew.Asset against `sinew inspect --json`, an independent rest-pose
computation, the zero-copy views, and the errors."""

import numpy as np
import pytest

import sinew
from conftest import asset_path, cli_json


@pytest.mark.parametrize(
    "path",
    [("Fox", "Fox.glb"), ("CesiumMan", "CesiumMan.glb"), ("RobotExpressive", "RobotExpressive.glb"), ("CMU_01_01", "01_01.bvh")],
    ids=lambda p: p[0],
)
def test_skeleton_clips_and_meshes_match_sinew_inspect(path):
    file = asset_path(*path)
    expected = cli_json("inspect", file, "--json")
    asset = sinew.load(file)

    assert asset.source == expected["file"]
    joints = expected["joints"]
    assert asset.joint_count == len(joints)
    assert asset.joint_names == [j["name"] for j in joints]
    assert asset.parents.dtype == np.int16
    assert asset.parents.tolist() == [j["parent"] for j in joints]
    assert asset.joint_nodes.tolist() == [-1 if j["node"] is None else j["node"] for j in joints]
    assert asset.is_skin_joint.tolist() == [j["skin_joint"] for j in joints]

    assert [c.name for c in asset.clips] == [c["name"] for c in expected["clips"]]
    for clip, want in zip(asset.clips, expected["clips"]):
        assert clip.duration == want["duration"]  # float32 widened, both sides
        assert clip.joint_track_count == want["joint_tracks"]
        assert clip.weights_track_count == want["weights_tracks"]
        assert clip.key_count == want["keys"]

    assert len(asset.meshes) == len(expected["meshes"])
    for mesh, want in zip(asset.meshes, expected["meshes"]):
        assert mesh.name == want["name"]
        assert mesh.positions.shape == (want["vertices"], 3)
        assert mesh.triangles.shape == (want["triangles"], 3)
        assert mesh.skin == want["skin"]
        assert len(mesh.influences) == want["influence_sets"]
        if want["vertices"]:
            assert int(mesh.triangles.max()) < want["vertices"]
    assert [s.name for s in asset.skins] == [s["name"] for s in expected["skins"]]
    assert [len(s.joints) for s in asset.skins] == [s["joints"] for s in expected["skins"]]
    assert asset.warnings == expected["warnings"]


def quat_to_matrix(q):
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def test_rest_pose_is_the_product_of_rest_transforms_down_the_hierarchy():
    asset = sinew.load(asset_path("Fox", "Fox.glb"))
    t, r, s = asset.rest_translations, asset.rest_rotations, asset.rest_scales
    assert t.shape == (asset.joint_count, 3) and r.shape == (asset.joint_count, 4) and s.shape == t.shape
    np.testing.assert_allclose(np.linalg.norm(r, axis=1), 1.0, atol=1e-6)  # unit quaternions, x y z w
    model = np.zeros((asset.joint_count, 4, 4))
    for j, parent in enumerate(asset.parents):
        local = np.eye(4)
        local[:3, :3] = quat_to_matrix(r[j].astype(np.float64)) * s[j]
        local[:3, 3] = t[j]
        model[j] = local if parent < 0 else model[parent] @ local
    rest = asset.rest_pose()
    assert rest.shape == (asset.joint_count, 4, 4) and rest.dtype == np.float32
    size = np.ptp(rest[:, :3, 3], axis=0).max()
    np.testing.assert_allclose(rest, model, atol=1e-5 * max(size, 1.0))


def test_arrays_view_the_asset_without_copying_and_keep_it_alive():
    asset = sinew.load(asset_path("CesiumMan", "CesiumMan.glb"))
    mesh = asset.meshes[0]
    a, b = mesh.positions, mesh.positions
    assert np.shares_memory(a, b)  # two views of the asset's one buffer
    assert not a.flags.writeable and not a.flags.owndata
    with pytest.raises(ValueError):
        a[0, 0] = 1.0
    assert np.shares_memory(asset.parents, asset.parents)
    # rest_* are strided views of one array of 40-byte transforms (translation, rotation, scale).
    t, r, sc = asset.rest_translations, asset.rest_rotations, asset.rest_scales
    assert t.strides == r.strides == sc.strides == (40, 4)
    address = lambda a: a.__array_interface__["data"][0]  # noqa: E731
    assert (address(r) - address(t), address(sc) - address(t)) == (12, 28)
    # The Fox is bound in its rest pose: inverse(inverse_bind[k]) is skin joint k's rest matrix.
    fox = sinew.load(asset_path("Fox", "Fox.glb"))
    skin = fox.skins[0]
    assert skin.inverse_bind.shape == (len(skin.joints), 4, 4)
    assert np.shares_memory(skin.inverse_bind, skin.inverse_bind)
    np.testing.assert_allclose(np.linalg.inv(skin.inverse_bind), fox.rest_pose()[skin.joints], atol=1e-4)
    positions = mesh.positions
    del asset, mesh  # the view keeps the asset alive
    assert np.isfinite(positions).all() and positions.shape[1] == 3


def test_missing_file_raises_sinew_error_naming_it():
    missing = asset_path("Fox", "NoSuchFox.glb")
    with pytest.raises(sinew.SinewError) as error:
        sinew.load(missing)
    assert "NoSuchFox.glb" in str(error.value)
    assert isinstance(error.value, RuntimeError)


def test_unknown_clip_and_joint_raise_with_the_choices():
    asset = sinew.load(asset_path("Fox", "Fox.glb"))
    with pytest.raises(sinew.SinewError, match=r"Fox\.glb: no clip named 'Sprint' \(clips: Survey, Walk, Run\)"):
        asset.pose("Sprint", [0.0])
    with pytest.raises(sinew.SinewError, match="no joint named 'tail'"):
        asset.find_joint("tail")
    assert asset.clip("#2").name == "Run" and asset.clip(1).name == "Walk"
    with pytest.raises(ValueError, match="finite"):
        asset.pose("Run", [0.0, float("nan")])
    other = sinew.load(asset_path("CesiumMan", "CesiumMan.glb"))
    with pytest.raises(sinew.SinewError, match="belongs to"):
        asset.pose(other.clips[0], [0.0])
