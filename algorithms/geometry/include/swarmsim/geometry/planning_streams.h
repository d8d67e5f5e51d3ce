// The random streams of the planning libraries (formation, assignment, take-off,
// reconfiguration): every draw comes from the one core family
// RandomStream(seed, StreamComponent::kPlanning, PlanningPurpose::k..., entity)
// (swarmsim/core/random.h).
//
// Convention: a planning function that draws takes a `seed` (the run's seed, or
// any seed of the caller's) and draws from the stream of its own purpose keyed by
// that seed, so two functions given the same seed never share draws. A caller that
// needs several independent layouts of the same kind passes each its own seed,
// usually a key derived from its own seed with its own purpose
// (RandomStream::Key(seed, StreamComponent::kPlanning, PlanningPurpose::k...)), as
// the scenario's ground layout and the reconfiguration do.
#pragma once

#include <cstdint>

namespace swarmsim::geometry {

/// What a planning stream draws for; the entity of its key in brackets.
enum class PlanningPurpose : std::uint32_t {
  kGroundLayout = 1,   ///< the scenario's `uavs:` layout: the seed given to the formation [0]
  kFormation = 2,      ///< Shape::kRandom: the cells and the jitter of the offsets [0]
  kCluster = 3,        ///< MakeTwoClusters: the seed given to each cluster [0 large, 1 small]
  kAssignment = 4,     ///< Method::kRandom: the permutation of the slots [0]
  kReconfigSlots = 5,  ///< reconfiguration approaches A, B: the seed of the random slots [0]
  kInstances = 6,      ///< random instances of the benchmarks and tests (seed: the instance's) [0]
};

}  // namespace swarmsim::geometry
