// See assimp_scene_check.hpp.
#include "assimp_scene_check.hpp"

#include <assimp/scene.h>

#include <utility>

namespace sinew::assimp_detail {
namespace {

std::string quoted(const aiString& s) { return "'" + std::string(s.C_Str()) + "'"; }

}  // namespace

std::optional<Error> check_scene(const aiScene& scene, const std::string& path, const ImportLimits& limits) {
  auto missing = [&](const std::string& what) { return Error{path + ": " + what + " is missing (Assimp gave a count without data)"}; };
  if (scene.mNumMeshes > 0 && scene.mMeshes == nullptr) return missing("the mesh list");
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (mesh == nullptr) return missing("mesh " + std::to_string(m));
    const std::string where = "mesh " + quoted(mesh->mName);
    if (mesh->mNumVertices > 0 && mesh->mVertices == nullptr) return missing(where + "'s vertex array");
    if (mesh->mNumFaces > 0 && mesh->mFaces == nullptr) return missing(where + "'s face array");
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      if (mesh->mFaces[f].mNumIndices > 0 && mesh->mFaces[f].mIndices == nullptr) return missing(where + "'s face " + std::to_string(f));
    }
    if (mesh->mNumBones > 0 && mesh->mBones == nullptr) return missing(where + "'s bone list");
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      if (bone == nullptr) return missing(where + "'s bone " + std::to_string(b));
      if (bone->mNumWeights > 0 && bone->mWeights == nullptr) return missing(where + "'s bone " + quoted(bone->mName) + " weights");
    }
  }
  if (scene.mNumMaterials > 0 && scene.mMaterials == nullptr) return missing("the material list");
  for (unsigned m = 0; m < scene.mNumMaterials; ++m) {
    if (scene.mMaterials[m] == nullptr) return missing("material " + std::to_string(m));
  }
  if (scene.mNumAnimations > 0 && scene.mAnimations == nullptr) return missing("the animation list");
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation* anim = scene.mAnimations[a];
    if (anim == nullptr) return missing("animation " + std::to_string(a));
    if (anim->mNumChannels > 0 && anim->mChannels == nullptr) return missing("animation " + quoted(anim->mName) + "'s channels");
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      const aiNodeAnim* ch = anim->mChannels[c];
      if (ch == nullptr) return missing("animation " + quoted(anim->mName) + " channel " + std::to_string(c));
      const std::string where = "animation " + quoted(anim->mName) + " channel " + quoted(ch->mNodeName);
      const std::pair<unsigned, const void*> lists[3] = {
          {ch->mNumPositionKeys, ch->mPositionKeys}, {ch->mNumRotationKeys, ch->mRotationKeys}, {ch->mNumScalingKeys, ch->mScalingKeys}};
      for (const auto& [count, keys] : lists) {
        if (count > 0 && keys == nullptr) return missing(where + "'s keys");
        if (count > limits.max_keys) {
          return Error{path + ": " + where + " has " + std::to_string(count) + " keys, more than " + std::to_string(limits.max_keys) +
                       " (limit max_keys)"};
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace sinew::assimp_detail
