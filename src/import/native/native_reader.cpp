// Decoding .sinew files: the sections' payloads (native_container.cpp checks the container), every
// count checked against the bytes left before anything is allocated for it, every index checked
// against what it indexes (docs/clip-formats.md, "The .sinew format").
#include <limits>

#include <glm/gtc/quaternion.hpp>

#include "native_bytes.hpp"
#include "sinew/import/native.hpp"

namespace sinew {
namespace {

using native::ByteReader;
using native::kind_name;

template <typename T>
float* floats(T* p) { return reinterpret_cast<float*>(p); }

// `n` vec3 (or vec2 / vec4: `Components` floats each) into `out`.
template <int Components, typename V>
bool read_vectors(ByteReader& r, std::vector<V>& out, std::uint64_t n, const char* field) {
  if (!r.fits(n, 4 * Components, field)) return false;
  out.resize(static_cast<std::size_t>(n));
  return r.f32s_into(floats(out.data()), static_cast<std::size_t>(n) * Components, field);
}

template <int Components, typename V>
bool read_counted_vectors(ByteReader& r, std::vector<V>& out, const char* field) {
  std::uint32_t n = 0;
  return r.u32(n, field) && read_vectors<Components>(r, out, n, field);
}

bool read_skeleton(ByteReader& r, Asset& asset, const ImportLimits& limits) {
  std::uint32_t n = 0;
  if (!r.u32(n, "joint_count")) return false;
  if (n > limits.max_joints) {
    r.fail("joint_count", std::to_string(n) + " joints exceed the limit of " + std::to_string(limits.max_joints));
    return false;
  }
  // Each joint takes at least 56 bytes (parent, empty name, rest, node, flags).
  if (!r.fits(n, 56, "joint_count")) return false;
  std::vector<JointIndex> parents(n);
  std::vector<std::string> names(n);
  std::vector<Transform> rest(n);
  asset.joint_node.assign(n, -1);
  asset.is_skin_joint.assign(n, false);
  for (std::uint32_t j = 0; j < n && r.ok(); ++j) {
    r.scope = "joint " + std::to_string(j) + " ";
    std::int32_t parent = 0;
    float v[10];
    std::uint32_t flags = 0;
    if (!r.i32(parent, "parent") || !r.string(names[j], "name") || !r.f32s_into(v, 10, "rest") ||
        !r.i32(asset.joint_node[j], "gltf_node") || !r.u32(flags, "flags")) {
      return false;
    }
    if (parent < -1 || parent >= static_cast<std::int32_t>(j)) {
      r.fail("parent", std::to_string(parent) + " is not -1 or a joint before " + std::to_string(j));
      return false;
    }
    parents[j] = static_cast<JointIndex>(parent);
    rest[j].translation = glm::vec3(v[0], v[1], v[2]);
    rest[j].scale = glm::vec3(v[7], v[8], v[9]);
    // The rotation as glTF's node.rotation is read (gltf_importer.cpp): its length in double (a
    // component of 3.4e38 squares past the float range), not zero, normalised; one the writer
    // wrote (unit to within 1e-6) is kept bit for bit.
    const glm::dquat q(v[6], v[3], v[4], v[5]);
    const double length = glm::length(q);
    if (length < 1e-12) {
      r.fail("rest", "rotation is a zero quaternion");
      return false;
    }
    rest[j].rotation = std::abs(length - 1.0) <= 1e-6 ? glm::quat(v[6], v[3], v[4], v[5]) : glm::quat(q / length);
    asset.is_skin_joint[j] = (flags & 1u) != 0;
  }
  r.scope.clear();
  Result<Skeleton> skeleton = Skeleton::create(std::move(parents), std::move(names), std::move(rest));
  if (!skeleton) {
    r.fail("joints", skeleton.error().message);
    return false;
  }
  asset.skeleton = std::move(skeleton).value();
  return true;
}

bool read_images(ByteReader& r, Asset& asset, const ImportLimits& limits) {
  std::uint32_t n = 0;
  if (!r.u32(n, "image_count") || !r.fits(n, 12, "image_count")) return false;
  asset.images.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    r.scope = "image " + std::to_string(i) + " ";
    Image& im = asset.images[i];
    std::uint32_t w = 0, h = 0;
    if (!r.string(im.name, "name") || !r.u32(w, "width") || !r.u32(h, "height")) return false;
    const std::uint64_t pixels = std::uint64_t{w} * h;
    if (w == 0 || h == 0 || w > 65536 || h > 65536 || pixels > limits.max_image_pixels) {
      r.fail("width", std::to_string(w) + " x " + std::to_string(h) + " pixels: not between 1 and 65536 each, or over the limit of " +
                          std::to_string(limits.max_image_pixels));
      return false;
    }
    if (!r.fits(pixels, 4, "rgba8")) return false;
    im.width = static_cast<int>(w);
    im.height = static_cast<int>(h);
    const std::span<const std::byte> rgba = r.view(static_cast<std::size_t>(pixels) * 4, "rgba8");
    if (!r.ok()) return false;
    const auto* p = reinterpret_cast<const std::uint8_t*>(rgba.data());
    im.rgba8.assign(p, p + rgba.size());  // one pass: no zero-filling first
  }
  r.scope.clear();
  return true;
}

bool read_materials(ByteReader& r, Asset& asset) {
  std::uint32_t n = 0;
  if (!r.u32(n, "material_count") || !r.fits(n, 28, "material_count")) return false;
  asset.materials.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    r.scope = "material " + std::to_string(i) + " ";
    Material& m = asset.materials[i];
    std::uint32_t double_sided = 0;
    if (!r.string(m.name, "name") || !r.f32s_into(floats(&m.base_color_factor), 4, "base_color_factor") ||
        !r.i32(m.base_color_texture, "base_color_texture") || !r.u32(double_sided, "double_sided")) {
      return false;
    }
    if (m.base_color_texture < -1 || m.base_color_texture >= static_cast<std::int64_t>(asset.images.size())) {
      r.fail("base_color_texture", std::to_string(m.base_color_texture) + " is not -1 or one of the " +
                                       std::to_string(asset.images.size()) + " images");
      return false;
    }
    m.double_sided = double_sided != 0;
  }
  r.scope.clear();
  return true;
}

bool read_skin(ByteReader& r, Asset& asset) {
  Skin skin;
  std::uint32_t n = 0;
  if (!r.string(skin.name, "name") || !r.u32(n, "joint_count") || !r.fits(n, 68, "joint_count")) return false;
  if (n == 0) {
    r.fail("joint_count", "is 0 (a skin has at least one joint)");
    return false;
  }
  skin.joints.resize(n);
  skin.inverse_bind.resize(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    r.scope = "joint " + std::to_string(k) + " ";
    std::int32_t joint = 0;
    if (!r.i32(joint, "joint") || !r.f32s_into(floats(&skin.inverse_bind[k]), 16, "inverse_bind")) return false;
    if (joint < 0 || joint >= static_cast<std::int64_t>(asset.skeleton.joint_count())) {
      r.fail("joint", std::to_string(joint) + " is not one of the skeleton's " + std::to_string(asset.skeleton.joint_count()) + " joints");
      return false;
    }
    skin.joints[k] = static_cast<JointIndex>(joint);
  }
  r.scope.clear();
  asset.skins.push_back(std::move(skin));
  return true;
}

bool read_mesh(ByteReader& r, Asset& asset) {
  Mesh m;
  std::int32_t rigid = 0;
  if (!r.string(m.name, "name") || !r.i32(m.skin, "skin") || !r.i32(rigid, "rigid_joint") || !r.u32(m.morph_track, "morph_track")) return false;
  if (m.skin < -1 || m.skin >= static_cast<std::int64_t>(asset.skins.size())) {
    r.fail("skin", std::to_string(m.skin) + " is not -1 or one of the " + std::to_string(asset.skins.size()) + " skins before it");
    return false;
  }
  if (rigid < -1 || rigid >= static_cast<std::int64_t>(asset.skeleton.joint_count())) {
    r.fail("rigid_joint", std::to_string(rigid) + " is not -1 or a joint of the skeleton");
    return false;
  }
  m.rigid_joint = static_cast<JointIndex>(rigid);
  if (!read_counted_vectors<3>(r, m.positions, "positions")) return false;
  const std::size_t vertices = m.positions.size();
  auto per_vertex = [&](std::size_t count, const char* field) {
    if (count != 0 && count != vertices) {
      r.fail(field, std::to_string(count) + " values for " + std::to_string(vertices) + " vertices (0 or one per vertex)");
      return false;
    }
    return true;
  };
  if (!read_counted_vectors<3>(r, m.normals, "normals") || !per_vertex(m.normals.size(), "normals")) return false;
  if (!read_counted_vectors<2>(r, m.uv0, "uv0") || !per_vertex(m.uv0.size(), "uv0")) return false;
  std::uint32_t sets = 0;
  if (!r.u32(sets, "influence_set_count") || !r.fits(sets, 8, "influence_set_count")) return false;
  if (m.skin >= 0 && sets == 0) {
    r.fail("influence_set_count", "is 0 for a mesh skinned with skin " + std::to_string(m.skin));
    return false;
  }
  m.influences.resize(sets);
  const std::size_t skin_joints = m.skin >= 0 ? asset.skins[static_cast<std::size_t>(m.skin)].joints.size() : 0;
  for (std::uint32_t s = 0; s < sets; ++s) {
    r.scope = "influence set " + std::to_string(s) + " ";
    InfluenceSet& set = m.influences[s];
    std::uint32_t n = 0;
    if (!r.u32(n, "joint_count")) return false;
    if (n != vertices) {
      r.fail("joint_count", std::to_string(n) + " for " + std::to_string(vertices) + " vertices");
      return false;
    }
    if (!r.fits(n, 8, "joints")) return false;
    set.joints.resize(n);
    for (std::uint32_t v = 0; v < n; ++v) {
      for (int c = 0; c < 4; ++c) {
        std::uint32_t pair = 0;  // two u16 per u32, little-endian
        if (c % 2 == 0 && !r.u32(pair, "joints")) return false;
        if (c % 2 == 0) {
          set.joints[v][c] = static_cast<std::uint16_t>(pair & 0xFFFF);
          set.joints[v][c + 1] = static_cast<std::uint16_t>(pair >> 16);
        }
      }
      for (int c = 0; c < 4; ++c) {
        if (m.skin >= 0 && set.joints[v][c] >= skin_joints) {
          r.fail("joints", "vertex " + std::to_string(v) + " names skin joint " + std::to_string(set.joints[v][c]) + " of " + std::to_string(skin_joints));
          return false;
        }
      }
    }
    if (!r.u32(n, "weight_count")) return false;
    if (n != vertices) {
      r.fail("weight_count", std::to_string(n) + " for " + std::to_string(vertices) + " vertices");
      return false;
    }
    if (!read_vectors<4>(r, set.weights, n, "weights")) return false;
  }
  r.scope.clear();
  std::uint32_t indices = 0;
  if (!r.u32(indices, "index_count") || !r.fits(indices, 4, "indices")) return false;
  m.indices.resize(indices);
  for (std::uint32_t i = 0; i < indices; ++i) {
    if (!r.u32(m.indices[i], "indices")) return false;
    if (m.indices[i] >= vertices) {
      r.fail("indices", "index " + std::to_string(i) + " is " + std::to_string(m.indices[i]) + ", not one of the " + std::to_string(vertices) + " vertices");
      return false;
    }
  }
  if (indices % 3 != 0) {
    r.fail("index_count", std::to_string(indices) + " is not a whole number of triangles");
    return false;
  }
  std::uint32_t submeshes = 0;
  if (!r.u32(submeshes, "submesh_count") || !r.fits(submeshes, 12, "submesh_count")) return false;
  m.submeshes.resize(submeshes);
  for (std::uint32_t s = 0; s < submeshes; ++s) {
    r.scope = "submesh " + std::to_string(s) + " ";
    Submesh& sm = m.submeshes[s];
    if (!r.u32(sm.first_index, "first_index") || !r.u32(sm.index_count, "index_count") || !r.i32(sm.material, "material")) return false;
    if (std::uint64_t{sm.first_index} + sm.index_count > indices) {
      r.fail("index_count", "indices " + std::to_string(sm.first_index) + " + " + std::to_string(sm.index_count) + " run past the " + std::to_string(indices) + " indices");
      return false;
    }
    if (sm.material < -1 || sm.material >= static_cast<std::int64_t>(asset.materials.size())) {
      r.fail("material", std::to_string(sm.material) + " is not -1 or one of the " + std::to_string(asset.materials.size()) + " materials");
      return false;
    }
  }
  std::uint32_t targets = 0;
  if (!r.u32(targets, "morph_target_count") || !r.fits(targets, 12, "morph_target_count")) return false;
  m.morph_targets.resize(targets);
  for (std::uint32_t t = 0; t < targets; ++t) {
    r.scope = "morph target " + std::to_string(t) + " ";
    MorphTarget& mt = m.morph_targets[t];
    if (!r.string(mt.name, "name") || !read_counted_vectors<3>(r, mt.position_deltas, "position_deltas") ||
        !per_vertex(mt.position_deltas.size(), "position_deltas") ||
        !read_counted_vectors<3>(r, mt.normal_deltas, "normal_deltas") || !per_vertex(mt.normal_deltas.size(), "normal_deltas")) {
      return false;
    }
  }
  r.scope.clear();
  std::uint32_t weights = 0;
  if (!r.u32(weights, "morph_weight_count")) return false;
  if (weights != targets) {
    r.fail("morph_weight_count", std::to_string(weights) + " for " + std::to_string(targets) + " morph targets");
    return false;
  }
  if (!r.f32s(m.morph_weights, weights, "morph_weights")) return false;
  asset.meshes.push_back(std::move(m));
  return true;
}

bool read_clip(ByteReader& r, Asset& asset, const ImportLimits& limits) {
  std::string name;
  float duration = 0, tolerance = 0, distance = 0;
  std::uint32_t origin = 0, tracks = 0;
  if (!r.string(name, "name") || !r.f32(duration, "duration_s") || !r.u32(origin, "origin") ||
      !r.f32(tolerance, "tolerance_m") || !r.f32(distance, "virtual_vertex_distance_m") ||
      !r.u32(tracks, "joint_track_count") || !r.fits(tracks, 16, "joint_track_count")) {
    return false;
  }
  if (!std::isfinite(duration) || duration < 0) {
    r.fail("duration_s", "is not a finite number of seconds >= 0");
    return false;
  }
  ClipBuilder builder(name);
  builder.assume_unit_rotations();
  builder.extend_duration(duration);
  std::vector<float> times;
  std::vector<glm::vec3> vec3s;
  std::vector<glm::quat> quats;
  std::vector<float> weights;
  auto read_keys = [&](std::uint32_t& keys, Interpolation& interp) {
    std::uint32_t interp_code = 0;
    if (!r.u32(interp_code, "interpolation") || !r.u32(keys, "key_count")) return false;
    if (interp_code > 2) {
      r.fail("interpolation", std::to_string(interp_code) + " is not 0 (STEP), 1 (LINEAR) or 2 (CUBICSPLINE)");
      return false;
    }
    if (keys == 0 || keys > limits.max_keys) {
      r.fail("key_count", std::to_string(keys) + " keys: not between 1 and the limit of " + std::to_string(limits.max_keys));
      return false;
    }
    interp = static_cast<Interpolation>(interp_code);
    return r.f32s(times, keys, "times");
  };
  for (std::uint32_t i = 0; i < tracks; ++i) {
    r.scope = "joint track " + std::to_string(i) + " ";
    std::int32_t joint = 0;
    std::uint32_t target = 0, keys = 0;
    Interpolation interp{};
    if (!r.i32(joint, "joint") || !r.u32(target, "target")) return false;
    if (joint < 0 || joint >= static_cast<std::int64_t>(asset.skeleton.joint_count())) {
      r.fail("joint", std::to_string(joint) + " is not one of the skeleton's " + std::to_string(asset.skeleton.joint_count()) + " joints");
      return false;
    }
    if (target > 2) {
      r.fail("target", std::to_string(target) + " is not 0 (translation), 1 (rotation) or 2 (scale)");
      return false;
    }
    if (!read_keys(keys, interp)) return false;
    const std::uint64_t values = std::uint64_t{keys} * (interp == Interpolation::kCubicSpline ? 3 : 1);
    const auto j = static_cast<JointIndex>(joint);
    if (static_cast<TrackTarget>(target) == TrackTarget::kRotation) {
      if (!read_vectors<4>(r, quats, values, "values")) return false;
      builder.add_rotation(j, interp, times, quats);
    } else {
      if (!read_vectors<3>(r, vec3s, values, "values")) return false;
      if (static_cast<TrackTarget>(target) == TrackTarget::kTranslation) {
        builder.add_translation(j, interp, times, vec3s);
      } else {
        builder.add_scale(j, interp, times, vec3s);
      }
    }
  }
  r.scope.clear();
  if (!r.u32(tracks, "weights_track_count") || !r.fits(tracks, 16, "weights_track_count")) return false;
  for (std::uint32_t i = 0; i < tracks; ++i) {
    r.scope = "weights track " + std::to_string(i) + " ";
    std::uint32_t mesh = 0, count = 0, keys = 0;
    Interpolation interp{};
    if (!r.u32(mesh, "mesh") || !r.u32(count, "weight_count") || !read_keys(keys, interp)) return false;
    const std::uint64_t values = std::uint64_t{keys} * count * (interp == Interpolation::kCubicSpline ? 3 : 1);
    if (count == 0 || !r.fits(values, 4, "values")) {
      if (count == 0) r.fail("weight_count", "is 0");
      return false;
    }
    if (!r.f32s(weights, static_cast<std::size_t>(values), "values")) return false;
    builder.add_weights(mesh, count, interp, times, weights);
  }
  r.scope.clear();
  Result<Clip> clip = std::move(builder).build(asset.skeleton.joint_count());
  if (!clip) {
    r.fail("tracks", clip.error().message);
    return false;
  }
  if (clip->duration_s() != duration) {
    r.fail("duration_s", std::to_string(duration) + " s is less than the last key time, " + std::to_string(clip->duration_s()) + " s");
    return false;
  }
  asset.clips.push_back(std::move(clip).value());
  return true;
}

}  // namespace

Result<Asset> decode_native(std::span<const std::byte> bytes, const std::filesystem::path& file_name, const ImportOptions& options) {
  const std::string file = file_name.string();
  Result<NativeContainer> container = parse_native_container(bytes, file);
  if (!container) return container.error();
  Asset asset;
  asset.source = file_name;
  const auto& sections = container->sections;
  std::size_t skeletons = 0, materials = 0, images = 0;
  for (const NativeSection& s : sections) {
    skeletons += s.kind == static_cast<std::uint32_t>(NativeSectionKind::kSkeleton);
    materials += s.kind == static_cast<std::uint32_t>(NativeSectionKind::kMaterials);
    images += s.kind == static_cast<std::uint32_t>(NativeSectionKind::kImages);
  }
  if (skeletons != 1) return Error{file + ": sections: " + std::to_string(skeletons) + " skeleton sections (expected exactly one)"};
  if (materials > 1 || images > 1) return Error{file + ": sections: more than one materials or images section"};
  // Dependencies first: the skeleton, the images (materials name them), the materials and skins
  // (meshes name them), then meshes and clips in file order.
  constexpr NativeSectionKind kOrder[] = {NativeSectionKind::kSkeleton, NativeSectionKind::kImages, NativeSectionKind::kMaterials,
                                          NativeSectionKind::kSkin, NativeSectionKind::kMesh, NativeSectionKind::kClip};
  for (NativeSectionKind kind : kOrder) {
    for (std::size_t i = 0; i < sections.size(); ++i) {
      const NativeSection& s = sections[i];
      if (s.kind != static_cast<std::uint32_t>(kind)) continue;
      ByteReader r(s.payload, file + ": section " + std::to_string(i) + " (" + kind_name(s.kind) + ", payload at byte " +
                                  std::to_string(s.offset) + ")");
      switch (kind) {
        case NativeSectionKind::kSkeleton: read_skeleton(r, asset, options.limits); break;
        case NativeSectionKind::kImages: read_images(r, asset, options.limits); break;
        case NativeSectionKind::kMaterials: read_materials(r, asset); break;
        case NativeSectionKind::kSkin: read_skin(r, asset); break;
        case NativeSectionKind::kMesh: read_mesh(r, asset); break;
        case NativeSectionKind::kClip: read_clip(r, asset, options.limits); break;
        case NativeSectionKind::kCompressedClip:
        case NativeSectionKind::kMotionDatabase: break;
      }
      if (!r.finish()) return Error{r.error()};
    }
  }
  for (std::size_t i = 0; i < sections.size(); ++i) {
    if (sections[i].kind == 0 || sections[i].kind > static_cast<std::uint32_t>(NativeSectionKind::kMotionDatabase)) {
      asset.warnings.push_back(file + ": section " + std::to_string(i) + " has unknown kind " + std::to_string(sections[i].kind) +
                               " (skipped; written by a newer version?)");
    }
  }
  return asset;
}

}  // namespace sinew
