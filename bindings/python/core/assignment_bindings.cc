// swarmsim.core.assignment: Assign, Evaluate, DistanceMatrix, SolveLap.
#include <pybind11/stl.h>

#include <string>

#include "arrays.h"
#include "bind_helpers.h"
#include "bindings.h"
#include "swarmsim/assignment/assignment.h"
#include "swarmsim/assignment/lap.h"

namespace swarmsim::python {

using namespace pybind11::literals;

namespace {

void RequireSameCount(const std::vector<Vec3>& ground, const std::vector<Vec3>& air) {
  if (ground.size() != air.size()) {
    throw py::value_error("air: " + std::to_string(air.size()) + " slots for " +
                          std::to_string(ground.size()) + " ground positions, need as many");
  }
}

}  // namespace

void BindAssignment(py::module_& m) {
  m.attr("METHODS") = NamesOf(assignment::MethodNames());
  m.attr("BRUTE_FORCE_MAX_UAVS") = assignment::kBruteForceMaxUavs;

  py::class_<assignment::AssignmentReport>(m, "Report",
                                           "Quality of an assignment (AssignmentReport).")
      .def_readonly("total_distance_m", &assignment::AssignmentReport::total_distance_m,
                    "Σ 3-D distance ground → slot, summed in UAV order [m].")
      .def_readonly("potential_collisions", &assignment::AssignmentReport::potential_collisions,
                    "Pairs of straight ground → slot segments closer than collision_distance_m; "
                    "−1 if not counted.")
      .def("__repr__", [](const assignment::AssignmentReport& r) {
        return "Report(total_distance_m=" + std::string(py::repr(py::float_(r.total_distance_m))) +
               ", potential_collisions=" + std::to_string(r.potential_collisions) + ")";
      });

  py::class_<assignment::AssignmentResult>(m, "Assignment",
                                           "Slot of every UAV and its quality (AssignmentResult).")
      .def_property_readonly(
          "slot_of_uav",
          [](const assignment::AssignmentResult& r) { return FromInts(r.slot_of_uav); },
          "(n,) int64 array: slot_of_uav[uav] is the row of `air` UAV uav flies to.")
      .def_property_readonly(
          "total_distance_m",
          [](const assignment::AssignmentResult& r) { return r.report.total_distance_m; },
          "Σ 3-D distance ground → slot [m].")
      .def_property_readonly(
          "potential_collisions",
          [](const assignment::AssignmentResult& r) { return r.report.potential_collisions; },
          "Potential collisions of the straight paths; −1 if not counted.")
      .def_readonly("report", &assignment::AssignmentResult::report, "The Report.")
      .def("__repr__", [](const assignment::AssignmentResult& r) {
        return "Assignment(slot_of_uav=" + std::string(py::repr(FromInts(r.slot_of_uav))) +
               ", total_distance_m=" +
               std::string(py::repr(py::float_(r.report.total_distance_m))) +
               ", potential_collisions=" + std::to_string(r.report.potential_collisions) + ")";
      });

  m.def(
      "assign",
      [](const py::object& ground, const py::object& air, const std::string& method,
         std::uint64_t seed, double collision_distance_m, bool count_collisions) {
        const auto g = ToPoints(ground, "ground");
        const auto a = ToPoints(air, "air");
        const assignment::AssignmentParams params{
            .method = assignment::MethodNames().Parse(method, "assignment: method"),
            .seed = seed,
            .collision_distance_m = collision_distance_m,
            .count_collisions = count_collisions};
        py::gil_scoped_release unlocked;
        return assignment::Assign(g, a, params);
      },
      "ground"_a, "air"_a, "method"_a = "kuhn_munkres", "seed"_a = 0,
      "collision_distance_m"_a = 5.0, "count_collisions"_a = true,
      "Assigns UAV i at ground[i] to slot air[slot_of_uav[i]]; ground and air are (n, 3) "
      "arrays [m]. method: one of METHODS ('brute_force' exact, n ≤ BRUTE_FORCE_MAX_UAVS; "
      "'heuristic' Algorithm 4.2; 'kuhn_munkres' exact, O(n³); 'random' seeded). Returns an "
      "Assignment.");

  m.def(
      "evaluate",
      [](const py::object& ground, const py::object& air, const py::object& slot_of_uav,
         double collision_distance_m, bool count_collisions) {
        const auto g = ToPoints(ground, "ground");
        const auto a = ToPoints(air, "air");
        const auto s = ToInts(slot_of_uav, "slot_of_uav");
        py::gil_scoped_release unlocked;
        return assignment::Evaluate(g, a, s, collision_distance_m, count_collisions);
      },
      "ground"_a, "air"_a, "slot_of_uav"_a, "collision_distance_m"_a = 5.0,
      "count_collisions"_a = true,
      "Total distance and potential collisions (a Report) of a given assignment; slot_of_uav "
      "must be a permutation of 0..n−1.");

  m.def(
      "distance_matrix",
      [](const py::object& ground, const py::object& air) {
        const auto g = ToPoints(ground, "ground");
        const auto a = ToPoints(air, "air");
        RequireSameCount(g, a);
        const auto n = static_cast<py::ssize_t>(g.size());
        py::array_t<double> out({n, n});
        const std::vector<double> cost = assignment::DistanceMatrix(g, a);
        std::copy(cost.begin(), cost.end(), out.mutable_data());
        return out;
      },
      "ground"_a, "air"_a,
      "(n, n) float64 array of 3-D distances, [i, j] = |ground[i] − air[j]| [m].");

  m.def(
      "solve_lap",
      [](const py::object& cost, const std::string& init) {
        int n = 0;
        const std::vector<double> c = ToSquareMatrix(cost, "cost", n);
        const assignment::LapInit how = assignment::LapInitNames().Parse(init, "init");
        std::vector<int> col_of_row;
        double total = 0.0;
        {
          py::gil_scoped_release unlocked;
          total = assignment::SolveLap(n, c, col_of_row, how);
        }
        return py::make_tuple(FromInts(col_of_row), total);
      },
      "cost"_a, "init"_a = "automatic",
      "Exact minimum-cost perfect matching of a dense (n, n) matrix of finite costs, each within "
      "±1e250. Returns (col_of_row, total): an (n,) int64 array and the total cost summed in row "
      "order. init: 'automatic', 'auction', 'jonker_volgenant' or 'zero' (starting prices; same "
      "optimum; where several matchings are optimal, which one depends on init).");
}

}  // namespace swarmsim::python
