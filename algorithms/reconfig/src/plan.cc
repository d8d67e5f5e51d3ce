#include "swarmsim/reconfig/plan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "swarmsim/assignment/assignment.h"
#include "swarmsim/core/random.h"
#include "swarmsim/geometry/planning_streams.h"
#include "swarmsim/reconfig/sectors.h"

namespace swarmsim::reconfig {

bool IntelligentPositions(Approach approach) {
  return approach == Approach::kC || approach == Approach::kD;
}

bool AltitudeLayers(Approach approach) {
  return approach == Approach::kB || approach == Approach::kD;
}

const EnumTable<Approach>& ApproachNames() {
  static const EnumTable<Approach> names{
      {Approach::kA, "A"}, {Approach::kB, "B"}, {Approach::kC, "C"}, {Approach::kD, "D"}};
  return names;
}

const EnumTable<Stage>& StageNames() {
  static const EnumTable<Stage> names{{Stage::kMoveZ, "move_z"},
                                      {Stage::kMoveXY, "move_xy"},
                                      {Stage::kMoveZInitial, "move_z_initial"}};
  return names;
}

std::vector<UavTarget> PlanReconfiguration(std::span<const Vec3> start, std::span<const Vec3> slots,
                                           const ReconfigParams& params) {
  if (params.sectors < 1)
    throw std::invalid_argument("sectors: " + std::to_string(params.sectors) + " is not > 0");
  if (!(params.position_grid_m >= 0) || !std::isfinite(params.position_grid_m)) {
    throw std::invalid_argument("position_grid_m: " + std::to_string(params.position_grid_m) +
                                " is not >= 0");
  }
  if (!(params.sector_offset_m > 0) || !std::isfinite(params.sector_offset_m)) {
    throw std::invalid_argument("sector_offset_m: " + std::to_string(params.sector_offset_m) +
                                " is not > 0");
  }
  // Assignment and sectors work on grid points: positions and slots both snapped, relative
  // to the swarm's centroid so that the result does not depend on where the swarm is.
  const double grid = params.position_grid_m;
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : start) centre += p;
  if (!start.empty()) centre = (1.0 / static_cast<double>(start.size())) * centre;
  auto snap_to = [grid](double v, double c) {
    return grid > 0 ? c + grid * std::round((v - c) / grid) : v;
  };
  auto snap = [&](const Vec3& p) {
    return Vec3(snap_to(p.x(), centre.x()), snap_to(p.y(), centre.y()), 0.0);
  };
  std::vector<Vec3> level(slots.size());
  for (std::size_t k = 0; k < slots.size(); ++k) level[k] = snap(slots[k]);
  // The solver sees the UAVs by snapped position (x, then y), not by id, so that among
  // equally short assignments it picks the same one however the UAVs are numbered.
  std::vector<std::size_t> order(start.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](std::size_t i) { return std::pair{snap(start[i]).x(), snap(start[i]).y()}; };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::vector<Vec3> flat(start.size());
  for (std::size_t r = 0; r < order.size(); ++r)
    flat[r] = Vec3(key(order[r]).first, key(order[r]).second, 0.0);
  assignment::AssignmentParams ap;
  ap.method = IntelligentPositions(params.approach) ? assignment::Method::kKuhnMunkres
                                                    : assignment::Method::kRandom;
  ap.seed =
      RandomStream::Key(params.seed, StreamComponent::kPlanning,
                        static_cast<std::uint32_t>(geometry::PlanningPurpose::kReconfigSlots));
  ap.count_collisions = false;
  const assignment::AssignmentResult assigned = assignment::Assign(flat, level, ap);

  std::vector<UavTarget> plan(start.size());
  for (std::size_t r = 0; r < order.size(); ++r) {
    const std::size_t i = order[r];
    UavTarget& u = plan[i];
    u.slot = assigned.slot_of_uav[r];
    const Vec3& slot = slots[static_cast<std::size_t>(u.slot)];
    u.target_m = Vec3(slot.x(), slot.y(), start[i].z());
    if (AltitudeLayers(params.approach)) {
      // On the grid too: a UAV that stays in its place (within the grid) is in sector 0,
      // whatever direction its GNSS error points to.
      u.sector = SectorOf(snap(start[i]), snap(slot), params.sectors);
      u.dz_m = LayerOffset(u.sector, params.sector_offset_m);
    }
  }
  return plan;
}

std::vector<std::array<Vec3, kStages + 1>> StageWaypoints(std::span<const Vec3> start,
                                                          std::span<const UavTarget> plan) {
  if (start.size() != plan.size())
    throw std::invalid_argument("stage waypoints: start and plan differ in length");
  std::vector<std::array<Vec3, kStages + 1>> way(start.size());
  for (std::size_t i = 0; i < start.size(); ++i) {
    const Vec3 up(0.0, 0.0, plan[i].dz_m);
    way[i] = {start[i], start[i] + up, plan[i].target_m + up, plan[i].target_m};
  }
  return way;
}

}  // namespace swarmsim::reconfig
