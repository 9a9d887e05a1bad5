// Little-endian encoding and bounds-checked decoding of the fields of a .sinew file.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "sinew/import/native.hpp"

namespace sinew::native {

inline constexpr unsigned char kMagic[8] = {0x89, 'S', 'I', 'N', 'E', 'W', 0x0D, 0x0A};
inline constexpr std::size_t kHeaderBytes = 32;
inline constexpr std::size_t kSectionEntryBytes = 24;
inline constexpr std::size_t kSectionAlignment = 8;

inline const char* kind_name(std::uint32_t kind) {
  switch (static_cast<NativeSectionKind>(kind)) {
    case NativeSectionKind::kSkeleton: return "skeleton";
    case NativeSectionKind::kSkin: return "skin";
    case NativeSectionKind::kClip: return "clip";
    case NativeSectionKind::kMesh: return "mesh";
    case NativeSectionKind::kMaterials: return "materials";
    case NativeSectionKind::kImages: return "images";
    case NativeSectionKind::kCompressedClip: return "compressed clip";
    case NativeSectionKind::kMotionDatabase: return "motion database";
  }
  return "unknown";
}


// Appends fields in little-endian byte order; strings are a u32 byte count, the bytes, and zero
// padding to a multiple of four.
class ByteWriter {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<std::byte>(v)); }
  void u16(std::uint16_t v) { uint_le(v, 2); }
  void u32(std::uint32_t v) { uint_le(v, 4); }
  void u64(std::uint64_t v) { uint_le(v, 8); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f32s(const float* v, std::size_t n) {
    if (n == 0) return;
    if constexpr (std::endian::native == std::endian::little) {
      const auto* p = reinterpret_cast<const std::byte*>(v);
      out_.insert(out_.end(), p, p + n * 4);
    } else {
      for (std::size_t i = 0; i < n; ++i) f32(v[i]);
    }
  }
  void bytes(std::span<const std::byte> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    const auto* p = reinterpret_cast<const std::byte*>(s.data());
    out_.insert(out_.end(), p, p + s.size());
    pad(4);
  }
  void pad(std::size_t alignment) {
    while (out_.size() % alignment != 0) out_.push_back(std::byte{0});
  }
  std::size_t size() const { return out_.size(); }
  std::vector<std::byte>& data() { return out_; }

 private:
  void uint_le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::byte>((v >> (8 * i)) & 0xFF));
  }
  std::vector<std::byte> out_;
};

// Reads fields from one section's payload. The first failure is kept (later reads fail too) and
// names the field: `scope` (set by the caller: "joint 3 ") followed by the field's name.
class ByteReader {
 public:
  ByteReader(std::span<const std::byte> bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}

  std::string scope;
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  void fail(const char* field, const std::string& problem) {
    if (error_.empty()) error_ = where_ + ": " + scope + field + ": " + problem;
  }

  bool u32(std::uint32_t& v, const char* field) {
    std::uint64_t x = 0;
    if (!uint_le(x, 4, field)) return false;
    v = static_cast<std::uint32_t>(x);
    return true;
  }
  bool u64(std::uint64_t& v, const char* field) { return uint_le(v, 8, field); }
  bool i32(std::int32_t& v, const char* field) {
    std::uint32_t x = 0;
    if (!u32(x, field)) return false;
    v = static_cast<std::int32_t>(x);
    return true;
  }
  // Every float of a .sinew file is finite (docs/clip-formats.md): a NaN or an infinity is
  // refused where it is read, naming the field and the value's index in it.
  bool f32(float& v, const char* field) {
    std::uint32_t x = 0;
    if (!u32(x, field)) return false;
    v = std::bit_cast<float>(x);
    return finite(&v, 1, field);
  }
  // `count` elements of `element_bytes` each must fit in what is left (checked before any
  // allocation; the product cannot overflow: count < 2^32, element_bytes small).
  bool fits(std::uint64_t count, std::uint64_t element_bytes, const char* field) {
    if (!ok()) return false;
    if (count * element_bytes > remaining()) {
      fail(field, std::to_string(count) + " elements of " + std::to_string(element_bytes) + " bytes need " +
                      std::to_string(count * element_bytes) + " bytes, " + std::to_string(remaining()) + " left");
      return false;
    }
    return true;
  }
  // `n` floats into `out` (resized).
  bool f32s(std::vector<float>& out, std::size_t n, const char* field) {
    if (!fits(n, 4, field)) return false;
    out.resize(n);
    copy_floats(out.data(), n);
    return finite(out.data(), n, field);
  }
  // `n` floats into raw storage of at least n floats (vec3 / vec4 / quat arrays).
  bool f32s_into(float* out, std::size_t n, const char* field) {
    if (!fits(n, 4, field)) return false;
    copy_floats(out, n);
    return finite(out, n, field);
  }
  // The next `n` bytes (and the padding after them), viewed in place; empty on failure.
  std::span<const std::byte> view(std::size_t n, const char* field) {
    if (!fits(n, 1, field)) return {};
    const auto out = bytes_.subspan(pos_, n);
    pos_ += n;
    if (!skip_pad(field)) return {};
    return out;
  }
  bool string(std::string& s, const char* field) {
    std::uint32_t n = 0;
    if (!u32(n, field) || !fits(n, 1, field)) return false;
    s.assign(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return skip_pad(field);
  }
  // Fails unless every byte has been read.
  bool finish() {
    if (ok() && remaining() != 0) {
      scope.clear();
      fail("end", std::to_string(remaining()) + " bytes left after the last field");
    }
    return ok();
  }

 private:
  bool finite(const float* v, std::size_t n, const char* field) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(v[i])) {
        fail(field, (n > 1 ? "value " + std::to_string(i) + " is " : std::string("is ")) +
                        (std::isnan(v[i]) ? "NaN" : v[i] > 0 ? "+infinity" : "-infinity") + " (every number must be finite)");
        return false;
      }
    }
    return true;
  }
  bool uint_le(std::uint64_t& v, int n, const char* field) {
    if (!fits(static_cast<std::uint64_t>(n), 1, field)) return false;
    v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(bytes_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
    pos_ += static_cast<std::size_t>(n);
    return true;
  }
  void copy_floats(float* out, std::size_t n) {
    if (n == 0) return;
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(out, bytes_.data() + pos_, n * 4);
      pos_ += n * 4;
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        std::uint64_t x = 0;
        uint_le(x, 4, "float");
        out[i] = std::bit_cast<float>(static_cast<std::uint32_t>(x));
      }
    }
  }
  bool skip_pad(const char* field) {
    const std::size_t pad = (4 - pos_ % 4) % 4;
    if (pad > remaining()) {
      fail(field, "padding to four bytes runs past the section");
      return false;
    }
    pos_ += pad;
    return true;
  }

  std::span<const std::byte> bytes_;
  std::size_t pos_ = 0;
  std::string where_;
  std::string error_;
};

}  // namespace sinew::native
