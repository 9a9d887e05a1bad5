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

// What the reads of one import have used: every accessor read allocates its output, and a file
// can name one accessor from many places (100,000 primitives on one 1 MB POSITION accessor), so
// the outputs together are bounded by ImportLimits::max_decoded_bytes.
struct ReadContext {
  const ImportLimits& limits;
  std::uint64_t decoded_bytes = 0;
};

// Number of components of an accessor type (SCALAR 1 ... MAT4 16), 0 when unknown.
int component_count(int type);

// Reads accessor `index` as floats, `count * components` values, converting integer components
// per the glTF rules (normalised integers dequantised, others widened). `expected_components`
// (0 = any) is checked against the accessor type. `what` names the use in error messages.
Result<std::vector<float>> read_floats(const tinygltf::Model& model, int index,
                                       int expected_components, const std::string& what,
                                       ReadContext& context);

// Reads accessor `index` of an integer component type as unsigned integers.
Result<std::vector<std::uint32_t>> read_uints(const tinygltf::Model& model, int index,
                                              int expected_components, const std::string& what,
                                       ReadContext& context);

}  // namespace sinew::gltf
