// LoadDem: which reader a terrain file goes to.
#include <cctype>
#include <fstream>
#include <stdexcept>
#include <string>

#include "gdal_raster.h"
#include "swarmsim/world/dem.h"

namespace swarmsim::world {

namespace {

// True if the file's first word is an ESRI ASCII header key (any case).
bool OpensWithEsriHeader(std::ifstream& in) {
  std::string word;
  char c = 0;
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
  }
  while (in && std::isalpha(static_cast<unsigned char>(c)) && word.size() < 16) {
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!in.get(c)) break;
  }
  for (const char* key :
       {"ncols", "nrows", "xllcorner", "xllcenter", "yllcorner", "yllcenter", "cellsize", "nodata"})
    if (word == key) return true;
  return false;
}

}  // namespace

DemGrid LoadDem(const std::string& path, const geodesy::GeoPoint& origin) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ":0: cannot open DEM");
  if (OpensWithEsriHeader(in)) return LoadEsriAsciiGrid(path);
  return LoadGdalRaster(path, origin);
}

}  // namespace swarmsim::world
