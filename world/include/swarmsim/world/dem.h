// Digital elevation models: the regular grid, its readers (ESRI ASCII, and any raster
// GDAL reads, placed in the scenario's local ENU frame), the ESRI ASCII writer and
// bilinear height sampling. One library for every user of a DEM (the engine's ground
// physics, the terrain-following agents, the Python bindings).
//
// What a loaded grid promises (docs/terrain.md, "DEM input"): at least 2 x 2 and at
// most kMaxDemSamples samples, a spacing in [kMinDemCellSizeM, kMaxDemCellSizeM], the
// whole extent within kMaxDemExtentM of the origin, every height finite and within
// kMaxDemAbsHeightM. A file that breaks one of these is refused with
// "path:line: key: problem", never clamped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarmsim/core/geodesy.h"

namespace swarmsim::world {

// A regular elevation grid in local ENU m.
struct DemGrid {
  int ncols = 0;                  // samples along x (east)
  int nrows = 0;                  // samples along y (north)
  double xll_m = 0.0;             // x of the lower-left (south-west) sample
  double yll_m = 0.0;             // y of the lower-left (south-west) sample
  double cell_size_m = 1.0;       // spacing between samples
  std::vector<double> heights_m;  // nrows*ncols, row 0 = northernmost (file order)
};

// Most samples a loaded grid may hold (2^25: 256 MiB of heights), checked before
// anything is allocated.
inline constexpr std::int64_t kMaxDemSamples = std::int64_t{1} << 25;
// Smallest and largest sample spacing of a loaded grid [m].
inline constexpr double kMinDemCellSizeM = 0.01;
inline constexpr double kMaxDemCellSizeM = 10000.0;
// How far from the ENU origin any sample of a loaded grid may lie, per axis [m].
inline constexpr double kMaxDemExtentM = 1e7;
// Largest |height| of a loaded grid's sample [m].
inline constexpr double kMaxDemAbsHeightM = 1e5;

// Reads the terrain file `path`: an ESRI ASCII grid (a file that opens with an ESRI
// header key, taken in local ENU metres) or any raster GDAL reads (band 1, placed
// around the WGS84 `origin` of the local ENU frame
// through its CRS; without a CRS, a north-up grid in local ENU
// metres). docs/terrain.md describes the resampling and the NODATA policy. Throws
// std::runtime_error "path:0: cannot open DEM" when the file cannot be read and
// std::invalid_argument "path:line: key: problem" for a file that is not a valid DEM.
DemGrid LoadDem(const std::string& path, const geodesy::GeoPoint& origin);

// Reads an ESRI ASCII grid in local ENU metres: header ncols, nrows, xllcorner or
// xllcenter, yllcorner or yllcenter, cellsize (all required) and NODATA_value
// (default -9999). Samples sit at cell centres: the south-west sample is at
// xllcorner + cellsize/2, or at xllcenter. NODATA samples become the lowest valid
// height; a grid of NODATA only is refused. Throws as LoadDem.
DemGrid LoadEsriAsciiGrid(const std::string& path);

// Writes `grid` as an ESRI ASCII grid (xllcenter/yllcenter header: the south-west
// sample's position; heights with `decimals` digits after the point, row 0 first).
// Throws OutputError (swarmsim/core/output_file.h) when the file cannot be written.
void WriteEsriAsciiGrid(const DemGrid& grid, const std::string& path, int decimals = 2);

// True if (x, y) [m] lies on the grid's sampled extent (edges included).
bool Contains(const DemGrid& grid, double x_m, double y_m);

// Lowest sample of the grid, m (scans every sample). The grid must not be empty.
double MinHeightM(const DemGrid& grid);

// Ground height at (x, y) [m], m: bilinear between the four surrounding samples.
// Outside the grid the terrain continues at its minimum (as the engine's
// physics), which costs a scan of the grid: check Contains() first on hot paths.
double HeightAt(const DemGrid& grid, double x_m, double y_m);

}  // namespace swarmsim::world
