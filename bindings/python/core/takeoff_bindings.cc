// swarmsim.core.takeoff: flight paths, conflict detection (CSTH variants, ED-CST),
// batches (recursive grouping, DSatur) and the take-off plan.
#include <pybind11/stl.h>

#include <string>

#include "arrays.h"
#include "bind_helpers.h"
#include "bindings.h"
#include "swarmsim/geometry/planning_input.h"
#include "swarmsim/takeoff/batches.h"
#include "swarmsim/takeoff/conflicts.h"
#include "swarmsim/takeoff/flight_path.h"
#include "swarmsim/takeoff/plan.h"

namespace swarmsim::python {

using namespace pybind11::literals;

namespace {

using takeoff::FlightPath;
using takeoff::UavPair;

// An (n, 4, 3) array of take-off paths (ground, SA1, SA2, slot), each climbing only.
std::vector<FlightPath> ToPaths(const py::handle& obj, std::string_view name) {
  const std::string key(name);
  const py::array_t<double> a = ToRealArray(obj, name);
  if (a.ndim() != 3 || a.shape(1) != 4 || a.shape(2) != 3) {
    throw py::value_error(key +
                          ": expected an (n, 4, 3) array of path vertices (ground, SA1, SA2, "
                          "slot; x, y, z in m), got shape " +
                          ShapeText(a));
  }
  const auto r = a.unchecked<3>();
  std::vector<FlightPath> paths(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    for (int k = 0; k < 4; ++k) {
      paths[i].vertex[k] = Vec3(r(i, k, 0), r(i, k, 1), r(i, k, 2));
      if (k > 0 && r(i, k, 2) < r(i, k - 1, 2)) {
        throw py::value_error(key + ": path " + std::to_string(i) + " descends from vertex " +
                              std::to_string(k - 1) + " to " + std::to_string(k) +
                              " (a take-off path only climbs)");
      }
    }
    geometry::CheckPositions(paths[i].vertex, key + ": path " + std::to_string(i));
  }
  return paths;
}

// One (4, 3) path, checked as ToPaths does.
FlightPath ToPath(const py::handle& obj, std::string_view name) {
  py::array a = ToRealArray(obj, name);
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 3) {
    throw py::value_error(std::string(name) +
                          ": expected a (4, 3) array of path vertices (ground, SA1, SA2, slot; "
                          "x, y, z in m), got shape " +
                          ShapeText(a));
  }
  return ToPaths(a.reshape({py::ssize_t{1}, py::ssize_t{4}, py::ssize_t{3}}), name)[0];
}

py::array_t<double> FromPaths(const std::vector<FlightPath>& paths) {
  py::array_t<double> out({static_cast<py::ssize_t>(paths.size()), py::ssize_t{4}, py::ssize_t{3}});
  auto w = out.mutable_unchecked<3>();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (int k = 0; k < 4; ++k) {
      w(i, k, 0) = paths[i].vertex[k].x();
      w(i, k, 1) = paths[i].vertex[k].y();
      w(i, k, 2) = paths[i].vertex[k].z();
    }
  }
  return out;
}

std::vector<UavPair> ToPairs(const py::handle& obj, std::string_view name) {
  std::vector<UavPair> pairs;
  for (const auto& [a, b] : ToIntPairs(obj, name)) pairs.push_back({a, b});
  return pairs;
}

py::array_t<std::int64_t> FromPairs(const std::vector<UavPair>& pairs) {
  py::array_t<std::int64_t> out({static_cast<py::ssize_t>(pairs.size()), py::ssize_t{2}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    w(i, 0) = pairs[i].a;
    w(i, 1) = pairs[i].b;
  }
  return out;
}

int RequireCount(int n) {
  if (n < 0) throw py::value_error("n: " + std::to_string(n) + " UAVs, need n >= 0");
  return n;
}

takeoff::DetectorParams DetectorOf(const std::string& detector, double safety_m,
                                   double granularity_m, double search_range_m, bool conservative,
                                   bool box_prefilter) {
  return {.detector = takeoff::DetectorNames().Parse(detector, "takeoff: detector"),
          .safety_m = safety_m,
          .granularity_m = granularity_m,
          .search_range_m = search_range_m,
          .conservative = conservative,
          .box_prefilter = box_prefilter};
}

std::string ReleaseName(takeoff::Release release) {
  return release == takeoff::Release::kPreviousArrived ? "previous_arrived" : "previous_at_sa1";
}

}  // namespace

void BindTakeoff(py::module_& m) {
  m.attr("DETECTORS") = NamesOf(takeoff::DetectorNames());
  m.attr("BATCH_METHODS") = NamesOf(takeoff::BatchMethodNames());
  m.attr("PROCEDURES") = NamesOf(takeoff::ProcedureNames());

  m.def(
      "make_flight_paths",
      [](const py::object& ground, const py::object& air, const py::object& slot_of_uav,
         double sa1_height_m, double sa2_below_slot_m) {
        return FromPaths(takeoff::MakeFlightPaths(
            ToPoints(ground, "ground"), ToPoints(air, "air"), ToInts(slot_of_uav, "slot_of_uav"),
            {.sa1_height_m = sa1_height_m, .sa2_below_slot_m = sa2_below_slot_m}));
      },
      "ground"_a, "air"_a, "slot_of_uav"_a, "sa1_height_m"_a = 10.0, "sa2_below_slot_m"_a = 10.0,
      "Take-off paths (thesis Fig. 5.7) of UAV i from ground[i] to air[slot_of_uav[i]], an "
      "(n, 4, 3) float64 array: [i, 0] ground, [i, 1] SA1 (sa1_height_m above ground), [i, 2] "
      "SA2 (sa2_below_slot_m below the slot), [i, 3] slot [m].");

  m.def(
      "path_length",
      [](const py::object& path) { return takeoff::PathLength(ToPath(path, "path")); }, "path"_a,
      "Length of one (4, 3) path along its three segments [m].");

  m.def(
      "detect_conflicts",
      [](const py::object& paths, const std::string& detector, double safety_m,
         double granularity_m, double search_range_m, bool conservative, bool box_prefilter) {
        const auto p = ToPaths(paths, "paths");
        const auto params = DetectorOf(detector, safety_m, granularity_m, search_range_m,
                                       conservative, box_prefilter);
        std::vector<UavPair> pairs;
        {
          py::gil_scoped_release unlocked;
          pairs = takeoff::DetectConflicts(p, params);
        }
        return FromPairs(pairs);
      },
      "paths"_a, "detector"_a = "ed_cst", "safety_m"_a = 8.0, "granularity_m"_a = 2.0,
      "search_range_m"_a = 8.0, "conservative"_a = true, "box_prefilter"_a = true,
      "Conflicting pairs of (n, 4, 3) paths, a (k, 2) int64 array sorted by (a, b), a < b. "
      "detector: one of DETECTORS ('csth' Alg. 5.1, 'csth_rsr' 5.2, 'csth_dtd' 5.3/5.4, "
      "'csth_rsr_dtd' 5.5, 'ed_cst' exact segment distance < safety_m). granularity_m, "
      "search_range_m, conservative, box_prefilter: CSTH only (see takeoff/conflicts.h).");

  m.def(
      "path_distance",
      [](const py::object& a, const py::object& b) {
        return takeoff::PathDistance(ToPath(a, "a"), ToPath(b, "b"));
      },
      "a"_a, "b"_a, "Exact minimum distance between two (4, 3) paths (ED-CST for one pair) [m].");

  py::class_<takeoff::Batching>(m, "Batching", "A grouping of UAVs 0..n−1 into take-off batches.")
      .def_readonly("batches", &takeoff::Batching::batches,
                    "Lists of UAV ids, in take-off order, ascending in each.")
      .def_property_readonly(
          "used", MemberAs(&takeoff::Batching::used, NameIn(takeoff::BatchMethodNames())),
          "Method whose batches these are: 'recursive' or 'dsatur'.")
      .def_readonly("recursive_batches", &takeoff::Batching::recursive_batches,
                    "Batches recursive grouping needed (−1: not run).")
      .def_readonly("dsatur_batches", &takeoff::Batching::dsatur_batches,
                    "Batches DSatur needed (−1: not run).")
      .def("__repr__", [](const takeoff::Batching& b) {
        return "Batching(used='" + takeoff::BatchMethodNames().Name(b.used) +
               "', batches=" + std::string(py::repr(py::cast(b.batches))) + ")";
      });

  m.def(
      "make_batches",
      [](int n, const py::object& conflicts, const std::string& method) {
        return takeoff::MakeBatches(RequireCount(n), ToPairs(conflicts, "conflicts"),
                                    takeoff::BatchMethodNames().Parse(method, "takeoff: batching"));
      },
      "n"_a, "conflicts"_a, "method"_a = "best",
      "Conflict-free take-off batches of UAVs 0..n−1 (thesis §5.1.3.2), a Batching. "
      "conflicts: (k, 2) integer array of conflicting pairs; method: one of BATCH_METHODS.");

  m.def(
      "recursive_grouping",
      [](int n, const py::object& conflicts) {
        return takeoff::RecursiveGrouping(RequireCount(n), ToPairs(conflicts, "conflicts"));
      },
      "n"_a, "conflicts"_a,
      "The thesis's recursive G1 / G2 grouping (Fig. 5.5): lists of UAV ids.");

  m.def(
      "dsatur_batches",
      [](int n, const py::object& conflicts) {
        return takeoff::DsaturBatches(RequireCount(n), ToPairs(conflicts, "conflicts"));
      },
      "n"_a, "conflicts"_a, "DSatur colouring of the conflict graph: batch k = colour k.");

  py::class_<takeoff::TakeoffPlan>(m, "Plan", "The take-off plan the agents execute.")
      .def_property_readonly(
          "procedure",
          MemberAs(&takeoff::TakeoffPlan::procedure, NameIn(takeoff::ProcedureNames())),
          "Procedure planned, one of PROCEDURES.")
      .def_property_readonly("release", MemberAs(&takeoff::TakeoffPlan::release, ReleaseName),
                             "When step k+1 may start: 'previous_arrived' or 'previous_at_sa1'.")
      .def_readonly("steps", &takeoff::TakeoffPlan::steps,
                    "Lists of UAVs that start together, in order; each UAV once.")
      .def_property_readonly("paths", MemberAs(&takeoff::TakeoffPlan::paths, FromPaths),
                             "(n, 4, 3) paths, row = UAV [m].")
      .def_property_readonly("conflicts", MemberAs(&takeoff::TakeoffPlan::conflicts, FromPairs),
                             "(k, 2) conflicting pairs (semi-simultaneous; else empty).")
      .def_readonly("batching", &takeoff::TakeoffPlan::batching,
                    "Grouping details (semi-simultaneous).");

  m.def(
      "plan_takeoff",
      [](const py::object& ground, const py::object& air, const py::object& slot_of_uav,
         const std::string& procedure, double sa1_height_m, double sa2_below_slot_m,
         const std::string& detector, double safety_m, double granularity_m, double search_range_m,
         bool conservative, bool box_prefilter, const std::string& batching, int master_uav) {
        const auto g = ToPoints(ground, "ground");
        const auto a = ToPoints(air, "air");
        const auto s = ToInts(slot_of_uav, "slot_of_uav");
        const takeoff::TakeoffParams params{
            .procedure = takeoff::ProcedureNames().Parse(procedure, "takeoff: procedure"),
            .path = {.sa1_height_m = sa1_height_m, .sa2_below_slot_m = sa2_below_slot_m},
            .detector = DetectorOf(detector, safety_m, granularity_m, search_range_m, conservative,
                                   box_prefilter),
            .batching = takeoff::BatchMethodNames().Parse(batching, "takeoff: batching"),
            .master_uav = master_uav};
        py::gil_scoped_release unlocked;
        return takeoff::PlanTakeoff(g, a, s, params);
      },
      "ground"_a, "air"_a, "slot_of_uav"_a, "procedure"_a = "semi_simultaneous",
      "sa1_height_m"_a = 10.0, "sa2_below_slot_m"_a = 10.0, "detector"_a = "ed_cst",
      "safety_m"_a = 8.0, "granularity_m"_a = 2.0, "search_range_m"_a = 8.0,
      "conservative"_a = true, "box_prefilter"_a = true, "batching"_a = "best", "master_uav"_a = -1,
      "Plans the take-off of UAV i from ground[i] to air[slot_of_uav[i]] (thesis §5.1), a Plan. "
      "Sequential procedures order UAVs by descending path length, master_uav (if ≥ 0) last.");

  m.def(
      "master_uav",
      [](const py::object& ground) { return takeoff::MasterUav(ToPoints(ground, "ground")); },
      "ground"_a,
      "The UAV closest to the mean of the (n, 3) ground positions, ties to the lower id.");

  m.def(
      "master_candidates",
      [](const py::object& ground) {
        return FromInts(takeoff::MasterCandidates(ToPoints(ground, "ground")));
      },
      "ground"_a,
      "UAV ids by distance to the mean of the ground positions, nearest first, (n,) int64.");

  m.def(
      "sample_path",
      [](const py::object& path, double granularity_m, bool with_vertices) {
        return FromPoints(takeoff::SamplePath(ToPath(path, "path"), granularity_m, with_vertices));
      },
      "path"_a, "granularity_m"_a = 2.0, "with_vertices"_a = false,
      "CSTH's sampled points of one (4, 3) path, an (m, 3) array [m]: arc lengths G, 2G, … "
      "(Algorithm 5.1), or with_vertices: each segment's start, every G along it, the slot.");
}

}  // namespace swarmsim::python
