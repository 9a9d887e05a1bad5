// Damaged .sinew files: every truncation at a section boundary, every section size off by one or
// huge, bad offsets and header fields, and counts inside payloads that claim more than there is.
// Each gives an error naming the file and the field, never a crash.
#include <gtest/gtest.h>

#include <cstring>

#include "sinew/import/native.hpp"

namespace sinew {
namespace {

const char* kName = "fox.sinew";

std::vector<std::byte> fox_bytes() {
  static const std::vector<std::byte> bytes = [] {
    const auto asset = import_asset(std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb");
    EXPECT_TRUE(asset) << asset.error().message;
    return encode_native(*asset).value();
  }();
  return bytes;
}

std::uint64_t get(const std::vector<std::byte>& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  return v;
}
void put(std::vector<std::byte>& b, std::size_t at, int n, std::uint64_t v) {
  for (int i = 0; i < n; ++i) b[at + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFF);
}
std::size_t entry(std::size_t section) { return 32 + 24 * section; }

// Decodes `bytes` and expects an error that names the file and contains every one of `needles`.
void expect_error(const std::vector<std::byte>& bytes, std::initializer_list<std::string> needles, const std::string& what) {
  const auto asset = decode_native(bytes, kName);
  ASSERT_FALSE(asset) << what << ": decoded without error";
  const std::string& m = asset.error().message;
  EXPECT_EQ(m.rfind(kName, 0), 0u) << what << ": " << m;
  for (const std::string& n : needles) EXPECT_NE(m.find(n), std::string::npos) << what << ": no '" << n << "' in: " << m;
}

TEST(NativeCorruption, TheUndamagedFileDecodes) {
  const auto bytes = fox_bytes();
  ASSERT_TRUE(decode_native(bytes, kName)) << decode_native(bytes, kName).error().message;
  EXPECT_GE(get(bytes, 16, 4), 5u);  // skeleton, images, materials, skin, mesh, clips
}

TEST(NativeCorruption, HeaderFields) {
  const auto good = fox_bytes();
  auto b = good;
  b[1] = std::byte{'X'};
  expect_error(b, {"header magic"}, "magic");
  b = good;
  put(b, 8, 2, 2);
  expect_error(b, {"header version_major", "2"}, "version");
  b = good;
  put(b, 12, 4, 12);
  expect_error(b, {"header header_bytes"}, "header_bytes small");
  b = good;
  put(b, 12, 4, 0xFFFFFFF8u);
  expect_error(b, {"header header_bytes"}, "header_bytes huge");
  b = good;
  put(b, 16, 4, 0xFFFFFFFFu);
  expect_error(b, {"header section_count"}, "section_count");
  b = good;
  put(b, 20, 4, 1);
  expect_error(b, {"header flags"}, "flags");
  b = good;
  put(b, 24, 8, good.size() + 1);
  expect_error(b, {"header file_bytes", "truncated"}, "file_bytes");
  for (std::size_t n : {std::size_t{0}, std::size_t{7}, std::size_t{31}}) {
    expect_error(std::vector<std::byte>(good.begin(), good.begin() + n), {"header"}, "first " + std::to_string(n) + " bytes");
  }
}

TEST(NativeCorruption, TruncatedAtEverySectionBoundary) {
  const auto good = fox_bytes();
  const std::size_t sections = get(good, 16, 4);
  std::vector<std::size_t> cuts = {32, entry(sections)};
  for (std::size_t s = 0; s < sections; ++s) {
    cuts.push_back(get(good, entry(s) + 8, 8));
    cuts.push_back(get(good, entry(s) + 8, 8) + get(good, entry(s) + 16, 8) - 1);
  }
  for (std::size_t cut : cuts) {
    std::vector<std::byte> b(good.begin(), good.begin() + cut);
    expect_error(b, {"header file_bytes"}, "cut at " + std::to_string(cut));
    // With file_bytes made to agree, the section that no longer fits is named.
    put(b, 24, 8, cut);
    if (cut < entry(sections)) {
      expect_error(b, {"header section_count"}, "table cut at " + std::to_string(cut));
    } else {
      expect_error(b, {"section ", ") size", "run past the end"}, "cut at " + std::to_string(cut) + " with file_bytes fixed");
    }
  }
}

TEST(NativeCorruption, EverySectionSizeOffByOneOrHuge) {
  const auto good = fox_bytes();
  const std::size_t sections = get(good, 16, 4);
  for (std::size_t s = 0; s < sections; ++s) {
    const std::uint64_t size = get(good, entry(s) + 16, 8);
    const std::string id = "section " + std::to_string(s) + " (";
    auto b = good;
    put(b, entry(s) + 16, 8, size - 1);  // the last field is cut short
    expect_error(b, {id}, id + "size - 1");
    b = good;
    put(b, entry(s) + 16, 8, size + 4);  // runs into padding or the next section
    expect_error(b, {id}, id + "size + 4");
    b = good;
    put(b, entry(s) + 16, 8, ~std::uint64_t{0});
    expect_error(b, {id, "size"}, id + "size 2^64 - 1");
    b = good;
    put(b, entry(s) + 8, 8, get(good, entry(s) + 8, 8) + 4);
    expect_error(b, {id}, id + "offset + 4");
  }
  // The second section moved onto the first.
  auto b = good;
  put(b, entry(1) + 8, 8, get(good, entry(0) + 8, 8));
  expect_error(b, {"section 1 (", "offset", "overlaps"}, "overlap");
  b = good;
  put(b, entry(0) + 0, 4, 3);  // the skeleton section becomes a clip: no skeleton
  expect_error(b, {"skeleton sections"}, "no skeleton");
}

TEST(NativeCorruption, CountsInsidePayloadsThatClaimMoreThanThereIs) {
  const auto good = fox_bytes();
  const std::size_t sections = get(good, 16, 4);
  for (std::size_t s = 0; s < sections; ++s) {
    const std::uint32_t kind = get(good, entry(s), 4);
    const std::size_t at = get(good, entry(s) + 8, 8);
    auto b = good;
    if (kind == 1) {
      put(b, at, 4, 0xFFFFFFFFu);
      expect_error(b, {"joint_count"}, "skeleton joint_count");
      put(b, at, 4, get(good, at, 4) + 1);  // one joint more than written: the first field missing is named
      expect_error(b, {"section 0 (skeleton", "joint " + std::to_string(get(good, at, 4)) + " parent"}, "skeleton joint_count + 1");
      // joint 1's parent made 1 (itself): after joint 0 (4 parent + name + 40 rest + 8).
      const std::size_t name0 = get(good, at + 8, 4);
      put(b = good, at + 4 + 4 + 4 + (name0 + 3) / 4 * 4 + 40 + 8, 4, 1);
      expect_error(b, {"joint 1 parent"}, "parent");
    } else if (kind == 3) {
      const std::size_t name = get(good, at, 4);
      const std::size_t tracks = at + 4 + (name + 3) / 4 * 4 + 16;
      put(b, tracks, 4, 0x7FFFFFFFu);
      expect_error(b, {"joint_track_count"}, "clip joint_track_count");
      b = good;
      put(b, tracks + 4 + 12, 4, 0xFFFFFFF0u);
      expect_error(b, {"joint track 0 key_count"}, "clip key_count");
      b = good;
      put(b, tracks + 4, 4, 999);
      expect_error(b, {"joint track 0 joint", "999"}, "clip joint");
      b = good;
      put(b, tracks + 4 + 8, 4, 7);
      expect_error(b, {"joint track 0 interpolation"}, "clip interpolation");
      b = good;
      put(b, at, 4, 0xFFFFFF00u);
      expect_error(b, {"name"}, "clip name length");
    } else if (kind == 4) {
      const std::size_t name = get(good, at, 4);
      const std::size_t positions = at + 4 + (name + 3) / 4 * 4 + 12;
      put(b, positions, 4, 0xFFFFFFFFu);
      expect_error(b, {"positions"}, "mesh positions");
      b = good;
      put(b, positions - 12, 4, 5);
      expect_error(b, {"skin", "5"}, "mesh skin");
    }
  }
}

}  // namespace
}  // namespace sinew
