// DEM loading (ESRI ASCII grid) and terrain height queries.
#include "terrain.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace swarmsim::engine {

DemGrid LoadEsriAsciiGrid(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ":0: cannot open ESRI ASCII grid");
  DemGrid g;
  double nodata = -9999.0;
  bool center = false;
  int line_no = 0;
  std::string line;
  int header = 0;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + what);
  };
  std::streampos data_start;
  while (header < 6) {
    data_start = in.tellg();
    if (!std::getline(in, line)) fail("unexpected end of file in header");
    ++line_no;
    std::istringstream ls(line);
    std::string key;
    double value;
    if (!(ls >> key)) continue;
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (!(ls >> value)) fail(key + ": expected a number");
    if (key == "ncols")
      g.ncols = static_cast<int>(value);
    else if (key == "nrows")
      g.nrows = static_cast<int>(value);
    else if (key == "xllcorner" || key == "xllcenter") {
      g.xll_m = value;
      center = key == "xllcenter";
    } else if (key == "yllcorner" || key == "yllcenter")
      g.yll_m = value;
    else if (key == "cellsize")
      g.cell_size_m = value;
    else if (key == "nodata_value")
      nodata = value;
    else {
      // Header without NODATA_value: this line is data.
      if (header == 5) {
        in.seekg(data_start);
        --line_no;
        header = 6;
        break;
      }
      fail("unknown header key '" + key +
           "', allowed ncols, nrows, xllcorner, yllcorner, cellsize, NODATA_value");
    }
    ++header;
  }
  (void)center;  // sample positions are taken at the given lower-left coordinate either way
  if (g.ncols < 2 || g.nrows < 2) fail("ncols/nrows: need at least 2 x 2 samples");
  if (!(g.cell_size_m > 0.0)) fail("cellsize: must be > 0");
  g.heights_m.reserve(static_cast<std::size_t>(g.ncols) * g.nrows);
  double v;
  double vmin = std::numeric_limits<double>::infinity();
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    while (ls >> v) {
      g.heights_m.push_back(v);
      if (v != nodata) vmin = std::min(vmin, v);
    }
    if (!ls.eof()) fail("expected a number");
  }
  if (g.heights_m.size() != static_cast<std::size_t>(g.ncols) * g.nrows)
    fail("expected " + std::to_string(g.ncols * g.nrows) + " samples, found " +
         std::to_string(g.heights_m.size()));
  for (double& h : g.heights_m)
    if (h == nodata) h = vmin;
  return g;
}

Terrain::Terrain(const WorldParams& world) : flat_m_(world.ground_height_m), dem_(world.dem) {
  if (dem_.ncols > 0) min_m_ = *std::min_element(dem_.heights_m.begin(), dem_.heights_m.end());
  for (const Building& b : world.buildings) {
    Roof r{b.footprint_m, 1e300, 1e300, -1e300, -1e300, b.base_m + b.height_m};
    for (const auto& v : b.footprint_m) {
      r.min_x = std::min(r.min_x, v[0]);
      r.min_y = std::min(r.min_y, v[1]);
      r.max_x = std::max(r.max_x, v[0]);
      r.max_y = std::max(r.max_y, v[1]);
    }
    roofs_.push_back(std::move(r));
  }
}

double Terrain::SurfaceBelowM(double x, double y, double z_max) const {
  double h = HeightM(x, y);
  for (const Roof& r : roofs_) {
    if (r.top_m <= h || r.top_m > z_max || x < r.min_x || x > r.max_x || y < r.min_y || y > r.max_y)
      continue;
    bool inside = false;  // even-odd ray casting
    const auto& p = r.polygon;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      if ((p[i][1] > y) != (p[j][1] > y) &&
          x < (p[j][0] - p[i][0]) * (y - p[i][1]) / (p[j][1] - p[i][1]) + p[i][0])
        inside = !inside;
    }
    if (inside) h = r.top_m;
  }
  return h;
}

double Terrain::HeightM(double x, double y) const {
  if (dem_.ncols == 0) return flat_m_;
  const double fx = (x - dem_.xll_m) / dem_.cell_size_m;
  const double fy = (y - dem_.yll_m) / dem_.cell_size_m;  // from the south row
  if (fx < 0.0 || fy < 0.0 || fx > dem_.ncols - 1 || fy > dem_.nrows - 1) return min_m_;
  const int i = std::min(static_cast<int>(fx), dem_.ncols - 2);
  const int js = std::min(static_cast<int>(fy), dem_.nrows - 2);
  const double tx = fx - i, ty = fy - js;
  auto at = [&](int col, int row_from_south) {
    return dem_
        .heights_m[static_cast<std::size_t>(dem_.nrows - 1 - row_from_south) * dem_.ncols + col];
  };
  const double h00 = at(i, js), h10 = at(i + 1, js), h01 = at(i, js + 1), h11 = at(i + 1, js + 1);
  return (1 - ty) * ((1 - tx) * h00 + tx * h10) + ty * ((1 - tx) * h01 + tx * h11);
}

}  // namespace swarmsim::engine
