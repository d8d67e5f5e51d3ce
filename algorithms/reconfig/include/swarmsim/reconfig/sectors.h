// Direction sectors and altitude layers of the mid-air reconfiguration
// (thesis §7.1.1, Algorithm 7.1): each UAV's horizontal direction of travel
// picks one of `sectors` equal angular sectors counter-clockwise from east,
// and each sector flies the horizontal stage at its own altitude offset.
//
// Bus: none (library only).
#pragma once

#include <span>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::reconfig {

// Sector of the move start → target (Algorithm 7.1): α = atan2(Δy, Δx) taken
// to [0, 2π), sector i covers [i·2π/sectors, (i+1)·2π/sectors). A move with no
// horizontal displacement is in sector 0, as is an α that rounds to 2π.
// Throws std::invalid_argument if sectors < 1.
int SectorOf(const Vec3& start, const Vec3& target, int sectors);

// SectorOf for every UAV: start[i] → target[i]. Throws std::invalid_argument if
// the spans differ in length or sectors < 1.
std::vector<int> Sectors(std::span<const Vec3> start, std::span<const Vec3> target, int sectors);

// Altitude offset of a sector's layer above the UAV's initial altitude, m:
// (sector + 1)·sector_offset_m, so that the highest layer of `sectors` climbs
// sectors·sector_offset_m (the thesis's D in eq. 7.1).
double LayerOffset(int sector, double sector_offset_m);

}  // namespace swarmsim::reconfig
