// Reading glTF accessors (strided, normalised or quantised, sparse) into float or integer arrays,
// with every offset checked against its buffer view and buffer before anything is allocated.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::gltf {

// Number of components of an accessor type (SCALAR 1 ... MAT4 16), 0 when unknown.
int component_count(int type);

// Reads accessor `index` as floats, `count * components` values, converting integer components
// per the glTF rules (normalised integers dequantised, others widened). `expected_components`
// (0 = any) is checked against the accessor type. `what` names the use in error messages.
Result<std::vector<float>> read_floats(const tinygltf::Model& model, int index,
                                       int expected_components, const std::string& what,
                                       const ImportLimits& limits);

// Reads accessor `index` of an integer component type as unsigned integers.
Result<std::vector<std::uint32_t>> read_uints(const tinygltf::Model& model, int index,
                                              int expected_components, const std::string& what,
                                       const ImportLimits& limits);

}  // namespace sinew::gltf
