// Writing and reading the motion-matching database file (docs/motion-matching.md, "The database
// file"): the .sinew container with the skeleton section and one motion-database section.
#include "sinew/import/motion_database_file.hpp"

#include <fstream>
#include <iterator>

#include "native_bytes.hpp"
#include "sinew/import/native.hpp"

namespace sinew {
namespace {

using native::ByteReader;
using native::ByteWriter;

constexpr std::uint32_t kMaxOffsets = 64;

std::vector<std::byte> payload(const MotionDatabase& db) {
  const MotionDatabaseDesc& d = db.desc();
  ByteWriter w;
  w.u32(kMotionDatabaseVersion);
  w.f32(d.sample_rate_hz);
  w.u32(d.skeleton_joint_count);
  w.u64(d.skeleton_fingerprint);
  w.string(d.root_joint);
  w.f32s(&d.root_forward.x, 3);
  w.u32(db.dims());
  w.u32(static_cast<std::uint32_t>(d.channels.size()));
  for (const MotionChannel& ch : d.channels) {
    w.string(ch.name);
    w.u32(static_cast<std::uint32_t>(ch.kind));
    w.string(ch.joint);
    w.string(ch.group);
    w.f32(ch.weight);
    w.u32(ch.first_dim);
    w.u32(ch.dims);
    w.u32(static_cast<std::uint32_t>(ch.offsets_s.size()));
    w.f32s(ch.offsets_s.data(), ch.offsets_s.size());
  }
  w.f32s(d.mean.data(), d.mean.size());
  w.f32s(d.scale.data(), d.scale.size());
  w.u32(static_cast<std::uint32_t>(d.tag_names.size()));
  for (const std::string& t : d.tag_names) w.string(t);
  w.u32(static_cast<std::uint32_t>(d.clips.size()));
  for (const MotionClipInfo& c : d.clips) {
    w.string(c.name);
    w.f32(c.duration_s);
    w.u32(c.key_count);
  }
  w.u32(static_cast<std::uint32_t>(d.frames.size()));
  for (const MotionFrame& f : d.frames) {
    w.u32(f.clip);
    w.u32(f.key);
    w.u32(f.tags);
  }
  w.f32s(d.raw_features.data(), d.raw_features.size());
  return std::move(w.data());
}

bool read_payload(ByteReader& r, MotionDatabaseDesc& d, const std::string& file) {
  std::uint32_t version = 0;
  if (!r.u32(version, "version")) return false;
  if (version != kMotionDatabaseVersion) {
    r.fail("version", std::to_string(version) + " (this reader reads motion database version " + std::to_string(kMotionDatabaseVersion) +
                          "; rebuild it with sinew mm build)");
    return false;
  }
  (void)file;
  std::uint32_t dims = 0, channels = 0, tags = 0, clips = 0, frames = 0;
  r.f32(d.sample_rate_hz, "sample_rate_hz");
  r.u32(d.skeleton_joint_count, "skeleton_joint_count");
  r.u64(d.skeleton_fingerprint, "skeleton_fingerprint");
  r.string(d.root_joint, "root_joint");
  r.f32(d.root_forward.x, "root_forward");
  r.f32(d.root_forward.y, "root_forward");
  r.f32(d.root_forward.z, "root_forward");
  r.u32(dims, "dims");
  if (r.ok() && (dims == 0 || dims > kMotionMaxDims)) r.fail("dims", std::to_string(dims) + " (1 to " + std::to_string(kMotionMaxDims) + ")");
  r.u32(channels, "channel_count");
  if (r.ok() && (channels == 0 || channels > dims)) r.fail("channel_count", std::to_string(channels) + " (1 to dims)");
  for (std::uint32_t c = 0; c < channels && r.ok(); ++c) {
    r.scope = "channel " + std::to_string(c) + " ";
    MotionChannel ch;
    std::uint32_t kind = 0, offsets = 0;
    r.string(ch.name, "name");
    r.u32(kind, "kind");
    ch.kind = static_cast<MotionChannelKind>(kind);
    if (r.ok() && std::string(motion_channel_kind_name(ch.kind)) == "unknown") r.fail("kind", std::to_string(kind) + " is not a channel kind");
    r.string(ch.joint, "joint");
    r.string(ch.group, "group");
    r.f32(ch.weight, "weight");
    r.u32(ch.first_dim, "first_dim");
    r.u32(ch.dims, "dims");
    r.u32(offsets, "offset_count");
    if (r.ok() && offsets > kMaxOffsets) r.fail("offset_count", std::to_string(offsets) + " (at most " + std::to_string(kMaxOffsets) + ")");
    if (r.ok()) r.f32s(ch.offsets_s, offsets, "offsets_s");
    d.channels.push_back(std::move(ch));
  }
  r.scope.clear();
  r.f32s(d.mean, dims, "mean");
  r.f32s(d.scale, dims, "scale");
  r.u32(tags, "tag_count");
  if (r.ok() && tags > 32) r.fail("tag_count", std::to_string(tags) + " (at most 32)");
  for (std::uint32_t t = 0; t < tags && r.ok(); ++t) {
    d.tag_names.emplace_back();
    r.string(d.tag_names.back(), "tag name");
  }
  r.u32(clips, "clip_count");
  if (!r.fits(clips, 12, "clip_count")) return false;
  for (std::uint32_t c = 0; c < clips && r.ok(); ++c) {
    r.scope = "clip " + std::to_string(c) + " ";
    MotionClipInfo info;
    r.string(info.name, "name");
    r.f32(info.duration_s, "duration_s");
    r.u32(info.key_count, "key_count");
    d.clips.push_back(std::move(info));
  }
  r.scope.clear();
  r.u32(frames, "frame_count");
  if (!r.fits(frames, 12, "frame_count")) return false;
  d.frames.resize(frames);
  for (MotionFrame& f : d.frames) {
    r.u32(f.clip, "frame clip");
    r.u32(f.key, "frame key");
    r.u32(f.tags, "frame tags");
  }
  r.f32s(d.raw_features, std::size_t{frames} * dims, "features");
  return r.finish();
}

}  // namespace

Result<std::vector<std::byte>> encode_motion_database(const MotionDatabase& db, const Skeleton& skeleton) {
  if (auto e = check_motion_database_skeleton(db, skeleton, "encode_motion_database")) return *e;
  Asset asset;
  asset.skeleton = skeleton;
  NativeWriteOptions options;
  options.meshes = false;
  options.extra_sections.push_back({static_cast<std::uint32_t>(NativeSectionKind::kMotionDatabase), payload(db)});
  return encode_native(asset, options);
}

Result<std::size_t> write_motion_database(const std::filesystem::path& file, const MotionDatabase& db, const Skeleton& skeleton) {
  Result<std::vector<std::byte>> bytes = encode_motion_database(db, skeleton);
  if (!bytes) return Error{file.string() + ": " + bytes.error().message};
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) return Error{file.string() + ": cannot open it for writing"};
  out.write(reinterpret_cast<const char*>(bytes->data()), static_cast<std::streamsize>(bytes->size()));
  out.close();
  if (!out) return Error{file.string() + ": writing it failed"};
  return bytes->size();
}

Result<MotionDatabase> decode_motion_database(std::span<const std::byte> bytes, const std::string& file_name, const Skeleton* made_for) {
  Result<NativeContainer> container = parse_native_container(bytes, file_name);
  if (!container) return container.error();
  const NativeSection* section = nullptr;
  std::size_t index = 0;
  for (std::size_t i = 0; i < container->sections.size(); ++i) {
    if (container->sections[i].kind != static_cast<std::uint32_t>(NativeSectionKind::kMotionDatabase)) continue;
    if (section != nullptr) return Error{file_name + ": sections: more than one motion database section"};
    section = &container->sections[i];
    index = i;
  }
  if (section == nullptr) return Error{file_name + ": sections: no motion database section (a .sinew file, but not a motion database)"};
  const std::string where = file_name + ": section " + std::to_string(index) + " (motion database, payload at byte " + std::to_string(section->offset) + ")";
  ByteReader r(section->payload, where);
  MotionDatabaseDesc desc;
  if (!read_payload(r, desc, file_name)) return Error{r.error()};
  Result<MotionDatabase> db = MotionDatabase::create(std::move(desc));
  if (!db) return Error{where + ": " + db.error().message};
  if (made_for != nullptr) {
    if (auto e = check_motion_database_skeleton(*db, *made_for, file_name)) return *e;
  }
  return db;
}

Result<MotionDatabase> read_motion_database(const std::filesystem::path& file, const Skeleton* made_for, std::uint64_t max_file_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return Error{file.string() + ": is a folder, not a motion database file"};
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return Error{file.string() + ": cannot read it: " + ec.message()};
  if (size > max_file_bytes) return Error{file.string() + ": " + std::to_string(size) + " bytes exceed the limit of " + std::to_string(max_file_bytes)};
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file.string() + ": cannot open it"};
  std::vector<std::byte> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) return Error{file.string() + ": cannot read it (shorter than its size)"};
  return decode_motion_database(bytes, file.string(), made_for);
}

std::optional<Error> check_motion_database_skeleton(const MotionDatabase& db, const Skeleton& skeleton, const std::string& file_name) {
  const MotionDatabaseDesc& d = db.desc();
  if (d.skeleton_joint_count != skeleton.joint_count() || d.skeleton_fingerprint != skeleton_fingerprint(skeleton)) {
    char hex[2][17];
    std::snprintf(hex[0], sizeof hex[0], "%016llx", static_cast<unsigned long long>(d.skeleton_fingerprint));
    std::snprintf(hex[1], sizeof hex[1], "%016llx", static_cast<unsigned long long>(skeleton_fingerprint(skeleton)));
    return Error{file_name + ": made for another skeleton (" + std::to_string(d.skeleton_joint_count) + " joints, fingerprint " + hex[0] +
                 "; this one has " + std::to_string(skeleton.joint_count()) + " joints, fingerprint " + hex[1] +
                 ": joint names or parents differ)"};
  }
  return std::nullopt;
}

}  // namespace sinew
