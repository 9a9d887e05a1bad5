"""Dual-quaternion skinning from Python (skinned_vertices(skinning=...), Renderer(skinning=...))
against `sinew pose --vertices --skinning dqs`, on the two-bone cylinder of
examples/models/twist-cylinder.gltf (docs/render.md, "Dual-quaternion skinning")."""

import numpy as np
import pytest

import sinew
from conftest import SOURCE_DIR, cli_json

CYLINDER = str(SOURCE_DIR / "examples" / "models" / "twist-cylinder.gltf")
MID_RING = slice(16 * 64, 17 * 64)  # ring 16: 50/50 between the two joints
RADIUS = 0.25


def mid_ring_radius(vertices):
    ring = vertices[MID_RING]
    return np.hypot(ring[:, 1], ring[:, 2]).min()


@pytest.mark.parametrize("method", ["lbs", "dqs"])
def test_skinned_vertices_match_the_cli(method):
    doc = cli_json("pose", CYLINDER, "--clip", "twist", "--time", "0.3,1", "--json", "--vertices", "--skinning", method)
    cli = np.array([s["vertices"] for s in doc["samples"]], dtype=np.float32)
    ours = sinew.load(CYLINDER).skinned_vertices("twist", [0.3, 1.0], skinning=method)
    assert ours.shape == cli.shape == (2, 64 * 32 + 2, 3)
    np.testing.assert_allclose(ours, cli, atol=1e-6)


def test_half_a_turn_keeps_the_mid_ring_under_dqs_and_pinches_it_under_lbs():
    cylinder = sinew.load(CYLINDER)
    dqs = cylinder.skinned_vertices("twist", [1.0], skinning="dqs")[0]
    lbs = cylinder.skinned_vertices("twist", [1.0])[0]
    assert mid_ring_radius(dqs) >= 0.95 * RADIUS
    assert mid_ring_radius(lbs) < 0.10 * RADIUS


def test_a_bad_method_is_a_value_error():
    with pytest.raises(ValueError, match="skinning"):
        sinew.load(CYLINDER).skinned_vertices("twist", [1.0], skinning="slerp")
    with pytest.raises(ValueError, match="skinning"):
        sinew.Renderer(sinew.load(CYLINDER), skinning="gpu,slerp")


def test_the_renderer_draws_the_twist_differently_by_method():
    cylinder = sinew.load(CYLINDER)
    images = {}
    for method in ["lbs", "dqs", "cpu,dqs"]:
        r = sinew.Renderer(cylinder, width=160, height=120, clip="twist", grid=False, skinning=method)
        images[method] = r.render("twist", 1.0).astype(int)
    background = images["dqs"][0, 0]
    covered = {m: int((np.abs(img - background).sum(axis=2) > 30).sum()) for m, img in images.items()}
    assert covered["dqs"] > 1.2 * covered["lbs"]
    assert abs(covered["dqs"] - covered["cpu,dqs"]) <= 0.01 * covered["dqs"]
