// World: owns the actors and ticks their components in a defined order (docs/scene.md).
//
// World::tick(dt_s) runs the phases of TickPhase in order; within a phase, actors in slot order
// (spawn order, a destroyed actor's slot being reused by a later spawn) and each actor's components
// in the order they were added. Ticking never allocates. The world needs no GL: drawing is the
// host's (sinew/scene/draw.hpp).
//
// With more than one thread (set_threads), the ticks a component declares concurrent
// (Component::concurrent_phases: the animation update and evaluate, the skinning palettes) of
// consecutive actors run at once on a sinew::parallel::Pool; an actor with any other component
// ticking in that phase runs alone, after the actors before it and before those after it. Such
// ticks touch only their own actor, so the results are the same as on one thread, bit for bit,
// whatever the scheduling.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sinew/scene/actor.hpp"
#include "sinew/scene/component.hpp"
#include "sinew/scene/ground.hpp"

namespace sinew::parallel {
class Pool;
}  // namespace sinew::parallel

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

  // Threads World::tick may use (the caller's included); 0 = every hardware thread, and no more
  // than those (threads() says how many it got). The default
  // is 1, or the number in the environment variable SINEW_WORLD_THREADS when it is set. Not
  // allowed while ticking.
  void set_threads(std::size_t threads);
  std::size_t threads() const;
  // Ticks so far, and the sum of their dt_s.
  std::uint64_t frame() const { return frame_; }
  double time_s() const { return time_s_; }

  // nullptr stops listening. The listener must outlive its use. It is always called on the
  // thread that ticks the world: for a run of concurrent ticks, once for each of them, in tick
  // order, before the run starts.
  void set_tick_listener(TickListener* listener) { listener_ = listener; }

  // The ground foot placement stands on (ground.hpp; docs/scene.md, "Ground"); nullptr = none.
  // Not allowed while ticking.
  void set_ground(std::shared_ptr<const Ground> ground) { ground_ = std::move(ground); }
  const Ground* ground() const { return ground_.get(); }

 private:
  struct Slot {
    std::unique_ptr<Actor> actor;
    std::uint32_t generation = 0;
  };
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_slots_;
  std::vector<Actor*> run_;  // the actors of the current concurrent run (capacity: slots_.size())
  std::unique_ptr<parallel::Pool> pool_;  // nullptr: one thread
  std::size_t live_count_ = 0;
  std::uint64_t frame_ = 0;
  double time_s_ = 0.0;
  TickListener* listener_ = nullptr;
  std::shared_ptr<const Ground> ground_;
  bool ticking_ = false;

  void tick_actor(Actor& actor, TickPhase phase, double dt_s);
  void flush_run(TickPhase phase, double dt_s);
};

}  // namespace sinew::scene
