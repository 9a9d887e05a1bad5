// Shared by the numeric-extremes fuzz targets (issue 25): reading typed values from the fuzz input,
// and the extreme numbers they are drawn from (NaN, infinities, the float and double limits,
// denormals, signed zeros, huge integers), so that every run tries the edges, not only the middle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>

namespace sinew::fuzz {

class InputReader {
 public:
  explicit InputReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  bool empty() const { return pos_ >= bytes_.size(); }
  std::uint8_t byte() { return pos_ < bytes_.size() ? bytes_[pos_++] : 0; }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(byte()) << (8 * i);
    return v;
  }
  std::uint64_t u64() { return u32() | (static_cast<std::uint64_t>(u32()) << 32); }
  // A double: one of the extremes (selector < 20), else the raw bits of the next 8 bytes, else a
  // small "ordinary" number (so that ordinary values are common too).
  double number() {
    const std::uint8_t selector = byte();
    if (selector < 20) return extreme(selector);
    if (selector < 60) {
      const std::uint64_t bits = u64();
      double v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
    return (static_cast<double>(static_cast<std::int8_t>(byte())) / 16.0) * (selector % 4 + 1);
  }
  static double extreme(std::uint8_t k) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double values[20] = {std::numeric_limits<double>::quiet_NaN(),
                               inf,
                               -inf,
                               std::numeric_limits<double>::max(),
                               -std::numeric_limits<double>::max(),
                               static_cast<double>(std::numeric_limits<float>::max()),
                               -static_cast<double>(std::numeric_limits<float>::max()),
                               3.4e38,
                               -2.5e47,
                               1e300,
                               std::numeric_limits<double>::denorm_min(),
                               static_cast<double>(std::numeric_limits<float>::denorm_min()),
                               -0.0,
                               0.0,
                               4294967295.0,
                               4294967297.0,
                               9.3e18,
                               1e15,
                               -1e15,
                               1e-300};
    return values[k % 20];
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace sinew::fuzz
