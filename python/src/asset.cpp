// sinew.load, sinew.Asset, sinew.Clip, sinew.Mesh, sinew.Skin: an imported file and its parts.
// Arrays are read-only views of the asset's memory (no copy) unless the docstring says "copy".
#include <algorithm>
#include <cstddef>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "common.hpp"
#include "sinew/import/pose_joints.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::python {
namespace {

constexpr auto kFloat = static_cast<py::ssize_t>(sizeof(float));
constexpr auto kTransformStride = static_cast<py::ssize_t>(sizeof(Transform));

// One component of the rest pose (translation, rotation or scale) as a (joints, n) view.
py::array rest_component(const py::object& self, std::size_t offset_bytes, py::ssize_t components) {
  const Asset& a = *self.cast<const PyAsset&>().asset;
  const auto rest = a.skeleton.rest_local();
  const float* first = rest.empty() ? nullptr : reinterpret_cast<const float*>(
      reinterpret_cast<const std::byte*>(rest.data()) + offset_bytes);
  return readonly_view(first, {ssize(rest.size()), components}, {kTransformStride, kFloat}, self);
}

void bind_asset_class(py::module_& m) {
  py::class_<PyAsset>(m, "Asset", "An imported model file: skeleton, clips, meshes, skins (sinew.load).")
      .def_property_readonly("source", [](const PyAsset& a) { return a.asset->source.string(); },
                             "The file it was imported from.")
      .def_property_readonly("joint_count", [](const PyAsset& a) { return a.asset->skeleton.joint_count(); })
      .def_property_readonly("joint_names",
          [](const PyAsset& a) {
            const auto names = a.asset->skeleton.names();
            return std::vector<std::string>(names.begin(), names.end());
          },
          "Joint names (a list, copy), parents first; may be empty or repeat.")
      .def_property_readonly("parents",
          [](const py::object& self) {
            const auto parents = self.cast<const PyAsset&>().asset->skeleton.parents();
            return readonly_view(parents.empty() ? nullptr : parents.data(), {ssize(parents.size())},
                                 {ssize(sizeof(JointIndex))}, self);
          },
          "int16 (joints,): parent index of each joint, -1 for roots; parents[i] < i.")
      .def_property_readonly("joint_nodes",
          [](const py::object& self) {
            const Asset& a = *self.cast<const PyAsset&>().asset;
            if (a.joint_node.size() != a.skeleton.joint_count()) {
              py::array_t<std::int32_t> none(ssize(a.skeleton.joint_count()));
              std::fill(none.mutable_data(), none.mutable_data() + none.size(), -1);
              return py::array(none);
            }
            return readonly_view(a.joint_node.empty() ? nullptr : a.joint_node.data(), {ssize(a.joint_node.size())},
                                 {ssize(sizeof(int))}, self);
          },
          "int32 (joints,): the glTF node of each joint, -1 where none (non-glTF formats).")
      .def_property_readonly("is_skin_joint",
          [](const PyAsset& a) {
            py::array_t<bool> out(ssize(a.asset->is_skin_joint.size()));
            std::copy(a.asset->is_skin_joint.begin(), a.asset->is_skin_joint.end(), out.mutable_data());
            return out;
          },
          "bool (joints,), copy: True for joints some skin lists (False for non-joint ancestors).")
      .def_property_readonly("pose_joints",
          [](const PyAsset& a) {
            const std::vector<JointIndex> joints = pose_joints(*a.asset);
            py::array_t<std::int32_t> out(ssize(joints.size()));
            std::copy(joints.begin(), joints.end(), out.mutable_data());
            return out;
          },
          "int32 array, copy: the joints `sinew pose` reports (the skins' joints, or all when no skin).")
      .def_property_readonly("rest_translations",
          [](const py::object& self) { return rest_component(self, offsetof(Transform, translation), 3); },
          "float32 (joints, 3): rest translation of each joint in its parent's space.")
      .def_property_readonly("rest_rotations",
          [](const py::object& self) { return rest_component(self, offsetof(Transform, rotation), 4); },
          "float32 (joints, 4): rest rotation of each joint, unit quaternion (x, y, z, w), parent space.")
      .def_property_readonly("rest_scales",
          [](const py::object& self) { return rest_component(self, offsetof(Transform, scale), 3); },
          "float32 (joints, 3): rest scale of each joint.")
      .def("rest_pose",
          [](const PyAsset& a) {
            const Skeleton& s = a.asset->skeleton;
            MatrixArray out = new_matrix_array({ssize(s.joint_count())});
            local_to_model(s.parents(), s.rest_local(),
                           {reinterpret_cast<glm::mat4*>(out.data()), s.joint_count()});
            return out.view;
          },
          "float32 (joints, 4, 4): model-space matrices of the rest pose (a[j, :3, 3] is joint j's position).")
      .def("find_joint",
          [](const PyAsset& a, const std::string& name) {
            const JointIndex j = a.asset->skeleton.find(name);
            if (j == kNoJoint) throw SinewError(a.asset->source.string() + ": no joint named '" + name + "'");
            return static_cast<int>(j);
          },
          py::arg("name"), "Index of the first joint called `name`; SinewError when none is.")
      .def_property_readonly("clips",
          [](const PyAsset& a) {
            std::vector<PyClip> clips;
            for (std::size_t i = 0; i < a.asset->clips.size(); ++i) clips.push_back({a.asset, i});
            return clips;
          })
      .def("clip", [](const PyAsset& a, const py::object& clip) { return PyClip{a.asset, resolve_clip(*a.asset, clip)}; },
           py::arg("clip"), "The clip named `clip` (a name, \"#N\" or an index N); SinewError when none.")
      .def_property_readonly("meshes",
          [](const PyAsset& a) {
            std::vector<PyMesh> meshes;
            for (std::size_t i = 0; i < a.asset->meshes.size(); ++i) meshes.push_back({a.asset, i});
            return meshes;
          })
      .def_property_readonly("skins",
          [](const PyAsset& a) {
            std::vector<PySkin> skins;
            for (std::size_t i = 0; i < a.asset->skins.size(); ++i) skins.push_back({a.asset, i});
            return skins;
          })
      .def_property_readonly("warnings", [](const PyAsset& a) { return a.asset->warnings; },
                             "What the importer skipped or repaired, each naming the item.")
      .def("__repr__", [](const PyAsset& a) {
        return "<sinew.Asset '" + a.asset->source.string() + "': " + std::to_string(a.asset->skeleton.joint_count()) +
               " joints, " + std::to_string(a.asset->clips.size()) + " clips, " +
               std::to_string(a.asset->meshes.size()) + " meshes>";
      });
}

void bind_parts(py::module_& m) {
  py::class_<PyClip>(m, "Clip", "One animation clip of an asset.")
      .def_property_readonly("name", [](const PyClip& c) { return c.asset->clip_label(c.index); },
                             "The clip's name, or \"#N\" when it has none.")
      .def_property_readonly("index", [](const PyClip& c) { return c.index; })
      .def_property_readonly("duration", [](const PyClip& c) { return c.clip().duration_s(); },
                             "Seconds: the largest key time.")
      .def_property_readonly("joint_track_count", [](const PyClip& c) { return c.clip().joint_tracks().size(); })
      .def_property_readonly("weights_track_count", [](const PyClip& c) { return c.clip().weights_tracks().size(); })
      .def_property_readonly("key_count", [](const PyClip& c) { return c.clip().key_count(); })
      .def("__repr__", [](const PyClip& c) {
        return "<sinew.Clip '" + c.asset->clip_label(c.index) + "' " + std::to_string(c.clip().duration_s()) + " s>";
      });

  py::class_<PyMesh>(m, "Mesh", "A triangle mesh in bind (model) space.")
      .def_property_readonly("name", [](const PyMesh& me) { return me.mesh().name; })
      .def_property_readonly("vertex_count", [](const PyMesh& me) { return me.mesh().positions.size(); })
      .def_property_readonly("positions",
          [](const py::object& self) {
            const Mesh& mesh = self.cast<const PyMesh&>().mesh();
            return readonly_view(mesh.positions.empty() ? nullptr : &mesh.positions[0].x,
                                 {ssize(mesh.positions.size()), 3}, {3 * kFloat, kFloat}, self);
          },
          "float32 (vertices, 3): bind-space positions.")
      .def_property_readonly("normals",
          [](const py::object& self) {
            const Mesh& mesh = self.cast<const PyMesh&>().mesh();
            return readonly_view(mesh.normals.empty() ? nullptr : &mesh.normals[0].x, {ssize(mesh.normals.size()), 3},
                                 {3 * kFloat, kFloat}, self);
          },
          "float32 (vertices, 3) or (0, 3): bind-space normals.")
      .def_property_readonly("uv0",
          [](const py::object& self) {
            const Mesh& mesh = self.cast<const PyMesh&>().mesh();
            return readonly_view(mesh.uv0.empty() ? nullptr : &mesh.uv0[0].x, {ssize(mesh.uv0.size()), 2},
                                 {2 * kFloat, kFloat}, self);
          },
          "float32 (vertices, 2) or (0, 2): first texture coordinates.")
      .def_property_readonly("triangles",
          [](const py::object& self) {
            const Mesh& mesh = self.cast<const PyMesh&>().mesh();
            return readonly_view(mesh.indices.empty() ? nullptr : mesh.indices.data(), {ssize(mesh.indices.size() / 3), 3},
                                 {3 * ssize(sizeof(std::uint32_t)), ssize(sizeof(std::uint32_t))}, self);
          },
          "uint32 (triangles, 3): vertex indices.")
      .def_property_readonly("influences",
          [](const py::object& self) {
            const Mesh& mesh = self.cast<const PyMesh&>().mesh();
            py::list sets;
            for (const InfluenceSet& set : mesh.influences) {
              sets.append(py::make_tuple(
                  readonly_view(set.joints.empty() ? nullptr : &set.joints[0].x, {ssize(set.joints.size()), 4},
                                {4 * ssize(sizeof(std::uint16_t)), ssize(sizeof(std::uint16_t))}, self),
                  readonly_view(set.weights.empty() ? nullptr : &set.weights[0].x, {ssize(set.weights.size()), 4},
                                {4 * kFloat, kFloat}, self)));
            }
            return sets;
          },
          "List of (joints uint16 (vertices, 4), weights float32 (vertices, 4)) per influence set; joints index the skin's joints.")
      .def_property_readonly("skin", [](const PyMesh& me) { return me.mesh().skin; },
                             "Index into Asset.skins, -1 for a rigid mesh.")
      .def_property_readonly("rigid_joint", [](const PyMesh& me) { return static_cast<int>(me.mesh().rigid_joint); },
                             "A rigid mesh's joint, -1 for none (model space).")
      .def_property_readonly("morph_target_names",
          [](const PyMesh& me) {
            std::vector<std::string> names;
            for (const MorphTarget& t : me.mesh().morph_targets) names.push_back(t.name);
            return names;
          })
      .def_property_readonly("morph_weights",
          [](const py::object& self) {
            const Mesh& mesh = self.cast<const PyMesh&>().mesh();
            return readonly_view(mesh.morph_weights.empty() ? nullptr : mesh.morph_weights.data(),
                                 {ssize(mesh.morph_weights.size())}, {kFloat}, self);
          },
          "float32 (targets,): the weights when no clip animates them.")
      .def("__repr__", [](const PyMesh& me) {
        return "<sinew.Mesh '" + me.mesh().name + "' " + std::to_string(me.mesh().positions.size()) + " vertices>";
      });

  py::class_<PySkin>(m, "Skin", "A set of joints that deforms meshes.")
      .def_property_readonly("name", [](const PySkin& s) { return s.skin().name; })
      .def_property_readonly("joints",
          [](const py::object& self) {
            const Skin& skin = self.cast<const PySkin&>().skin();
            return readonly_view(skin.joints.empty() ? nullptr : skin.joints.data(), {ssize(skin.joints.size())},
                                 {ssize(sizeof(JointIndex))}, self);
          },
          "int16 (skin joints,): skeleton joint of each skin joint.")
      .def_property_readonly("inverse_bind",
          [](const py::object& self) {
            const Skin& skin = self.cast<const PySkin&>().skin();
            return readonly_view(skin.inverse_bind.empty() ? nullptr : &skin.inverse_bind[0][0][0],
                                 {ssize(skin.inverse_bind.size()), 4, 4}, matrix_strides({16 * kFloat}), self);
          },
          "float32 (skin joints, 4, 4): model space to each joint's bind space.");
}

}  // namespace

void bind_asset(py::module_& m) {
  bind_asset_class(m);
  bind_parts(m);
  m.def("load",
      [](const std::filesystem::path& path, bool all_nodes) {
        ImportOptions options;
        options.all_nodes = all_nodes;
        Result<Asset> result = Error{};
        {
          py::gil_scoped_release release;
          result = import_asset(path, options);
        }
        return PyAsset{std::make_shared<const Asset>(take(std::move(result)))};
      },
      py::arg("path"), py::arg("all_nodes") = false,
      "Imports a model file (.glb/.gltf, .fbx, .dae, .bvh, ...). all_nodes: glTF, every node a joint "
      "(as `sinew pose --all-nodes`). Raises SinewError naming the file and what is wrong.");
}

}  // namespace sinew::python
