// Assimp meshes into submeshes with skins: at most four influences per vertex, renormalised, and
// unweighted vertices rigid with the mesh node (the reasons: assimp_importer.cpp's header); morph
// targets from aiAnimMesh (docs/clip-formats.md, "Morph targets from FBX and COLLADA").
#include <assimp/mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "assimp_convert.hpp"

namespace sinew::assimp_detail {
namespace {

// ---- Meshes and skins ------------------------------------------------------------------------

struct Influence {
  std::uint16_t joint;  // index into the skin's joints
  float weight;
};

// aiAnimMesh holds each target's whole shape (Assimp adds FBX's shape offsets to the base); the
// Mesh wants displacements from the base, as glTF stores them. Targets keep Assimp's order (the
// index aiMeshMorphKey::mValues names); a target that does not match the mesh moves nothing.
std::optional<Error> import_morph_targets(const aiMesh& am, int node, const std::string& where, Mesh& mesh,
                                          Asset& asset) {
  const std::size_t count = mesh.positions.size();
  for (unsigned t = 0; t < am.mNumAnimMeshes; ++t) {
    const aiAnimMesh* anim = am.mAnimMeshes[t];
    MorphTarget target;
    if (anim == nullptr) {
      mesh.morph_targets.push_back(std::move(target));
      continue;
    }
    target.name = anim->mName.C_Str();
    const std::string label = where + ": morph target " + std::to_string(t) + " " + quoted(anim->mName);
    if (anim->mNumVertices != count || anim->mVertices == nullptr) {
      asset.warnings.push_back(label + ": has " + std::to_string(anim->mNumVertices) + " positions for " +
                               std::to_string(count) + " vertices; it moves nothing");
      mesh.morph_targets.push_back(std::move(target));
      continue;
    }
    target.position_deltas.resize(count);
    for (std::size_t v = 0; v < count; ++v) {
      const glm::vec3 p = to_glm(anim->mVertices[v]);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return Error{label + ": position " + std::to_string(v) + " is not finite"};
      }
      target.position_deltas[v] = p - mesh.positions[v];
    }
    if (anim->mNormals != nullptr && mesh.normals.size() == count) {
      target.normal_deltas.resize(count);
      for (std::size_t v = 0; v < count; ++v) {
        const glm::vec3 n = to_glm(anim->mNormals[v]);
        target.normal_deltas[v] = std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) ? n - mesh.normals[v] : glm::vec3(0.0f);
      }
    }
    mesh.morph_targets.push_back(std::move(target));
  }
  if (!mesh.morph_targets.empty()) {
    // Assimp's aiAnimMesh::mWeight is not the file's current weight (FBX: 1 for a channel's only
    // shape), so the defaults are 0; clips' morph channels animate them.
    mesh.morph_weights.assign(mesh.morph_targets.size(), 0.0f);
    mesh.morph_track = static_cast<std::uint32_t>(node);
  }
  return std::nullopt;
}

}  // namespace

std::optional<Error> import_mesh(const aiScene& scene, const aiMesh& am, int node, const NodeTable& table,
                                 const JointMap& map, const std::string& path, Asset& asset) {
  const std::string where = path + ": mesh " + quoted(am.mName);
  const JointIndex node_joint = map.joint_of_node[static_cast<std::size_t>(node)];
  Mesh mesh;
  mesh.name = am.mName.length > 0 ? am.mName.C_Str() : table.nodes[static_cast<std::size_t>(node)].node->mName.C_Str();
  const std::size_t count = am.mNumVertices;
  if (am.mVertices == nullptr || count == 0) {
    asset.warnings.push_back(where + ": has no vertices; skipped");
    return std::nullopt;
  }
  mesh.positions.resize(count);
  for (std::size_t v = 0; v < count; ++v) mesh.positions[v] = to_glm(am.mVertices[v]);
  if (am.mNormals != nullptr) {
    mesh.normals.resize(count);
    for (std::size_t v = 0; v < count; ++v) mesh.normals[v] = to_glm(am.mNormals[v]);
  }
  if (am.mTextureCoords[0] != nullptr) {
    mesh.uv0.resize(count);
    for (std::size_t v = 0; v < count; ++v) mesh.uv0[v] = {am.mTextureCoords[0][v].x, am.mTextureCoords[0][v].y};
  }
  std::size_t skipped_faces = 0;
  for (unsigned f = 0; f < am.mNumFaces; ++f) {
    const aiFace& face = am.mFaces[f];
    if (face.mNumIndices != 3) {
      ++skipped_faces;
      continue;
    }
    for (unsigned i = 0; i < 3; ++i) {
      if (face.mIndices[i] >= count) return Error{where + ": face " + std::to_string(f) + " has an index out of range"};
      mesh.indices.push_back(face.mIndices[i]);
    }
  }
  if (skipped_faces > 0) asset.warnings.push_back(where + ": " + std::to_string(skipped_faces) + " point / line faces skipped");
  if (mesh.indices.empty()) {
    asset.warnings.push_back(where + ": has no triangles; skipped");
    return std::nullopt;
  }
  if (auto e = import_morph_targets(am, node, where, mesh, asset)) return e;
  const int material = am.mMaterialIndex < scene.mNumMaterials ? static_cast<int>(am.mMaterialIndex) : -1;
  mesh.submeshes.push_back({0, static_cast<std::uint32_t>(mesh.indices.size()), material});

  if (am.mNumBones == 0) {
    mesh.rigid_joint = node_joint;
    asset.meshes.push_back(std::move(mesh));
    return std::nullopt;
  }
  // Vertices are in the mesh node's space and aiBone::mOffsetMatrix takes them into the bone's
  // space at bind time, so model[bone] * offset lands them in model space, as Skin expects.
  Skin skin;
  skin.name = mesh.name;
  std::vector<std::vector<Influence>> per_vertex(count);
  for (unsigned b = 0; b < am.mNumBones; ++b) {
    const aiBone& bone = *am.mBones[b];
    const int bone_node = table.real_node(bone.mName.C_Str());
    if (bone_node < 0 || map.joint_of_node[static_cast<std::size_t>(bone_node)] == kNoJoint) {
      return Error{where + ": bone " + quoted(bone.mName) + " names no node of the scene"};
    }
    if (!finite(bone.mOffsetMatrix)) return Error{where + ": bone " + quoted(bone.mName) + " has a non-finite offset matrix"};
    const auto k = static_cast<std::uint16_t>(skin.joints.size());
    skin.joints.push_back(map.joint_of_node[static_cast<std::size_t>(bone_node)]);
    skin.inverse_bind.push_back(flush_tiny(to_glm(bone.mOffsetMatrix)));
    for (unsigned w = 0; w < bone.mNumWeights; ++w) {
      const aiVertexWeight& vw = bone.mWeights[w];
      if (vw.mVertexId >= count) {
        return Error{where + ": bone " + quoted(bone.mName) + " weights vertex " + std::to_string(vw.mVertexId) +
                     " of " + std::to_string(count)};
      }
      if (!std::isfinite(vw.mWeight) || vw.mWeight < 0.0f) {
        return Error{where + ": bone " + quoted(bone.mName) + " has a weight that is negative or not finite"};
      }
      if (vw.mWeight > 0.0f) per_vertex[vw.mVertexId].push_back({k, vw.mWeight});
    }
  }
  InfluenceSet set;
  set.joints.assign(count, glm::u16vec4(0));
  set.weights.assign(count, glm::vec4(0.0f));
  std::size_t over_limit = 0, unweighted = 0;
  std::uint16_t rigid_slot = 0;
  for (std::size_t v = 0; v < count; ++v) {
    std::vector<Influence>& inf = per_vertex[v];
    if (inf.empty()) {
      // Keep it rigid with the mesh node: that joint, whose model matrix is the mesh's, with an
      // identity inverse bind (vertices are already in the mesh node's space).
      if (unweighted++ == 0) {
        rigid_slot = static_cast<std::uint16_t>(skin.joints.size());
        skin.joints.push_back(node_joint);
        skin.inverse_bind.emplace_back(1.0f);
      }
      set.joints[v][0] = rigid_slot;
      set.weights[v][0] = 1.0f;
      continue;
    }
    if (inf.size() > kMaxInfluences) ++over_limit;
    std::stable_sort(inf.begin(), inf.end(), [](const Influence& x, const Influence& y) { return x.weight > y.weight; });
    const std::size_t n = std::min(kMaxInfluences, inf.size());
    float sum = 0.0f;
    for (std::size_t c = 0; c < n; ++c) sum += inf[c].weight;
    for (std::size_t c = 0; c < n; ++c) {
      set.joints[v][static_cast<glm::length_t>(c)] = inf[c].joint;
      set.weights[v][static_cast<glm::length_t>(c)] = inf[c].weight / sum;
    }
  }
  if (over_limit > 0) {
    asset.warnings.push_back(where + ": " + std::to_string(over_limit) + " vertices had more than 4 influences; kept the 4 largest, renormalised");
  }
  if (unweighted > 0) {
    asset.warnings.push_back(where + ": " + std::to_string(unweighted) + " vertices have no bone weight; kept rigid with node " +
                             quoted(table.nodes[static_cast<std::size_t>(node)].node->mName));
  }
  mesh.influences.push_back(std::move(set));
  mesh.skin = static_cast<int>(asset.skins.size());
  asset.skins.push_back(std::move(skin));
  asset.meshes.push_back(std::move(mesh));
  return std::nullopt;
}

}  // namespace sinew::assimp_detail
