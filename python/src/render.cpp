// sinew.Renderer: headless pictures of an asset (EGL without a display, Mesa llvmpipe here) as
// NumPy images, drawn the way `sinew render` draws a frame (render_offline): one camera framed
// on a clip's bounds, ground grid, GPU or CPU skinning, optional skeleton overlay.
#include <algorithm>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "common.hpp"
#include "sinew/render/camera.hpp"
#include "sinew/render/context.hpp"
#include "sinew/render/debug_draw.hpp"
#include "sinew/render/framing.hpp"
#include "sinew/render/gl_debug.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "sinew/render/renderer.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew::python {
namespace {

constexpr int kMaxImageSide_px = 8192;

struct RenderOptions {
  int width_px = 640;
  int height_px = 360;
  int samples = 4;
  float yaw_deg = 30.0f;
  float pitch_deg = 15.0f;
  std::optional<float> distance;
  bool grid = true;
  bool skeleton = false;
  render::SkinningMode skinning = render::SkinningMode::kGpu;
  SkinningMethod method = SkinningMethod::kLinear;
};

class PyRenderer {
 public:
  PyRenderer(std::shared_ptr<const Asset> asset, const RenderOptions& options, std::optional<std::size_t> framing_clip,
             render::HeadlessContext context)
      : asset_(std::move(asset)), options_(options), context_(std::move(context)),
        local_(asset_->skeleton.joint_count()), model_from_joint_(asset_->skeleton.joint_count()) {
    const std::size_t errors_before = render::gl_error_count();
    renderer_.emplace(take(render::Renderer::create()));
    target_.emplace(take(render::OffscreenTarget::create(options.width_px, options.height_px, options.samples)));
    model_.emplace(renderer_->upload(desc()));
    info_ = render::current_context_info();
    const Clip* clip = framing_clip ? &asset_->clips[*framing_clip] : nullptr;
    bounds_ = render::animated_bounds(desc(), clip);
    aspect_ = static_cast<float>(options.width_px) / static_cast<float>(options.height_px);
    camera_ = render::frame_bounds(bounds_, aspect_, options.yaw_deg, options.pitch_deg);
    if (options.distance) camera_.distance = *options.distance;
    check_gl(errors_before, "setting up the renderer");
  }
  PyRenderer(const PyRenderer&) = delete;
  PyRenderer& operator=(const PyRenderer&) = delete;
  ~PyRenderer() {
    // GL objects are released on their own context, before it goes.
    context_.make_current();
    model_.reset();
    target_.reset();
    renderer_.reset();
  }

  // One frame: the clip at `time_s` (the rest pose without a clip), or the model-space `pose`
  // given (one glm matrix per joint) when not empty. Called without the GIL.
  std::unique_ptr<Image> render(const Clip* clip, float time_s, const std::vector<glm::mat4>& pose) {
    const std::lock_guard lock(mutex_);
    if (!context_.make_current()) throw SinewError("render: cannot make the headless GL context current");
    const std::size_t errors_before = render::gl_error_count();
    const Skeleton& skeleton = asset_->skeleton;
    if (!pose.empty()) {
      model_from_joint_ = pose;
    } else {
      if (clip != nullptr) {
        if (cache_.clip() != clip) cache_.reset(*clip);
        sample_clip(*clip, skeleton.rest_local(), time_s, cache_, local_);
      } else {
        std::copy(skeleton.rest_local().begin(), skeleton.rest_local().end(), local_.begin());
      }
      local_to_model(skeleton.parents(), local_, model_from_joint_);
    }
    render::set_clip_morph_weights(*model_, asset_->meshes, clip, clip != nullptr ? time_s : 0.0f);

    target_->bind();
    renderer_->begin_frame(options_.width_px, options_.height_px, camera_.clip_from_world(aspect_));
    debug_.clear();
    if (options_.grid) render::add_ground_grid(debug_, bounds_);
    renderer_->draw_debug(debug_, false, 1.5f);
    renderer_->draw_model(*model_, model_from_joint_, glm::mat4(1.0f), {options_.skinning, false, options_.method});
    if (options_.skeleton || !render::has_vertices(desc())) {
      debug_.clear();
      render::add_skeleton(debug_, skeleton, model_from_joint_, glm::mat4(1.0f));
      const auto height = static_cast<float>(options_.height_px);
      renderer_->draw_debug(debug_, true, std::max(2.0f, height / 300.0f), std::max(6.0f, height / 100.0f));
    }
    auto image = std::make_unique<Image>(target_->read_pixels());
    check_gl(errors_before, "rendering");
    return image;
  }

  const Asset& asset() const { return *asset_; }
  glm::mat4 clip_from_world() const { return camera_.clip_from_world(aspect_); }
  const render::ContextInfo& info() const { return info_; }
  const RenderOptions& options() const { return options_; }
  std::vector<std::string> warnings() const { return {model_->warnings().begin(), model_->warnings().end()}; }

 private:
  render::ModelDesc desc() const {
    return {&asset_->skeleton, asset_->skins, asset_->meshes, asset_->materials, asset_->images};
  }
  static void check_gl(std::size_t errors_before, const char* what) {
    render::check_gl_errors(what);
    if (render::gl_error_count() > errors_before) {
      throw SinewError(std::to_string(render::gl_error_count() - errors_before) + " GL errors while " + what);
    }
  }

  std::shared_ptr<const Asset> asset_;
  RenderOptions options_;
  render::HeadlessContext context_;  // declared before the GL objects: destroyed after them
  std::optional<render::Renderer> renderer_;
  std::optional<render::OffscreenTarget> target_;
  std::optional<render::RenderModel> model_;
  render::ContextInfo info_;
  render::Bounds bounds_;
  render::OrbitCamera camera_;
  float aspect_ = 1.0f;
  SamplingCache cache_;
  std::vector<Transform> local_;
  std::vector<glm::mat4> model_from_joint_;
  render::DebugDraw debug_;
  std::mutex mutex_;
};

std::unique_ptr<PyRenderer> make_renderer(const PyAsset& asset, int width, int height, int samples,
                                          const py::object& clip, float yaw, float pitch, std::optional<float> distance,
                                          bool grid, bool skeleton, const std::string& skinning) {
  if (width < 1 || height < 1 || width > kMaxImageSide_px || height > kMaxImageSide_px) {
    throw py::value_error("Renderer: width and height must be 1 to " + std::to_string(kMaxImageSide_px) + " pixels");
  }
  if (samples < 1) throw py::value_error("Renderer: samples must be >= 1");
  // "gpu" or "cpu" (where), "lbs" or "dqs" (how), or "where,how" ("cpu,dqs").
  const std::size_t comma = skinning.find(',');
  const std::string where = comma == std::string::npos ? skinning : skinning.substr(0, comma);
  const std::string how = comma == std::string::npos ? std::string() : skinning.substr(comma + 1);
  const bool where_ok = where == "gpu" || where == "cpu" || (how.empty() && (where == "lbs" || where == "dqs"));
  const bool how_ok = how.empty() || how == "lbs" || how == "dqs";
  if (!where_ok || !how_ok) {
    throw py::value_error("Renderer: skinning must be 'gpu', 'cpu', 'lbs', 'dqs' or 'gpu|cpu,lbs|dqs', got '" + skinning + "'");
  }
  RenderOptions options{width, height, samples, yaw, pitch, distance, grid, skeleton,
                        where == "cpu" ? render::SkinningMode::kCpu : render::SkinningMode::kGpu,
                        (where == "dqs" || how == "dqs") ? SkinningMethod::kDualQuaternion : SkinningMethod::kLinear};
  std::optional<std::size_t> framing;
  if (!clip.is_none()) framing = resolve_clip(*asset.asset, clip);
  py::gil_scoped_release release;
  render::HeadlessContext context = take(render::HeadlessContext::create());
  return std::make_unique<PyRenderer>(asset.asset, options, framing, std::move(context));
}

// (joints, 4, 4) model-space matrices in the usual row/column convention -> glm matrices.
std::vector<glm::mat4> pose_from_array(const py::object& pose, std::size_t joints) {
  const auto a = py::array_t<float, py::array::forcecast>::ensure(pose);
  if (!a || a.ndim() != 3 || a.shape(0) != static_cast<py::ssize_t>(joints) || a.shape(1) != 4 || a.shape(2) != 4) {
    throw py::value_error("render: pose must be an array of shape (" + std::to_string(joints) +
                          ", 4, 4), model-space joint matrices (Asset.pose(...)[t] or Graph.pose())");
  }
  const auto view = a.unchecked<3>();
  std::vector<glm::mat4> out(joints);
  for (std::size_t j = 0; j < joints; ++j) {
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) out[j][c][r] = view(static_cast<py::ssize_t>(j), r, c);
    }
  }
  return out;
}

// The image as a (height, width, 4) uint8 array owning the pixels (moved, not copied).
py::array to_array(std::unique_ptr<Image> image) {
  const auto h = static_cast<py::ssize_t>(image->height);
  const auto w = static_cast<py::ssize_t>(image->width);
  std::uint8_t* data = image->rgba8.data();
  py::capsule owner(image.release(), [](void* p) { delete static_cast<Image*>(p); });
  return py::array(py::dtype::of<std::uint8_t>(), {h, w, py::ssize_t{4}}, {w * 4, py::ssize_t{4}, py::ssize_t{1}}, data,
                   owner);
}

}  // namespace

void bind_render(py::module_& m) {
  py::class_<PyRenderer>(m, "Renderer",
      "Headless pictures of an asset (EGL, no display needed). One camera for every frame: framed on the "
      "bounds of `clip` over its whole length (the rest pose without one) from yaw/pitch degrees, like "
      "`sinew render`.")
      .def(py::init(&make_renderer), py::arg("asset"), py::arg("width") = 640, py::arg("height") = 360,
           py::arg("samples") = 4, py::arg("clip") = py::none(), py::arg("yaw") = 30.0f, py::arg("pitch") = 15.0f,
           py::arg("distance") = py::none(), py::arg("grid") = true, py::arg("skeleton") = false,
           py::arg("skinning") = "gpu")
      .def("render",
          [](PyRenderer& r, const py::object& clip, double time_s, const py::object& pose) {
            const Clip* c = clip.is_none() ? nullptr : &r.asset().clips[resolve_clip(r.asset(), clip)];
            std::vector<glm::mat4> matrices;
            if (!pose.is_none()) matrices = pose_from_array(pose, r.asset().skeleton.joint_count());
            std::unique_ptr<Image> image;
            {
              py::gil_scoped_release release;
              image = r.render(c, static_cast<float>(time_s), matrices);
            }
            return to_array(std::move(image));
          },
          py::arg("clip") = py::none(), py::arg("time") = 0.0, py::arg("pose") = py::none(),
          "uint8 (height, width, 4) RGBA, rows top to bottom: the clip at `time` seconds (rest pose without a "
          "clip), or `pose` ((joints, 4, 4) model-space matrices, e.g. Graph.pose()) when given. Morph "
          "weights follow the clip.")
      .def_property_readonly("clip_from_world",
          [](const PyRenderer& r) {
            MatrixArray out = new_matrix_array({});
            const glm::mat4 m4 = r.clip_from_world();
            std::copy(&m4[0][0], &m4[0][0] + 16, out.data());
            return out.view;
          },
          "float32 (4, 4): the camera's projection * view (world = model space here), column-vector convention.")
      .def_property_readonly("width", [](const PyRenderer& r) { return r.options().width_px; })
      .def_property_readonly("height", [](const PyRenderer& r) { return r.options().height_px; })
      .def_property_readonly("gl_renderer", [](const PyRenderer& r) { return r.info().renderer; }, "GL_RENDERER.")
      .def_property_readonly("gl_version", [](const PyRenderer& r) { return r.info().version; }, "GL_VERSION.")
      .def_property_readonly("warnings", &PyRenderer::warnings, "What the upload skipped or repaired.");
}

}  // namespace sinew::python
