// The `sinew._sinew` extension module: its error type and the five binding files (the helpers
// they share are in common.cpp).
#include "common.hpp"

PYBIND11_MODULE(_sinew, m) {
  namespace sp = sinew::python;
  m.doc() = "Sinew: skeletal animation (assets, poses, graphs, headless rendering). See docs/python.md.";
  m.attr("__version__") = SINEW_VERSION;
  pybind11::register_exception<sp::SinewError>(m, "SinewError", PyExc_RuntimeError);
  // The net under the checks at each binding: a conversion nobody checked is a TypeError naming
  // what it could not convert, never pybind11's RuntimeError (docs/python.md, "Errors").
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pybind11::cast_error& e) {
      PyErr_SetString(PyExc_TypeError, (std::string("an argument has the wrong type: ") + e.what()).c_str());
    }
  });
  sp::bind_asset(m);
  sp::bind_pose(m);
  sp::bind_graph(m);
  sp::bind_render(m);
  sp::bind_motion(m);
  sp::bind_retarget(m);
}
