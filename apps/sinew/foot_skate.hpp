// Foot sliding, measured as animation papers do: over the frames where a foot is planted, the mean
// horizontal speed of the foot in world space. Planted: within 2.5 cm of the foot's lowest height
// in the run at both ends of a frame step, and slower than 50 cm/s over it (a foot in its swing is
// faster; without the speed test the frames just before a heel strike would count). The height-only
// figure is reported too ("low_mean_cm_s"). `sinew graph run --foot-skate LeftToe,RightToe`.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "sinew/graph/root_motion.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::cli {

class FootSkateMeter {
 public:
  // `joint_list`: comma-separated joint names. `meters_per_unit` converts the asset's units.
  static Result<FootSkateMeter> create(const Skeleton& skeleton, const std::string& joint_list, double meters_per_unit);

  // --contacts: each joint reads the contact curve of the foot whose joint is it or its nearest
  // ancestor (`foot_joints`: the graph's contact feet' joints, in curve order); an error names a
  // joint with none.
  std::optional<Error> use_contacts(const Skeleton& skeleton, std::span<const std::string> foot_joints);
  // One frame: the model-space pose and the actor's placement after the frame's update, and the
  // output's curves (Instance::curves() after evaluate; read with --contacts only).
  void frame(double t_s, std::span<const glm::mat4> model, const graph::ActorMotion& actor,
             std::span<const float> curves = {});
  // {"height_threshold_cm":2.5,"speed_threshold_cm_s":50,"feet":[{"joint","frames","planted_pairs",
  //  "mean_cm_s","max_cm_s","low_pairs","low_mean_cm_s"}],"mean_cm_s": over all feet' planted pairs}
  // With --contacts, "contacts": {"feet": [{"joint", "contact_frames", "contact_pairs", "mean_cm_s",
  //  "max_cm_s", "plants", "drift_mean_mm", "drift_max_mm", "pop_cm"}], "mean_cm_s", "max_cm_s",
  //  "drift_max_mm", "pop_cm"} (docs/graph-format.md, "Foot skate").
  nlohmann::ordered_json report() const;

  static constexpr double kPlantedHeight_m = 0.025;  // within 2.5 cm of the foot's lowest height
  static constexpr double kPlantedSpeed_m_s = 0.5;   // and slower than this

 private:
  struct Foot {
    std::string name;
    JointIndex joint = kNoJoint;
    std::vector<glm::dvec3> world;  // per frame
    std::size_t curve = 0;          // --contacts: its contact curve
    std::vector<char> on;           // per frame: the curve >= 0.5
  };
  nlohmann::ordered_json contacts_report() const;
  bool contacts_ = false;
  std::vector<Foot> feet_;
  std::vector<double> times_s_;
  double meters_per_unit_ = 1.0;
};

}  // namespace sinew::cli
