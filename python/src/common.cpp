// The helpers every binding file shares (common.hpp): matrix arrays, numbers and type names, clip arguments, times.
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

std::string type_name(const py::handle& value) { return py::str(py::type::handle_of(value).attr("__name__")); }

double finite_number(const py::handle& value, const std::string& what) {
  PyObject* p = value.ptr();
  // int, float, and what converts with __float__ (NumPy scalars); not bool, str or bytes.
  const bool number = !PyBool_Check(p) && !PyUnicode_Check(p) && !PyBytes_Check(p) &&
                      (PyLong_Check(p) || PyFloat_Check(p) || PyObject_HasAttrString(p, "__float__"));
  if (!number) throw py::type_error(what + " must be a number, got " + type_name(value));
  const double v = PyFloat_AsDouble(p);
  if (v == -1.0 && PyErr_Occurred()) {
    const bool overflow = PyErr_ExceptionMatches(PyExc_OverflowError);
    PyErr_Clear();
    if (overflow) throw py::value_error(what + " must be a finite number, got an integer too large for a double");
    throw py::type_error(what + " must be a number, got " + type_name(value));  // an array of several, say
  }
  if (!std::isfinite(v)) throw py::value_error(what + " must be a finite number, got " + std::string(py::repr(value)));
  return v;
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
  } else if (py::isinstance<py::int_>(clip) && !py::isinstance<py::bool_>(clip)) {
    name = "#" + std::string(py::str(clip));  // any int: 2**63 is "no clip named '#9223372036854775808'"
  } else {
    throw py::type_error("clip must be a sinew.Clip, a clip name or a clip index, got " + type_name(clip));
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
