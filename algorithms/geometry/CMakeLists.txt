swarmsim_add_library(geometry SOURCES src/segment_distance.cc src/close_pairs.cc src/planning_input.cc
                      DEPS swarmsim::core)
# The segment distances are the take-off planners' hot loops: -O3 in every build type, and
# -fno-math-errno only (it drops errno; IEEE results stay).
target_compile_options(swarmsim_geometry PRIVATE -O3 -fno-math-errno)
swarmsim_add_test(geometry_segment_distance_test SOURCES test/segment_distance_test.cc
                  DEPS swarmsim::geometry)
swarmsim_add_test(geometry_close_pairs_test SOURCES test/close_pairs_test.cc DEPS swarmsim::geometry)
