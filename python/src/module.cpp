// The `sinew._sinew` extension module: its error type and the four binding files (the helpers
// they share are in common.cpp).
#include "common.hpp"

PYBIND11_MODULE(_sinew, m) {
  namespace sp = sinew::python;
  m.doc() = "Sinew: skeletal animation (assets, poses, graphs, headless rendering). See docs/python.md.";
  m.attr("__version__") = SINEW_VERSION;
  pybind11::register_exception<sp::SinewError>(m, "SinewError", PyExc_RuntimeError);
  sp::bind_asset(m);
  sp::bind_pose(m);
  sp::bind_graph(m);
  sp::bind_render(m);
}
