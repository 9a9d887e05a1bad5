// Binding, curves (docs/graph-format.md, "Curves"): the binding's curve names (the file's, then
// the meshes' morph targets), their defaults, what each clip node gives, the additives'
// reference values, the masks' curve weights, the mirror's pairs and each morph target's curve.
#include <algorithm>
#include <string>
#include <unordered_map>

#include "bind_steps.hpp"
#include "number_text.hpp"
#include "sinew/runtime/mirror.hpp"

namespace sinew::graph {
using detail::quoted;

std::uint32_t Binding::find_curve(std::string_view name) const {
  const auto it = std::find(curve_names_.begin(), curve_names_.end(), name);
  return it == curve_names_.end() ? kNoCurve : static_cast<std::uint32_t>(it - curve_names_.begin());
}

void Binding::morph_weights(std::size_t mesh, std::span<const float> curves, std::span<float> out) const {
  const auto targets = morph_curves(mesh);
  for (std::size_t t = 0; t < out.size(); ++t) {
    out[t] = t < targets.size() && targets[t] < curves.size() ? curves[targets[t]] : 0.0f;
  }
}

namespace {

// The sources of asset clip `clip` (its morph tracks, then its authored curves replacing them),
// contact feet excluded.
std::vector<BoundCurveSource> clip_sources(const Clip& clip, const ClipSettingsDesc* settings, std::span<const Mesh> meshes,
                                           const std::vector<std::vector<std::uint32_t>>& morph_curves,
                                           const Binding& b) {
  std::vector<BoundCurveSource> out;
  const auto put = [&](const BoundCurveSource& src) {
    for (BoundCurveSource& have : out) {
      if (have.curve == src.curve) {
        have = src;
        return;
      }
    }
    out.push_back(src);
  };
  for (const WeightsTrack& track : clip.weights_tracks()) {
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const Mesh& mesh = meshes[m];
      if (mesh.morph_track != track.mesh || mesh.morph_targets.size() != track.weight_count) continue;
      for (std::uint32_t t = 0; t < track.weight_count; ++t) {
        BoundCurveSource src;
        src.curve = morph_curves[m][t];
        src.keys = {clip.times().data() + track.times_offset, clip.weight_values().data() + track.values_offset,
                    track.key_count, track.weight_count, t, track.interpolation};
        // The first mesh of a name and track gives it (the others read the same values).
        if (std::none_of(out.begin(), out.end(), [&](const BoundCurveSource& h) { return h.curve == src.curve; })) put(src);
      }
    }
  }
  if (settings != nullptr) {
    for (const CurveKeysDesc& keys : settings->curves) {
      BoundCurveSource src;
      src.curve = b.find_curve(keys.name);
      src.keys = {keys.times_s.data(), keys.values.data(), static_cast<std::uint32_t>(keys.times_s.size()), 1, 0,
                  keys.interpolation};
      put(src);
    }
  }
  return out;
}

}  // namespace

std::optional<Error> BindSteps::curves(Binding& b) {
  const Definition& def = *b.definition_;
  const std::string& source = def.source();
  b.curve_names_.assign(def.curve_names().begin(), def.curve_names().end());
  b.curve_defaults_.assign(b.curve_names_.size(), 0.0f);
  std::vector<char> produced(b.curve_names_.size(), 0);
  for (std::size_t k = 0; k < produced.size(); ++k) produced[k] = def.curve_produced(k) ? 1 : 0;
  std::vector<char> has_default(b.curve_names_.size(), 0);
  b.morph_curves_.assign(b.meshes_.size(), {});
  for (std::size_t m = 0; m < b.meshes_.size(); ++m) {
    const Mesh& mesh = b.meshes_[m];
    for (std::size_t t = 0; t < mesh.morph_targets.size(); ++t) {
      const std::string name = mesh.morph_targets[t].name.empty() ? mesh.name + "#" + std::to_string(t) : mesh.morph_targets[t].name;
      std::uint32_t k = b.find_curve(name);
      if (k == kNoCurve) {
        if (b.curve_names_.size() >= kMaxCurves) {
          return Error{source + ": the graph and its asset have more than " + std::to_string(kMaxCurves) + " curves"};
        }
        b.curve_names_.push_back(name);
        b.curve_defaults_.push_back(0.0f);
        produced.push_back(1);
        has_default.push_back(0);
        k = static_cast<std::uint32_t>(b.curve_names_.size() - 1);
      }
      produced[k] = 1;
      if (has_default[k] == 0) {
        b.curve_defaults_[k] = t < mesh.morph_weights.size() ? mesh.morph_weights[t] : 0.0f;
        has_default[k] = 1;
      }
      b.morph_curves_[m].push_back(k);
    }
  }
  for (std::size_t k = 0; k < def.curve_names().size(); ++k) {
    if (produced[k] != 0) continue;
    return Error{source + ": " + def.curve_path(k) + ": unknown curve " + quoted(def.curve_names()[k]) +
                 " (no contact foot, authored curve, modify_curves node or morph target of the asset gives it)"};
  }
  const std::size_t n = b.curve_names_.size();

  std::unordered_map<std::size_t, std::size_t> settings_of;  // asset clip index -> "clips" entry
  for (std::size_t s = 0; s < def.clip_settings().size(); ++s) {
    const long index = find_clip_index(*b.asset_clips_, def.clip_settings()[s].clip);
    if (index >= 0) settings_of.emplace(static_cast<std::size_t>(index), s);
  }
  const auto sources_of = [&](std::size_t asset_index) {
    const auto found = settings_of.find(asset_index);
    return clip_sources((*b.asset_clips_)[asset_index], found == settings_of.end() ? nullptr : &def.clip_settings()[found->second],
                        b.meshes_, b.morph_curves_, b);
  };
  // Authored keys past the end of their clip would never play.
  for (const auto& [asset_index, s] : settings_of) {
    const Clip& clip = (*b.asset_clips_)[asset_index];
    for (const CurveKeysDesc& keys : def.clip_settings()[s].curves) {
      if (keys.times_s.back() > clip.duration_s() + 1e-6f) {
        return Error{source + ": /clips/" + std::to_string(s) + "/curves/" + detail::pointer_token(keys.name) +
                     "/times: the last key is at " + std::to_string(keys.times_s.back()) + " s, past the end of clip " +
                     quoted(clip.name()) + " (" + std::to_string(clip.duration_s()) + " s)"};
      }
    }
  }
  const std::size_t feet = def.contacts().feet.size();
  b.curve_sources_.assign(def.clips().size(), {});
  for (std::size_t c = 0; c < def.clips().size(); ++c) {
    std::vector<BoundCurveSource>& out = b.curve_sources_[c];
    for (std::size_t f = 0; f < feet; ++f) {
      BoundCurveSource src;
      src.curve = static_cast<std::uint32_t>(f);  // the contact feet are the first curves
      src.foot = static_cast<std::uint32_t>(f);
      out.push_back(src);
    }
    for (const BoundCurveSource& src : sources_of(b.clip_indices_[c])) {
      const auto same = std::find_if(out.begin(), out.end(), [&](const BoundCurveSource& h) { return h.curve == src.curve; });
      if (same != out.end()) {
        *same = src;  // an authored curve named like a contact foot replaces the contact
      } else {
        out.push_back(src);
      }
    }
  }

  // The additives' references: the clip's curves at its reference frame (the rest pose: defaults).
  b.additive_reference_curves_.assign(def.additives().size() * n, 0.0f);
  for (std::size_t a = 0; a < def.additives().size(); ++a) {
    const AdditiveNode& add = def.additives()[a];
    const std::span<float> ref = std::span<float>(b.additive_reference_curves_).subspan(a * n, n);
    std::copy(b.curve_defaults_.begin(), b.curve_defaults_.end(), ref.begin());
    const std::uint32_t c = def.nodes()[add.clip_node].index;
    std::vector<BoundCurveSource> sources;
    float time_s = 0.0f;
    switch (add.reference.kind) {
      case AdditiveReferenceDesc::Kind::kRest: continue;
      case AdditiveReferenceDesc::Kind::kFirstFrame: sources = b.curve_sources_[c]; break;
      case AdditiveReferenceDesc::Kind::kClipFrame: {
        const long index = find_clip_index(*b.asset_clips_, add.reference.clip);
        if (index < 0) continue;  // layers() reported it
        sources = sources_of(static_cast<std::size_t>(index));
        time_s = static_cast<float>(add.reference.time_s);
        // Contact ranges are bound per clip node: another clip's frame has its contact feet at 0.
        break;
      }
    }
    for (const BoundCurveSource& src : sources) {
      ref[src.curve] = src.foot != kNoCurve ? contact_at(b.contact_ranges(c, src.foot), static_cast<double>(time_s))
                                            : sample_scalar_keys(src.keys, time_s);
    }
  }

  const std::size_t joints = b.skeleton_->joint_count();
  b.mask_moves_joints_.assign(def.masks().size(), 0);
  for (std::size_t m = 0; m < def.masks().size(); ++m) {
    const auto w = std::span<const float>(b.mask_weights_).subspan(m * joints, joints);
    b.mask_moves_joints_[m] = std::any_of(w.begin(), w.end(), [](float x) { return x != 0.0f; }) ? 1 : 0;
  }
  b.mask_curve_weights_.assign(def.masks().size() * n, 0.0f);
  for (std::size_t m = 0; m < def.masks().size(); ++m) {
    for (const MaskCurveDesc& curve : def.masks()[m].desc.curves) {
      b.mask_curve_weights_[m * n + b.find_curve(curve.name)] = static_cast<float>(curve.weight);
    }
  }

  b.mirrored_curves_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t other = b.find_curve(mirrored_joint_name(b.curve_names_[k]));
    const bool mutual = other != kNoCurve && mirrored_joint_name(b.curve_names_[other]) == b.curve_names_[k];
    b.mirrored_curves_[k] = mutual ? other : static_cast<std::uint32_t>(k);
  }
  return {};
}

}  // namespace sinew::graph
