// The asset the graph and script targets bind against: examples/robot-locomotion.json's robot,
// imported once per process (its clips are what the example graphs and scripts name).
#pragma once

#include <memory>
#include <span>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/import/asset.hpp"

namespace sinew::fuzz {

// RobotExpressive.glb from SINEW_ASSETS_DIR; aborts when it does not import.
const Asset& robot_asset();

// Binds `definition` to the robot, or nullptr when its clip names do not resolve.
std::shared_ptr<const graph::Binding> bind_to_robot(std::shared_ptr<const graph::Definition> definition);

// Runs `instance` for `frames` updates of `dt_s` seconds, evaluating each pose and checking it is
// finite; `seed` picks parameter values and triggers between frames.
void run_frames(graph::Instance& instance, int frames, double dt_s, std::span<const std::uint8_t> seed);

}  // namespace sinew::fuzz
