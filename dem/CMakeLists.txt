# dem: digital elevation models shared by the engine, the agents and the Python
# bindings — the grid, ESRI ASCII I/O, bilinear sampling (swarmsim/terrain/dem.h) —
# and the seeded synthetic landscapes of the terrain scenarios (synthetic.h).
swarmsim_add_library(dem SOURCES src/esri_ascii.cc src/sampling.cc src/synthetic.cc)
swarmsim_add_test(dem_test SOURCES test/dem_test.cc DEPS swarmsim::dem)
swarmsim_add_test(dem_synthetic_test SOURCES test/synthetic_test.cc DEPS swarmsim::dem)

# swarmsim-dem: writes a synthetic DEM (docs/terrain.md).
swarmsim_add_executable(swarmsim-dem SOURCES main/main.cc DEPS swarmsim::dem CLI11::CLI11)
