// Reading a .gltf / .glb file into a tinygltf::Model with every size from the file checked first:
// the file and each external buffer or image against ImportLimits::max_file_bytes, the GLB
// container's chunks against the bytes present, the JSON's nesting depth, syntax and numbers
// before tinygltf's recursive walkers see it, and external URIs resolved only below the file's
// directory (no current-directory fallback, no NUL bytes, regular files only).
#pragma once

#include <filesystem>

#include <tiny_gltf.h>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::gltf {

Result<tinygltf::Model> load_document(const std::filesystem::path& file, const ImportLimits& limits);

}  // namespace sinew::gltf
