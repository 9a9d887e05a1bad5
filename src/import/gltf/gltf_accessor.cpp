#include "gltf_accessor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

namespace sinew::gltf {
namespace {

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// One component at `p` as a double, dequantised when `normalized` (glTF 2.0 §3.11, "Animations",
// and the accessor rules: max(c / (2^(n-1) - 1), -1) for signed, c / (2^n - 1) for unsigned).
template <typename T>
double read_integer(const unsigned char* p, bool normalized) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if (!normalized) return v;
  const double scaled = v / static_cast<double>(std::numeric_limits<T>::max());
  return std::is_signed_v<T> ? std::max(scaled, -1.0) : scaled;
}

double read_component(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return read_integer<std::int8_t>(p, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return read_integer<std::uint8_t>(p, normalized);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return read_integer<std::int16_t>(p, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return read_integer<std::uint16_t>(p, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return read_integer<std::uint32_t>(p, normalized);
    default: {
      float v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
  }
}

// a * b and a + b on sizes read from the file, or nullopt when they wrap.
std::optional<std::size_t> mul(std::size_t a, std::size_t b) {
  std::size_t r;
  if (__builtin_mul_overflow(a, b, &r)) return std::nullopt;
  return r;
}
std::optional<std::size_t> add(std::size_t a, std::size_t b) {
  std::size_t r;
  if (__builtin_add_overflow(a, b, &r)) return std::nullopt;
  return r;
}

// A view of `count` elements of `element_size` bytes, `stride` apart, every byte inside its
// buffer view and buffer (checked without wrap-around: each size comes from the file).
struct ByteView {
  const unsigned char* data = nullptr;
  std::size_t stride = 0;
};

Result<ByteView> view_bytes(const tinygltf::Model& model, int buffer_view, std::size_t byte_offset,
                            std::size_t count, std::size_t element_size, const std::string& where) {
  if (buffer_view < 0 || static_cast<std::size_t>(buffer_view) >= model.bufferViews.size()) {
    return Error{where + ": bufferView " + std::to_string(buffer_view) + " does not exist (" +
                 std::to_string(model.bufferViews.size()) + " buffer views)"};
  }
  const std::string view_name = "bufferViews[" + std::to_string(buffer_view) + "]";
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(buffer_view)];
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size()) {
    return Error{where + ": " + view_name + " names buffer " + std::to_string(bv.buffer) + ", which does not exist"};
  }
  const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(bv.buffer)];
  const auto view_end = add(bv.byteOffset, bv.byteLength);
  if (!view_end || *view_end > buffer.data.size()) {
    return Error{where + ": " + view_name + " (offset " + std::to_string(bv.byteOffset) + ", length " +
                 std::to_string(bv.byteLength) + ") runs past the end of buffers[" + std::to_string(bv.buffer) +
                 "] (" + std::to_string(buffer.data.size()) + " bytes)"};
  }
  const std::size_t stride = bv.byteStride != 0 ? bv.byteStride : element_size;
  if (stride < element_size && count > 1) {
    return Error{where + ": byteStride " + std::to_string(stride) + " is smaller than the element (" +
                 std::to_string(element_size) + " bytes)"};
  }
  if (count == 0) return ByteView{buffer.data.data() + bv.byteOffset, stride};
  // byte_offset + stride * (count - 1) + element_size <= byteLength, in steps that cannot wrap.
  const auto span = mul(stride, count - 1);
  const auto head = span ? add(*span, byte_offset) : std::nullopt;
  const auto needed = head ? add(*head, element_size) : std::nullopt;
  if (!needed || *needed > bv.byteLength) {
    return Error{where + ": " + std::to_string(count) + " elements of " + std::to_string(element_size) +
                 " bytes, " + std::to_string(stride) + " apart from offset " + std::to_string(byte_offset) +
                 ", do not fit in " + view_name + " (" + std::to_string(bv.byteLength) + " bytes)"};
  }
  return ByteView{buffer.data.data() + bv.byteOffset + byte_offset, stride};
}

template <typename T, typename Convert>
Result<std::vector<T>> read_accessor(const tinygltf::Model& model, int index, int expected_components,
                                     const std::string& what, ReadContext& context, Convert convert) {
  const ImportLimits& limits = context.limits;
  const std::string where = what + ": accessors[" + std::to_string(index) + "]";
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    return Error{what + ": accessor " + std::to_string(index) + " does not exist (" +
                 std::to_string(model.accessors.size()) + " accessors)"};
  }
  const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(index)];
  const int components = component_count(acc.type);
  const int csize = component_size(acc.componentType);
  if (components == 0 || csize == 0) return Error{where + ": unsupported type or componentType"};
  if (expected_components != 0 && components != expected_components) {
    return Error{where + ": has " + std::to_string(components) + " components, expected " +
                 std::to_string(expected_components)};
  }
  const std::size_t count = acc.count;
  const std::size_t n = static_cast<std::size_t>(components);
  // Matrices of 1- and 2-byte components pad each column to 4 bytes (glTF 2.0 §3.6.2.4).
  const bool padded_columns = (acc.type == TINYGLTF_TYPE_MAT2 && csize == 1) ||
                              ((acc.type == TINYGLTF_TYPE_MAT3) && csize <= 2);
  const std::size_t rows = acc.type == TINYGLTF_TYPE_MAT2 ? 2 : acc.type == TINYGLTF_TYPE_MAT3 ? 3 : n;
  const std::size_t column_bytes = padded_columns ? (rows * static_cast<std::size_t>(csize) + 3) / 4 * 4
                                                  : rows * static_cast<std::size_t>(csize);
  const std::size_t columns = padded_columns ? n / rows : 1;
  const std::size_t element_size = padded_columns ? column_bytes * columns : n * static_cast<std::size_t>(csize);

  // Every check on the file's sizes comes before the allocation: the output is either backed by
  // bytes of a buffer view (which are in memory already) or, for an accessor without one (zeros,
  // optionally sparse), bounded by the limit.
  std::optional<ByteView> dense;
  if (acc.bufferView >= 0) {
    auto bytes = view_bytes(model, acc.bufferView, acc.byteOffset, count, element_size, where);
    if (!bytes) return bytes.error();
    dense = *bytes;
  } else if (count > limits.max_elements_without_data) {
    return Error{where + ": count " + std::to_string(count) + " without a bufferView exceeds the limit of " +
                 std::to_string(limits.max_elements_without_data) + " elements (ImportLimits::max_elements_without_data)"};
  }
  struct SparseViews {
    std::size_t count;
    std::size_t index_size;
    ByteView indices, values;
  };
  std::optional<SparseViews> sparse;
  if (acc.sparse.isSparse) {
    const auto& sp = acc.sparse;
    if (sp.count < 0 || static_cast<std::size_t>(sp.count) > count) {
      return Error{where + ": sparse count " + std::to_string(sp.count) + " exceeds count " + std::to_string(count)};
    }
    if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0) return Error{where + ": sparse byteOffset is negative"};
    const int isize = component_size(sp.indices.componentType);
    if (isize == 0 || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) {
      return Error{where + ": sparse indices must be unsigned integers"};
    }
    const auto sparse_count = static_cast<std::size_t>(sp.count);
    const auto index_size = static_cast<std::size_t>(isize);
    auto idx = view_bytes(model, sp.indices.bufferView, static_cast<std::size_t>(sp.indices.byteOffset), sparse_count,
                          index_size, where + " sparse indices");
    if (!idx) return idx.error();
    auto vals = view_bytes(model, sp.values.bufferView, static_cast<std::size_t>(sp.values.byteOffset), sparse_count,
                           element_size, where + " sparse values");
    if (!vals) return vals.error();
    // Sparse views are tightly packed (glTF 2.0 §5.1.2: they have no byteStride).
    sparse = SparseViews{sparse_count, index_size, ByteView{idx->data, index_size}, ByteView{vals->data, element_size}};
  }

  // count * n * sizeof(T) is at most 4x the bytes behind it; all reads together are bounded.
  const std::uint64_t out_bytes = static_cast<std::uint64_t>(count) * n * sizeof(T);
  if (out_bytes > limits.max_decoded_bytes - std::min(context.decoded_bytes, limits.max_decoded_bytes)) {
    return Error{where + ": decoding it would bring the import's decoded data to " +
                 std::to_string(context.decoded_bytes + out_bytes) + " bytes, over the limit of " +
                 std::to_string(limits.max_decoded_bytes) + " (ImportLimits::max_decoded_bytes)"};
  }
  context.decoded_bytes += out_bytes;
  std::vector<T> out(count * n, T{});
  auto read_element = [&](const unsigned char* p, T* dst) {
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t offset = padded_columns ? (c / rows) * column_bytes + (c % rows) * static_cast<std::size_t>(csize)
                                                : c * static_cast<std::size_t>(csize);
      dst[c] = convert(read_component(p + offset, acc.componentType,
                                       acc.normalized && std::is_floating_point_v<T>));
    }
  };
  if (dense) {
    for (std::size_t i = 0; i < count; ++i) read_element(dense->data + i * dense->stride, &out[i * n]);
  }
  if (sparse) {
    for (std::size_t s = 0; s < sparse->count; ++s) {
      const auto target = static_cast<std::size_t>(
          read_component(sparse->indices.data + s * sparse->index_size, acc.sparse.indices.componentType, false));
      if (target >= count) {
        return Error{where + ": sparse index " + std::to_string(target) + " is out of range (count " +
                     std::to_string(count) + ")"};
      }
      read_element(sparse->values.data + s * element_size, &out[target * n]);
    }
  }
  return out;
}

}  // namespace

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

Result<std::vector<float>> read_floats(const tinygltf::Model& model, int index, int expected_components,
                                       const std::string& what, ReadContext& context) {
  return read_accessor<float>(model, index, expected_components, what, context,
                              [](double v) { return static_cast<float>(v); });
}

Result<std::vector<std::uint32_t>> read_uints(const tinygltf::Model& model, int index, int expected_components,
                                              const std::string& what, ReadContext& context) {
  if (index >= 0 && static_cast<std::size_t>(index) < model.accessors.size()) {
    const int ct = model.accessors[static_cast<std::size_t>(index)].componentType;
    if (ct == TINYGLTF_COMPONENT_TYPE_FLOAT || ct == TINYGLTF_COMPONENT_TYPE_BYTE ||
        ct == TINYGLTF_COMPONENT_TYPE_SHORT) {
      return Error{what + ": accessors[" + std::to_string(index) + "] must have an unsigned integer componentType"};
    }
  }
  return read_accessor<std::uint32_t>(model, index, expected_components, what, context,
                                      [](double v) { return static_cast<std::uint32_t>(v); });
}

}  // namespace sinew::gltf
