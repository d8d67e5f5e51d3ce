#include "methods.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "swarmsim/core/random.h"
#include "swarmsim/geometry/planning_streams.h"

namespace swarmsim::assignment::detail {

std::vector<int> BruteForce(int n, std::span<const double> cost) {
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<int> best = perm;
  double best_total = std::numeric_limits<double>::infinity();
  do {
    double total = 0.0;
    for (int i = 0; i < n; ++i) total += cost[static_cast<std::size_t>(i) * n + perm[i]];
    if (total < best_total) {
      best_total = total;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

// Algorithm 4.2, line by line:
//  1: centre = mean of the ground positions (3-D, summed in UAV order);
//  2–5: every slot with its 3-D distance to that centre;
//  6: sorted by descending distance — stable, so equal distances keep slot
//     order (the thesis's Java code sorts with the stable Collections.sort);
//  8–19: each slot in turn takes the nearest UAV still on the list, the
//     distance being UAV → slot (not to the centre); `error < bestError` is
//     strict, so among equally near UAVs the lowest id wins; the UAV leaves
//     the list.
std::vector<int> Heuristic(std::span<const Vec3> ground, std::span<const Vec3> air) {
  const int n = static_cast<int>(ground.size());
  std::vector<int> slot_of_uav(n, -1);
  if (n == 0) return slot_of_uav;
  Vec3 sum = Vec3::Zero();
  for (const Vec3& g : ground) sum += g;
  const Vec3 centre = (1.0 / n) * sum;
  struct Slot {
    int index;
    double distance_m;
  };
  std::vector<Slot> slots(n);
  for (int j = 0; j < n; ++j) slots[j] = {j, (air[j] - centre).norm()};
  std::stable_sort(slots.begin(), slots.end(),
                   [](const Slot& a, const Slot& b) { return a.distance_m > b.distance_m; });
  std::vector<int> remaining(n);  // ground ids still unassigned, in id order
  std::iota(remaining.begin(), remaining.end(), 0);
  for (const Slot& s : slots) {
    double best_error = std::numeric_limits<double>::max();
    std::size_t best_pos = 0;
    for (std::size_t k = 0; k < remaining.size(); ++k) {
      const double error = (ground[remaining[k]] - air[s.index]).norm();
      if (error < best_error) {
        best_error = error;
        best_pos = k;
      }
    }
    slot_of_uav[remaining[best_pos]] = s.index;
    remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(best_pos));
  }
  return slot_of_uav;
}

std::vector<int> RandomPermutation(int n, std::uint64_t seed) {
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  RandomStream rng(seed, StreamComponent::kPlanning, geometry::PlanningPurpose::kAssignment);
  for (int i = n - 1; i > 0; --i) {
    const int j = static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(i) + 1));
    std::swap(perm[i], perm[j]);
  }
  return perm;
}

}  // namespace swarmsim::assignment::detail
