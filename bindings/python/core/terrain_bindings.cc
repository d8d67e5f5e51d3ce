// swarmsim.core.terrain: the DEM grid, its readers (ESRI ASCII, GDAL rasters) and writer, bilinear
// height sampling and the seeded synthetic landscapes (dem/).
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "arrays.h"
#include "bind_helpers.h"
#include "bindings.h"
#include "swarmsim/world/dem.h"
#include "swarmsim/world/synthetic_dem.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::python {

using namespace pybind11::literals;

namespace {

using world::DemGrid;

// A grid from an (nrows, ncols) array of heights [m], row 0 the northernmost.
DemGrid MakeGrid(const py::handle& heights_m, double xll_m, double yll_m, double cell_size_m) {
  const py::array_t<double> h = ToRealArray(heights_m, "heights_m");
  if (h.ndim() != 2 || h.shape(0) < 2 || h.shape(1) < 2) {
    throw py::value_error(
        "heights_m: expected an (nrows, ncols) array of heights in m with at least 2 x 2 "
        "samples, got shape " +
        ShapeText(h));
  }
  for (py::ssize_t i = 0; i < h.size(); ++i) {
    if (!std::isfinite(h.data()[i]))
      throw py::value_error("heights_m: every height must be finite");
  }
  if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m)) {
    throw py::value_error("cell_size_m: must be a finite spacing > 0 m");
  }
  if (!std::isfinite(xll_m) || !std::isfinite(yll_m)) {
    throw py::value_error("xll_m, yll_m: must be finite");
  }
  return {.ncols = static_cast<int>(h.shape(1)),
          .nrows = static_cast<int>(h.shape(0)),
          .xll_m = xll_m,
          .yll_m = yll_m,
          .cell_size_m = cell_size_m,
          .heights_m = {h.data(), h.data() + h.size()}};
}

// f(x, y) over x_m and y_m broadcast against each other (NumPy rules): a scalar for
// two scalars, else an array of the broadcast shape with element type T.
template <typename T, typename F>
py::object MapXy(const py::handle& x_m, const py::handle& y_m, F f) {
  const py::array_t<double> x0 = ToRealArray(x_m, "x_m");
  const py::array_t<double> y0 = ToRealArray(y_m, "y_m");
  py::tuple both;
  try {
    both = py::module_::import("numpy").attr("broadcast_arrays")(x0, y0);
  } catch (const py::error_already_set& e) {
    if (!e.matches(PyExc_ValueError)) throw;
    throw py::value_error("y_m: shape " + ShapeText(y0) + " does not broadcast against x_m's " +
                          ShapeText(x0));
  }
  const py::array_t<double> x = ToRealArray(both[0], "x_m");
  const py::array_t<double> y = ToRealArray(both[1], "y_m");
  py::array_t<T> out(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
  T* dst = out.mutable_data();
  for (py::ssize_t i = 0; i < x.size(); ++i) dst[i] = f(x.data()[i], y.data()[i]);
  if (x.ndim() == 0) return py::cast(dst[0]);
  return out;
}

// A Dem method of (x_m, y_m): f(grid, x, y) over the broadcast arrays, as MapXy<T>.
template <typename T>
auto OverXy(T (*f)(const DemGrid&, double, double)) {
  return [f](const DemGrid& g, const py::object& x_m, const py::object& y_m) {
    return MapXy<T>(x_m, y_m, [&](double x, double y) { return f(g, x, y); });
  };
}

}  // namespace

void BindTerrain(py::module_& m) {
  py::class_<DemGrid>(m, "Dem",
                      "A regular elevation grid in local ENU metres (ESRI ASCII grid semantics): "
                      "heights_m[row, col], row 0 the northernmost; sample (row, col) at x = "
                      "xll_m + col·cell_size_m, y = yll_m + (nrows − 1 − row)·cell_size_m.")
      .def(py::init(&MakeGrid), "heights_m"_a, "xll_m"_a = 0.0, "yll_m"_a = 0.0,
           "cell_size_m"_a = 1.0,
           "A grid from an (nrows, ncols) array (at least 2 x 2), its south-west sample at "
           "(xll_m, yll_m) [m] and the sample spacing [m].")
      .def_static(
          "load",
          [](const std::string& path, double lat_deg, double lon_deg, double alt_m) {
            return world::LoadDem(path, {lat_deg, lon_deg, alt_m});
          },
          "path"_a, "origin_lat_deg"_a = world::OriginParams{}.lat_deg,
          "origin_lon_deg"_a = world::OriginParams{}.lon_deg,
          "origin_alt_m"_a = world::OriginParams{}.alt_m,
          "Reads a terrain file as the scenario's world.dem: an ESRI ASCII grid (local ENU m) "
          "or any raster GDAL reads (GeoTIFF, ...), placed by its CRS around the WGS84 origin "
          "(default: the scenario's default origin); NODATA cells become the lowest valid "
          "height (docs/terrain.md). ValueError 'path:line: key: problem' for a file that is "
          "not a valid DEM, RuntimeError 'path:0: cannot open DEM' for one that cannot be "
          "read.")
      .def(
          "save",
          [](const DemGrid& g, const std::string& path, int decimals) {
            world::WriteEsriAsciiGrid(g, path, decimals);
          },
          "path"_a, "decimals"_a = 2, "Writes the grid as an ESRI ASCII grid.")
      .def_readonly("ncols", &DemGrid::ncols, "Samples along x (east).")
      .def_readonly("nrows", &DemGrid::nrows, "Samples along y (north).")
      .def_readonly("xll_m", &DemGrid::xll_m, "x of the south-west sample [m].")
      .def_readonly("yll_m", &DemGrid::yll_m, "y of the south-west sample [m].")
      .def_readonly("cell_size_m", &DemGrid::cell_size_m, "Sample spacing [m].")
      .def_property_readonly(
          "heights_m",
          [](const DemGrid& g) {
            py::array_t<double> out(
                {static_cast<py::ssize_t>(g.nrows), static_cast<py::ssize_t>(g.ncols)});
            std::copy(g.heights_m.begin(), g.heights_m.end(), out.mutable_data());
            return out;
          },
          "(nrows, ncols) float64 copy of the heights [m], row 0 the northernmost.")
      .def_property_readonly("min_height_m", &world::MinHeightM, "Lowest sample [m].")
      .def("height_at", OverXy<double>(world::HeightAt), "x_m"_a, "y_m"_a,
           "Ground height [m] at (x_m, y_m) [m], numbers or arrays (broadcast): bilinear between "
           "the four surrounding samples; outside the grid the lowest sample (as the engine).")
      .def("contains", OverXy<bool>(world::Contains), "x_m"_a, "y_m"_a,
           "True where (x_m, y_m) [m] lies on the sampled extent (edges included).")
      .def("__repr__", [](const DemGrid& g) {
        return "Dem(nrows=" + std::to_string(g.nrows) + ", ncols=" + std::to_string(g.ncols) +
               ", xll_m=" + std::string(py::repr(py::float_(g.xll_m))) +
               ", yll_m=" + std::string(py::repr(py::float_(g.yll_m))) +
               ", cell_size_m=" + std::string(py::repr(py::float_(g.cell_size_m))) + ")";
      });

  m.attr("SYNTHETIC_TERRAINS") = NamesOf(world::SyntheticTerrainNames());

  m.def(
      "synthetic_dem",
      [](const std::string& terrain_name, std::uint64_t seed, double x_min_m, double x_max_m,
         double y_min_m, double y_max_m, double cell_size_m) {
        return world::GenerateSyntheticDem(
            {.terrain = world::SyntheticTerrainNames().Parse(terrain_name, "terrain"),
             .seed = seed,
             .x_min_m = x_min_m,
             .x_max_m = x_max_m,
             .y_min_m = y_min_m,
             .y_max_m = y_max_m,
             .cell_size_m = cell_size_m});
      },
      "terrain"_a = "rural-hills", "seed"_a = 1, "x_min_m"_a = -100.0, "x_max_m"_a = 3400.0,
      "y_min_m"_a = -200.0, "y_max_m"_a = 200.0, "cell_size_m"_a = 2.0,
      "A window of a seeded synthetic landscape (docs/terrain.md) as a Dem; the defaults are "
      "the full-size rural window. terrain: 'rural-hills' or 'mountain'.");

  m.def(
      "full_size_dem",
      [](const std::string& terrain_name, std::uint64_t seed) {
        world::SyntheticDemSpec spec =
            world::FullSizeSpec(world::SyntheticTerrainNames().Parse(terrain_name, "terrain"));
        spec.seed = seed;
        return world::GenerateSyntheticDem(spec);
      },
      "terrain"_a, "seed"_a = 1,
      "The full-size window of a landscape at 2 m (rural 3.5 km x 400 m, mountain 6.5 km x "
      "400 m), as a Dem.");

  m.def(
      "synthetic_height_m",
      [](const std::string& terrain_name, std::uint64_t seed, const py::object& x_m,
         const py::object& y_m) {
        const world::SyntheticTerrain t =
            world::SyntheticTerrainNames().Parse(terrain_name, "terrain");
        return MapXy<double>(
            x_m, y_m, [&](double x, double y) { return world::SyntheticHeightM(t, seed, x, y); });
      },
      "terrain"_a, "seed"_a, "x_m"_a, "y_m"_a,
      "The synthetic landscape's height [m] at world (x_m, y_m) [m], numbers or arrays.");
}

}  // namespace swarmsim::python
