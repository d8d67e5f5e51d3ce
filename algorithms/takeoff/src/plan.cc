#include "swarmsim/takeoff/plan.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "swarmsim/geometry/planning_input.h"

namespace swarmsim::takeoff {
namespace {

std::vector<double> DistancesToCentre(std::span<const Vec3> ground) {
  if (ground.empty()) throw std::invalid_argument("takeoff: no ground positions");
  geometry::CheckPositions(ground, "ground");
  Vec3 sum = Vec3::Zero();
  for (const Vec3& g : ground) sum += g;
  const Vec3 centre = (1.0 / static_cast<double>(ground.size())) * sum;
  std::vector<double> d;
  d.reserve(ground.size());
  for (const Vec3& g : ground) d.push_back((g - centre).norm());
  return d;
}

}  // namespace

std::vector<int> MasterCandidates(std::span<const Vec3> ground) {
  const std::vector<double> d = DistancesToCentre(ground);
  std::vector<int> order(ground.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d[a] < d[b]; });
  return order;
}

int MasterUav(std::span<const Vec3> ground) { return MasterCandidates(ground).front(); }

TakeoffPlan PlanTakeoff(std::span<const Vec3> ground, std::span<const Vec3> air,
                        std::span<const int> slot_of_uav, const TakeoffParams& params) {
  TakeoffPlan plan;
  plan.procedure = params.procedure;
  plan.paths = MakeFlightPaths(ground, air, slot_of_uav, params.path);
  const int n = static_cast<int>(plan.paths.size());
  if (params.master_uav < -1 || params.master_uav >= n) {
    throw std::invalid_argument("takeoff: master_uav: " + std::to_string(params.master_uav) +
                                " is not a UAV id (0.." + std::to_string(n - 1) + ") or -1");
  }
  if (params.procedure == Procedure::kSemiSimultaneous) {
    plan.release = Release::kPreviousArrived;
    plan.conflicts = DetectConflicts(plan.paths, params.detector);
    plan.batching = MakeBatches(n, plan.conflicts, params.batching);
    plan.steps = plan.batching.batches;
    return plan;
  }
  // Sequential procedures (§5.1.1–5.1.2): furthest flight first, master last.
  plan.release = params.procedure == Procedure::kSequential ? Release::kPreviousArrived
                                                            : Release::kPreviousAtSa1;
  std::vector<double> len(n);
  for (int i = 0; i < n; ++i) len[i] = PathLength(plan.paths[i]);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const bool ma = a == params.master_uav, mb = b == params.master_uav;
    if (ma != mb) return mb;
    return len[a] > len[b];
  });
  for (int u : order) plan.steps.push_back({u});
  return plan;
}

const EnumTable<Procedure>& ProcedureNames() {
  static const EnumTable<Procedure> names{{Procedure::kSequential, "sequential"},
                                          {Procedure::kFastSequential, "fast_sequential"},
                                          {Procedure::kSemiSimultaneous, "semi_simultaneous"}};
  return names;
}

}  // namespace swarmsim::takeoff
