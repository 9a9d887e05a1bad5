// Assimp animations into clips: channels as LINEAR tracks in seconds, FBX pivot helpers folded
// (the reasons: assimp_importer.cpp's header).
#include <assimp/anim.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "assimp_convert.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew::assimp_detail {
namespace {

// ---- Clips -----------------------------------------------------------------------------------

struct ClipContext {
  const std::string& path;
  std::string where;  // "FILE: animation 'NAME'"
  double ticks_per_second;
};

std::string channel_where(const ClipContext& ctx, const aiNodeAnim& ch) {
  return ctx.where + " channel " + quoted(ch.mNodeName);
}

template <typename Key>
std::optional<Error> check_key_times(const ClipContext& ctx, const aiNodeAnim& ch, const Key* keys, unsigned count,
                                     const char* what) {
  for (unsigned k = 0; k < count; ++k) {
    if (!std::isfinite(keys[k].mTime)) {
      return Error{channel_where(ctx, ch) + ": " + what + " key " + std::to_string(k) + " has a non-finite time"};
    }
    if (!std::isfinite(static_cast<float>(keys[k].mTime / ctx.ticks_per_second))) {
      return Error{channel_where(ctx, ch) + ": " + what + " key " + std::to_string(k) + " is at " + std::to_string(keys[k].mTime) +
                   " ticks, beyond float seconds at " + std::to_string(ctx.ticks_per_second) + " ticks per second"};
    }
    if (k > 0 && keys[k].mTime < keys[k - 1].mTime) {
      return Error{channel_where(ctx, ch) + ": " + what + " key times decrease at key " + std::to_string(k)};
    }
  }
  return std::nullopt;
}

std::optional<Error> check_channel(const ClipContext& ctx, const aiNodeAnim& ch) {
  if (auto e = check_key_times(ctx, ch, ch.mPositionKeys, ch.mNumPositionKeys, "position")) return e;
  if (auto e = check_key_times(ctx, ch, ch.mRotationKeys, ch.mNumRotationKeys, "rotation")) return e;
  if (auto e = check_key_times(ctx, ch, ch.mScalingKeys, ch.mNumScalingKeys, "scaling")) return e;
  auto bad = [&](const char* what, unsigned k) {
    return Error{channel_where(ctx, ch) + ": " + what + " key " + std::to_string(k) + " is not finite"};
  };
  auto finite3 = [](const aiVector3D& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  for (unsigned k = 0; k < ch.mNumPositionKeys; ++k) {
    if (!finite3(ch.mPositionKeys[k].mValue)) return bad("position", k);
  }
  for (unsigned k = 0; k < ch.mNumScalingKeys; ++k) {
    if (!finite3(ch.mScalingKeys[k].mValue)) return bad("scaling", k);
  }
  for (unsigned k = 0; k < ch.mNumRotationKeys; ++k) {
    const aiQuaternion& q = ch.mRotationKeys[k].mValue;
    if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return bad("rotation", k);
    if (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z < 1e-12f) {
      return Error{channel_where(ctx, ch) + ": rotation key " + std::to_string(k) + " is a zero quaternion"};
    }
  }
  return std::nullopt;
}

float seconds(const ClipContext& ctx, double ticks) { return static_cast<float>(ticks / ctx.ticks_per_second); }


// Key times in seconds and values in glm of one Assimp key list (aiVectorKey or aiQuatKey).
template <typename Key>
auto keys_to_glm(const ClipContext& ctx, const Key* keys, unsigned count, std::vector<float>& times) {
  times.clear();
  std::vector<decltype(to_glm(keys[0].mValue))> values;
  for (unsigned k = 0; k < count; ++k) {
    times.push_back(seconds(ctx, keys[k].mTime));
    values.push_back(to_glm(keys[k].mValue));
  }
  return values;
}

// One channel's keys as LINEAR tracks of `joint`, unchanged.
void add_channel(const ClipContext& ctx, const aiNodeAnim& ch, JointIndex joint, ClipBuilder& builder) {
  std::vector<float> times;
  if (ch.mNumPositionKeys > 0) {
    const auto values = keys_to_glm(ctx, ch.mPositionKeys, ch.mNumPositionKeys, times);
    builder.add_translation(joint, Interpolation::kLinear, times, values);
  }
  if (ch.mNumRotationKeys > 0) {
    const auto values = keys_to_glm(ctx, ch.mRotationKeys, ch.mNumRotationKeys, times);
    builder.add_rotation(joint, Interpolation::kLinear, times, values);
  }
  if (ch.mNumScalingKeys > 0) {
    const auto values = keys_to_glm(ctx, ch.mScalingKeys, ch.mNumScalingKeys, times);
    builder.add_scale(joint, Interpolation::kLinear, times, values);
  }
}

// Linear interpolation of a key list at `ticks`, clamped at the ends (keys sorted).
template <typename Key, typename Mix>
auto sample_keys(const Key* keys, unsigned count, double ticks, Mix mix) {
  if (ticks <= keys[0].mTime || count == 1) return keys[0].mValue;
  if (ticks >= keys[count - 1].mTime) return keys[count - 1].mValue;
  const Key* hi = std::upper_bound(keys, keys + count, ticks, [](double t, const Key& k) { return t < k.mTime; });
  const Key* lo = hi - 1;
  const double span = hi->mTime - lo->mTime;
  const float u = span > 0.0 ? static_cast<float>((ticks - lo->mTime) / span) : 0.0f;
  return mix(lo->mValue, hi->mValue, u);
}

// A node's local matrix at `ticks`: its channel's value where it has keys, else its static value.
glm::mat4 channel_local(const aiNodeAnim* ch, const aiMatrix4x4& fallback, double ticks) {
  if (ch == nullptr) return to_glm(fallback);
  const Transform rest = transform_from_matrix(to_glm(fallback));
  auto lerp3 = [](const aiVector3D& a, const aiVector3D& b, float u) { return a + (b - a) * u; };
  Transform t = rest;
  if (ch->mNumPositionKeys > 0) t.translation = to_glm(sample_keys(ch->mPositionKeys, ch->mNumPositionKeys, ticks, lerp3));
  if (ch->mNumScalingKeys > 0) t.scale = to_glm(sample_keys(ch->mScalingKeys, ch->mNumScalingKeys, ticks, lerp3));
  if (ch->mNumRotationKeys > 0) {
    auto slerp = [](const aiQuaternion& a, const aiQuaternion& b, float u) {
      const glm::quat q = slerp_shortest(glm::normalize(to_glm(a)), glm::normalize(to_glm(b)), u);
      return aiQuaternion(q.w, q.x, q.y, q.z);
    };
    t.rotation = glm::normalize(to_glm(sample_keys(ch->mRotationKeys, ch->mNumRotationKeys, ticks, slerp)));
  }
  return matrix_from_transform(t);
}

// The joint of `node` when helpers above it are animated: the product of the chain (helpers, then
// the node itself), each link replaced by its channel, resampled at the union of all key times.
void add_folded_chain(const ClipContext& ctx, const NodeTable& table, const std::vector<int>& chain,
                      const std::vector<const aiNodeAnim*>& channels, JointIndex joint, ClipBuilder& builder) {
  std::vector<double> ticks;
  for (const aiNodeAnim* ch : channels) {
    if (ch == nullptr) continue;
    for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) ticks.push_back(ch->mPositionKeys[k].mTime);
    for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) ticks.push_back(ch->mRotationKeys[k].mTime);
    for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) ticks.push_back(ch->mScalingKeys[k].mTime);
  }
  std::sort(ticks.begin(), ticks.end());
  ticks.erase(std::unique(ticks.begin(), ticks.end()), ticks.end());
  if (ticks.empty()) return;
  std::vector<float> times;
  std::vector<glm::vec3> translations, scales;
  std::vector<glm::quat> rotations;
  for (double t : ticks) {
    glm::mat4 m(1.0f);
    for (std::size_t i = 0; i < chain.size(); ++i) {
      m = m * channel_local(channels[i], table.nodes[static_cast<std::size_t>(chain[i])].node->mTransformation, t);
    }
    const Transform tr = transform_from_matrix(m);
    times.push_back(seconds(ctx, t));
    translations.push_back(tr.translation);
    rotations.push_back(tr.rotation);
    scales.push_back(tr.scale);
  }
  builder.add_translation(joint, Interpolation::kLinear, times, translations);
  builder.add_rotation(joint, Interpolation::kLinear, times, rotations);
  builder.add_scale(joint, Interpolation::kLinear, times, scales);
}

// The table node a morph channel names: COLLADA gives the node's name, FBX the model's name then
// "*" and the geometry's index within the model (every mesh of the node takes the channel).
int morph_channel_node(const NodeTable& table, const std::string& name) {
  const int exact = table.find(name);
  if (exact >= 0) return exact;
  const std::size_t star = name.rfind('*');
  if (star == std::string::npos || star + 1 == name.size()) return -1;
  for (std::size_t i = star + 1; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return -1;
  }
  return table.find(name.substr(0, star));
}

// One aiMeshMorphAnim as a LINEAR weights track of its node's meshes (docs/clip-formats.md,
// "Morph targets from FBX and COLLADA"): a key per aiMeshMorphKey at mTime ticks, every target
// the key does not name at 0. Returns false (with a warning) when it targets no morphed mesh.
std::optional<Error> add_morph_channel(const ClipContext& ctx, const aiScene& scene, const NodeTable& table,
                                       const aiMeshMorphAnim& ch, ClipBuilder& builder, Asset& asset) {
  const std::string where = ctx.where + " morph channel " + quoted(ch.mName);
  const int node = morph_channel_node(table, ch.mName.C_Str());
  std::uint32_t targets = 0;
  if (node >= 0) {
    const aiNode& n = *table.nodes[static_cast<std::size_t>(node)].node;
    for (unsigned k = 0; k < n.mNumMeshes; ++k) {
      if (n.mMeshes[k] < scene.mNumMeshes && scene.mMeshes[n.mMeshes[k]] != nullptr) {
        targets = std::max(targets, scene.mMeshes[n.mMeshes[k]]->mNumAnimMeshes);
      }
    }
  }
  if (targets == 0) {
    asset.warnings.push_back(where + ": names no node with morph targets; skipped");
    return std::nullopt;
  }
  if (ch.mNumKeys == 0 || ch.mKeys == nullptr) return std::nullopt;
  std::vector<float> times, values(static_cast<std::size_t>(ch.mNumKeys) * targets, 0.0f);
  for (unsigned k = 0; k < ch.mNumKeys; ++k) {
    const aiMeshMorphKey& key = ch.mKeys[k];
    const std::string at = where + ": key " + std::to_string(k);
    if (!std::isfinite(key.mTime) || !std::isfinite(seconds(ctx, key.mTime))) return Error{at + " has a time that is not finite"};
    if (k > 0 && key.mTime < ch.mKeys[k - 1].mTime) return Error{at + ": key times decrease"};
    times.push_back(seconds(ctx, key.mTime));
    for (unsigned i = 0; i < key.mNumValuesAndWeights; ++i) {
      if (key.mValues == nullptr || key.mWeights == nullptr) break;
      if (key.mValues[i] >= targets) {
        return Error{at + " names morph target " + std::to_string(key.mValues[i]) + " of " + std::to_string(targets)};
      }
      const auto weight = static_cast<float>(key.mWeights[i]);
      if (!std::isfinite(weight)) return Error{at + ": a weight is not finite"};
      values[static_cast<std::size_t>(k) * targets + key.mValues[i]] = weight;
    }
  }
  builder.add_weights(static_cast<std::uint32_t>(node), targets, Interpolation::kLinear, times, values);
  return std::nullopt;
}

}  // namespace

std::optional<Error> import_clips(const aiScene& scene, const NodeTable& table, const JointMap& map,
                                  const std::string& path, bool is_bvh, Asset& asset) {
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation& anim = *scene.mAnimations[a];
    const double tps = anim.mTicksPerSecond > 0.0 && std::isfinite(anim.mTicksPerSecond) ? anim.mTicksPerSecond
                                                                                          : kDefaultTicksPerSecond;
    ClipContext ctx{path, path + ": animation " + quoted(anim.mName), tps};
    ClipBuilder builder(anim.mName.C_Str());
    // Channels per real node: its own and those of the helpers above it.
    std::map<int, std::vector<const aiNodeAnim*>> by_node;
    float last_key_s = 0.0f;
    for (unsigned c = 0; c < anim.mNumChannels; ++c) {
      const aiNodeAnim* ch = anim.mChannels[c];
      if (auto e = check_channel(ctx, *ch)) return e;
      if (ch->mNumPositionKeys > 0) last_key_s = std::max(last_key_s, seconds(ctx, ch->mPositionKeys[ch->mNumPositionKeys - 1].mTime));
      if (ch->mNumRotationKeys > 0) last_key_s = std::max(last_key_s, seconds(ctx, ch->mRotationKeys[ch->mNumRotationKeys - 1].mTime));
      if (ch->mNumScalingKeys > 0) last_key_s = std::max(last_key_s, seconds(ctx, ch->mScalingKeys[ch->mNumScalingKeys - 1].mTime));
      const int node = table.real_node(ch->mNodeName.C_Str());
      if (node < 0 || map.joint_of_node[static_cast<std::size_t>(node)] == kNoJoint) {
        asset.warnings.push_back(channel_where(ctx, *ch) + ": targets no node of the scene; skipped");
        continue;
      }
      by_node[node].push_back(ch);
    }
    for (const auto& [node, channels] : by_node) {
      const JointIndex joint = map.joint_of_node[static_cast<std::size_t>(node)];
      const std::vector<int>& helpers = map.helpers_above[static_cast<std::size_t>(node)];
      const aiNodeAnim* own = nullptr;
      bool helper_animated = false;
      for (const aiNodeAnim* ch : channels) {
        if (table.find(ch->mNodeName.C_Str()) == node) {
          if (own != nullptr) {
            asset.warnings.push_back(channel_where(ctx, *ch) + ": a second channel for the node; skipped");
            continue;
          }
          own = ch;
        } else {
          helper_animated = true;
        }
      }
      if (!helper_animated) {
        // Assimp bakes the node's whole local transform (pre/post rotation included) into a
        // channel on the real node, so the channel replaces the folded rest transform.
        if (own != nullptr) add_channel(ctx, *own, joint, builder);
        continue;
      }
      std::vector<int> chain = helpers;
      chain.push_back(node);
      std::vector<const aiNodeAnim*> chain_channels(chain.size(), nullptr);
      for (const aiNodeAnim* ch : channels) {
        const int target = table.find(ch->mNodeName.C_Str());
        auto it = std::find(chain.begin(), chain.end(), target);
        if (it == chain.end()) {
          return Error{channel_where(ctx, *ch) + ": animates an FBX pivot helper that is not above node " +
                       quoted(table.nodes[static_cast<std::size_t>(node)].node->mName)};
        }
        chain_channels[static_cast<std::size_t>(it - chain.begin())] = ch;
      }
      add_folded_chain(ctx, table, chain, chain_channels, joint, builder);
    }
    if (std::isfinite(anim.mDuration) && anim.mDuration > 0.0) builder.extend_duration(seconds(ctx, anim.mDuration));
    if (is_bvh && anim.mNumChannels > 0) builder.extend_duration(last_key_s + static_cast<float>(1.0 / tps));
    for (unsigned c = 0; c < anim.mNumMorphMeshChannels; ++c) {
      if (anim.mMorphMeshChannels[c] == nullptr) continue;
      if (auto e = add_morph_channel(ctx, scene, table, *anim.mMorphMeshChannels[c], builder, asset)) return e;
    }
    if (anim.mNumMeshChannels > 0) asset.warnings.push_back(ctx.where + ": mesh (vertex animation) channels are not imported");
    auto clip = std::move(builder).build(asset.skeleton.joint_count());
    if (!clip) return Error{ctx.where + ": " + clip.error().message};
    asset.clips.push_back(std::move(clip.value()));
  }
  return std::nullopt;
}

}  // namespace sinew::assimp_detail
