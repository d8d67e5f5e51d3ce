swarmsim_add_library(geometry SOURCES src/segment_distance.cc src/close_pairs.cc DEPS swarmsim::core)
target_compile_options(swarmsim_geometry PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno)
swarmsim_add_test(geometry_segment_distance_test SOURCES test/segment_distance_test.cc
                  DEPS swarmsim::geometry)
swarmsim_add_test(geometry_close_pairs_test SOURCES test/close_pairs_test.cc DEPS swarmsim::geometry)
