// Instance: creation (the one block), parameters, tool views.
#include "sinew/graph/instance.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <type_traits>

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
  joint_count_ = binding_->skeleton().joint_count();
  const std::size_t pose_slots = def.blends().size() + 2 * def.machines().size();
  std::size_t cursor_groups = 0;
  for (std::size_t i = 0; i < def.clips().size(); ++i) cursor_groups += SamplingCursors::group_count(binding_->clip(i));
  std::span<CursorGroup> cursor_storage;
  const auto carve = [&](BlockCarver& c) {
    params_ = c.take<double>(def.parameters().size());
    clips_ = c.take<ClipRuntime>(def.clips().size());
    machines_ = c.take<MachineRuntime>(def.machines().size());
    poses_ = c.take<Transform>(pose_slots * joint_count_);
    cursors_ = c.take<SamplingCursors>(def.clips().size());
    cursor_storage = c.take<CursorGroup>(cursor_groups);
  };
  BlockCarver measure(nullptr);
  carve(measure);
  block_ = std::make_unique<std::byte[]>(std::max<std::size_t>(measure.size(), 1));
  BlockCarver place(block_.get());
  carve(place);

  for (std::size_t i = 0; i < cursors_.size(); ++i) {
    cursors_[i] = SamplingCursors::bind(binding_->clip(i), cursor_storage);
    cursor_storage = cursor_storage.subspan(cursors_[i].groups.size());
  }
  reset();
}

void Instance::reset() {
  const auto params = definition().parameters();
  for (std::size_t i = 0; i < params.size(); ++i) params_[i] = params[i].default_value;
  enter(0);
}

void Instance::copy_state_from(const Instance& other) {
  assert(other.binding_ == binding_);
  std::copy(other.params_.begin(), other.params_.end(), params_.begin());
  std::copy(other.clips_.begin(), other.clips_.end(), clips_.begin());
  std::copy(other.machines_.begin(), other.machines_.end(), machines_.begin());
  std::copy(other.poses_.begin(), other.poses_.end(), poses_.begin());
}

void Instance::set_number(ParamIndex param, double value) {
  const ParamType type = definition().parameters()[param].type;
  assert(std::isfinite(value));
  switch (type) {
    case ParamType::kFloat: params_[param] = value; break;
    // Rounded, and clamped to the int range so that tools may convert it (trace.cpp).
    case ParamType::kInt: params_[param] = std::clamp(std::round(value), kMinInteger, kMaxIntegerExclusive - 1.0); break;
    case ParamType::kBool:
    case ParamType::kTrigger: params_[param] = value != 0.0 ? 1.0 : 0.0; break;
  }
}

void Instance::set_bool(ParamIndex param, bool value) { params_[param] = value ? 1.0 : 0.0; }

std::span<Transform> Instance::pose(std::size_t slot) {
  return poses_.subspan(slot * joint_count_, joint_count_);
}

float Instance::blend_weight(std::size_t blend_index) const {
  const BlendNode& blend = definition().blends()[blend_index];
  const double x = (params_[blend.parameter] - blend.min) / (blend.max - blend.min);
  return static_cast<float>(std::clamp(x, 0.0, 1.0));
}

float Instance::clip_weights(std::span<float> out) const {
  std::fill(out.begin(), out.end(), 0.0f);
  float frozen = 0.0f;
  add_clip_weights(0, 1.0f, out, frozen);
  return frozen;
}

void Instance::add_clip_weights(NodeIndex node, float weight, std::span<float> out, float& frozen) const {
  const Definition& def = definition();
  const Node& n = def.nodes()[node];
  switch (n.kind) {
    case NodeKind::kClip: out[n.index] += weight; return;
    case NodeKind::kBlend: {
      const BlendNode& blend = def.blends()[n.index];
      const float b = blend_weight(n.index);
      add_clip_weights(blend.from, weight * (1.0f - b), out, frozen);
      add_clip_weights(blend.to, weight * b, out, frozen);
      return;
    }
    case NodeKind::kMachine: {
      const MachineNode& machine = def.machines()[n.index];
      const MachineRuntime& rt = machines_[n.index];
      add_clip_weights(def.state(machine, rt.current).node, weight * rt.weight, out, frozen);
      if (rt.transition == kNoIndex) return;
      if (rt.snapshot_is_from_state) {
        add_clip_weights(def.state(machine, rt.from).node, weight * (1.0f - rt.weight), out, frozen);
      } else if (rt.from_snapshot) {
        frozen += weight * (1.0f - rt.weight);
      } else {
        add_clip_weights(def.state(machine, rt.play_source).node, weight * (1.0f - rt.weight), out, frozen);
      }
      return;
    }
  }
}

}  // namespace sinew::graph
