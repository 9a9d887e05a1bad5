#include "foot_skate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sinew::cli {

Result<FootSkateMeter> FootSkateMeter::create(const Skeleton& skeleton, const std::string& joint_list,
                                              double meters_per_unit) {
  FootSkateMeter meter;
  meter.meters_per_unit_ = meters_per_unit;
  std::stringstream names(joint_list);
  std::string name;
  while (std::getline(names, name, ',')) {
    if (name.empty()) continue;
    const JointIndex joint = skeleton.find(name);
    if (joint == kNoJoint) return Error{"--foot-skate: the skeleton has no joint '" + name + "'"};
    meter.feet_.push_back({name, joint, {}, 0, {}});
  }
  if (meter.feet_.empty()) return Error{"--foot-skate: give joint names, e.g. --foot-skate LeftFoot,RightFoot"};
  return meter;
}

std::optional<Error> FootSkateMeter::use_contacts(const Skeleton& skeleton, std::span<const std::string> foot_joints) {
  if (foot_joints.empty()) return Error{"--contacts: the graph declares no contacts (a top-level \"contacts\" object)"};
  for (Foot& foot : feet_) {
    bool found = false;
    for (JointIndex j = foot.joint; j != kNoJoint && !found; j = skeleton.parents()[j]) {
      for (std::size_t f = 0; f < foot_joints.size(); ++f) {
        if (skeleton.find(foot_joints[f]) == j) {
          foot.curve = f;
          found = true;
          break;
        }
      }
    }
    if (!found) return Error{"--contacts: joint '" + foot.name + "' is no contact foot's joint and is below none"};
  }
  contacts_ = true;
  return std::nullopt;
}

void FootSkateMeter::frame(double t_s, std::span<const glm::mat4> model, const graph::ActorMotion& actor,
                           std::span<const float> curves) {
  times_s_.push_back(t_s);
  for (Foot& foot : feet_) {
    if (contacts_) foot.on.push_back(foot.curve < curves.size() && curves[foot.curve] >= 0.5f ? 1 : 0);
  }
  const double c = std::cos(actor.yaw_rad), s = std::sin(actor.yaw_rad);
  for (Foot& foot : feet_) {
    const glm::vec4 p = model[foot.joint][3];
    const double x = static_cast<double>(p.x), y = static_cast<double>(p.y), z = static_cast<double>(p.z);
    foot.world.push_back({actor.position.x + c * x + s * z, actor.position.y + y, actor.position.z - s * x + c * z});
  }
}

nlohmann::ordered_json FootSkateMeter::report() const {
  nlohmann::ordered_json out;
  out["height_threshold_cm"] = kPlantedHeight_m * 100.0;
  out["speed_threshold_cm_s"] = kPlantedSpeed_m_s * 100.0;
  nlohmann::ordered_json feet = nlohmann::ordered_json::array();
  double all_sum = 0.0;
  std::size_t all_pairs = 0;
  const double to_cm = meters_per_unit_ * 100.0;
  for (const Foot& foot : feet_) {
    double lowest = foot.world.empty() ? 0.0 : foot.world[0].y;
    for (const glm::dvec3& p : foot.world) lowest = std::min(lowest, p.y);
    const double threshold = lowest + kPlantedHeight_m / meters_per_unit_;
    double sum = 0.0, most = 0.0, low_sum = 0.0;
    std::size_t pairs = 0, low_pairs = 0;
    for (std::size_t k = 1; k < foot.world.size(); ++k) {
      const double dt = times_s_[k] - times_s_[k - 1];
      if (!(dt > 0.0) || foot.world[k].y > threshold || foot.world[k - 1].y > threshold) continue;
      const double speed = std::hypot(foot.world[k].x - foot.world[k - 1].x, foot.world[k].z - foot.world[k - 1].z) / dt * to_cm;
      low_sum += speed;
      ++low_pairs;
      if (speed >= kPlantedSpeed_m_s * 100.0) continue;
      sum += speed;
      most = std::max(most, speed);
      ++pairs;
    }
    nlohmann::ordered_json entry;
    entry["joint"] = foot.name;
    entry["frames"] = foot.world.size();
    entry["planted_pairs"] = pairs;
    entry["mean_cm_s"] = pairs != 0 ? sum / static_cast<double>(pairs) : 0.0;
    entry["max_cm_s"] = most;
    entry["low_pairs"] = low_pairs;
    entry["low_mean_cm_s"] = low_pairs != 0 ? low_sum / static_cast<double>(low_pairs) : 0.0;
    feet.push_back(std::move(entry));
    all_sum += sum;
    all_pairs += pairs;
  }
  out["feet"] = std::move(feet);
  out["mean_cm_s"] = all_pairs != 0 ? all_sum / static_cast<double>(all_pairs) : 0.0;
  if (contacts_) out["contacts"] = contacts_report();
  return out;
}

nlohmann::ordered_json FootSkateMeter::contacts_report() const {
  const double to_cm = meters_per_unit_ * 100.0;
  nlohmann::ordered_json feet = nlohmann::ordered_json::array();
  double all_sum = 0.0, all_max = 0.0, all_drift = 0.0, all_pop = 0.0;
  std::size_t all_pairs = 0;
  for (const Foot& foot : feet_) {
    const std::size_t n = foot.world.size();
    double sum = 0.0, most = 0.0, pop = 0.0, drift_sum = 0.0, drift_max = 0.0;
    std::size_t pairs = 0, frames = 0, plants = 0;
    for (std::size_t k = 0; k < n; ++k) frames += foot.on[k] != 0 ? 1 : 0;
    for (std::size_t k = 1; k < n; ++k) {
      const double dt = times_s_[k] - times_s_[k - 1];
      if (!(dt > 0.0) || foot.on[k] == 0 || foot.on[k - 1] == 0) continue;
      const glm::dvec3 d = foot.world[k] - foot.world[k - 1];
      const double speed = std::hypot(d.x, d.z) / dt * to_cm;
      sum += speed;
      most = std::max(most, speed);
      pop = std::max(pop, std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) * to_cm);
      ++pairs;
    }
    // Plants: runs of contact frames that start after the first frame and end before the last.
    for (std::size_t a = 0; a < n;) {
      if (foot.on[a] == 0) {
        ++a;
        continue;
      }
      std::size_t b = a;
      while (b + 1 < n && foot.on[b + 1] != 0) ++b;
      if (a > 0 && b + 1 < n) {
        const glm::dvec3 d = foot.world[b] - foot.world[a];
        const double drift_mm = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) * to_cm * 10.0;
        drift_sum += drift_mm;
        drift_max = std::max(drift_max, drift_mm);
        ++plants;
      }
      a = b + 1;
    }
    nlohmann::ordered_json entry;
    entry["joint"] = foot.name;
    entry["contact_frames"] = frames;
    entry["contact_pairs"] = pairs;
    entry["mean_cm_s"] = pairs != 0 ? sum / static_cast<double>(pairs) : 0.0;
    entry["max_cm_s"] = most;
    entry["plants"] = plants;
    entry["drift_mean_mm"] = plants != 0 ? drift_sum / static_cast<double>(plants) : 0.0;
    entry["drift_max_mm"] = drift_max;
    entry["pop_cm"] = pop;
    feet.push_back(std::move(entry));
    all_sum += sum;
    all_pairs += pairs;
    all_max = std::max(all_max, most);
    all_drift = std::max(all_drift, drift_max);
    all_pop = std::max(all_pop, pop);
  }
  nlohmann::ordered_json out;
  out["feet"] = std::move(feet);
  out["mean_cm_s"] = all_pairs != 0 ? all_sum / static_cast<double>(all_pairs) : 0.0;
  out["max_cm_s"] = all_max;
  out["drift_max_mm"] = all_drift;
  out["pop_cm"] = all_pop;
  return out;
}

}  // namespace sinew::cli
