// swarmsim.core.formation: MakeFormation, FormationOffsets, the ground layouts.
#include <pybind11/stl.h>

#include <string>

#include "arrays.h"
#include "bind_helpers.h"
#include "bindings.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/formation/ground_layout.h"

namespace swarmsim::python {

using namespace pybind11::literals;

void BindFormation(py::module_& m) {
  m.attr("SHAPES") = NamesOf(formation::ShapeNames());

  m.def(
      "make_formation",
      [](const std::string& shape, int count, double min_distance_m, const py::object& centre,
         double heading_rad, double altitude_m, std::uint64_t seed) {
        return FromPoints(formation::MakeFormation(
            {.shape = formation::ShapeNames().Parse(shape, "formation: shape"),
             .count = count,
             .min_distance_m = min_distance_m,
             .centre = ToPoint(centre, "centre"),
             .heading_rad = heading_rad,
             .altitude_m = altitude_m,
             .seed = seed}));
      },
      "shape"_a, "count"_a, "min_distance_m"_a, "centre"_a = py::make_tuple(0.0, 0.0, 0.0),
      "heading_rad"_a = 0.0, "altitude_m"_a = 0.0, "seed"_a = 0,
      "Positions of a formation, a (count, 3) float64 array [m]; row 0 is the centre UAV "
      "(for 'random' the cell nearest the centre). shape: one of SHAPES; centre: (x, y, z) "
      "[m], z ignored; heading_rad: rotation of the formation axis, counter-clockwise from "
      "east; altitude_m: z of every position; seed: 'random' only.");

  m.def(
      "formation_offsets",
      [](const std::string& shape, int count, double min_distance_m, std::uint64_t seed) {
        return FromPoints(formation::FormationOffsets(
            formation::ShapeNames().Parse(shape, "formation: shape"), count, min_distance_m, seed));
      },
      "shape"_a, "count"_a, "min_distance_m"_a, "seed"_a = 0,
      "Local offsets of a formation before rotation and translation, (count, 3) [m]: x along "
      "the formation axis, y to its left, z = 0.");

  m.def(
      "make_two_clusters",
      [](int large_count, int small_count, const std::string& cluster_shape, double min_distance_m,
         double separation_m, const py::object& centre, double heading_rad, double altitude_m,
         std::uint64_t seed) {
        return FromPoints(formation::MakeTwoClusters(
            {.large_count = large_count,
             .small_count = small_count,
             .cluster_shape = formation::ShapeNames().Parse(cluster_shape, "formation: shape"),
             .min_distance_m = min_distance_m,
             .separation_m = separation_m,
             .centre = ToPoint(centre, "centre"),
             .heading_rad = heading_rad,
             .altitude_m = altitude_m,
             .seed = seed}));
      },
      "large_count"_a = 20, "small_count"_a = 5, "cluster_shape"_a = "matrix",
      "min_distance_m"_a = 50.0, "separation_m"_a = 500.0,
      "centre"_a = py::make_tuple(0.0, 0.0, 0.0), "heading_rad"_a = 0.0, "altitude_m"_a = 0.0,
      "seed"_a = 0,
      "Two ground clusters (thesis Fig. 4.11), (large_count + small_count, 3) [m]: the large "
      "cluster first, centred separation_m / 2 before centre along the heading, the small one "
      "after it.");

  m.def(
      "make_random_ground",
      [](int count, double min_distance_m, const py::object& centre, std::uint64_t seed) {
        return FromPoints(
            formation::MakeRandomGround(count, min_distance_m, ToPoint(centre, "centre"), seed));
      },
      "count"_a, "min_distance_m"_a, "centre"_a = py::make_tuple(0.0, 0.0, 0.0), "seed"_a = 0,
      "Random ground layout, (count, 3) [m], at least min_distance_m apart, z = 0 "
      "(thesis §5.2: 200 UAVs, 10 m).");

  m.def(
      "make_shifted_air",
      [](const py::object& ground, const py::object& shift, const std::string& shape, int count,
         double min_distance_m, double heading_rad, double altitude_m, std::uint64_t seed) {
        return FromPoints(formation::MakeShiftedAir(
            ToPoints(ground, "ground"),
            {.shape = formation::ShapeNames().Parse(shape, "formation: shape"),
             .count = count,
             .min_distance_m = min_distance_m,
             .heading_rad = heading_rad,
             .altitude_m = altitude_m,
             .seed = seed},
            ToPoint(shift, "shift")));
      },
      "ground"_a, "shift"_a, "shape"_a, "count"_a, "min_distance_m"_a, "heading_rad"_a = 0.0,
      "altitude_m"_a = 0.0, "seed"_a = 0,
      "The thesis's irregular air formation (Fig. 4.10), (count, 3) [m]: laid out around the "
      "mean of ground, an (n, 3) array, moved by shift (x, y [m]; z ignored).");

  m.def(
      "centroid",
      [](const py::object& positions) {
        return FromPoint(formation::Centroid(ToPoints(positions, "positions")));
      },
      "positions"_a, "Mean of an (n, 3) array of positions, a (3,) array [m]; n ≥ 1.");
}

}  // namespace swarmsim::python
