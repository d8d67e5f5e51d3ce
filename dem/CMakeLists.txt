# dem: digital elevation models shared by the engine, the agents and the Python
# bindings — the grid, ESRI ASCII I/O, bilinear sampling (swarmsim/terrain/dem.h).
swarmsim_add_library(dem SOURCES src/esri_ascii.cc src/sampling.cc)
swarmsim_add_test(dem_test SOURCES test/dem_test.cc DEPS swarmsim::dem)
