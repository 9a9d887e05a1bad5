// World and Actor: slots with generations, phase-ordered ticking.
#include "sinew/scene/world.hpp"

#include <cassert>
#include <cstdlib>
#include <utility>

#include "sinew/parallel/pool.hpp"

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

namespace {

// SINEW_WORLD_THREADS when set to a number >= 0 (0 = every hardware thread), else 1.
std::size_t default_thread_count() {
  const char* text = std::getenv("SINEW_WORLD_THREADS");
  if (text == nullptr || *text == '\0') return 1;
  char* end = nullptr;
  const unsigned long n = std::strtoul(text, &end, 10);
  return end != nullptr && *end == '\0' ? static_cast<std::size_t>(n) : 1;
}

}  // namespace

World::World() { set_threads(default_thread_count()); }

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
  if (run_.capacity() < slots_.size()) run_.reserve(slots_.capacity());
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

void World::set_threads(std::size_t threads) {
  assert(!ticking_ && "the thread count changes between ticks");
  if (threads == 0) threads = parallel::hardware_threads();
  if (threads <= 1) {
    pool_.reset();
  } else if (pool_ == nullptr || pool_->threads() != threads) {
    pool_ = std::make_unique<parallel::Pool>(threads);
  }
}

std::size_t World::threads() const { return pool_ != nullptr ? pool_->threads() : 1; }

void World::tick_actor(Actor& actor, TickPhase phase, double dt_s) {
  const PhaseMask bit = phase_bit(phase);
  for (const auto& component : actor.components()) {
    if ((component->tick_phases() & bit) == 0 || !component->enabled()) continue;
    if (listener_ != nullptr) listener_->before_tick(actor, *component, phase);
    component->tick(phase, dt_s);
  }
}

void World::flush_run(TickPhase phase, double dt_s) {
  if (run_.empty()) return;
  const PhaseMask bit = phase_bit(phase);
  if (listener_ != nullptr) {
    for (Actor* actor : run_) {
      for (const auto& component : actor->components()) {
        if ((component->tick_phases() & bit) != 0 && component->enabled()) listener_->before_tick(*actor, *component, phase);
      }
    }
  }
  auto body = [this, bit, phase, dt_s](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      for (const auto& component : run_[i]->components()) {
        if ((component->tick_phases() & bit) != 0 && component->enabled()) component->tick(phase, dt_s);
      }
    }
  };
  pool_->for_ranges(run_.size(), 1, body);
  run_.clear();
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
      if (pool_ == nullptr) {
        tick_actor(*slot.actor, phase, dt_s);
        continue;
      }
      // Consecutive actors whose ticks in this phase are all concurrent form a run, ticked at once.
      bool any = false;
      bool concurrent = true;
      for (const auto& component : slot.actor->components()) {
        if ((component->tick_phases() & bit) == 0 || !component->enabled()) continue;
        any = true;
        concurrent = concurrent && (component->concurrent_phases() & bit) != 0;
      }
      if (!any) continue;
      if (concurrent) {
        run_.push_back(slot.actor.get());
      } else {
        flush_run(phase, dt_s);
        tick_actor(*slot.actor, phase, dt_s);
      }
    }
    flush_run(phase, dt_s);
  }
  ++frame_;
  time_s_ += dt_s;
  ticking_ = false;
}

}  // namespace sinew::scene
