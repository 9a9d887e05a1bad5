// Rendering an animation graph's run headless, one frame per graph frame: `sinew graph run
// --render OUT`. render_offline (sinew/render/offline_render.hpp) plays a clip; a graph pose
// comes from Instance::evaluate, so this drives the same render pieces (HeadlessContext,
// Renderer, OffscreenTarget, FrameWriter, framing) with a pose per frame instead.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>

#include <glm/mat4x4.hpp>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/render/debug_draw.hpp"
#include "sinew/render/model_desc.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::cli {

struct GraphRenderSpec {
  int width_px = 640;
  int height_px = 360;
  double fps = 30.0;
  float yaw_deg = 30.0f;    // the camera's orbit about the character (render::frame_bounds)
  float pitch_deg = 15.0f;
  std::optional<float> distance;  // world units; none: framed on the graph's clips
};

// The grid's colour on a terrain's floor (lighter than the default, which is drawn on the dark clear colour).
inline constexpr glm::vec4 kTerrainGridColor{0.36f, 0.37f, 0.39f, 1.0f};

class GraphFrameRenderer {
 public:
  // Makes a headless context and opens `out` (.gif, .mp4, a folder of PNGs; format by
  // render::frame_format_for). The camera is framed once on every clip the graph plays, so the
  // character stays in view whatever state it is in.
  static Result<std::unique_ptr<GraphFrameRenderer>> open(const render::ModelDesc& model,
                                                          const graph::Binding& binding,
                                                          const std::filesystem::path& out,
                                                          const GraphRenderSpec& spec);
  ~GraphFrameRenderer();
  GraphFrameRenderer(const GraphFrameRenderer&) = delete;
  GraphFrameRenderer& operator=(const GraphFrameRenderer&) = delete;

  // Draws and writes one frame of the character in `local` (parent space, one per joint), placed
  // by `world_from_model`; the camera and the grid follow its translation. `curves` (the
  // instance's, Binding::curve_names()) give the meshes' morph weights; empty: their defaults.
  [[nodiscard]] std::optional<Error> frame(std::span<const Transform> local,
                                           const glm::mat4& world_from_model = glm::mat4(1.0f),
                                           std::span<const float> curves = {});
  // Joints whose world path is drawn on the ground from then on (foot trails), one colour each,
  // with a footprint cross where the joint was planted (within `planted_height` of the ground
  // and still since the frame before).
  void trail_joints(std::span<const JointIndex> joints, float planted_height);
  // Draws the trajectories of `instance`'s motion-matching nodes on the ground from then on
  // (add_motion_matcher_lines; nullptr: none). The instance must outlive the renderer's frames.
  void motion_matcher_lines(const graph::Instance* instance);
  // Draws `model` (a terrain: rigid meshes, world space) under the character from then on, and puts
  // the grid, the trails and the footprints on the ground `height_at(x, z)` gives (world units);
  // without it they lie at the character's lowest point.
  void terrain(const render::ModelDesc& model, std::function<float(float, float)> height_at);
  // Finishes the file (waits for ffmpeg); fails on GL errors seen while rendering.
  [[nodiscard]] std::optional<Error> finish();

 private:
  struct State;
  explicit GraphFrameRenderer(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// Lines on the ground (y = `ground_y`, world units) for every motion-matching node of `instance`:
// the desired trajectory 1 s ahead (green, the springs' prediction), the past 1 s (grey, the root
// history), and at each trajectory offset of the schema a 30 cm stroke along the facing asked there
// (yellow). `world_from_model` places the character's model space, whose origin is the node's
// placement (the pose's root is in place).
void add_motion_matcher_lines(render::DebugDraw& lines, const graph::Instance& instance, const glm::mat4& world_from_model,
                              float ground_y);

}  // namespace sinew::cli
