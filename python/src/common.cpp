// The helpers every binding file shares (common.hpp): matrix arrays, clip arguments, times.
#include "common.hpp"

#include <cmath>
#include <string>

namespace sinew::python {

MatrixArray new_matrix_array(const std::vector<py::ssize_t>& outer_shape) {
  py::ssize_t count = 1;
  for (py::ssize_t n : outer_shape) count *= n;
  MatrixArray out;
  out.storage = py::array_t<float>({count, py::ssize_t{16}});
  // Strides of the outer dimensions over the (count, 16) storage, innermost last.
  std::vector<py::ssize_t> outer_strides(outer_shape.size());
  py::ssize_t stride = 16 * static_cast<py::ssize_t>(sizeof(float));
  for (std::size_t i = outer_shape.size(); i-- > 0;) {
    outer_strides[i] = stride;
    stride *= outer_shape[i];
  }
  std::vector<py::ssize_t> shape = outer_shape;
  shape.push_back(4);
  shape.push_back(4);
  out.view = py::array(py::dtype::of<float>(), shape, matrix_strides(outer_strides), out.storage.data(), out.storage);
  return out;
}

std::size_t resolve_clip(const Asset& asset, const py::object& clip) {
  if (py::isinstance<PyClip>(clip)) {
    const PyClip& c = clip.cast<const PyClip&>();
    if (c.asset.get() != &asset) {
      throw SinewError(asset.source.string() + ": the clip '" + c.asset->clip_label(c.index) + "' belongs to " +
                       c.asset->source.string());
    }
    return c.index;
  }
  std::string name;
  if (py::isinstance<py::str>(clip)) {
    name = clip.cast<std::string>();
  } else if (py::isinstance<py::int_>(clip)) {
    name = "#" + std::to_string(clip.cast<long long>());
  } else {
    throw py::type_error("clip must be a sinew.Clip, a clip name or a clip index");
  }
  if (const auto index = asset.find_clip(name)) return *index;
  std::string known;
  for (std::size_t i = 0; i < asset.clips.size(); ++i) known += (i ? ", " : "") + asset.clip_label(i);
  throw SinewError(asset.source.string() + ": no clip named '" + name + "' (clips: " + (known.empty() ? "none" : known) +
                   ")");
}

std::vector<double> to_times(const py::object& times) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(times);
  if (!array) throw py::type_error("times must be a number or a sequence of numbers (seconds)");
  if (array.ndim() > 1) throw py::value_error("times must be a number or a 1-D sequence of seconds");
  std::vector<double> out(array.data(), array.data() + array.size());
  for (double t : out) {
    if (!std::isfinite(t)) throw py::value_error("times must be finite numbers of seconds (got " + std::to_string(t) + ")");
  }
  return out;
}

}  // namespace sinew::python
