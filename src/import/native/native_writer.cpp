// Writing .sinew files (docs/clip-formats.md, "The .sinew format").
#include <fstream>
#include <limits>

#include "native_bytes.hpp"
#include "sinew/import/native.hpp"

namespace sinew {
namespace {

using native::ByteWriter;

constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint32_t>::max();

struct Section {
  std::uint32_t kind;
  std::vector<std::byte> payload;
};

template <typename T>
const float* floats(const T* p) { return reinterpret_cast<const float*>(p); }

void write_vec3s(ByteWriter& w, std::span<const glm::vec3> v) { w.f32s(floats(v.data()), v.size() * 3); }

void write_counted_vec3s(ByteWriter& w, std::span<const glm::vec3> v) {
  w.u32(static_cast<std::uint32_t>(v.size()));
  write_vec3s(w, v);
}

std::vector<std::byte> skeleton_payload(const Asset& asset) {
  ByteWriter w;
  const Skeleton& s = asset.skeleton;
  w.u32(static_cast<std::uint32_t>(s.joint_count()));
  for (std::size_t j = 0; j < s.joint_count(); ++j) {
    w.i32(s.parents()[j]);
    w.string(s.names()[j]);
    const Transform& t = s.rest_local()[j];
    const float rest[10] = {t.translation.x, t.translation.y, t.translation.z, t.rotation.x, t.rotation.y,
                            t.rotation.z,    t.rotation.w,    t.scale.x,       t.scale.y,    t.scale.z};
    w.f32s(rest, 10);
    w.i32(j < asset.joint_node.size() ? asset.joint_node[j] : -1);
    w.u32(j < asset.is_skin_joint.size() && asset.is_skin_joint[j] ? 1u : 0u);
  }
  return std::move(w.data());
}

std::vector<std::byte> skin_payload(const Skin& skin) {
  ByteWriter w;
  w.string(skin.name);
  w.u32(static_cast<std::uint32_t>(skin.joints.size()));
  for (std::size_t k = 0; k < skin.joints.size(); ++k) {
    w.i32(skin.joints[k]);
    const glm::mat4 m = k < skin.inverse_bind.size() ? skin.inverse_bind[k] : glm::mat4(1.0f);
    w.f32s(&m[0][0], 16);
  }
  return std::move(w.data());
}

std::vector<std::byte> clip_payload(const Clip& clip, const NativeClipOrigin& origin) {
  ByteWriter w;
  w.string(clip.name());
  w.f32(clip.duration_s());
  w.u32(origin.reduced ? 1u : 0u);
  w.f32(origin.tolerance_m);
  w.f32(origin.virtual_vertex_distance_m);
  w.u32(static_cast<std::uint32_t>(clip.joint_tracks().size()));
  for (const JointTrack& t : clip.joint_tracks()) {
    w.i32(t.joint);
    w.u32(static_cast<std::uint32_t>(t.target));
    w.u32(static_cast<std::uint32_t>(t.interpolation));
    w.u32(t.key_count);
    w.f32s(clip.times().data() + t.times_offset, t.key_count);
    const std::size_t values = t.key_count * (t.interpolation == Interpolation::kCubicSpline ? 3u : 1u);
    if (t.target == TrackTarget::kRotation) {
      w.f32s(floats(clip.quat_values().data() + t.values_offset), values * 4);  // x, y, z, w (GLM_FORCE_XYZW_ONLY)
    } else {
      write_vec3s(w, clip.vec3_values().subspan(t.values_offset, values));
    }
  }
  w.u32(static_cast<std::uint32_t>(clip.weights_tracks().size()));
  for (const WeightsTrack& t : clip.weights_tracks()) {
    w.u32(t.mesh);
    w.u32(t.weight_count);
    w.u32(static_cast<std::uint32_t>(t.interpolation));
    w.u32(t.key_count);
    w.f32s(clip.times().data() + t.times_offset, t.key_count);
    const std::size_t values = std::size_t{t.key_count} * t.weight_count * (t.interpolation == Interpolation::kCubicSpline ? 3u : 1u);
    w.f32s(clip.weight_values().data() + t.values_offset, values);
  }
  return std::move(w.data());
}

std::vector<std::byte> mesh_payload(const Mesh& m) {
  ByteWriter w;
  w.string(m.name);
  w.i32(m.skin);
  w.i32(m.rigid_joint);
  w.u32(m.morph_track);
  write_counted_vec3s(w, m.positions);
  write_counted_vec3s(w, m.normals);
  w.u32(static_cast<std::uint32_t>(m.uv0.size()));
  w.f32s(floats(m.uv0.data()), m.uv0.size() * 2);
  w.u32(static_cast<std::uint32_t>(m.influences.size()));
  for (const InfluenceSet& set : m.influences) {
    w.u32(static_cast<std::uint32_t>(set.joints.size()));
    for (const glm::u16vec4& j : set.joints) {
      for (int c = 0; c < 4; ++c) w.u16(j[c]);
    }
    w.u32(static_cast<std::uint32_t>(set.weights.size()));
    w.f32s(floats(set.weights.data()), set.weights.size() * 4);
  }
  w.u32(static_cast<std::uint32_t>(m.indices.size()));
  for (std::uint32_t i : m.indices) w.u32(i);
  w.u32(static_cast<std::uint32_t>(m.submeshes.size()));
  for (const Submesh& s : m.submeshes) {
    w.u32(s.first_index);
    w.u32(s.index_count);
    w.i32(s.material);
  }
  w.u32(static_cast<std::uint32_t>(m.morph_targets.size()));
  for (const MorphTarget& t : m.morph_targets) {
    w.string(t.name);
    write_counted_vec3s(w, t.position_deltas);
    write_counted_vec3s(w, t.normal_deltas);
  }
  w.u32(static_cast<std::uint32_t>(m.morph_weights.size()));
  w.f32s(m.morph_weights.data(), m.morph_weights.size());
  return std::move(w.data());
}

std::vector<std::byte> materials_payload(std::span<const Material> materials) {
  ByteWriter w;
  w.u32(static_cast<std::uint32_t>(materials.size()));
  for (const Material& m : materials) {
    w.string(m.name);
    w.f32s(&m.base_color_factor.x, 4);
    w.i32(m.base_color_texture);
    w.u32(m.double_sided ? 1u : 0u);
  }
  return std::move(w.data());
}

std::vector<std::byte> images_payload(std::span<const Image> images) {
  ByteWriter w;
  w.u32(static_cast<std::uint32_t>(images.size()));
  for (const Image& im : images) {
    w.string(im.name);
    w.u32(static_cast<std::uint32_t>(im.width));
    w.u32(static_cast<std::uint32_t>(im.height));
    w.bytes(std::as_bytes(std::span(im.rgba8)));
    w.pad(4);
  }
  return std::move(w.data());
}

// The largest array the asset would write (each is written with a u32 count).
std::uint64_t largest_array(const Asset& asset) {
  std::uint64_t n = asset.skeleton.joint_count();
  for (const Clip& c : asset.clips) n = std::max<std::uint64_t>(n, c.weight_values().size());
  for (const Mesh& m : asset.meshes) {
    n = std::max<std::uint64_t>(n, m.positions.size());
    n = std::max<std::uint64_t>(n, m.indices.size());
  }
  for (const Image& im : asset.images) n = std::max<std::uint64_t>(n, im.rgba8.size());
  return n;
}

}  // namespace

Result<std::vector<std::byte>> encode_native(const Asset& asset, const NativeWriteOptions& options) {
  if (!options.clip_origins.empty() && options.clip_origins.size() != asset.clips.size()) {
    return Error{"encode_native: " + std::to_string(options.clip_origins.size()) + " clip origins for " +
                 std::to_string(asset.clips.size()) + " clips"};
  }
  if (largest_array(asset) > kMaxCount) {
    return Error{"encode_native: an array of the asset has more than 2^32 - 1 elements"};
  }
  for (const Image& im : asset.images) {
    if (im.width < 0 || im.height < 0 ||
        im.rgba8.size() != static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) * 4) {
      return Error{"encode_native: image '" + im.name + "' has " + std::to_string(im.rgba8.size()) +
                   " bytes for " + std::to_string(im.width) + " x " + std::to_string(im.height) + " RGBA8 pixels"};
    }
  }
  std::vector<Section> sections;
  sections.push_back({static_cast<std::uint32_t>(NativeSectionKind::kSkeleton), skeleton_payload(asset)});
  if (options.meshes) {
    if (!asset.images.empty()) sections.push_back({static_cast<std::uint32_t>(NativeSectionKind::kImages), images_payload(asset.images)});
    if (!asset.materials.empty()) sections.push_back({static_cast<std::uint32_t>(NativeSectionKind::kMaterials), materials_payload(asset.materials)});
    for (const Skin& s : asset.skins) sections.push_back({static_cast<std::uint32_t>(NativeSectionKind::kSkin), skin_payload(s)});
    for (const Mesh& m : asset.meshes) sections.push_back({static_cast<std::uint32_t>(NativeSectionKind::kMesh), mesh_payload(m)});
  }
  for (std::size_t c = 0; c < asset.clips.size(); ++c) {
    const NativeClipOrigin origin = options.clip_origins.empty() ? NativeClipOrigin{} : options.clip_origins[c];
    sections.push_back({static_cast<std::uint32_t>(NativeSectionKind::kClip), clip_payload(asset.clips[c], origin)});
  }
  for (const NativeExtraSection& extra : options.extra_sections) sections.push_back({extra.kind, extra.payload});

  ByteWriter w;
  std::uint64_t offset = native::kHeaderBytes + native::kSectionEntryBytes * sections.size();
  std::vector<std::uint64_t> offsets;
  for (const Section& s : sections) {
    offset = (offset + native::kSectionAlignment - 1) / native::kSectionAlignment * native::kSectionAlignment;
    offsets.push_back(offset);
    offset += s.payload.size();
  }
  for (unsigned char c : native::kMagic) w.u8(c);
  w.u16(kNativeVersionMajor);
  w.u16(kNativeVersionMinor);
  w.u32(static_cast<std::uint32_t>(native::kHeaderBytes));
  w.u32(static_cast<std::uint32_t>(sections.size()));
  w.u32(0);  // flags
  w.u64(offset);  // file_bytes
  for (std::size_t i = 0; i < sections.size(); ++i) {
    w.u32(sections[i].kind);
    w.u32(0);  // flags
    w.u64(offsets[i]);
    w.u64(sections[i].payload.size());
  }
  for (std::size_t i = 0; i < sections.size(); ++i) {
    w.pad(native::kSectionAlignment);
    w.bytes(sections[i].payload);
  }
  return std::move(w.data());
}

Result<std::size_t> write_native(const std::filesystem::path& file, const Asset& asset, const NativeWriteOptions& options) {
  Result<std::vector<std::byte>> bytes = encode_native(asset, options);
  if (!bytes) return Error{file.string() + ": " + bytes.error().message};
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) return Error{file.string() + ": cannot open it for writing"};
  out.write(reinterpret_cast<const char*>(bytes->data()), static_cast<std::streamsize>(bytes->size()));
  out.close();
  if (!out) return Error{file.string() + ": writing it failed"};
  return bytes->size();
}

}  // namespace sinew
