#include "swarmsim/world/dem.h"

#include <gtest/gtest.h>

#include <cpl_conv.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "swarmsim/world/world_params.h"

namespace swarmsim::world {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// 3 x 2 samples, 5 m apart, south-west sample at (10, 20).
const char* kSmall =
    "ncols 3\nnrows 2\nxllcenter 10\nyllcenter 20\ncellsize 5\nNODATA_value -9999\n"
    "1 2 3\n4 -9999 6\n";

TEST(Dem, ReadsTheHeaderAndReplacesNodataByTheMinimum) {
  const DemGrid g = LoadEsriAsciiGrid(Write("small.asc", kSmall));
  EXPECT_EQ(g.ncols, 3);
  EXPECT_EQ(g.nrows, 2);
  EXPECT_DOUBLE_EQ(g.xll_m, 10.0);
  EXPECT_DOUBLE_EQ(g.yll_m, 20.0);
  EXPECT_DOUBLE_EQ(g.cell_size_m, 5.0);
  EXPECT_DOUBLE_EQ(g.heights_m[4], 1.0);
}

TEST(Dem, SamplesTheCornersAndInterpolatesBilinearly) {
  const DemGrid g = LoadEsriAsciiGrid(Write("small.asc", kSmall));
  EXPECT_DOUBLE_EQ(HeightAt(g, 10, 20), 4.0);  // south-west: the last file row
  EXPECT_DOUBLE_EQ(HeightAt(g, 20, 25), 3.0);  // north-east
  EXPECT_DOUBLE_EQ(HeightAt(g, 20, 20), 6.0);  // south-east edge sample
  // Centre of the western cell: the mean of its four samples 1, 2, 4, 1.
  EXPECT_DOUBLE_EQ(HeightAt(g, 12.5, 22.5), 2.0);
  // Along the north edge, linear between 1 and 2.
  EXPECT_DOUBLE_EQ(HeightAt(g, 11, 25), 1.2);
}

TEST(Dem, OutsideTheGridTheTerrainContinuesAtItsMinimum) {
  const DemGrid g = LoadEsriAsciiGrid(Write("small.asc", kSmall));
  EXPECT_TRUE(Contains(g, 20, 25));
  EXPECT_FALSE(Contains(g, 20.01, 25));
  EXPECT_FALSE(Contains(g, 9.99, 22));
  EXPECT_DOUBLE_EQ(HeightAt(g, 100, 100), 1.0);
  EXPECT_DOUBLE_EQ(MinHeightM(g), 1.0);
}

TEST(Dem, WrittenGridReadsBackIdentically) {
  DemGrid g;
  g.ncols = 4;
  g.nrows = 3;
  g.xll_m = -6;
  g.yll_m = 2;
  g.cell_size_m = 2;
  for (int i = 0; i < 12; ++i) g.heights_m.push_back(100.0 + 0.25 * i * i);
  const std::string path = ::testing::TempDir() + "/written.asc";
  WriteEsriAsciiGrid(g, path, 2);
  const DemGrid back = LoadEsriAsciiGrid(path);
  EXPECT_EQ(back.ncols, g.ncols);
  EXPECT_EQ(back.nrows, g.nrows);
  EXPECT_DOUBLE_EQ(back.xll_m, g.xll_m);
  EXPECT_DOUBLE_EQ(back.yll_m, g.yll_m);
  EXPECT_DOUBLE_EQ(back.cell_size_m, g.cell_size_m);
  EXPECT_EQ(back.heights_m, g.heights_m);
}

TEST(Dem, ReportsBadInputWithFileAndLine) {
  auto error_of = [](const std::string& path) {
    try {
      LoadEsriAsciiGrid(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string bad_number = Write("bad_number.asc",
                                       "ncols 3\nnrows 2\nxllcorner 10\nyllcorner 20\ncellsize "
                                       "5\nNODATA_value -9999\n1 2 3\n4 x 6\n");
  EXPECT_EQ(error_of(bad_number), bad_number + ":8: row 2, column 2: expected a number, got 'x'");
  const std::string short_data =
      Write("short.asc", "ncols 3\nnrows 2\nxllcorner 10\nyllcorner 20\ncellsize 5\n1 2 3\n4 5\n");
  EXPECT_EQ(error_of(short_data), short_data + ":7: heights: expected 6 samples, found 5");
  const std::string bad_key =
      Write("bad_key.asc", "ncols 3\nrows 2\nxllcorner 10\nyllcorner 20\ncellsize 5\n");
  EXPECT_EQ(error_of(bad_key),
            bad_key +
                ":2: (header): unknown key 'rows', allowed: ncols, nrows, xllcorner, xllcenter, "
                "yllcorner, yllcenter, cellsize, NODATA_value");
  EXPECT_EQ(error_of("/nonexistent/dem.asc"), "/nonexistent/dem.asc:0: cannot open DEM");
}

// ESRI ASCII puts samples at cell centres: xllcorner is half a cell south-west of the
// first sample, xllcenter is the sample itself.
TEST(Dem, CornerAndCentreHeadersPlaceTheSamplesAlike) {
  const std::string rows = "NODATA_value -9999\n5 6 7\n1 2 3\n";
  const DemGrid corner = LoadEsriAsciiGrid(
      Write("corner.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 50\n" + rows));
  const DemGrid centre = LoadEsriAsciiGrid(
      Write("centre.asc", "ncols 3\nnrows 2\nxllcenter 25\nyllcenter 25\ncellsize 50\n" + rows));
  EXPECT_DOUBLE_EQ(corner.xll_m, 25.0);
  EXPECT_DOUBLE_EQ(corner.yll_m, 25.0);
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 2; ++row) {
      const double x = 25 + 50 * col, y = 25 + 50 * row;
      EXPECT_EQ(HeightAt(corner, x, y), HeightAt(centre, x, y)) << x << ", " << y;
    }
  }
  EXPECT_EQ(HeightAt(corner, 25, 25), 1.0);   // south-west sample
  EXPECT_EQ(HeightAt(corner, 125, 75), 7.0);  // north-east sample
}

std::string ErrorOf(const std::string& path) {
  try {
    LoadDem(path, world::OriginParams{}.point());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// Each input used to pass validate and then crash the engine or print a raw error.
TEST(Dem, RefusesGridsThatBreakTheLimits) {
  const std::string head = "ncols 2\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 1\n";
  const struct {
    const char* name;
    std::string text, error;
  } cases[] = {
      {"all_nodata.asc", head + "NODATA_value -9999\n-9999 -9999\n-9999 -9999\n",
       ":8: heights: every sample is NODATA"},
      {"huge_height.asc", head + "1 1e300\n1 1\n",
       ":6: row 1, column 2: height 1e+300 m, allowed -1e+05 to 1e+05 m"},
      {"overflow_height.asc", head + "1 2\n3 -1e999\n",
       ":7: row 2, column 2: height -inf m, allowed -1e+05 to 1e+05 m"},
      {"nan_height.asc", head + "1 2\n3 nan\n", ":7: row 2, column 2: height nan m, allowed -1e+05 to 1e+05 m"},
      {"huge_cell.asc", "ncols 2\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 1e308\n1 2\n3 4\n",
       ":5: cellsize: sample spacing 1e+308 m, allowed 0.01 to 10000 m"},
      {"far_grid.asc", "ncols 2\nnrows 2\nxllcenter 9999999\nyllcenter 0\ncellsize 5\n1 2\n3 4\n",
       ":5: cellsize: samples from (9999999, 0) to (10000004, 5) m, allowed within 1e+07 m "
       "of the origin"},
      {"wide.asc", "ncols 1e8\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 1\n1 2\n",
       ":1: ncols: 1e8 samples, more than the maximum 33554432"},
      {"overflow.asc", "ncols 65536\nnrows 32768\nxllcenter 0\nyllcenter 0\ncellsize 1\n1 2\n",
       ":1: ncols, nrows: 65536 x 32768 samples, more than the maximum 33554432"},
      {"no_cellsize.asc", "ncols 2\nnrows 2\nxllcenter 0\nyllcenter 0\n1 2\n3 4\n",
       ":5: cellsize: missing; the header needs ncols, nrows, xllcorner or xllcenter, yllcorner "
       "or yllcenter, cellsize"},
      {"fraction.asc", "ncols 4.9\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 1\n1 2\n",
       ":1: ncols: 4.9 is not a whole number >= 2"},
      {"twice.asc", "ncols 2\nnrows 2\nncols 3\n", ":3: ncols: given twice (line 1 and here)"},
      {"long.asc", head + "1 2\n3 4 5\n", ":7: heights: expected 4 samples, found more"},
      {"binary_key.asc", std::string("ncols 2\nnr\xff\x01ows 2\n"),
       ":2: (header): unknown key 'nr??ows', allowed: ncols, nrows, xllcorner, xllcenter, yllcorner, "
       "yllcenter, cellsize, NODATA_value"},
      {"binary.bin", std::string("\x00\x01\xfe\xff\x80 garbage \x1b[2J", 18),
       ":0: not a DEM: neither an ESRI ASCII grid (it opens with a header key: ncols, nrows, "
       "xllcorner, ...) nor a raster GDAL reads"},
  };
  for (const auto& c : cases) {
    const std::string path = Write(c.name, c.text);
    EXPECT_EQ(ErrorOf(path), path + c.error);
  }
}

// A file that is no DEM is never quoted beyond a short sanitised excerpt: the environment
// of the process stays out of the message.
TEST(Dem, DoesNotEchoAFileThatIsNoDem) {
  EXPECT_EQ(ErrorOf("/proc/self/environ"),
            "/proc/self/environ:0: not a DEM: neither an ESRI ASCII grid (it opens with a header "
            "key: ncols, nrows, xllcorner, ...) nor a raster GDAL reads");
}

// GDAL rasters, made here with GDAL's API.
class DemRaster : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { GDALAllRegister(); }

  // A w x h Float64 GeoTIFF with geotransform `gt` in `epsg` (0: no CRS), heights f(x, y)
  // of each pixel centre's CRS coordinates.
  template <typename F>
  static std::string MakeTiff(const std::string& name, int w, int h, const double (&gt)[6],
                              int epsg, F f) {
    const std::string path = ::testing::TempDir() + "/" + name;
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDatasetUniquePtr ds(gtiff->Create(path.c_str(), w, h, 1, GDT_Float64, nullptr));
    double copy[6];
    std::copy(gt, gt + 6, copy);
    ds->SetGeoTransform(copy);
    if (epsg != 0) {
      OGRSpatialReference crs;
      crs.importFromEPSG(epsg);
      ds->SetSpatialRef(&crs);
    }
    std::vector<double> v(static_cast<std::size_t>(w) * h);
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c)
        v[static_cast<std::size_t>(r) * w + c] =
            f(gt[0] + (c + 0.5) * gt[1] + (r + 0.5) * gt[2], gt[3] + (c + 0.5) * gt[4] + (r + 0.5) * gt[5]);
    EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_Float64, 0, 0),
              CE_None);
    return path;
  }

  // The ENU x, y of CRS point (x, y) of `epsg`: GDAL's transform to WGS84, then the
  // project's LocalFrame (GeographicLib).
  static Vec2 EnuOf(int epsg, double x, double y) {
    OGRSpatialReference from, wgs84;
    from.importFromEPSG(epsg);
    wgs84.importFromEPSG(4326);
    from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> t(OGRCreateCoordinateTransformation(&from, &wgs84));
    EXPECT_TRUE(t->Transform(1, &x, &y));
    return geodesy::LocalFrame(world::OriginParams{}.point()).ToEnuXy(y, x);
  }
};

TEST_F(DemRaster, AGeoTiffCopyOfAnEsriGridReadsIdentically) {
  const std::string asc = Write("copied.asc",
                                "ncols 4\nnrows 3\nxllcorner 100\nyllcorner -40\ncellsize 20\n"
                                "NODATA_value -1\n5 6 7 8\n1 -1 3 4\n9.25 10 11 12.5\n");
  const std::string tif = ::testing::TempDir() + "/copied.tif";
  {
    GDALDatasetUniquePtr src(GDALDataset::Open(asc.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    ASSERT_TRUE(src);
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDatasetUniquePtr(gtiff->CreateCopy(tif.c_str(), src.get(), FALSE, nullptr, nullptr, nullptr));
  }
  const DemGrid a = LoadDem(asc, world::OriginParams{}.point());
  const DemGrid t = LoadDem(tif, world::OriginParams{}.point());
  EXPECT_EQ(t.ncols, 4);
  EXPECT_EQ(t.nrows, 3);
  EXPECT_EQ(t.xll_m, 110.0);  // GDAL's pixel centre, as ours
  EXPECT_EQ(t.yll_m, -30.0);
  EXPECT_EQ(t.xll_m, a.xll_m);
  EXPECT_EQ(t.yll_m, a.yll_m);
  EXPECT_EQ(t.cell_size_m, a.cell_size_m);
  EXPECT_EQ(t.heights_m, a.heights_m);
  EXPECT_EQ(t.heights_m[5], 1.0);  // NODATA -> the lowest sample, both ways
}

// A UTM raster (zone 30N around the default origin near Valencia, 30 m cells) lands where
// GDAL's transform and GeographicLib put its samples; its heights, a plane in easting and
// northing, are found there.
TEST_F(DemRaster, AUtmGeoTiffLandsAtItsEnuPositions) {
  const world::OriginParams origin;
  double e0 = origin.lon_deg, n0 = origin.lat_deg;
  {
    OGRSpatialReference wgs84, utm;
    wgs84.importFromEPSG(4326);
    utm.importFromEPSG(32630);
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> t(OGRCreateCoordinateTransformation(&wgs84, &utm));
    ASSERT_TRUE(t->Transform(1, &e0, &n0));
  }
  const double gt[6] = {std::round(e0) - 600, 30, 0, std::round(n0) + 450, 0, -30};
  auto plane = [&](double e, double n) { return 100 + 0.05 * (e - gt[0]) + 0.02 * (n - gt[3]); };
  const DemGrid g = LoadDem(MakeTiff("utm.tif", 40, 30, gt, 32630, plane), origin.point());
  EXPECT_NEAR(g.cell_size_m, 30.0, 0.05);  // the UTM scale factor near 3 deg off the meridian
  for (int c : {1, 7, 20, 38}) {
    for (int r : {1, 15, 28}) {
      const double e = gt[0] + (c + 0.5) * 30, n = gt[3] - (r + 0.5) * 30;
      const Vec2 p = EnuOf(32630, e, n);
      ASSERT_TRUE(Contains(g, p.x(), p.y())) << c << ", " << r;
      EXPECT_NEAR(HeightAt(g, p.x(), p.y()), plane(e, n), 1e-4) << c << ", " << r;
    }
  }
}

// A raster in WGS84 degrees (EPSG:4326) likewise.
TEST_F(DemRaster, AWgs84GeoTiffLandsAtItsEnuPositions) {
  const world::OriginParams origin;
  const double step = 0.0005;  // deg: 55 m north-south, 43 m east-west here
  const double gt[6] = {origin.lon_deg - 15 * step, step, 0, origin.lat_deg + 10 * step, 0, -step};
  auto plane = [&](double lon, double lat) {
    return 300 + 1000 * (lon - origin.lon_deg) - 2000 * (lat - origin.lat_deg);
  };
  const DemGrid g = LoadDem(MakeTiff("wgs84.tif", 30, 20, gt, 4326, plane), origin.point());
  EXPECT_NEAR(g.cell_size_m, 43.0, 0.1);  // the east-west spacing, the smaller one
  for (int c : {1, 3, 15, 28}) {  // a sample in from the edges: the grid's cells there are
    for (int r : {1, 10, 18}) {    // wholly on the raster

      const double lon = gt[0] + (c + 0.5) * step, lat = gt[3] - (r + 0.5) * step;
      const Vec2 p = EnuOf(4326, lon, lat);
      ASSERT_TRUE(Contains(g, p.x(), p.y())) << c << ", " << r;
      EXPECT_NEAR(HeightAt(g, p.x(), p.y()), plane(lon, lat), 1e-4) << c << ", " << r;
    }
  }
}

TEST_F(DemRaster, RefusesARasterWithoutCrsThatIsNotNorthUp) {
  const double gt[6] = {0, 10, 1, 0, 0, -10};
  const std::string path = MakeTiff("sheared.tif", 3, 3, gt, 0, [](double, double) { return 1.0; });
  EXPECT_EQ(ErrorOf(path), path +
                               ":0: raster: no CRS and not a north-up grid of square cells, cannot "
                               "place it (give it a CRS)");
}

}  // namespace
}  // namespace swarmsim::world
