// Actor: a named thing in a World, made of Components it owns.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sinew/scene/component.hpp"

namespace sinew::scene {

class World;

// A stable handle to an actor: a slot and the slot's generation, so a handle to a destroyed actor
// never finds the actor that reuses its slot.
struct ActorId {
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  std::uint32_t index = kNone;
  std::uint32_t generation = 0;
  bool valid() const { return index != kNone; }
  friend bool operator==(const ActorId&, const ActorId&) = default;
};

class Actor {
 public:
  Actor(const Actor&) = delete;
  Actor& operator=(const Actor&) = delete;
  ~Actor();

  ActorId id() const { return id_; }
  const std::string& name() const { return name_; }
  World& world() const { return *world_; }

  // Constructs a component of type T (derived from Component) owned by this actor and returns it.
  // Components keep their address for the actor's lifetime, so siblings may hold references to
  // each other. Not allowed while the world ticks.
  template <typename T, typename... Args>
  T& add(Args&&... args) {
    auto component = std::make_unique<T>(std::forward<Args>(args)...);
    T& ref = *component;
    adopt(std::move(component));
    return ref;
  }

  // The first component of type T (or derived from it), or nullptr. Not for per-frame loops.
  template <typename T>
  T* find() const {
    for (const auto& component : components_) {
      if (auto* typed = dynamic_cast<T*>(component.get())) return typed;
    }
    return nullptr;
  }

  // In the order they were added (the order they tick within a phase).
  std::span<const std::unique_ptr<Component>> components() const { return components_; }

 private:
  friend class World;
  Actor(World& world, ActorId id, std::string name);
  void adopt(std::unique_ptr<Component> component);

  World* world_;
  ActorId id_;
  std::string name_;
  std::vector<std::unique_ptr<Component>> components_;
};

}  // namespace sinew::scene
