// Binary glTF 2.0 out through tinygltf's writer (docs/retargeting.md, "glTF output"): node j is
// skeleton joint j, then one node per skinned or unattached mesh; one buffer; images as PNG in
// buffer views (stb_image_write).
#include "sinew/import/gltf_writer.hpp"

#include <tiny_gltf.h>

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <utility>

#include "sinew/runtime/pose_ops.hpp"

namespace sinew {
namespace {

constexpr int kArrayBuffer = 34962;         // bufferView.target
constexpr int kElementArrayBuffer = 34963;  // bufferView.target

class GlbBuilder {
 public:
  explicit GlbBuilder(tinygltf::Model& model) : model_(model) {}

  // A buffer view over a copy of `bytes`, 4-byte aligned (every component here is 4 bytes or a
  // u16vec4, so every accessor stays aligned).
  // `stride`: the element size of vertex data, which glTF wants stated when several accessors
  // (one per primitive) share the view; 0 for other data.
  int view(const void* data, std::size_t bytes, int target, std::size_t stride = 0) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bin_.size();
    v.byteLength = bytes;
    v.target = target;
    v.byteStride = stride;
    const auto* p = static_cast<const unsigned char*>(data);
    bin_.insert(bin_.end(), p, p + bytes);
    model_.bufferViews.push_back(std::move(v));
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  int accessor(int view, std::size_t byte_offset, int component_type, std::size_t count, int type,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.byteOffset = byte_offset;
    a.componentType = component_type;
    a.count = count;
    a.type = type;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    model_.accessors.push_back(std::move(a));
    return static_cast<int>(model_.accessors.size() - 1);
  }

  // Float data of `components` per element, with min/max when `bounds`.
  int floats(const float* data, std::size_t count, int components, int type, bool bounds, int target = kArrayBuffer) {
    const int v = view(data, count * static_cast<std::size_t>(components) * sizeof(float), target);
    std::vector<double> lo, hi;
    if (bounds && count > 0) {
      lo.assign(static_cast<std::size_t>(components), std::numeric_limits<double>::infinity());
      hi.assign(static_cast<std::size_t>(components), -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < count; ++i)
        for (std::size_t c = 0; c < static_cast<std::size_t>(components); ++c) {
          const double x = data[i * static_cast<std::size_t>(components) + c];
          lo[c] = std::min(lo[c], x);
          hi[c] = std::max(hi[c], x);
        }
    }
    return accessor(v, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, count, type, std::move(lo), std::move(hi));
  }

  std::vector<unsigned char> take() && { return std::move(bin_); }

 private:
  tinygltf::Model& model_;
  std::vector<unsigned char> bin_;
};

// Joints that import_gltf keeps only through a skin or a rigid mesh: the skins' joints, rigid
// mesh joints, and their ancestors (gltf_importer.cpp, select_nodes).
std::vector<bool> kept_by_import(const Asset& asset) {
  const Skeleton& s = asset.skeleton;
  std::vector<bool> keep(s.joint_count(), false);
  auto with_ancestors = [&](JointIndex j) {
    for (; j != kNoJoint && !keep[static_cast<std::size_t>(j)]; j = s.parents()[static_cast<std::size_t>(j)])
      keep[static_cast<std::size_t>(j)] = true;
  };
  for (const Skin& skin : asset.skins)
    for (JointIndex j : skin.joints) with_ancestors(j);
  for (const Mesh& m : asset.meshes)
    if (m.skin < 0 && m.rigid_joint != kNoJoint) with_ancestors(m.rigid_joint);
  return keep;
}

void png_append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* p = static_cast<const unsigned char*>(data);
  out->insert(out->end(), p, p + size);
}

const char* interpolation_name(Interpolation i) {
  switch (i) {
    case Interpolation::kStep: return "STEP";
    case Interpolation::kCubicSpline: return "CUBICSPLINE";
    case Interpolation::kLinear: break;
  }
  return "LINEAR";
}

// The vertex range of each submesh: import_gltf appends each primitive's vertices after the ones
// before, so a mesh read from glTF has its submeshes on disjoint consecutive ranges, and writing
// each primitive over its own range reads back the same arrays. Empty when the ranges overlap or
// leave vertices out (then every primitive takes all vertices, which reads back duplicated).
std::vector<std::pair<std::uint32_t, std::uint32_t>> split_ranges(const Mesh& m, const std::vector<Submesh>& submeshes) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;
  std::uint32_t next = 0;
  for (const Submesh& sm : submeshes) {
    if (sm.index_count == 0) return {};
    std::uint32_t lo = std::numeric_limits<std::uint32_t>::max(), hi = 0;
    for (std::uint32_t i = sm.first_index; i < sm.first_index + sm.index_count; ++i) lo = std::min(lo, m.indices[i]), hi = std::max(hi, m.indices[i]);
    if (lo != next) return {};
    ranges.emplace_back(lo, hi + 1);
    next = hi + 1;
  }
  if (next != m.positions.size()) return {};
  return ranges;
}

std::optional<Error> write_mesh(const Asset& asset, std::size_t mi, GlbBuilder& b, tinygltf::Model& model,
                                const std::string& path, std::vector<std::string>& notes) {
  const Mesh& m = asset.meshes[mi];
  const std::size_t nv = m.positions.size();
  const std::string where = path + ": mesh " + std::to_string(mi) + " '" + m.name + "'";
  if (!m.normals.empty() && m.normals.size() != nv) return Error{where + ": normals and positions differ in count"};
  if (!m.uv0.empty() && m.uv0.size() != nv) return Error{where + ": uv0 and positions differ in count"};
  for (std::size_t i = 0; i < m.indices.size(); ++i)
    if (m.indices[i] >= nv) return Error{where + ": index " + std::to_string(i) + " names vertex " + std::to_string(m.indices[i]) + " of " + std::to_string(nv)};
  if (m.skin >= 0)
    for (std::size_t s = 0; s < m.influences.size(); ++s)
      if (m.influences[s].joints.size() != nv || m.influences[s].weights.size() != nv)
        return Error{where + ": influence set " + std::to_string(s) + " is not one per vertex"};
  for (const MorphTarget& t : m.morph_targets)
    if ((!t.position_deltas.empty() && t.position_deltas.size() != nv) || (!t.normal_deltas.empty() && t.normal_deltas.size() != nv))
      return Error{where + ": morph target '" + t.name + "' is not one delta per vertex"};
  std::vector<Submesh> submeshes = m.submeshes;
  if (submeshes.empty()) submeshes.push_back({0, static_cast<std::uint32_t>(m.indices.size()), -1});
  for (const Submesh& sm : submeshes)
    if (std::size_t{sm.first_index} + sm.index_count > m.indices.size()) return Error{where + ": a submesh runs past the indices"};
  auto ranges = split_ranges(m, submeshes);
  if (ranges.empty()) {
    if (submeshes.size() > 1) notes.push_back(where + ": submeshes share vertices: every primitive holds all " + std::to_string(nv) + " (read back duplicated)");
    ranges.assign(submeshes.size(), {0u, static_cast<std::uint32_t>(nv)});
  }

  // One buffer view per vertex array; accessors per primitive over its range.
  const int pos_view = b.view(m.positions.data(), nv * sizeof(glm::vec3), kArrayBuffer, sizeof(glm::vec3));
  const int nrm_view = m.normals.empty() ? -1 : b.view(m.normals.data(), nv * sizeof(glm::vec3), kArrayBuffer, sizeof(glm::vec3));
  const int uv_view = m.uv0.empty() ? -1 : b.view(m.uv0.data(), nv * sizeof(glm::vec2), kArrayBuffer, sizeof(glm::vec2));
  std::vector<std::pair<int, int>> influence_views;  // joints, weights
  if (m.skin >= 0)
    for (const InfluenceSet& set : m.influences)
      influence_views.emplace_back(b.view(set.joints.data(), nv * sizeof(glm::u16vec4), kArrayBuffer, sizeof(glm::u16vec4)),
                                   b.view(set.weights.data(), nv * sizeof(glm::vec4), kArrayBuffer, sizeof(glm::vec4)));
  std::vector<std::pair<int, int>> morph_views;  // positions, normals
  for (const MorphTarget& t : m.morph_targets)
    morph_views.emplace_back(t.position_deltas.empty() ? -1 : b.view(t.position_deltas.data(), nv * sizeof(glm::vec3), kArrayBuffer, sizeof(glm::vec3)),
                             t.normal_deltas.empty() ? -1 : b.view(t.normal_deltas.data(), nv * sizeof(glm::vec3), kArrayBuffer, sizeof(glm::vec3)));
  auto vec3_bounds = [](const glm::vec3* p, std::size_t n, std::vector<double>& lo, std::vector<double>& hi) {
    lo.assign(3, std::numeric_limits<double>::infinity());
    hi.assign(3, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], double(p[i][c])), hi[c] = std::max(hi[c], double(p[i][c]));
  };

  tinygltf::Mesh gm;
  gm.name = m.name;
  for (std::size_t si = 0; si < submeshes.size(); ++si) {
    const Submesh& sm = submeshes[si];
    const auto [first, end] = ranges[si];
    const std::size_t count = end - first;
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    p.material = sm.material >= 0 && static_cast<std::size_t>(sm.material) < asset.materials.size() ? sm.material : -1;
    std::vector<double> lo, hi;
    vec3_bounds(m.positions.data() + first, count, lo, hi);
    p.attributes["POSITION"] = b.accessor(pos_view, first * sizeof(glm::vec3), TINYGLTF_COMPONENT_TYPE_FLOAT, count, TINYGLTF_TYPE_VEC3, lo, hi);
    // A primitive without normals reads back as zero normals: all-zero ones are left out again (a
    // zero NORMAL is not valid glTF).
    const bool zero_normals = nrm_view >= 0 && std::all_of(m.normals.begin() + first, m.normals.begin() + end, [](const glm::vec3& n) { return n == glm::vec3(0.0f); });
    if (nrm_view >= 0 && !zero_normals) p.attributes["NORMAL"] = b.accessor(nrm_view, first * sizeof(glm::vec3), TINYGLTF_COMPONENT_TYPE_FLOAT, count, TINYGLTF_TYPE_VEC3);
    if (uv_view >= 0) p.attributes["TEXCOORD_0"] = b.accessor(uv_view, first * sizeof(glm::vec2), TINYGLTF_COMPONENT_TYPE_FLOAT, count, TINYGLTF_TYPE_VEC2);
    for (std::size_t s = 0; s < influence_views.size(); ++s) {
      p.attributes["JOINTS_" + std::to_string(s)] =
          b.accessor(influence_views[s].first, first * sizeof(glm::u16vec4), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, count, TINYGLTF_TYPE_VEC4);
      p.attributes["WEIGHTS_" + std::to_string(s)] =
          b.accessor(influence_views[s].second, first * sizeof(glm::vec4), TINYGLTF_COMPONENT_TYPE_FLOAT, count, TINYGLTF_TYPE_VEC4);
    }
    for (std::size_t t = 0; t < morph_views.size(); ++t) {
      std::map<std::string, int> target;
      if (morph_views[t].first >= 0) {
        vec3_bounds(m.morph_targets[t].position_deltas.data() + first, count, lo, hi);
        target["POSITION"] = b.accessor(morph_views[t].first, first * sizeof(glm::vec3), TINYGLTF_COMPONENT_TYPE_FLOAT, count, TINYGLTF_TYPE_VEC3, lo, hi);
      }
      if (morph_views[t].second >= 0)
        target["NORMAL"] = b.accessor(morph_views[t].second, first * sizeof(glm::vec3), TINYGLTF_COMPONENT_TYPE_FLOAT, count, TINYGLTF_TYPE_VEC3);
      p.targets.push_back(std::move(target));
    }
    if (sm.index_count > 0) {
      std::vector<std::uint32_t> local(m.indices.begin() + sm.first_index, m.indices.begin() + sm.first_index + sm.index_count);
      std::uint32_t ilo = std::numeric_limits<std::uint32_t>::max(), ihi = 0;
      for (std::uint32_t& i : local) {
        i -= first;
        ilo = std::min(ilo, i);
        ihi = std::max(ihi, i);
      }
      const int iv = b.view(local.data(), local.size() * sizeof(std::uint32_t), kElementArrayBuffer);
      p.indices = b.accessor(iv, 0, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, local.size(), TINYGLTF_TYPE_SCALAR, {double(ilo)}, {double(ihi)});
    }
    gm.primitives.push_back(std::move(p));
  }
  if (!m.morph_targets.empty()) {
    gm.weights.assign(m.morph_targets.size(), 0.0);
    for (std::size_t t = 0; t < m.morph_weights.size() && t < gm.weights.size(); ++t) gm.weights[t] = m.morph_weights[t];
    tinygltf::Value::Array names;
    for (const MorphTarget& t : m.morph_targets) names.emplace_back(t.name);
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(std::move(names));
    gm.extras = tinygltf::Value(std::move(extras));
  }
  model.meshes.push_back(std::move(gm));
  return std::nullopt;
}

}  // namespace

Result<GltfWriteResult> write_glb(const std::filesystem::path& file, const Asset& asset) {
  const std::string path = file.string();
  const Skeleton& s = asset.skeleton;
  const std::size_t nj = s.joint_count();
  GltfWriteResult result;
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Sinew";
  GlbBuilder b(model);

  // Nodes 0 .. nj-1: the joints, their rest as TRS.
  for (std::size_t j = 0; j < nj; ++j) {
    tinygltf::Node n;
    n.name = s.names()[j];
    const Transform& t = s.rest_local()[j];
    n.translation = {t.translation.x, t.translation.y, t.translation.z};
    n.rotation = {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
    n.scale = {t.scale.x, t.scale.y, t.scale.z};
    for (JointIndex c : s.children(static_cast<JointIndex>(j))) n.children.push_back(static_cast<int>(c));
    model.nodes.push_back(std::move(n));
  }
  std::vector<int> scene_roots;
  for (JointIndex r : s.roots()) scene_roots.push_back(static_cast<int>(r));

  // Skins, and one more for joints no skin or rigid mesh keeps (so that they read back).
  std::vector<Skin> skins = asset.skins;
  {
    const std::vector<bool> keep = kept_by_import(asset);
    std::vector<glm::mat4> rest_model(nj);
    local_to_model(s.parents(), s.rest_local(), rest_model);
    Skin extra;
    extra.name = "sinew_unskinned_joints";
    for (std::size_t j = 0; j < nj; ++j)
      if (!keep[j]) {
        extra.joints.push_back(static_cast<JointIndex>(j));
        extra.inverse_bind.push_back(glm::inverse(rest_model[j]));
      }
    if (!extra.joints.empty()) {
      result.notes.push_back(path + ": " + std::to_string(extra.joints.size()) + " joints in no skin are listed in an extra skin '" + extra.name + "'");
      skins.push_back(std::move(extra));
    }
  }
  for (std::size_t k = 0; k < skins.size(); ++k) {
    const Skin& skin = skins[k];
    if (skin.inverse_bind.size() != skin.joints.size()) return Error{path + ": skin " + std::to_string(k) + ": inverse binds and joints differ in count"};
    tinygltf::Skin gs;
    gs.name = skin.name;
    for (JointIndex j : skin.joints) {
      if (j == kNoJoint || static_cast<std::size_t>(j) >= nj) return Error{path + ": skin " + std::to_string(k) + " names joint " + std::to_string(j) + ", which does not exist"};
      gs.joints.push_back(static_cast<int>(j));
    }
    if (!skin.joints.empty()) gs.inverseBindMatrices = b.floats(&skin.inverse_bind[0][0][0], skin.joints.size(), 16, TINYGLTF_TYPE_MAT4, false, 0);
    model.skins.push_back(std::move(gs));
  }

  // Meshes: a skinned or unattached one on a node of its own at the scene root, a rigid one on its
  // joint's node (or a child node of it when the joint carries a mesh already).
  std::vector<int> mesh_node(asset.meshes.size(), -1);
  for (std::size_t mi = 0; mi < asset.meshes.size(); ++mi) {
    const Mesh& m = asset.meshes[mi];
    if (m.positions.empty()) continue;
    if (m.skin >= 0 && static_cast<std::size_t>(m.skin) >= asset.skins.size()) return Error{path + ": mesh '" + m.name + "' names skin " + std::to_string(m.skin) + ", which does not exist"};
    if (auto e = write_mesh(asset, mi, b, model, path, result.notes)) return *e;
    const int gmesh = static_cast<int>(model.meshes.size() - 1);
    const bool on_joint = m.skin < 0 && m.rigid_joint != kNoJoint && static_cast<std::size_t>(m.rigid_joint) < nj;
    if (on_joint && model.nodes[static_cast<std::size_t>(m.rigid_joint)].mesh < 0) {
      model.nodes[static_cast<std::size_t>(m.rigid_joint)].mesh = gmesh;
      mesh_node[mi] = static_cast<int>(m.rigid_joint);
      continue;
    }
    tinygltf::Node n;
    n.name = m.name;
    n.mesh = gmesh;
    n.skin = m.skin;
    model.nodes.push_back(std::move(n));
    const int node = static_cast<int>(model.nodes.size() - 1);
    mesh_node[mi] = node;
    if (on_joint) {
      model.nodes[static_cast<std::size_t>(m.rigid_joint)].children.push_back(node);
      result.notes.push_back(path + ": mesh '" + m.name + "' shares joint '" + s.names()[static_cast<std::size_t>(m.rigid_joint)] +
                             "' with another mesh: on a child node of it (one more joint when read back)");
    } else {
      scene_roots.push_back(node);
    }
  }

  // Materials and images.
  for (std::size_t i = 0; i < asset.images.size(); ++i) {
    const Image& img = asset.images[i];
    tinygltf::Image gi;
    gi.name = img.name;
    gi.mimeType = "image/png";
    std::vector<unsigned char> png;
    if (img.width > 0 && img.height > 0 && img.rgba8.size() == std::size_t(img.width) * std::size_t(img.height) * 4 &&
        stbi_write_png_to_func(png_append, &png, img.width, img.height, 4, img.rgba8.data(), img.width * 4) != 0) {
      gi.bufferView = b.view(png.data(), png.size(), 0);
    } else {
      result.notes.push_back(path + ": image " + std::to_string(i) + " '" + img.name + "' has no pixels: written as a 1x1 white PNG");
      const unsigned char white[4] = {255, 255, 255, 255};
      stbi_write_png_to_func(png_append, &png, 1, 1, 4, white, 4);
      gi.bufferView = b.view(png.data(), png.size(), 0);
    }
    model.images.push_back(std::move(gi));
    tinygltf::Texture tex;
    tex.source = static_cast<int>(i);
    model.textures.push_back(tex);
  }
  for (const Material& mat : asset.materials) {
    tinygltf::Material gm;
    gm.name = mat.name;
    gm.pbrMetallicRoughness.baseColorFactor = {mat.base_color_factor.x, mat.base_color_factor.y, mat.base_color_factor.z, mat.base_color_factor.w};
    gm.pbrMetallicRoughness.metallicFactor = 0.0;  // Sinew keeps base colour only: a plain, rough surface
    gm.pbrMetallicRoughness.roughnessFactor = 1.0;
    if (mat.base_color_texture >= 0 && static_cast<std::size_t>(mat.base_color_texture) < asset.images.size())
      gm.pbrMetallicRoughness.baseColorTexture.index = mat.base_color_texture;
    gm.doubleSided = mat.double_sided;
    if (mat.base_color_factor.w < 1.0f) gm.alphaMode = "BLEND";
    model.materials.push_back(std::move(gm));
  }

  // Clips: one animation each; key times shared between tracks with the same keys.
  for (std::size_t ci = 0; ci < asset.clips.size(); ++ci) {
    const Clip& clip = asset.clips[ci];
    tinygltf::Animation anim;
    anim.name = clip.name();
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> inputs;
    float last_key = 0.0f;
    auto input = [&](std::uint32_t offset, std::uint32_t count) {
      auto it = inputs.find({offset, count});
      if (it != inputs.end()) return it->second;
      const float* t = clip.times().data() + offset;
      last_key = std::max(last_key, t[count - 1]);
      const int a = b.floats(t, count, 1, TINYGLTF_TYPE_SCALAR, true, 0);
      inputs.emplace(std::make_pair(offset, count), a);
      return a;
    };
    for (const JointTrack& t : clip.joint_tracks()) {
      if (t.key_count == 0 || t.joint == kNoJoint || static_cast<std::size_t>(t.joint) >= nj) continue;
      const std::size_t values = std::size_t{t.key_count} * (t.interpolation == Interpolation::kCubicSpline ? 3 : 1);
      tinygltf::AnimationSampler sampler;
      sampler.input = input(t.times_offset, t.key_count);
      sampler.interpolation = interpolation_name(t.interpolation);
      if (t.target == TrackTarget::kRotation) {
        std::vector<float> q(values * 4);
        for (std::size_t k = 0; k < values; ++k) {
          const glm::quat& v = clip.quat_values()[t.values_offset + k];
          q[k * 4] = v.x, q[k * 4 + 1] = v.y, q[k * 4 + 2] = v.z, q[k * 4 + 3] = v.w;
        }
        sampler.output = b.floats(q.data(), values, 4, TINYGLTF_TYPE_VEC4, false, 0);
      } else {
        sampler.output = b.floats(&clip.vec3_values()[t.values_offset].x, values, 3, TINYGLTF_TYPE_VEC3, false, 0);
      }
      anim.samplers.push_back(sampler);
      tinygltf::AnimationChannel ch;
      ch.sampler = static_cast<int>(anim.samplers.size() - 1);
      ch.target_node = static_cast<int>(t.joint);
      ch.target_path = t.target == TrackTarget::kRotation ? "rotation" : t.target == TrackTarget::kTranslation ? "translation" : "scale";
      anim.channels.push_back(ch);
    }
    for (const WeightsTrack& w : clip.weights_tracks()) {
      int node = -1;
      for (std::size_t mi = 0; mi < asset.meshes.size(); ++mi)
        if (asset.meshes[mi].morph_track == w.mesh && asset.meshes[mi].morph_targets.size() == w.weight_count) node = mesh_node[mi];
      if (node < 0 || w.key_count == 0) {
        result.notes.push_back(path + ": clip '" + clip.name() + "': a morph-weight track of no written mesh is left out");
        continue;
      }
      const std::size_t values = std::size_t{w.key_count} * w.weight_count * (w.interpolation == Interpolation::kCubicSpline ? 3 : 1);
      tinygltf::AnimationSampler sampler;
      sampler.input = input(w.times_offset, w.key_count);
      sampler.interpolation = interpolation_name(w.interpolation);
      sampler.output = b.floats(clip.weight_values().data() + w.values_offset, values, 1, TINYGLTF_TYPE_SCALAR, false, 0);
      anim.samplers.push_back(sampler);
      tinygltf::AnimationChannel ch;
      ch.sampler = static_cast<int>(anim.samplers.size() - 1);
      ch.target_node = node;
      ch.target_path = "weights";
      anim.channels.push_back(ch);
    }
    if (anim.channels.empty()) {
      result.notes.push_back(path + ": clip '" + clip.name() + "' animates nothing and is left out (a glTF animation needs a channel)");
      continue;
    }
    if (clip.duration_s() > last_key)
      result.notes.push_back(path + ": clip '" + clip.name() + "' lasts " + std::to_string(clip.duration_s()) + " s, past its last key at " +
                             std::to_string(last_key) + " s: glTF ends it at the last key");
    model.animations.push_back(std::move(anim));
  }

  tinygltf::Scene scene;
  scene.nodes = scene_roots;
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;
  tinygltf::Buffer buffer;
  buffer.data = std::move(b).take();
  model.buffers.push_back(std::move(buffer));

  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) return Error{path + ": cannot open for writing"};
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true)) return Error{path + ": tinygltf could not write the file"};
  out.flush();
  if (!out) return Error{path + ": write failed"};
  result.bytes = static_cast<std::size_t>(out.tellp());
  return result;
}

}  // namespace sinew
