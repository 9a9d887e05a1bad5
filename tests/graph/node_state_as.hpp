// A copy of a node's per-character state slot as its kind's state struct (Instance::node_state),
// checking the slot's size: for tests that read foot locks', warps' or matchers' state.
#pragma once

#include <cstring>

#include <gtest/gtest.h>

#include "sinew/graph/instance.hpp"

namespace sinew::graph::test {

template <typename T>
T node_state_as(const Instance& instance, NodeIndex node) {
  const auto bytes = instance.node_state(node);
  T st{};
  EXPECT_EQ(bytes.size(), sizeof(T));
  if (bytes.size() == sizeof(T)) std::memcpy(&st, bytes.data(), sizeof st);
  return st;
}

}  // namespace sinew::graph::test
