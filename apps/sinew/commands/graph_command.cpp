// sinew graph check GRAPH
// sinew graph run GRAPH --script SCRIPT --fps F --duration S [--trace] [--pose-times T1,...]
//                       [--render OUT]
// Runs an animation graph headless at a fixed frame rate. Frame k is at t = k / fps seconds
// (k = 0 .. floor(duration * fps)): script events with time <= t are applied, then the instance
// is updated by the frame step (0 for frame 0) and, with --trace, one JSON line is printed.
// --pose-times prints, after the trace, one JSON line in the `sinew pose` shape with the model
// pose at each requested time; a time between two frames is reached by a sub-step from the
// frame before it on a copy of the instance, so the run itself is not changed. Each sample's
// trace lists the events crossed since the previous requested time.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "foot_skate.hpp"
#include "graph_loading.hpp"
#ifdef SINEW_HAVE_RENDER
#include "graph_render.hpp"
#endif
#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/script.hpp"
#include "sinew/graph/trace.hpp"
#include "sinew/runtime/pose_ops.hpp"
#ifdef SINEW_HAVE_TERRAIN
#include "sinew/scene/ground_follower.hpp"
#include "terrain.hpp"
#endif

#include <glm/gtc/matrix_transform.hpp>

namespace sinew::cli {
namespace {

constexpr const char* kCommand = "graph run";
// Pose times this close to a frame time are taken at that frame.
constexpr double kFrameTimeTolerance_s = 1e-9;

struct GraphRunArgs {
  std::string graph;
  std::string script;
  double fps = 60.0;
  double duration_s = 0.0;
  bool trace = false;
  std::string pose_times;
  std::string render;
  std::string foot_skate;
  bool contacts = false;  // --foot-skate counts the frames of the output's contacts
  double skate_from_s = 0.0;  // --foot-skate-from: frames before this time are not measured
  std::string drive;  // a float parameter in m/s: the actor also moves forward at it (in-place clips)
  std::string camera;  // --render's camera: yaw,pitch[,distance]
  std::string ground;  // a ground file (docs/scene.md, "Terrain"): the actor and the feet stand on it
};

// sinew graph check GRAPH: validates and binds, then prints the expanded graph as one JSON line.
int check_graph(const std::string& graph_file) {
  auto loaded = load_bound_graph(graph_file);
  if (!loaded) return fail("graph check", loaded.error().message);
  const graph::Binding& binding = *loaded->binding;
  const graph::Definition& def = binding.definition();
  nlohmann::ordered_json doc;
  doc["graph"] = graph_file;
  doc["asset"] = def.asset();
  if (!def.clip_files().empty()) {  // as written: a path, or {"file", "retarget"}
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const graph::ClipFileDesc& f : def.clip_files()) {
      if (f.retarget.empty()) {
        files.push_back(f.path);
      } else {
        files.push_back({{"file", f.path}, {"retarget", f.retarget}});
      }
    }
    doc["clips_from"] = std::move(files);
  }
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (const graph::ParamDesc& p : def.parameters()) {
    nlohmann::ordered_json entry = {{"name", p.name}, {"type", graph::param_type_name(p.type)}};
    if (p.type == graph::ParamType::kFloat) entry["default"] = p.default_value;
    if (p.type == graph::ParamType::kInt) entry["default"] = static_cast<long long>(p.default_value);
    if (p.type == graph::ParamType::kBool || p.type == graph::ParamType::kTrigger) entry["default"] = p.default_value != 0.0;
    if (p.type == graph::ParamType::kVec3) entry["default"] = {p.default_vec3[0], p.default_vec3[1], p.default_vec3[2]};
    params.push_back(std::move(entry));
  }
  doc["parameters"] = std::move(params);
  nlohmann::ordered_json machines = nlohmann::ordered_json::array();
  for (const graph::MachineNode& m : def.machines()) {
    nlohmann::ordered_json states = nlohmann::ordered_json::array();
    for (std::uint32_t s = 0; s < m.state_count; ++s) states.push_back(def.state(m, s).name);
    machines.push_back({{"name", m.name}, {"initial", def.state(m, m.initial).name}, {"states", std::move(states)}});
  }
  doc["machines"] = std::move(machines);
  nlohmann::ordered_json clips = nlohmann::ordered_json::array();
  for (std::size_t c = 0; c < def.clips().size(); ++c) {
    nlohmann::ordered_json entry = {{"clip", def.clips()[c].clip},
                                    {"duration", static_cast<double>(binding.clip(c).duration_s())}};
    if (def.clips()[c].sync_group != graph::kNoIndex) entry["sync_group"] = def.sync_groups()[def.clips()[c].sync_group];
    const graph::BoundRootMotion& rm = binding.root_motion(c);
    if (rm.joint != kNoJoint) {
      entry["root_joint"] = binding.skeleton().names()[rm.joint];
      entry["cycle"] = {{"translation", {rm.cycle.x, rm.cycle.y, rm.cycle.z}}, {"yaw_deg", rm.cycle.yaw * 180.0 / 3.14159265358979323846}};
    }
    if (!binding.markers(c).empty()) {
      nlohmann::ordered_json markers = nlohmann::ordered_json::array();
      for (const graph::BoundMarker& m : binding.markers(c)) markers.push_back({{"name", m.name}, {"time", m.time_s}});
      entry["markers"] = std::move(markers);
    }
    clips.push_back(std::move(entry));
  }
  doc["clips"] = std::move(clips);
  // Blend spaces as bound: sample positions (derived ones resolved), the triangulation, the markers.
  nlohmann::ordered_json spaces = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < def.blend_spaces().size(); ++i) {
    const graph::BlendSpaceNode& space = def.blend_spaces()[i];
    const graph::BlendSpaceLayout& layout = binding.blend_space_layout(i);
    nlohmann::ordered_json entry = {{"name", space.name}, {"sync", space.sync}};
    nlohmann::ordered_json positions = nlohmann::ordered_json::array();
    for (const auto& p : layout.positions) {
      positions.push_back(space.axis_count == 1 ? nlohmann::ordered_json(p[0]) : nlohmann::ordered_json({p[0], p[1]}));
    }
    entry["positions"] = std::move(positions);
    if (space.axis_count == 2) entry["triangles"] = layout.triangles;
    if (!layout.marker_names.empty()) entry["markers"] = layout.marker_names;
    spaces.push_back(std::move(entry));
  }
  if (!spaces.empty()) doc["blend_spaces"] = std::move(spaces);
  // Bone masks as bound: each mask's pointer and its non-zero joint weights, in skeleton order.
  nlohmann::ordered_json masks = nlohmann::ordered_json::array();
  for (std::size_t m = 0; m < def.masks().size(); ++m) {
    nlohmann::ordered_json weights = nlohmann::ordered_json::object();
    const auto w = binding.mask_weights(m);
    for (std::size_t j = 0; j < w.size(); ++j) {
      if (w[j] > 0.0f) weights[binding.skeleton().names()[j]] = graph::shortest_double(w[j]);
    }
    masks.push_back({{"mask", def.masks()[m].json_path}, {"weights", std::move(weights)}});
  }
  if (!masks.empty()) doc["masks"] = std::move(masks);
  doc["nodes"] = def.nodes().size();
  doc["transitions"] = def.transitions().size();
  std::cout << dump_json(doc) << "\n";
  return 0;
}

// The pose-times part: model matrices at the requested times plus what the graph was doing.
class PoseSampler {
 public:
  PoseSampler(const Asset& asset, std::shared_ptr<const graph::Binding> binding, std::vector<double> times)
      : asset_(asset), reported_(reported_joints(asset, false)), scratch_(binding), requested_(std::move(times)),
        local_(asset.skeleton.joint_count()), model_(asset.skeleton.joint_count()),
        clip_weights_(binding->definition().clips().size()), samples_(requested_.size()) {
    for (std::size_t i = 0; i < requested_.size(); ++i) order_.push_back(i);
    std::stable_sort(order_.begin(), order_.end(),
                     [&](std::size_t a, std::size_t b) { return requested_[a] < requested_[b]; });
  }

  // Samples every requested time in (t_before, t_before + dt_s), given the instance as it was
  // at t_before (before this frame's events and update).
  void between(const graph::Instance& at_before, const graph::Script& script, std::size_t next_event,
               double t_before, double dt_s) {
    while (next_ < order_.size() && time(next_) < t_before + dt_s - kFrameTimeTolerance_s) {
      const double t = time(next_);
      scratch_.copy_state_from(at_before);
      graph::apply_script(script, next_event, t, scratch_);
      scratch_.update(std::max(0.0, t - t_before));
      // Events since the previous requested time: those kept so far, then the sub-step's own
      // (past the part of this frame's update an earlier sample of it already reported).
      for (const graph::FiredEvent& e : scratch_.events()) {
        if (e.offset_s > reported_offset_s_ + kFrameTimeTolerance_s) pending_.push_back(e);
      }
      add(order_[next_++], scratch_);
      reported_offset_s_ = t - t_before;
    }
  }

  // After each frame's update: keeps its events that no sub-stepped sample has reported.
  void after_update(const graph::Instance& instance) {
    for (const graph::FiredEvent& e : instance.events()) {
      if (e.offset_s > reported_offset_s_ + kFrameTimeTolerance_s) pending_.push_back(e);
    }
    reported_offset_s_ = -1.0;
  }

  // Samples every requested time that equals the frame time `t_s` (after the frame's update).
  void at_frame(double t_s, graph::Instance& instance) {
    while (next_ < order_.size() && time(next_) <= t_s + kFrameTimeTolerance_s) add(order_[next_++], instance);
  }

  nlohmann::json document(const std::string& graph_file, double duration_s) const {
    nlohmann::json doc;
    doc["joints"] = joints_json(asset_, reported_);
    doc["clip"] = {{"name", "graph:" + graph_file}, {"duration", duration_s}};
    doc["samples"] = samples_;
    return doc;
  }

 private:
  // The k-th requested time in increasing order.
  double time(std::size_t k) const { return requested_[order_[k]]; }

  // Fills sample `index` (in request order) from `instance`, which is at that sample's time.
  void add(std::size_t index, graph::Instance& instance) {
    const double t_s = requested_[index];
    instance.evaluate(local_);
    local_to_model(asset_.skeleton.parents(), local_, model_);
    nlohmann::json sample = {{"time", t_s}, {"model", model_json(model_, reported_)}};
    // Extra keys (allowed by the pose contract): what was blended, for independent checks.
    const float frozen = instance.clip_weights(clip_weights_);
    nlohmann::json clips = nlohmann::json::array();
    for (std::size_t i = 0; i < clip_weights_.size(); ++i) {
      if (clip_weights_[i] <= 0.0f) continue;
      clips.push_back({{"clip", asset_.clip_label(instance.binding().asset_clip_index(i))},
                       {"time", instance.clip(i).player.time_s()},
                       {"weight", graph::shortest_double(clip_weights_[i])}});
    }
    // The trace's events: every crossing since the previous requested time (since the start for
    // the first), however the frames and sub-steps split that span.
    nlohmann::ordered_json trace = graph::trace_json(t_s, instance);
    trace["events"] = graph::events_json(instance.definition(), pending_);
    pending_.clear();
    sample["graph"] = {{"trace", std::move(trace)},
                       {"clips", std::move(clips)},
                       {"frozen_weight", graph::shortest_double(frozen)}};
    samples_[index] = std::move(sample);
  }

  const Asset& asset_;
  ReportedJoints reported_;
  graph::Instance scratch_;
  std::vector<double> requested_;  // pose times as given, seconds
  std::vector<std::size_t> order_;  // indices into requested_, by increasing time
  std::size_t next_ = 0;            // into order_
  std::vector<Transform> local_;
  std::vector<glm::mat4> model_;
  std::vector<float> clip_weights_;
  std::vector<nlohmann::json> samples_;  // in request order
  std::vector<graph::FiredEvent> pending_;  // fired since the previous requested time
  double reported_offset_s_ = -1.0;  // the current frame's update is reported up to this offset
};

int run_graph(const GraphRunArgs& args) {
#ifndef SINEW_HAVE_RENDER
  if (!args.render.empty()) {
    return fail(kCommand, "--render needs the renderer, and this sinew was built without it "
                          "(configure with -DSINEW_BUILD_RENDER=ON)");
  }
#endif
  // Bounded so that no command line makes an unbounded loop or allocation (limits.hpp).
  const std::string max_duration = std::to_string(static_cast<long>(graph::kMaxRunDuration_s));
  if (!(args.fps > 0.0 && args.fps <= graph::kMaxRunFps)) {
    return fail(kCommand, "--fps must be a number > 0 and <= " + std::to_string(static_cast<long>(graph::kMaxRunFps)));
  }
  if (!(args.duration_s >= 0.0 && args.duration_s <= graph::kMaxRunDuration_s)) {
    return fail(kCommand, "--duration must be a number of seconds >= 0 and <= " + max_duration);
  }
  std::vector<double> pose_times;
  if (!args.pose_times.empty()) {
    auto parsed = parse_time_list("--pose-times", args.pose_times, graph::kMaxPoseTimes);
    if (!parsed) return fail(kCommand, parsed.error().message);
    pose_times = std::move(parsed).value();
    for (const double t : pose_times) {
      if (!(t >= 0.0)) return fail(kCommand, "--pose-times must be >= 0");
      if (!(t <= graph::kMaxRunDuration_s)) return fail(kCommand, "--pose-times must be <= " + max_duration);
    }
  }
  const double run_s = std::max(args.duration_s, pose_times.empty() ? 0.0 : *std::max_element(pose_times.begin(), pose_times.end()));
  // The run goes on to the first frame at or after the last pose time: a pose time between two
  // frames is sub-stepped from the frame before it when the frame after it runs.
  const double last_pose_frame =
      pose_times.empty() ? 0.0 : std::ceil(*std::max_element(pose_times.begin(), pose_times.end()) * args.fps - kFrameTimeTolerance_s);
  const double frames = std::max(std::floor(run_s * args.fps + kFrameTimeTolerance_s), last_pose_frame) + 1.0;
  if (frames > static_cast<double>(graph::kMaxRunFrames)) {
    return fail(kCommand, "the run would take " + std::to_string(static_cast<long long>(frames)) +
                              " frames, more than " + std::to_string(graph::kMaxRunFrames) +
                              " (--duration or the last --pose-times, times --fps, plus 1)");
  }

  auto loaded = load_bound_graph(args.graph);
  if (!loaded) return fail(kCommand, loaded.error().message);
  const Asset& asset = *loaded->asset;
  const auto& shared_binding = loaded->binding;
  const graph::Definition& definition = shared_binding->definition();

  graph::Script script;
  if (!args.script.empty()) {
    auto parsed = load_script(args.script, definition);
    if (!parsed) return fail(kCommand, parsed.error().message);
    script = std::move(parsed).value();
  }

  if (!args.camera.empty() && args.render.empty()) return fail(kCommand, "--camera needs --render");
#ifdef SINEW_HAVE_TERRAIN
  // --ground: the ground under the foot-placement legs and the actor's height (docs/scene.md, "Terrain").
  std::optional<Terrain> terrain;
  if (!args.ground.empty()) {
    auto loaded_terrain = load_terrain(args.ground, definition.meters_per_unit());
    if (!loaded_terrain) return fail(kCommand, "--ground: " + loaded_terrain.error().message);
    terrain = std::move(loaded_terrain).value();
  }
  scene::GroundFollower ground_follower(terrain ? shared_binding.get() : nullptr, {kGroundLegHalfLife_s, kGroundActorHalfLife_s});
  std::vector<glm::mat4> ground_model(asset.skeleton.joint_count());
  local_to_model(asset.skeleton.parents(), asset.skeleton.rest_local(), ground_model);
#else
  if (!args.ground.empty()) return fail(kCommand, "--ground needs a build with the scene and the renderer");
#endif

#ifdef SINEW_HAVE_RENDER
  // --render: one picture per frame of the run (up to --duration), the graph's pose each time.
  std::unique_ptr<GraphFrameRenderer> renderer;
  std::vector<Transform> render_local(asset.skeleton.joint_count());
  if (!args.render.empty()) {
    GraphRenderSpec spec;
    spec.fps = args.fps;
    auto camera = parse_camera(args.camera);
    if (!camera) return fail(kCommand, camera.error().message);
    spec.yaw_deg = camera->yaw_deg;
    spec.pitch_deg = camera->pitch_deg;
    spec.distance = camera->distance;
    auto opened = GraphFrameRenderer::open(
        {&asset.skeleton, asset.skins, asset.meshes, asset.materials, asset.images}, *shared_binding, args.render, spec);
    if (!opened) return fail(kCommand, "--render " + args.render + ": " + opened.error().message);
    renderer = std::move(opened).value();
#ifdef SINEW_HAVE_TERRAIN
    if (terrain) {
      const scene::TerrainGround* ground = terrain->ground.get();
      renderer->terrain(terrain->model(), [ground](float x, float z) { return static_cast<float>(ground->sample(x, z).point.y); });
    }
#endif
    if (!args.foot_skate.empty()) {
      // The feet measured are the feet drawn: trails and footprints on the ground.
      std::vector<JointIndex> feet;
      std::stringstream names(args.foot_skate);
      for (std::string name; std::getline(names, name, ',');) {
        if (const JointIndex j = asset.skeleton.find(name); j != kNoJoint) feet.push_back(j);
      }
      renderer->trail_joints(feet, static_cast<float>(FootSkateMeter::kPlantedHeight_m / definition.meters_per_unit()));
    }
  }
#endif

  std::optional<FootSkateMeter> skate;
  if (!args.foot_skate.empty()) {
    auto meter = FootSkateMeter::create(asset.skeleton, args.foot_skate, definition.meters_per_unit());
    if (!meter) return fail(kCommand, meter.error().message);
    skate = std::move(meter).value();
    if (args.contacts) {
      std::vector<std::string> foot_joints;
      for (const graph::ContactFootDesc& foot : definition.contacts().feet) foot_joints.push_back(foot.joint);
      if (auto error = skate->use_contacts(asset.skeleton, foot_joints)) return fail(kCommand, args.graph + ": " + error->message);
    }
  } else if (args.contacts) {
    return fail(kCommand, "--contacts needs --foot-skate JOINTS");
  }
  std::vector<Transform> skate_local(asset.skeleton.joint_count());
  std::vector<glm::mat4> skate_model(asset.skeleton.joint_count());

  std::optional<graph::ParamIndex> drive;
  if (!args.drive.empty()) {
    drive = definition.find_parameter(args.drive);
    if (!drive || definition.parameters()[*drive].type != graph::ParamType::kFloat) {
      return fail(kCommand, "--drive: the graph has no float parameter '" + args.drive + "'");
    }
  }

  graph::Instance instance(shared_binding);
#ifdef SINEW_HAVE_RENDER
  if (renderer) renderer->motion_matcher_lines(&instance);  // motion matchers' trajectories (none without)
#endif
  // Inertialized transitions take the source's velocity from the last evaluated output: like a
  // game, the run then evaluates every frame (docs/graph-format.md, "Inertialized transitions").
  // So do foot locks, which step once per evaluated update (docs/graph-format.md, "Foot locks").
  // With a ground, the feet's ground is sampled under the last evaluated pose (docs/scene.md).
  const bool evaluate_every_frame = definition.inertial_machine_count() > 0 || !shared_binding->curve_names().empty() ||
                                    !args.ground.empty();
  std::vector<Transform> frame_local(evaluate_every_frame ? asset.skeleton.joint_count() : 0);
  graph::ActorMotion actor;  // the character's placement, moved by root motion
  PoseSampler poses(asset, shared_binding, pose_times);
  const auto last_frame = static_cast<long>(frames) - 1;
  std::size_t next_event = 0;
  std::string last_state;
  nlohmann::ordered_json states = nlohmann::ordered_json::array();
  double t_before = 0.0;
  for (long frame = 0; frame <= last_frame; ++frame) {
    const double t = static_cast<double>(frame) / args.fps;
    const double dt_s = t - t_before;
    if (frame > 0) poses.between(instance, script, next_event, t_before, dt_s);
    next_event = graph::apply_script(script, next_event, t, instance);
    instance.update(dt_s);
    poses.after_update(instance);
    actor.apply(instance.root_motion());
    if (drive) {
      // The speed-driven fallback of in-place clips: forward (+Z) at the parameter's m/s.
      graph::RootMotion driven;
      driven.translation.z = static_cast<float>(instance.param(*drive) * dt_s / definition.meters_per_unit());
      actor.apply(driven);
    }
#ifdef SINEW_HAVE_TERRAIN
    // On a ground the actor stands on it: its height is the ground's under it, smoothed.
    if (terrain) actor.position.y = ground_follower.actor_height(*terrain->ground, actor.position.x, actor.position.z, dt_s);
    // The legs' ground under the last evaluated pose's ankles, placed where the actor is now
    // (foot placement reads its vec3 inputs when it evaluates).
    if (terrain && !ground_follower.legs().empty()) {
      const glm::dmat4 world_from_model = glm::translate(glm::dmat4(1.0), actor.position) *
                                          glm::rotate(glm::dmat4(1.0), actor.yaw_rad, glm::dvec3(0.0, 1.0, 0.0));
      ground_follower.write_legs(*terrain->ground, ground_model, world_from_model, dt_s, instance);
    }
#endif
    if (evaluate_every_frame) instance.evaluate(frame_local);
#ifdef SINEW_HAVE_TERRAIN
    if (terrain) local_to_model(asset.skeleton.parents(), frame_local, ground_model);
#endif
    poses.at_frame(t, instance);
    if (args.trace && t <= args.duration_s + kFrameTimeTolerance_s) {
      const nlohmann::ordered_json line = graph::trace_json(t, instance, &actor);
      if (auto at = first_non_finite(line)) {
        return fail(kCommand, args.graph + ": the trace at t = " + std::to_string(t) + " s has a number that is not finite (at " + *at + ")");
      }
      std::cout << dump_json(line) << "\n";
    }
    if (skate && t <= args.duration_s + kFrameTimeTolerance_s && t >= args.skate_from_s - kFrameTimeTolerance_s) {
      instance.evaluate(skate_local);
      local_to_model(asset.skeleton.parents(), skate_local, skate_model);
      skate->frame(t, skate_model, actor, instance.curves());
    }
#ifdef SINEW_HAVE_RENDER
    if (renderer && t <= args.duration_s + kFrameTimeTolerance_s) {
      instance.evaluate(render_local);
      // The actor's placement from root motion (identity when the graph extracts none).
      glm::mat4 world_from_model = glm::translate(glm::mat4(1.0f), glm::vec3(actor.position)) *
                                   glm::rotate(glm::mat4(1.0f), static_cast<float>(actor.yaw_rad), glm::vec3(0.0f, 1.0f, 0.0f));
      if (auto error = renderer->frame(render_local, world_from_model, instance.curves())) return fail(kCommand, args.render + ": " + error->message);
    }
#endif
    if (std::string state = graph::state_path(instance); state != last_state) {
      last_state = std::move(state);
      states.push_back({{"t", t}, {"state", last_state}});
    }
    t_before = t;
  }
#ifdef SINEW_HAVE_RENDER
  if (renderer) {
    if (auto error = renderer->finish()) return fail(kCommand, error->message);
    std::cerr << "sinew graph run: rendered " << args.render << "\n";
  }
#endif
  if (skate) std::cout << dump_json(nlohmann::ordered_json{{"foot_skate", skate->report()}}) << "\n";
  if (!pose_times.empty()) {
    const auto doc = poses.document(args.graph, args.duration_s);
    if (auto at = first_non_finite(doc)) {
      return fail(kCommand, args.graph + ": --pose-times: a pose has a number that is not finite (at " + *at + ")");
    }
    std::cout << dump_json(doc) << "\n";
  } else if (!args.trace && !skate) {
    nlohmann::ordered_json summary;
    summary["frames"] = last_frame + 1;
    summary["states"] = std::move(states);
    if (shared_binding->extracts_root_motion()) summary["actor"] = graph::actor_json(actor);
    if (!args.render.empty()) summary["render"] = args.render;
    std::cout << dump_json(summary) << "\n";
  }
  return 0;
}

}  // namespace

void register_graph(CLI::App& app, int& exit_code) {
  CLI::App* graph_cmd = app.add_subcommand("graph", "Animation graphs: check one, run one headless");
  graph_cmd->require_subcommand(1);
  auto check_file = std::make_shared<std::string>();
  CLI::App* check = graph_cmd->add_subcommand("check", "Validate a graph against its asset and print its structure");
  check->add_option("GRAPH", *check_file, "Graph file (.json)")->required();
  check->callback([check_file, &exit_code] { exit_code = check_graph(*check_file); });
  auto args = std::make_shared<GraphRunArgs>();
  CLI::App* run = graph_cmd->add_subcommand("run", "Run a graph at a fixed frame rate with a parameter script");
  run->add_option("GRAPH", args->graph, "Graph file (.json, docs/graph-format.md)")->required();
  run->add_option("--script", args->script, "Parameter script: {\"events\":[{\"t\":1,\"set\":{...}},{\"t\":2,\"fire\":\"x\"}]}");
  run->add_option("--fps", args->fps, "Frames per second of the run (default 60)");
  run->add_option("--duration", args->duration_s, "Seconds to run")->required();
  run->add_flag("--trace", args->trace, "Print one JSON line per frame (state, status, transition, params)");
  run->add_option("--pose-times", args->pose_times, "Comma-separated seconds: print the model pose at each");
  run->add_option("--render", args->render, "Write the run (frames up to --duration, 640x360) to a GIF, MP4 or PNG folder (needs the renderer)");
  run->add_option("--foot-skate", args->foot_skate,
                  "Comma-separated foot joints: print their sliding while planted (cm/s, docs/graph-format.md)");
  run->add_option("--foot-skate-from", args->skate_from_s,
                  "With --foot-skate: measure from this time on (s; e.g. past a start transition)")
      ->check(CLI::Range(0.0, 1e9));
  run->add_flag("--contacts", args->contacts,
                "With --foot-skate: also measure over the frames where the output's contact curve is on (mean and "
                "max speed, drift per plant, pop; docs/graph-format.md)");
  run->add_option("--drive", args->drive,
                  "A float parameter in m/s: the actor also moves forward at it each frame (the speed-driven "
                  "movement of in-place clips, to compare with root motion)");
  run->add_option("--camera", args->camera, "With --render: the camera's yaw,pitch[,distance] (degrees, degrees, world units; default 30,15)");
  run->add_option("--ground", args->ground,
                  "A ground file (steps and ramps in metres, docs/scene.md \"Terrain\"): foot placement legs with a "
                  "vec3 ground_point stand on it, the actor's height follows it, --render draws it");
  run->callback([args, &exit_code] { exit_code = run_graph(*args); });
}

}  // namespace sinew::cli
