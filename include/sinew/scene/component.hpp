// Component: a piece of an Actor that the World ticks in fixed phases. The built-in kinds are
// SceneComponent, InputComponent, AnimationComponent and SkeletalMeshComponent; hosts and tests may
// derive their own.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sinew::scene {

class Actor;

// The phases of one World::tick, in the order they run. Every actor's components run phase N
// before any component runs phase N + 1, so a phase may read what earlier phases wrote for any
// actor (an attached actor sees its parent's transform of this frame, for instance).
enum class TickPhase : std::uint8_t {
  kInput,              // 1. host input -> graph parameters and the actor's motion
  kAnimationUpdate,    // 2. graph time advances, transitions fire
  kAnimationEvaluate,  // 3. graph -> local pose -> model pose
  kTransform,          // 4. motion integrated into the scene transform
  kSkinning,           // 5. model pose -> skinning palettes
};
inline constexpr std::size_t kTickPhaseCount = 5;
const char* phase_name(TickPhase phase);  // "input", "animation_update", ...

// A set of phases, one bit per TickPhase.
using PhaseMask = std::uint8_t;
constexpr PhaseMask phase_bit(TickPhase phase) {
  return static_cast<PhaseMask>(1u << static_cast<unsigned>(phase));
}

class Component {
 public:
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  // A short name of the kind ("scene", "input", "animation", "skeletal_mesh"), for tools and traces.
  virtual const char* kind_name() const = 0;
  // Called by World::tick once for each phase in tick_phases(), phases in order. dt_s >= 0 seconds.
  virtual void tick(TickPhase phase, double dt_s) = 0;

  PhaseMask tick_phases() const { return phases_; }
  // The phases in which this component's tick reads and writes only its own actor's state, so
  // that World::tick may run it concurrently with other actors' (World::set_threads).
  PhaseMask concurrent_phases() const { return concurrent_phases_; }
  // A disabled component is skipped by World::tick (its outputs keep their last values).
  bool enabled() const { return enabled_; }
  void set_enabled(bool enabled) { enabled_ = enabled; }
  // The actor that owns this component (set when it is added).
  Actor& owner() const { return *owner_; }

 protected:
  explicit Component(PhaseMask phases, PhaseMask concurrent_phases = 0)
      : phases_(phases), concurrent_phases_(concurrent_phases) {}

 private:
  friend class Actor;
  Actor* owner_ = nullptr;
  PhaseMask phases_ = 0;
  PhaseMask concurrent_phases_ = 0;
  bool enabled_ = true;
};

}  // namespace sinew::scene
