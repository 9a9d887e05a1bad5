#include "terrain.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/json_guard.hpp"
#include "graph_loading.hpp"

namespace sinew::cli {
namespace {

constexpr double kMaxMetres = 1e4;  // any coordinate or height, |value| <= 10 km

using Json = nlohmann::json;

std::optional<std::string> unknown_key(const Json& object, std::initializer_list<const char*> known, const std::string& at) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return it.key() == k; })) {
      return at + "/" + it.key() + ": unknown key";
    }
  }
  return std::nullopt;
}

bool metres(const Json& value, double& out) {
  if (!value.is_number()) return false;
  out = value.get<double>();
  return std::isfinite(out) && std::abs(out) <= kMaxMetres;
}

// [min, max] with min < max.
std::optional<std::string> range(const Json& value, const std::string& at, double& lo, double& hi) {
  if (!value.is_array() || value.size() != 2 || !metres(value[0], lo) || !metres(value[1], hi) || !(lo < hi)) {
    return at + ": expected [min, max], metres, min < max, |value| <= 10000";
  }
  return std::nullopt;
}

void add_quad(Mesh& mesh, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d) {
  // a b c d counter-clockwise seen from the side the normal points to.
  const glm::vec3 n = glm::normalize(glm::cross(b - a, d - a));
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  for (const glm::vec3& p : {a, b, c, d}) {
    mesh.positions.push_back(p);
    mesh.normals.push_back(n);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(first + i);
}

Terrain build(double floor_m, std::vector<scene::TerrainPatch> patches, double meters_per_unit) {
  Terrain terrain;
  const double s = 1.0 / meters_per_unit;
  for (scene::TerrainPatch& p : patches) {
    p.x_min *= s, p.x_max *= s, p.z_min *= s, p.z_max *= s, p.height_start *= s, p.height_end *= s;
  }
  auto ground = std::make_shared<scene::TerrainGround>(floor_m * s, std::move(patches));
  terrain.skeleton = std::move(Skeleton::create({kNoJoint}, {"terrain"}, {Transform{}})).value();
  Mesh mesh;
  mesh.name = "terrain";
  mesh.rigid_joint = 0;
  const auto floor = static_cast<float>(ground->floor_height());
  const auto e = static_cast<float>(terrain_floor_half_extent(*ground, meters_per_unit));
  add_quad(mesh, {-e, floor, -e}, {-e, floor, e}, {e, floor, e}, {e, floor, -e});
  mesh.submeshes.push_back({0, static_cast<std::uint32_t>(mesh.indices.size()), 0});
  // Patches in two alternating shades (even, then odd), so that one step is told from the next.
  for (int parity = 0; parity < 2; ++parity) {
    const auto first = static_cast<std::uint32_t>(mesh.indices.size());
    for (std::size_t i = static_cast<std::size_t>(parity); i < ground->patches().size(); i += 2) {
      const scene::TerrainPatch& p = ground->patches()[i];
      const auto x0 = static_cast<float>(p.x_min), x1 = static_cast<float>(p.x_max);
      const auto z0 = static_cast<float>(p.z_min), z1 = static_cast<float>(p.z_max);
      auto h = [&](float x, float z) { return static_cast<float>(scene::patch_height(p, x, z)); };
      const glm::vec3 t00(x0, h(x0, z0), z0), t01(x0, h(x0, z1), z1), t11(x1, h(x1, z1), z1), t10(x1, h(x1, z0), z0);
      add_quad(mesh, t00, t01, t11, t10);                          // top (+Y)
      add_quad(mesh, {x0, floor, z0}, t00, t10, {x1, floor, z0});  // -Z side
      add_quad(mesh, {x1, floor, z1}, t11, t01, {x0, floor, z1});  // +Z side
      add_quad(mesh, {x0, floor, z1}, t01, t00, {x0, floor, z0});  // -X side
      add_quad(mesh, {x1, floor, z0}, t10, t11, {x1, floor, z1});  // +X side
    }
    mesh.submeshes.push_back({first, static_cast<std::uint32_t>(mesh.indices.size()) - first, 1 + parity});
  }
  terrain.meshes.push_back(std::move(mesh));
  Material floor_material;
  floor_material.name = "floor";
  floor_material.base_color_factor = {0.62f, 0.63f, 0.65f, 1.0f};
  Material patch_material;
  patch_material.name = "steps";
  patch_material.base_color_factor = {0.42f, 0.47f, 0.55f, 1.0f};
  floor_material.double_sided = patch_material.double_sided = true;
  Material other_material = patch_material;
  other_material.name = "steps_alternate";
  other_material.base_color_factor = {0.52f, 0.56f, 0.63f, 1.0f};
  terrain.materials = {floor_material, patch_material, other_material};
  terrain.ground = std::move(ground);
  return terrain;
}

}  // namespace

double terrain_floor_half_extent(const scene::TerrainGround& ground, double meters_per_unit) {
  double extent = 0.0;
  for (const scene::TerrainPatch& p : ground.patches()) {
    extent = std::max({extent, std::abs(p.x_min), std::abs(p.x_max), std::abs(p.z_min), std::abs(p.z_max)});
  }
  return extent + 50.0 / meters_per_unit;
}

Result<Terrain> parse_terrain(const std::string& text, const std::string& file, double meters_per_unit) {
  if (auto problem = json_guard::check(text)) return Error{file + ": " + *problem};
  const Json doc = Json::parse(text);
  if (!doc.is_object()) return Error{file + ": expected a JSON object"};
  if (auto key = unknown_key(doc, {"$schema", "format", "version", "floor", "patches"}, "")) return Error{file + ": " + *key};
  if (!doc.contains("format") || doc["format"] != "sinew-ground") return Error{file + ": /format: expected \"sinew-ground\""};
  if (!doc.contains("version") || doc["version"] != 1) return Error{file + ": /version: expected 1"};
  double floor = 0.0;
  if (doc.contains("floor") && !metres(doc["floor"], floor)) return Error{file + ": /floor: expected a height in metres, |value| <= 10000"};
  std::vector<scene::TerrainPatch> patches;
  if (doc.contains("patches")) {
    const Json& list = doc["patches"];
    if (!list.is_array()) return Error{file + ": /patches: expected an array"};
    if (list.size() > kMaxTerrainPatches) {
      return Error{file + ": /patches: " + std::to_string(list.size()) + " patches, more than the limit of " + std::to_string(kMaxTerrainPatches)};
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string at = "/patches/" + std::to_string(i);
      const Json& item = list[i];
      if (!item.is_object()) return Error{file + ": " + at + ": expected an object"};
      if (auto key = unknown_key(item, {"x", "z", "height", "along"}, at)) return Error{file + ": " + *key};
      scene::TerrainPatch p;
      for (const char* axis : {"x", "z"}) {
        if (!item.contains(axis)) return Error{file + ": " + at + "/" + axis + ": required"};
      }
      if (auto e = range(item["x"], at + "/x", p.x_min, p.x_max)) return Error{file + ": " + *e};
      if (auto e = range(item["z"], at + "/z", p.z_min, p.z_max)) return Error{file + ": " + *e};
      if (!item.contains("height")) return Error{file + ": " + at + "/height: required"};
      const Json& height = item["height"];
      if (height.is_array()) {
        if (height.size() != 2 || !metres(height[0], p.height_start) || !metres(height[1], p.height_end)) {
          return Error{file + ": " + at + "/height: expected a height or [start, end], metres, |value| <= 10000"};
        }
      } else if (metres(height, p.height_start)) {
        p.height_end = p.height_start;
      } else {
        return Error{file + ": " + at + "/height: expected a height or [start, end], metres, |value| <= 10000"};
      }
      if (item.contains("along")) {
        if (item["along"] == "x") p.along = scene::TerrainPatch::Axis::kX;
        else if (item["along"] == "z") p.along = scene::TerrainPatch::Axis::kZ;
        else return Error{file + ": " + at + "/along: expected \"x\" or \"z\""};
      } else if (height.is_array()) {
        return Error{file + ": " + at + "/along: required with a [start, end] height (\"x\" or \"z\")"};
      }
      patches.push_back(p);
    }
  }
  if (!(meters_per_unit > 0.0) || !std::isfinite(meters_per_unit)) return Error{file + ": the graph's meters_per_unit must be > 0"};
  return build(floor, std::move(patches), meters_per_unit);
}

Result<Terrain> load_terrain(const std::filesystem::path& file, double meters_per_unit) {
  auto text = read_text(file.string());
  if (!text) return text.error();
  return parse_terrain(*text, file.string(), meters_per_unit);
}

}  // namespace sinew::cli
