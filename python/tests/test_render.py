"""sinew.Renderer: headless pictures as NumPy images. The model must be drawn where its skinned
vertices project with the renderer's own camera, on the background elsewhere."""

import numpy as np
import pytest

import sinew
from conftest import asset_path

WIDTH, HEIGHT = 320, 180


@pytest.fixture(scope="module")
def fox():
    return sinew.load(asset_path("Fox", "Fox.glb"))


def project(clip_from_world, points, width, height):
    """Pixel (column, row) of each point, rows top to bottom."""
    homogeneous = np.c_[points, np.ones(len(points))] @ clip_from_world.T.astype(np.float64)
    ndc = homogeneous[:, :3] / homogeneous[:, 3:]
    return np.c_[(ndc[:, 0] * 0.5 + 0.5) * width, (0.5 - ndc[:, 1] * 0.5) * height]


def test_image_shape_and_the_model_where_its_vertices_project(fox):
    renderer = sinew.Renderer(fox, width=WIDTH, height=HEIGHT, clip="Run", grid=False)
    image = renderer.render("Run", 0.4)
    assert image.shape == (HEIGHT, WIDTH, 4) and image.dtype == np.uint8
    assert (image[..., 3] == 255).all()
    background = image[0, 0]
    drawn = (image != background).any(axis=2)
    assert 0.02 < drawn.mean() < 0.6, drawn.mean()

    pixels = project(renderer.clip_from_world, fox.skinned_vertices("Run", [0.4])[0], WIDTH, HEIGHT)
    inside = (pixels[:, 0] >= 0) & (pixels[:, 0] < WIDTH) & (pixels[:, 1] >= 0) & (pixels[:, 1] < HEIGHT)
    assert inside.all()  # the camera frames the whole clip
    rows, cols = np.nonzero(drawn)
    # The drawn pixels' box is the projected vertices' box (to antialiasing and rasterisation).
    assert abs(cols.min() - pixels[:, 0].min()) < 2.5 and abs(cols.max() - pixels[:, 0].max()) < 2.5
    assert abs(rows.min() - pixels[:, 1].min()) < 2.5 and abs(rows.max() - pixels[:, 1].max()) < 2.5
    # Every projected vertex lands on or next to a drawn pixel (sub-pixel tips such as the ears'
    # may cover no pixel centre). Projected 20 rows lower, fewer than half would (measured 37-46%).
    near_drawn = drawn.copy()
    near_drawn[1:] |= drawn[:-1]
    near_drawn[:-1] |= drawn[1:]
    near_drawn[:, 1:] |= drawn[:, :-1]
    near_drawn[:, :-1] |= drawn[:, 1:]
    hit = near_drawn[pixels[:, 1].astype(int), pixels[:, 0].astype(int)]
    assert hit.mean() > 0.99, hit.mean()


def test_pose_argument_cpu_skinning_and_clip_time(fox):
    renderer = sinew.Renderer(fox, width=WIDTH, height=HEIGHT, clip="Run", grid=False)
    by_clip = renderer.render("Run", 0.4)
    by_pose = renderer.render(pose=fox.pose("Run", [0.4])[0])
    np.testing.assert_array_equal(by_clip, by_pose)
    other_time = renderer.render("Run", 0.9)
    assert (other_time != by_clip).any(axis=2).mean() > 0.01  # the legs moved
    cpu = sinew.Renderer(fox, width=WIDTH, height=HEIGHT, clip="Run", grid=False, skinning="cpu").render("Run", 0.4)
    differs = np.abs(cpu.astype(int) - by_clip.astype(int)).max(axis=2) > 8
    assert differs.mean() < 0.01  # the same picture but for rounding at edges


def test_image_owns_its_pixels_without_a_copy_and_grid_and_skeleton_draw(fox):
    renderer = sinew.Renderer(fox, width=160, height=90, skeleton=True)
    assert renderer.gl_renderer and renderer.gl_version[:1].isdigit()  # e.g. "llvmpipe (LLVM 15...)", "4.5 (Core...)"
    assert (renderer.width, renderer.height) == (160, 90)
    image = renderer.render()
    assert not image.flags.owndata and image.flags.c_contiguous  # a view of the renderer's pixel buffer
    plain = sinew.Renderer(fox, width=160, height=90, grid=False).render()
    assert (image != plain).any(axis=2).sum() > 100  # grid lines and the skeleton overlay
    one_shot = sinew.render(fox, width=160, height=90, skeleton=True)
    np.testing.assert_array_equal(one_shot, image)


def test_bad_arguments_raise():
    fox = sinew.load(asset_path("Fox", "Fox.glb"))
    with pytest.raises(ValueError, match="width and height"):
        sinew.Renderer(fox, width=0)
    with pytest.raises(ValueError, match="skinning"):
        sinew.Renderer(fox, skinning="gpu2")
    renderer = sinew.Renderer(fox, width=64, height=36)
    with pytest.raises(ValueError, match=r"shape \(25, 4, 4\)"):
        renderer.render(pose=np.zeros((3, 4, 4)))
    with pytest.raises(sinew.SinewError, match="no clip named"):
        renderer.render("Sprint", 0.0)


def test_a_renderer_current_on_one_thread_refuses_another():
    import threading

    fox = sinew.load(asset_path("Fox", "Fox.glb"))
    renderer = sinew.Renderer(fox, width=64, height=36)  # its context is current on this thread
    errors = []

    def draw():
        try:
            renderer.render()
        except sinew.SinewError as e:
            errors.append(str(e))

    worker = threading.Thread(target=draw)
    worker.start()
    worker.join()
    assert errors == ["render: cannot make the headless GL context current"]
    assert renderer.render().shape == (36, 64, 4)  # still usable here
