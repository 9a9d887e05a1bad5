// Helpers shared by the Assimp hostile-input tests (assimp_hostile_test: the pre-checks per
// format; assimp_sandbox_test: the conversion and the child-process sandbox).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "../../src/import/assimp/assimp_importer.hpp"
#include "../../src/import/assimp/assimp_sandbox.hpp"
#include "sinew/import/asset.hpp"

namespace sinew::test {

using assimp_detail::import_with_assimp;

inline const std::filesystem::path kAssets = SINEW_ASSETS_DIR;

inline std::filesystem::path write_file(const std::string& name, const std::string& bytes) {
  const auto dir = std::filesystem::temp_directory_path() / "sinew_assimp_hostile_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

inline std::string import_error(const std::filesystem::path& file, const ImportOptions& options = {}) {
  auto asset = import_with_assimp(file, options);
  return asset.ok() ? std::string("(imported)") : asset.error().message;
}

// "HIERARCHY" with `depth` nested JOINTs of 3 channels each and `frames` frames of zeros.
inline std::string nested_bvh(std::size_t depth, const std::string& frames_line, std::size_t values) {
  std::string s = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (std::size_t i = 0; i < depth; ++i) s += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  s += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (std::size_t i = 0; i <= depth; ++i) s += "}\n";
  s += "MOTION\n" + frames_line + "\nFrame Time: 0.1\n";
  for (std::size_t v = 0; v < values; ++v) s += "0 ";
  return s + "\n";
}

inline bool asan_build() { return !assimp_detail::sandbox_limits_memory(); }

// What the sandbox says when the child died of `signal`. Under ASan a SIGSEGV (and a double
// free) is reported by its handler, which exits with 1; SIGABRT stays a signal.
// `reason` is the abort's line from the child's stderr (Assimp's ai_assert, glibc's heap check).
// Under AddressSanitizer the child reports the crash and exits instead of taking the signal; the
// message then names the report's kind (`asan_kind`).
inline std::string crash_text(const std::string& signal, const std::string& reason = "", const std::string& asan_kind = "SEGV") {
  const std::string hint = "; the file is malformed or uses something Assimp 5.2.5 cannot read";
  if (asan_build() && signal == "SIGSEGV") return "Assimp crashed reading it (found by AddressSanitizer: " + asan_kind + ")" + hint;
  return "Assimp crashed reading it (" + signal + (reason.empty() ? "" : ": " + reason) + ")" + hint;
}

}  // namespace sinew::test
