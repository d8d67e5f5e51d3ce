// Test helper: the thesis's take-off experiment (§5.2): UAVs at random on
// the ground ≥ 10 m apart, an air formation 20 m apart, KMA assignment.
// Slots at 30 m, SA1 = 10 m, SA2 = 10 m below the slot (so diagonals span
// z ∈ [10, 20] m); the thesis does not give its altitudes.
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/assignment/assignment.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/formation/ground_layout.h"
#include "swarmsim/takeoff/flight_path.h"

namespace swarmsim::takeoff::testing {

// One instance of the experiment.
struct Setup {
  std::vector<Vec3> ground;       // ground positions, m
  std::vector<Vec3> air;          // slots, m
  std::vector<int> slot_of_uav;   // KMA assignment
  std::vector<FlightPath> paths;  // 3-segment paths
};

inline Setup ThesisSetup(formation::Shape shape, int n, std::uint64_t seed) {
  Setup s;
  s.ground = formation::MakeRandomGround(n, 10.0, {0, 0, 0}, seed);
  s.air = formation::MakeFormation({.shape = shape,
                                    .count = n,
                                    .min_distance_m = 20.0,
                                    .centre = formation::Centroid(s.ground),
                                    .altitude_m = 30.0});
  s.slot_of_uav =
      assignment::Assign(s.ground, s.air,
                         {.method = assignment::Method::kKuhnMunkres, .count_collisions = false})
          .slot_of_uav;
  s.paths = MakeFlightPaths(s.ground, s.air, s.slot_of_uav, {});
  return s;
}

}  // namespace swarmsim::takeoff::testing
