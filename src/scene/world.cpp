// World and Actor: slots with generations, phase-ordered ticking.
#include "sinew/scene/world.hpp"

#include <cassert>
#include <utility>

#include "sinew/runtime/transform.hpp"
#include "sinew/scene/scene_component.hpp"

namespace sinew::scene {

const char* phase_name(TickPhase phase) {
  switch (phase) {
    case TickPhase::kInput: return "input";
    case TickPhase::kAnimationUpdate: return "animation_update";
    case TickPhase::kAnimationEvaluate: return "animation_evaluate";
    case TickPhase::kTransform: return "transform";
    case TickPhase::kSkinning: return "skinning";
  }
  return "input";
}

Actor::Actor(World& world, ActorId id, std::string name)
    : world_(&world), id_(id), name_(std::move(name)) {}

Actor::~Actor() = default;

void Actor::adopt(std::unique_ptr<Component> component) {
  assert(!world_->ticking() && "components are added between ticks");
  component->owner_ = this;
  components_.push_back(std::move(component));
}

World::World() = default;

World::~World() {
  // Destroy in reverse slot order so that no attachment outlives its parent mid-destruction.
  for (auto it = slots_.rbegin(); it != slots_.rend(); ++it) it->actor.reset();
}

Actor& World::spawn(std::string name) {
  assert(!ticking_ && "actors are spawned between ticks");
  std::uint32_t index;
  if (!free_slots_.empty()) {
    index = free_slots_.back();
    free_slots_.pop_back();
  } else {
    index = static_cast<std::uint32_t>(slots_.size());
    slots_.emplace_back();
  }
  Slot& slot = slots_[index];
  slot.actor.reset(new Actor(*this, ActorId{index, slot.generation}, std::move(name)));
  ++live_count_;
  return *slot.actor;
}

Actor* World::find(ActorId id) {
  if (id.index >= slots_.size()) return nullptr;
  Slot& slot = slots_[id.index];
  return slot.actor && slot.generation == id.generation ? slot.actor.get() : nullptr;
}

const Actor* World::find(ActorId id) const {
  return const_cast<World*>(this)->find(id);
}

bool World::destroy(ActorId id) {
  assert(!ticking_ && "actors are destroyed between ticks");
  Actor* doomed = find(id);
  if (doomed == nullptr) return false;
  // Detach other actors' scene components from this actor's, baking the parent's transform in.
  for (Slot& slot : slots_) {
    if (!slot.actor || slot.actor.get() == doomed) continue;
    for (const auto& component : slot.actor->components()) {
      auto* scene = dynamic_cast<SceneComponent*>(component.get());
      if (scene == nullptr || scene->parent() == nullptr || &scene->parent()->owner() != doomed) continue;
      const glm::mat4 world_from_actor = scene->world_from_actor();
      scene->attach_to(nullptr);
      scene->set_transform(transform_from_matrix(world_from_actor));
    }
  }
  Slot& slot = slots_[id.index];
  slot.actor.reset();
  ++slot.generation;
  free_slots_.push_back(id.index);
  --live_count_;
  return true;
}

void World::tick(double dt_s) {
  assert(dt_s >= 0.0);
  assert(!ticking_);
  ticking_ = true;
  for (std::size_t p = 0; p < kTickPhaseCount; ++p) {
    const auto phase = static_cast<TickPhase>(p);
    const PhaseMask bit = phase_bit(phase);
    for (Slot& slot : slots_) {
      if (!slot.actor) continue;
      for (const auto& component : slot.actor->components()) {
        if ((component->tick_phases() & bit) == 0 || !component->enabled()) continue;
        if (listener_ != nullptr) listener_->before_tick(*slot.actor, *component, phase);
        component->tick(phase, dt_s);
      }
    }
  }
  ++frame_;
  time_s_ += dt_s;
  ticking_ = false;
}

}  // namespace sinew::scene
