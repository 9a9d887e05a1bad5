// --clips-from FILE --retarget humanoid|PROFILE (docs/retargeting.md, "--retarget").
#include "retarget_clips.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sinew/offline/retarget_clip.hpp"
#include "sinew/offline/retarget_profile.hpp"

namespace sinew::cli {

namespace {

// A profile file read and parsed; errors after `label`, `hint` after a file that cannot be opened.
Result<offline::RetargetProfile> read_profile(const std::string& file, const std::string& label, const std::string& hint) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{label + ": " + file + ": cannot open the retarget profile" + hint};
  std::stringstream text;
  text << in.rdbuf();
  auto parsed = offline::parse_profile(text.str(), file);
  if (!parsed) return Error{label + ": " + parsed.error().message};
  return std::move(*parsed);
}

}  // namespace

std::optional<Error> add_retargeted_clips(Asset& model, const std::string& model_path, const Asset& clip_file,
                                          const std::string& clip_path, const std::string& retarget,
                                          const RetargetLabels& at, const std::string& source_profile) {
  if (retarget.empty()) return Error{at.retarget + ": empty; give humanoid or a profile file"};
  offline::RetargetProfile profile;
  const bool given = retarget != "humanoid";
  if (given) {
    auto read = read_profile(retarget, at.retarget, " (or give humanoid)");
    if (!read) return read.error();
    profile = std::move(*read);
  }
  offline::RetargetProfile source;
  if (!source_profile.empty()) {
    auto read = read_profile(source_profile, at.source_profile, "");
    if (!read) return read.error();
    source = std::move(*read);
  }
  if (clip_file.clips.empty()) return Error{at.clips + ": " + clip_path + ": no clips to retarget"};
  auto retargeter = offline::make_retargeter({&clip_file.skeleton, clip_path, source_profile.empty() ? nullptr : &source,
                                              source_profile},
                                             {&model.skeleton, model_path, given ? &profile : nullptr, given ? retarget : std::string()},
                                             offline::ReferencePose::kTPose);
  if (!retargeter) return Error{at.retarget + ": " + retargeter.error().message};
  const std::string stem = std::filesystem::path(clip_path).filename().string();
  std::vector<std::string> names;  // the model's clips' and those given so far
  for (const Clip& c : model.clips) names.push_back(c.name());
  auto taken = [&](const std::string& name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  std::vector<Clip> baked;
  for (std::size_t c = 0; c < clip_file.clips.size(); ++c) {
    const std::string& original = clip_file.clips[c].name();
    std::string name = original;
    if (!name.empty() && taken(name)) {
      name = original + " (" + stem + ")";
      for (int k = 2; taken(name); ++k) name = original + " (" + stem + ") " + std::to_string(k);
      model.warnings.push_back(clip_path + ": clip '" + original + "' renamed '" + name + "' (the model has one of that name)");
    }
    names.push_back(name);
    auto clip = offline::bake_retargeted_clip(*retargeter, clip_file.clips[c], 60.0f, name);
    if (!clip) return Error{at.retarget + ": " + clip_path + ": clip '" + clip_file.clip_label(c) + "': " + clip.error().message};
    baked.push_back(std::move(*clip));
  }
  for (Clip& clip : baked) model.clips.push_back(std::move(clip));
  return std::nullopt;
}

}  // namespace sinew::cli
