// Mirroring a pose across a model plane (mirror.hpp; docs/pose-operations.md, "Mirror").
#include "sinew/runtime/mirror.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace sinew {
namespace {

bool is_lower(char c) { return c >= 'a' && c <= 'z'; }
bool is_upper(char c) { return c >= 'A' && c <= 'Z'; }
bool is_letter(char c) { return is_lower(c) || is_upper(c); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_separator(char c) { return c == '_' || c == '.' || c == ' ' || c == '-' || c == ':'; }

struct Word {
  std::string_view from;
  std::string_view to;
};
constexpr std::array<Word, 6> kWords{{{"Left", "Right"}, {"Right", "Left"}, {"left", "right"},
                                      {"right", "left"}, {"LEFT", "RIGHT"}, {"RIGHT", "LEFT"}}};

// `word` at `at` of `name` starts a word part: at the start of the name, after a character that
// is not a letter, or (for "Left", "Right", "LEFT", "RIGHT") after a lowercase letter or a digit.
bool is_word_part(std::string_view name, std::size_t at, std::string_view word) {
  if (name.compare(at, word.size(), word) != 0) return false;
  if (at == 0) return true;
  const char before = name[at - 1];
  return !is_letter(before) || (is_upper(word[0]) && (is_lower(before) || is_digit(before)));
}

// Rule 1: every Left/Right word part swapped.
std::string swap_words(std::string_view name) {
  std::string out;
  out.reserve(name.size() + 4);
  for (std::size_t i = 0; i < name.size();) {
    bool swapped = false;
    for (const Word& w : kWords) {
      if (is_word_part(name, i, w.from)) {
        out += w.to;
        i += w.from.size();
        swapped = true;
        break;
      }
    }
    if (!swapped) out += name[i++];
  }
  return out;
}

char other_side(char c) {
  switch (c) {
    case 'L': return 'R';
    case 'R': return 'L';
    case 'l': return 'r';
    case 'r': return 'l';
    default: return c;
  }
}
bool is_side_letter(char c) { return c == 'L' || c == 'R' || c == 'l' || c == 'r'; }

// Rule 2: every one-letter side token between separators (or the ends) swapped.
std::string swap_tokens(std::string_view name) {
  std::string out(name);
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (!is_side_letter(name[i])) continue;
    const bool starts = i == 0 || is_separator(name[i - 1]);
    const bool ends = i + 1 == name.size() || is_separator(name[i + 1]);
    if (starts && ends) out[i] = other_side(name[i]);
  }
  return out;
}

// Rule 3: a trailing capital L/R after a lowercase letter or a digit swapped.
std::string swap_suffix(std::string_view name) {
  std::string out(name);
  const std::size_t n = name.size();
  if (n >= 2 && (name[n - 1] == 'L' || name[n - 1] == 'R') && (is_lower(name[n - 2]) || is_digit(name[n - 2]))) {
    out[n - 1] = other_side(name[n - 1]);
  }
  return out;
}

glm::vec3 plane_normal(MirrorAxis axis) {
  switch (axis) {
    case MirrorAxis::kX: return {1.0f, 0.0f, 0.0f};
    case MirrorAxis::kY: return {0.0f, 1.0f, 0.0f};
    case MirrorAxis::kZ: return {0.0f, 0.0f, 1.0f};
  }
  return {1.0f, 0.0f, 0.0f};
}

}  // namespace

glm::quat nearest_axis_rotation(const glm::quat& q) {
  // The 24 rotations, as one quaternion each (w, x, y, z): the 4 of one component 1, the 8 of
  // (1, +-1, +-1, +-1) / 2, the 12 of two components +-1/sqrt(2), the first with the sign +.
  constexpr float kHalf = 0.5f;
  constexpr float kRoot = 0.70710678118654752f;
  const std::array<float, 4> c{q.w, q.x, q.y, q.z};
  std::array<float, 4> best{1.0f, 0.0f, 0.0f, 0.0f};
  float best_dot = -1.0f;
  const auto consider = [&](const std::array<float, 4>& r) {
    const float d = std::abs(c[0] * r[0] + c[1] * r[1] + c[2] * r[2] + c[3] * r[3]);
    if (d > best_dot) {
      best_dot = d;
      best = r;
    }
  };
  for (std::size_t a = 0; a < 4; ++a) {
    std::array<float, 4> r{};
    r[a] = 1.0f;
    consider(r);
  }
  for (int signs = 0; signs < 8; ++signs) {
    consider({kHalf, (signs & 4) != 0 ? -kHalf : kHalf, (signs & 2) != 0 ? -kHalf : kHalf, (signs & 1) != 0 ? -kHalf : kHalf});
  }
  for (std::size_t a = 0; a < 4; ++a) {
    for (std::size_t b = a + 1; b < 4; ++b) {
      for (const float sign : {1.0f, -1.0f}) {
        std::array<float, 4> r{};
        r[a] = kRoot;
        r[b] = sign * kRoot;
        consider(r);
      }
    }
  }
  return glm::quat(best[0], best[1], best[2], best[3]);
}

std::string mirrored_joint_name(std::string_view name) {
  if (std::string words = swap_words(name); words != name) return words;
  if (std::string tokens = swap_tokens(name); tokens != name) return tokens;
  return swap_suffix(name);
}

static bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return is_upper(c) ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

Result<std::vector<JointIndex>> mirror_counterparts(const Skeleton& skeleton,
                                                   std::span<const std::pair<std::string, std::string>> pairs) {
  const std::size_t n = skeleton.joint_count();
  std::vector<JointIndex> counterpart(n);
  for (std::size_t j = 0; j < n; ++j) counterpart[j] = static_cast<JointIndex>(j);
  const auto names = skeleton.names();
  // The joints named `name` in joint order; when there are none, those whose names equal it
  // ignoring ASCII case. Set-up only: quadratic in the joints is fine for skeletons.
  std::vector<JointIndex> found;
  const auto named = [&](std::string_view name) {
    found.clear();
    for (std::size_t k = 0; k < n; ++k) {
      if (names[k] == name) found.push_back(static_cast<JointIndex>(k));
    }
    if (!found.empty()) return;
    for (std::size_t k = 0; k < n; ++k) {
      if (equal_ignoring_case(names[k], name)) found.push_back(static_cast<JointIndex>(k));
    }
  };
  // Joint j, the i-th of its name, pairs with the i-th joint of its mirrored name.
  for (std::size_t j = 0; j < n; ++j) {
    const std::string other = mirrored_joint_name(names[j]);
    if (other == names[j]) continue;
    std::size_t occurrence = 0;
    for (std::size_t k = 0; k < j; ++k) occurrence += names[k] == names[j] ? 1 : 0;
    named(other);
    if (occurrence < found.size()) counterpart[j] = found[occurrence];
  }
  // Kept only when mutual.
  for (std::size_t j = 0; j < n; ++j) {
    if (counterpart[static_cast<std::size_t>(counterpart[j])] != static_cast<JointIndex>(j)) {
      counterpart[j] = static_cast<JointIndex>(j);
    }
  }
  // Explicit pairs: two different joints each, each joint in one pair at most.
  constexpr std::size_t kUnpaired = static_cast<std::size_t>(-1);
  std::vector<std::size_t> pair_of(n, kUnpaired);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const std::string* side_names[2] = {&pairs[p].first, &pairs[p].second};
    JointIndex joints[2] = {kNoJoint, kNoJoint};
    for (std::size_t side = 0; side < 2; ++side) {
      const std::string where = "pairs/" + std::to_string(p) + "/" + std::to_string(side);
      const JointIndex j = skeleton.find(*side_names[side]);
      if (j == kNoJoint) return Error{where + ": unknown joint '" + *side_names[side] + "'"};
      if (side == 1 && j == joints[0]) return Error{where + ": the pair names joint '" + *side_names[side] + "' twice"};
      const auto u = static_cast<std::size_t>(j);
      if (pair_of[u] != kUnpaired) {
        return Error{where + ": joint '" + *side_names[side] + "' is already in pair " + std::to_string(pair_of[u])};
      }
      pair_of[u] = p;
      joints[side] = j;
    }
    // Each joint leaves its derived partner (who mirrors onto itself), then the two pair up.
    for (const JointIndex j : joints) {
      const auto partner = static_cast<std::size_t>(counterpart[static_cast<std::size_t>(j)]);
      counterpart[partner] = static_cast<JointIndex>(partner);
    }
    counterpart[static_cast<std::size_t>(joints[0])] = joints[1];
    counterpart[static_cast<std::size_t>(joints[1])] = joints[0];
  }
  return counterpart;
}

glm::vec3 mirror_vector(const glm::vec3& v, MirrorAxis axis) {
  const glm::vec3 n = plane_normal(axis);
  return v - 2.0f * glm::dot(v, n) * n;
}

// S R(u, angle) S = R(S u, -angle): the quaternion (w, v) becomes (w, -S v).
glm::quat mirror_rotation(const glm::quat& q, MirrorAxis axis) {
  const glm::vec3 v = -mirror_vector(glm::vec3(q.x, q.y, q.z), axis);
  return glm::quat(q.w, v.x, v.y, v.z);
}

MirrorRig make_mirror_rig(const Skeleton& skeleton, std::span<const JointIndex> counterpart, MirrorAxis axis) {
  const std::size_t n = skeleton.joint_count();
  const auto parents = skeleton.parents();
  const auto rest = skeleton.rest_local();
  std::vector<glm::quat> model_rest(n);
  for (std::size_t j = 0; j < n; ++j) {
    const JointIndex p = parents[j];
    model_rest[j] = glm::normalize(p == kNoJoint ? rest[j].rotation : model_rest[static_cast<std::size_t>(p)] * rest[j].rotation);
  }
  MirrorRig rig;
  rig.axis = axis;
  rig.counterpart.assign(counterpart.begin(), counterpart.end());
  rig.rest_correction.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const glm::quat mirrored = mirror_rotation(model_rest[static_cast<std::size_t>(counterpart[j])], axis);
    rig.rest_correction[j] = nearest_axis_rotation(glm::normalize(glm::conjugate(mirrored) * model_rest[j]));
  }
  return rig;
}

void mirror_pose(const MirrorRig& rig, std::span<const JointIndex> parents, std::span<const Transform> in,
                 std::span<Transform> model_in, std::span<Transform> model_out, std::span<Transform> out) {
  const std::size_t n = rig.counterpart.size();
  // The input in model space: position, rotation and the product of local scales.
  for (std::size_t j = 0; j < n; ++j) {
    const JointIndex p = parents[j];
    if (p == kNoJoint) {
      model_in[j] = in[j];
      continue;
    }
    const Transform& parent = model_in[static_cast<std::size_t>(p)];
    model_in[j].translation = parent.translation + parent.rotation * (parent.scale * in[j].translation);
    model_in[j].rotation = parent.rotation * in[j].rotation;
    model_in[j].scale = parent.scale * in[j].scale;
  }
  // Each joint from its counterpart: position reflected, rotation reflected then corrected by
  // the rest; its local scale (held here until the pass below) the counterpart's.
  for (std::size_t j = 0; j < n; ++j) {
    const auto c = static_cast<std::size_t>(rig.counterpart[j]);
    model_out[j].translation = mirror_vector(model_in[c].translation, rig.axis);
    model_out[j].rotation = glm::normalize(mirror_rotation(model_in[c].rotation, rig.axis) * rig.rest_correction[j]);
    model_out[j].scale = in[c].scale;
  }
  // Back to local transforms, parents first; model_out's scales become model scales as it goes.
  for (std::size_t j = 0; j < n; ++j) {
    const glm::vec3 local_scale = model_out[j].scale;
    const JointIndex p = parents[j];
    if (p == kNoJoint) {
      out[j] = model_out[j];
      continue;
    }
    const Transform& parent = model_out[static_cast<std::size_t>(p)];
    const glm::quat to_parent = glm::conjugate(parent.rotation);
    const glm::vec3 offset = to_parent * (model_out[j].translation - parent.translation);
    glm::vec3 t;
    for (int a = 0; a < 3; ++a) t[a] = parent.scale[a] != 0.0f ? offset[a] / parent.scale[a] : 0.0f;
    out[j].translation = t;
    out[j].rotation = glm::normalize(to_parent * model_out[j].rotation);
    out[j].scale = local_scale;
    model_out[j].scale = parent.scale * local_scale;
  }
}

}  // namespace sinew
