// Builds small glTF 2.0 files in code for edge cases and corrupt-input tests (the approach of
// filament's gltfio tests): one binary blob, one buffer view per accessor, JSON edited directly.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sinew::test {

class MiniGltf {
 public:
  MiniGltf() {
    json_ = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", nlohmann::json::array()}}}},
             {"nodes", nlohmann::json::array()}, {"accessors", nlohmann::json::array()},
             {"bufferViews", nlohmann::json::array()}};
  }

  nlohmann::json& json() { return json_; }

  // Adds raw bytes as a buffer view and an accessor over them; returns the accessor index.
  int add_accessor_bytes(const void* data, std::size_t size, int component_type, const std::string& type,
                         std::size_t count, bool normalized = false) {
    while (blob_.size() % 4) blob_.push_back(0);
    const std::size_t offset = blob_.size();
    blob_.resize(offset + size);
    std::memcpy(blob_.data() + offset, data, size);
    json_["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
    nlohmann::json acc = {{"bufferView", json_["bufferViews"].size() - 1}, {"componentType", component_type},
                          {"type", type}, {"count", count}};
    if (normalized) acc["normalized"] = true;
    json_["accessors"].push_back(acc);
    return static_cast<int>(json_["accessors"].size() - 1);
  }
  int add_floats(const std::vector<float>& v, const std::string& type) {
    const std::size_t comps = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
    return add_accessor_bytes(v.data(), v.size() * 4, 5126, type, v.size() / comps);
  }
  template <typename T>
  int add_ints(const std::vector<T>& v, int component_type, const std::string& type, bool normalized = false) {
    const std::size_t comps = type == "SCALAR" ? 1 : type == "VEC4" ? 4 : type == "VEC3" ? 3 : 2;
    return add_accessor_bytes(v.data(), v.size() * sizeof(T), component_type, type, v.size() / comps, normalized);
  }
  int add_node(nlohmann::json node) {
    json_["nodes"].push_back(std::move(node));
    return static_cast<int>(json_["nodes"].size() - 1);
  }

  std::vector<std::uint8_t>& blob() { return blob_; }

  // .gltf with the blob as a base64 data URI (or as an external file `external_name`).
  std::filesystem::path write_gltf(const std::filesystem::path& path, const std::string& external_name = "") {
    nlohmann::json j = json_;
    if (external_name.empty()) {
      j["buffers"] = {{{"byteLength", blob_.size()}, {"uri", "data:application/octet-stream;base64," + base64(blob_)}}};
    } else {
      j["buffers"] = {{{"byteLength", blob_.size()}, {"uri", external_name}}};
      std::ofstream(path.parent_path() / external_name, std::ios::binary)
          .write(reinterpret_cast<const char*>(blob_.data()), static_cast<std::streamsize>(blob_.size()));
    }
    std::ofstream(path) << j.dump();
    return path;
  }

  // .glb (JSON chunk + BIN chunk).
  std::filesystem::path write_glb(const std::filesystem::path& path) {
    nlohmann::json j = json_;
    j["buffers"] = {{{"byteLength", blob_.size()}}};
    std::string text = j.dump();
    while (text.size() % 4) text.push_back(' ');
    std::vector<std::uint8_t> bin = blob_;
    while (bin.size() % 4) bin.push_back(0);
    std::vector<std::uint8_t> out;
    auto u32 = [&](std::uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    };
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
    u32(static_cast<std::uint32_t>(text.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    u32(static_cast<std::uint32_t>(bin.size()));
    u32(0x004E4942);
    out.insert(out.end(), bin.begin(), bin.end());
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
    return path;
  }

  static std::string base64(const std::vector<std::uint8_t>& data) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string s;
    std::size_t i = 0;
    for (; i + 2 < data.size(); i += 3) {
      const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
      s += {k[(v >> 18) & 63], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
    }
    if (i + 1 == data.size()) {
      const std::uint32_t v = data[i] << 16;
      s += {k[(v >> 18) & 63], k[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == data.size()) {
      const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8);
      s += {k[(v >> 18) & 63], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
    }
    return s;
  }

 private:
  nlohmann::json json_;
  std::vector<std::uint8_t> blob_;
};

// A two-joint skinned triangle with one LINEAR rotation clip "Bend" on the child joint.
inline MiniGltf two_joint_skin() {
  MiniGltf g;
  auto& j = g.json();
  const int root = g.add_node({{"name", "root"}, {"children", {1}}, {"translation", {0, 0, 0}}});
  const int tip = g.add_node({{"name", "tip"}, {"translation", {0, 1, 0}}});
  const int pos = g.add_floats({0, 0, 0, 1, 1, 0, 0, 2, 0}, "VEC3");
  const int joints = g.add_ints<std::uint8_t>({0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, 5121, "VEC4");
  const int weights = g.add_floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  const int ibm = g.add_floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1}, "MAT4");
  j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}}}}}};
  const int mesh_node = g.add_node({{"name", "mesh"}, {"mesh", 0}, {"skin", 0}});
  j["skins"] = {{{"joints", {root, tip}}, {"inverseBindMatrices", ibm}}};
  j["scenes"][0]["nodes"] = {root, mesh_node};
  const int times = g.add_floats({0, 1}, "SCALAR");
  const float s = 0.70710678f;
  const int rot = g.add_floats({0, 0, 0, 1, 0, 0, s, s}, "VEC4");
  j["animations"] = {{{"name", "Bend"},
                      {"samplers", {{{"input", times}, {"output", rot}, {"interpolation", "LINEAR"}}}},
                      {"channels", {{{"sampler", 0}, {"target", {{"node", tip}, {"path", "rotation"}}}}}}}};
  return g;
}

}  // namespace sinew::test
