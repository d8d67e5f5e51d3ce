// The rules every loaded DEM obeys (dem.h), shared by the ESRI ASCII and GDAL readers.
#pragma once

#include <cstdint>
#include <string>

#include "swarmsim/world/dem.h"

namespace swarmsim::world::dem_checks {

// Throws std::invalid_argument "path:line: what".
[[noreturn]] void Fail(const std::string& path, int line, const std::string& what);

// Refuses (Fail at `line`, naming `key`) a grid of ncols x nrows samples that breaks
// the size limit: each at least 2, the product at most kMaxDemSamples.
void CheckSampleCount(const std::string& path, int line, const std::string& key, std::int64_t ncols,
                      std::int64_t nrows);

// Refuses a spacing outside [kMinDemCellSizeM, kMaxDemCellSizeM] or an extent (the
// grid's samples from (xll_m, yll_m) on) reaching past kMaxDemExtentM.
void CheckPlacement(const std::string& path, int line, const std::string& key, const DemGrid& grid);

// The problem with height `h_m` [m], or "" when it is finite and within
// kMaxDemAbsHeightM.
std::string HeightProblem(double h_m);

// Replaces the NaN samples of `grid` (its NODATA) by the lowest other sample; Fail at
// `line` when every sample is NODATA.
void FillNodata(const std::string& path, int line, DemGrid& grid);

}  // namespace swarmsim::world::dem_checks
