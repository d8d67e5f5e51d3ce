// Digital elevation models: the regular grid, its ESRI ASCII reader and writer,
// and bilinear height sampling. One library for every user of a DEM (the engine's
// ground physics, the terrain-following agents, the Python bindings).
#pragma once

#include <string>
#include <vector>

namespace swarmsim::world {

// A regular elevation grid (ESRI ASCII grid semantics, already in local ENU m).
struct DemGrid {
  int ncols = 0;                  // samples along x (east)
  int nrows = 0;                  // samples along y (north)
  double xll_m = 0.0;             // x of the lower-left (south-west) sample
  double yll_m = 0.0;             // y of the lower-left (south-west) sample
  double cell_size_m = 1.0;       // spacing between samples
  std::vector<double> heights_m;  // nrows*ncols, row 0 = northernmost (file order)
};

// Reads an ESRI ASCII grid (ncols/nrows/xllcorner|xllcenter/.../cellsize/
// NODATA_value header; corners are taken as sample positions). NODATA cells
// become the minimum valid height. Throws std::runtime_error "path:line: what".
DemGrid LoadEsriAsciiGrid(const std::string& path);

// Writes `grid` as an ESRI ASCII grid (xllcorner/yllcorner header, heights with
// `decimals` digits after the point, row 0 first). Throws std::runtime_error
// "path:0: what" when the file cannot be written.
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
