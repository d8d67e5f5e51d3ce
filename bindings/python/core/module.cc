// swarmsim.core: the C++ core libraries, linked as built by the project's CMake.
#include <pybind11/pybind11.h>

#include "bindings.h"

namespace swarmsim::python {
namespace {

// One submodule of swarmsim.core: its name, its docstring and the function that fills it.
struct Submodule {
  const char* name;
  const char* doc;
  void (*bind)(py::module_&);
};

// In binding order (BindAgent needs BindCosim first).
constexpr Submodule kSubmodules[] = {
    {"formation", "Air formations and ground layouts (thesis §3.3).", BindFormation},
    {"assignment", "Airborne-position assignment (thesis ch. 4).", BindAssignment},
    {"takeoff", "Take-off flight paths, conflict detection and batches (thesis §5.1).",
     BindTakeoff},
    {"netsim", "802.11 OFDM frame timing, NIST error model and propagation loss.", BindNetsim},
    {"terrain", "Digital elevation models: grid, ESRI ASCII I/O, bilinear sampling.", BindTerrain},
    {"random", "Random streams keyed by (seed, component, purpose, entity).", BindRandom},
    {"cosim", "The C++ co-simulation participant, for Python modules (docs/cosim.md).", BindCosim},
    {"agent", "Python agents hosted by the C++ agent host.", BindAgent},
};

}  // namespace
}  // namespace swarmsim::python

PYBIND11_MODULE(core, m) {
  m.doc() =
      "The swarmsim C++ core libraries with NumPy arrays in and out: formation, assignment, "
      "takeoff, netsim, terrain, random streams, and the co-simulation participant and agent "
      "host that run Python modules (docs/python.md).";
  for (const swarmsim::python::Submodule& s : swarmsim::python::kSubmodules) {
    pybind11::module_ sub = m.def_submodule(s.name, s.doc);
    s.bind(sub);
  }
}
