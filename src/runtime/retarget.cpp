// The per-pose retarget (docs/retargeting.md): rotation offsets from the reference pose per chain,
// the pelvis scaled by the hip height ratio, two-bone IK to goals from the source, contacts kept.
#include "sinew/runtime/retarget.hpp"

#include <algorithm>
#include <cmath>

#include "rotation_math.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

namespace sinew {
namespace {

using rotation::inverse;
using rotation::normalized;
using rotation::position;

// The joint's name, or "#index" (built by append: GCC 12's -Wrestrict misfires on "#" + string).
std::string joint_label(const Skeleton& s, JointIndex j) {
  if (j >= 0 && static_cast<std::size_t>(j) < s.joint_count() && !s.names()[static_cast<std::size_t>(j)].empty())
    return s.names()[static_cast<std::size_t>(j)];
  std::string out("#");
  out += std::to_string(j);
  return out;
}

// The model axis (+-x, +-y, +-z) nearest to `v`: the component of largest magnitude, ties to the
// earlier axis.
glm::vec3 snap_to_axis(const glm::vec3& v) {
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[axis])) axis = i;
  glm::vec3 out(0.0f);
  out[axis] = v[axis] < 0.0f ? -1.0f : 1.0f;
  return out;
}

// Cumulative distance along a joint path at the reference pose, divided by the total (all 0 for a
// chain of zero length).
std::vector<float> normalised_lengths(std::span<const JointIndex> joints, std::span<const glm::mat4> model,
                                      float* total_out) {
  std::vector<float> u(joints.size(), 0.0f);
  float total = 0.0f;
  for (std::size_t i = 1; i < joints.size(); ++i) {
    total += glm::length(position(model[static_cast<std::size_t>(joints[i])]) -
                         position(model[static_cast<std::size_t>(joints[i - 1])]));
    u[i] = total;
  }
  if (total > 0.0f)
    for (float& x : u) x /= total;
  *total_out = total;
  return u;
}

float smoothstep01(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x * x * (3.0f - 2.0f * x);
}

}  // namespace

Result<RetargetFrame> retarget_frame(std::span<const glm::mat4> model, const Skeleton& skeleton, JointIndex root,
                                     JointIndex left_start, JointIndex left_end, JointIndex right_start,
                                     JointIndex right_end) {
  auto at = [&](JointIndex j) { return position(model[static_cast<std::size_t>(j)]); };
  const glm::vec3 feet = 0.5f * (at(left_end) + at(right_end));
  const glm::vec3 up_raw = at(root) - feet;
  if (!(glm::length(up_raw) > 0.0f))
    return Error{"the pelvis '" + joint_label(skeleton, root) + "' is where the feet are at the reference pose"};
  RetargetFrame f;
  f.up = snap_to_axis(up_raw);
  f.hip_height = glm::dot(up_raw, f.up);
  glm::vec3 left_raw = at(left_start) - at(right_start);
  left_raw -= f.up * glm::dot(left_raw, f.up);
  if (!(glm::length(left_raw) > 1e-4f * f.hip_height))
    return Error{"the leg starts '" + joint_label(skeleton, left_start) + "' and '" + joint_label(skeleton, right_start) +
                 "' are at the same place across the body at the reference pose"};
  f.left = snap_to_axis(left_raw);
  f.forward = glm::cross(f.left, f.up);
  f.ground = at(root) - f.up * f.hip_height;
  f.model_from_canonical = glm::quat_cast(glm::mat3(f.left, f.up, f.forward));
  return f;
}

Result<Retargeter> Retargeter::create(RetargetDesc desc) {
  if (desc.source == nullptr || desc.target == nullptr) return Error{"retarget: no source or target skeleton"};
  const Skeleton& src = *desc.source;
  const Skeleton& tgt = *desc.target;
  const std::size_t ns = src.joint_count(), nt = tgt.joint_count();
  if (desc.source_reference_local.size() != ns || desc.target_reference_local.size() != nt)
    return Error{"retarget: a reference pose has the wrong joint count"};
  auto in_range = [](JointIndex j, std::size_t n) { return j >= 0 && static_cast<std::size_t>(j) < n; };
  if (!in_range(desc.source_root, ns) || !in_range(desc.target_root, nt))
    return Error{"retarget: no pelvis (retarget root) joint"};

  Retargeter r;
  r.source_model_.resize(ns);
  r.target_model_.resize(nt);
  r.source_delta_.resize(ns);
  r.target_model_rotation_.resize(nt);
  local_to_model(src.parents(), desc.source_reference_local, r.source_model_);
  local_to_model(tgt.parents(), desc.target_reference_local, r.target_model_);

  // Chains: paths, roles, legs.
  const RetargetChainPair* legs[2] = {nullptr, nullptr};
  for (const RetargetChainPair& c : desc.chains) {
    const std::pair<const Skeleton*, const std::vector<JointIndex>*> sides[2] = {{&src, &c.source_joints},
                                                                                  {&tgt, &c.target_joints}};
    for (const auto& [skel, joints] : sides) {
      const char* which = skel == &src ? "source" : "target";
      if (joints->empty()) return Error{"retarget: chain '" + c.name + "' has no " + which + " joints"};
      for (std::size_t i = 0; i < joints->size(); ++i) {
        const JointIndex j = (*joints)[i];
        if (!in_range(j, skel->joint_count()))
          return Error{"retarget: chain '" + c.name + "': " + which + " joint #" + std::to_string(j) + " out of range"};
        if (i > 0 && skel->parents()[static_cast<std::size_t>(j)] != (*joints)[i - 1])
          return Error{"retarget: chain '" + c.name + "': " + which + " joint '" + joint_label(*skel, j) +
                       "' is not a child of '" + joint_label(*skel, (*joints)[i - 1]) + "'"};
      }
    }
    if (c.fk == RetargetFk::kOneToOne && c.source_joints.size() != c.target_joints.size())
      return Error{"retarget: chain '" + c.name + "' is one_to_one but has " + std::to_string(c.source_joints.size()) +
                   " source and " + std::to_string(c.target_joints.size()) + " target joints"};
    if (c.goal != RetargetGoal::kNone && (c.source_joints.size() < 3 || c.target_joints.size() < 3))
      return Error{"retarget: chain '" + c.name + "' has an IK goal but fewer than three joints on a side"};
    for (JointIndex a = tgt.parents()[static_cast<std::size_t>(desc.target_root)]; a != kNoJoint;
         a = tgt.parents()[static_cast<std::size_t>(a)]) {
      if (std::find(c.target_joints.begin(), c.target_joints.end(), a) != c.target_joints.end())
        return Error{"retarget: chain '" + c.name + "': target joint '" + joint_label(tgt, a) +
                     "' is above the pelvis '" + joint_label(tgt, desc.target_root) + "'"};
    }
    if (c.role == RetargetChainRole::kLegLeft) legs[0] = &c;
    if (c.role == RetargetChainRole::kLegRight) legs[1] = &c;
  }
  if (legs[0] == nullptr || legs[1] == nullptr) return Error{"retarget: both leg chains are needed (leg_left, leg_right)"};

  auto sf = retarget_frame(r.source_model_, src, desc.source_root, legs[0]->source_joints.front(),
                           legs[0]->source_joints.back(), legs[1]->source_joints.front(), legs[1]->source_joints.back());
  if (!sf) return Error{"retarget: source: " + sf.error().message};
  auto tf = retarget_frame(r.target_model_, tgt, desc.target_root, legs[0]->target_joints.front(),
                           legs[0]->target_joints.back(), legs[1]->target_joints.front(), legs[1]->target_joints.back());
  if (!tf) return Error{"retarget: target: " + tf.error().message};
  r.source_frame_ = *sf;
  r.target_frame_ = *tf;
  r.target_from_source_ = normalized(tf->model_from_canonical * inverse(sf->model_from_canonical));
  const float ratio = tf->hip_height / sf->hip_height;
  r.horizontal_scale_ = desc.settings.horizontal_scale > 0.0f ? desc.settings.horizontal_scale : ratio;
  r.vertical_scale_ = desc.settings.vertical_scale > 0.0f ? desc.settings.vertical_scale : ratio;

  // Reference rotations and each target joint's source.
  r.source_reference_inverse_.resize(ns);
  for (std::size_t j = 0; j < ns; ++j) r.source_reference_inverse_[j] = inverse(rotation::from_matrix(r.source_model_[j]));
  r.target_reference_model_.resize(nt);
  for (std::size_t j = 0; j < nt; ++j) r.target_reference_model_[j] = rotation::from_matrix(r.target_model_[j]);
  r.joint_source_.assign(nt, JointSource{});
  r.target_parent_scale_.assign(nt, 1.0f);
  for (std::size_t j = 0; j < nt; ++j) {
    const JointIndex p = tgt.parents()[j];
    if (p != kNoJoint) r.target_parent_scale_[j] = glm::length(glm::vec3(r.target_model_[static_cast<std::size_t>(p)][0]));
    if (!(r.target_parent_scale_[j] > 0.0f)) r.target_parent_scale_[j] = 1.0f;
  }
  r.joint_source_[static_cast<std::size_t>(desc.target_root)] = {desc.source_root, desc.source_root, 0.0f};
  const float min_length = 1e-6f * std::max(sf->hip_height, tf->hip_height);
  for (std::size_t ci = 0; ci < desc.chains.size(); ++ci) {
    const RetargetChainPair& c = desc.chains[ci];
    float ls = 0.0f, lt = 0.0f;
    const std::vector<float> us = normalised_lengths(c.source_joints, r.source_model_, &ls);
    const std::vector<float> ut = normalised_lengths(c.target_joints, r.target_model_, &lt);
    if (c.source_joints.size() > 1 && !(ls > min_length * 1.0f))
      return Error{"retarget: chain '" + c.name + "': source bones from '" + joint_label(src, c.source_joints.front()) +
                   "' to '" + joint_label(src, c.source_joints.back()) + "' have zero length"};
    if (c.target_joints.size() > 1 && !(lt > min_length))
      return Error{"retarget: chain '" + c.name + "': target bones from '" + joint_label(tgt, c.target_joints.front()) +
                   "' to '" + joint_label(tgt, c.target_joints.back()) + "' have zero length"};
    for (std::size_t i = 0; i < c.target_joints.size(); ++i) {
      const JointIndex t = c.target_joints[i];
      if (t == desc.target_root) continue;
      JointSource js;
      js.scale = ls > 0.0f && lt > 0.0f ? lt / ls : 1.0f;
      if (c.fk == RetargetFk::kOneToOne || c.source_joints.size() == 1) {
        js.a = js.b = c.source_joints[std::min(i, c.source_joints.size() - 1)];
      } else {
        // The source segment [u_k, u_k+1] holding the target joint's u (the last one at u = 1).
        const float u = c.target_joints.size() == 1 ? 0.0f : ut[i];
        std::size_t k = 0;
        while (k + 2 < us.size() && us[k + 1] <= u) ++k;
        const float span = us[k + 1] - us[k];
        js.a = c.source_joints[k];
        js.b = c.source_joints[k + 1];
        js.t = span > 0.0f ? std::clamp((u - us[k]) / span, 0.0f, 1.0f) : 0.0f;
      }
      r.joint_source_[static_cast<std::size_t>(t)] = js;
    }
    if (c.goal != RetargetGoal::kNone) {
      IkChain ik;
      ik.chain = ci;
      ik.root = c.target_joints.front();
      ik.end = c.target_joints.back();
      // The mid joint: the inner joint whose normalised length is nearest 0.5 (the earlier on a tie).
      float best = 2.0f;
      for (std::size_t i = 1; i + 1 < c.target_joints.size(); ++i) {
        if (std::abs(ut[i] - 0.5f) < best) {
          best = std::abs(ut[i] - 0.5f);
          ik.mid = c.target_joints[i];
        }
      }
      ik.source_start = c.source_joints.front();
      ik.source_end = c.source_joints.back();
      ik.target_start = c.target_joints.front();
      ik.length_ratio = lt / ls;
      ik.target_length = lt;
      const bool leg = c.role == RetargetChainRole::kLegLeft || c.role == RetargetChainRole::kLegRight;
      ik.bend_hint = leg ? tf->forward : -tf->forward;
      if (leg) ik.knee_forward_in_root = inverse(rotation::from_matrix(r.target_model_[static_cast<std::size_t>(ik.root)])) * tf->forward;
      const glm::vec3 a = position(r.target_model_[static_cast<std::size_t>(ik.root)]),
                      b = position(r.target_model_[static_cast<std::size_t>(ik.mid)]),
                      e = position(r.target_model_[static_cast<std::size_t>(ik.end)]);
      if (!(glm::length(b - a) > min_length) || !(glm::length(e - b) > min_length))
        return Error{"retarget: chain '" + c.name + "': the target bone to or from '" + joint_label(tgt, ik.mid) +
                     "' has zero length, so two-bone IK cannot bend it"};
      r.ik_chains_.push_back(ik);
    }
  }
  const JointIndex root_parent = tgt.parents()[static_cast<std::size_t>(desc.target_root)];
  if (root_parent != kNoJoint) r.target_root_parent_inverse_ = glm::inverse(r.target_model_[static_cast<std::size_t>(root_parent)]);
  r.states_.assign(desc.chains.size(), RetargetChainState{});
  r.desc_ = std::move(desc);
  return r;
}

void Retargeter::reset() {
  for (RetargetChainState& s : states_) s = RetargetChainState{};
}

glm::vec3 Retargeter::ik_goal(const IkChain& ik, RetargetChainState& st, float dt_s) const {
  const RetargetChainPair& c = desc_.chains[ik.chain];
  const glm::vec3 end_s = position(source_model_[static_cast<std::size_t>(ik.source_end)]);
  // Source end in the source's canonical frame, from its ground point.
  const glm::vec3 d = inverse(source_frame_.model_from_canonical) * (end_s - source_frame_.ground);
  glm::vec3 live;
  if (c.goal == RetargetGoal::kGround) {
    // Height: the source end's above its ground, scaled. Across: the source end's offset from its
    // chain start, scaled, from the target chain's start (so that hips of another width keep
    // their feet under them).
    const glm::vec3 start_s = position(source_model_[static_cast<std::size_t>(ik.source_start)]);
    const glm::vec3 start_t = position(target_model_[static_cast<std::size_t>(ik.target_start)]);
    const glm::vec3 a = inverse(source_frame_.model_from_canonical) * (end_s - start_s);
    const glm::vec3 p = inverse(target_frame_.model_from_canonical) * (start_t - target_frame_.ground);
    const glm::vec3 goal_c(p.x + a.x * horizontal_scale_, d.y * vertical_scale_, p.z + a.z * horizontal_scale_);
    live = target_frame_.ground + target_frame_.model_from_canonical * goal_c;
    // No further from the target chain's start than the source end is from its own, as a fraction of
    // the chain's length: a target leg is not asked to stretch more than the source's did.
    const float reach_s = glm::length(end_s - start_s);
    const float limit = reach_s * ik.length_ratio;
    const float asked = glm::length(live - start_t);
    if (asked > limit && asked > 0.0f) live = start_t + (live - start_t) * (limit / asked);
  } else {
    const glm::vec3 start_s = position(source_model_[static_cast<std::size_t>(ik.source_start)]);
    live = position(target_model_[static_cast<std::size_t>(ik.target_start)]) +
           ik.length_ratio * (target_from_source_ * (end_s - start_s));
  }
  if (!c.contacts) {
    st.previous_source_end = end_s;
    st.has_previous = true;
    return live;
  }
  // The plant rule on the source end: low and slow (both in source hip heights).
  const float h = source_frame_.hip_height;
  float speed = 0.0f;
  if (st.has_previous && dt_s > 0.0f) {
    glm::vec3 step = end_s - st.previous_source_end;
    step -= source_frame_.up * glm::dot(step, source_frame_.up);
    speed = glm::length(step) / dt_s;
  }
  st.previous_source_end = end_s;
  st.has_previous = true;
  st.source_planted = d.y <= desc_.settings.plant_height * h && speed <= desc_.settings.plant_speed * h;

  glm::vec3 goal = live;
  if (!st.locked && st.release_left_s > 0.0f) {
    st.release_left_s = std::max(0.0f, st.release_left_s - dt_s);
    const float release = desc_.settings.release_s;
    goal = live + st.release_offset * (release > 0.0f ? smoothstep01(st.release_left_s / release) : 0.0f);
  }
  if (st.source_planted) {
    if (!st.locked) {
      st.locked = true;
      st.lock_model = goal;  // where the target end is now (continuous, also mid-release)
      st.release_left_s = 0.0f;
    }
    goal = st.lock_model;
  } else if (st.locked) {
    st.locked = false;
    st.release_offset = st.lock_model - live;
    st.release_left_s = desc_.settings.release_s;
    goal = st.lock_model;
  }
  return goal;
}

void Retargeter::retarget(std::span<const Transform> source_local, float dt_s, std::span<Transform> target_local) {
  const Skeleton& src = *desc_.source;
  const Skeleton& tgt = *desc_.target;
  local_to_model(src.parents(), source_local, source_model_);
  for (std::size_t j = 0; j < source_delta_.size(); ++j)
    source_delta_[j] = rotation::from_matrix(source_model_[j]) * source_reference_inverse_[j];

  // FK: a mapped joint's model rotation is the source offset (in the target's frame) times its
  // reference model rotation; the others keep their reference local rotation.
  const auto parents = tgt.parents();
  const glm::quat to_target = target_from_source_, from_target = inverse(target_from_source_);
  for (std::size_t j = 0; j < target_local.size(); ++j) {
    target_local[j] = desc_.target_reference_local[j];
    const JointIndex p = parents[j];
    const glm::quat parent_rotation = p == kNoJoint ? rotation::kIdentity : target_model_rotation_[static_cast<std::size_t>(p)];
    const JointSource& js = joint_source_[j];
    if (js.a == kNoJoint) {
      target_model_rotation_[j] = normalized(parent_rotation * target_local[j].rotation);
      continue;
    }
    const glm::quat& da = source_delta_[static_cast<std::size_t>(js.a)];
    const glm::quat delta = js.t > 0.0f ? slerp_shortest(da, source_delta_[static_cast<std::size_t>(js.b)], js.t) : da;
    const glm::quat model_rotation = normalized(to_target * delta * from_target * target_reference_model_[j]);
    target_model_rotation_[j] = model_rotation;
    target_local[j].rotation = normalized(inverse(parent_rotation) * model_rotation);
    // A one-to-one joint whose translation the source animates away from its reference moves the
    // target's by as much, turned into the target's frame and scaled by the chain's length ratio.
    if (js.a == js.b) {
      const auto a = static_cast<std::size_t>(js.a);
      const glm::vec3 offset = source_local[a].translation - desc_.source_reference_local[a].translation;
      if (offset != glm::vec3(0.0f)) {
        const JointIndex sp = src.parents()[a];
        const glm::vec3 offset_model = sp == kNoJoint ? offset : glm::mat3(source_model_[static_cast<std::size_t>(sp)]) * offset;
        target_local[j].translation +=
            (js.scale / target_parent_scale_[j]) * (inverse(parent_rotation) * (to_target * offset_model));
      }
    }
  }

  // The pelvis: the source's offset from its ground point, scaled, from the target's.
  const glm::vec3 root_s = position(source_model_[static_cast<std::size_t>(desc_.source_root)]);
  const glm::vec3 d = inverse(source_frame_.model_from_canonical) * (root_s - source_frame_.ground);
  const glm::vec3 root_t =
      target_frame_.ground + target_frame_.model_from_canonical *
                                 glm::vec3(d.x * horizontal_scale_, d.y * vertical_scale_, d.z * horizontal_scale_);
  target_local[static_cast<std::size_t>(desc_.target_root)].translation =
      glm::vec3(target_root_parent_inverse_ * glm::vec4(root_t, 1.0f));

  // IK toward each chain's goal; the chain end keeps its FK model rotation.
  local_to_model(parents, target_local, target_model_);
  for (const IkChain& ik : ik_chains_) {
    RetargetChainState& st = states_[ik.chain];
    st.goal_model = ik_goal(ik, st, dt_s);
    TwoBoneIkSettings settings;
    settings.weight = desc_.chains[ik.chain].ik_weight;
    if (!(settings.weight > 0.0f)) continue;
    // Bend in the FK pose's plane; a straight FK chain bends toward a pole: from the FK middle joint, its offset from the line
    // start -> end plus a tenth of the chain length along the hint (legs forward, arms back), so
    // that a straight FK chain still bends the way a knee or an elbow does.
    const glm::vec3 a = position(target_model_[static_cast<std::size_t>(ik.root)]);
    const glm::vec3 b = position(target_model_[static_cast<std::size_t>(ik.mid)]);
    const glm::vec3 c = position(target_model_[static_cast<std::size_t>(ik.end)]);
    const glm::vec3 axis = glm::length(c - a) > 0.0f ? glm::normalize(c - a) : target_frame_.up;
    const glm::vec3 perpendicular = (b - a) - axis * glm::dot(b - a, axis);
    const glm::vec3 toward = perpendicular + 0.1f * ik.target_length * ik.bend_hint;
    settings.bend = TwoBoneBend::kPlane;
    settings.pole_model = b + (glm::length(toward) > 0.0f ? ik.target_length * glm::normalize(toward) : glm::vec3(0.0f));
    // A knee bends to its forward (the thigh's, from the reference pose) even where the FK leg is
    // hyperextended (in the FK plane): otherwise the bend flips as the FK leg crosses straight.
    settings.bend_side_model = rotation::from_matrix(target_model_[static_cast<std::size_t>(ik.root)]) * ik.knee_forward_in_root;
    const auto e = static_cast<std::size_t>(ik.end);
    const glm::quat end_fk = rotation::from_matrix(target_model_[e]);
    const TwoBoneIkResult res = solve_two_bone_ik({ik.root, ik.mid, ik.end}, st.goal_model, settings, target_model_, target_local);
    target_local[e].rotation = normalized(target_local[e].rotation * inverse(res.end_rotation_model) * end_fk);
  }
}

}  // namespace sinew
