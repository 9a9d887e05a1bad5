// World: owns the actors and ticks their components in a defined order (docs/scene.md).
//
// World::tick(dt_s) runs the phases of TickPhase in order; within a phase, actors in slot order
// (spawn order, a destroyed actor's slot being reused by a later spawn) and each actor's components
// in the order they were added. Ticking never allocates. The world needs no GL: drawing is the
// host's (sinew/scene/draw.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sinew/scene/actor.hpp"
#include "sinew/scene/component.hpp"

namespace sinew::scene {

// Told about every component tick before it runs (tests, profilers, tools).
class TickListener {
 public:
  virtual ~TickListener() = default;
  virtual void before_tick(const Actor& actor, const Component& component, TickPhase phase) = 0;
};

class World {
 public:
  World();
  ~World();
  // Actors point back at their world, so a world stays where it was made.
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // A new empty actor; add components to it. Not allowed while ticking.
  Actor& spawn(std::string name);
  // The live actor `id` names, or nullptr when it was destroyed (or never existed).
  Actor* find(ActorId id);
  const Actor* find(ActorId id) const;
  // Destroys the actor and its components; scene components of other actors attached to it are
  // detached, keeping their world transform. False when `id` names no live actor.
  bool destroy(ActorId id);
  std::size_t actor_count() const { return live_count_; }

  // Calls f(Actor&) for every live actor in tick order.
  template <typename F>
  void for_each_actor(F&& f) {
    for (Slot& slot : slots_) {
      if (slot.actor) f(*slot.actor);
    }
  }
  template <typename F>
  void for_each_actor(F&& f) const {
    for (const Slot& slot : slots_) {
      if (slot.actor) f(static_cast<const Actor&>(*slot.actor));
    }
  }

  // Advances the world by dt_s >= 0 seconds: every phase, every actor, every enabled component.
  void tick(double dt_s);
  bool ticking() const { return ticking_; }
  // Ticks so far, and the sum of their dt_s.
  std::uint64_t frame() const { return frame_; }
  double time_s() const { return time_s_; }

  // nullptr stops listening. The listener must outlive its use.
  void set_tick_listener(TickListener* listener) { listener_ = listener; }

 private:
  struct Slot {
    std::unique_ptr<Actor> actor;
    std::uint32_t generation = 0;
  };
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_slots_;
  std::size_t live_count_ = 0;
  std::uint64_t frame_ = 0;
  double time_s_ = 0.0;
  TickListener* listener_ = nullptr;
  bool ticking_ = false;
};

}  // namespace sinew::scene
