// Asset.pose and Asset.skinned_vertices: a clip sampled at many times, as `sinew pose` does it,
// written straight into the NumPy arrays returned (no intermediate copy), the GIL released.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "common.hpp"
#include "sinew/runtime/mesh_pose.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew::python {
namespace {

// Model-space matrices of every joint at every time: (times, joints, 4, 4) float32.
py::array pose(const Asset& asset, std::size_t clip_index, const std::vector<double>& times) {
  const Skeleton& skeleton = asset.skeleton;
  const std::size_t joints = skeleton.joint_count();
  MatrixArray out = new_matrix_array({ssize(times.size()), ssize(joints)});
  auto* model = reinterpret_cast<glm::mat4*>(out.data());
  {
    py::gil_scoped_release release;
    const Clip& clip = asset.clips[clip_index];
    std::vector<Transform> local(joints);
    SamplingCache cache(clip);
    for (std::size_t t = 0; t < times.size(); ++t) {
      sample_clip(clip, skeleton.rest_local(), static_cast<float>(times[t]), cache, local);
      local_to_model(skeleton.parents(), local, std::span<glm::mat4>(model + t * joints, joints));
    }
  }
  return out.view;
}

// The meshes skinned_vertices reports, in mesh order: the skinned ones; with morph targets also
// the rigid ones (as `sinew pose --vertices [--morph-targets]`, cli_util.cpp).
bool reported(const Mesh& mesh, bool morph_targets) { return mesh.skin >= 0 || morph_targets; }

// Every vertex of the reported meshes at every time, skinned on the CPU over all influence sets
// (morph targets first when asked): (times, vertices, 3) float32.
py::array_t<float> skinned_vertices(const Asset& asset, std::size_t clip_index, const std::vector<double>& times,
                                    bool morph_targets, SkinningMethod method) {
  std::size_t vertices = 0;
  for (const Mesh& mesh : asset.meshes) vertices += reported(mesh, morph_targets) ? mesh.positions.size() : 0;
  py::array_t<float> out({ssize(times.size()), ssize(vertices), py::ssize_t{3}});
  auto* positions_out = reinterpret_cast<glm::vec3*>(out.mutable_data());
  {
    py::gil_scoped_release release;
    const Skeleton& skeleton = asset.skeleton;
    const Clip& clip = asset.clips[clip_index];
    std::vector<Transform> local(skeleton.joint_count());
    std::vector<glm::mat4> model(skeleton.joint_count());
    MeshPoseScratch scratch;
    SamplingCache cache(clip);
    for (std::size_t t = 0; t < times.size(); ++t) {
      const auto time_s = static_cast<float>(times[t]);
      sample_clip(clip, skeleton.rest_local(), time_s, cache, local);
      local_to_model(skeleton.parents(), local, model);
      glm::vec3* cursor = positions_out + t * vertices;
      for (const Mesh& mesh : asset.meshes) {
        if (!reported(mesh, morph_targets)) continue;
        const Skin* skin = mesh.skin >= 0 ? &asset.skins[static_cast<std::size_t>(mesh.skin)] : nullptr;
        mesh_vertices_at(mesh, skin, model, morph_targets ? &clip : nullptr, time_s, scratch,
                         std::span<glm::vec3>(cursor, mesh.positions.size()), method);
        cursor += mesh.positions.size();
      }
    }
  }
  return out;
}

// "lbs" or "dqs" (docs/python.md); anything else is a ValueError naming the argument.
SkinningMethod skinning_method(const std::string& name) {
  if (name == "lbs") return SkinningMethod::kLinear;
  if (name == "dqs") return SkinningMethod::kDualQuaternion;
  throw py::value_error("skinning must be 'lbs' (linear blend) or 'dqs' (dual quaternion), got '" + name + "'");
}

}  // namespace

void bind_pose(py::module_& m) {
  auto asset = py::reinterpret_borrow<py::class_<PyAsset>>(m.attr("Asset"));
  asset.def("pose",
      [](const PyAsset& a, const py::object& clip, const py::object& times) {
        const std::size_t index = resolve_clip(*a.asset, clip);
        return pose(*a.asset, index, to_times(times));
      },
      py::arg("clip"), py::arg("times"),
      "float32 (times, joints, 4, 4): model-space matrix of every skeleton joint at each time (seconds "
      "since clip start, clamped to the clip), as `sinew pose` computes them; a[t, j, :3, 3] is joint j's "
      "position. clip: a sinew.Clip, a name, \"#N\" or an index.");
  asset.def("skinned_vertices",
      [](const PyAsset& a, const py::object& clip, const py::object& times, bool morph_targets,
         const std::string& skinning) {
        const SkinningMethod method = skinning_method(skinning);
        const std::size_t index = resolve_clip(*a.asset, clip);
        return skinned_vertices(*a.asset, index, to_times(times), morph_targets, method);
      },
      py::arg("clip"), py::arg("times"), py::arg("morph_targets") = false, py::arg("skinning") = "lbs",
      "float32 (times, vertices, 3): every vertex of the skinned meshes (in mesh order) skinned on the "
      "CPU over all influence sets, as `sinew pose --vertices`. morph_targets=True applies morph targets "
      "first (the clip's weights, else the mesh's) and includes rigid meshes placed by their joint, as "
      "`--morph-targets`. skinning=\"dqs\" skins by dual quaternions (`--skinning dqs`), \"lbs\" (the "
      "default) by linear blend.");
  auto clip = py::reinterpret_borrow<py::class_<PyClip>>(m.attr("Clip"));
  clip.def("pose",
      [](const PyClip& c, const py::object& times) { return pose(*c.asset, c.index, to_times(times)); },
      py::arg("times"), "Asset.pose(this clip, times).");
  clip.def("skinned_vertices",
      [](const PyClip& c, const py::object& times, bool morph_targets, const std::string& skinning) {
        return skinned_vertices(*c.asset, c.index, to_times(times), morph_targets, skinning_method(skinning));
      },
      py::arg("times"), py::arg("morph_targets") = false, py::arg("skinning") = "lbs", "Asset.skinned_vertices(this clip, times).");
}

}  // namespace sinew::python
