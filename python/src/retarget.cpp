// sinew.retarget and sinew.write_glb: one humanoid's clips on another (docs/retargeting.md), and
// an asset written as binary glTF.
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "common.hpp"
#include "sinew/import/gltf_writer.hpp"
#include "sinew/offline/retarget_clip.hpp"
#include "sinew/offline/retarget_profile.hpp"

namespace sinew::python {
namespace {

std::optional<offline::RetargetProfile> read_profile(const std::optional<std::filesystem::path>& file) {
  if (!file) return std::nullopt;
  std::ifstream in(*file, std::ios::binary);
  if (!in) throw SinewError(file->string() + ": cannot open the retarget profile");
  std::stringstream text;
  text << in.rdbuf();
  return take(offline::parse_profile(text.str(), file->string()));
}

py::dict quality_dict(const offline::RetargetQuality& q) {
  py::list feet, chains;
  for (const auto& f : q.feet) {
    py::dict d;
    d["chain"] = f.chain;
    d["planted_frames"] = f.planted_frames;
    d["source_speed"] = f.source_speed;
    d["target_speed"] = f.target_speed;
    d["source_speed_hips"] = f.source_speed_hips;
    d["target_speed_hips"] = f.target_speed_hips;
    d["source_cm_s"] = f.source_speed_hips * offline::kReportHipHeightCm;
    d["target_cm_s"] = f.target_speed_hips * offline::kReportHipHeightCm;
    feet.append(d);
  }
  for (const auto& c : q.chains) {
    py::dict d;
    d["chain"] = c.name;
    d["bones"] = c.bones;
    d["mean_direction_deg"] = c.mean_direction_deg;
    d["max_direction_deg"] = c.max_direction_deg;
    chains.append(d);
  }
  py::dict d;
  d["clip"] = q.clip;
  d["rate_hz"] = q.rate_hz;
  d["hip_height_ratio"] = q.hip_height_ratio;
  d["max_source_step_deg"] = q.max_source_step_deg;
  d["max_target_step_deg"] = q.max_target_step_deg;
  d["max_target_step_joint"] = q.max_target_step_joint;
  d["feet"] = feet;
  d["chains"] = chains;
  return d;
}

}  // namespace

void bind_retarget(py::module_& m) {
  m.def("retarget",
      [](const PyAsset& source, const PyAsset& target, std::optional<std::vector<std::string>> clips, float fps,
         const std::string& reference, std::optional<std::filesystem::path> source_profile,
         std::optional<std::filesystem::path> target_profile, bool report) -> py::object {
        if (reference != "tpose" && reference != "rest") throw SinewError("retarget: reference: 'tpose' or 'rest', not '" + reference + "'");
        if (!(fps > 0.0f && fps <= 1000.0f)) throw SinewError("retarget: fps: in (0, 1000]");
        const Asset& src = *source.asset;
        std::vector<std::size_t> picked;
        if (!clips) {
          for (std::size_t c = 0; c < src.clips.size(); ++c) picked.push_back(c);
        } else {
          for (const std::string& name : *clips) {
            const auto c = src.find_clip(name);
            if (!c) throw SinewError("retarget: " + src.source.string() + " has no clip '" + name + "'");
            picked.push_back(*c);
          }
        }
        if (picked.empty()) throw SinewError("retarget: " + src.source.string() + ": no clips to retarget");
        const auto sp = read_profile(source_profile), tp = read_profile(target_profile);
        auto out = std::make_shared<Asset>(*target.asset);
        std::vector<Clip> baked;
        py::list reports;
        {
          py::gil_scoped_release release;
          auto r = take(offline::make_retargeter(
              {&src.skeleton, src.source.string(), sp ? &*sp : nullptr, source_profile ? source_profile->string() : std::string()},
              {&out->skeleton, out->source.string(), tp ? &*tp : nullptr, target_profile ? target_profile->string() : std::string()},
              reference == "rest" ? offline::ReferencePose::kRest : offline::ReferencePose::kTPose));
          for (std::size_t c : picked) {
            baked.push_back(take(offline::bake_retargeted_clip(r, src.clips[c], fps)));
            if (report) {
              const offline::RetargetQuality q = offline::measure_retarget(r, src.clips[c]);
              py::gil_scoped_acquire acquire;
              reports.append(quality_dict(q));
            }
          }
        }
        out->clips = std::move(baked);
        PyAsset result{std::shared_ptr<const Asset>(std::move(out))};
        if (report) return py::make_tuple(result, reports);
        return py::cast(result);
      },
      py::arg("source"), py::arg("target"), py::arg("clips") = py::none(), py::arg("fps") = 60.0f,
      py::arg("reference") = "tpose", py::arg("source_profile") = py::none(), py::arg("target_profile") = py::none(),
      py::arg("report") = false,
      "A new Asset: `target` (a sinew.Asset) with the clips of `source` (names; default every clip) "
      "retargeted onto it, as `sinew retarget` does (docs/retargeting.md): the humanoid auto map on each "
      "side unless a profile file is given, T-pose references ('rest' for the rests), keys at `fps`. "
      "report=True returns (asset, reports), one dict per clip with the quality figures of `sinew retarget "
      "--report --json`. Raises SinewError naming the file and the joint.");
  m.def("write_glb",
      [](const PyAsset& asset, const std::filesystem::path& path) {
        GltfWriteResult r;
        {
          py::gil_scoped_release release;
          r = take(write_glb(path, *asset.asset));
        }
        return r.bytes;
      },
      py::arg("asset"), py::arg("path"),
      "Writes the asset as binary glTF 2.0 (skeleton, skins, meshes, materials, clips; docs/retargeting.md, "
      "\"glTF output\"). Returns the bytes written.");
}

}  // namespace sinew::python
