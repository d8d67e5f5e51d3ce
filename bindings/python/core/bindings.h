// The submodules of the extension module swarmsim.core, one per C++ library.
#pragma once

#include <pybind11/pybind11.h>

namespace swarmsim::python {

namespace py = pybind11;

// swarmsim.core.formation: air formations and ground layouts (algorithms/formation).
void BindFormation(pybind11::module_& m);

// swarmsim.core.assignment: airborne-position assignment (algorithms/assignment).
void BindAssignment(pybind11::module_& m);

// swarmsim.core.takeoff: flight paths, conflict detection, batches, plans (algorithms/takeoff).
void BindTakeoff(pybind11::module_& m);

// swarmsim.core.netsim: 802.11 PHY timing, error model and propagation loss (netsim).
void BindNetsim(pybind11::module_& m);

// swarmsim.core.terrain: DEM grids, ESRI ASCII I/O, height sampling (dem/).
void BindTerrain(pybind11::module_& m);

// swarmsim.core.random: the random-stream family (core/random.h).
void BindRandom(pybind11::module_& m);

// swarmsim.core.cosim: a Python program as a co-simulation participant (interface/cosim).
void BindCosim(pybind11::module_& m);

// swarmsim.core.agent: Python agents hosted by the C++ agent host (algorithms/common);
// needs BindCosim first.
void BindAgent(pybind11::module_& m);

}  // namespace swarmsim::python
