// ESRI ASCII grid reader and writer.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "swarmsim/world/dem.h"

namespace swarmsim::world {

DemGrid LoadEsriAsciiGrid(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ":0: cannot open ESRI ASCII grid");
  DemGrid g;
  double nodata = -9999.0;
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
    if (key == "ncols") {
      g.ncols = static_cast<int>(value);
    } else if (key == "nrows") {
      g.nrows = static_cast<int>(value);
    } else if (key == "xllcorner" || key == "xllcenter") {
      g.xll_m = value;  // sample positions are taken at the given coordinate either way
    } else if (key == "yllcorner" || key == "yllcenter") {
      g.yll_m = value;
    } else if (key == "cellsize") {
      g.cell_size_m = value;
    } else if (key == "nodata_value") {
      nodata = value;
    } else {
      // Header without NODATA_value: this line is data.
      if (header == 5) {
        in.seekg(data_start);
        --line_no;
        break;
      }
      fail("unknown header key '" + key +
           "', allowed ncols, nrows, xllcorner, yllcorner, cellsize, NODATA_value");
    }
    ++header;
  }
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

void WriteEsriAsciiGrid(const DemGrid& g, const std::string& path, int decimals) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(path + ":0: cannot write ESRI ASCII grid");
  std::fprintf(f, "ncols %d\nnrows %d\nxllcorner %.6f\nyllcorner %.6f\ncellsize %.6f\n", g.ncols,
               g.nrows, g.xll_m, g.yll_m, g.cell_size_m);
  std::fprintf(f, "NODATA_value -9999\n");
  for (int r = 0; r < g.nrows; ++r) {
    for (int c = 0; c < g.ncols; ++c)
      std::fprintf(f, c == 0 ? "%.*f" : " %.*f", decimals,
                   g.heights_m[static_cast<std::size_t>(r) * g.ncols + c]);
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(path + ":0: write failed");
}

}  // namespace swarmsim::world
