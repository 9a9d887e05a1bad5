#include "graph_render.hpp"

#include <vector>

#include <algorithm>
#include <functional>
#include <optional>
#include <cmath>
#include <string>
#include <utility>

#include "sinew/graph/nodes/motion_matchers.hpp"
#include "sinew/render/camera.hpp"
#include "sinew/render/context.hpp"
#include "sinew/render/debug_draw.hpp"
#include "sinew/render/frame_writer.hpp"
#include "sinew/render/framing.hpp"
#include "sinew/render/gl_debug.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "sinew/render/pose_evaluator.hpp"
#include "sinew/render/renderer.hpp"

namespace sinew::cli {
namespace {

render::OrbitCamera framed_camera(const render::Bounds& bounds, float aspect, const GraphRenderSpec& spec) {
  render::OrbitCamera camera = render::frame_bounds(bounds, aspect, spec.yaw_deg, spec.pitch_deg, 1.0f);
  if (spec.distance) camera.distance = *spec.distance;
  return camera;
}

}  // namespace

// Members in construction order: the context first, so it is destroyed last (the GL objects of
// the others are deleted on it).
struct GraphFrameRenderer::State {
  render::HeadlessContext context;
  render::Renderer renderer;
  render::OffscreenTarget target;
  render::RenderModel model;
  render::FrameWriter writer;
  render::ModelDesc desc;
  render::PoseEvaluator pose;
  render::OrbitCamera camera;
  render::Bounds bounds;  // model space, every clip of the graph
  render::DebugDraw debug;
  GraphRenderSpec spec;
  std::filesystem::path out;
  std::size_t errors_before = 0;
  std::vector<JointIndex> trail_joints;
  std::vector<std::vector<glm::vec3>> trails;      // per trail joint: world positions per frame
  std::vector<std::vector<glm::vec3>> footprints;  // per trail joint: planted positions
  float planted_height = 0.0f;
  const graph::Binding* binding = nullptr;  // maps the graph's curves to the meshes' morph weights
  std::vector<float> morph_weights;         // scratch, one mesh at a time
  const graph::Instance* motion_matchers = nullptr;  // its trajectories drawn on the ground
  std::optional<render::RenderModel> terrain;          // drawn in world space, when set
  std::function<float(float, float)> ground_height;   // the ground under (x, z), when set
  std::vector<glm::mat4> terrain_pose{glm::mat4(1.0f)};
};

void GraphFrameRenderer::terrain(const render::ModelDesc& model, std::function<float(float, float)> height_at) {
  state_->terrain = state_->renderer.upload(model);
  state_->ground_height = std::move(height_at);
}

void GraphFrameRenderer::motion_matcher_lines(const graph::Instance* instance) { state_->motion_matchers = instance; }

void GraphFrameRenderer::trail_joints(std::span<const JointIndex> joints, float planted_height) {
  state_->trail_joints.assign(joints.begin(), joints.end());
  state_->trails.assign(joints.size(), {});
  state_->footprints.assign(joints.size(), {});
  state_->planted_height = planted_height;
}

GraphFrameRenderer::GraphFrameRenderer(std::unique_ptr<State> state) : state_(std::move(state)) {}
GraphFrameRenderer::~GraphFrameRenderer() = default;

Result<std::unique_ptr<GraphFrameRenderer>> GraphFrameRenderer::open(const render::ModelDesc& model,
                                                                     const graph::Binding& binding,
                                                                     const std::filesystem::path& out,
                                                                     const GraphRenderSpec& spec) {
  if (model.skeleton == nullptr) return Error{"rendering needs a skeleton"};
  if (spec.width_px <= 0 || spec.height_px <= 0 || !(spec.fps > 0.0)) return Error{"rendering needs a size and fps > 0"};
  const render::FrameFormat format = render::frame_format_for(out);
  if (format == render::FrameFormat::kPng) {
    return Error{out.string() + ": a graph run is many frames: write a .gif, .mp4 or a folder, not a .png"};
  }
  auto context = render::HeadlessContext::create();
  if (!context) return context.error();
  const std::size_t errors_before = render::gl_error_count();
  auto renderer = render::Renderer::create();
  if (!renderer) return renderer.error();
  auto target = render::OffscreenTarget::create(spec.width_px, spec.height_px);
  if (!target) return target.error();
  render::RenderModel render_model = renderer->upload(model);
  auto writer = render::FrameWriter::open(out, format, spec.width_px, spec.height_px, spec.fps);
  if (!writer) return writer.error();

  render::Bounds bounds;
  // Clips whose root motion moves the actor are framed at rest: their travel is the actor's,
  // which the camera follows.
  if (!binding.extracts_root_motion()) {
    for (std::size_t c = 0; c < binding.definition().clips().size(); ++c) {
      bounds.extend(render::animated_bounds(model, &binding.clip(c)));
    }
  }
  if (bounds.empty()) bounds = render::animated_bounds(model, nullptr);
  const float aspect = static_cast<float>(spec.width_px) / static_cast<float>(spec.height_px);
  auto state = std::unique_ptr<State>(new State{std::move(context).value(), std::move(renderer).value(),
                                                std::move(target).value(), std::move(render_model),
                                                std::move(writer).value(), model,
                                                render::PoseEvaluator(*model.skeleton),
                                                framed_camera(bounds, aspect, spec), bounds, {}, spec, out,
                                                errors_before, {}, {}, {}, 0.0f, &binding, {}, nullptr, std::nullopt, {}, {glm::mat4(1.0f)}});
  return std::unique_ptr<GraphFrameRenderer>(new GraphFrameRenderer(std::move(state)));
}

std::optional<Error> GraphFrameRenderer::frame(std::span<const Transform> local, const glm::mat4& world_from_model,
                                               std::span<const float> curves) {
  State& s = *state_;
  s.pose.set_local(local);
  if (!curves.empty()) {
    // The graph's morph weights (docs/graph-format.md, "Curves"): each target's curve.
    for (std::size_t m = 0; m < s.desc.meshes.size(); ++m) {
      if (s.desc.meshes[m].morph_targets.empty()) continue;
      s.morph_weights.resize(s.desc.meshes[m].morph_targets.size());
      s.binding->morph_weights(m, curves, s.morph_weights);
      s.model.set_morph_weights(m, s.morph_weights);
    }
  }
  const float aspect = static_cast<float>(s.spec.width_px) / static_cast<float>(s.spec.height_px);
  render::OrbitCamera camera = s.camera;
  camera.target_world += glm::vec3(world_from_model[3]);
  s.target.bind();
  s.renderer.begin_frame(s.spec.width_px, s.spec.height_px, camera.clip_from_world(aspect));
  s.debug.clear();
  // On a terrain the grid lies on its floor (y = 0 in the ground files' frame), a little above it
  // to be seen, and the patches hide it where they rise.
  if (s.ground_height) {
    render::add_following_grid(s.debug, s.bounds, glm::vec3(world_from_model[3]), 0.002f * s.bounds.size().y, kTerrainGridColor);
  } else {
    render::add_following_grid(s.debug, s.bounds, glm::vec3(world_from_model[3]));
  }
  // Foot trails on the ground: the path of each joint, and a cross where it stood still.
  const glm::vec4 colors[] = {{0.9f, 0.25f, 0.2f, 1.0f}, {0.2f, 0.5f, 0.95f, 1.0f}};
  const float ground = s.bounds.empty() ? 0.0f : s.bounds.min.y + world_from_model[3].y;
  // Lines on the ground a little above it, so that they are not lost in the terrain's faces.
  const float lift = 0.004f * (s.bounds.empty() ? 1.0f : s.bounds.size().y);
  auto on_ground = [&](const glm::vec3& p) {
    return glm::vec3(p.x, s.ground_height ? s.ground_height(p.x, p.z) + lift : ground, p.z);
  };
  const float cross = s.bounds.empty() ? 0.0f : 0.06f * s.bounds.size().y;
  for (std::size_t k = 0; k < s.trail_joints.size(); ++k) {
    const glm::vec3 at(world_from_model * s.pose.model_from_joint()[s.trail_joints[k]][3]);
    auto& trail = s.trails[k];
    const bool still = !trail.empty() && glm::length(glm::vec2(at.x - trail.back().x, at.z - trail.back().z)) < 0.25f * cross;
    if (still && at.y - on_ground(at).y + (s.ground_height ? lift : 0.0f) <= s.planted_height &&
        (s.footprints[k].empty() || glm::length(s.footprints[k].back() - at) > cross)) {
      s.footprints[k].push_back(at);
    }
    trail.push_back(at);
    const glm::vec4 color = colors[k % 2];
    const glm::vec4 faint(color.x, color.y, color.z, 0.5f);
    for (std::size_t i = 1; i < trail.size(); ++i) {
      s.debug.line(on_ground(trail[i - 1]), on_ground(trail[i]), faint);
    }
    for (const glm::vec3& f : s.footprints[k]) {
      const glm::vec3 g = on_ground(f);
      s.debug.line({g.x - cross, g.y, g.z}, {g.x + cross, g.y, g.z}, color);
      s.debug.line({g.x, g.y, g.z - cross}, {g.x, g.y, g.z + cross}, color);
    }
  }
  if (s.motion_matchers != nullptr) add_motion_matcher_lines(s.debug, *s.motion_matchers, world_from_model, ground);
  if (s.terrain) s.renderer.draw_model(*s.terrain, s.terrain_pose, glm::mat4(1.0f));
  s.renderer.draw_debug(s.debug, false, 1.5f);
  s.renderer.draw_model(s.model, s.pose.model_from_joint(), world_from_model);
  if (!render::has_vertices(s.desc)) {
    s.debug.clear();
    render::add_skeleton(s.debug, *s.desc.skeleton, s.pose.model_from_joint(), world_from_model);
    s.renderer.draw_debug(s.debug, true, std::max(2.0f, static_cast<float>(s.spec.height_px) / 300.0f),
                          std::max(6.0f, static_cast<float>(s.spec.height_px) / 100.0f));
  }
  return s.writer.write(s.target.read_pixels());
}

std::optional<Error> GraphFrameRenderer::finish() {
  State& s = *state_;
  if (auto error = s.writer.finish()) return error;
  render::check_gl_errors("rendering the graph");
  if (render::gl_error_count() > s.errors_before) {
    return Error{std::to_string(render::gl_error_count() - s.errors_before) + " GL errors while rendering to " +
                 s.out.string()};
  }
  return std::nullopt;
}

namespace {
graph::MotionMatcherView view_of(const graph::Instance& instance, std::size_t i) {
  const auto nodes = graph::motion_matchers_nodes(instance.definition());
  const auto bound = graph::motion_matchers_bound(instance.binding());
  return graph::motion_matcher_view(bound[i], instance.node_state(nodes[i].node));
}
}  // namespace

void add_motion_matcher_lines(render::DebugDraw& lines, const graph::Instance& instance, const glm::mat4& world_from_model,
                              float ground_y) {
  const std::size_t count = graph::motion_matchers_nodes(instance.definition()).size();
  for (std::size_t i = 0; i < count; ++i) {
    const graph::MotionMatcherView v = view_of(instance, i);
    if (v.rig == nullptr) continue;
    const MotionMatcherStatus& st = v.rig->status(v.state);
    // Node frame -> model space (the placement is the model's origin) -> world.
    const glm::mat4 world_from_node = world_from_model * glm::inverse(ground_placement_matrix(st.placement));
    const auto at = [&](const GroundPlacement& p) {
      const glm::vec4 w = world_from_node * glm::vec4(p.position.x, 0.0f, p.position.y, 1.0f);
      return glm::vec3(w.x, ground_y, w.z);
    };
    constexpr int kSteps = 20;
    const glm::vec4 ahead(0.15f, 0.85f, 0.25f, 1.0f), past(0.6f, 0.6f, 0.6f, 1.0f), facing(0.95f, 0.8f, 0.1f, 1.0f);
    for (int k = 0; k < kSteps; ++k) {
      const float a = static_cast<float>(k) / kSteps, b = static_cast<float>(k + 1) / kSteps;
      lines.line(at(v.rig->trajectory_at(v.state, a > 0.0f ? a : 1e-6f)), at(v.rig->trajectory_at(v.state, b)), ahead);
      lines.line(at(v.rig->trajectory_at(v.state, -a)), at(v.rig->trajectory_at(v.state, -b)), past);
    }
    // At each trajectory offset of the schema: the facing asked there, as a short stroke.
    const auto stroke = static_cast<float>(0.3 / instance.definition().meters_per_unit());  // 30 cm
    for (const MotionChannel& ch : v.rig->database().channels()) {
      if (ch.kind != MotionChannelKind::kTrajectoryDirection) continue;
      for (const float o : ch.offsets_s) {
        const GroundPlacement p = v.rig->trajectory_at(v.state, o);
        GroundPlacement tip = p;
        tip.position += stroke * glm::vec2(std::sin(p.facing_rad), std::cos(p.facing_rad));
        lines.line(at(p), at(tip), facing);
      }
    }
  }
}

}  // namespace sinew::cli
