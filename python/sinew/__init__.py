"""Sinew from Python: import animated models, sample poses into NumPy arrays, run animation
graphs, render headless pictures. The reference is docs/python.md; every function and class
has a docstring (help(sinew.Asset)).

    import sinew
    fox = sinew.load("assets/Fox/Fox.glb")
    matrices = fox.pose("Run", [0.0, 0.4])      # float32 (times, joints, 4, 4), model space
    head = matrices[:, fox.find_joint("b_Head_05"), :3, 3]
"""

from ._sinew import (  # noqa: F401  (the public API)
    Asset,
    Clip,
    Graph,
    Mesh,
    MotionDatabase,
    MotionMatcher,
    Renderer,
    SinewError,
    Skin,
    __version__,
    load,
    retarget,
    write_glb,
)

__all__ = ["Asset", "Clip", "Graph", "Mesh", "MotionDatabase", "MotionMatcher", "Renderer", "SinewError", "Skin", "load", "render", "retarget", "write_glb"]


def render(asset, clip=None, time=0.0, **options):
    """One picture: Renderer(asset, clip=clip, **options).render(clip, time), uint8 (H, W, 4).

    For several frames make one sinew.Renderer and call render() on it: the GL context, the
    uploaded model and the camera are then made once."""
    return Renderer(asset, clip=clip, **options).render(clip, time)
