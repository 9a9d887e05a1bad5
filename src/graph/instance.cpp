// Instance: creation (the one block), parameters, tool views.
#include "sinew/graph/instance.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

#include "nodes/kind_table.hpp"
#include "nodes/node_ops.hpp"
#include "sinew/graph/limits.hpp"
#include "sync_groups.hpp"

namespace sinew::graph {
namespace {

// Lays typed arrays out in one block: a first pass measures, a second carves.
class BlockCarver {
 public:
  explicit BlockCarver(std::byte* base) : base_(base) {}

  template <typename T>
  std::span<T> take(std::size_t count) {
    static_assert(std::is_trivially_destructible_v<T>, "the block is freed without destructors");
    static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
    offset_ = (offset_ + alignof(T) - 1) / alignof(T) * alignof(T);
    T* first = nullptr;
    if (base_ != nullptr) {
      first = reinterpret_cast<T*>(base_ + offset_);
      std::uninitialized_default_construct_n(first, count);
    }
    offset_ += sizeof(T) * count;
    return {first, base_ != nullptr ? count : 0};
  }
  std::size_t size() const { return offset_; }

 private:
  std::byte* base_;
  std::size_t offset_ = 0;
};

}  // namespace

const char* status_name(MachineStatus status) {
  switch (status) {
    case MachineStatus::kNormal: return "normal";
    case MachineStatus::kTransitioning: return "transitioning";
    case MachineStatus::kFinished: return "finished";
  }
  return "normal";
}

Instance::Instance(std::shared_ptr<const Binding> binding) : binding_(std::move(binding)) {
  const Definition& def = definition();
  detail::InstanceState& st = state_;
  st.binding = binding_.get();
  st.def = &def;
  st.joint_count = binding_->skeleton().joint_count();
  st.curve_count = binding_->curve_names().size();
  const std::size_t scratch_depth = def.nodes().empty() ? 0 : detail::scratch_need(def, 0);
  std::size_t cursor_groups = 0;
  for (std::size_t i = 0; i < def.clips().size(); ++i) cursor_groups += SamplingCursors::group_count(binding_->clip(i));
  std::span<CursorGroup> cursor_storage;
  const auto grouped_clips = static_cast<std::size_t>(std::count_if(
      def.clips().begin(), def.clips().end(), [](const ClipNode& clip) { return clip.sync_group != kNoIndex; }));
  // Per-node kind state (KindRow::state_bytes): each node's bytes at a max_align_t boundary.
  constexpr std::size_t kStateAlign = alignof(std::max_align_t);
  std::size_t node_state_bytes = 0;
  for (std::size_t n = 0; n < def.nodes().size(); ++n) {
    const auto bytes = detail::kind_row(def.nodes()[n].kind).state_bytes;
    if (bytes == nullptr) continue;
    node_state_bytes = (node_state_bytes + kStateAlign - 1) / kStateAlign * kStateAlign + bytes(*binding_, def.nodes()[n].index);
  }
  const bool has_node_states = node_state_bytes != 0;
  std::span<std::max_align_t> node_state_storage;
  const auto carve = [&](BlockCarver& c) {
    st.params = c.take<double>(def.parameters().size());
    st.vec3s = c.take<glm::dvec3>(def.vec3_count());
    st.model = c.take<glm::mat4>(def.has_ik() ? st.joint_count : 0);
    st.clips = c.take<ClipRuntime>(def.clips().size());
    st.machines = c.take<MachineRuntime>(def.machines().size());
    st.blend_spaces = c.take<BlendSpaceRuntime>(def.blend_spaces().size());
    st.sample_weights = c.take<float>(def.blend_space_samples().size());
    st.snapshots = c.take<Transform>(def.machines().size() * st.joint_count);
    st.last_outputs = c.take<Transform>(def.inertial_machine_count() * st.joint_count);
    st.inertial = c.take<InertialJoint>(def.inertial_machine_count() * st.joint_count);
    st.scratch = c.take<Transform>(scratch_depth * st.joint_count);
    st.cursors = c.take<SamplingCursors>(def.clips().size());
    cursor_storage = c.take<CursorGroup>(cursor_groups);
    const bool pose_ops = !def.layers().empty() || !def.additives().empty();
    st.rotation_scratch = c.take<glm::quat>(pose_ops ? 2 * st.joint_count : 0);
    st.fired = c.take<FiredEvent>(event_capacity(*binding_));
    st.sync_groups = c.take<SyncGroupRuntime>(def.sync_groups().size());
    st.sync_members = c.take<detail::SyncMember>(grouped_clips);
    st.node_state_offsets = c.take<std::uint32_t>(has_node_states ? def.nodes().size() : 0);
    node_state_storage = c.take<std::max_align_t>((node_state_bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t));
    const std::size_t nc = st.curve_count;
    st.curves = c.take<float>(nc);
    st.scratch_curves = c.take<float>(scratch_depth * nc);
    st.snapshot_curves_all = c.take<float>(def.machines().size() * nc);
    st.last_output_curves = c.take<float>(def.inertial_machine_count() * nc);
    st.inertial_curves = c.take<InertialChannel>(def.inertial_machine_count() * nc);
  };
  BlockCarver measure(nullptr);
  carve(measure);
  block_bytes_ = std::max<std::size_t>(measure.size(), 1);
  block_ = std::make_unique<std::byte[]>(block_bytes_);
  BlockCarver place(block_.get());
  carve(place);

  st.node_states = std::as_writable_bytes(node_state_storage);
  if (has_node_states) {
    std::size_t offset = 0;
    for (std::size_t n = 0; n < def.nodes().size(); ++n) {
      const auto bytes = detail::kind_row(def.nodes()[n].kind).state_bytes;
      st.node_state_offsets[n] = kNoIndex;
      if (bytes == nullptr) continue;
      offset = (offset + kStateAlign - 1) / kStateAlign * kStateAlign;
      st.node_state_offsets[n] = static_cast<std::uint32_t>(offset);
      offset += bytes(*binding_, def.nodes()[n].index);
    }
  }
  for (std::size_t i = 0; i < st.cursors.size(); ++i) {
    st.cursors[i] = SamplingCursors::bind(binding_->clip(i), cursor_storage);
    cursor_storage = cursor_storage.subspan(st.cursors[i].groups.size());
  }
  reset();
}

std::size_t Instance::event_capacity(const Binding& binding) {
  const std::size_t bound = binding.bound_event_count();
  if (bound == 0) return 0;
  return std::min(kMaxFiredEvents, std::max<std::size_t>(16, 4 * bound));
}

void Instance::reset() {
  const auto params = definition().parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    state_.params[i] = params[i].default_value;
    if (params[i].type == ParamType::kVec3) {
      const auto& v = params[i].default_vec3;
      state_.vec3s[definition().vec3_slot(static_cast<ParamIndex>(i))] = glm::dvec3(v[0], v[1], v[2]);
    }
  }
  state_.root_motion = {};
  state_.fired_count = 0;
  state_.dropped_events = 0;
  state_.update_count = 0;
  std::fill(state_.sync_groups.begin(), state_.sync_groups.end(), SyncGroupRuntime{});
  std::fill(state_.node_states.begin(), state_.node_states.end(), std::byte{0});
  std::copy(binding_->curve_defaults().begin(), binding_->curve_defaults().end(), state_.curves.begin());
  detail::enter_node(state_, 0);
}

void Instance::update(double dt_s) {
  state_.root_motion = {};
  state_.fired_count = 0;
  state_.dropped_events = 0;
  detail::UpdateContext ctx;
  ctx.dt_s = dt_s > 0.0 ? std::min(dt_s, kMaxUpdateStep_s) : 0.0;  // NaN: 0 (limits.hpp)
  ctx.weight = 1.0f;
  ctx.root_motion = &state_.root_motion;
  ++state_.update_count;
  state_.sync_member_count = 0;
  detail::update_node(state_, 0, ctx);
  detail::advance_sync_groups(state_, ctx.dt_s);
}

void Instance::evaluate(std::span<Transform> out_local) { detail::evaluate_node(state_, 0, out_local, state_.curves); }

void Instance::curves_now(std::span<float> out) const {
  // Evaluating changes what some nodes keep (inertial slots, foot locks): a copy evaluates.
  Instance copy(binding_);
  copy.copy_state_from(*this);
  std::vector<Transform> pose(state_.joint_count);
  copy.evaluate(pose);
  std::copy_n(copy.curves().begin(), std::min(out.size(), copy.curves().size()), out.begin());
}

std::span<const std::byte> Instance::node_state(NodeIndex node) const {
  if (state_.node_state_offsets.empty() || state_.node_state_offsets[node] == kNoIndex) return {};
  const Node& n = definition().nodes()[node];
  return std::span<const std::byte>(state_.node_states).subspan(state_.node_state_offsets[node],
                                                                  detail::kind_row(n.kind).state_bytes(*binding_, n.index));
}

void Instance::copy_state_from(const Instance& other) {
  assert(other.binding_ == binding_);
  const detail::InstanceState& o = other.state_;
  std::copy(o.params.begin(), o.params.end(), state_.params.begin());
  std::copy(o.vec3s.begin(), o.vec3s.end(), state_.vec3s.begin());
  std::copy(o.clips.begin(), o.clips.end(), state_.clips.begin());
  std::copy(o.machines.begin(), o.machines.end(), state_.machines.begin());
  std::copy(o.blend_spaces.begin(), o.blend_spaces.end(), state_.blend_spaces.begin());
  std::copy(o.sample_weights.begin(), o.sample_weights.end(), state_.sample_weights.begin());
  std::copy(o.snapshots.begin(), o.snapshots.end(), state_.snapshots.begin());
  std::copy(o.last_outputs.begin(), o.last_outputs.end(), state_.last_outputs.begin());
  std::copy(o.inertial.begin(), o.inertial.end(), state_.inertial.begin());
  std::copy(o.sync_groups.begin(), o.sync_groups.end(), state_.sync_groups.begin());
  std::copy(o.node_states.begin(), o.node_states.end(), state_.node_states.begin());
  std::copy(o.curves.begin(), o.curves.end(), state_.curves.begin());
  std::copy(o.snapshot_curves_all.begin(), o.snapshot_curves_all.end(), state_.snapshot_curves_all.begin());
  std::copy(o.last_output_curves.begin(), o.last_output_curves.end(), state_.last_output_curves.begin());
  std::copy(o.inertial_curves.begin(), o.inertial_curves.end(), state_.inertial_curves.begin());
  state_.update_count = o.update_count;
  state_.root_motion = o.root_motion;
  std::copy_n(o.fired.begin(), o.fired_count, state_.fired.begin());
  state_.fired_count = o.fired_count;
  state_.dropped_events = o.dropped_events;
}

void Instance::set_number(ParamIndex param, double value) {
  const ParamType type = definition().parameters()[param].type;
  assert(std::isfinite(value));
  switch (type) {
    case ParamType::kFloat: state_.params[param] = value; break;
    // Rounded, and clamped to the int range so that tools may convert it (trace.cpp).
    case ParamType::kInt: state_.params[param] = std::clamp(std::round(value), kMinInteger, kMaxIntegerExclusive - 1.0); break;
    case ParamType::kBool:
    case ParamType::kTrigger: state_.params[param] = value != 0.0 ? 1.0 : 0.0; break;
    case ParamType::kVec3: assert(false && "set_number on a vec3 parameter: use set_vec3"); break;
  }
}

void Instance::set_vec3(ParamIndex param, const glm::dvec3& value) {
  assert(definition().parameters()[param].type == ParamType::kVec3);
  assert(std::isfinite(value.x) && std::isfinite(value.y) && std::isfinite(value.z));
  state_.vec3s[definition().vec3_slot(param)] = value;
}

const glm::dvec3& Instance::vec3(ParamIndex param) const {
  assert(definition().parameters()[param].type == ParamType::kVec3);
  return state_.vec3s[definition().vec3_slot(param)];
}

void Instance::set_bool(ParamIndex param, bool value) { state_.params[param] = value ? 1.0 : 0.0; }

float Instance::blend_weight(std::size_t blend_index) const {
  return detail::blend_node_weight(state_, static_cast<std::uint32_t>(blend_index));
}

float Instance::layer_weight(std::size_t entry_index) const {
  return detail::layer_entry_weight(state_, static_cast<std::uint32_t>(entry_index));
}

float Instance::additive_weight(std::size_t additive_index) const {
  return detail::additive_node_weight(state_, static_cast<std::uint32_t>(additive_index));
}

std::span<const float> Instance::blend_space_weights(std::size_t space_index) const {
  const BlendSpaceNode& space = definition().blend_spaces()[space_index];
  return std::span<const float>(state_.sample_weights).subspan(space.first_sample, space.sample_count);
}

float Instance::clip_weights(std::span<float> out) const {
  std::fill(out.begin(), out.end(), 0.0f);
  float frozen = 0.0f;
  detail::add_clip_weights(state_, 0, 1.0f, out, frozen);
  return frozen;
}

void Instance::enter_state(std::size_t machine_index, std::uint32_t state) {
  const MachineNode& machine = state_.def->machines()[machine_index];
  assert(state < machine.state_count);
  state_.machines[machine_index] = MachineRuntime{};
  state_.machines[machine_index].current = state;
  detail::enter_node(state_, state_.def->state(machine, state).node);
}

}  // namespace sinew::graph
