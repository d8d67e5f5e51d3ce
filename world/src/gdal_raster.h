// Rasters read through GDAL (GeoTIFF and the rest), the only file that sees GDAL.
#pragma once

#include <string>

#include "swarmsim/core/geodesy.h"
#include "swarmsim/world/dem.h"

namespace swarmsim::world {

// Band 1 of the raster GDAL opens at `path`, as a DEM in the local ENU frame around
// `origin` (docs/terrain.md, "Rasters"). Throws std::invalid_argument
// "path:0: key: problem" when GDAL cannot read it or it breaks dem.h's limits.
DemGrid LoadGdalRaster(const std::string& path, const geodesy::GeoPoint& origin);

}  // namespace swarmsim::world
