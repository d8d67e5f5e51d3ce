#include "gdal_raster.h"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "dem_checks.h"
#include "swarmsim/core/schema.h"

namespace swarmsim::world {

namespace {

using dem_checks::Fail;

// GDAL's own messages stay quiet while this lives (they may quote the file); the
// readers say what is wrong in their own words.
struct QuietGdal {
  QuietGdal() { CPLPushErrorHandler(CPLQuietErrorHandler); }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
};

struct TransformDeleter {
  void operator()(OGRCoordinateTransformation* t) const {
    OGRCoordinateTransformation::DestroyCT(t);
  }
};
using Transform = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

// The raster's band 1 as read: heights [m] row by row from the top, NaN for NODATA.
struct Raster {
  int width = 0, height = 0;
  double gt[6] = {};  // GDAL geotransform: pixel corner (col, row) -> CRS x, y
  std::vector<double> heights_m;
};

Raster ReadBand(const std::string& path, GDALDataset& ds) {
  Raster r;
  r.width = ds.GetRasterXSize();
  r.height = ds.GetRasterYSize();
  if (ds.GetRasterCount() < 1) Fail(path, 0, "raster: no band");
  dem_checks::CheckSampleCount(path, 0, "raster", r.width, r.height);
  if (ds.GetGeoTransform(r.gt) != CE_None)
    Fail(path, 0, "raster: no georeferencing (geotransform), cannot place it");
  GDALRasterBand* band = ds.GetRasterBand(1);
  r.heights_m.resize(static_cast<std::size_t>(r.width) * r.height);
  if (band->RasterIO(GF_Read, 0, 0, r.width, r.height, r.heights_m.data(), r.width, r.height,
                     GDT_Float64, 0, 0) != CE_None)
    Fail(path, 0, "raster: band 1 cannot be read");
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  const double scale = band->GetScale(), offset = band->GetOffset();
  for (std::size_t k = 0; k < r.heights_m.size(); ++k) {
    double& h = r.heights_m[k];
    if (std::isnan(h) || (has_nodata && h == nodata)) {
      h = std::nan("");
      continue;
    }
    h = h * scale + offset;
    const std::string problem = dem_checks::HeightProblem(h);
    if (!problem.empty())
      Fail(path, 0,
           "band 1, row " + std::to_string(k / r.width + 1) + ", column " +
               std::to_string(k % r.width + 1) + ": " + problem);
  }
  return r;
}

// A raster without a geodetic CRS: a north-up grid of square cells, already in local ENU m.
DemGrid LocalGrid(const std::string& path, Raster r) {
  const double* gt = r.gt;
  if (!(gt[2] == 0 && gt[4] == 0 && gt[1] > 0 && gt[5] == -gt[1]))
    Fail(path, 0,
         "raster: no CRS and not a north-up grid of square cells, cannot place it (give it "
         "a CRS)");
  DemGrid g;
  g.ncols = r.width;
  g.nrows = r.height;
  g.cell_size_m = gt[1];
  g.xll_m = gt[0] + 0.5 * gt[1];  // pixel centres, as ESRI ASCII's
  g.yll_m = gt[3] + (r.height - 0.5) * gt[5];
  dem_checks::CheckPlacement(path, 0, "raster", g);
  g.heights_m = std::move(r.heights_m);
  return g;
}

// Bilinear in the raster's samples at pixel-centre coordinates (fc, fr), the nearest
// edge sample's value across the outer half pixel; NaN beyond the raster's pixels or next
// to a NODATA sample.
double SampleRaster(const Raster& r, double fc, double fr) {
  if (!(fc >= -0.5 && fr >= -0.5 && fc <= r.width - 0.5 && fr <= r.height - 0.5))
    return std::nan("");
  fc = std::clamp(fc, 0.0, r.width - 1.0);
  fr = std::clamp(fr, 0.0, r.height - 1.0);
  const int c = std::min(static_cast<int>(fc), r.width - 2);
  const int w = std::min(static_cast<int>(fr), r.height - 2);
  const double tx = fc - c, ty = fr - w;
  auto at = [&](int col, int row) {
    return r.heights_m[static_cast<std::size_t>(row) * r.width + col];
  };
  return (1 - ty) * ((1 - tx) * at(c, w) + tx * at(c + 1, w)) +
         ty * ((1 - tx) * at(c, w + 1) + tx * at(c + 1, w + 1));
}

// A raster in a CRS, resampled onto the ENU grid that covers its samples.
DemGrid Resampled(const std::string& path, const Raster& r, const OGRSpatialReference& crs,
                  const geodesy::GeoPoint& origin) {
  OGRSpatialReference raster_crs(crs);
  raster_crs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x, y = east, north / lon, lat
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  const Transform to_wgs84(OGRCreateCoordinateTransformation(&raster_crs, &wgs84));
  const Transform from_wgs84(OGRCreateCoordinateTransformation(&wgs84, &raster_crs));
  if (!to_wgs84 || !from_wgs84) Fail(path, 0, "raster: its CRS cannot be converted to WGS84");
  const geodesy::LocalFrame frame(origin);
  const double* gt = r.gt;
  // ENU x, y of raster sample (col, row).
  auto enu_of_sample = [&](int col, int row) {
    double x = gt[0] + (col + 0.5) * gt[1] + (row + 0.5) * gt[2];
    double y = gt[3] + (col + 0.5) * gt[4] + (row + 0.5) * gt[5];
    if (!to_wgs84->Transform(1, &x, &y)) Fail(path, 0, "raster: a sample has no WGS84 position");
    return frame.ToEnuXy(y, x);
  };
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  auto extend = [&](int col, int row) {
    const Vec2 p = enu_of_sample(col, row);
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  };
  for (int col = 0; col < r.width; ++col) {
    extend(col, 0);
    extend(col, r.height - 1);
  }
  for (int row = 0; row < r.height; ++row) {
    extend(0, row);
    extend(r.width - 1, row);
  }
  // The spacing: the smaller of the raster's two sample spacings at its centre, in ENU.
  const int cc = (r.width - 1) / 2, cr = (r.height - 1) / 2;
  const Vec2 centre = enu_of_sample(cc, cr);
  const double spacing = std::min((enu_of_sample(cc + 1, cr) - centre).norm(),
                                  (enu_of_sample(cc, cr + 1) - centre).norm());
  if (!(spacing >= kMinDemCellSizeM && spacing <= kMaxDemCellSizeM && std::isfinite(x1 - x0) &&
        std::isfinite(y1 - y0)))
    Fail(path, 0,
         "raster: sample spacing " + params::ShortestText(spacing) + " m in ENU, allowed " +
             params::ShortestText(kMinDemCellSizeM) + " to " +
             params::ShortestText(kMaxDemCellSizeM) + " m");
  // Enough samples to cover every raster sample (the last ones may reach past it).
  const double ncols = std::max(std::ceil((x1 - x0) / spacing - 1e-9), 1.0) + 1;
  const double nrows = std::max(std::ceil((y1 - y0) / spacing - 1e-9), 1.0) + 1;
  if (ncols * nrows > static_cast<double>(kMaxDemSamples))
    Fail(path, 0,
         "raster: resampled onto " + std::to_string(static_cast<std::int64_t>(ncols)) + " x " +
             std::to_string(static_cast<std::int64_t>(nrows)) +
             " ENU samples, more than the maximum " + std::to_string(kMaxDemSamples));
  DemGrid g;
  g.ncols = static_cast<int>(ncols);
  g.nrows = static_cast<int>(nrows);
  g.cell_size_m = spacing;
  g.xll_m = x0;
  g.yll_m = y0;
  dem_checks::CheckPlacement(path, 0, "raster", g);
  g.heights_m.resize(static_cast<std::size_t>(g.ncols) * g.nrows);
  double forward[6], inv[6];
  std::copy(gt, gt + 6, forward);
  if (!GDALInvGeoTransform(forward, inv)) Fail(path, 0, "raster: its geotransform is singular");
  std::vector<double> xs(g.ncols), ys(g.ncols);
  std::vector<int> ok(g.ncols);
  for (int row = 0; row < g.nrows; ++row) {
    const double y = g.yll_m + (g.nrows - 1 - row) * g.cell_size_m;
    for (int col = 0; col < g.ncols; ++col) {
      const geodesy::GeoPoint p = frame.ToGeo({g.xll_m + col * g.cell_size_m, y, 0.0});
      xs[col] = p.lon_deg;
      ys[col] = p.lat_deg;
    }
    from_wgs84->Transform(g.ncols, xs.data(), ys.data(), nullptr, ok.data());
    for (int col = 0; col < g.ncols; ++col) {
      double h = std::nan("");
      if (ok[col]) {
        const double pc = inv[0] + xs[col] * inv[1] + ys[col] * inv[2];
        const double pr = inv[3] + xs[col] * inv[4] + ys[col] * inv[5];
        h = SampleRaster(r, pc - 0.5, pr - 0.5) - origin.alt_m;  // ENU z, as geodesy.h
        const std::string problem = std::isnan(h) ? "" : dem_checks::HeightProblem(h);
        if (!problem.empty()) Fail(path, 0, "raster: " + problem + " above the origin");
      }
      g.heights_m[static_cast<std::size_t>(row) * g.ncols + col] = h;
    }
  }
  return g;
}

}  // namespace

DemGrid LoadGdalRaster(const std::string& path, const geodesy::GeoPoint& origin) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  const QuietGdal quiet;
  const GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds)
    Fail(path, 0,
         "not a DEM: neither an ESRI ASCII grid (it opens with a header key: ncols, nrows, "
         "xllcorner, ...) nor a raster GDAL reads");
  Raster r = ReadBand(path, *ds);
  const OGRSpatialReference* crs = ds->GetSpatialRef();
  // No CRS, or a local (engineering) one as gdal_translate gives an ESRI grid: local ENU.
  const bool local = crs == nullptr || crs->IsEmpty() || crs->IsLocal();
  DemGrid g = local ? LocalGrid(path, std::move(r)) : Resampled(path, r, *crs, origin);
  dem_checks::FillNodata(path, 0, g);
  return g;
}

}  // namespace swarmsim::world
