// The .sinew container: the header and section table checked before any payload is read, and the
// file mapped (or read) in one piece for decode_native (docs/clip-formats.md, "The .sinew format").
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

#include "native_bytes.hpp"
#include "sinew/import/native.hpp"

namespace sinew {
namespace {

using native::kind_name;

std::uint64_t load_u64(std::span<const std::byte> b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b[at + static_cast<std::size_t>(i)]) << (8 * i);
  return v;
}

}  // namespace

Result<NativeContainer> parse_native_container(std::span<const std::byte> bytes, std::string_view file_name) {
  const std::string file(file_name);
  auto fail = [&](const std::string& field, const std::string& problem) {
    return Error{file + ": " + field + ": " + problem};
  };
  if (bytes.size() < native::kHeaderBytes) {
    return fail("header", "the file is " + std::to_string(bytes.size()) + " bytes, shorter than the " +
                              std::to_string(native::kHeaderBytes) + "-byte header of a .sinew file");
  }
  for (std::size_t i = 0; i < 8; ++i) {
    if (bytes[i] != static_cast<std::byte>(native::kMagic[i])) return fail("header magic", "not a .sinew file (the first 8 bytes differ)");
  }
  NativeContainer out;
  out.version_major = static_cast<std::uint16_t>(load_u64(bytes, 8, 2));
  out.version_minor = static_cast<std::uint16_t>(load_u64(bytes, 10, 2));
  const std::uint64_t header_bytes = load_u64(bytes, 12, 4);
  const std::uint64_t section_count = load_u64(bytes, 16, 4);
  const std::uint64_t flags = load_u64(bytes, 20, 4);
  const std::uint64_t file_bytes = load_u64(bytes, 24, 8);
  if (out.version_major != kNativeVersionMajor) {
    return fail("header version_major", std::to_string(out.version_major) + " (this reader reads version " +
                                            std::to_string(kNativeVersionMajor) + ".x)");
  }
  if (file_bytes != bytes.size()) {
    return fail("header file_bytes", std::to_string(file_bytes) + " bytes, but the file has " + std::to_string(bytes.size()) +
                                         (file_bytes > bytes.size() ? " (truncated?)" : ""));
  }
  if (header_bytes < native::kHeaderBytes || header_bytes % native::kSectionAlignment != 0 || header_bytes > bytes.size()) {
    return fail("header header_bytes", std::to_string(header_bytes) + " is not a multiple of 8 between 32 and the file size");
  }
  if (flags != 0) return fail("header flags", std::to_string(flags) + " (no flags are defined; expected 0)");
  const std::uint64_t table_end = header_bytes + section_count * native::kSectionEntryBytes;  // < 2^32 * 25
  if (table_end > bytes.size()) {
    return fail("header section_count", std::to_string(section_count) + " sections need a " +
                                            std::to_string(section_count * native::kSectionEntryBytes) +
                                            "-byte table, past the end of the file");
  }
  std::uint64_t previous_end = table_end;
  out.sections.reserve(static_cast<std::size_t>(section_count));
  for (std::uint64_t i = 0; i < section_count; ++i) {
    const std::size_t at = static_cast<std::size_t>(header_bytes + i * native::kSectionEntryBytes);
    NativeSection s;
    s.kind = static_cast<std::uint32_t>(load_u64(bytes, at, 4));
    s.flags = static_cast<std::uint32_t>(load_u64(bytes, at + 4, 4));
    s.offset = load_u64(bytes, at + 8, 8);
    const std::uint64_t size = load_u64(bytes, at + 16, 8);
    const std::string field = "section " + std::to_string(i) + " (" + kind_name(s.kind) + ") ";
    if (s.flags != 0) return fail(field + "flags", std::to_string(s.flags) + " (expected 0)");
    if (s.offset % native::kSectionAlignment != 0) return fail(field + "offset", std::to_string(s.offset) + " is not a multiple of 8");
    if (s.offset < previous_end) {
      const std::string before = i == 0 ? std::string("the section table")
                                        : "section " + std::to_string(i - 1) + " (" + kind_name(out.sections.back().kind) + ")";
      return fail(field + "offset", std::to_string(s.offset) + " overlaps " + before + ", which ends at byte " + std::to_string(previous_end));
    }
    if (s.offset > bytes.size() || size > bytes.size() - s.offset) {
      return fail(field + "size", std::to_string(size) + " bytes at offset " + std::to_string(s.offset) + " run past the end of the " +
                                      std::to_string(bytes.size()) + "-byte file");
    }
    s.payload = bytes.subspan(static_cast<std::size_t>(s.offset), static_cast<std::size_t>(size));
    previous_end = s.offset + size;
    out.sections.push_back(s);
  }
  return out;
}

Result<Asset> import_native(const std::filesystem::path& file, const ImportOptions& options) {
  // One mapping of the whole file (read-only, pages populated up front), decoded in place; a
  // plain read when the file cannot be mapped.
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{file.string() + ": cannot open it: " + std::strerror(errno)};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return Error{file.string() + ": not a regular file"};
  }
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > options.limits.max_file_bytes) {
    ::close(fd);
    return Error{file.string() + ": " + std::to_string(size) + " bytes exceed the limit of " + std::to_string(options.limits.max_file_bytes)};
  }
  if (size == 0) {
    ::close(fd);
    return decode_native({}, file, options);
  }
  void* map = ::mmap(nullptr, static_cast<std::size_t>(size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  if (map != MAP_FAILED) {
    ::close(fd);
    Result<Asset> asset = decode_native(std::span(static_cast<const std::byte*>(map), static_cast<std::size_t>(size)), file, options);
    ::munmap(map, static_cast<std::size_t>(size));
    return asset;
  }
  std::unique_ptr<std::byte[]> bytes(new std::byte[static_cast<std::size_t>(size)]);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, bytes.get() + done, static_cast<std::size_t>(size) - done);
    if (n <= 0) {
      ::close(fd);
      return Error{file.string() + ": cannot read it" + (n < 0 ? std::string(": ") + std::strerror(errno) : std::string(" (shorter than its size)"))};
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return decode_native(std::span(bytes.get(), static_cast<std::size_t>(size)), file, options);
}

}  // namespace sinew
