// sinew.MotionDatabase: motion-matching databases from Python (docs/motion-matching.md): built
// from a schema and an asset's clips, or from feature vectors given as NumPy arrays (normalised by
// the documented rule), saved and loaded, their features read back as NumPy views, searched.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "common.hpp"
#include "motion.hpp"
#include "sinew/import/motion_database_file.hpp"
#include "sinew/runtime/motion_search.hpp"
#include "sinew/import/motion_schema_file.hpp"
#include "sinew/offline/motion_database_build.hpp"

namespace sinew::python {
namespace {

PyMotionDatabase wrap(MotionDatabase db) { return {std::make_shared<const MotionDatabase>(std::move(db))}; }

MotionChannelKind kind_of(const std::string& type) {
  for (const MotionChannelKind k : {MotionChannelKind::kBonePosition, MotionChannelKind::kBoneVelocity, MotionChannelKind::kTrajectoryPosition,
                                    MotionChannelKind::kTrajectoryDirection, MotionChannelKind::kRootVelocity}) {
    if (type == motion_channel_kind_name(k)) return k;
  }
  throw py::value_error("'" + type + "' is not a channel type (bone_position, bone_velocity, trajectory_position, trajectory_direction, root_velocity)");
}

py::dict channel_dict(const MotionChannel& ch) {
  py::dict d;
  d["name"] = ch.name;
  d["type"] = motion_channel_kind_name(ch.kind);
  d["weight"] = ch.weight;
  d["group"] = ch.group;
  d["first_dim"] = ch.first_dim;
  d["dims"] = ch.dims;
  if (!ch.joint.empty()) d["joint"] = ch.joint;
  if (!ch.offsets_s.empty()) d["offsets_s"] = ch.offsets_s;
  return d;
}

PyMotionDatabase from_features(const py::list& channels, const py::object& raw_features, const py::object& frames, const py::list& clips,
                               const PyAsset& skeleton_of, float sample_rate_hz, const std::string& root) {
  MotionDatabaseDesc desc;
  desc.sample_rate_hz = sample_rate_hz;
  desc.root_joint = root;
  desc.skeleton_joint_count = static_cast<std::uint32_t>(skeleton_of.asset->skeleton.joint_count());
  desc.skeleton_fingerprint = skeleton_fingerprint(skeleton_of.asset->skeleton);
  std::uint32_t dims = 0;
  for (const py::handle item : channels) {
    const py::dict c = py::cast<py::dict>(item);
    MotionChannel ch;
    ch.name = py::cast<std::string>(c["name"]);
    ch.kind = kind_of(py::cast<std::string>(c["type"]));
    if (c.contains("joint")) ch.joint = py::cast<std::string>(c["joint"]);
    if (c.contains("offsets_s")) ch.offsets_s = py::cast<std::vector<float>>(c["offsets_s"]);
    if (c.contains("weight")) ch.weight = py::cast<float>(c["weight"]);
    if (c.contains("group")) ch.group = py::cast<std::string>(c["group"]);
    ch.first_dim = dims;
    ch.dims = motion_channel_dims(ch.kind, ch.offsets_s.size());
    dims += ch.dims;
    desc.channels.push_back(std::move(ch));
  }
  const auto raw = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(raw_features);
  if (!raw || raw.ndim() != 2 || raw.shape(1) != static_cast<py::ssize_t>(dims)) {
    throw py::value_error("raw_features must be a (frames, " + std::to_string(dims) + ") array of numbers (the channels' dims)");
  }
  const auto fr = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(frames);
  if (!fr || fr.ndim() != 2 || (fr.shape(1) != 2 && fr.shape(1) != 3) || fr.shape(0) != raw.shape(0)) {
    throw py::value_error("frames must be a (frames, 2) or (frames, 3) array of integers: clip, key[, tags], one row per feature row");
  }
  for (py::ssize_t i = 0; i < fr.shape(0); ++i) {
    MotionFrame f;
    const std::int64_t clip = fr.at(i, 0), key = fr.at(i, 1), tags = fr.shape(1) == 3 ? fr.at(i, 2) : 0;
    if (clip < 0 || key < 0 || tags < 0 || clip > 0xFFFFFFF || key > 0xFFFFFFFF || tags > 0xFFFFFFFF) {
      throw py::value_error("frames row " + std::to_string(i) + ": clip, key and tags must be non-negative 32-bit integers");
    }
    f.clip = static_cast<std::uint32_t>(clip);
    f.key = static_cast<std::uint32_t>(key);
    f.tags = static_cast<std::uint32_t>(tags);
    desc.frames.push_back(f);
  }
  for (const py::handle item : clips) {
    const py::dict c = py::cast<py::dict>(item);
    desc.clips.push_back({py::cast<std::string>(c["name"]), py::cast<float>(c["duration_s"]), py::cast<std::uint32_t>(c["keys"])});
  }
  desc.raw_features.assign(raw.data(), raw.data() + raw.size());
  if (auto error = normalise_motion_features(desc)) raise(*error);
  return wrap(take(MotionDatabase::create(std::move(desc))));
}

}  // namespace

void bind_motion(py::module_& m) {
  py::class_<PyMotionDatabase>(m, "MotionDatabase",
                               "A motion-matching database (docs/motion-matching.md): one feature vector per searchable frame.")
      .def_static(
          "build",
          [](const std::string& schema_file, const PyAsset& asset) {
            const MotionSchema schema = take(load_motion_schema(schema_file));
            return wrap(take(build_motion_database(schema, asset.asset->skeleton, asset.asset->clips)));
          },
          py::arg("schema"), py::arg("asset"), "Builds the database of the asset's clips under the schema file (what `sinew mm build` does).")
      .def_static("from_features", &from_features, py::arg("channels"), py::arg("raw_features"), py::arg("frames"), py::arg("clips"),
                  py::arg("skeleton_of"), py::arg("sample_rate_hz") = 60.0f, py::arg("root") = "root",
                  "A database from feature vectors computed elsewhere: channels as schema-like dicts (name, type, joint, offsets_s, "
                  "weight, group), raw_features (frames, dims), frames (frames, 2 or 3: clip, key[, tags]), clips as dicts (name, "
                  "duration_s, keys), the asset whose skeleton it is for. Means and scales by the documented rule.")
      .def_static(
          "load",
          [](const std::string& file, const py::object& asset) {
            const Skeleton* made_for = asset.is_none() ? nullptr : &asset.cast<const PyAsset&>().asset->skeleton;
            return wrap(take(read_motion_database(file, made_for)));
          },
          py::arg("file"), py::arg("asset") = py::none(), "Reads a database file; with an asset, fails unless it was built for its skeleton.")
      .def(
          "save",
          [](const PyMotionDatabase& self, const std::string& file, const PyAsset& asset) {
            return take(write_motion_database(file, *self.db, asset.asset->skeleton));
          },
          py::arg("file"), py::arg("asset"), "Writes the database file (a .sinew container with the asset's skeleton); returns its size in bytes.")
      .def_property_readonly("frame_count", [](const PyMotionDatabase& self) { return self.db->frame_count(); })
      .def_property_readonly("dims", [](const PyMotionDatabase& self) { return self.db->dims(); })
      .def_property_readonly("sample_rate_hz", [](const PyMotionDatabase& self) { return self.db->desc().sample_rate_hz; })
      .def_property_readonly(
          "raw_features",
          [](py::object self) {
            const MotionDatabase& db = *self.cast<const PyMotionDatabase&>().db;
            return readonly_view(db.raw_features(0).data(), {ssize(db.frame_count()), ssize(db.dims())},
                                 {ssize(db.dims() * sizeof(float)), ssize(sizeof(float))}, self);
          },
          "float32 (frames, dims): the unnormalised features, read-only")
      .def_property_readonly(
          "features",
          [](py::object self) {
            const MotionDatabase& db = *self.cast<const PyMotionDatabase&>().db;
            return readonly_view(db.features(0).data(), {ssize(db.frame_count()), ssize(db.dims())},
                                 {ssize(db.dims() * sizeof(float)), ssize(sizeof(float))}, self);
          },
          "float32 (frames, dims): the normalised features (raw - mean) * scale, read-only")
      .def_property_readonly(
          "frames",
          [](py::object self) {
            const MotionDatabase& db = *self.cast<const PyMotionDatabase&>().db;
            return readonly_view(&db.frames()[0].clip, {ssize(db.frame_count()), py::ssize_t{3}},
                                 {ssize(sizeof(MotionFrame)), ssize(sizeof(std::uint32_t))}, self);
          },
          "uint32 (frames, 3): clip, key, tags of each frame, read-only")
      .def_property_readonly("mean", [](const PyMotionDatabase& self) { return self.db->desc().mean; })
      .def_property_readonly("scale", [](const PyMotionDatabase& self) { return self.db->desc().scale; })
      .def_property_readonly("channels",
                             [](const PyMotionDatabase& self) {
                               py::list out;
                               for (const MotionChannel& ch : self.db->channels()) out.append(channel_dict(ch));
                               return out;
                             })
      .def_property_readonly("clips",
                             [](const PyMotionDatabase& self) {
                               py::list out;
                               for (const MotionClipInfo& c : self.db->desc().clips) {
                                 py::dict d;
                                 d["name"] = c.name;
                                 d["duration_s"] = c.duration_s;
                                 d["keys"] = c.key_count;
                                 out.append(d);
                               }
                               return out;
                             })
      .def(
          "normalise",
          [](const PyMotionDatabase& self, const py::object& raw_query) {
            const auto raw = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(raw_query);
            if (!raw || raw.ndim() != 1 || raw.shape(0) != static_cast<py::ssize_t>(self.db->dims())) {
              throw py::value_error("a query is a 1-D array of " + std::to_string(self.db->dims()) + " numbers");
            }
            py::array_t<float> out(raw.shape(0));
            if (auto e = self.db->normalise({raw.data(), static_cast<std::size_t>(raw.size())}, {out.mutable_data(), static_cast<std::size_t>(out.size())})) {
              raise(*e);
            }
            return out;
          },
          py::arg("raw_query"), "The query normalised like the frames; SinewError naming the channel for a NaN or infinite value.")
      .def(
          "search",
          [](const PyMotionDatabase& self, const py::object& query, long long continuing_frame, float transition_cost, bool brute_force) {
            const auto q = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(query);
            if (!q || q.ndim() != 1 || q.shape(0) != static_cast<py::ssize_t>(self.db->dims())) {
              throw py::value_error("a query is a 1-D array of " + std::to_string(self.db->dims()) + " normalised features");
            }
            for (py::ssize_t i = 0; i < q.shape(0); ++i) {
              if (!std::isfinite(q.data()[i])) throw py::value_error("query component " + std::to_string(i) + " is not finite");
            }
            if (!(transition_cost >= 0.0f) || !std::isfinite(transition_cost)) throw py::value_error("transition_cost must be a finite number >= 0");
            MotionSearchOptions o;
            o.continuing_frame = continuing_frame < 0 ? kNoMotionFrame : static_cast<std::uint32_t>(continuing_frame);
            o.transition_cost = transition_cost;
            const std::span<const float> view(q.data(), static_cast<std::size_t>(q.size()));
            const MotionMatch match = brute_force ? search_brute_force(*self.db, view, o) : search_boxes(*self.db, view, o);
            if (match.frame == kNoMotionFrame) return py::make_tuple(py::none(), py::none());
            return py::make_tuple(match.frame, match.cost);
          },
          py::arg("query"), py::arg("continuing_frame") = -1, py::arg("transition_cost") = 0.0f, py::arg("brute_force") = false,
          "(frame, cost) of the exact best match of a normalised query (ties: the lower frame); (None, None) when nothing matches.")
      .def("__repr__", [](const PyMotionDatabase& self) {
        return "<sinew.MotionDatabase " + std::to_string(self.db->frame_count()) + " frames x " + std::to_string(self.db->dims()) + " features>";
      });
  bind_motion_matcher(m);
}

}  // namespace sinew::python
