// The motion-matching bindings' shared type: a database held by the Python objects that use it.
#pragma once

#include <memory>

#include "common.hpp"
#include "sinew/runtime/motion_database.hpp"

namespace sinew::python {

struct PyMotionDatabase {
  std::shared_ptr<const MotionDatabase> db;
};

// sinew.MotionMatcher (motion_matcher.cpp); bind_motion calls it after sinew.MotionDatabase.
void bind_motion_matcher(py::module_& m);

}  // namespace sinew::python
