#include "gltf_document.hpp"

#include <algorithm>
#include <climits>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/json_guard.hpp"

namespace sinew::gltf {
namespace {

namespace fs = std::filesystem;

// The whole of a regular file no larger than `max_bytes`, or why not.
Result<std::vector<unsigned char>> read_file(const fs::path& file, std::uint64_t max_bytes) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return Error{"no such file (or not a regular file)"};
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) return Error{"cannot read its size: " + ec.message()};
  if (size > max_bytes) {
    return Error{"is " + std::to_string(size) + " bytes, over the limit of " + std::to_string(max_bytes) +
                 " (ImportLimits::max_file_bytes)"};
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{"cannot open the file"};
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) return Error{"cannot read the whole file"};
  return bytes;
}

std::uint32_t u32_at(const std::vector<unsigned char>& bytes, std::size_t offset) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + offset, 4);
  return v;
}

// The GLB container (glTF 2.0 §4.4): header, JSON chunk, optional BIN chunk, each inside the
// bytes present. Returns the JSON chunk's bounds.
struct GlbLayout {
  std::size_t json_offset = 0, json_length = 0, total_length = 0;
};

Result<GlbLayout> check_glb(const std::vector<unsigned char>& bytes) {
  const std::uint64_t size = bytes.size();
  if (size < 12) return Error{"is too short to be a GLB file (" + std::to_string(size) + " bytes)"};
  if (std::memcmp(bytes.data(), "glTF", 4) != 0) return Error{"is not a GLB file (wrong magic; expected 'glTF')"};
  if (u32_at(bytes, 4) != 2) return Error{"is GLB version " + std::to_string(u32_at(bytes, 4)) + "; only version 2 is supported"};
  const std::uint64_t total = u32_at(bytes, 8);
  if (total > size) {
    return Error{"is truncated: the GLB header says " + std::to_string(total) + " bytes, the file has " + std::to_string(size)};
  }
  if (total < 20) return Error{"is truncated: no JSON chunk"};
  if (u32_at(bytes, 16) != 0x4E4F534Au) return Error{"has no JSON chunk first (corrupt GLB)"};
  const std::uint64_t json_length = u32_at(bytes, 12);
  if (20 + json_length > total) return Error{"is truncated: the JSON chunk runs past the end of the file"};
  // tinygltf checks the BIN chunk's length against the bytes after the JSON chunk but forgets
  // its own 8-byte header; check the whole chunk here.
  const std::uint64_t bin_header = 20 + json_length;
  if (bin_header < total) {
    if (bin_header + 8 > total) return Error{"is truncated: the BIN chunk header runs past the end of the file"};
    const std::uint64_t bin_length = u32_at(bytes, static_cast<std::size_t>(bin_header));
    if (bin_header + 8 + bin_length > total) {
      return Error{"is truncated: the BIN chunk (" + std::to_string(bin_length) + " bytes) runs past the end of the file"};
    }
  }
  return GlbLayout{20, static_cast<std::size_t>(json_length), static_cast<std::size_t>(total)};
}

// Properties tinygltf reads without checking, checked on the JSON first (the guard has already
// bounded its depth, so walking it is safe). `buffers[i].byteLength` must be >= 1 (glTF 2.0
// schema: buffer.byteLength minimum 1): tinygltf indexes the first byte of a GLB buffer.
std::optional<std::string> check_structure(const nlohmann::json& doc) {
  if (!doc.is_object()) return "the top level is not a JSON object";
  if (auto it = doc.find("buffers"); it != doc.end() && it->is_array()) {
    for (std::size_t i = 0; i < it->size(); ++i) {
      const nlohmann::json& b = (*it)[i];
      if (!b.is_object()) continue;
      auto len = b.find("byteLength");
      if (len == b.end()) return "buffers[" + std::to_string(i) + "].byteLength is missing";
      if (!len->is_number() || !(len->get<double>() >= 1.0)) {
        return "buffers[" + std::to_string(i) + "].byteLength must be a number >= 1";
      }
    }
  }
  // A URI that decodes to a name with a NUL byte would be cut short at it and name the
  // directory (which tinygltf would then try to read whole).
  for (const char* array : {"buffers", "images"}) {
    auto it = doc.find(array);
    if (it == doc.end() || !it->is_array()) continue;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const nlohmann::json& item = (*it)[i];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const auto& uri = item["uri"].get_ref<const std::string&>();
      if (uri.rfind("data:", 0) == 0) continue;
      if (uri.find('\0') != std::string::npos || uri.find("%00") != std::string::npos) {
        return std::string(array) + "[" + std::to_string(i) + "].uri contains a NUL byte (%00)";
      }
    }
  }
  return std::nullopt;
}

// tinygltf's file-system callbacks, confined to the glTF file's directory.
struct Confinement {
  std::string base_dir;  // absolute, with a trailing '/'
  std::uint64_t max_bytes = 0;
};

bool inside(const std::string& path, const Confinement& c) {
  return path.find('\0') == std::string::npos && path.rfind(c.base_dir, 0) == 0;
}

bool file_exists(const std::string& path, void* user) {
  const auto& c = *static_cast<const Confinement*>(user);
  std::error_code ec;
  return inside(path, c) && fs::is_regular_file(path, ec);
}

std::string expand_nothing(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  const auto& c = *static_cast<const Confinement*>(user);
  if (!inside(path, c)) {
    if (err) *err += "refused: outside the glTF file's directory or not a plain name";
    return false;
  }
  auto bytes = read_file(path, c.max_bytes);
  if (!bytes) {
    if (err) *err += bytes.error().message;
    return false;
  }
  *out = std::move(bytes.value());
  return true;
}

bool write_nothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not allowed";
  return false;
}

// tinygldf image callback: keep the encoded bytes; decoding happens later so that a broken image
// is a warning, not a failed import.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->width = image->height = -1;
  return true;
}

}  // namespace

Result<tinygltf::Model> load_document(const fs::path& file, const ImportLimits& limits) {
  const std::string path = file.string();
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool binary = ext == ".glb";

  // tinygltf takes lengths as unsigned int.
  auto bytes = read_file(file, std::min<std::uint64_t>(limits.max_file_bytes, UINT_MAX));
  if (!bytes) return Error{path + ": " + bytes.error().message};
  if (bytes->empty()) return Error{path + ": is empty"};
  std::string_view json_text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  std::size_t glb_length = 0;
  if (binary) {
    auto layout = check_glb(*bytes);
    if (!layout) return Error{path + ": " + layout.error().message};
    json_text = json_text.substr(layout->json_offset, layout->json_length);
    glb_length = layout->total_length;
  }
  if (auto problem = json_guard::check(json_text, limits.max_json_depth)) return Error{path + ": " + *problem};
  if (auto problem = check_structure(nlohmann::json::parse(json_text, nullptr, false))) {
    return Error{path + ": " + *problem};
  }

  std::error_code ec;
  fs::path dir = fs::absolute(file, ec).parent_path();
  Confinement confinement{dir.string(), limits.max_file_bytes};
  if (confinement.base_dir.empty() || confinement.base_dir.back() != '/') confinement.base_dir += '/';
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&keep_encoded_image, nullptr);
  loader.SetFsCallbacks({&file_exists, &expand_nothing, &read_whole_file, &write_nothing, &confinement});
  tinygltf::Model model;
  std::string err, warn;
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes->data(), static_cast<unsigned>(glb_length),
                                           dir.string())
             : loader.LoadASCIIFromString(&model, &err, &warn, json_text.data(),
                                          static_cast<unsigned>(json_text.size()), dir.string());
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    for (char& c : err) {
      if (c == '\n') c = ';';
      else if (static_cast<unsigned char>(c) < 0x20) c = '?';
    }
    return Error{path + ": not a valid glTF 2.0 file: " + (err.empty() ? std::string("parse failed") : err)};
  }
  return model;
}

}  // namespace sinew::gltf
