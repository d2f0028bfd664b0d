// gridnav._core: the compiled core. The public, documented surface is the `gridnav` package.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "gridnav compiled core (private: use the gridnav package)";
  gridnav_py::bind_status(m);
  gridnav_py::bind_grid(m);
  gridnav_py::bind_search(m);
  gridnav_py::bind_movingai(m);
  gridnav_py::bind_distance_field(m);
  gridnav_py::bind_dwa(m);
}
