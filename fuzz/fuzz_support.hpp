// Shared by the libFuzzer targets: the bytes as a file the importers can open, and the cheap
// runtime path (sample, local-to-model, palette) run on whatever imported.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "sinew/import/asset.hpp"

namespace sinew::fuzz {

// Writes `data` to this process's scratch file "sinew-fuzz-<pid>.<extension>" in /dev/shm (or
// $TMPDIR, else /tmp) and returns its path. The same file is overwritten on every call and removed
// at exit.
std::filesystem::path write_scratch_file(const std::uint8_t* data, std::size_t size, std::string_view extension);

// Samples every clip at its start, middle and end, runs local-to-model and every skin's palette.
// Checks what the importer promises (poses sized to the skeleton, parents before children) and
// aborts when a promise is broken, so libFuzzer reports it as a crash.
void exercise_asset(const Asset& asset);

// The whole target for one model format: write, import_asset with default options (limits
// lowered under libFuzzer's: fuzz_options()), exercise.
int fuzz_import(const std::uint8_t* data, std::size_t size, std::string_view extension);

// Aborts with `what` on stderr (a broken promise of the library, not a bad input).
[[noreturn]] void broken_promise(const char* what);

}  // namespace sinew::fuzz
