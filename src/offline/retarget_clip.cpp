// Baking retargeted clips and measuring a retarget (docs/retargeting.md, "Baking", "Quality report").
#include "sinew/offline/retarget_clip.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew::offline {
namespace {

std::vector<float> sample_times(float duration_s, float rate_hz) {
  std::vector<float> t;
  const auto n = static_cast<std::size_t>(std::floor(static_cast<double>(duration_s) * static_cast<double>(rate_hz) + 1e-6));
  for (std::size_t k = 0; k <= n; ++k) t.push_back(static_cast<float>(static_cast<double>(k) / static_cast<double>(rate_hz)));
  if (t.back() < duration_s) t.push_back(duration_s);
  return t;
}

// Angle of a^-1 b in degrees (atan2, in double).
double angle_deg(const glm::quat& a, const glm::quat& b) {
  const glm::dquat d = glm::inverse(glm::dquat(a)) * glm::dquat(b);
  return glm::degrees(2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::abs(d.w)));
}

double angle_deg(const glm::vec3& a, const glm::vec3& b) {
  const glm::dvec3 x(a), y(b);
  return glm::degrees(std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)));
}

glm::vec3 pos(const glm::mat4& m) { return glm::vec3(m[3]); }

}  // namespace

Result<Clip> bake_retargeted_clip(Retargeter& r, const Clip& source_clip, float rate_hz, const std::string& name) {
  if (!(rate_hz > 0.0f)) return Error{"retarget: the sample rate must be positive"};
  const Skeleton& src = *r.desc().source;
  const Skeleton& tgt = *r.desc().target;
  const std::vector<float> times = sample_times(source_clip.duration_s(), rate_hz);
  const std::size_t nt = tgt.joint_count();
  std::vector<Transform> s(src.joint_count()), t(nt);
  std::vector<glm::quat> rot(times.size() * nt);
  std::vector<glm::vec3> tra(times.size() * nt);
  SamplingCache cache;
  r.reset();
  for (std::size_t k = 0; k < times.size(); ++k) {
    sample_clip(source_clip, src.rest_local(), times[k], cache, s);
    r.retarget(s, k == 0 ? 0.0f : times[k] - times[k - 1], t);
    for (std::size_t j = 0; j < nt; ++j) {
      rot[k * nt + j] = t[j].rotation;
      tra[k * nt + j] = t[j].translation;
    }
  }
  ClipBuilder b(name.empty() ? source_clip.name() : name);
  std::vector<glm::quat> qr(times.size());
  std::vector<glm::vec3> vt(times.size());
  for (std::size_t j = 0; j < nt; ++j) {
    bool rotates = false, moves = false;
    for (std::size_t k = 0; k < times.size(); ++k) {
      qr[k] = rot[k * nt + j];
      vt[k] = tra[k * nt + j];
      rotates = rotates || qr[k] != tgt.rest_local()[j].rotation;
      moves = moves || vt[k] != tgt.rest_local()[j].translation;
    }
    if (rotates) b.add_rotation(static_cast<JointIndex>(j), Interpolation::kLinear, times, qr);
    if (moves) b.add_translation(static_cast<JointIndex>(j), Interpolation::kLinear, times, vt);
  }
  b.extend_duration(source_clip.duration_s());
  return std::move(b).build(nt);
}

RetargetQuality measure_retarget(Retargeter& r, const Clip& source_clip, float rate_hz) {
  const Skeleton& src = *r.desc().source;
  const Skeleton& tgt = *r.desc().target;
  RetargetQuality q;
  q.clip = source_clip.name();
  q.rate_hz = rate_hz;
  q.hip_height_ratio = r.target_frame().hip_height / r.source_frame().hip_height;
  const glm::quat c = glm::normalize(r.target_frame().model_from_canonical * glm::inverse(r.source_frame().model_from_canonical));
  const std::vector<float> times = sample_times(source_clip.duration_s(), rate_hz);
  std::vector<Transform> s(src.joint_count()), t(tgt.joint_count()), s_prev, t_prev;
  std::vector<glm::mat4> sm(src.joint_count()), tm(tgt.joint_count()), sm_prev, tm_prev;
  SamplingCache cache;

  // Each target bone's source bone: the source segment holding the target bone's middle, by
  // normalised length at the reference pose.
  std::vector<glm::mat4> sref(src.joint_count()), tref(tgt.joint_count());
  local_to_model(src.parents(), r.desc().source_reference_local, sref);
  local_to_model(tgt.parents(), r.desc().target_reference_local, tref);
  auto lengths = [](const std::vector<JointIndex>& joints, const std::vector<glm::mat4>& m) {
    std::vector<float> u(joints.size(), 0.0f);
    for (std::size_t i = 1; i < joints.size(); ++i)
      u[i] = u[i - 1] + glm::length(pos(m[static_cast<std::size_t>(joints[i])]) - pos(m[static_cast<std::size_t>(joints[i - 1])]));
    if (u.back() > 0.0f)
      for (float& x : u) x /= u.back();
    return u;
  };
  struct BonePair { std::size_t chain; JointIndex s0, s1, t0, t1; };
  std::vector<BonePair> bones;
  for (std::size_t ci = 0; ci < r.desc().chains.size(); ++ci) {
    const RetargetChainPair& ch = r.desc().chains[ci];
    q.chains.push_back({ch.name, 0.0f, 0.0f, 0});
    if (ch.source_joints.size() < 2 || ch.target_joints.size() < 2) continue;
    const auto us = lengths(ch.source_joints, sref), ut = lengths(ch.target_joints, tref);
    for (std::size_t i = 0; i + 1 < ch.target_joints.size(); ++i) {
      const float mid = 0.5f * (ut[i] + ut[i + 1]);
      std::size_t k = 0;
      while (k + 2 < us.size() && us[k + 1] <= mid) ++k;
      bones.push_back({ci, ch.source_joints[k], ch.source_joints[k + 1], ch.target_joints[i], ch.target_joints[i + 1]});
      ++q.chains[ci].bones;
    }
  }
  std::vector<double> dir_sum(q.chains.size(), 0.0);
  std::vector<int> dir_n(q.chains.size(), 0);
  std::vector<double> skate_s(r.desc().chains.size(), 0.0), skate_t(r.desc().chains.size(), 0.0);
  std::vector<int> skate_n(r.desc().chains.size(), 0);
  std::vector<bool> planted_prev(r.desc().chains.size(), false);

  r.reset();
  for (std::size_t k = 0; k < times.size(); ++k) {
    const float dt = k == 0 ? 0.0f : times[k] - times[k - 1];
    sample_clip(source_clip, src.rest_local(), times[k], cache, s);
    r.retarget(s, dt, t);
    local_to_model(src.parents(), s, sm);
    local_to_model(tgt.parents(), t, tm);
    for (const BonePair& b : bones) {
      const glm::vec3 ds = c * (pos(sm[static_cast<std::size_t>(b.s1)]) - pos(sm[static_cast<std::size_t>(b.s0)]));
      const glm::vec3 dtg = pos(tm[static_cast<std::size_t>(b.t1)]) - pos(tm[static_cast<std::size_t>(b.t0)]);
      if (glm::length(ds) <= 0.0f || glm::length(dtg) <= 0.0f) continue;
      const double a = angle_deg(ds, dtg);
      dir_sum[b.chain] += a;
      ++dir_n[b.chain];
      q.chains[b.chain].max_direction_deg = std::max(q.chains[b.chain].max_direction_deg, static_cast<float>(a));
    }
    if (k > 0 && dt > 0.0f) {
      for (std::size_t j = 0; j < s.size(); ++j)
        q.max_source_step_deg = std::max(q.max_source_step_deg, static_cast<float>(angle_deg(s_prev[j].rotation, s[j].rotation)));
      for (std::size_t j = 0; j < t.size(); ++j) {
        const auto a = static_cast<float>(angle_deg(t_prev[j].rotation, t[j].rotation));
        if (a > q.max_target_step_deg) {
          q.max_target_step_deg = a;
          q.max_target_step_joint = tgt.names()[j];
        }
      }
      for (std::size_t ci = 0; ci < r.desc().chains.size(); ++ci) {
        const RetargetChainPair& ch = r.desc().chains[ci];
        if (!ch.contacts) continue;
        const bool planted = r.chain_states()[ci].source_planted;
        if (planted && planted_prev[ci]) {
          auto horizontal = [](glm::vec3 d, const glm::vec3& up) { return glm::length(d - up * glm::dot(d, up)); };
          const auto se = static_cast<std::size_t>(ch.source_joints.back()), te = static_cast<std::size_t>(ch.target_joints.back());
          skate_s[ci] += static_cast<double>(horizontal(pos(sm[se]) - pos(sm_prev[se]), r.source_frame().up) / dt);
          skate_t[ci] += static_cast<double>(horizontal(pos(tm[te]) - pos(tm_prev[te]), r.target_frame().up) / dt);
          ++skate_n[ci];
        }
      }
    }
    for (std::size_t ci = 0; ci < r.desc().chains.size(); ++ci) planted_prev[ci] = r.chain_states()[ci].source_planted;
    s_prev = s;
    t_prev = t;
    sm_prev = sm;
    tm_prev = tm;
  }
  for (std::size_t ci = 0; ci < q.chains.size(); ++ci)
    q.chains[ci].mean_direction_deg = dir_n[ci] > 0 ? static_cast<float>(dir_sum[ci] / dir_n[ci]) : 0.0f;
  for (std::size_t ci = 0; ci < r.desc().chains.size(); ++ci) {
    if (!r.desc().chains[ci].contacts) continue;
    FootQuality f;
    f.chain = r.desc().chains[ci].name;
    f.planted_frames = skate_n[ci];
    if (skate_n[ci] > 0) {
      f.source_speed = static_cast<float>(skate_s[ci] / skate_n[ci]);
      f.target_speed = static_cast<float>(skate_t[ci] / skate_n[ci]);
    }
    f.source_speed_hips = f.source_speed / r.source_frame().hip_height;
    f.target_speed_hips = f.target_speed / r.target_frame().hip_height;
    q.feet.push_back(f);
  }
  return q;
}

}  // namespace sinew::offline
