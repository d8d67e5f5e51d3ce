// swarmsim.core: the C++ core libraries, linked as built by the project's CMake.
#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(core, m) {
  m.doc() =
      "The swarmsim C++ core libraries with NumPy arrays in and out: formation, assignment, "
      "takeoff, netsim, terrain, random streams, and the co-simulation participant and agent "
      "host that run Python modules (docs/python.md).";
  auto formation = m.def_submodule("formation", "Air formations and ground layouts (thesis §3.3).");
  swarmsim::python::BindFormation(formation);
  auto assignment = m.def_submodule("assignment", "Airborne-position assignment (thesis ch. 4).");
  swarmsim::python::BindAssignment(assignment);
  auto takeoff = m.def_submodule(
      "takeoff", "Take-off flight paths, conflict detection and batches (thesis §5.1).");
  swarmsim::python::BindTakeoff(takeoff);
  auto netsim =
      m.def_submodule("netsim", "802.11 OFDM frame timing, NIST error model and propagation loss.");
  swarmsim::python::BindNetsim(netsim);
  auto terrain = m.def_submodule(
      "terrain", "Digital elevation models: grid, ESRI ASCII I/O, bilinear sampling.");
  swarmsim::python::BindTerrain(terrain);
  auto random =
      m.def_submodule("random", "Random streams keyed by (seed, component, purpose, entity).");
  swarmsim::python::BindRandom(random);
  auto cosim = m.def_submodule(
      "cosim", "The C++ co-simulation participant, for Python modules (docs/cosim.md).");
  swarmsim::python::BindCosim(cosim);
  auto agent = m.def_submodule("agent", "Python agents hosted by the C++ agent host.");
  swarmsim::python::BindAgent(agent);
}
