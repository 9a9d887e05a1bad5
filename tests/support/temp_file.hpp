// Writes `text` to `name` in /tmp/`folder` (made when missing) and returns its path: graph files and
// scripts that CLI tests hand to the sinew program.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace sinew::test {

inline std::string write_temp_file(const std::string& folder, const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

}  // namespace sinew::test
