#include "gltf_mesh_import.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "image_decode.hpp"

namespace sinew::gltf {
namespace {

// Triangle list indices for a primitive mode, or empty for points and lines.
std::vector<std::uint32_t> triangle_list(int mode, const std::vector<std::uint32_t>& idx) {
  std::vector<std::uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES || mode == -1) {
    out.assign(idx.begin(), idx.end() - static_cast<std::ptrdiff_t>(idx.size() % 3));
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t i = 2; i < idx.size(); ++i) {
      if (i % 2 == 0) out.insert(out.end(), {idx[i - 2], idx[i - 1], idx[i]});
      else out.insert(out.end(), {idx[i - 1], idx[i - 2], idx[i]});
    }
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (std::size_t i = 2; i < idx.size(); ++i) out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
  }
  return out;
}

std::optional<Error> append_primitive(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                      const std::string& where, std::size_t skin_joint_count,
                                      ReadContext& reads, Mesh& mesh) {
  auto attr = [&](const char* name) {
    auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
  };
  if (attr("POSITION") < 0) return Error{where + ": has no POSITION attribute"};
  auto positions = read_floats(model, attr("POSITION"), 3, where + " POSITION", reads);
  if (!positions) return positions.error();
  const std::size_t count = positions->size() / 3;
  const std::size_t base = mesh.positions.size();
  for (std::size_t v = 0; v < count; ++v) mesh.positions.push_back(glm::make_vec3(&(*positions)[3 * v]));
  auto fill = [&](const char* name, int comps, auto& dst, auto make) -> std::optional<Error> {
    dst.resize(base);
    if (attr(name) >= 0) {
      auto data = read_floats(model, attr(name), comps, where + " " + name, reads);
      if (!data) return data.error();
      if (data->size() != count * static_cast<std::size_t>(comps)) {
        return Error{where + ": " + name + " has a different count than POSITION"};
      }
      for (std::size_t v = 0; v < count; ++v) dst.push_back(make(&(*data)[static_cast<std::size_t>(comps) * v]));
    } else {
      dst.resize(base + count);
    }
    return std::nullopt;
  };
  if (auto e = fill("NORMAL", 3, mesh.normals, [](const float* p) { return glm::make_vec3(p); })) return e;
  // Morph targets (glTF 2.0 §3.7.2.2): every primitive of a mesh has the same number of targets;
  // a displacement array that some primitive has gets zeros for the primitives without it.
  if (prim.targets.size() != mesh.morph_targets.size()) {
    return Error{where + ": has " + std::to_string(prim.targets.size()) + " morph targets, the mesh's first primitive " +
                 std::to_string(mesh.morph_targets.size()) + " (every primitive must have the same number)"};
  }
  for (std::size_t t = 0; t < prim.targets.size(); ++t) {
    MorphTarget& target = mesh.morph_targets[t];
    for (const auto& [semantic, accessor] : prim.targets[t]) {
      const bool is_position = semantic == "POSITION";
      if (!is_position && semantic != "NORMAL") continue;  // TANGENT: Sinew does not use tangents
      std::vector<glm::vec3>& deltas = is_position ? target.position_deltas : target.normal_deltas;
      const std::string what = where + " targets[" + std::to_string(t) + "]." + semantic;
      auto data = read_floats(model, accessor, 3, what, reads);
      if (!data) return data.error();
      if (data->size() != 3 * count) return Error{what + ": has a different count than POSITION"};
      deltas.resize(base, glm::vec3(0.0f));
      for (std::size_t v = 0; v < count; ++v) {
        const glm::vec3 d = glm::make_vec3(&(*data)[3 * v]);
        if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) {
          return Error{what + ": displacement of vertex " + std::to_string(v) + " is not finite"};
        }
        deltas.push_back(d);
      }
    }
    for (std::vector<glm::vec3>* deltas : {&target.position_deltas, &target.normal_deltas}) {
      if (!deltas->empty()) deltas->resize(base + count, glm::vec3(0.0f));
    }
  }
  if (auto e = fill("TEXCOORD_0", 2, mesh.uv0, [](const float* p) { return glm::make_vec2(p); })) return e;
  for (std::size_t set = 0;; ++set) {
    const std::string jn = "JOINTS_" + std::to_string(set), wn = "WEIGHTS_" + std::to_string(set);
    if (attr(jn.c_str()) < 0 || attr(wn.c_str()) < 0) break;
    auto joints = read_uints(model, attr(jn.c_str()), 4, where + " " + jn, reads);
    if (!joints) return joints.error();
    auto weights = read_floats(model, attr(wn.c_str()), 4, where + " " + wn, reads);
    if (!weights) return weights.error();
    if (joints->size() != 4 * count || weights->size() != 4 * count) {
      return Error{where + ": " + jn + "/" + wn + " count differs from POSITION"};
    }
    if (mesh.influences.size() <= set) {
      mesh.influences.resize(set + 1);
    }
    InfluenceSet& is = mesh.influences[set];
    is.joints.resize(base, glm::u16vec4(0));
    is.weights.resize(base, glm::vec4(0.0f));
    for (std::size_t v = 0; v < count; ++v) {
      glm::u16vec4 j;
      glm::vec4 w = glm::make_vec4(&(*weights)[4 * v]);
      for (int c = 0; c < 4; ++c) {
        const std::uint32_t ji = (*joints)[4 * v + static_cast<std::size_t>(c)];
        if (!std::isfinite(w[c])) return Error{where + ": " + wn + " of vertex " + std::to_string(v) + " is not finite"};
        if (ji >= skin_joint_count) {
          if (w[c] != 0.0f) {
            return Error{where + ": " + jn + " of vertex " + std::to_string(v) + " is joint " + std::to_string(ji) +
                         " but the skin has " + std::to_string(skin_joint_count) + " joints"};
          }
          j[c] = 0;
        } else {
          j[c] = static_cast<std::uint16_t>(ji);
        }
      }
      is.joints.push_back(j);
      is.weights.push_back(w);
    }
  }
  for (InfluenceSet& is : mesh.influences) {  // sets this primitive lacks: zero weights
    is.joints.resize(base + count, glm::u16vec4(0));
    is.weights.resize(base + count, glm::vec4(0.0f));
  }
  std::vector<std::uint32_t> idx;
  if (prim.indices >= 0) {
    auto data = read_uints(model, prim.indices, 1, where + " indices", reads);
    if (!data) return data.error();
    idx = std::move(data.value());
    for (std::uint32_t i : idx) {
      if (i >= count) return Error{where + ": index " + std::to_string(i) + " is out of range (" + std::to_string(count) + " vertices)"};
    }
  } else {
    idx.resize(count);
    for (std::size_t i = 0; i < count; ++i) idx[i] = static_cast<std::uint32_t>(i);
  }
  std::vector<std::uint32_t> tris = triangle_list(prim.mode, idx);
  Submesh sub{static_cast<std::uint32_t>(mesh.indices.size()), static_cast<std::uint32_t>(tris.size()), prim.material};
  for (std::uint32_t i : tris) mesh.indices.push_back(static_cast<std::uint32_t>(base) + i);
  if (sub.index_count > 0) mesh.submeshes.push_back(sub);
  return std::nullopt;
}

// Default morph weights (node.weights, else mesh.weights, else zeros), target names from
// mesh.extras.targetNames (a common exporter convention), and the track that animates them:
// animation channels with path "weights" target the node (WeightsTrack::mesh = node index).
std::optional<Error> import_morph_weights(const tinygltf::Node& node, std::size_t node_index, const tinygltf::Mesh& gmesh,
                                          std::size_t mesh_index, const std::string& path, Mesh& mesh) {
  const std::size_t targets = mesh.morph_targets.size();
  if (targets == 0) return std::nullopt;
  const bool from_node = !node.weights.empty();
  const std::vector<double>& weights = from_node ? node.weights : gmesh.weights;
  const std::string owner = from_node ? index_name("nodes", node_index, node.name) : index_name("meshes", mesh_index, gmesh.name);
  if (!weights.empty() && weights.size() != targets) {
    return Error{path + ": " + owner + ".weights has " + std::to_string(weights.size()) + " values for " +
                 std::to_string(targets) + " morph targets"};
  }
  mesh.morph_weights.assign(targets, 0.0f);
  for (std::size_t t = 0; t < weights.size(); ++t) {
    if (!std::isfinite(weights[t])) return Error{path + ": " + owner + ".weights[" + std::to_string(t) + "] is not finite"};
    mesh.morph_weights[t] = static_cast<float>(weights[t]);
  }
  if (gmesh.extras.IsObject() && gmesh.extras.Has("targetNames")) {
    const tinygltf::Value& names = gmesh.extras.Get("targetNames");
    if (names.IsArray()) {
      for (std::size_t t = 0; t < targets && t < names.ArrayLen(); ++t) {
        if (names.Get(static_cast<int>(t)).IsString()) mesh.morph_targets[t].name = names.Get(static_cast<int>(t)).Get<std::string>();
      }
    }
  }
  mesh.morph_track = static_cast<std::uint32_t>(node_index);
  return std::nullopt;
}

}  // namespace

std::optional<Error> import_meshes(const tinygltf::Model& model, const NodeMap& map, const std::string& path,
                                   ReadContext& reads, Asset& asset) {
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const tinygltf::Node& node = model.nodes[n];
    if (node.mesh < 0) continue;
    const std::string node_where = path + ": " + index_name("nodes", n, node.name);
    if (static_cast<std::size_t>(node.mesh) >= model.meshes.size()) {
      return Error{node_where + ": mesh " + std::to_string(node.mesh) + " does not exist"};
    }
    if (node.skin >= 0 && static_cast<std::size_t>(node.skin) >= model.skins.size()) {
      return Error{node_where + ": skin " + std::to_string(node.skin) + " does not exist"};
    }
    const tinygltf::Mesh& gmesh = model.meshes[static_cast<std::size_t>(node.mesh)];
    Mesh mesh;
    mesh.name = gmesh.name.empty() ? node.name : gmesh.name;
    mesh.skin = node.skin;
    mesh.rigid_joint = node.skin >= 0 ? kNoJoint : map.joint_of_node[n];
    const std::size_t skin_joints = node.skin >= 0 ? model.skins[static_cast<std::size_t>(node.skin)].joints.size() : 0;
    if (!gmesh.primitives.empty()) mesh.morph_targets.resize(gmesh.primitives[0].targets.size());
    for (std::size_t p = 0; p < gmesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = gmesh.primitives[p];
      if (prim.material >= 0 && static_cast<std::size_t>(prim.material) >= model.materials.size()) {
        return Error{node_where + ": primitive " + std::to_string(p) + " names material " + std::to_string(prim.material) + ", which does not exist"};
      }
      const std::string where = path + ": " + index_name("meshes", static_cast<std::size_t>(node.mesh), gmesh.name) +
                                ".primitives[" + std::to_string(p) + "]";
      if (auto e = append_primitive(model, prim, where, node.skin >= 0 ? skin_joints : 65536, reads, mesh)) return e;
    }
    if (auto e = import_morph_weights(node, n, gmesh, static_cast<std::size_t>(node.mesh), path, mesh)) return e;
    if (node.skin >= 0 && mesh.influences.empty()) {
      asset.warnings.push_back(node_where + ": has a skin but no JOINTS_0/WEIGHTS_0; drawn unskinned");
      mesh.skin = -1;
      mesh.rigid_joint = map.joint_of_node[n];
    }
    asset.meshes.push_back(std::move(mesh));
  }
  return std::nullopt;
}

void import_materials(const tinygltf::Model& model, const std::string& path, const ImportLimits& limits, Asset& asset) {
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& gimage = model.images[i];
    const std::string label = index_name("images", i, gimage.uri.empty() ? gimage.name : gimage.uri);
    Image image;
    image.name = gimage.uri.empty() ? (gimage.name.empty() ? label : gimage.name) : gimage.uri;
    if (gimage.image.empty()) {
      asset.warnings.push_back(path + ": " + label + ": image data missing (file not found?); drawn with the fallback texture");
    } else if (auto decoded = decode_image(gimage.image.data(), gimage.image.size(), limits.max_image_pixels)) {
      image.width = decoded->width;
      image.height = decoded->height;
      image.rgba8 = std::move(decoded->rgba8);
    } else {
      asset.warnings.push_back(path + ": " + label + ": cannot decode (" + decoded.error().message +
                               "); drawn with the fallback texture");
    }
    asset.images.push_back(std::move(image));
  }
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& gm = model.materials[i];
    Material m;
    m.name = gm.name;
    const auto& f = gm.pbrMetallicRoughness.baseColorFactor;
    if (f.size() == 4) m.base_color_factor = glm::vec4(glm::make_vec4(f.data()));
    const int tex = gm.pbrMetallicRoughness.baseColorTexture.index;
    if (tex >= 0 && static_cast<std::size_t>(tex) < model.textures.size()) {
      const int source = model.textures[static_cast<std::size_t>(tex)].source;
      if (source >= 0 && static_cast<std::size_t>(source) < asset.images.size()) m.base_color_texture = source;
      else asset.warnings.push_back(path + ": " + index_name("materials", i, gm.name) + ": base colour texture has no image");
    } else if (tex >= 0) {
      asset.warnings.push_back(path + ": " + index_name("materials", i, gm.name) + ": texture " + std::to_string(tex) + " does not exist");
    }
    m.double_sided = gm.doubleSided;
    asset.materials.push_back(std::move(m));
  }
}

}  // namespace sinew::gltf
