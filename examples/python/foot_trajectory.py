#!/usr/bin/env python3
"""Plots the trajectory of a character's feet over one clip with matplotlib: a side view of
each foot's path (forward against height) and each foot's height over time.

    PYTHONPATH=build/dev/python python3 examples/python/foot_trajectory.py \
        [--asset assets/Fox/Fox.glb] [--clip Run] [--joints b_LeftFoot01_017,b_RightFoot01_021] \
        [--samples 200] [--out docs/images/python-foot-trajectory.png]

(Or without PYTHONPATH after `pip install .`.) The picture in docs/images/ is its output with
the defaults.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import sinew  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--asset", default=str(ROOT / "assets" / "Fox" / "Fox.glb"))
    parser.add_argument("--clip", default="Run")
    parser.add_argument("--joints", default="b_LeftFoot01_017,b_RightFoot01_021", help="comma-separated joint names")
    parser.add_argument("--samples", type=int, default=200)
    parser.add_argument("--out", default=str(ROOT / "docs" / "images" / "python-foot-trajectory.png"))
    args = parser.parse_args()

    asset = sinew.load(args.asset)
    clip = asset.clip(args.clip)
    times = np.linspace(0.0, clip.duration, args.samples)
    pose = clip.pose(times)  # (samples, joints, 4, 4) model-space matrices, float32
    joints = args.joints.split(",")

    fig, (side, height) = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={"width_ratios": [1.2, 1]})
    for name in joints:
        position = pose[:, asset.find_joint(name), :3, 3]  # model-space translation (Y up)
        line = side.plot(position[:, 2], position[:, 1], label=name)[0]
        side.scatter(position[:, 2], position[:, 1], c=times, cmap="viridis", s=8, zorder=3)
        height.plot(times, position[:, 1], color=line.get_color(), label=name)
    side.set(title=f"{pathlib.Path(args.asset).name} '{clip.name}': foot paths (side view)",
             xlabel="forward, model z", ylabel="height, model y")
    side.set_aspect("equal", adjustable="datalim")
    side.legend(fontsize="small")
    height.set(title="foot height over the clip", xlabel="clip time (s)", ylabel="height, model y")
    height.grid(alpha=0.3)
    fig.colorbar(side.collections[0], ax=side, label="clip time (s)")
    fig.tight_layout()
    pathlib.Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}: {len(joints)} joints x {args.samples} samples over {clip.duration:.3f} s")


if __name__ == "__main__":
    main()
