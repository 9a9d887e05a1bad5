// Shared by the binding files: the Python-side owners of Sinew objects, errors, and NumPy views.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::python {

namespace py = pybind11;

// sinew.SinewError: what a sinew::Error becomes, with the same message (file, JSON path, field).
struct SinewError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline py::ssize_t ssize(std::size_t n) { return static_cast<py::ssize_t>(n); }

[[noreturn]] inline void raise(const Error& error) { throw SinewError(error.message); }

template <typename T>
T take(Result<T>&& result) {
  if (!result) raise(result.error());
  return std::move(result).value();
}

// sinew.Asset: an imported file, immutable and shared by every object made from it (clips,
// meshes, graphs, renderers keep it alive). Array properties view its memory.
struct PyAsset {
  std::shared_ptr<const Asset> asset;
};

// sinew.Clip / sinew.Mesh / sinew.Skin: one item of an asset, by index, keeping the asset alive.
struct PyClip {
  std::shared_ptr<const Asset> asset;
  std::size_t index = 0;
  const Clip& clip() const { return asset->clips[index]; }
};
struct PyMesh {
  std::shared_ptr<const Asset> asset;
  std::size_t index = 0;
  const Mesh& mesh() const { return asset->meshes[index]; }
};
struct PySkin {
  std::shared_ptr<const Asset> asset;
  std::size_t index = 0;
  const Skin& skin() const { return asset->skins[index]; }
};

// A read-only NumPy array over `data` (shape and byte strides given) owned by `owner`: no copy;
// the array keeps `owner` (a Python object holding the memory) alive.
template <typename T>
py::array readonly_view(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides_bytes,
                        py::handle owner) {
  if (data == nullptr) return py::array(py::dtype::of<T>(), std::move(shape));  // empty: nothing to view
  py::array array(py::dtype::of<T>(), std::move(shape), std::move(strides_bytes), data, owner);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

// Byte strides of a (..., 4, 4) float32 array over glm::mat4 data (column-major), such that
// a[..., row, column] is the matrix element in the usual convention (column vectors: the
// translation is a[..., :3, 3]).
inline std::vector<py::ssize_t> matrix_strides(std::vector<py::ssize_t> outer_strides_bytes) {
  outer_strides_bytes.push_back(static_cast<py::ssize_t>(sizeof(float)));      // row
  outer_strides_bytes.push_back(static_cast<py::ssize_t>(4 * sizeof(float)));  // column
  return outer_strides_bytes;
}

// A fresh float32 array of `count` glm::mat4 matrices laid out as glm stores them, and the
// (outer..., 4, 4) view of it in the usual row/column convention (see matrix_strides).
struct MatrixArray {
  py::array_t<float> storage;  // C-contiguous, (count, 16), glm's column-major order
  py::array view;              // (outer..., 4, 4), a view of storage
  float* data() { return storage.mutable_data(); }
};
MatrixArray new_matrix_array(const std::vector<py::ssize_t>& outer_shape);

// The clip a Python argument names: a sinew.Clip of this asset, a name ("#N" for index N), or an
// index. Errors name the file and list the clips.
std::size_t resolve_clip(const Asset& asset, const py::object& clip);

// Arguments checked at the binding (docs/python.md, "Errors"), so that no pybind11 cast_error (a
// bare "RuntimeError: Unable to cast Python instance to C++ type") reaches the caller:
// a Python int or float (not a bool) as a double, else TypeError "WHAT must be a number, got
// TYPE"; a value that is not finite (or an int too large for a double) is a ValueError.
double finite_number(const py::handle& value, const std::string& what);
// The Python type name of `value` ("str", "NoneType").
std::string type_name(const py::handle& value);

// Times in seconds from a float, a sequence or a 1-D array; each must be finite.
std::vector<double> to_times(const py::object& times);

void bind_asset(py::module_& m);
void bind_pose(py::module_& m);
void bind_graph(py::module_& m);
void bind_render(py::module_& m);
void bind_motion(py::module_& m);
void bind_retarget(py::module_& m);

}  // namespace sinew::python
