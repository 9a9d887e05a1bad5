"""sinew.retarget and sinew.write_glb against `sinew retarget` and `sinew pose` (docs/retargeting.md)."""

import numpy as np
import pytest

import sinew
from conftest import asset_path, run_cli

PAB = asset_path("PabLocomotion", "locomotions.fbx")
ROBOT = asset_path("RobotExpressive", "RobotExpressive.glb")
TIMES = [0.0, 0.3, 0.9]


def test_retarget_matches_the_cli(tmp_path):
    out = sinew.retarget(sinew.load(PAB), sinew.load(ROBOT), ["walk", "run"])
    assert [c.name for c in out.clips] == ["walk", "run"]
    assert out.joint_count == sinew.load(ROBOT).joint_count
    native = tmp_path / "robot.sinew"
    run_cli("retarget", PAB, ROBOT, "--clips", "walk,run", "--out", native)  # 60 Hz, T-pose: the defaults of both
    # The same bake (60 Hz, T-pose references: the defaults of both), so the same floats.
    back = sinew.load(native)
    assert back.joint_names == out.joint_names
    for clip in ("walk", "run"):
        np.testing.assert_array_equal(out.pose(clip, TIMES), back.pose(clip, TIMES))


def test_report_and_glb(tmp_path):
    out, reports = sinew.retarget(sinew.load(PAB), sinew.load(ROBOT), ["walk"], report=True)
    (walk,) = reports
    assert walk["clip"] == "walk" and walk["rate_hz"] == 120
    for foot in walk["feet"]:
        assert foot["planted_frames"] >= 40
        assert foot["target_cm_s"] <= 0.5
        assert foot["source_cm_s"] == pytest.approx(93 * foot["source_speed_hips"])
    assert {c["chain"] for c in walk["chains"]} >= {"spine", "leg_left", "leg_right", "arm_left", "arm_right"}
    glb = tmp_path / "robot.glb"
    assert sinew.write_glb(out, glb) == glb.stat().st_size
    back = sinew.load(glb)
    a, b = out.pose("walk", TIMES), back.pose("walk", TIMES)
    # Joint k of the file read back is node joint_nodes[k] = joint joint_nodes[k] of `out`.
    order = back.joint_nodes
    scale = np.maximum(1.0, np.abs(a[:, order]).max(axis=2, keepdims=True))  # per column: the robot scales by 100
    assert np.abs(a[:, order] - b).max() <= 1e-6 * scale.max()


def test_errors_name_the_file():
    with pytest.raises(sinew.SinewError, match="Fox.glb: not a humanoid"):
        sinew.retarget(sinew.load(PAB), sinew.load(asset_path("Fox", "Fox.glb")))
    with pytest.raises(sinew.SinewError, match="has no clip 'swim'"):
        sinew.retarget(sinew.load(PAB), sinew.load(ROBOT), ["swim"])
    with pytest.raises(sinew.SinewError, match="none.json: cannot open the retarget profile"):
        sinew.retarget(sinew.load(PAB), sinew.load(ROBOT), ["walk"], target_profile="none.json")
