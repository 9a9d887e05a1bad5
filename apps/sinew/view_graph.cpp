#include "view_graph.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli_util.hpp"
#include "graph_loading.hpp"
#include "graph_render.hpp"
#include "sinew/render/debug_draw.hpp"
#include "sinew/render/framing.hpp"
#include "terrain.hpp"
#include "view_graph_driver.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/trace.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/character.hpp"
#include "sinew/scene/input_component.hpp"
#include "sinew/scene/scene_component.hpp"
#include "sinew/scene/skeletal_mesh_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::cli {
namespace {

constexpr std::string_view kCommand = "view";

bool display_available() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 != nullptr && *x11 != '\0') || (wayland != nullptr && *wayland != '\0');
}

// A float parameter or trigger the InputMap may use only when the graph has it, so graphs
// without a `speed` or a `jump` still open (their keys then do nothing).
bool has_param(const graph::Definition& def, const std::string& name, graph::ParamType type) {
  const auto index = def.find_parameter(name);
  return index && def.parameters()[*index].type == type;
}

// What the run ended in, for scripts and tests: the state (nested machines after '/'), the
// speed, and the root machine's states as they were entered.
void print_summary(const GraphViewDriver& driver) {
  const scene::Character& robot = driver.robot();
  std::cout << "state: " << graph::state_path(robot.animation->instance()) << "\n";
  char speed[32];
  std::snprintf(speed, sizeof(speed), "%.3f", robot.input->speed_mps());
  std::cout << "speed: " << speed << "\n";
  std::cout << "states: " << driver.states_entered() << "\n";
  if (robot.animation->instance().binding().extracts_root_motion()) {
    const glm::vec3 at = robot.scene->transform().translation;
    char text[96];
    std::snprintf(text, sizeof(text), "actor: %.3f %.3f %.3f", static_cast<double>(at.x), static_cast<double>(at.y), static_cast<double>(at.z));
    std::cout << text << "\n";
  }
}

// No window: the same driver, ticked at 1/30 s steps with no keys but --keys, rendered headless
// with the camera following the actor. As many seconds as --frames would have run (1/60 s
// each), 8 s without it.
int render_headless(GraphViewDriver& driver, const render::ModelDesc& model, const graph::Binding& binding,
                    const std::string& out, int viewer_frames, const Terrain* terrain) {
  constexpr double kFps = 30.0;
  const int frames = viewer_frames > 0 ? std::max(1, (viewer_frames + 1) / 2) : static_cast<int>(8 * kFps);
  GraphRenderSpec spec;
  spec.fps = kFps;
  auto renderer = GraphFrameRenderer::open(model, binding, out, spec);
  if (!renderer) return fail(kCommand, "rendering to " + out + " failed too: " + renderer.error().message);
  (*renderer)->motion_matcher_lines(&driver.robot().animation->instance());
  if (terrain != nullptr) {
    const scene::TerrainGround* ground = terrain->ground.get();
    (*renderer)->terrain(terrain->model(), [ground](float x, float z) { return static_cast<float>(ground->sample(x, z).point.y); });
  }
  std::vector<Transform> local(model.skeleton->joint_count());
  glm::mat4 world_from_model(1.0f);
  render::ViewerFrame frame;
  frame.dt_s = 1.0 / kFps;
  for (int i = 0; i < frames; ++i) {
    driver.update(frame, local, world_from_model);
    if (auto error = (*renderer)->frame(local, world_from_model, driver.robot().animation->instance().curves())) return fail(kCommand, out + ": " + error->message);
  }
  if (auto error = (*renderer)->finish()) return fail(kCommand, error->message);
  print_summary(driver);
  std::cout << out << "\n";
  return 0;
}

}  // namespace

int run_graph_view(const GraphViewArgs& args, const render::ViewerOptions& options) {
  auto key_events = parse_keys(args.keys);
  if (!key_events) return fail(kCommand, key_events.error().message);
  if (!(args.travel_per_speed >= 0.0) || !std::isfinite(args.travel_per_speed)) {
    return fail(kCommand, "--travel-per-speed must be a number >= 0");
  }
  if (!(args.walk_speed_mps > 0.0 && args.walk_speed_mps <= args.run_speed_mps && std::isfinite(args.run_speed_mps))) {
    return fail(kCommand, "--walk-speed and --run-speed must be numbers with 0 < walk <= run");
  }
  auto loaded = load_bound_graph(args.graph);
  if (!loaded) return fail(kCommand, loaded.error().message);
  const Asset& asset = *loaded->asset;
  for (const std::string& warning : asset.warnings) std::cerr << "sinew view: warning: " << warning << "\n";

  scene::CharacterOptions character;
  // A graph that extracts root motion moves the actor by it; the speed-driven travel is for
  // in-place clips (turning with A/D stays with the input).
  character.input.travel_per_speed = loaded->binding->extracts_root_motion() ? 0.0 : args.travel_per_speed;
  character.input.walk_speed_mps = args.walk_speed_mps;
  character.input.run_speed_mps = args.run_speed_mps;
  const graph::Definition& def = *loaded->definition;
  if (!has_param(def, character.input.speed_parameter, graph::ParamType::kFloat)) character.input.speed_parameter.clear();
  if (!has_param(def, character.input.jump_trigger, graph::ParamType::kTrigger)) character.input.jump_trigger.clear();
  // A motion-matching graph's desired velocity (examples/motion-matching.json): WASD move.
  if (has_param(def, "velocity", graph::ParamType::kVec3)) character.input.velocity_parameter = "velocity";

  scene::CharacterAssets assets{&asset.skeleton, asset.clips, asset.skins, asset.meshes, asset.materials, asset.images, asset.motion_databases};
  // On the heap: the world's actors point back at it, and the viewer's callbacks at the driver.
  auto driver = std::make_unique<GraphViewDriver>();
  if (auto error = driver->spawn(assets, loaded->definition, character, std::move(key_events).value())) {
    return fail(kCommand, error->message);
  }

  std::optional<Terrain> terrain;
  if (!args.ground.empty()) {
    auto loaded_terrain = load_terrain(args.ground, def.meters_per_unit());
    if (!loaded_terrain) return fail(kCommand, "--ground: " + loaded_terrain.error().message);
    terrain = std::move(loaded_terrain).value();
    driver->set_ground(terrain->ground, {kGroundLegHalfLife_s, kGroundActorHalfLife_s});
  }

  render::ViewerScene scene;
  scene.title = std::filesystem::path(args.graph).filename().string();
  scene.model = {&asset.skeleton, asset.skins, asset.meshes, asset.materials, asset.images};
  scene.driver.label = "graph " + scene.title;
  GraphViewDriver* d = driver.get();
  scene.driver.update = [d](const render::ViewerFrame& frame, std::span<Transform> local, glm::mat4& world_from_model) {
    d->update(frame, local, world_from_model);
  };
  scene.driver.panel = [d] { d->panel(); };
  scene.driver.windows = [d] { d->windows(); };
  if (terrain) scene.environment = terrain->model();
  const render::Bounds character_bounds = render::animated_bounds(scene.model, nullptr);
  const bool on_terrain = terrain.has_value();
  scene.driver.lines = [d, character_bounds, on_terrain](render::DebugDraw& lines) {
    const graph::Instance& instance = d->robot().animation->instance();
    const glm::mat4 world_from_model = d->robot().mesh->world_from_model();
    // On a terrain the viewer draws no grid: one on its floor, seen to pass under the character.
    if (on_terrain) {
      render::add_following_grid(lines, character_bounds, glm::vec3(world_from_model[3]), 0.002f * character_bounds.size().y,
                                 kTerrainGridColor);
    }
    add_motion_matcher_lines(lines, instance, world_from_model, world_from_model[3].y);
  };
  scene.driver.right_inset_px = [d] { return d->debugger().window_width_px(); };
  scene.driver.morph_weights = [d](std::size_t mesh, std::span<float> out) {
    const graph::Instance& instance = d->robot().animation->instance();
    instance.binding().morph_weights(mesh, instance.curves(), out);
  };

  if (display_available() || args.fallback_out.empty()) {
    auto result = render::run_viewer(scene, options);
    if (result) {
      if (!args.debugger_json.empty()) {
        std::ofstream json(args.debugger_json);
        driver->debugger().write_json(json, driver->robot().animation->instance(), driver->robot().scene->transform());
        if (!json) return fail(kCommand, "--debugger-json " + args.debugger_json + ": cannot write the file");
      }
      print_summary(*driver);
      if (!options.screenshot.empty()) std::cout << options.screenshot.string() << "\n";
      return *result;
    }
    if (args.fallback_out.empty()) return fail(kCommand, result.error().message);
    std::cerr << "sinew view: " << result.error().message << "; rendering to " << args.fallback_out << " instead\n";
  } else {
    std::cerr << "sinew view: no display (DISPLAY and WAYLAND_DISPLAY unset); rendering to " << args.fallback_out
              << " instead\n";
  }
  return render_headless(*driver, scene.model, *loaded->binding, args.fallback_out, options.frames, terrain ? &*terrain : nullptr);
}

}  // namespace sinew::cli
