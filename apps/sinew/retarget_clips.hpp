// `--clips-from FILE --retarget humanoid|PROFILE` (inspect, pose, render, view) and a graph file's
// {"file", "retarget"} clips_from entries: the clips of a file on another humanoid skeleton,
// retargeted onto the model (docs/retargeting.md, "--retarget").
#pragma once

#include <optional>
#include <string>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::cli {

// Retargets every clip of `clip_file` (read from `clip_path`) onto `model` (read from `model_path`)
// and appends them to model.clips, renaming a clip whose name is taken to "NAME (FILE)" (then
// " 2", " 3", ...). `retarget` is "humanoid" (the auto map on both skeletons) or the path of a
// profile JSON for the model's skeleton; `source_profile` the path of one for the clip file's
// skeleton (empty: its auto map). Clips are baked at
// 60 Hz from T-pose-aligned references. Errors name the file at fault, after the label of the
// setting they concern (`at`: the command line's options, or a graph file's JSON pointers).
struct RetargetLabels {
  std::string clips = "--clips-from";  // errors of the clip file
  std::string retarget = "--retarget";  // errors of the retarget setting or the retargeting
  std::string source_profile = "--source-profile";  // errors of the clip file's profile
};
std::optional<Error> add_retargeted_clips(Asset& model, const std::string& model_path, const Asset& clip_file,
                                          const std::string& clip_path, const std::string& retarget,
                                          const RetargetLabels& at = {}, const std::string& source_profile = {});

}  // namespace sinew::cli
