// sinew.MotionMatcher: the runtime motion-matching controller from Python (docs/motion-matching.md,
// "The controller"): a database, the asset whose clips it was built from, goals in, placement,
// pose and each search's record out.
#include <cmath>
#include <memory>
#include <string>

#include <pybind11/stl.h>

#include "common.hpp"
#include "motion.hpp"
#include "sinew/runtime/motion_matcher.hpp"

namespace sinew::python {
namespace {

struct PyMotionMatcher {
  std::shared_ptr<const MotionDatabase> db;  // kept alive for the controller
  std::shared_ptr<const Asset> asset;
  std::unique_ptr<MotionMatcher> matcher;
};

py::dict placement_dict(const GroundPlacement& p) {
  py::dict d;
  d["position"] = py::make_tuple(p.position.x, p.position.y);
  d["facing_rad"] = p.facing_rad;
  return d;
}

}  // namespace

void bind_motion_matcher(py::module_& m) {
  py::class_<PyMotionMatcher>(m, "MotionMatcher",
                              "The runtime motion-matching controller (docs/motion-matching.md, 'The controller'): plays the "
                              "database's clips, searches, inertializes, moves the placement by root motion.")
      .def(py::init([](const PyMotionDatabase& db, const PyAsset& asset, float search_interval_s, float transition_cost,
                       float blend_time_s, float velocity_halflife_s, float facing_halflife_s, float input_change_speed,
                       float max_simulation_lead, std::uint32_t start_frame) {
             MotionMatcherSettings s;
             s.search_interval_s = search_interval_s;
             s.transition_cost = transition_cost;
             s.blend_time_s = blend_time_s;
             s.springs.velocity_halflife_s = velocity_halflife_s;
             s.springs.facing_halflife_s = facing_halflife_s;
             s.input_change_speed = input_change_speed;
             s.max_simulation_lead = max_simulation_lead;
             auto made = take(MotionMatcher::create(*db.db, asset.asset->skeleton, asset.asset->clips, s, {}, start_frame));
             return PyMotionMatcher{db.db, asset.asset, std::make_unique<MotionMatcher>(std::move(made))};
           }),
           py::arg("database"), py::arg("asset"), py::arg("search_interval_s") = 0.1f, py::arg("transition_cost") = 0.5f,
           py::arg("blend_time_s") = 0.2f, py::arg("velocity_halflife_s") = 0.27f, py::arg("facing_halflife_s") = 0.27f,
           py::arg("input_change_speed") = 50.0f, py::arg("max_simulation_lead") = 50.0f, py::arg("start_frame") = 0,
           "A controller on the database and the asset whose clips (in order) it was built from; the settings as in "
           "MotionMatcherSettings (lengths in the asset's units). SinewError naming the field for a bad one.")
      .def(
          "set_goal",
          [](PyMotionMatcher& self, std::pair<float, float> velocity, float facing_rad) {
            TrajectoryGoal g;
            g.velocity = {velocity.first, velocity.second};
            g.facing_rad = facing_rad;
            if (auto e = self.matcher->set_goal(g)) raise(*e);
          },
          py::arg("velocity"), py::arg("facing_rad"),
          "The desired ground velocity (x, z) in units per second and facing (yaw, 0 = +Z); SinewError for a NaN or infinite one.")
      .def(
          "update",
          [](PyMotionMatcher& self, float dt_s) {
            if (auto e = self.matcher->update(dt_s)) raise(*e);
            return self.matcher->searched();
          },
          py::arg("dt_s"), "Advances by dt_s seconds (0 < dt <= 1); returns whether it searched.")
      .def_property_readonly("placement", [](const PyMotionMatcher& self) { return placement_dict(self.matcher->placement()); },
                             "{position: (x, z), facing_rad}: the character on the ground")
      .def(
          "trajectory_at", [](const PyMotionMatcher& self, float offset_s) { return placement_dict(self.matcher->trajectory_at(offset_s)); },
          py::arg("offset_s"), "The predicted placement offset_s ahead (> 0), or the recorded one (<= 0).")
      .def_property_readonly(
          "pose",
          [](const PyMotionMatcher& self) {
            const auto pose = self.matcher->pose();
            py::array_t<float> out({static_cast<py::ssize_t>(pose.size()), py::ssize_t{10}});
            float* p = out.mutable_data();
            for (const Transform& t : pose) {
              const float v[10] = {t.translation.x, t.translation.y, t.translation.z, t.rotation.x, t.rotation.y,
                                   t.rotation.z,    t.rotation.w,    t.scale.x,       t.scale.y,    t.scale.z};
              for (const float x : v) *p++ = x;
            }
            return out;
          },
          "float32 (joints, 10): each joint's local translation, rotation (x, y, z, w) and scale, the root in place")
      .def_property_readonly("clip", [](const PyMotionMatcher& self) { return self.matcher->clip(); })
      .def_property_readonly("clip_time_s", [](const PyMotionMatcher& self) { return self.matcher->clip_time_s(); })
      .def_property_readonly("search_count", [](const PyMotionMatcher& self) { return self.matcher->search_count(); })
      .def_property_readonly("transition_count", [](const PyMotionMatcher& self) { return self.matcher->transition_count(); })
      .def_property_readonly(
          "last_search",
          [](const PyMotionMatcher& self) {
            const MotionSearchRecord r = self.matcher->last_search();
            py::dict d;
            d["time_s"] = r.time_s;
            d["reason"] = motion_search_reason_name(r.reason);
            d["frame"] = r.frame == kNoMotionFrame ? py::object(py::none()) : py::object(py::int_(r.frame));
            d["clip"] = r.clip;
            d["clip_time_s"] = r.clip_time_s;
            d["cost"] = r.cost;
            py::dict parts;
            for (std::size_t c = 0; c < r.channel_costs.size(); ++c) parts[py::str(self.db->channels()[c].name)] = r.channel_costs[c];
            d["channel_costs"] = parts;
            d["continuing_frame"] = r.continuing_frame == kNoMotionFrame ? py::object(py::none()) : py::object(py::int_(r.continuing_frame));
            d["switched"] = r.switched;
            d["search_us"] = r.search_us;
            d["query"] = std::vector<float>(self.matcher->last_query().begin(), self.matcher->last_query().end());
            return d;
          },
          "The last search: time_s, reason, frame, clip, clip_time_s, cost, channel_costs, continuing_frame, switched, "
          "search_us, and its raw query");
}

}  // namespace sinew::python
